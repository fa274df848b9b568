//! # helistab (harness)
//!
//! The cross-validation harness: a scenario file is loaded ([`scenario`]), the helicopter model and the deck
//! motion are built from it, the analytic model and the rapier simulation run in lockstep ([`runner`]), their
//! results are compared ([`comparison`]) and written out ([`summary`], [`recording`]). Data flows one way:
//!
//! scenario → models → (analytic | sim) → comparison → summary / recording.
//!
//! The binary (`src/main.rs`) only parses arguments and calls [`cli`]-level functions here.

// The stages of the flow, each with the types its users see.
pub mod calibration;
pub mod cli;
pub mod hms;
pub mod instruments;
pub mod limits;
pub mod outcome;
pub mod pipeline;
pub mod runner;
pub mod scenario;
pub mod summary;
pub mod sweep;
pub mod trial;

mod band_split;
mod comparison;
mod convergence;
mod environment;
mod error;
mod interrupt;
mod io;
mod modes;
mod quasi_static;
mod recording;
mod ros_case;
mod ros_plot;
mod svg;
mod timeseries;

pub use comparison::{
    compare, Comparator, Comparison, ModeAgreement, Onset, ZeroCrossing, ROS_BEYOND_TOLERANCE,
};
pub use convergence::{CHATTER_MAX, HALF_STEP_CHANGE_MAX};
pub use environment::{AeroAt, Environment, Rotors};
pub use error::HarnessError;
pub use interrupt::{clear as clear_stop, install as stop_on_ctrl_c, request as request_stop};
pub use modes::{Mode, ModeRos};
pub use pipeline::{run_scenario, RunOptions, RunOutcome};
pub use quasi_static::{QuasiStatic, QuasiStaticSample};
pub use recording::{PLOT_HZ, SCENE_HZ};
