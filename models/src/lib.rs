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

pub mod aero;
pub mod attitude;
pub mod csv_table;
pub mod deck_motion;
pub mod error;
pub mod forces;
pub mod helicopter;
pub mod oleo;
pub mod placement;
pub mod signal;
pub mod spectra;
pub mod toml_lines;
pub mod urdf_loader;
pub mod wind;

pub use urdf_loader::load_urdf;

pub use attitude::DeckAttitude;
pub use deck_motion::{
    AngleProfile, DeckMotion, DeckState, SingleAxisRotation, SixDof, VesselMotion,
};
pub use error::ModelError;
pub use helicopter::{HelicopterModel, VisualBox, WheelDef};
pub use placement::Placement;
