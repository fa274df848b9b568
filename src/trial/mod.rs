//! Trial-data analysis (sections 6 and 7.1): what the paper's authors did by hand with the Foinaven records —
//! ROS from measured wheel loads, the effective weight against the sum of the loads, the mass that reconciles
//! them, the main-rotor lift inferred over MPOG intervals and the updraft angle that makes Eq. (14) match it —
//! on records as real instruments write them, each estimate with a standard error.
//!
//! Data flows: [`trial_file`] (the trial file as written) → [`loads`] and [`crate::instruments`] (each record in helistab's
//! conventions), [`intervals`] (rotor states) and [`ship`] (heading, velocity, heights) → [`motion`] (the deck and
//! the air at the CoG, on the loads' clock, via [`resample`]) → [`analysis`] (the computations on aligned samples) and [`estimates`] (over index sets),
//! [`uncertainty`] (block bootstrap), [`diagnostics`] (zero-load readings, alignment) and [`steadiness`] (the
//! rotors' state over each MPOG interval) → [`summary`] and
//! [`series`], which [`plots`] draws as SVG and the recording writes to Rerun. [`command`] is `helistab trial`.

pub mod analysis;
pub mod command;
pub mod diagnostics;
pub mod estimates;
pub mod intervals;
pub mod loads;
pub mod motion;
pub mod plots;
pub mod resample;
pub mod series;
pub mod ship;
pub mod steadiness;
pub mod summary;
pub mod trial_file;
pub mod uncertainty;
