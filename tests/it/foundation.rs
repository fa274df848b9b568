//! The foundation slice end to end, as CI asserts it: the reference helicopter on the tilt ramp.

use crate::util::repo;
use helistab::{run_scenario, RunOptions};
use helistab_analytic::references::static_roll_tip_angle_ns;
use helistab_models::load_urdf;

#[test]
fn tilt_ramp_tip_unloads_the_port_wheel_at_the_analytic_angle() {
    let out = tempfile::tempdir().unwrap();
    let opts = RunOptions {
        scenario: repo("scenarios/reference/tilt_ramp_tip.toml"),
        out_dir: Some(out.path().to_path_buf()),
        ..RunOptions::default()
    };
    let outcome = run_scenario(&opts).expect("the shipped scenario runs");
    assert!(outcome.failure.is_none());
    let summary = &outcome.summary;

    // The analytic crossing, derived by hand: the deck turns at ω = 0.5°/s about the x axis through N, so the CoG
    // (1.6 m above that axis) has a centripetal acceleration ω²·CGZ towards it and the specific force in the deck
    // frame is (0, g·sin φ, −(g·cos φ − ω²·CGZ)). ROS_NS = 0 where g·sin φ / (g·cos φ − ω²·CGZ) = 0.61
    // (= (LY·CGX − FR·CGY)/(FR·CGZ)), solved here by bisection. Statically (ω = 0) it is atan(0.61) = 31.383°.
    let model = load_urdf(&repo("scenarios/helicopters/reference.urdf")).unwrap();
    let phi_static = static_roll_tip_angle_ns(model.geometry()).to_degrees();
    assert!((phi_static - 0.61f64.atan().to_degrees()).abs() < 1e-12);
    let (g, w, cgz) = (
        helistab_analytic::STANDARD_GRAVITY,
        0.5f64.to_radians(),
        1.6,
    );
    let residual = |phi: f64| g * phi.sin() - 0.61 * (g * phi.cos() - w * w * cgz);
    let (mut lo, mut hi) = (0.5, 0.6);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if residual(lo) * residual(mid) <= 0.0 {
            hi = mid
        } else {
            lo = mid
        }
    }
    let phi_dynamic = lo.to_degrees();
    let z = summary
        .analytic
        .zero_crossings
        .iter()
        .find(|z| z.mode == "tip_NS" && z.model == "rigid_body")
        .expect("the analytic ROS about N–S crosses zero");
    // 1e-7°: the harness refines the crossing to 1e-9 s, i.e. 5e-10° of roll.
    assert!(
        (z.deck_roll_deg - phi_dynamic).abs() < 1e-7,
        "analytic crossing at {}° vs {phi_dynamic}°",
        z.deck_roll_deg
    );
    // The centripetal term moves it by −3.7e-4° from the static closed form.
    assert!((z.deck_roll_deg - phi_static).abs() < 5e-4);

    // The simulated port-wheel unload within 0.02° of the analytic crossing. Why 0.02°: the validated solver
    // settings reach 0.005° (soft-contact compliance tilts the body ~1e-4 rad towards the tipping side); 0.02° is
    // ten steps of the ramp and is exceeded by any frame, lever-arm or frozen-contact error (each ≥ 0.1°).
    // The sim's zero crossing is the ROS from the measured forces reaching 0 (Eq. 16: the port wheel's reaction).
    let sim_zero = summary
        .sim
        .zero_crossings
        .iter()
        .find(|z| z.mode == "tip_NS")
        .expect("the port wheel's reaction reaches zero");
    let err = sim_zero.deck_roll_deg - z.deck_roll_deg;
    assert!(
        err.abs() < 0.02,
        "sim unload at {}°, analytic {}°",
        sim_zero.deck_roll_deg,
        z.deck_roll_deg
    );
    // The unload event fires at 1 % of m·g, before. By Eq. 16, F_RP = 0.01·m·g means ROS = 0.01·d_P/(d_G·cos φ)
    // with d_P = 2.370 m and d_G = 0.948 m from the N–S axis: ROS = 0.0292 at φ = 31.38°. On a tilt
    // ROS_NS = 1 − tan φ / tan φ_c, so dROS/dφ = −sec²φ / 0.61 = −2.25 per rad: the event leads by 0.74°.
    let unload = summary
        .sim
        .onsets
        .iter()
        .find(|o| o.kind == "unload" && o.wheel.as_deref() == Some("P"))
        .expect("the port wheel unloads");
    let lead = sim_zero.deck_roll_deg - unload.deck_roll_deg;
    let (d_p, d_g) = (
        2.0 * 5.0 * 1.22 / 5.0f64.hypot(1.22),
        4.0 * 1.22 / 5.0f64.hypot(1.22),
    );
    let phi = z.deck_roll_deg.to_radians();
    let expected = (0.01 * d_p / (d_g * phi.cos())) / (1.0 / (phi.cos().powi(2) * 0.61));
    assert!(
        (lead - expected.to_degrees()).abs() < 0.05,
        "unload event {lead}° before the zero crossing, expected {}°",
        expected.to_degrees()
    );
    // The port wheel is the first to unload, and it lifts off after unloading.
    let first = summary
        .sim
        .onsets
        .iter()
        .min_by(|a, b| a.t.total_cmp(&b.t))
        .unwrap();
    assert_eq!(
        (first.kind.as_str(), first.wheel.as_deref()),
        ("unload", Some("P"))
    );
    assert!(summary
        .sim
        .onsets
        .iter()
        .any(|o| o.kind == "liftoff" && o.wheel.as_deref() == Some("P") && o.t > unload.t));

    let ns = summary
        .agreement
        .modes
        .iter()
        .find(|m| m.mode == "tip_NS")
        .unwrap();
    assert!(ns.pass && summary.agreement.pass, "{:?}", summary.agreement);

    // The files a user is promised.
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.path().join("summary.json")).unwrap())
            .unwrap();
    for key in ["scenario", "helicopter", "duration_s", "steps"] {
        assert!(json.get(key).is_some(), "summary.json lacks {key}");
    }
    assert_eq!(json["analytic"]["zero_crossings"][0]["mode"], "tip_NS");
    let rrd = std::fs::read(out.path().join("recording.rrd")).unwrap();
    assert!(
        rrd.starts_with(b"RRF2") && rrd.len() > 100_000,
        "recording.rrd is {} bytes",
        rrd.len()
    );
    assert!(out.path().join("timeseries.csv").exists());
}

#[test]
fn two_runs_give_identical_summaries() {
    let run = || {
        let out = tempfile::tempdir().unwrap();
        let opts = RunOptions {
            scenario: repo("scenarios/reference/tilt_ramp_tip.toml"),
            out_dir: Some(out.path().to_path_buf()),
            no_rrd: true,
            ..RunOptions::default()
        };
        run_scenario(&opts).unwrap();
        std::fs::read(out.path().join("summary.json")).unwrap()
    };
    assert_eq!(run(), run(), "the simulation must be deterministic");
}
