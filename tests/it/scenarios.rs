//! The shipped reference scenarios beyond the foundation slice, each against a hand derivation.
//!
//! The hand derivations are the closed-form references of `helistab_analytic::references` (each documented and
//! checked there, analytic/tests/references.rs); the numbers they take come from the shipped files: the helicopter
//! (mass, inertia about the CoG, wheels, CoG, force-model frames and parameters) from the URDF and parameters file
//! the scenario names, the deck motion, μ and the wind from the scenario file itself.

use crate::util as common;
use crate::util::repo;

use helistab::summary::Summary;
use helistab_analytic::references;
use helistab_analytic::{Fidelity, STANDARD_GRAVITY};
use helistab_models::forces::rotor_controls::RotorRotation;
use helistab_models::HelicopterModel;
use nalgebra::Vector3;

fn run(name: &str) -> Summary {
    common::summary_of(repo(&format!("scenarios/reference/{name}.toml")))
}

/// A shipped reference scenario's file as a TOML table: the numbers its hand derivation takes.
fn scenario_table(name: &str) -> toml::Table {
    let path = repo(&format!("scenarios/reference/{name}.toml"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    toml::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The value at the dotted `key` of a scenario table, if the file gives it.
fn value<'a>(table: &'a toml::Table, key: &str) -> Option<&'a toml::Value> {
    let mut parts = key.split('.');
    let mut v = table.get(parts.next()?)?;
    for part in parts {
        v = v.as_table()?.get(part)?;
    }
    Some(v)
}

fn as_number(v: &toml::Value, key: &str) -> f64 {
    v.as_float()
        .or_else(|| v.as_integer().map(|i| i as f64))
        .unwrap_or_else(|| panic!("{key} is not a number: {v}"))
}

/// The number at `key`, which the file must give.
fn number(table: &toml::Table, key: &str) -> f64 {
    as_number(value(table, key).unwrap_or_else(|| panic!("no {key}")), key)
}

/// The number at `key`, or the harness's `default` for it when the file leaves it out.
fn number_or(table: &toml::Table, key: &str, default: f64) -> f64 {
    value(table, key).map_or(default, |v| as_number(v, key))
}

fn string<'a>(table: &'a toml::Table, key: &str) -> &'a str {
    value(table, key)
        .and_then(|v| v.as_str())
        .unwrap_or_else(|| panic!("no string {key}"))
}

/// g of a scenario: `gravity_m_s2`, default standard gravity.
fn gravity(table: &toml::Table) -> f64 {
    number_or(table, "gravity_m_s2", STANDARD_GRAVITY)
}

/// The helicopter of a shipped reference scenario, from the URDF and parameters file its `helicopter` and
/// `helicopter_params` keys name (relative to scenarios/reference/), as the harness loads it. Also checks the file
/// has no `[placement]`: N at the deck reference point, heading along the deck, so the references' body frame is
/// the deck frame (x aft, y starboard, z up, origin N).
fn scenario_helicopter(table: &toml::Table) -> HelicopterModel {
    assert!(
        table.get("placement").is_none(),
        "the hand derivations stand the helicopter at N = O, heading along the deck"
    );
    let dir = repo("scenarios/reference");
    let file = |key: &str| value(table, key).map(|v| dir.join(v.as_str().expect(key)));
    let urdf = file("helicopter").expect("helicopter");
    let params = file("helicopter_params");
    HelicopterModel::load(&urdf, params.as_deref())
        .unwrap_or_else(|e| panic!("{}: {e:?}", urdf.display()))
}

fn crossing<'a>(
    list: &'a [helistab::summary::ZeroCrossingJson],
    mode: &str,
    model: &str,
) -> &'a helistab::summary::ZeroCrossingJson {
    list.iter()
        .find(|z| z.mode == mode && z.model == model)
        .unwrap_or_else(|| panic!("{mode} {model} crosses"))
}

#[test]
fn tilt_ramp_slide_slides_in_translation_at_atan_mu() {
    check_tilt_ramp_slide(&run("tilt_ramp_slide"));
}

/// The same slide simulated in the deck frame: its friction sits on the cone (the friction-derived ROS reads
/// +4e-8 there, not below 0), and the saturation floor of the comparison still dates the slide from the friction,
/// within the same 0.02°, before the 1 mm slip.
#[test]
fn tilt_ramp_slide_in_the_deck_frame_dates_the_slide_from_the_friction() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(repo("scenarios/reference/tilt_ramp_slide.toml"))
        .unwrap()
        .replace(
            "../helicopters/",
            &format!("{}/", repo("scenarios/helicopters").display()),
        )
        .replace("[agreement]", "[solver]\ndeck_frame = true\n\n[agreement]");
    let file = dir.path().join("tilt_ramp_slide_deck_frame.toml");
    std::fs::write(&file, text).unwrap();
    check_tilt_ramp_slide(&common::summary_of(file));
}

fn check_tilt_ramp_slide(s: &Summary) {
    // Hand derivation (references::roll_ramp_translational_slide_angle): deck motion alone slides in pure
    // translation when a_h/a_z = μ. The deck turns at ω = 0.5°/s about the x axis through N, so a_h = g·sin φ and
    // a_z = g·cos φ − ω²·CGZ (CGY = 0). μ, ω and g from tilt_ramp_slide.toml (the deck-frame variant above is the
    // same file), CGZ from its URDF.
    let t = scenario_table("tilt_ramp_slide");
    assert_eq!(string(&t, "deck_motion.kind"), "tilt_ramp");
    assert_eq!(string(&t, "deck_motion.axis"), "roll");
    assert!(
        value(&t, "deck_motion.pivot_deck_m").is_none(),
        "the default pivot, N"
    );
    let model = scenario_helicopter(&t);
    let phi = references::roll_ramp_translational_slide_angle(
        model.geometry(),
        number(&t, "mu"),
        number(&t, "deck_motion.rate_deg_s").to_radians(),
        gravity(&t),
    )
    .expect("the tilt ramp slides the reference helicopter")
    .to_degrees();
    let z = crossing(&s.analytic.zero_crossings, "slide_exact", "rigid_body");
    // 1e-7°: the crossing is refined to 1e-9 s (5e-10° of roll).
    assert!(
        (z.deck_roll_deg - phi).abs() < 1e-7,
        "{} vs {phi}",
        z.deck_roll_deg
    );
    // The paper's sliding (translation is one of its modes) crosses at the same instant here.
    assert!(
        (crossing(&s.analytic.zero_crossings, "slide_pivot", "rigid_body").t - z.t).abs() < 1e-8
    );
    // The sim: the measured friction reaches μ·ΣF_R within 0.02° (the foundation's tolerance, same compliance lean).
    let sim = crossing(&s.sim.zero_crossings, "slide_exact", "sim");
    assert!(
        (sim.deck_roll_deg - z.deck_roll_deg).abs() < 0.02,
        "sim slides at {}°",
        sim.deck_roll_deg
    );
    // The 1 mm slip follows the friction saturation (the helicopter must accelerate down the slope first), and
    // nothing tips before the slide.
    let slip = s
        .sim
        .onsets
        .iter()
        .filter(|o| o.kind == "slip")
        .map(|o| o.t)
        .fold(f64::INFINITY, f64::min);
    assert!(
        slip > sim.t && slip < sim.t + 1.0,
        "slip at {slip} s, friction saturates at {} s",
        sim.t
    );
    assert!(!s
        .sim
        .onsets
        .iter()
        .any(|o| o.kind == "unload" && o.t < slip));
    assert!(s.agreement.pass, "{:?}", s.agreement);
}

/// The hand-derived N–S crossing of the dynamic roll, rigid body and point mass (see the test below):
/// references::harmonic_roll_unload_time_ns with the deck motion of dynamic_roll.toml (A = 25°, T = 8 s, the axis
/// through `pivot_deck_m`, 10 m below N) and the mass, the inertia tensor about the CoG (body axes) and the wheels
/// and CoG of its URDF. The crossing of the first starboard-down swing lies in [0.5, 1.5] s.
fn dynamic_roll_crossings() -> (f64, f64) {
    let t = scenario_table("dynamic_roll");
    assert_eq!(string(&t, "deck_motion.kind"), "harmonic");
    assert_eq!(string(&t, "deck_motion.axis"), "roll");
    let model = scenario_helicopter(&t);
    let pivot: Vec<f64> = value(&t, "deck_motion.pivot_deck_m")
        .and_then(|v| v.as_array())
        .expect("deck_motion.pivot_deck_m")
        .iter()
        .map(|v| as_number(v, "deck_motion.pivot_deck_m"))
        .collect();
    let roll = references::HarmonicRoll {
        amplitude: number(&t, "deck_motion.amplitude_deg").to_radians(),
        period_s: number(&t, "deck_motion.period_s"),
        // Deck frame = body frame (no [placement]).
        p_pivot_body: Vector3::new(pivot[0], pivot[1], pivot[2]),
    };
    let unload = |fidelity| {
        references::harmonic_roll_unload_time_ns(
            model.geometry(),
            model.mass,
            &model.inertia_cog_body,
            &roll,
            gravity(&t),
            fidelity,
            (0.5, 1.5),
        )
        .unwrap()
    };
    (unload(Fidelity::RigidBody), unload(Fidelity::PointMass))
}

/// The same dynamic roll simulated in the deck's own frame (a fixed deck, the moving frame's loads on the bodies)
/// at 120 Hz × 1: its unload meets the hand-derived rigid-body crossing within 2 ms, as the kinematic deck does at
/// 960 Hz, and the two simulations agree with each other within 0.5 ms; its measured ROS follows the rigid-body
/// model about N–S within 2e-4 before the onset (the kinematic deck at 960 Hz: 3.8e-4).
#[test]
fn dynamic_roll_in_the_deck_frame_matches_the_kinematic_deck() {
    let (t_rb, _) = dynamic_roll_crossings();
    let world = crossing(&run("dynamic_roll").sim.zero_crossings, "tip_NS", "sim").t;
    let s = run("dynamic_roll_deck_frame");
    let deck = crossing(&s.sim.zero_crossings, "tip_NS", "sim").t;
    eprintln!(
        "unload: deck frame {:+.3} ms, kinematic deck {:+.3} ms from the rigid-body crossing",
        (deck - t_rb) * 1e3,
        (world - t_rb) * 1e3
    );
    // 2 ms: the sim issue's requirement. 0.5 ms between the frames: each is within 0.25 ms of the rigid-body crossing
    // at its step (docs/convergence.md: −0.15 ms and +0.22 ms measured), so 0.5 ms bounds their difference.
    assert!((deck - t_rb).abs() < 0.002, "deck frame {deck} vs {t_rb}");
    assert!(
        (deck - world).abs() < 0.0005,
        "deck frame {deck} vs kinematic deck {world}"
    );
    let tip = s
        .agreement
        .modes
        .iter()
        .find(|m| m.mode == "tip_NS")
        .unwrap();
    // Measured 7.6e-5; the kinematic deck reads 3.8e-4 at 960 Hz: 2e-4 asserts the deck frame does better.
    assert!(tip.ros_max_abs_diff.is_some_and(|d| d < 2e-4), "{:?}", tip);
    assert!(s.agreement.pass, "{:?}", s.agreement);
}

#[test]
fn dynamic_roll_unload_matches_the_rigid_body_model_within_2ms() {
    let s = run("dynamic_roll");
    // Hand derivation of the N–S crossing. φ(t) = A·sin(Ωt) about the deck's forward axis through a pivot 10 m
    // below N; the CoG is h = 11.6 m above the pivot. In the deck frame the CoG accelerates by (0, h·φ̈, −h·φ̇²),
    // so the specific force is f = (0, g·sin φ − h·φ̈, −g·cos φ + h·φ̇²). The rigid-body model adds the moment
    // −I·α; with α = −φ̈ about x (aft) and ω along a principal axis, that is +I_xx·φ̈ about x (I_xx about the CoG:
    // m·f at the CoG carries the rest). Moments about the N–S axis (e = (FR, LY, 0)/L, CGY = 0) give ROS_NS = 0 where
    //   m·LY·CGX·a_z = m·FR·CGZ·f_y − k·I_xx·FR·φ̈,  k = 1 (rigid body) or 0 (point mass)
    // (references::harmonic_roll_moment_ns, which also keeps CGY and products of inertia).
    let (t_rb, t_pm) = dynamic_roll_crossings();
    let z_rb = crossing(&s.analytic.zero_crossings, "tip_NS", "rigid_body");
    let z_pm = crossing(&s.analytic.zero_crossings, "tip_NS", "point_mass");
    // 1e-6 s: the harness refines crossings to 1e-9 s; the hand formula is exact.
    assert!(
        (z_rb.t - t_rb).abs() < 1e-6 && (z_pm.t - t_pm).abs() < 1e-6,
        "{} vs {t_rb}, {} vs {t_pm}",
        z_rb.t,
        z_pm.t
    );
    // The port wheel's simulated unload — its measured reaction reaching zero, i.e. the zero crossing of the ROS
    // from the measured forces (Eq. 16) — within 2 ms of the rigid-body model (sim issue). (The `unload` event
    // fires earlier, at 1 % of m·g.)
    let unload = crossing(&s.sim.zero_crossings, "tip_NS", "sim");
    let dt_rb = unload.t - t_rb;
    let dt_pm = unload.t - t_pm;
    eprintln!(
        "unload {:.5} s: rigid body {t_rb:.5} s ({:+.2} ms), point mass {t_pm:.5} s ({:+.2} ms)",
        unload.t,
        dt_rb * 1e3,
        dt_pm * 1e3
    );
    assert!(
        dt_rb.abs() < 0.002,
        "sim unload {dt_rb:+.4} s from the rigid-body crossing"
    );
    // The paper's point-mass model is measurably further from the simulation than the rigid-body model.
    assert!(dt_pm.abs() > 10.0 * dt_rb.abs());
    assert!(s.agreement.pass, "{:?}", s.agreement);
}

/// `[agreement.point_mass]` on the dynamic roll: that comparison is made against the point-mass model (its
/// hand-derived crossing, k = 0 above), its N–S unload date is the rigid body's sim unload, and the disagreement —
/// the paper's model late by the hand-derived t_pm − t_rb — is recorded as the expected finding; P–S and the slides
/// agree as with the rigid body.
#[test]
fn dynamic_roll_compares_the_point_mass_model_and_finds_it_late() {
    let (t_rb, t_pm) = dynamic_roll_crossings();
    let s = run("dynamic_roll");
    let modes = &s.agreement.modes;
    assert_eq!(modes.len(), 10, "five modes per compared model");
    assert!(modes[..5].iter().all(|m| m.model == "rigid_body"));
    let pm = |mode: &str| {
        modes
            .iter()
            .find(|m| m.model == "point_mass" && m.mode == mode)
            .unwrap_or_else(|| panic!("point_mass {mode}"))
    };
    let ns = pm("tip_NS");
    // 1e-6 s, as in the test above: the harness refines crossings to 1e-9 s; the hand formula is exact.
    assert!(
        (ns.analytic_onset_t.unwrap() - t_pm).abs() < 1e-6,
        "{ns:?} against the hand-derived {t_pm}"
    );
    // The sim's unload is the one compared with the rigid body (within the sim issue's 2 ms of t_rb), so the
    // point mass is late by t_pm − t_rb within those 2 ms.
    let dt = ns.onset_dt_s.unwrap();
    assert!(
        (dt + (t_pm - t_rb)).abs() < 0.002,
        "{dt} against {}",
        t_rb - t_pm
    );
    assert!(t_pm - t_rb > 0.04, "the hand derivation: {t_rb} vs {t_pm}");
    assert!(
        ns.expected_disagreement && ns.pass && ns.reason.is_some(),
        "{ns:?}"
    );
    // The point-mass table's own ros_max_abs (the default, 1e-3: dynamic_roll.toml gives none).
    let tol = helistab::scenario::load(&repo("scenarios/reference/dynamic_roll.toml"))
        .unwrap()
        .agreement
        .compared
        .iter()
        .find(|t| t.model == helistab_analytic::Fidelity::PointMass)
        .expect("dynamic_roll compares the point-mass model")
        .ros_max_abs;
    for mode in ["tip_PS", "slide_pivot", "slide_exact"] {
        let m = pm(mode);
        assert!(
            m.pass && !m.expected_disagreement && m.ros_max_abs_diff.is_some_and(|d| d < tol),
            "{m:?}"
        );
    }
    assert!(s.agreement.pass, "{:?}", s.agreement);
}

#[test]
fn pitch_ramp_lifts_the_nose_about_ps() {
    let s = run("pitch_ramp");
    // Hand derivation: bow-up pitch θ at ω = 0.5°/s about the lateral axis through N. In the deck frame gravity is
    // g·(sin θ, 0, −cos θ) and the CoG, at (CGX, CGZ) = (4, 1.6) m from the axis, accelerates centripetally by
    // −ω²·(4, 0, 1.6); so f = (g·sin θ + 4ω², 0, −g·cos θ + 1.6ω²). About P–S (1 m aft of the CoG) the nose
    // lifts when f_x·CGZ = a_z·(FR − CGX) (references::pitch_ramp_nose_lift_angle). ω and g from pitch_ramp.toml,
    // the body from its URDF.
    let t = scenario_table("pitch_ramp");
    assert_eq!(string(&t, "deck_motion.kind"), "tilt_ramp");
    assert_eq!(string(&t, "deck_motion.axis"), "pitch");
    assert!(
        value(&t, "deck_motion.pivot_deck_m").is_none(),
        "the default pivot, N"
    );
    let model = scenario_helicopter(&t);
    let theta = references::pitch_ramp_nose_lift_angle(
        model.geometry(),
        number(&t, "deck_motion.rate_deg_s").to_radians(),
        gravity(&t),
    )
    .expect("the pitch ramp lifts the nose")
    .to_degrees();
    let z = crossing(&s.analytic.zero_crossings, "tip_PS", "rigid_body");
    assert!(
        (z.deck_pitch_deg - theta).abs() < 1e-7,
        "{} vs {theta}",
        z.deck_pitch_deg
    );
    let sim = crossing(&s.sim.zero_crossings, "tip_PS", "sim");
    // 0.02°, as for the roll ramp.
    assert!(
        (sim.deck_pitch_deg - theta).abs() < 0.02,
        "sim nose lift at {}°",
        sim.deck_pitch_deg
    );
    assert!(s.agreement.pass, "{:?}", s.agreement);
}

#[test]
fn beam_wind_ramp_tips_to_port_at_the_hand_derived_wind_speed() {
    let s = run("beam_wind_ramp");
    // Hand derivation from r × F about the N–P axis (through N and P), level still deck, wind from starboard at
    // U = t − 2 s (body frame: air moving to port, β = 90°): references::beam_wind_tip_speed_np. From
    // reference.urdf/.toml, body frame: CoP (5.0, 0, 1.8), hub (4.0, 0, 3.5) with the mast tilted 5° forward,
    // n = (−sin γ, 0, cos γ); tail-rotor hub (13.0, 0, 2.5). Loads: weight m·g down at the CoG (4, 0, 1.6); lateral
    // drag −½ρ·A_side·R_y·U² at the CoP (Eq. 10–13); lift R_1 along n at the hub (Eq. 14–15: U > U_L = 14 m/s,
    // α_s = 0 abeam); rotor torque −Q·n (counter-clockwise rotor); tail-rotor force (0, Q·cos γ/9, 0) at its hub
    // (9 m behind the mast). The starboard wheel unloads where their moment about the axis vanishes. The numbers:
    // the scenario's URDF frames and parameters file, its [wind] ramp, ρ (`air_density_kg_m3`, default 1.225) and g.
    let t = scenario_table("beam_wind_ramp");
    assert_eq!(string(&t, "deck_motion.kind"), "still");
    assert_eq!(string(&t, "wind.kind"), "ramp");
    assert_eq!(
        number(&t, "wind.from_deg"),
        90.0,
        "a beam wind from starboard"
    );
    // MPOG at speed with the controls central: the rotors table says nothing but the state.
    assert_eq!(string(&t, "rotors.state"), "mpog");
    assert_eq!(
        value(&t, "rotors")
            .and_then(|v| v.as_table())
            .map(|r| r.len()),
        Some(1)
    );
    let model = scenario_helicopter(&t);
    let aero = model
        .aero
        .as_ref()
        .expect("the scenario's parameters file gives the force models");
    let frame = |p: Option<Vector3<f64>>, link: &str| {
        p.unwrap_or_else(|| panic!("the URDF has no {link} frame"))
    };
    let wind = references::BeamWind {
        air_density: number_or(&t, "air_density_kg_m3", 1.225),
        a_side: aero.drag.a_side,
        r_y: aero.drag.r_y,
        p_cop_body: frame(model.frames.p_cop_body, "centre_of_pressure"),
        lift_l_u: aero.lift.l_u,
        lift_l_alpha: aero.lift.l_alpha,
        lift_r_0: aero.lift.r_0,
        lift_r_1: aero.lift.r_1,
        p_hub_body: frame(model.frames.p_hub_body, "main_rotor_hub"),
        n_mast_body: frame(model.frames.n_mast_body, "main_rotor_hub"),
        rotor_torque: aero.rotor.torque,
        counter_clockwise: aero.rotor.rotation == RotorRotation::CounterClockwise,
        p_tail_rotor_body: frame(model.frames.p_tail_rotor_body, "tail_rotor_hub"),
    };
    let u_tip = references::beam_wind_tip_speed_np(
        model.geometry(),
        model.mass,
        gravity(&t),
        &wind,
        (15.0, 60.0),
    )
    .unwrap();
    // The ramp: `speed_m_s` until `start_s`, then rising at `rate_m_s2` (0, 2 s and 1 m/s²: t = 2 s + U·1 s²/m).
    let t_tip = number(&t, "wind.start_s")
        + (u_tip - number(&t, "wind.speed_m_s")) / number(&t, "wind.rate_m_s2");
    let z = crossing(&s.analytic.zero_crossings, "tip_NP", "rigid_body");
    // 1e-6 s: the harness refines crossings to 1e-9 s; the hand sum is exact.
    assert!(
        (z.t - t_tip).abs() < 1e-6,
        "analytic tips at {} s, hand {t_tip} s",
        z.t
    );
    // The sim (forces at its actual attitude) unloads the starboard wheel within 20 ms (0.02 m/s of wind).
    let sim = crossing(&s.sim.zero_crossings, "tip_NP", "sim");
    assert!(
        (sim.t - z.t).abs() < 0.02,
        "sim {} s vs analytic {} s",
        sim.t,
        z.t
    );
    assert!(s.agreement.pass, "{:?}", s.agreement);
}

/// A run hands every step to its observer once and in order, with the onsets detected so far (each a prefix of
/// the run's own list, the last the whole of it), also when it stops before its planned end: this one stops 0.5 s
/// after it has tipped over.
#[test]
fn a_run_that_stops_early_hands_out_every_step_once_in_order() {
    let scenario =
        helistab::scenario::load(&repo("scenarios/reference/dynamic_roll_deck_frame.toml"))
            .unwrap();
    let model = scenario.helicopter().unwrap();
    let (mut steps, mut known) = (Vec::new(), Vec::new());
    let run = helistab::runner::run_with(&scenario, &model, &mut |s, onsets| {
        steps.push(s.sim.step);
        known.push(onsets.to_vec());
    });
    let planned = (scenario.duration_s / scenario.solver.dt).round() as u64;
    let n = run.steps;
    assert!(
        run.capsized_at.is_some() && n < planned && run.planned_steps == planned,
        "{n} of {planned} steps"
    );
    assert_eq!(steps, (1..=n).collect::<Vec<_>>());
    assert_eq!(known.last().unwrap(), &run.onsets);
    for (k, so_far) in known.iter().enumerate() {
        assert_eq!(so_far[..], run.onsets[..so_far.len()], "step {}", k + 1);
        assert!(
            so_far.iter().all(|e| e.step <= k as u64 + 1),
            "step {}",
            k + 1
        );
    }
    assert!(known.windows(2).all(|w| w[0].len() <= w[1].len()));
}

/// A run of a shipped scenario in process, kept whole: its scenario, helicopter, samples and summary (no files).
struct Kept {
    scenario: helistab::scenario::Scenario,
    model: helistab_models::HelicopterModel,
    samples: Vec<helistab::runner::Sample>,
    summary: Summary,
}

fn run_kept(path: &str) -> Kept {
    let scenario = helistab::scenario::load(&repo(&format!("scenarios/{path}.toml"))).unwrap();
    let model = scenario.helicopter().unwrap();
    let (_, samples, summary) = crate::util::run_in_process(&scenario, &model);
    Kept {
        scenario,
        model,
        samples,
        summary,
    }
}

/// The rigid-body ROS of `mode` at every sample: (t, ROS), at the time the analytic model is evaluated for the
/// step (its midpoint, as timeseries.csv's `t_mid_s`).
fn rigid_body_ros(samples: &[helistab::runner::Sample], mode: helistab::Mode) -> Vec<(f64, f64)> {
    samples
        .iter()
        .filter_map(|s| {
            s.analytic.ros[helistab_analytic::Fidelity::RigidBody as usize]
                .get(mode)
                .map(|r| (s.sim.t_mid, r))
        })
        .collect()
}

fn capsizes(s: &Summary) -> bool {
    s.sim.onsets.iter().any(|o| o.kind == "capsize")
}

/// The "brief ROS < 0 without a roll-over" (gusts.toml): a gust takes the rigid-body N–P ROS below zero
/// and it comes back above zero well within a second (the gusts vary over tens of seconds); the sim's onset meets
/// the analytic crossing within the file's own onset_time_s; and the helicopter does not roll over (no capsize,
/// the run goes to its end).
#[test]
fn gusts_dip_below_zero_without_a_roll_over() {
    let k = run_kept("reference/gusts");
    let s = &k.summary;
    assert!(
        !capsizes(s) && s.capsized_at_s.is_none(),
        "{:?}",
        s.sim.onsets
    );
    let planned = (k.scenario.duration_s / k.scenario.solver.dt).round() as u64;
    assert!(
        s.completed && s.steps == planned,
        "{} of {planned}",
        s.steps
    );
    let z = crossing(&s.analytic.zero_crossings, "tip_NP", "rigid_body");
    let sim = crossing(&s.sim.zero_crossings, "tip_NP", "sim");
    let tol = k.scenario.agreement.compared[0].onset_time_s;
    assert!(
        (sim.t - z.t).abs() <= tol,
        "sim {} vs {} (±{tol})",
        sim.t,
        z.t
    );
    // The dip: the samples from the crossing on while the ROS stays below zero.
    let dip: Vec<(f64, f64)> = rigid_body_ros(
        &k.samples,
        helistab::Mode::Tip(helistab_analytic::TipAxis::NP),
    )
    .into_iter()
    .skip_while(|(t, _)| *t < z.t)
    .take_while(|(_, r)| *r < 0.0)
    .collect();
    let duration = dip.last().unwrap().0 - z.t;
    let lowest = dip.iter().map(|d| d.1).fold(f64::INFINITY, f64::min);
    assert!(
        lowest < 0.0 && duration < 1.0,
        "below zero for {duration} s, down to {lowest}"
    );
}

/// The "with a roll-over" (gusts_rollover.toml: the same gusts 2 m/s stronger): the rigid-body N–P ROS
/// crosses zero, the sim's onset meets it within the file's onset_time_s, and then, in this order, a wheel lifts
/// off, the helicopter slides as it rolls, it capsizes once and then tips over; the run ends OUTCOME_MARGIN_S
/// after that.
#[test]
fn gusts_rollover_capsizes() {
    let s = run("gusts_rollover");
    let dt = s.dt_s;
    let capsize: Vec<_> = s
        .sim
        .onsets
        .iter()
        .filter(|o| o.kind == "capsize")
        .collect();
    assert_eq!(capsize.len(), 1, "{:?}", s.sim.onsets);
    let t_capsize = capsize[0].t;
    assert_eq!(s.capsized_at_s, Some(t_capsize));
    // It tips over about N–P after the capsize (the CoG past the contact points comes before the CoG past the
    // sphere centres), and the last step is the outcome's plus the margin, within a step (and rounding) of it.
    let o = &s.outcome;
    assert_eq!(
        o.kind,
        Some(helistab::outcome::OutcomeKind::TippedOver),
        "{o:?}"
    );
    assert_eq!(o.axis.as_deref(), Some("NP"));
    let t_out = o.t_s.unwrap();
    assert!(
        t_out > t_capsize,
        "tipped over at {t_out} s, capsized at {t_capsize} s"
    );
    let end = s.steps as f64 * dt;
    let margin = helistab::outcome::OUTCOME_MARGIN_S;
    assert!(
        (-0.5 * dt..=dt * (1.0 + 1e-6)).contains(&(end - (t_out + margin))),
        "ends at {end} s, tipped over at {t_out} s"
    );
    let z = crossing(&s.analytic.zero_crossings, "tip_NP", "rigid_body");
    let sim = crossing(&s.sim.zero_crossings, "tip_NP", "sim");
    let tol = helistab::scenario::load(&repo("scenarios/reference/gusts_rollover.toml"))
        .unwrap()
        .agreement
        .compared[0]
        .onset_time_s;
    assert!(
        (sim.t - z.t).abs() <= tol,
        "sim {} vs {} (±{tol})",
        sim.t,
        z.t
    );
    let first = |kind: &str| {
        s.sim
            .onsets
            .iter()
            .filter(|o| o.kind == kind)
            .map(|o| o.t)
            .fold(f64::INFINITY, f64::min)
    };
    let liftoff = first("liftoff");
    assert!(
        z.t < liftoff,
        "lift-off at {liftoff} s, crossing at {} s",
        z.t
    );
    let slip = first("slip");
    assert!(liftoff < slip && slip < t_capsize, "slips at {slip} s");
    assert!(s.agreement.pass, "{:?}", s.agreement);
}

/// west_navion_like.toml's finding: neither the analytic model nor the simulation tips or slides within its
/// 13 minutes, against the accident's roll-over at ≈ 12 min; every rigid-body ROS stays positive throughout.
#[test]
fn west_navion_like_never_tips() {
    let k = run_kept("as332l2/west_navion_like");
    let s = &k.summary;
    assert!(s.completed && !capsizes(s) && s.capsized_at_s.is_none());
    assert!(
        s.analytic.zero_crossings.is_empty(),
        "no zero crossing, tipping or sliding: {:?}",
        s.analytic.zero_crossings
    );
    assert!(
        s.sim.zero_crossings.is_empty(),
        "{:?}",
        s.sim.zero_crossings
    );
    assert!(
        !s.sim
            .onsets
            .iter()
            .any(|o| ["unload", "liftoff", "slip", "capsize"].contains(&o.kind.as_str())),
        "{:?}",
        s.sim.onsets
    );
    for mode in helistab::Mode::ALL {
        let ros = rigid_body_ros(&k.samples, mode);
        assert_eq!(ros.len() as u64, s.steps, "{mode:?} defined throughout");
        let min = ros.iter().map(|r| r.1).fold(f64::INFINITY, f64::min);
        assert!(min > 0.0, "{mode:?}: min {min}");
    }
    assert!(
        s.duration_s >= 12.0 * 60.0,
        "covers the accident's timeline"
    );
}

/// heave_sway.toml's finding: the point-mass ROS, a function of MMS and θ_h alone, crosses later than the rigid
/// body's, by more than the file's onset_time_s, at an MMS exact by hand: the deck only rolls, heaves and sways, so
/// the in-plane force is lateral, and the point mass tips about N–S where MMS = (LY·CGX − FR·CGY)/(FR·CGZ) =
/// 1.22·4/(5·1.6) = 0.61 (the tangent of tilt_ramp_tip's static limit, 31.383°); 1e-6 for it (the crossing is
/// refined to 1e-9 s). The rigid body tips at a lower MMS, and the sim's unload meets it within onset_time_s.
#[test]
fn heave_sway_point_mass_tips_later_than_the_rigid_body_at_the_hand_mms() {
    let k = run_kept("reference/heave_sway");
    let s = &k.summary;
    let rb = crossing(&s.analytic.zero_crossings, "tip_NS", "rigid_body");
    let pm = crossing(&s.analytic.zero_crossings, "tip_NS", "point_mass");
    let later = pm.t - rb.t;
    let tol = k.scenario.agreement.compared[0].onset_time_s;
    assert!(later > tol, "{later} s later (onset_time_s {tol})");
    let analytic = helistab::QuasiStatic::new(&k.model, &k.scenario);
    let at_pm = analytic.at(pm.t).severity;
    assert!(
        pm.deck_pitch_deg == 0.0 && at_pm.a_x.abs() < 1e-9,
        "{at_pm:?}"
    );
    // (LY·CGX − FR·CGY)/(FR·CGZ) of the scenario's helicopter, as the harness loaded it from the URDF.
    let geometry = k.model.geometry();
    let hand = (geometry.ly() * geometry.cgx() - geometry.fr() * geometry.cgy())
        / (geometry.fr() * geometry.cgz());
    assert!((at_pm.mms - hand).abs() < 1e-6, "{} vs {hand}", at_pm.mms);
    assert!((31.383f64.to_radians().tan() - hand).abs() < 1e-4);
    let at_rb = analytic.at(rb.t).severity;
    // The rigid body tips at a lower MMS than any point mass would (its inertia moment adds to the tipping one).
    assert!(at_rb.mms < hand, "{} vs {hand}", at_rb.mms);
    let sim = crossing(&s.sim.zero_crossings, "tip_NS", "sim");
    assert!((sim.t - rb.t).abs() <= tol, "sim {} vs {}", sim.t, rb.t);
    assert!(s.agreement.pass, "{:?}", s.agreement);
}

/// The comparison is made while the run goes on, keeping no sample (`Comparator`): its maxima of
/// |ROS_sim − ROS_analytic| must be those of a pass over all the samples once the run is over — every sample
/// outside the settling windows that ended before the first onset on either side (a settled simulated onset, a
/// capsize even inside a settling window, a sim crossing, or the compared model's own crossing), recomputed here
/// from the whole run. Scenarios with unloads,
/// slips and a settling window after a deck-velocity jump.
#[test]
fn the_streamed_comparison_is_that_of_all_the_samples() {
    for path in [
        "reference/dynamic_roll",
        "reference/tilt_ramp_slide",
        "reference/gusts",
        "reference/heave_sway",
    ] {
        let scenario = helistab::scenario::load(&repo(&format!("scenarios/{path}.toml"))).unwrap();
        let model = scenario.helicopter().unwrap();
        let (run, samples) = helistab::runner::run(&scenario, &model);
        let analytic = helistab::QuasiStatic::new(&model, &scenario);
        let motion = scenario.deck_motion.as_ref();
        let cmp = helistab::compare(&run, &samples, &analytic, motion, &scenario.agreement);
        let settle = scenario.agreement.settle_s;
        let mut starts = motion.velocity_jumps();
        starts.push(0.0);
        let settled = |t: f64| starts.iter().all(|&s| !(t >= s && t < s + settle));
        let mut compared = 0;
        for m in &cmp.modes {
            let t_first = run
                .onsets
                .iter()
                .filter(|e| settled(e.t) || e.kind == helistab_sim::OnsetKind::Capsize)
                .map(|e| e.t)
                .chain(cmp.sim_crossings.iter().map(|z| z.t))
                .chain(
                    cmp.zero_crossings
                        .iter()
                        .filter(|z| z.fidelity == m.model)
                        .map(|z| z.t),
                )
                .fold(f64::INFINITY, f64::min);
            let window: Vec<_> = samples
                .iter()
                .filter(|s| settled(s.sim.t_mid) && s.sim.t < t_first)
                .collect();
            let max = window
                .iter()
                .filter_map(|s| {
                    let analytic = s.analytic.ros[m.model as usize].get(m.mode)?;
                    Some((s.ros_sim.get(m.mode)? - analytic).abs())
                })
                .fold(0.0, f64::max);
            // Every shipped scenario stands on its wheels when comparing begins: the maximum is defined.
            assert_eq!(
                m.ros_max_abs_diff,
                Some(max),
                "{path} {} {}",
                m.mode.name(),
                m.model.name()
            );
            compared += usize::from(window.len() < samples.len());
        }
        assert!(compared > 0, "{path}: the window ends before the run");
    }
}
