//! The instruments of a helideck, read as they write their records: the motion reference unit and the anemometer,
//! one reader each, shared by `trial` (which reads a whole record and stops at its first fault) and `hms` (which
//! streams a record, maybe still being written, and marks the spans a fault leaves uncovered).

pub mod anemometer;
pub mod columns;
pub mod declaration;
pub mod fault;
pub mod mru;
pub mod wind_axes;

pub(crate) use anemometer::read_anemometer;
pub use anemometer::{Anemometer, AnemometerStream, WindSample};
pub use fault::{Fault, Streamed};
pub(crate) use mru::read_mru;
pub use mru::{Mru, MruSample, MruStream};
