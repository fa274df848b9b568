//! The shipped reference scenarios beyond the foundation slice, each against a hand derivation.

mod common;

use helistab::summary::Summary;
use std::path::{Path, PathBuf};

fn repo(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

fn run(name: &str) -> Summary {
    common::summary_of(repo(&format!("scenarios/reference/{name}.toml")))
}

fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    assert!(f(lo) * f(hi) < 0.0, "no sign change in the bracket");
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(lo) * f(mid) <= 0.0 {
            hi = mid
        } else {
            lo = mid
        }
    }
    lo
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
    // Hand derivation: deck motion alone slides in pure translation when a_h/a_z = μ. The deck turns at
    // ω = 0.5°/s about the x axis through N, so a_h = g·sin φ and a_z = g·cos φ − ω²·CGZ.
    let (g, w, cgz, mu) = (
        helistab_analytic::STANDARD_GRAVITY,
        0.5f64.to_radians(),
        1.6,
        0.30,
    );
    let phi = bisect(|p| g * p.sin() - mu * (g * p.cos() - w * w * cgz), 0.2, 0.4).to_degrees();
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

/// The hand-derived N–S crossing of the dynamic roll, rigid body and point mass (see the test below).
fn dynamic_roll_crossings() -> (f64, f64) {
    let (g, a, om, h) = (
        helistab_analytic::STANDARD_GRAVITY,
        25f64.to_radians(),
        std::f64::consts::TAU / 8.0,
        11.6,
    );
    let (m, fr, ly, cgx, cgz, ixx) = (5000.0, 5.0, 1.22, 4.0, 1.6, 8000.0);
    let residual = |t: f64, k: f64| {
        let (phi, dphi, ddphi) = (
            a * (om * t).sin(),
            a * om * (om * t).cos(),
            -a * om * om * (om * t).sin(),
        );
        let f_y = g * phi.sin() - h * ddphi;
        let a_z = g * phi.cos() - h * dphi * dphi;
        m * ly * cgx * a_z - m * fr * cgz * f_y + k * ixx * fr * ddphi
    };
    (
        bisect(|t| residual(t, 1.0), 0.5, 1.5),
        bisect(|t| residual(t, 0.0), 0.5, 1.5),
    )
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
    assert!(tip.ros_max_abs_diff < 2e-4, "{:?}", tip);
    assert!(s.agreement.pass, "{:?}", s.agreement);
}

#[test]
fn dynamic_roll_unload_matches_the_rigid_body_model_within_2ms() {
    let s = run("dynamic_roll");
    // Hand derivation of the N–S crossing. φ(t) = A·sin(Ωt) about the deck's forward axis through a pivot 10 m
    // below N; the CoG is h = 11.6 m above the pivot. In the deck frame the CoG accelerates by (0, h·φ̈, −h·φ̇²),
    // so the specific force is f = (0, g·sin φ − h·φ̈, −g·cos φ + h·φ̇²). The rigid-body model adds the moment
    // −I·α; with α = −φ̈ about x (aft) and ω along a principal axis, that is +I_xx·φ̈ about x. Moments about the
    // N–S axis (e = (FR, LY, 0)/L, CGY = 0) give ROS_NS = 0 where
    //   m·LY·CGX·a_z = m·FR·CGZ·f_y − k·I_xx·FR·φ̈,  k = 1 (rigid body) or 0 (point mass).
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
        .point_mass
        .expect("dynamic_roll compares the point-mass model")
        .ros_max_abs;
    for mode in ["tip_PS", "slide_pivot", "slide_exact"] {
        let m = pm(mode);
        assert!(
            m.pass && !m.expected_disagreement && m.ros_max_abs_diff < tol,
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
    // lifts when f_x·CGZ = a_z·(FR − CGX).
    let (g, w) = (helistab_analytic::STANDARD_GRAVITY, 0.5f64.to_radians());
    let theta = bisect(
        |t| (g * t.sin() + 4.0 * w * w) * 1.6 - (g * t.cos() - 1.6 * w * w) * 1.0,
        0.4,
        0.7,
    )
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
    // Hand derivation from r × F about the N–P axis (through N along (FR, −LY)), level still deck, wind from
    // starboard at U = t − 2 s (body frame: air moving to port, β = 90°). From reference.urdf/.toml, body frame:
    // CoP (5.0, 0, 1.8), hub (4.0, 0, 3.5) with the mast tilted 5° forward, n = (−sin γ, 0, cos γ); tail-rotor hub
    // (13.0, 0, 2.5). Loads: weight m·g down at the CoG (4, 0, 1.6); lateral drag −½ρ·A_side·R_y·U² at the CoP;
    // lift R_1 along n at the hub (U > U_L = 14 m/s, α_s = 0 abeam); rotor torque −Q·n (counter-clockwise rotor);
    // tail-rotor force (0, Q·cos γ/9, 0) at its hub (9 m behind the mast). The starboard wheel unloads where their
    // moment about the axis vanishes.
    use nalgebra::Vector3;
    let (g, m, rho, a_side, r_y, r_1, q) = (
        helistab_analytic::STANDARD_GRAVITY,
        5000.0,
        1.225,
        30.0,
        1.0,
        11767.98,
        20000.0,
    );
    let gamma = 5f64.to_radians();
    let n = Vector3::new(-gamma.sin(), 0.0, gamma.cos());
    let axis = Vector3::new(5.0, -1.22, 0.0).normalize();
    let moment = |u: f64| {
        let loads = [
            (Vector3::new(4.0, 0.0, 1.6), Vector3::new(0.0, 0.0, -m * g)),
            (
                Vector3::new(5.0, 0.0, 1.8),
                Vector3::new(0.0, -0.5 * rho * a_side * r_y * u * u, 0.0),
            ),
            (Vector3::new(4.0, 0.0, 3.5), n * r_1),
            (
                Vector3::new(13.0, 0.0, 2.5),
                Vector3::new(0.0, q * gamma.cos() / 9.0, 0.0),
            ),
        ];
        let m_n: Vector3<f64> = loads.iter().map(|(r, f)| r.cross(f)).sum::<Vector3<f64>>() - n * q;
        axis.dot(&m_n)
    };
    let u_tip = bisect(moment, 15.0, 60.0);
    let z = crossing(&s.analytic.zero_crossings, "tip_NP", "rigid_body");
    // 1e-6 s: the harness refines crossings to 1e-9 s; the hand sum is exact.
    assert!(
        (z.t - (2.0 + u_tip)).abs() < 1e-6,
        "analytic tips at {} s, hand {} s",
        z.t,
        2.0 + u_tip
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

/// A run hands every step to its observer once and in order, in segments of the length asked for and a shorter
/// last one, also when it stops before its planned end: this one stops 0.5 s after its capsize.
#[test]
fn a_run_that_stops_early_hands_out_every_step_once_in_order() {
    let scenario =
        helistab::scenario::load(&repo("scenarios/reference/dynamic_roll_deck_frame.toml"))
            .unwrap();
    let model = helistab::run_command::helicopter_of(&scenario).unwrap();
    let (mut lengths, mut steps) = (Vec::new(), Vec::new());
    let run = helistab::runner::run_observed(&scenario, &model, 100, &mut |segment| {
        lengths.push(segment.len());
        steps.extend(segment.iter().map(|s| s.sim.step));
    });
    let planned = (scenario.duration_s / scenario.solver.dt).round() as u64;
    let n = run.samples.len() as u64;
    assert!(
        run.capsized_at.is_some() && n < planned,
        "{n} of {planned} steps"
    );
    assert_eq!(steps, (1..=n).collect::<Vec<_>>());
    let kept: Vec<u64> = run.samples.iter().map(|s| s.sim.step).collect();
    assert_eq!(kept, steps);
    let (last, full) = lengths.split_last().unwrap();
    assert!(
        full.iter().all(|&l| l == 100) && (1..=100).contains(last),
        "{lengths:?}"
    );
}

/// A run of a shipped scenario in process, kept whole: its scenario, helicopter, samples and summary (no files).
struct Kept {
    scenario: helistab::scenario::Scenario,
    model: helistab_models::HelicopterModel,
    run: helistab::runner::Run,
    summary: Summary,
}

fn run_kept(path: &str) -> Kept {
    let scenario = helistab::scenario::load(&repo(&format!("scenarios/{path}.toml"))).unwrap();
    let model = helistab::run_command::helicopter_of(&scenario).unwrap();
    let run = helistab::runner::run(&scenario, &model);
    assert!(run.failure.is_none(), "{:?}", run.failure);
    let analytic = helistab::quasi_static::QuasiStatic::new(&model, &scenario);
    let cmp = helistab::comparison::compare(
        &run,
        &analytic,
        scenario.deck_motion.as_ref(),
        &scenario.agreement,
    );
    let summary = helistab::summary::build(&scenario, &model, &run, &cmp);
    Kept {
        scenario,
        model,
        run,
        summary,
    }
}

/// The rigid-body ROS of `mode` at every sample: (t, ROS), at the time the analytic model is evaluated for the
/// step (its midpoint, as timeseries.csv's `t_mid_s`).
fn rigid_body_ros(run: &helistab::runner::Run, mode: helistab::modes::Mode) -> Vec<(f64, f64)> {
    run.samples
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
    let tol = k.scenario.agreement.onset_time_s;
    assert!(
        (sim.t - z.t).abs() <= tol,
        "sim {} vs {} (±{tol})",
        sim.t,
        z.t
    );
    // The dip: the samples from the crossing on while the ROS stays below zero.
    let dip: Vec<(f64, f64)> = rigid_body_ros(
        &k.run,
        helistab::modes::Mode::Tip(helistab_analytic::TipAxis::NP),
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
/// off, the helicopter slides as it rolls, and it capsizes once; the run ends CAPSIZE_MARGIN_S later.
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
    // The last step is the first at or after capsize + the margin, within a step (and rounding) of it.
    let end = s.steps as f64 * dt;
    let margin = helistab::runner::CAPSIZE_MARGIN_S;
    assert!(
        (0.0..=dt * (1.0 + 1e-6)).contains(&(end - (t_capsize + margin))),
        "ends at {end} s, capsized at {t_capsize} s"
    );
    let z = crossing(&s.analytic.zero_crossings, "tip_NP", "rigid_body");
    let sim = crossing(&s.sim.zero_crossings, "tip_NP", "sim");
    let tol = helistab::scenario::load(&repo("scenarios/reference/gusts_rollover.toml"))
        .unwrap()
        .agreement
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
            .any(|o| ["unload", "liftoff", "slip", "capsize"].contains(&o.kind)),
        "{:?}",
        s.sim.onsets
    );
    for mode in helistab::modes::Mode::ALL {
        let ros = rigid_body_ros(&k.run, mode);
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
    let tol = k.scenario.agreement.onset_time_s;
    assert!(later > tol, "{later} s later (onset_time_s {tol})");
    let analytic = helistab::quasi_static::QuasiStatic::new(&k.model, &k.scenario);
    let at_pm = analytic.at(pm.t).severity;
    assert!(
        pm.deck_pitch_deg == 0.0 && at_pm.a_x.abs() < 1e-9,
        "{at_pm:?}"
    );
    let hand = 1.22 * 4.0 / (5.0 * 1.6);
    assert!((at_pm.mms - hand).abs() < 1e-6, "{} vs {hand}", at_pm.mms);
    assert!((31.383f64.to_radians().tan() - hand).abs() < 1e-4);
    let at_rb = analytic.at(rb.t).severity;
    // The rigid body tips at a lower MMS than any point mass would (its inertia moment adds to the tipping one).
    assert!(at_rb.mms < hand, "{} vs {hand}", at_rb.mms);
    let sim = crossing(&s.sim.zero_crossings, "tip_NS", "sim");
    assert!((sim.t - rb.t).abs() <= tol, "sim {} vs {}", sim.t, rb.t);
    assert!(s.agreement.pass, "{:?}", s.agreement);
}
