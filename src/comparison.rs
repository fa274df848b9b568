//! Comparing the simulation with the analytic model: the analytic ROS zero crossings, the simulated onsets and,
//! per mode, how far apart they are.
//!
//! A tipping mode's simulated onset is the unload of its lifting wheel (P for N–S, S for N–P, N for P–S); its
//! analytic onset is the rigid-body model's first zero crossing. Zero crossings are bracketed on the step samples
//! and then refined by bisection on the analytic model itself (a smooth function of time), so they carry no step
//! quantisation.
//!
//! Only the first failure on each side is compared: the first analytic zero crossing (rigid-body model) and the
//! first simulated unload. What follows a failure is no longer quasi-static (the helicopter is rolling over) and
//! is reported, not compared. ROS is compared up to the first simulated onset of any kind, leaving out a settling
//! window (`settle_s`) after the start and after every jump of the deck velocity, where the contacts ring.

use crate::quasi_static::QuasiStatic;
use crate::runner::Run;
use crate::scenario::AgreementFile;
use helistab_analytic::{Fidelity, TipAxis};
use helistab_models::{DeckAttitude, DeckMotion};
use helistab_sim::{OnsetEvent, OnsetKind};

/// First time a mode's ROS crosses zero in one analytic model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZeroCrossing {
    pub axis: TipAxis,
    pub fidelity: Fidelity,
    pub t: f64,
    pub attitude: DeckAttitude,
}

/// A simulated onset with the deck attitude at its time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Onset {
    pub event: OnsetEvent,
    pub attitude: DeckAttitude,
}

/// Agreement of one mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeAgreement {
    pub axis: TipAxis,
    /// max |ROS_sim − ROS_analytic(rigid body)| between `settle_s` and the first onset of any kind.
    pub ros_max_abs_diff: f64,
    /// The analytic rigid-body zero crossing compared, s (when it is the first analytic failure).
    pub analytic_t: Option<f64>,
    /// The simulated unload of the lifting wheel compared, s (when it is the first simulated unload).
    pub sim_t: Option<f64>,
    /// Sim unload time − analytic rigid-body zero crossing, s (None unless both happened).
    pub onset_dt: Option<f64>,
    /// Deck inclination at sim unload − at the analytic crossing, rad.
    pub onset_dangle: Option<f64>,
    pub pass: bool,
    /// Why it failed, when it did.
    pub reason: Option<&'static str>,
}

/// The full comparison of one run.
#[derive(Debug, Clone)]
pub struct Comparison {
    pub zero_crossings: Vec<ZeroCrossing>,
    pub onsets: Vec<Onset>,
    pub modes: Vec<ModeAgreement>,
}

impl Comparison {
    pub fn pass(&self) -> bool {
        self.modes.iter().all(|m| m.pass)
    }
}

/// The deck's inclination: the angle between its normal and the world vertical, rad.
pub fn inclination(attitude: &DeckAttitude) -> f64 {
    let z = attitude.to_rotation() * nalgebra::Vector3::z();
    z.z.clamp(-1.0, 1.0).acos()
}

pub fn compare(
    run: &Run,
    analytic: &QuasiStatic,
    motion: &dyn DeckMotion,
    tol: &AgreementFile,
) -> Comparison {
    let mut zero_crossings = Vec::new();
    for fidelity in Fidelity::ALL {
        for axis in TipAxis::ALL {
            if let Some(t) = first_zero_crossing(run, analytic, axis, fidelity) {
                zero_crossings.push(ZeroCrossing {
                    axis,
                    fidelity,
                    t,
                    attitude: motion.state(t).attitude(),
                });
            }
        }
    }
    let onsets: Vec<Onset> = run
        .onsets
        .iter()
        .map(|e| Onset {
            event: *e,
            attitude: motion.state(e.t).attitude(),
        })
        .collect();
    let t_first_onset = run.onsets.iter().map(|e| e.t).fold(f64::INFINITY, f64::min);
    // Settling windows: after the start and after every jump of the deck velocity.
    let mut transients = motion.velocity_jumps();
    transients.push(0.0);
    let settled = |t: f64| {
        transients
            .iter()
            .all(|&tj| !(t >= tj && t < tj + tol.settle_s))
    };
    // The first failure on each side: only it is compared (what follows a failure is not quasi-static).
    let first_analytic = zero_crossings
        .iter()
        .filter(|z| z.fidelity == Fidelity::RigidBody)
        .min_by(|a, b| a.t.total_cmp(&b.t));
    let first_unload = run
        .onsets
        .iter()
        .filter(|e| e.kind == OnsetKind::Unload)
        .min_by(|a, b| a.t.total_cmp(&b.t));

    let mut modes = Vec::new();
    for axis in TipAxis::ALL {
        let ros_max_abs_diff = run
            .samples
            .iter()
            .filter(|s| settled(s.sim.t_mid) && s.sim.t < t_first_onset)
            .map(|s| {
                (s.ros_sim.get(axis) - s.analytic.ros[Fidelity::RigidBody as usize].get(axis)).abs()
            })
            .fold(0.0, f64::max);
        let analytic_t = first_analytic.filter(|z| z.axis == axis).map(|z| z.t);
        let sim_t = first_unload
            .filter(|e| e.wheel == axis.lifting_wheel())
            .map(|e| e.t);
        let (onset_dt, onset_dangle) = match (sim_t, analytic_t) {
            (Some(ts), Some(ta)) => (
                Some(ts - ta),
                Some(
                    inclination(&motion.state(ts).attitude())
                        - inclination(&motion.state(ta).attitude()),
                ),
            ),
            _ => (None, None),
        };
        let reason = if ros_max_abs_diff > tol.ros_max_abs {
            Some("ROS_sim departs from ROS_analytic(rigid_body) beyond agreement.ros_max_abs")
        } else if sim_t.is_some() != analytic_t.is_some() {
            Some("one of sim and analytic reaches the onset and the other does not")
        } else if onset_dangle.is_some_and(|d| d.abs() > tol.onset_angle_deg.to_radians()) {
            Some("onset deck angles differ beyond agreement.onset_angle_deg")
        } else {
            None
        };
        modes.push(ModeAgreement {
            axis,
            ros_max_abs_diff,
            analytic_t,
            sim_t,
            onset_dt,
            onset_dangle,
            pass: reason.is_none(),
            reason,
        });
    }
    Comparison {
        zero_crossings,
        onsets,
        modes,
    }
}

/// First zero crossing of the analytic ROS: bracketed on the samples, refined by bisection to 1e-9 s.
fn first_zero_crossing(
    run: &Run,
    analytic: &QuasiStatic,
    axis: TipAxis,
    fidelity: Fidelity,
) -> Option<f64> {
    let ros = |t: f64| analytic.at(t).ros[fidelity as usize].get(axis);
    let mut prev: Option<f64> = None;
    for s in &run.samples {
        let t = s.sim.t_mid;
        let value = s.analytic.ros[fidelity as usize].get(axis);
        if value <= 0.0 {
            let Some(mut lo) = prev else { return Some(t) };
            let mut hi = t;
            while hi - lo > 1e-9 {
                let mid = 0.5 * (lo + hi);
                if ros(mid) > 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return Some(0.5 * (lo + hi));
        }
        prev = Some(t);
    }
    None
}
