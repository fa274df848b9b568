//! Where the simulated body's overturning boundary lies against the exact one (`references::rocking_critical_pulse_s`)
//! and how long a just-short pulse takes to be decided `recovered` — the figures behind `[outcome] after_onset_s`'s
//! default and the rocking-body test (docs/studies.md, "Onset to outcome").
//!
//!     cargo run --release --example rocking_pulse
//!
//! Each boundary is bisected on the pulse's duration to 0.05 % of T_c, on `scenarios/reference/pulse_tip.toml` with
//! the amplitude, duration and step set: at a step that puts the pulse's edges on step boundaries (about 1 kHz),
//! and at the default 240 Hz × 4 with the pulse's end wherever it falls.

use helistab::outcome::OutcomeKind;
use helistab_analytic::references::{rocking_critical_pulse_s, RockingBody};
use helistab_analytic::TipAxis;
use std::path::Path;

/// The outcome and its decision time after the onset, of the shipped pulse scenario with these keys set.
fn run(a: f64, t_pulse: f64, step_hz: Option<f64>) -> (OutcomeKind, f64) {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/reference/pulse_tip.toml");
    let mut doc: toml_edit::DocumentMut = std::fs::read_to_string(&file).unwrap().parse().unwrap();
    let (start_s, hz) = match step_hz {
        // Aligned: an integer number of steps in the pulse and before it.
        None => {
            let dt = t_pulse / (t_pulse * 1000.0).round();
            ((1.0 / dt).round() * dt, 1.0 / dt)
        }
        Some(hz) => (1.0, hz),
    };
    doc["deck_motion"]["amplitude_m_s2"] = toml_edit::value(a);
    doc["deck_motion"]["duration_s"] = toml_edit::value(t_pulse);
    doc["deck_motion"]["start_s"] = toml_edit::value(start_s);
    doc["duration_s"] = toml_edit::value(start_s + t_pulse + 1.0);
    doc["solver"]["step_hz"] = toml_edit::value(hz);
    let scenario = helistab::scenario::parse(&file, doc.to_string()).unwrap();
    let model = scenario.helicopter().unwrap();
    let (r, _) = helistab::runner::run(&scenario, &model);
    let o = r.outcome;
    (o.kind.unwrap(), o.t_s.unwrap() - o.onset_t_s.unwrap())
}

fn main() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/reference/pulse_tip.toml");
    let scenario = helistab::scenario::load(&file).unwrap();
    let model = scenario.helicopter().unwrap();
    let g = scenario.g_world.norm();
    let body = RockingBody::about(
        model.geometry(),
        &model.inertia_cog_body,
        model.mass,
        TipAxis::NP,
        model.wheels[0].radius,
    );
    let a_s = body.static_tip_accel(g);
    println!("| a / a_s | T_c exact, s | sim boundary, edges on steps | at 240 Hz | recovery decided after the onset at 0.99 T_c, 0.999 T_c |");
    println!("|---|---|---|---|---|");
    for k in [1.3, 2.0, 4.0] {
        let a = k * a_s;
        let t_c = rocking_critical_pulse_s(&body, a, g).unwrap();
        let boundary = |hz: Option<f64>| {
            let (mut lo, mut hi) = (0.95 * t_c, 1.05 * t_c);
            assert_eq!(run(a, lo, hz).0, OutcomeKind::Recovered);
            assert_eq!(run(a, hi, hz).0, OutcomeKind::TippedOver);
            while hi - lo > 5e-4 * t_c {
                let mid = 0.5 * (lo + hi);
                if run(a, mid, hz).0 == OutcomeKind::TippedOver {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            0.5 * (lo + hi)
        };
        let (aligned, coarse) = (boundary(None), boundary(Some(240.0)));
        let (_, d99) = run(a, 0.99 * t_c, None);
        let (_, d999) = run(a, 0.999 * t_c, None);
        println!(
            "| {k} | {t_c:.5} | {aligned:.5} ({:+.2} %) | {coarse:.5} ({:+.2} %) | {d99:.2} s, {d999:.2} s |",
            100.0 * (aligned / t_c - 1.0),
            100.0 * (coarse / t_c - 1.0),
        );
    }
}
