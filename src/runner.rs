//! The lockstep runner: at every step the simulation advances and the analytic model is evaluated at the time
//! the step's averaged contact forces belong to (the step midpoint), so the two are compared like for like.

use crate::error::HarnessError;
use crate::hms::deck::{DeckHms, HmsSummary};
use crate::modes::{self, ModeRos};
use crate::outcome::{EpisodeRules, Outcome, OutcomeTracker, Verdict};
use crate::quasi_static::{QuasiStatic, QuasiStaticSample};
use crate::scenario::Scenario;
use helistab_analytic::Reactions;
use helistab_models::HelicopterModel;
use helistab_sim::{OnsetDetector, OnsetEvent, PointForceWorld, Scene, StepReadout};
use nalgebra::{Vector2, Vector3};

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
    /// The deck's HMS display at its latest update (4 Hz; [`crate::hms::deck`]).
    pub hms: Option<crate::hms::HmsRow>,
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

/// How a run went, complete or not. Its samples went to the run's observer as they were computed
/// ([`run_with`]), or are returned beside it ([`run`]).
#[derive(Debug)]
pub struct Run {
    pub onsets: Vec<OnsetEvent>,
    /// Set when the run stopped early; the steps before it were all handed on.
    pub failure: Option<HarnessError>,
    /// Time the simulated helicopter capsized (a lifted wheel, and the CoG past the contact points' axis), s.
    pub capsized_at: Option<f64>,
    /// What the onsets led to ([`crate::outcome`]).
    pub outcome: Outcome,
    /// The deck's HMS quantities over the run ([`crate::hms::deck`]).
    pub hms: Option<HmsSummary>,
    /// Steps computed.
    pub steps: u64,
    /// Steps the scenario asks for (`duration_s` / dt); a run goes past them to decide an open episode.
    pub planned_steps: u64,
}

/// Runs the scenario to its end (and on to the outcome of an onset), to the first failure, or to just after a
/// decisive outcome, keeping every sample: for studies and tests. Outputs are written from [`run_with`], which
/// keeps none.
pub fn run(scenario: &Scenario, model: &HelicopterModel) -> (Run, Vec<Sample>) {
    let mut samples = Vec::new();
    let run = run_with(scenario, model, &mut |s, _| samples.push(*s));
    (run, samples)
}

/// As [`run`], handing each sample to `on_step` as soon as it is computed, with the onsets detected so far (in
/// step order, the step's own included), and keeping none: a run of any length in constant memory.
pub fn run_with(
    scenario: &Scenario,
    model: &HelicopterModel,
    on_step: &mut dyn FnMut(&Sample, &[OnsetEvent]),
) -> Run {
    let motion = scenario.deck_motion.as_ref();
    let analytic = QuasiStatic::new(model, scenario);
    let iso_deck_body = scenario.placement.iso_deck_body();
    let helideck = match scenario.helideck(model) {
        Ok(h) => h,
        Err(e) => {
            return Run {
                onsets: Vec::new(),
                failure: Some(e),
                capsized_at: None,
                outcome: OutcomeTracker::empty(),
                hms: None,
                steps: 0,
                planned_steps: 0,
            }
        }
    };
    let mut scene = Scene::new(
        model,
        &helideck,
        &scenario.placement,
        &motion.state(0.0),
        scenario.mu,
        &scenario.solver,
        scenario.g_world,
    );
    // Tyres and struts start carrying the loads at the start, so a deck already moving (or a rotor already
    // turning) does not set the helicopter rocking.
    let (normal0, in_plane0) = analytic.wheel_loads(0.0);
    let a_z0 = analytic.at(0.0).severity.a_z;
    scene.preload(normal0, in_plane0.f_h_body, in_plane0.m_z_n, a_z0);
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
    .with_slip_wheels(if model.tyres.is_some() { 2 } else { 1 })
    .with_capsize(model.geometry(), scenario.g_world);
    let mut tracker = OutcomeTracker::new(
        model,
        &helideck,
        iso_deck_body.rotation,
        EpisodeRules {
            liftoff_gap_m: o.liftoff_mm * 1e-3,
            unload_n: o.unload_fraction * weight,
            after_onset_s: scenario.after_onset_s,
            settle_s: scenario.agreement.settle_s,
        },
        motion.velocity_jumps(),
    );
    let mut run = Run {
        onsets: Vec::new(),
        failure: None,
        capsized_at: None,
        outcome: OutcomeTracker::empty(),
        hms: None,
        steps: 0,
        planned_steps: n_steps,
    };
    let p_hdc_deck = Vector3::new(helideck.centre_deck.x, helideck.centre_deck.y, 0.0);
    let mut deck_hms = DeckHms::new(
        motion,
        scenario.environment.wind.as_deref(),
        p_hdc_deck,
        scenario.g_world,
        scenario.duration_s,
    );
    let mut stop_at = None;
    // The last step's analytic sample and measured sliding centre: they seed this step's exact sliding analysis.
    let mut previous: Option<(QuasiStaticSample, Option<Vector2<f64>>)> = None;
    for k in 1.. {
        // Past the planned end only while an episode is open, and never past the time it was given.
        if k > n_steps && !tracker.wants_more((k - 1) as f64 * dt) {
            break;
        }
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
        let stop = health(&readout, !tracker.had_onset()).or_else(|| {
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
        let a = analytic.at_after(readout.t_mid, previous.as_ref().map(|(a, _)| a));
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
            previous.and_then(|(_, c)| c),
        );
        previous = Some((a, ros_sim.slide_centre_body));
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
        deck_hms.push(readout.t);
        let sample = Sample {
            sim: readout,
            analytic: a,
            ros_sim,
            aero_world: forces_world,
            air,
            hms: deck_hms.last(),
        };
        if let Some(reason) = non_finite_output(&sample) {
            run.failure = Some(HarnessError::RunFailed {
                t: readout.t,
                step: readout.step,
                reason,
            });
            break;
        }
        run.steps += 1;
        let had_onset = tracker.had_onset();
        if let Verdict::StopAt(t) = tracker.push(&sample, &run.onsets, dt) {
            stop_at = Some(t);
        }
        if !had_onset && tracker.had_onset() {
            scene.enable_outcome_geometry();
        }
        on_step(&sample, &run.onsets);
        if stop_at.is_some_and(|t| readout.t >= t - 0.5 * dt) {
            break;
        }
    }
    run.outcome = tracker.finish(run.steps as f64 * dt);
    run.hms = Some(deck_hms.finish());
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

/// The first non-finite number of what a sample hands on to the outputs (timeseries.csv, the recording) that
/// [`health`] and [`non_finite_model_value`] have not already checked, named: no output holds a NaN or an empty cell
/// for a number. This runs at every step, so the names are put together only when a number is not finite.
fn non_finite_output(s: &Sample) -> Option<String> {
    let mut all_finite = true;
    output_numbers(s, |_, _, v| all_finite &= v.is_finite());
    if all_finite {
        return None;
    }
    let mut first = None;
    output_numbers(s, |what, which, v| {
        if first.is_none() && !v.is_finite() {
            first = Some(format!("non-finite state: {what} {which} ({v})"));
        }
    });
    first
}

/// Hands `visit` each number [`non_finite_output`] checks, with what it belongs to and which it is.
fn output_numbers(s: &Sample, mut visit: impl FnMut(&'static str, &'static str, f64)) {
    let a = &s.analytic;
    let att = &a.attitude;
    for (which, v) in [("roll", att.roll), ("pitch", att.pitch), ("yaw", att.yaw)] {
        visit("the deck", which, v);
    }
    visit("the deck's", "a_z", a.severity.a_z);
    a.p_o_world
        .iter()
        .for_each(|&x| visit("the deck's", "position", x));
    if let Some(air) = &s.air {
        visit("the relative wind", "speed", air.speed);
        visit("the relative wind", "direction", air.beta);
        visit("the main rotor's", "lift", air.lift);
    }
    for (w, name) in s
        .sim
        .wheels
        .iter()
        .zip(["wheel N's", "wheel P's", "wheel S's"])
    {
        for (what, v) in [
            ("friction", &w.friction_deck),
            ("contact point", &w.p_contact_deck),
            ("slip", &w.slip_deck),
        ] {
            v.iter().for_each(|&x| visit(name, what, x));
        }
    }
    let forces = [
        "the drag force",
        "the lift force",
        "the tail-rotor force",
        "the control force",
    ];
    for (f, name) in s.aero_world.iter().zip(forces) {
        f.force_world.iter().for_each(|&x| visit(name, "vector", x));
        f.p_world.iter().for_each(|&x| visit(name, "point", x));
    }
}

/// Why the step cannot be trusted, if it cannot. A wheel through the deck is one reason only `before_onset`: after an
/// onset a wheel may leave the deck's edge and fall.
fn health(r: &StepReadout, before_onset: bool) -> Option<String> {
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
    for (w, name) in r
        .wheels
        .iter()
        .zip(["N", "P", "S"])
        .filter(|_| before_onset)
    {
        // A tyre's deflection is not a penetration.
        let depth = -(w.gap + w.tyre_deflection);
        if depth > MAX_PENETRATION_M {
            return Some(format!(
                "wheel {name} penetrates the deck by {depth:.3} m (> {MAX_PENETRATION_M} m)"
            ));
        }
    }
    None
}
