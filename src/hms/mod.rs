//! The helideck monitoring quantities of the standard in force (the HCA's Rev 9, CAP 437 chapter 6): MMS and MSI,
//! WSI, SHR, the roll, pitch, inclination and heave maxima, and the landing status light; `docs/hms.md` says which
//! choices are the standard's and which are helistab's.
//!
//! - [`quantities`]: one instant's motion severity, the standard's rounding and height correction;
//! - [`window`]: trailing time windows in constant memory, with their coverage;
//! - [`status`]: the lights and their persistence rules;
//! - [`monitor`]: the rolling display from streamed samples;
//! - [`deck`]: the same on a simulated deck, for `summary.json`'s `hms` block;
//! - [`command`]: `helistab hms` on an MRU and anemometer record: [`hms_file`] → [`feed`] (with [`quality`]) →
//!   [`monitor`] → `hms.csv`, [`record_summary`], [`plots`].

pub mod command;
pub mod deck;
pub mod feed;
pub mod hms_file;
pub mod monitor;
pub mod msi_wsi_limit;
pub mod plots;
pub mod quality;
pub mod quantities;
pub mod record_summary;
pub mod status;
pub mod window;

pub use monitor::{HmsMonitor, HmsRow, HmsSettings, MotionLimits, MotionSample};
pub use status::Light;
