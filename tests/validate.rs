//! `helistab validate`: CI asserts analytic/sim agreement on every shipped scenario through this test.

use std::path::{Path, PathBuf};
use std::process::Command;

fn repo(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

fn validate(dir: &Path, out: &Path) -> (i32, serde_json::Value) {
    let o = Command::new(env!("CARGO_BIN_EXE_helistab"))
        .arg("validate")
        .arg(dir)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    let json = std::fs::read_to_string(out.join("validation.json"))
        .map(|t| serde_json::from_str(&t).unwrap());
    (
        o.status.code().unwrap(),
        json.unwrap_or(serde_json::Value::Null),
    )
}

#[test]
fn every_shipped_scenario_meets_its_tolerances() {
    let out = tempfile::tempdir().unwrap();
    let (code, v) = validate(&repo("scenarios"), out.path());
    assert_eq!(code, 0, "{v:#}");
    assert_eq!(v["pass"], true);
    let names: Vec<&str> = v["scenarios"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["scenario"].as_str().unwrap())
        .collect();
    for expected in ["tilt_ramp_tip", "tilt_ramp_slide", "dynamic_roll"] {
        assert!(names.contains(&expected), "{names:?}");
    }
    assert!(std::fs::read_to_string(out.path().join("validation.md"))
        .unwrap()
        .contains("| tilt_ramp_tip | yes |"));
}

#[test]
fn a_missed_tolerance_exits_1_and_bad_input_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(repo("scenarios/reference/tilt_ramp_tip.toml"))
        .unwrap()
        .replace(
            "../helicopters/reference.urdf",
            &repo("scenarios/helicopters/reference.urdf")
                .display()
                .to_string(),
        )
        // The sim leans 0.005° early (soft contacts): a 1e-4° tolerance must fail.
        .replace("onset_angle_deg = 0.02", "onset_angle_deg = 0.0001");
    std::fs::write(dir.path().join("strict.toml"), &text).unwrap();
    let out = tempfile::tempdir().unwrap();
    let (code, v) = validate(dir.path(), out.path());
    assert_eq!(code, 1, "{v:#}");
    assert!(v["scenarios"][0]["problems"][0]
        .as_str()
        .unwrap()
        .contains("tip_NS"));

    std::fs::write(dir.path().join("broken.toml"), "mu = ").unwrap();
    let (code, v) = validate(dir.path(), out.path());
    assert_eq!(code, 2, "{v:#}");
}
