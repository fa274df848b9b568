//! Bad input through the command line: exit code 2 and one message naming the file, the key or element, and the
//! value. Nothing is written for a run that never started.

use crate::util::repo;
use std::path::{Path, PathBuf};

/// Runs `helistab ARGS…`; returns (exit code, stderr).
fn helistab<S: AsRef<std::ffi::OsStr>>(args: &[S]) -> (i32, String) {
    let o = crate::util::helistab(args);
    (o.code, o.stderr)
}

/// Runs `helistab run FILE --out <tmp>`; returns (exit code, stderr, out dir).
fn run(scenario: &Path) -> (i32, String, tempfile::TempDir) {
    let out = tempfile::tempdir().unwrap();
    let (code, stderr) = helistab(&[
        Path::new("run"),
        scenario,
        Path::new("--out"),
        &out.path().join("o"),
    ]);
    (code, stderr, out)
}

/// Writes a scenario next to a copy of the reference URDF and returns its path.
fn scenario_with(dir: &Path, text: &str) -> PathBuf {
    std::fs::create_dir_all(dir.join("helicopters")).unwrap();
    std::fs::copy(
        repo("scenarios/helicopters/reference.urdf"),
        dir.join("helicopters/reference.urdf"),
    )
    .unwrap();
    let path = dir.join("case.toml");
    std::fs::write(&path, text).unwrap();
    path
}

fn reference_scenario() -> String {
    std::fs::read_to_string(repo("scenarios/reference/tilt_ramp_tip.toml"))
        .unwrap()
        .replace(
            "../helicopters/reference.urdf",
            "helicopters/reference.urdf",
        )
}

fn assert_bad_input(text: &str, expect: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let path = scenario_with(dir.path(), text);
    let (code, stderr, out) = run(&path);
    assert_eq!(code, 2, "exit code; stderr: {stderr}");
    assert_eq!(stderr.lines().count(), 1, "one message: {stderr}");
    assert!(
        stderr.contains(&path.display().to_string()),
        "names the file: {stderr}"
    );
    for e in expect {
        assert!(stderr.contains(e), "mentions {e:?}: {stderr}");
    }
    assert!(!out.path().join("o").exists(), "nothing written");
}

#[test]
fn missing_scenario_file() {
    let (code, stderr, _d) = run(Path::new("/nonexistent/scenario.toml"));
    assert_eq!(code, 2);
    assert!(
        stderr.contains("/nonexistent/scenario.toml") && stderr.contains("cannot read"),
        "{stderr}"
    );
}

#[test]
fn unknown_key_names_line_and_key() {
    let text = reference_scenario().replace("mu = 0.65", "mu = 0.65\nfriction_cone = 4");
    assert_bad_input(&text, &["line 7", "unknown field `friction_cone`"]);
}

#[test]
fn wrong_type_names_the_key() {
    let text = reference_scenario().replace("mu = 0.65", "mu = \"high\"");
    assert_bad_input(&text, &["line 6", "mu", "invalid type"]);
}

#[test]
fn out_of_range_value_names_key_and_value() {
    let text = reference_scenario().replace("mu = 0.65", "mu = -0.2");
    assert_bad_input(&text, &["key `mu`", "-0.2"]);
}

#[test]
fn unknown_deck_motion_key_is_rejected() {
    let text = reference_scenario().replace("hold_s = 2.0", "hold_s = 2.0\nhold_for = 3.0");
    assert_bad_input(&text, &["unknown field `hold_for`"]);
}

#[test]
fn missing_urdf_names_the_urdf() {
    let dir = tempfile::tempdir().unwrap();
    let text = reference_scenario().replace("helicopters/reference.urdf", "helicopters/nope.urdf");
    let path = scenario_with(dir.path(), &text);
    let (code, stderr, _o) = run(&path);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("nope.urdf") && stderr.contains("cannot read"),
        "{stderr}"
    );
}

#[test]
fn urdf_with_two_wheels_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let path = scenario_with(dir.path(), &reference_scenario());
    let urdf = dir.path().join("helicopters/reference.urdf");
    let text = std::fs::read_to_string(&urdf)
        .unwrap()
        .replace("<sphere radius=\"0.05\"/>", "<box size=\"0.1 0.1 0.1\"/>");
    // All three become boxes: zero wheels.
    std::fs::write(&urdf, text).unwrap();
    let (code, stderr, _o) = run(&path);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("reference.urdf") && stderr.contains("expected exactly 3 wheels, found 0"),
        "{stderr}"
    );
}

/// A run that fails part way (here: g = 5000 m/s² pushes the soft contacts ~0.14 m into the deck, beyond the
/// health bound of 0.05 m) exits 1, says where it stopped, still writes what it computed, and passes nothing.
#[test]
fn a_run_that_fails_part_way_flushes_its_outputs() {
    let dir = tempfile::tempdir().unwrap();
    let text = reference_scenario().replace("mu = 0.65", "mu = 0.65\ngravity_m_s2 = 5000.0");
    let path = scenario_with(dir.path(), &text);
    let (code, stderr, out) = run(&path);
    assert_eq!(code, 1, "{stderr}");
    assert!(
        stderr.contains("run stopped at t =") && stderr.contains("penetrates the deck"),
        "{stderr}"
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.path().join("o/summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["completed"], false);
    assert!(summary["failure"].as_str().unwrap().contains("penetrates"));
    // Nothing is asserted of a run that did not reach its end: no mode passes.
    assert_eq!(summary["agreement"]["pass"], false);
    let modes = summary["agreement"]["modes"].as_array().unwrap();
    // tilt_ramp_tip compares the rigid-body and the point-mass model: five modes each.
    assert_eq!(modes.len(), 10);
    for m in modes {
        assert_eq!(m["pass"], false, "{m}");
        assert!(
            m["reason"].as_str().unwrap().contains("stopped early"),
            "{m}"
        );
    }
    // The recording of the steps before the failure is complete: Rerun's own verifier accepts it.
    crate::util::verify_rrd(&out.path().join("o/recording.rrd"));
    assert!(out.path().join("o/timeseries.csv").exists());
}

/// `validate` on a folder without scenarios is bad input (exit 2), not a validation that passes.
#[test]
fn validate_of_a_folder_without_scenarios_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(dir.path().join("empty/helicopters")).unwrap();
    std::fs::write(dir.path().join("empty/helicopters/x.toml"), "").unwrap();
    let (code, stderr) = helistab(&[
        Path::new("validate"),
        &dir.path().join("empty"),
        Path::new("--out"),
        &dir.path().join("out"),
    ]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("no scenario files") && stderr.contains("empty"),
        "{stderr}"
    );
    assert!(!dir.path().join("out/validation.json").exists());
}

/// An output that cannot be written (here the out folder would be below a regular file) is a failed write: exit
/// 1, one message naming the path. A recording path below a regular file fails the same way, and the summary and
/// time series are still written.
#[test]
fn an_output_that_cannot_be_written_exits_1_naming_the_path() {
    let dir = tempfile::tempdir().unwrap();
    let blocker = dir.path().join("a_file");
    std::fs::write(&blocker, "not a folder").unwrap();
    let scenario = repo("scenarios/reference/dynamic_roll_deck_frame.toml");
    let out = blocker.join("o");
    let (code, stderr) = helistab(&[Path::new("run"), &scenario, Path::new("--out"), &out]);
    assert_eq!(code, 1, "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.contains(&out.display().to_string()) && stderr.contains("cannot write"),
        "{stderr}"
    );
    assert_eq!(std::fs::read_to_string(&blocker).unwrap(), "not a folder");

    let out = dir.path().join("ok");
    let rrd = blocker.join("run.rrd");
    let (code, stderr) = helistab(&[
        Path::new("run"),
        &scenario,
        Path::new("--out"),
        &out,
        Path::new("--rrd"),
        &rrd,
    ]);
    assert_eq!(code, 1, "{stderr}");
    assert!(
        stderr.contains(&rrd.display().to_string()) && stderr.contains("cannot write"),
        "{stderr}"
    );
    // The message says what is wrong with the path, not the OS's "File exists".
    assert!(
        stderr.contains(&format!("{} is a file, not a folder", blocker.display())),
        "{stderr}"
    );
    assert!(out.join("summary.json").exists() && out.join("timeseries.csv").exists());
}

#[test]
fn bytes_that_are_not_utf8_are_named_by_line_and_a_bom_is_accepted() {
    let dir = tempfile::tempdir().unwrap();
    let text = reference_scenario().replacen("mu = 0.65", "mu = 0.65 # \u{00e9}", 1);
    let line = text.lines().position(|l| l.starts_with("mu = ")).unwrap() + 1;
    // Latin-1 for é: one byte 0xe9, not UTF-8.
    let bytes = text.replacen('\u{00e9}', "\u{0001}", 1).into_bytes();
    let bytes: Vec<u8> = bytes
        .into_iter()
        .map(|b| if b == 1 { 0xe9 } else { b })
        .collect();
    let path = scenario_with(dir.path(), "");
    std::fs::write(&path, &bytes).unwrap();
    let (code, e, _) = run(&path);
    assert!(
        code == 2
            && e.contains("case.toml")
            && e.contains(&format!("line {line}"))
            && e.contains("not UTF-8"),
        "{e}"
    );
    // A byte-order mark: accepted in a scenario and in a ros cases file alike.
    let mut with_bom = b"\xEF\xBB\xBF".to_vec();
    with_bom.extend_from_slice(
        reference_scenario()
            .replace("duration_s = 70.0", "duration_s = 0.1")
            .as_bytes(),
    );
    std::fs::write(&path, with_bom).unwrap();
    let (code, e, _) = run(&path);
    assert_eq!(code, 0, "{e}");
    let cases = dir.path().join("cases.json");
    std::fs::write(&cases, b"\xEF\xBB\xBF[]").unwrap();
    let (code, e) = helistab(&[Path::new("ros"), Path::new("--cases"), &cases]);
    assert_eq!(code, 0, "{e}");
}

#[test]
fn a_folder_where_a_file_is_named_is_refused_at_its_key() {
    let dir = tempfile::tempdir().unwrap();
    let text = reference_scenario().replace("\"helicopters/reference.urdf\"", "\"helicopters\"");
    let path = scenario_with(dir.path(), &text);
    let (code, e, _) = run(&path);
    assert!(
        code == 2 && e.contains("key `helicopter`") && e.contains("names a folder"),
        "{e}"
    );
}
