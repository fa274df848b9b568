//! A finding about the simulation, pinned (the scenario and the measurements: `tests/fixtures/pivot_slide_level.toml`).
//! Sliding by pivoting about a wheel begins in the scene before the exact sliding ROS reaches zero: 0.24 s early at
//! the default 4 substeps of a 1/240 s step, within 0.04 s at 16 (the error is not monotonic in the step: the
//! fixture lists more), and within 0.04 s at 4 when the rotors run up over 2 s instead of being at speed from the
//! first step (less friction locked in). If a rapier upgrade or a change of the scene moves any, this says so.

use crate::util as common;

use helistab::summary::Summary;
use std::path::Path;

fn run_with(iterations: u32, spin_up_s: f64) -> Summary {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(root.join("tests/fixtures/pivot_slide_level.toml"))
        .unwrap()
        .replace("iterations = 4", &format!("iterations = {iterations}"))
        .replace(
            "state = \"mpog\"",
            &format!("state = \"mpog\"\nspin_up_s = {spin_up_s}"),
        )
        .replace(
            "../../scenarios",
            &root.join("scenarios").display().to_string(),
        );
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("pivot_slide_level.toml");
    std::fs::write(&scenario, text).unwrap();
    common::summary_of(scenario)
}

/// (exact crossing, t of each wheel's first slip N, P, S) of a run.
fn timings(s: &Summary) -> (f64, [Option<f64>; 3]) {
    let crossing = |mode: &str| {
        s.analytic
            .zero_crossings
            .iter()
            .find(|z| z.mode == mode && z.model == "rigid_body")
            .unwrap_or_else(|| panic!("{mode} crosses"))
            .t
    };
    let exact = crossing("slide_exact");
    // The critical centre is at a wheel: the paper's pivot mode crosses with the exact analysis (the two ROS are
    // then the same number to rounding, and the crossings are interpolated in the same step: 1e-9 s is rounding).
    assert!((crossing("slide_pivot") - exact).abs() < 1e-9);
    let slip = |wheel: &str| {
        s.sim
            .onsets
            .iter()
            .find(|o| o.kind == "slip" && o.wheel.as_deref() == Some(wheel))
            .map(|o| o.t)
    };
    (exact, [slip("N"), slip("P"), slip("S")])
}

#[test]
fn pivot_sliding_starts_on_time_at_4_and_16_substeps_and_after_a_run_up() {
    // (substeps, rotor run-up s, early). Once the first step no longer kicked the helicopter (forces' moments about
    // a centre of mass rapier reads as 0 before it), N slips 0.032 s late at 4 substeps, where it had slipped
    // 0.239 s early: the locked-in friction came from that kick.
    for (iterations, spin_up_s, early) in [(4u32, 0.0, false), (16, 0.0, false), (4, 2.0, false)] {
        let (exact, [n, p, s]) = timings(&run_with(iterations, spin_up_s));
        let (n, s) = (n.expect("N slips"), s.expect("S slips"));
        // Pivoting about P: N and S slip together (within 0.1 s, a few mm of rotation), P stays put 2 s longer.
        assert!((s - n).abs() < 0.1, "{iterations}: N {n} S {s}");
        assert!(
            p.is_none_or(|p| p > n.max(s) + 2.0),
            "{iterations}: P {p:?}"
        );
        if early {
            // Measured 0.239 s early; 0.15 s is ROS ≈ +0.02 on this ramp (|dROS/dt| ≈ 0.14 /s).
            assert!(exact - n > 0.15, "{iterations}: N {n}, exact {exact}");
        } else {
            // A slip event comes after the onset, by the time the helicopter needs to slide 1 mm: measured 0.032 s
            // and 0.044 s late at 4 and 16 substeps, 0.018 s early after a run-up; 0.06 s is ROS ≈ 8e-3 on this ramp.
            assert!(
                n - exact > -0.03 && n - exact < 0.06,
                "{iterations}: N {n}, exact {exact}"
            );
        }
    }
}
