//! # helistab-models
//!
//! What both the analytic model and the simulation see: the helicopter (from a standard URDF), where it stands on
//! the deck, and how the deck moves. Frames and sign conventions are those of `docs/conventions.md`:
//!
//! - **world**: inertial, z up, gravity −z. At rest the deck frame coincides with it.
//! - **deck**: fixed to the helideck, origin at the deck reference point O on the deck surface, x towards the
//!   vessel's stern (aft), y to starboard, z up, normal to the deck.
//! - **body**: fixed to the helicopter, origin at the nose-wheel contact point N, x aft along the centreline, y to
//!   starboard, z up. On the deck it is the deck frame moved to N and turned by the heading.
//! - **urdf**: the URDF's own root-link frame, REP-103 (x forward, y left, z up), so that the files load unchanged in
//!   any URDF consumer. `body = Rz(π)·(urdf − N_urdf)`.

// The families of models, each a folder whose `mod.rs` lists its files.
pub mod deck_motion;
pub mod forces;
pub mod signal;
pub mod wind;

mod attitude;
mod collision;
mod csv_stream;
mod csv_table;
mod error;
mod helicopter;
mod helideck;
mod oleo;
mod params_file;
mod placement;
mod spectra;
mod urdf_loader;

/// Locating a key of a TOML document by its line: shared with the harness's own input files, not part of the API.
#[doc(hidden)]
pub mod toml_lines;

pub use attitude::DeckAttitude;
pub use collision::{BodyCollider, ShapeDef};
pub use csv_stream::{CsvStream, Next};
pub use csv_table::{parse_table, read_table, read_table_with_optional, write_table, Table};
pub use deck_motion::{
    AngleProfile, DeckMotion, DeckState, SingleAxisRotation, SixDof, VesselMotion,
};
pub use error::ModelError;
pub use forces::{AeroLoads, AeroModel, RotorState};
pub use helicopter::{parallel_axis, HelicopterModel, RotorFrames, VisualBox, WheelDef};
pub use helideck::{DeckRegion, Helideck, HelideckShape, CIRCLE_SEGMENTS, NET_LIP_HEIGHT_M};
pub use oleo::Oleo;
pub use placement::Placement;
pub use spectra::{jonswap, Froya, GaussianNoise};
pub use urdf_loader::load_urdf;
