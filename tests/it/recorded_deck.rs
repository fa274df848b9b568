//! The shipped recorded-style deck (`scenarios/recorded/`): a 2 Hz record, rounded as a logger writes it, on the
//! AS332 L2-like type's own tyres. The model says it stands still; the brakes must hold, and the run must say why it
//! departs from the rigid model.

use crate::util::run_in_process;
use helistab::runner::run_with;
use std::path::Path;

fn scenario(duration_s: f64) -> helistab::scenario::Scenario {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/recorded/as332l2_mpog.toml");
    let mut s = helistab::scenario::load(&file).unwrap();
    s.duration_s = duration_s;
    s
}

/// Its first two minutes: no footprint moves (nor does the outcome say so), every mode's residual is split at the
/// quasi-static band, and the modes beyond their tolerance are explained in `sim.warnings`.
#[test]
fn the_first_minutes_hold_and_their_disagreement_is_explained() {
    let s = scenario(120.0);
    let model = s.helicopter().unwrap();
    assert!(model.tyres.is_some(), "the type's own undercarriage");
    let (run, samples, summary) = run_in_process(&s, &model);
    assert!(run.onsets.is_empty(), "no onset: {:?}", run.onsets);
    let slip = samples
        .iter()
        .flat_map(|x| x.sim.wheels.iter().map(|w| w.slip_deck.norm()))
        .fold(0.0, f64::max);
    assert!(slip <= 1e-4, "a footprint moved by {slip:.2e} m");
    // The outcome's slide is the footprints' travel, not the hub's elastic sway over them (3.4 cm in these two
    // minutes, had it been counted).
    let slid = summary.outcome.slide_distance_m;
    assert!(slid <= 1e-4, "the outcome counts a slide of {slid:.2e} m");
    let split = &summary.agreement.residual_split;
    assert_eq!(split.modes.len(), 5, "{:?}", split.modes.keys());
    assert!(
        split.band_hz > 0.1 && split.band_hz < 5.0,
        "{}",
        split.band_hz
    );
    // Every mode departs from the rigid model beyond its tolerance (the scenario's finding, declared), and the
    // run says why: which part of the residual dominates, and what drives it.
    assert!(
        summary
            .agreement
            .modes
            .iter()
            .all(|m| m.model != "rigid_body" || m.reason == Some(helistab::ROS_BEYOND_TOLERANCE)),
        "{:?}",
        summary.agreement.modes
    );
    assert!(
        summary
            .sim
            .warnings
            .iter()
            .any(|w| w.contains("quasi-static band")
                && (w.contains("driven by") || w.contains("should represent"))),
        "a disagreement with no word of why: {:?}",
        summary.sim.warnings
    );
}

/// An hour of the record, where the rigid model's sliding ROS stays above 0.2: every wheel stays within 0.1 mm of
/// where it stood.
#[test]
fn an_hour_of_the_record_moves_no_wheel() {
    let s = scenario(3600.0);
    let model = s.helicopter().unwrap();
    let (mut slip, mut slide_ros) = (0.0f64, f64::INFINITY);
    let run = run_with(&s, &model, &mut |x, _| {
        for w in &x.sim.wheels {
            slip = slip.max(w.slip_deck.norm());
        }
        let rigid = &x.analytic.ros[helistab_analytic::Fidelity::RigidBody as usize];
        if let Some(r) = rigid.get(helistab::Mode::SlideExact) {
            slide_ros = slide_ros.min(r);
        }
    });
    assert!(run.failure.is_none(), "{:?}", run.failure);
    assert!(slide_ros > 0.2, "the premise: sliding ROS {slide_ros}");
    assert!(
        slip <= 1e-4,
        "a footprint moved by {slip:.2e} m over the hour"
    );
}
