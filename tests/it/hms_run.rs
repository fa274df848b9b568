//! Every run's `hms` block (summary.json) from its own deck, against the standard's definitions worked by hand: a
//! heaving deck's SHR and heave, a deck held at a tilt's MSI and inclination.

use crate::util::repo;

fn hms_of(text: &str) -> helistab::hms::deck::HmsSummary {
    let scenario =
        helistab::scenario::parse(&repo("scenarios/reference/hms_case.toml"), text.to_string())
            .unwrap();
    let model = scenario.helicopter().unwrap();
    let (run, samples) = helistab::runner::run(&scenario, &model);
    assert!(run.failure.is_none(), "{:?}", run.failure);
    let h = run.hms.unwrap();
    // The last step carries the display the summary gives (timeseries.csv's `hms_*` columns).
    let last = samples.last().unwrap().hms.unwrap();
    assert_eq!(
        (last.msi, last.shr_m_s, last.wsi_pct),
        (h.msi, h.shr_m_s, h.wsi_pct)
    );
    assert_eq!(last.landing_status.name(), h.landing_status);
    h
}

/// A vessel heaving A = 1.5 m at T = 10 s for six periods: SHR = 2·(2πA/T)/√2 = 1.33 → 1.3 m/s, the largest
/// displacement from the mean level A, no tilt (MSI 0), over the whole run (shorter than 20 min), and red (SHR at
/// the 1.3 m/s limit, its 2-min minimum too).
#[test]
fn a_heaving_deck_gives_its_shr_and_heave() {
    let h = hms_of(
        r#"
helicopter = "../helicopters/reference.urdf"
mu = 0.65
duration_s = 60.0
[deck_motion]
kind = "vessel"
centre_deck_m = [4.0, 0.0, 0.0]
heave = [{ amplitude = 1.5, period_s = 10.0 }]
"#,
    );
    assert_eq!(h.windows, "whole_run");
    assert_eq!(h.motion_window_s, 60.0);
    let shr = 2.0 * (2.0 * std::f64::consts::PI * 1.5 / 10.0) / 2f64.sqrt();
    assert_eq!(h.shr_m_s, Some(helistab::hms::quantities::round1(shr)));
    assert!((h.heave_max_m.unwrap() - 1.5).abs() < 1e-3, "{h:?}");
    assert_eq!(h.msi, Some(0.0));
    assert_eq!(h.wsi_pct, Some(0.0));
    assert_eq!(h.landing_status, "red");
}

/// A deck tilted to 5° (in 5 s) and held: the largest MSI is 10 × 5 = 50.0, the inclination and the roll 5°, and
/// the status red (past the default 3° roll limit).
#[test]
fn a_deck_held_at_a_tilt_gives_ten_times_its_degrees() {
    let h = hms_of(
        r#"
helicopter = "../helicopters/reference.urdf"
mu = 0.65
duration_s = 30.0
[deck_motion]
kind = "tilt_ramp"
axis = "roll"
hold_s = 1.0
rate_deg_s = 1.0
max_deg = 5.0
"#,
    );
    assert_eq!(h.msi, Some(50.0), "{h:?}");
    assert!((h.inclination_max_deg.unwrap() - 5.0).abs() < 1e-9);
    assert!((h.roll_max_deg.unwrap() - 5.0).abs() < 1e-9);
    assert_eq!(h.landing_status, "red");
}

/// A helideck MRU's record as most of them write it — roll, pitch, heading and heave only, at 2 Hz — read with
/// `translations = ["heave"]`: surge and sway are zero by that declaration and the summary says so, and the heave
/// comes through to the HMS (amplitude 0.8 m at 8 s: SHR 2·(2π·0.8/8)/√2 = 0.89 → 0.9 m/s).
#[test]
fn a_heave_only_mru_record_is_read_as_declared() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("mru.csv");
    let mut text = String::from("time_s,roll_deg,pitch_deg,yaw_deg,heave_m\n");
    for k in 0..=240 {
        let t = k as f64 * 0.5;
        let heave = 0.8 * (2.0 * std::f64::consts::PI * t / 8.0).sin();
        text += &format!("{t},0,0,0,{heave}\n");
    }
    std::fs::write(&csv, text).unwrap();
    let scenario_text = format!(
        r#"
helicopter = "{}"
mu = 0.65
duration_s = 96.0
[deck_motion]
kind = "mru_csv"
file = "{}"
mru_deck_m = [4.0, 0.0, 0.0]
translations = ["heave"]
"#,
        repo("scenarios/helicopters/reference.urdf").display(),
        csv.display()
    );
    let file = dir.path().join("heave_only.toml");
    let scenario = helistab::scenario::parse(&file, scenario_text).unwrap();
    let model = scenario.helicopter().unwrap();
    let (run, _, summary) = crate::util::run_in_process(&scenario, &model);
    assert!(
        summary
            .sim
            .warnings
            .iter()
            .any(|w| w.contains("holds no surge or sway")),
        "{:?}",
        summary.sim.warnings
    );
    let h = run.hms.unwrap();
    assert_eq!(h.shr_m_s, Some(0.9), "{h:?}");
    assert!((h.heave_max_m.unwrap() - 0.8).abs() < 0.01, "{h:?}");
    assert_eq!(h.msi, Some(0.0));
}
