//! `[loading]` and `tilt_ramp.direction_deg` against closed forms: the reference body's N–S tipping angle on a
//! roll ramp is atan((LY·CGX − FR·CGY)/(FR·CGZ)) (Eq. 16 with the port wheel unloaded), whatever its mass.

use crate::util::{repo, summary_of};
use helistab::summary::Summary;

/// The reference body (scenarios/helicopters/reference.urdf): main wheels at x = FR, y = ±LY; CoG (CGX, 0, CGZ).
const FR: f64 = 5.0;
const LY: f64 = 1.22;
const CGX: f64 = 4.0;
const CGZ: f64 = 1.6;

/// reference/tilt_ramp_tip with `edit` applied to its text, run from a temporary folder.
fn tilt_ramp_tip_with(edit: impl Fn(String) -> String) -> Summary {
    let text = std::fs::read_to_string(repo("scenarios/reference/tilt_ramp_tip.toml")).unwrap();
    let urdf = repo("scenarios/helicopters/reference.urdf");
    let text = text.replace(
        "\"../helicopters/reference.urdf\"",
        &format!("{:?}", urdf.display().to_string()),
    );
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("tilt.toml");
    std::fs::write(&file, edit(text)).unwrap();
    summary_of(file)
}

fn tip_ns_roll_deg(s: &Summary, model: &str) -> f64 {
    let list = if model == "sim" {
        &s.sim.zero_crossings
    } else {
        &s.analytic.zero_crossings
    };
    list.iter()
        .find(|z| z.mode == "tip_NS" && z.model == model)
        .unwrap_or_else(|| panic!("no {model} tip_NS crossing"))
        .deck_roll_deg
}

#[test]
fn a_shifted_cog_tips_where_the_closed_form_says_and_the_mass_does_not_move_it() {
    let (dy, dz) = (0.1, 0.4);
    let s =
        tilt_ramp_tip_with(|t| t + &format!("\n[loading]\ncg_shift_body_m = [0.0, {dy}, {dz}]\n"));
    let expected = ((LY * CGX - FR * dy) / (FR * (CGZ + dz)))
        .atan()
        .to_degrees();
    assert!((expected - 23.653).abs() < 0.001, "{expected}");
    // 0.02°: tilt_ramp_tip's own onset_angle_deg (0.04 s of its ramp); the simulation leans 0.005° early.
    for model in ["rigid_body", "point_mass", "sim"] {
        let got = tip_ns_roll_deg(&s, model);
        assert!(
            (got - expected).abs() < 0.02,
            "{model}: {got}° against {expected}°"
        );
    }
    // Twice the mass (and inertia): the same tipping angle, in the statics and in the simulation.
    let heavy = tilt_ramp_tip_with(|t| t + "\n[loading]\nmass_kg = 10000.0\n");
    let base = ((LY * CGX) / (FR * CGZ)).atan().to_degrees();
    for model in ["rigid_body", "sim"] {
        let got = tip_ns_roll_deg(&heavy, model);
        assert!((got - base).abs() < 0.02, "{model}: {got}° against {base}°");
    }
}

#[test]
fn a_downhill_direction_of_zero_is_the_roll_ramp() {
    let roll = tilt_ramp_tip_with(|t| t);
    let direction = tilt_ramp_tip_with(|t| t.replace("axis = \"roll\"", "direction_deg = 0.0"));
    assert_eq!(
        tip_ns_roll_deg(&roll, "rigid_body"),
        tip_ns_roll_deg(&direction, "rigid_body")
    );
    assert_eq!(roll.sim.zero_crossings, direction.sim.zero_crossings);
}
