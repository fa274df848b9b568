//! `trial_summary.json`: every estimate of a trial analysis, each with its standard error, and the diagnostics that
//! tell whether the records were read as they were written.

use super::analysis::{LateralStats, LiftStats, MassFit, RosStateStats};
use super::diagnostics::{Alignment, ZeroLoadReading};
use serde::Serialize;

#[derive(Debug, Serialize)]
pub struct TrialSummary {
    pub trial: String,
    pub helicopter: String,
    /// The span all three records cover, s (loads' clock).
    pub span_s: [f64; 2],
    /// The samples analysed (inside a `stationary` or `mpog` interval), and those of the span left out.
    pub samples: usize,
    pub samples_excluded: usize,
    /// How the anemometer writes its direction: `signed`, `0_360`, or `either` (every value in [0°, 180°]); each
    /// sample is turned into a velocity before it is interpolated, so both give the same results.
    pub anemometer_direction_format: &'static str,
    /// `relative` (to the ship) or `true` (over ground, turned with the heading and the ship's velocity).
    pub anemometer_reference: &'static str,
    /// The Frøya profile's factor from the anemometer's height to the CoG's on the wind over ground (1 without a
    /// declared height).
    pub anemometer_height_factor: f64,
    pub mass_fit: Option<MassFit>,
    /// The mass the analysis used, kg, and where it came from: `fit` (the rotors-stationary samples) or
    /// `declared` (`[loading] mass_kg`, with no stationary sample).
    pub mass_kg: f64,
    pub mass_source: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub declared_mass_kg: Option<f64>,
    pub lift: Option<LiftStats>,
    /// Mean relative wind over the MPOG samples: horizontal speed (m/s) and direction from the nose (deg).
    pub mpog_wind_m_s: Option<f64>,
    pub mpog_wind_beta_deg: Option<f64>,
    /// The updraft angle that makes the Eq. (14) lift match the mean inferred lift, degrees, and its standard
    /// error.
    pub updraft_deg: Option<f64>,
    pub updraft_se_deg: Option<f64>,
    /// ROS_exp (1 s moving average) per axis.
    pub ros_exp: Vec<RosStats>,
    /// The lateral force per rotor state (stationary, then MPOG when there is any), 1 s moving averages.
    pub lateral: Vec<LateralStats>,
    pub zero_load_readings: Vec<ZeroLoadReading>,
    pub alignment: Alignment,
    /// Per MPOG interval, the drift of the lift less its model (empty without a fitted updraft).
    pub mpog_drift: Vec<super::steadiness::MpogDrift>,
    pub uncertainty: Uncertainty,
}

#[derive(Debug, Serialize)]
pub struct RosStats {
    pub axis: &'static str,
    /// ROS_exp (measured loads, Eq. 16), 1 s moving average.
    pub min: f64,
    pub mean: f64,
    pub max: f64,
    /// ROS_mod (the analytic model on the measured motion and wind), the same average.
    pub mod_min: f64,
    pub mod_mean: f64,
    pub mod_max: f64,
    pub mod_minus_exp_mean: f64,
    pub mod_minus_exp_max_abs: f64,
    /// ROS_mod with the fitted constant updraft (`updraft_deg`) in place of the measured one, against ROS_exp;
    /// absent when no updraft was fitted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fitted_updraft: Option<FittedUpdraftStats>,
    /// ROS_exp (the same average) per rotor state: stationary, then MPOG, each when the trial has any.
    pub by_rotor_state: Vec<RosStateStats>,
}

/// ROS_mod with the fitted constant updraft, 1 s moving average, and its difference from ROS_exp.
#[derive(Debug, Serialize)]
pub struct FittedUpdraftStats {
    pub mod_min: f64,
    pub mod_mean: f64,
    pub mod_max: f64,
    pub mod_minus_exp_mean: f64,
    pub mod_minus_exp_max_abs: f64,
}

/// How the standard errors were found.
#[derive(Debug, Serialize)]
pub struct Uncertainty {
    pub method: &'static str,
    pub replicates: usize,
    pub seed: u64,
    /// The block length per rotor state (stationary, MPOG), s: the longest of the lengths its series need
    /// (FZT_exp's residual or LIFT_exp, FLAT's residual, ROS_exp per axis).
    pub block_s: [Option<f64>; 2],
    pub note: &'static str,
}
