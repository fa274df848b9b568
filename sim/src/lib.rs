//! # helistab-sim
//!
//! A rapier3d-f64 rigid-body scene of a helicopter standing on a kinematically driven helideck, and the
//! measurements a researcher takes from it: wheel normal and friction forces, contact gaps, slip, onsets.
//! It knows nothing of scenario files or Rerun: the harness gives it a [`HelicopterModel`], a placement, the
//! deck's state at every step and the external forces, and reads [`StepReadout`]s back.
//!
//! Frames: the API speaks nalgebra in the **world** frame (z up) for poses and forces, and in the **deck** frame for
//! wheel readings; rapier 0.36 speaks glam, and the conversion lives in one place, [`convert`].
//!
//! [`HelicopterModel`]: helistab_models::HelicopterModel

mod convert;
mod deck_frame;
mod onset;
mod readout;
mod scene;
mod settings;
mod tyre;
mod undercarriage;

pub use deck_frame::DeckFrameField;
pub use onset::{extrapolated_crossing, OnsetDetector, OnsetEvent, OnsetKind};
pub use readout::{StepReadout, WheelReading};
pub use scene::{PointForceWorld, Scene};
pub use settings::{ContactSoftness, SolverSettings};
pub use tyre::{TyreContact, TyreForce};
pub use undercarriage::{
    split_mass, static_deflections, static_wheel_loads, tyre_mounts, SplitMass, UNSPRUNG_FRACTION,
};
