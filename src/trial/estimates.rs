//! The estimates of an analysed trial over sets of sample indices, so that the same code gives the point estimates
//! (over each rotor state's samples) and their block-bootstrap replicates (over resampled index sets).

use super::analysis::{
    fit_mass, inferred_lift, lateral_stats, lift_stats, mean_wind, state_stats, updraft_for_lift,
    LateralStats, RosStateStats, TrialSample,
};
use super::uncertainty::{block_length, replicates};
use helistab_models::AeroModel;
use nalgebra::Vector3;

/// One sample's motion and air in body axes: f at the CoG (m/s²), ω (rad/s), α (rad/s²), the relative air
/// velocity at the CoG (m/s).
pub type BodyMotion = [Vector3<f64>; 4];

/// The rotor states in the order of [`Analysed::states`].
pub const ROTORS: [&str; 2] = ["stationary", "mpog"];

/// An analysed trial's per-sample series, all at the fitted (or declared) mass.
pub struct Analysed<'a> {
    pub samples: &'a [TrialSample],
    pub motion: &'a [BodyMotion],
    /// The samples of each rotor state ([`ROTORS`]), in time order.
    pub states: [Vec<usize>; 2],
    /// ROS_exp per axis, FLAT_exp, FLAT_mod and LIFT_exp: 1 s moving averages within each segment.
    pub ros_exp: &'a [Vec<f64>],
    pub flat_exp: &'a [f64],
    pub flat_mod: &'a [f64],
    pub lift: &'a [f64],
    /// Each sample's share of time.
    pub weights: Vec<f64>,
    pub aero: &'a AeroModel,
}

/// One bootstrap replicate of the estimates that get a standard error.
pub struct Replicate {
    pub mass: f64,
    pub lift_mean: f64,
    pub lift_fluctuation: f64,
    pub updraft_deg: f64,
    /// The lateral residual's mean, per rotor state.
    pub lateral: [f64; 2],
    /// Per axis, per rotor state: ROS_exp's minimum, mean, time below 0.1 and below 0.
    pub ros: [[[f64; 4]; 2]; 3],
}

/// The updraft angle (deg) that makes the type's Eq. (14) lift, at the mean relative wind over `idx`, equal
/// `lift_mean` (N, deck-normal); `None` over no sample or where no angle gives that lift.
pub fn updraft_over(
    aero: &AeroModel,
    motion: &[BodyMotion],
    idx: &[usize],
    lift_mean: f64,
) -> Option<f64> {
    mean_wind(motion, idx).and_then(|(u, beta)| {
        updraft_for_lift(aero, u, beta.to_radians(), lift_mean).map(f64::to_degrees)
    })
}

impl Analysed<'_> {
    /// The mean relative wind over `idx`: speed (m/s) and direction from the nose (deg).
    pub fn mean_wind(&self, idx: &[usize]) -> Option<(f64, f64)> {
        mean_wind(self.motion, idx)
    }

    /// FLAT_exp against FLAT_mod over `idx`, samples of rotor state `s`.
    pub fn lateral(&self, s: usize, idx: &[usize]) -> Option<LateralStats> {
        lateral_stats(ROTORS[s], idx, self.flat_exp, self.flat_mod, self.lift)
    }

    /// ROS_exp of axis `k` over `idx`, samples of rotor state `s`, scaled by `scale`.
    pub fn ros_state(
        &self,
        s: usize,
        idx: &[usize],
        k: usize,
        scale: f64,
    ) -> Option<RosStateStats> {
        state_stats(ROTORS[s], idx, &self.ros_exp[k], &self.weights, scale)
    }

    /// Each state's block length (samples), the longest its series need: FZT_exp's residual from m·a_z
    /// (stationary) or LIFT_exp (MPOG), FLAT's residual, ROS_exp per axis; `None` for a state of fewer than two
    /// samples.
    pub fn block_lengths(&self, mass: f64) -> [Option<usize>; 2] {
        let residual: Vec<f64> = self
            .samples
            .iter()
            .map(|s| s.total_load() - mass * s.a_z)
            .collect();
        let flat: Vec<f64> = self
            .flat_exp
            .iter()
            .zip(self.flat_mod)
            .map(|(e, m)| e - m)
            .collect();
        [0, 1].map(|s| {
            let idx = &self.states[s];
            let first: &[f64] = if s == 0 { &residual } else { self.lift };
            let series = [
                first,
                &flat,
                &self.ros_exp[0],
                &self.ros_exp[1],
                &self.ros_exp[2],
            ];
            (idx.len() >= 2).then(|| {
                series
                    .iter()
                    .map(|x| block_length(&idx.iter().map(|&j| x[j]).collect::<Vec<_>>()))
                    .max()
                    .unwrap_or(1)
            })
        })
    }

    /// Every estimate on each bootstrap replicate of the states' samples: the mass refitted when it was fitted
    /// (`refit`), else held at `mass`. ROS_exp is ∝ 1/m, so a replicate's ROS statistics are those of the series
    /// scaled by m̂/m*; FLAT_mod is held at the fitted mass.
    pub fn replicates(&self, refit: bool, mass: f64, blocks: [Option<usize>; 2]) -> Vec<Replicate> {
        let samples = self.samples;
        replicates(
            &[&self.states[0], &self.states[1]],
            &blocks.map(|b| b.unwrap_or(1)),
            |drawn| {
                let m = if refit {
                    fit_mass(drawn[0].iter().map(|&j| &samples[j])).map_or(f64::NAN, |f| f.mass_kg)
                } else {
                    mass
                };
                let l = lift_stats(&inferred_lift(drawn[1].iter().map(|&j| &samples[j]), m));
                let per_state = |k: usize, s: usize| {
                    self.ros_state(s, &drawn[s], k, mass / m)
                        .map_or([f64::NAN; 4], |r| {
                            [r.min, r.mean, r.time_below_0_1, r.time_below_0]
                        })
                };
                Replicate {
                    mass: m,
                    lift_mean: l.map_or(f64::NAN, |l| l.mean_n),
                    lift_fluctuation: l.map_or(f64::NAN, |l| l.fluctuation_2sigma),
                    updraft_deg: l
                        .and_then(|l| updraft_over(self.aero, self.motion, &drawn[1], l.mean_n))
                        .unwrap_or(f64::NAN),
                    lateral: [0, 1].map(|s| {
                        self.lateral(s, &drawn[s])
                            .map_or(f64::NAN, |l| l.residual_mean_n)
                    }),
                    ros: [0, 1, 2].map(|k| [0, 1].map(|s| per_state(k, s))),
                }
            },
        )
    }
}
