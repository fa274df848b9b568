//! The dynamic roll over the quasi-static validity study's fast decks: periods 4–20 s, roll axes 0–20 m below the
//! deck. Per point and solver formulation: the ROS residual against the rigid-body model before the onset, the
//! step-to-step alternation ("chatter") of the unloading port wheel's normal force, and the onset error; then the
//! experiments that tell their causes apart (the kinematic deck's reading time, its substeps, the deck frame's
//! substeps, the points where the force alternates).
//!
//! | quantity | meaning | unit |
//! |---|---|---|
//! | residual | max \|ROS_sim − ROS_rigid_body\| over the three tipping modes, from `SETTLE_S` to the first onset on either side (the window of `helistab::compare`) | – |
//! | residual at the step start | the same with the model evaluated at t_mid − dt/2 | – |
//! | half-step change | max \|ROS_rb(t_mid) − ROS_rb(t_mid − dt/2)\| = (dt/2)·\|dROS/dt\| | – |
//! | chatter | RMS of ¼·(e[k+1] − 2·e[k] + e[k−1]), e = F_P,sim − F_P,rigid body, over the window's second half | N |
//! | onset | sim − rigid-body port-wheel unload time (tip_NS) | ms |

use helistab::{runner, scenario, Mode, QuasiStatic};
use helistab_analytic::{Fidelity, TipAxis, Wheel};
use helistab_models::{AngleProfile, HelicopterModel, SingleAxisRotation};
use nalgebra::{Unit, Vector3};
use std::path::Path;

/// The heading in `convergence_reading.md` where the fast-deck reading begins.
pub const READING_HEADING: &str = "## Reading the fast-deck tables";

/// Motion periods (s) and roll-axis depths below the deck surface (m) of the grid: the validity study's span.
const PERIODS_S: [f64; 5] = [4.0, 6.0, 8.0, 12.0, 20.0];
const DEPTHS_M: [f64; 4] = [0.0, 5.0, 10.0, 20.0];
/// Each point's amplitude puts the rigid-body model's port-wheel unload (tip_NS) at this fraction of the period,
/// 60° into the first starboard-down swing: every point unloads at the same phase, with the deck at 0.87 of its
/// peak angular acceleration, and at least 0.67 s after the start.
const UNLOAD_PHASE: f64 = 1.0 / 6.0;
/// ROS is not compared for this long after the start, s (the validity study's `settle_s`): the contacts'
/// start-up alternation (hundreds of N in the first 25 ms) has decayed below 1 N by then.
const SETTLE_S: f64 = 0.1;
/// Simulated time after the rigid-body unload, s.
const AFTER_UNLOAD_S: f64 = 0.1;
/// A chatter above this is a step-to-step alternation, N: 5e-5 of ROS on the reference's port wheel (5 % of the
/// scenarios' `ros_max_abs`); converged runs read ≤ 0.1 N, the alternations found read ≥ 3 N.
const CHATTER_LIMIT_N: f64 = 1.0;

/// A solver formulation: the kinematic deck or the deck frame (`deck_frame`), step rate and iterations (substeps).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Formulation {
    deck_frame: bool,
    hz: f64,
    iterations: usize,
}

const fn kin(hz: f64, iterations: usize) -> Formulation {
    Formulation {
        deck_frame: false,
        hz,
        iterations,
    }
}

const fn frame(hz: f64, iterations: usize) -> Formulation {
    Formulation {
        deck_frame: true,
        hz,
        iterations,
    }
}

impl Formulation {
    fn label(&self) -> String {
        let f = if self.deck_frame { "frame" } else { "kin." };
        format!("{f} {:.0}×{}", self.hz, self.iterations)
    }
}

/// The grid tables' formulations: the kinematic deck at the tilt ramp's 240 Hz × 4 and with one substep from 960
/// to 3840 Hz; the deck frame with one substep from 120 to 480 Hz, and at 240 Hz with 2 and 4.
const MAIN: [Formulation; 9] = [
    kin(240.0, 4),
    kin(960.0, 1),
    kin(1920.0, 1),
    kin(3840.0, 1),
    frame(120.0, 1),
    frame(240.0, 1),
    frame(480.0, 1),
    frame(240.0, 2),
    frame(240.0, 4),
];
/// The kinematic deck with one substep (the reading-time table).
const KIN_ONE_SUBSTEP: [Formulation; 5] = [
    kin(240.0, 1),
    kin(480.0, 1),
    kin(960.0, 1),
    kin(1920.0, 1),
    kin(3840.0, 1),
];
/// The kinematic deck at two substeps, 1/960 s and 1/1920 s, each reached with one step and with several.
const KIN_SAME_SUBSTEP: [Formulation; 5] = [
    kin(240.0, 4),
    kin(480.0, 2),
    kin(960.0, 1),
    kin(960.0, 2),
    kin(1920.0, 1),
];
/// The deck frame, one substep against several.
const FRAME_SUBSTEPS: [Formulation; 8] = [
    frame(120.0, 1),
    frame(240.0, 1),
    frame(480.0, 1),
    frame(960.0, 1),
    frame(120.0, 2),
    frame(240.0, 2),
    frame(120.0, 4),
    frame(240.0, 4),
];
/// Amplitudes of `reference/dynamic_roll` (T = 8 s, d = 10 m) whose unloads fall at different phases of a 120 Hz
/// step, °; and the deck-frame formulations compared there.
const ONSET_SCAN_DEG: [f64; 7] = [24.96, 24.98, 25.0, 25.02, 25.04, 25.06, 25.08];
const ONSET_SCAN_FORMULATIONS: [Formulation; 5] = [
    frame(120.0, 1),
    frame(120.0, 2),
    frame(120.0, 4),
    frame(240.0, 2),
    frame(240.0, 4),
];
/// The formulations compared where the port wheel's force alternates.
const CHATTER_FORMULATIONS: [Formulation; 5] = [
    kin(960.0, 1),
    kin(1920.0, 1),
    kin(3840.0, 1),
    frame(240.0, 1),
    frame(240.0, 4),
];
/// The quasi-static validity study (`scenarios/sweeps/quasi_static_validity.toml`): its base, its grid, and the
/// formulations its 240 points are re-run in.
const STUDY_BASE: &str = "scenarios/sweeps/bases/harmonic_deck.toml";
const STUDY_PERIODS_S: [f64; 6] = [4.0, 6.0, 8.0, 12.0, 16.0, 20.0];
const STUDY_DEPTHS_M: [f64; 4] = [0.0, 5.0, 10.0, 20.0];
const STUDY_AMPLITUDES_DEG: [f64; 5] = [12.0, 18.0, 24.0, 30.0, 36.0];
const STUDY_FORMULATIONS: [Formulation; 5] = [
    kin(960.0, 1),
    kin(1920.0, 1),
    frame(120.0, 1),
    frame(240.0, 2),
    frame(240.0, 4),
];
/// A step-to-step alternation of ROS_sim − ROS_rigid_body above this (RMS of ¼ of its second difference) is
/// chatter: 5 % of `ros_max_abs`, ≈ `CHATTER_LIMIT_N` on the reference's port wheel.
const CHATTER_LIMIT_ROS: f64 = 5e-5;

/// Points of the validity study's own amplitudes (12–36°) where the kinematic deck's port-wheel force alternates
/// at 960 Hz × 1: period (s), depth (m), amplitude (°).
const ALTERNATING_STUDY_POINTS: [(f64, f64, f64); 3] =
    [(4.0, 5.0, 18.0), (8.0, 0.0, 36.0), (8.0, 5.0, 36.0)];

/// One point: the deck rolls φ(t) = A·sin(2πt/T) about an axis `depth_m` below the deck.
#[derive(Debug, Clone, Copy)]
struct Point {
    period_s: f64,
    depth_m: f64,
    amplitude_deg: f64,
    /// The rigid-body model's port-wheel unload, s.
    t_unload_s: f64,
}

/// What one run measured (see the module's table).
#[derive(Debug, Clone)]
struct Measured {
    residual: f64,
    /// The tipping mode of the largest residual (NS, NP, PS).
    mode: &'static str,
    residual_at_step_start: f64,
    /// The same of the trailing 2- and 4-step means (an alternation, a one-step kick averaged out).
    residual_at_step_start_mean2: f64,
    residual_at_step_start_mean4: f64,
    /// The residual of the trailing 2- and 4-step means of ROS_sim − ROS_rigid_body.
    residual_mean2: f64,
    residual_mean4: f64,
    half_step_change: f64,
    chatter_n: f64,
    onset_dt_ms: Option<f64>,
    /// The onset with the sim crossing taken from the two readings before the last positive one, ms.
    onset_before_last_ms: Option<f64>,
    failed: bool,
}

impl Measured {
    fn residual_cell(&self) -> String {
        if self.failed {
            return "failed".into();
        }
        format!("{:.2e} {}", self.residual, self.mode)
    }

    fn chatter_cell(&self) -> String {
        if self.failed {
            return "failed".into();
        }
        format!("{:.2}", self.chatter_n)
    }

    fn onset_cell(&self) -> String {
        match (self.failed, self.onset_dt_ms) {
            (true, _) => "failed".into(),
            (false, Some(d)) => format!("{d:+.2}"),
            (false, None) => "no onset".into(),
        }
    }
}

/// `reference/dynamic_roll.toml` (the reference helicopter, rigid wheels, μ 0.65) with the motion of `point` and
/// the solver formulation `f`.
fn scenario_at(root: &Path, point: &Point, f: Formulation) -> scenario::Scenario {
    let mut sc = scenario::load(&root.join("scenarios/reference/dynamic_roll.toml"))
        .expect("scenario loads");
    sc.deck_motion = Box::new(SingleAxisRotation {
        // A starboard-down roll is a positive rotation about −x.
        axis_deck: Unit::new_unchecked(-Vector3::x()),
        pivot_deck: Vector3::new(0.0, 0.0, -point.depth_m),
        profile: AngleProfile::Harmonic {
            amplitude: point.amplitude_deg.to_radians(),
            period_s: point.period_s,
        },
    });
    sc.duration_s = point.t_unload_s + AFTER_UNLOAD_S;
    sc.agreement.settle_s = SETTLE_S;
    sc.solver.dt = 1.0 / f.hz;
    sc.solver.num_solver_iterations = f.iterations;
    sc.solver.deck_frame = f.deck_frame;
    sc
}

/// The rigid-body tip_NS ROS at `t` (`None`: undefined).
fn ros_ns(q: &QuasiStatic, t: f64) -> Option<f64> {
    q.at(t).ros[Fidelity::RigidBody as usize].get(Mode::Tip(TipAxis::NS))
}

/// The rigid-body model's first port-wheel unload (tip_NS crossing) before `until`, s: scanned at 2 ms, refined
/// by bisection to 1e-7 s.
fn rigid_body_unload(model: &HelicopterModel, sc: &scenario::Scenario, until: f64) -> Option<f64> {
    let q = QuasiStatic::new(model, sc);
    let h = 2e-3;
    let mut t = 0.0;
    while t < until {
        if ros_ns(&q, t + h).is_some_and(|r| r <= 0.0) {
            let (mut lo, mut hi) = (t, t + h);
            while hi - lo > 1e-7 {
                let mid = 0.5 * (lo + hi);
                if ros_ns(&q, mid).is_some_and(|r| r > 0.0) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return Some(0.5 * (lo + hi));
        }
        t += h;
    }
    None
}

/// The point of amplitude `amplitude_deg` with its rigid-body unload (`None`: none in the first quarter period).
fn point(
    root: &Path,
    model: &HelicopterModel,
    period_s: f64,
    depth_m: f64,
    amplitude_deg: f64,
) -> Option<Point> {
    let mut p = Point {
        period_s,
        depth_m,
        amplitude_deg,
        t_unload_s: 0.0,
    };
    p.t_unload_s = rigid_body_unload(model, &scenario_at(root, &p, MAIN[0]), period_s / 4.0)?;
    Some(p)
}

/// The grid point of period `period_s` and depth `depth_m`: the smallest amplitude whose rigid-body unload comes
/// by `UNLOAD_PHASE`·T — scanned upwards in 0.5° steps from 1° (so that the larger amplitudes which throw the
/// helicopter over at the start are never reached), refined by bisection to 1e-3°.
fn grid_point(root: &Path, model: &HelicopterModel, period_s: f64, depth_m: f64) -> Point {
    let target = UNLOAD_PHASE * period_s;
    let early =
        |a: f64| point(root, model, period_s, depth_m, a).is_some_and(|p| p.t_unload_s <= target);
    let mut a = 1.0;
    while !early(a + 0.5) {
        a += 0.5;
        assert!(a < 60.0, "no amplitude below 60° unloads by {target} s");
    }
    let (mut lo, mut hi) = (a, a + 0.5);
    while hi - lo > 1e-3 {
        let mid = 0.5 * (lo + hi);
        if early(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    point(root, model, period_s, depth_m, hi).expect("unloads")
}

/// Runs `point` in formulation `f` and measures it.
fn measure(root: &Path, model: &HelicopterModel, point: &Point, f: Formulation) -> Measured {
    let sc = scenario_at(root, point, f);
    let (run, samples) = runner::run(&sc, model);
    let q = QuasiStatic::new(model, &sc);
    let cmp = helistab::compare(&run, &samples, &q, sc.deck_motion.as_ref(), &sc.agreement);
    let tips = TipAxis::ALL.map(Mode::Tip);
    let worst = cmp
        .modes
        .iter()
        .filter(|m| m.model == Fidelity::RigidBody && tips.contains(&m.mode))
        .max_by(|a, b| {
            a.ros_max_abs_diff
                .unwrap_or(0.0)
                .total_cmp(&b.ros_max_abs_diff.unwrap_or(0.0))
        })
        .expect("tipping modes");
    let onset_dt_ms = cmp
        .modes
        .iter()
        .find(|m| m.model == Fidelity::RigidBody && m.mode == Mode::Tip(TipAxis::NS))
        .and_then(|m| m.onset_dt)
        .map(|d| d * 1e3);
    // The comparison window's end: the first settled onset event, sim crossing or rigid-body crossing.
    let t_end = cmp
        .onsets
        .iter()
        .map(|o| o.event.t)
        .filter(|&t| t >= SETTLE_S)
        .chain(cmp.sim_crossings.iter().map(|z| z.t))
        .chain(
            cmp.zero_crossings
                .iter()
                .filter(|z| z.fidelity == Fidelity::RigidBody)
                .map(|z| z.t),
        )
        .fold(f64::INFINITY, f64::min);
    let all: Vec<&runner::Sample> = samples.iter().collect();
    let in_window = |s: &runner::Sample| s.sim.t_mid >= SETTLE_S && s.sim.t < t_end;
    let window: Vec<&runner::Sample> = all.iter().copied().filter(|s| in_window(s)).collect();
    let rb = |s: &runner::Sample, m: Mode| s.analytic.ros[Fidelity::RigidBody as usize].get(m);
    let diff = |s: &runner::Sample, m: Mode| Some(s.ros_sim.get(m)? - rb(s, m)?);

    let mut residual: f64 = 0.0;
    let mut half_step_change: f64 = 0.0;
    // Per tipping mode, ROS_sim less the model at the step's start.
    let mut from_start: [Vec<Option<f64>>; 3] = Default::default();
    for s in &window {
        let at_start = q.at(s.sim.t_mid - 0.5 * sc.solver.dt);
        for (i, m) in tips.into_iter().enumerate() {
            let start = at_start.ros[Fidelity::RigidBody as usize].get(m);
            if let Some(d) = diff(s, m) {
                residual = residual.max(d.abs());
            }
            from_start[i].push(match (s.ros_sim.get(m), start) {
                (Some(sim), Some(start)) => Some(sim - start),
                _ => None,
            });
            if let (Some(mid), Some(start)) = (rb(s, m), start) {
                half_step_change = half_step_change.max((mid - start).abs());
            }
        }
    }
    // The window is the comparison's own: the same largest residual.
    assert!(
        run.failure.is_some() || (residual - worst.ros_max_abs_diff.unwrap_or(0.0)).abs() <= 1e-12,
        "window differs from the comparison's: {residual} against {:?}",
        worst.ros_max_abs_diff
    );
    // The largest |trailing n-step mean| of per-mode series.
    let trailing_mean = |series: &[Vec<Option<f64>>], n: usize| {
        let mut largest: f64 = 0.0;
        for d in series {
            for w in d.windows(n) {
                if let Some(sum) = w.iter().copied().sum::<Option<f64>>() {
                    largest = largest.max((sum / n as f64).abs());
                }
            }
        }
        largest
    };
    let residuals: Vec<Vec<Option<f64>>> = tips
        .iter()
        .map(|&m| window.iter().map(|s| diff(s, m)).collect())
        .collect();
    // Chatter of the unloading (port) wheel: its force less the rigid-body model's (Eq. 16 inverted:
    // F_P = ROS·m·a_z·d_G/d_P), second differences over the window's second half, with all three readings above
    // the unload threshold (a clipped reading is no alternation).
    let ax = model.geometry().axis(TipAxis::NS);
    let threshold = sc.onset.unload_fraction * model.mass * sc.g_world.norm();
    let p = Wheel::P.index();
    let excess = |s: &runner::Sample| {
        let f_model =
            rb(s, Mode::Tip(TipAxis::NS))? * model.mass * s.analytic.severity.a_z * ax.d_cog
                / ax.d_lifting_wheel;
        Some(s.sim.wheels[p].normal - f_model)
    };
    let mut second = Vec::new();
    for k in 1..all.len().saturating_sub(1) {
        let (a, b, c) = (all[k - 1], all[k], all[k + 1]);
        if a.sim.t_mid < 0.5 * t_end || !in_window(c) {
            continue;
        }
        if [a, b, c]
            .iter()
            .any(|s| s.sim.wheels[p].normal <= threshold)
        {
            continue;
        }
        if let (Some(ea), Some(eb), Some(ec)) = (excess(a), excess(b), excess(c)) {
            second.push(0.25 * (ec - 2.0 * eb + ea));
        }
    }
    let chatter_n = if second.is_empty() {
        f64::NAN
    } else {
        (second.iter().map(|x| x * x).sum::<f64>() / second.len() as f64).sqrt()
    };
    Measured {
        residual: worst.ros_max_abs_diff.unwrap_or(f64::NAN),
        mode: worst.mode.name().trim_start_matches("tip_"),
        residual_at_step_start: trailing_mean(&from_start, 1),
        residual_at_step_start_mean2: trailing_mean(&from_start, 2),
        residual_at_step_start_mean4: trailing_mean(&from_start, 4),
        residual_mean2: trailing_mean(&residuals, 2),
        residual_mean4: trailing_mean(&residuals, 4),
        half_step_change,
        chatter_n,
        onset_dt_ms,
        onset_before_last_ms: crossing_before_last(&all)
            .zip(rigid_body_unload(model, &sc, point.period_s / 4.0))
            .map(|(ts, ta)| (ts - ta) * 1e3),
        failed: run.failure.is_some(),
    }
}

/// The first settled tip_NS crossing of the sim's ROS, from the straight line through the two readings before the
/// last positive one (the last may average a step in which the wheel lifted partway through), s.
fn crossing_before_last(samples: &[&runner::Sample]) -> Option<f64> {
    let ros = |s: &runner::Sample| s.ros_sim.get(Mode::Tip(TipAxis::NS));
    let mut positive: Vec<(f64, f64)> = Vec::new();
    for s in samples.iter().filter(|s| s.sim.t_mid >= SETTLE_S) {
        match ros(s) {
            Some(v) if v > 0.0 => positive.push((s.sim.t_mid, v)),
            Some(_) if positive.len() >= 3 => {
                let [(t0, v0), (t1, v1), _] = positive[positive.len() - 3..] else {
                    unreachable!()
                };
                return Some(if v0 > v1 {
                    (t1 + v1 * (t1 - t0) / (v0 - v1)).min(s.sim.t_mid)
                } else {
                    s.sim.t_mid
                });
            }
            _ => positive.clear(),
        }
    }
    None
}

/// One point of the validity study re-run in formulation `f`: its steps, and (residual, largest |onset error| in
/// s, chatter of ROS_sim − ROS_rigid_body) — `None` when no tipping onset is compared (the helicopter thrown
/// over before the settling window ends, or no onset in the 6 s).
fn study_point(
    root: &Path,
    model: &HelicopterModel,
    (period_s, depth_m, amplitude_deg, pitch): (f64, f64, f64, bool),
    f: Formulation,
) -> (usize, Option<(f64, f64, f64)>) {
    let mut sc = scenario::load(&root.join(STUDY_BASE)).expect("the study's base loads");
    sc.deck_motion = Box::new(SingleAxisRotation {
        // Roll: starboard down first, a positive rotation about −x; pitch: about +y.
        axis_deck: Unit::new_unchecked(if pitch { Vector3::y() } else { -Vector3::x() }),
        pivot_deck: Vector3::new(0.0, 0.0, -depth_m),
        profile: AngleProfile::Harmonic {
            amplitude: amplitude_deg.to_radians(),
            period_s,
        },
    });
    sc.solver.dt = 1.0 / f.hz;
    sc.solver.num_solver_iterations = f.iterations;
    sc.solver.deck_frame = f.deck_frame;
    let (run, samples) = runner::run(&sc, model);
    let q = QuasiStatic::new(model, &sc);
    let cmp = helistab::compare(&run, &samples, &q, sc.deck_motion.as_ref(), &sc.agreement);
    let tips: Vec<_> = cmp
        .modes
        .iter()
        .filter(|m| m.model == Fidelity::RigidBody && matches!(m.mode, Mode::Tip(_)))
        .collect();
    let steps = samples.len();
    let Some(onset) = tips
        .iter()
        .filter_map(|m| m.onset_dt)
        .map(f64::abs)
        .reduce(f64::max)
    else {
        return (steps, None);
    };
    let residual = max_of(tips.iter().map(|m| m.ros_max_abs_diff.unwrap_or(f64::NAN)));
    // Chatter of every tipping mode over the second half of the comparison window, where its ROS_sim is positive.
    let settle = sc.agreement.settle_s;
    let t_end = cmp
        .onsets
        .iter()
        .map(|o| o.event.t)
        .filter(|&t| t >= settle)
        .chain(cmp.sim_crossings.iter().map(|z| z.t))
        .chain(
            cmp.zero_crossings
                .iter()
                .filter(|z| z.fidelity == Fidelity::RigidBody)
                .map(|z| z.t),
        )
        .fold(f64::INFINITY, f64::min);
    let all: Vec<&runner::Sample> = samples.iter().collect();
    let mut chatter: f64 = 0.0;
    for m in TipAxis::ALL.map(Mode::Tip) {
        let r = |s: &runner::Sample| {
            let sim = s.ros_sim.get(m).filter(|&v| v > 0.0)?;
            Some(sim - s.analytic.ros[Fidelity::RigidBody as usize].get(m)?)
        };
        let mut second = Vec::new();
        for k in 1..all.len().saturating_sub(1) {
            let (a, b, c) = (all[k - 1], all[k], all[k + 1]);
            if a.sim.t_mid < settle.max(0.5 * t_end) || c.sim.t >= t_end {
                continue;
            }
            if let (Some(ra), Some(rb), Some(rc)) = (r(a), r(b), r(c)) {
                second.push(0.25 * (rc - 2.0 * rb + ra));
            }
        }
        if !second.is_empty() {
            let rms = (second.iter().map(|x| x * x).sum::<f64>() / second.len() as f64).sqrt();
            chatter = chatter.max(rms);
        }
    }
    (steps, Some((residual, onset, chatter)))
}

/// The validity study's 240 points in each of `STUDY_FORMULATIONS`.
fn study_table(root: &Path, model: &HelicopterModel) {
    println!("### The validity study's 240 points\n");
    println!(
        "`scenarios/sweeps/quasi_static_validity.toml` (roll and pitch, T 4–20 s, d 0–20 m, A 12–36°, 6 s, \
         `settle_s` 0.1 s) re-run in each formulation. Of the points where a tipping onset is compared: how many \
         have a residual above 1e-3, its median and largest value, how many an onset error beyond 2 ms, the \
         largest, how many chatter (RMS of ¼ of the second difference of ROS_sim − ROS_rigid_body, any tipping \
         mode, over the window's second half, above {CHATTER_LIMIT_ROS:.0e}), and the steps and substeps of the \
         240 runs (thousands).\n"
    );
    println!(
        "| formulation | compared | residual > 1e-3 | median residual | max residual | onset > 2 ms | max \\|onset\\| (ms) | chatter | steps | substeps |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    let mut points = Vec::new();
    for t in STUDY_PERIODS_S {
        for d in STUDY_DEPTHS_M {
            for a in STUDY_AMPLITUDES_DEG {
                for pitch in [false, true] {
                    points.push((t, d, a, pitch));
                }
            }
        }
    }
    for f in STUDY_FORMULATIONS {
        let runs: Vec<_> = points
            .iter()
            .map(|&p| study_point(root, model, p, f))
            .collect();
        let steps: usize = runs.iter().map(|r| r.0).sum();
        let mut out: Vec<(f64, f64, f64)> = runs.iter().filter_map(|r| r.1).collect();
        out.sort_by(|a, b| a.0.total_cmp(&b.0));
        let n = out.len();
        println!(
            "| {} | {n} | {} | {:.2e} | {:.2e} | {} | {:.2} | {} | {:.0} | {:.0} |",
            f.label(),
            out.iter().filter(|o| o.0 > 1e-3).count(),
            out[n / 2].0,
            out[n - 1].0,
            out.iter().filter(|o| o.1 > 2e-3).count(),
            max_of(out.iter().map(|o| o.1)) * 1e3,
            out.iter().filter(|o| o.2 > CHATTER_LIMIT_ROS).count(),
            steps as f64 * 1e-3,
            (steps * f.iterations) as f64 * 1e-3,
        );
    }
    println!();
}

fn max_of(values: impl Iterator<Item = f64>) -> f64 {
    values.fold(0.0, f64::max)
}

fn range_of(values: impl Iterator<Item = f64>) -> String {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    format!("{lo:+.2} … {hi:+.2}")
}

fn header(first: &str, formulations: &[Formulation]) {
    print!("| {first} |");
    for f in formulations {
        print!(" {} |", f.label());
    }
    println!("\n|---|{}", "---|".repeat(formulations.len()));
}

/// Prints the fast-deck section: the grid tables, then the tables that tell the causes apart.
pub fn section(root: &Path) {
    let start = std::time::Instant::now();
    let model = scenario::load(&root.join("scenarios/reference/dynamic_roll.toml"))
        .expect("scenario loads")
        .helicopter()
        .expect("model loads");
    let grid: Vec<Point> = PERIODS_S
        .iter()
        .flat_map(|&t| DEPTHS_M.iter().map(move |&d| (t, d)))
        .map(|(t, d)| grid_point(root, &model, t, d))
        .collect();
    // Every formulation over the whole grid, once.
    let mut formulations: Vec<Formulation> = Vec::new();
    for f in MAIN
        .iter()
        .chain(&KIN_ONE_SUBSTEP)
        .chain(&KIN_SAME_SUBSTEP)
        .chain(&FRAME_SUBSTEPS)
    {
        if !formulations.contains(f) {
            formulations.push(*f);
        }
    }
    let results: Vec<Vec<Measured>> = formulations
        .iter()
        .map(|&f| grid.iter().map(|p| measure(root, &model, p, f)).collect())
        .collect();
    let of = |f: &Formulation| &results[formulations.iter().position(|g| g == f).expect("run")];

    println!("## Fast decks: the dynamic roll over periods 4–20 s and axis depths 0–20 m\n");
    println!(
        "`reference/dynamic_roll.toml` (the rigid reference helicopter, μ 0.65) with the deck rolling \
         φ(t) = A·sin(2πt/T), starboard down first, about an axis d below the deck; each point's amplitude puts \
         the rigid-body model's port-wheel unload at T/6 (60° into the swing). ROS is compared from {SETTLE_S} s \
         to the first onset; each run ends {AFTER_UNLOAD_S} s after the unload. *Residual*: max \
         |ROS_sim − ROS_rigid_body| over the three tipping modes in that window, and the mode. *Chatter*: RMS of \
         ¼·(e[k+1] − 2·e[k] + e[k−1]), e = F_P,sim − F_P,rigid body (the port wheel's normal force less the \
         model's, Eq. 16 inverted), over the window's second half where F_P > 1 % of m·g; a step-to-step \
         alternation ±a reads a. *Onset*: sim − rigid-body unload time. \"kin.\": the kinematic deck; \"frame\": \
         `deck_frame = true`; step rate × iterations.\n"
    );
    println!("### Amplitude A (°) of each point\n");
    print!("| T \\ d |");
    for d in DEPTHS_M {
        print!(" {d:.0} m |");
    }
    println!("\n|---|{}", "---|".repeat(DEPTHS_M.len()));
    for (i, t) in PERIODS_S.iter().enumerate() {
        print!("| {t:.0} s |");
        for j in 0..DEPTHS_M.len() {
            print!(" {:.2} |", grid[i * DEPTHS_M.len() + j].amplitude_deg);
        }
        println!();
    }
    println!();
    let grid_table = |title: &str, cell: &dyn Fn(&Measured) -> String| {
        println!("### {title}\n");
        header("T, d", &MAIN);
        for (k, p) in grid.iter().enumerate() {
            print!("| {:.0} s, {:.0} m |", p.period_s, p.depth_m);
            for f in &MAIN {
                print!(" {} |", cell(&of(f)[k]));
            }
            println!();
        }
        println!();
    };
    grid_table(
        "Residual max |ROS_sim − ROS_rigid_body| before the onset, and its mode",
        &|m| m.residual_cell(),
    );
    grid_table("Chatter of the port wheel's normal force (N)", &|m| {
        m.chatter_cell()
    });
    grid_table("Onset: sim − rigid-body unload time (ms)", &|m| {
        m.onset_cell()
    });

    println!(
        "### The kinematic deck with one substep: its contact forces belong to the step's start\n"
    );
    println!(
        "Per step rate: at the point T = 4 s, d = 10 m, the residual, the model's change over half a step \
         (dt/2)·|dROS/dt| and the residual with the model at the step's start (t_mid − dt/2); over the points \
         whose port-wheel force does not alternate (chatter ≤ {CHATTER_LIMIT_N} N; how many of the 20), the \
         largest of the same, and of the trailing 4-step mean of the last; over all 20 points, the onset error \
         as measured and with the sim's readings dated at the step's start (− dt/2).\n"
    );
    println!(
        "| kinematic deck | 4 s, 10 m: residual | (dt/2)·\\|dROS/dt\\| | residual, model at the step start | \
         points | max residual | max (dt/2)·\\|dROS/dt\\| | max residual, model at the step start | \
         the same, 4-step mean | onset (ms) | onset, readings at the step start (ms) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    let example = grid
        .iter()
        .position(|p| p.period_s == 4.0 && p.depth_m == 10.0)
        .expect("the 4 s, 10 m point");
    for f in KIN_ONE_SUBSTEP {
        let r = of(&f);
        let e = &r[example];
        let steady: Vec<&Measured> = r
            .iter()
            .filter(|m| m.chatter_n <= CHATTER_LIMIT_N)
            .collect();
        let half_ms = 0.5e3 / f.hz;
        println!(
            "| {:.0} Hz × 1 | {:.2e} | {:.2e} | {:.2e} | {} | {:.2e} | {:.2e} | {:.2e} | {:.2e} | {} | {} |",
            f.hz,
            e.residual,
            e.half_step_change,
            e.residual_at_step_start,
            steady.len(),
            max_of(steady.iter().map(|m| m.residual)),
            max_of(steady.iter().map(|m| m.half_step_change)),
            max_of(steady.iter().map(|m| m.residual_at_step_start)),
            max_of(steady.iter().map(|m| m.residual_at_step_start_mean4)),
            range_of(r.iter().filter_map(|m| m.onset_dt_ms)),
            range_of(r.iter().filter_map(|m| m.onset_dt_ms.map(|d| d - half_ms))),
        );
    }
    println!();

    println!("### The kinematic deck: the step, not the substep\n");
    println!(
        "Residual and mode at the 4 s and 8 s points, at the substeps 1/960 s (240 Hz × 4, 480 Hz × 2, \
         960 Hz × 1) and 1/1920 s (960 Hz × 2, 1920 Hz × 1).\n"
    );
    header("T, d", &KIN_SAME_SUBSTEP);
    for (k, p) in grid.iter().enumerate() {
        if p.period_s != 4.0 && p.period_s != 8.0 {
            continue;
        }
        print!("| {:.0} s, {:.0} m |", p.period_s, p.depth_m);
        for f in &KIN_SAME_SUBSTEP {
            print!(" {} |", of(f)[k].residual_cell());
        }
        println!();
    }
    println!();

    println!("### The deck frame: one substep against several\n");
    println!(
        "Over the 20 points: the residual, the residual of the trailing 4-step mean of \
         ROS_sim − ROS_rigid_body, the chatter and the onset error.\n"
    );
    println!(
        "| deck frame | max residual | max residual, 4-step mean | max chatter (N) | onset (ms) |"
    );
    println!("|---|---|---|---|---|");
    for f in FRAME_SUBSTEPS {
        let r = of(&f);
        println!(
            "| {:.0} Hz × {} | {:.2e} | {:.2e} | {:.2} | {} |",
            f.hz,
            f.iterations,
            max_of(r.iter().map(|m| m.residual)),
            max_of(r.iter().map(|m| m.residual_mean4)),
            max_of(r.iter().map(|m| m.chatter_n)),
            range_of(r.iter().filter_map(|m| m.onset_dt_ms)),
        );
    }
    println!();

    println!("### The deck frame's onset with several substeps\n");
    println!(
        "`reference/dynamic_roll` (T = 8 s, d = 10 m) at amplitudes {:.2}–{:.2}° (the unload moves through a \
         120 Hz step): the range of the onset error with the sim crossing from the last two positive readings \
         (as compared) and from the two readings before the last.\n",
        ONSET_SCAN_DEG[0],
        ONSET_SCAN_DEG[ONSET_SCAN_DEG.len() - 1]
    );
    println!("| deck frame | onset (ms) | onset, the two readings before the last (ms) |");
    println!("|---|---|---|");
    let scan_points: Vec<Point> = ONSET_SCAN_DEG
        .iter()
        .map(|&a| point(root, &model, 8.0, 10.0, a).expect("unloads"))
        .collect();
    for f in ONSET_SCAN_FORMULATIONS {
        let m: Vec<Measured> = scan_points
            .iter()
            .map(|p| measure(root, &model, p, f))
            .collect();
        println!(
            "| {:.0} Hz × {} | {} | {} |",
            f.hz,
            f.iterations,
            range_of(m.iter().filter_map(|m| m.onset_dt_ms)),
            range_of(m.iter().filter_map(|m| m.onset_before_last_ms)),
        );
    }
    println!();

    let base = of(&kin(960.0, 1));
    let mut alternating: Vec<Point> = grid
        .iter()
        .zip(base)
        .filter(|(_, m)| m.chatter_n > CHATTER_LIMIT_N)
        .map(|(p, _)| *p)
        .collect();
    alternating.extend(ALTERNATING_STUDY_POINTS.iter().map(|&(t, d, a)| {
        point(root, &model, t, d, a).expect("unloads in the first quarter period")
    }));
    println!("### Where the port wheel's force alternates\n");
    println!(
        "The grid points where the kinematic deck at 960 Hz × 1 chatters by more than {CHATTER_LIMIT_N} N, \
         then points of the validity study's own amplitudes (12–36°) where it does. Per formulation: chatter (N) \
         / residual / residual of the trailing 2-step mean / the same with the model at the step start (kinematic \
         deck) / onset (ms).\n"
    );
    header("T, d, A (unload)", &CHATTER_FORMULATIONS);
    for p in &alternating {
        print!(
            "| {:.0} s, {:.0} m, {:.1}° ({:.2} s) |",
            p.period_s, p.depth_m, p.amplitude_deg, p.t_unload_s
        );
        for f in CHATTER_FORMULATIONS {
            let m = measure(root, &model, p, f);
            print!(
                " {} / {:.2e} / {:.2e} / {} / {} |",
                m.chatter_cell(),
                m.residual,
                m.residual_mean2,
                // The deck frame's loads belong to the step's midpoint: no step-start reading.
                if f.deck_frame {
                    "–".to_string()
                } else {
                    format!("{:.2e}", m.residual_at_step_start_mean2)
                },
                m.onset_cell()
            );
        }
        println!();
    }
    println!();
    study_table(root, &model);
    eprintln!("fast-deck section: {:.1} s", start.elapsed().as_secs_f64());
}
