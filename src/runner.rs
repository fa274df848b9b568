//! The lockstep runner: at every step the simulation advances and the analytic model is evaluated at the time
//! the step's averaged contact forces belong to (the step midpoint), so the two are compared like for like.

use crate::error::HarnessError;
use crate::modes::{self, ModeRos};
use crate::quasi_static::{QuasiStatic, QuasiStaticSample};
use crate::scenario::Scenario;
use helistab_analytic::Reactions;
use helistab_models::HelicopterModel;
use helistab_sim::{OnsetDetector, OnsetEvent, PointForceWorld, Scene, StepReadout};
use nalgebra::{Vector2, Vector3};

mod samples;
pub use samples::{Samples, Segment};

/// Penetration beyond which the contact model is no longer trusted, m.
const MAX_PENETRATION_M: f64 = 0.05;
/// Speed of the CoG beyond which the run has blown up, m/s.
const MAX_SPEED_M_S: f64 = 100.0;

/// One step of the lockstep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub sim: StepReadout,
    /// The analytic model at `sim.t_mid`.
    pub analytic: QuasiStaticSample,
    /// ROS of every mode from the measured wheel forces (see [`crate::modes`]), with the modelled a_z.
    pub ros_sim: ModeRos,
    /// The aerodynamic forces applied during the step (drag, lift, tail rotor, control), world frame.
    pub aero_world: [PointForceWorld; 4],
    /// The relative wind at the helicopter's actual state and the lift, when there are force models.
    pub air: Option<AirSample>,
}

/// The air at the helicopter during one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirSample {
    /// Relative wind speed, m/s.
    pub speed: f64,
    /// Relative wind direction β from the nose, > 0 from starboard, rad.
    pub beta: f64,
    /// Main-rotor lift, N.
    pub lift: f64,
}

/// Everything a run computed, complete or not.
pub struct Run {
    pub samples: Samples,
    pub onsets: Vec<OnsetEvent>,
    /// Set when the run stopped early; what was computed before is still in `samples`.
    pub failure: Option<HarnessError>,
    /// Time the simulated helicopter capsized (rolled or pitched past its static tipping angle relative to the
    /// deck), s. The run ends there, [`CAPSIZE_MARGIN_S`] later: the scene collides only the wheels, so what follows
    /// a roll-over is not physics, and there is nothing quasi-static left to compare.
    pub capsized_at: Option<f64>,
}

/// How long a run goes on after the capsize event, s (enough to show the roll-over in a recording).
pub const CAPSIZE_MARGIN_S: f64 = 0.5;

/// Runs the scenario to its end, to the first failure, or to just after a capsize.
pub fn run(scenario: &Scenario, model: &HelicopterModel) -> Run {
    run_observed(scenario, model, usize::MAX, &mut |_| ())
}

/// As [`run`], keeping the samples in segments of `segment_steps` and handing each to `on_segment` as soon as it is
/// full (a recorder on another thread), the last, shorter one when the run ends: every sample, once, in order.
pub fn run_observed(
    scenario: &Scenario,
    model: &HelicopterModel,
    segment_steps: usize,
    on_segment: &mut dyn FnMut(&Segment),
) -> Run {
    let motion = scenario.deck_motion.as_ref();
    let analytic = QuasiStatic::new(model, scenario);
    let iso_deck_body = scenario.placement.iso_deck_body();
    let mut scene = Scene::new(
        model,
        &scenario.placement,
        &motion.state(0.0),
        scenario.mu,
        &scenario.solver,
        scenario.g_world,
    );
    let dt = scene.dt();
    let n_steps = (scenario.duration_s / dt).round() as u64;
    let weight = model.mass * scenario.g_world.norm();
    let o = &scenario.onset;
    let mut detector = OnsetDetector::new(
        o.unload_fraction * weight,
        o.liftoff_mm * 1e-3,
        o.slip_mm * 1e-3,
    )
    .with_unload_average(o.unload_average_steps)
    .with_capsize(model.geometry(), scenario.g_world);
    let mut run = Run {
        samples: Samples::new(segment_steps, n_steps as usize),
        onsets: Vec::new(),
        failure: None,
        capsized_at: None,
    };
    for k in 1..=n_steps {
        let deck_next = motion.state(k as f64 * dt);
        // The environment's loads at the helicopter's actual state (its real heading and attitude).
        let (iso_world_body, v_cog_world) = scene.body_state();
        let t_mid = (k as f64 - 0.5) * dt;
        let mut forces_world = [PointForceWorld {
            force_world: Vector3::zeros(),
            p_world: Vector3::zeros(),
        }; 4];
        let mut torque_world = Vector3::zeros();
        let mut air = None;
        if let Some(at) =
            scenario
                .environment
                .loads_on(model, t_mid, &iso_world_body.rotation, &v_cog_world)
        {
            let a = &at.loads;
            air = Some(AirSample {
                speed: at.wind.speed,
                beta: at.wind.beta,
                lift: a.lift,
            });
            for (fw, f) in forces_world.iter_mut().zip(a.forces.iter()) {
                *fw = PointForceWorld {
                    force_world: iso_world_body.rotation * f.force_body,
                    p_world: (iso_world_body * nalgebra::Point3::from(f.p_body)).coords,
                };
            }
            torque_world = iso_world_body.rotation * a.moments_body[0];
        }
        let readout = scene.step(&deck_next, &forces_world, torque_world);
        let stop = health(&readout).or_else(|| {
            crate::interrupt::requested().then(|| "interrupted (Ctrl-C or SIGTERM)".to_string())
        });
        if let Some(reason) = stop {
            run.failure = Some(HarnessError::RunFailed {
                t: readout.t,
                step: readout.step,
                reason,
            });
            break;
        }
        let a = analytic.at(readout.t_mid);
        let measured = Reactions {
            f_r: readout.wheels.map(|w| w.normal),
        };
        // Friction in the body frame: the deck frame turned by the heading (the helicopter's small motion relative
        // to the deck before any onset is below the slip threshold).
        let q_body_deck = iso_deck_body.rotation.inverse();
        let friction_body = readout.wheels.map(|w| {
            let f = q_body_deck * w.friction_deck;
            Vector2::new(f.x, f.y)
        });
        let ros_sim = modes::measured(
            model.geometry(),
            &measured,
            &friction_body,
            model.mass,
            a.severity.a_z,
            scenario.mu,
        );
        // A model value that went non-finite ends the run here, named, rather than leaving as data.
        if let Some(reason) = non_finite_model_value(&a, &ros_sim) {
            run.failure = Some(HarnessError::RunFailed {
                t: readout.t,
                step: readout.step,
                reason,
            });
            break;
        }
        detector.update(&readout, &mut run.onsets);
        if run.capsized_at.is_none() {
            run.capsized_at = run
                .onsets
                .iter()
                .find(|e| e.kind == helistab_sim::OnsetKind::Capsize)
                .map(|e| e.t);
        }
        let sample = Sample {
            sim: readout,
            analytic: a,
            ros_sim,
            aero_world: forces_world,
            air,
        };
        if let Some(full) = run.samples.push(sample) {
            on_segment(&full);
        }
        if run
            .capsized_at
            .is_some_and(|t| readout.t >= t + CAPSIZE_MARGIN_S)
        {
            break;
        }
    }
    if let Some(last) = run.samples.seal() {
        on_segment(&last);
    }
    run
}

/// The first non-finite value of the analytic models' ROS, their MMS, or the ROS from the measured forces, named.
fn non_finite_model_value(a: &QuasiStaticSample, ros_sim: &ModeRos) -> Option<String> {
    if !a.severity.mms.is_finite() {
        return Some(format!("non-finite MMS ({})", a.severity.mms));
    }
    for mode in crate::modes::Mode::ALL {
        let rigid = &a.ros[helistab_analytic::Fidelity::RigidBody as usize];
        let point = &a.ros[helistab_analytic::Fidelity::PointMass as usize];
        for (model, ros) in [
            ("rigid-body", rigid),
            ("point-mass", point),
            ("measured", ros_sim),
        ] {
            if let Some(v) = ros.get(mode).filter(|v| !v.is_finite()) {
                return Some(format!("non-finite {model} ROS {} ({v})", mode.name()));
            }
        }
    }
    None
}

/// Why the step cannot be trusted, if it cannot.
fn health(r: &StepReadout) -> Option<String> {
    // The first quantity that went non-finite, named.
    let all_finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    if !all_finite(r.iso_world_body.translation.vector.as_slice()) {
        return Some(format!(
            "non-finite state: the helicopter's position {:?}",
            r.iso_world_body.translation.vector.as_slice()
        ));
    }
    if !all_finite(r.v_cog_world.as_slice()) {
        return Some(format!(
            "non-finite state: the CoG velocity {:?}",
            r.v_cog_world.as_slice()
        ));
    }
    for (w, name) in r.wheels.iter().zip(["N", "P", "S"]) {
        if !(w.normal.is_finite() && w.gap.is_finite()) {
            return Some(format!(
                "non-finite state: wheel {name}'s normal force {} N, gap {} m",
                w.normal, w.gap
            ));
        }
    }
    let speed = r.v_cog_world.norm();
    if speed > MAX_SPEED_M_S {
        return Some(format!(
            "CoG speed {speed:.1} m/s exceeds {MAX_SPEED_M_S} m/s (blow-up)"
        ));
    }
    for (w, name) in r.wheels.iter().zip(["N", "P", "S"]) {
        if w.gap < -MAX_PENETRATION_M {
            return Some(format!(
                "wheel {name} penetrates the deck by {:.3} m (> {MAX_PENETRATION_M} m)",
                -w.gap
            ));
        }
    }
    None
}

#[cfg(test)]
mod size_tests {
    /// The steps bound of `scenario::defaults::limits::STEPS` counts on a sample of at most 1152 bytes (1080 today).
    #[test]
    fn a_sample_is_at_most_1152_bytes() {
        let size = std::mem::size_of::<super::Sample>();
        assert!(size <= 1152, "{size} bytes");
    }
}
