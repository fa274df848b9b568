//! Recorded inputs (`scenarios/recorded/as332l2_mpog.toml`: a 2 Hz deck record and a wind record, rounded as a
//! logger writes them): what the record puts above the quasi-static band beside the smooth sea state and gusts it
//! was sampled from (`examples/recorded_deck/generator.toml`), and how far the wheels creep, and how large the
//! residual is on either side of the band, on rigid wheels against the step and the solver iterations, and on the
//! type's tyres; and the rocking mode rapier's rigid contacts give the body, against the same settings.

use helistab::{runner, scenario};
use std::path::Path;

/// The first minutes of each run: enough for the record's content and the creep to show, short enough to repeat.
const DURATION_S: f64 = 120.0;

/// What one run measured.
struct Measured {
    mms_above: f64,
    aero_above: f64,
    slide_mm: f64,
    residual_max: f64,
    below_max: f64,
    above_max: f64,
    band_hz: f64,
    failed: bool,
}

fn measure(file: &Path, step_hz: f64, iterations: i64, tyres: bool) -> Measured {
    let mut doc: toml_edit::DocumentMut = std::fs::read_to_string(file)
        .expect("the scenario reads")
        .parse()
        .expect("the scenario is TOML");
    doc["duration_s"] = toml_edit::value(DURATION_S);
    doc["solver"]["step_hz"] = toml_edit::value(step_hz);
    doc["solver"]["iterations"] = toml_edit::value(iterations);
    doc["undercarriage"]["tyres"] = toml_edit::value(tyres);
    let sc = scenario::parse(file, doc.to_string()).expect("the scenario loads");
    let (run, cmp) = super::run_compared(&sc);
    let split = &cmp.residual_split;
    let tips = || {
        split
            .modes
            .iter()
            .filter(|(m, _)| m.name().starts_with("tip_"))
            .map(|(_, s)| s)
    };
    Measured {
        mms_above: split.deck_mms.dynamic_rms,
        aero_above: split.aero_over_weight.dynamic_rms,
        slide_mm: run.outcome.slide_distance_m * 1e3,
        residual_max: cmp
            .modes
            .iter()
            .filter(|m| {
                m.model == helistab_analytic::Fidelity::RigidBody
                    && m.mode.name().starts_with("tip_")
            })
            .filter_map(|m| m.ros_max_abs_diff)
            .fold(0.0, f64::max),
        below_max: tips().map(|s| s.quasi_static_max).fold(0.0, f64::max),
        above_max: tips().map(|s| s.dynamic_max).fold(0.0, f64::max),
        band_hz: split.band_hz,
        failed: run.failure.is_some(),
    }
}

pub fn section(root: &Path) {
    let recorded = root.join("scenarios/recorded/as332l2_mpog.toml");
    let smooth = root.join("examples/recorded_deck/generator.toml");
    println!("## Recorded inputs: the AS332 L2 at MPOG on a 2 Hz deck record, its first {DURATION_S:.0} s\n");
    println!("### What the record puts above the quasi-static band (rigid wheels, 240 Hz × 4, band 0.5 Hz)\n");
    println!(
        "| inputs | MMS above the band, RMS | aerodynamic force / weight above the band, RMS |"
    );
    println!("|---|---|---|");
    for (name, file) in [
        ("the 2 Hz record, splined", &recorded),
        ("the smooth sea state and gusts it samples", &smooth),
    ] {
        let m = measure(file, 240.0, 4, false);
        println!("| {name} | {:.2e} | {:.2e} |", m.mms_above, m.aero_above);
    }
    println!();
    println!("### Creep and residual against the step and the iterations\n");
    println!(
        "| undercarriage | step × iterations | contact path over the deck, mm | max \\|ROS_sim − ROS_rigid\\| (tipping) | below the band | above the band | band, Hz |"
    );
    println!("|---|---|---|---|---|---|---|");
    let mut rows: Vec<(bool, f64, i64)> =
        [(120.0, 1), (240.0, 1), (240.0, 4), (480.0, 1), (480.0, 4)]
            .into_iter()
            .map(|(hz, it)| (false, hz, it))
            .collect();
    rows.push((true, 240.0, 4));
    for (tyres, hz, it) in rows {
        let m = measure(&recorded, hz, it, tyres);
        let wheels = if tyres { "tyres" } else { "rigid" };
        if m.failed {
            println!("| {wheels} | {hz:.0} Hz × {it} | failed | | | | |");
            continue;
        }
        println!(
            "| {wheels} | {hz:.0} Hz × {it} | {:.3} | {:.2e} | {:.2e} | {:.2e} | {:.2} |",
            m.slide_mm, m.residual_max, m.below_max, m.above_max, m.band_hz
        );
    }
    println!();
    rocking(root);
}

/// The pulse that sets the body rocking: its start, duration (s) and amplitude (m/s²), small enough that it neither
/// tips nor slides the body.
const PULSE_START_S: f64 = 1.0;
const PULSE_S: f64 = 0.05;
const PULSE_M_S2: f64 = 2.0;

/// The rocking mode of the reference type on rapier's rigid contacts: a 0.05 s, 2 m/s² sideways pulse of the deck,
/// then the body's free roll rate about the deck's x axis, its frequency from the zero crossings and its damping
/// ratio from the decrement of successive peaks of one sign, against the step and the iterations.
pub fn rocking(root: &Path) {
    let file = root.join("scenarios/reference/pulse_tip.toml");
    println!("### The rocking mode on rigid contacts (the reference type, a 0.05 s sideways pulse of 2 m/s²)\n");
    println!("| step × iterations | frequency, Hz | damping ratio | cycles seen |");
    println!("|---|---|---|---|");
    for (hz, it) in [
        (240.0, 1),
        (240.0, 4),
        (480.0, 1),
        (480.0, 4),
        (960.0, 1),
        (960.0, 4),
    ] {
        let mut doc: toml_edit::DocumentMut = std::fs::read_to_string(&file)
            .expect("the scenario reads")
            .parse()
            .expect("the scenario is TOML");
        doc["duration_s"] = toml_edit::value(3.0);
        doc["deck_motion"]["amplitude_m_s2"] = toml_edit::value(PULSE_M_S2);
        doc["deck_motion"]["start_s"] = toml_edit::value(PULSE_START_S);
        doc["deck_motion"]["duration_s"] = toml_edit::value(PULSE_S);
        doc["deck_motion"]["direction_deg"] = toml_edit::value(0.0);
        doc["solver"]["step_hz"] = toml_edit::value(hz);
        doc["solver"]["iterations"] = toml_edit::value(it);
        let sc = scenario::parse(&file, doc.to_string()).expect("the scenario loads");
        let model = sc.helicopter().expect("the type loads");
        let (_, samples) = runner::run(&sc, &model);
        // The free response: from the pulse's end, the roll rate relative to the still deck.
        let free: Vec<(f64, f64)> = samples
            .iter()
            .filter(|s| s.sim.t > PULSE_START_S + PULSE_S)
            .map(|s| (s.sim.t, s.sim.w_body_world.x))
            .collect();
        let crossings: Vec<f64> = free
            .windows(2)
            .filter(|w| w[0].1.signum() != w[1].1.signum() && w[0].1 != 0.0)
            .map(|w| w[0].0 - w[0].1 * (w[1].0 - w[0].0) / (w[1].1 - w[0].1))
            .collect();
        // Peaks between successive crossings, with their sign.
        let peaks: Vec<f64> = crossings
            .windows(2)
            .filter_map(|c| {
                free.iter()
                    .filter(|(t, _)| *t > c[0] && *t < c[1])
                    .map(|(_, w)| *w)
                    .max_by(|a, b| a.abs().total_cmp(&b.abs()))
            })
            .collect();
        // Peaks above the noise floor: a hundredth of the first.
        let live: Vec<f64> = peaks
            .iter()
            .copied()
            .take_while(|p| p.abs() > 0.01 * peaks.first().map_or(0.0, |f| f.abs()))
            .collect();
        let cycles = live.len() / 2;
        if live.len() < 3 || crossings.len() < 3 {
            println!(
                "| {hz:.0} Hz × {it} | — | overdamped (fewer than 3 half-cycles) | {cycles} |"
            );
            continue;
        }
        let n = live.len().min(crossings.len() - 1);
        let frequency = (n as f64 - 1.0) / (2.0 * (crossings[n - 1] - crossings[0]));
        let delta = (live[0].abs() / live[2].abs()).ln();
        let zeta = delta / (4.0 * std::f64::consts::PI.powi(2) + delta * delta).sqrt();
        println!("| {hz:.0} Hz × {it} | {frequency:.1} | {zeta:.3} | {cycles} |");
    }
    println!();
}
