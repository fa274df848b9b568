//! The post-onset dynamics against an independent answer: a rigid body on its rolling wheels, given a rectangular
//! pulse of horizontal deck acceleration square to its N–P axis, overturns only if the pulse outlasts the critical
//! duration of `references::rocking_critical_pulse_s` (the energy balance about the wheel axis, with the CoG
//! passing over the sphere centres' line). Friction is high enough that the body cannot slide.

use crate::util::repo;
use helistab::outcome::OutcomeKind;
use helistab_analytic::references::{rocking_critical_pulse_s, RockingBody};
use helistab_analytic::TipAxis;

/// The reference body about N–P, the deck-plane direction (degrees from starboard towards aft) of the axis normal
/// that points at the lifting wheel, and the static tipping acceleration.
fn reference_np() -> (RockingBody, f64, f64) {
    let scenario = helistab::scenario::load(&repo("scenarios/reference/pulse_tip.toml")).unwrap();
    let model = scenario.helicopter().unwrap();
    let r = model.wheels[0].radius;
    let body = RockingBody::about(
        model.geometry(),
        &model.inertia_cog_body,
        model.mass,
        TipAxis::NP,
        r,
    );
    let n = model.geometry().axis(TipAxis::NP).n_body;
    let g = scenario.g_world.norm();
    (body, n.x.atan2(n.y).to_degrees(), body.static_tip_accel(g))
}

/// The outcome of the pulse of `a` (m/s²) for `t_pulse` (s), at a step that puts both edges on step boundaries.
fn outcome(a: f64, t_pulse: f64, direction_deg: f64) -> (OutcomeKind, helistab::outcome::Outcome) {
    // About 1 kHz, an integer number of steps in the pulse and in the 1 s before it.
    let n = (t_pulse * 1000.0).round();
    let dt = t_pulse / n;
    let start_s = (1.0 / dt).round() * dt;
    let text = format!(
        r#"
helicopter = "../helicopters/reference.urdf"
mu = 5.0
duration_s = {duration}
[deck_motion]
kind = "pulse"
amplitude_m_s2 = {a}
duration_s = {t_pulse}
start_s = {start_s}
direction_deg = {direction_deg}
[solver]
step_hz = {hz}
"#,
        duration = start_s + t_pulse + 1.0,
        hz = 1.0 / dt,
    );
    let scenario =
        helistab::scenario::parse(&repo("scenarios/reference/pulse_case.toml"), text).unwrap();
    let model = scenario.helicopter().unwrap();
    let (run, _) = helistab::runner::run(&scenario, &model);
    assert!(run.failure.is_none(), "{:?}", run.failure);
    let o = run.outcome;
    (o.kind.expect("the pulse tips the body onto two wheels"), o)
}

/// Just short of the critical duration the body rocks back onto its wheels; just past it, it overturns — at 1.3,
/// 2 and 4 × the static tipping acceleration, within 1 % of the reference's duration.
#[test]
fn a_pulse_overturns_the_body_only_past_its_critical_duration() {
    let (body, direction_deg, a_s) = reference_np();
    let g = helistab_analytic::STANDARD_GRAVITY;
    for k in [1.3, 2.0, 4.0] {
        let a = k * a_s;
        let t_c = rocking_critical_pulse_s(&body, a, g).unwrap();
        let (short, o_short) = outcome(a, 0.99 * t_c, direction_deg);
        let (long, o_long) = outcome(a, 1.01 * t_c, direction_deg);
        eprintln!(
            "a = {k} a_s, T_c = {t_c:.5} s: 0.99 T_c {short:?} (tilt {:.2}°), 1.01 T_c {long:?} (tilt {:.2}°)",
            o_short.max_tilt_rel_deg, o_long.max_tilt_rel_deg
        );
        assert_eq!(
            short,
            OutcomeKind::Recovered,
            "{k} a_s, 0.99 T_c: {o_short:?}"
        );
        assert_eq!(
            long,
            OutcomeKind::TippedOver,
            "{k} a_s, 1.01 T_c: {o_long:?}"
        );
        assert_eq!(o_long.axis.as_deref(), Some("NP"));
        // No slide (1 cm: the shipped pulse measures 0 mm of the material points' path when it tips and 7 mm at 240 Hz
        // when it recovers; μ = 5 holds them), no airframe on the deck before the decision.
        assert!(o_short.slide_distance_m < 0.01 && o_long.slide_distance_m < 0.01);
        assert!(o_long
            .body_contact_t_s
            .is_none_or(|t| t > o_long.t_s.unwrap()));
    }
}
