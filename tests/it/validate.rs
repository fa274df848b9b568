//! `helistab validate`: CI asserts analytic/sim agreement on every shipped scenario through this test.

use crate::util::{read_json, repo};
use std::ffi::OsString;
use std::path::Path;

fn validate(dir: &Path, out: &Path) -> (i32, serde_json::Value) {
    let o = crate::util::helistab(&[
        OsString::from("validate"),
        OsString::from(dir),
        OsString::from("--out"),
        OsString::from(out),
    ]);
    let json = std::fs::read_to_string(out.join("validation.json"))
        .map(|t| serde_json::from_str(&t).unwrap());
    (o.code, json.unwrap_or(serde_json::Value::Null))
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
    // The findings about the paper's point-mass model (`[agreement.point_mass]`) are asserted and labelled by
    // model: it fails about N–S and N–P on the accelerating decks, and holds on the slow tilt.
    let scenario = |name: &str| {
        v["scenarios"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["scenario"] == name)
            .unwrap()
            .clone()
    };
    for name in ["dynamic_roll", "heave_sway"] {
        assert_eq!(
            scenario(name)["expected_disagreement"],
            serde_json::json!(["point_mass tip_NS", "point_mass tip_NP"]),
            "{name}"
        );
    }
    assert_eq!(
        scenario("tilt_ramp_tip")["expected_disagreement"],
        serde_json::json!([])
    );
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
    let o = crate::util::helistab(&[
        OsString::from("validate"),
        OsString::from(dir.path()),
        OsString::from("--out"),
        OsString::from(out.path()),
    ]);
    assert_eq!(o.code, 2, "{}", o.stdout);
    // Exit 2 says why on stderr, naming the file.
    assert!(
        o.stderr.contains("error:") && o.stderr.contains("broken.toml"),
        "{}",
        o.stderr
    );
}

/// A small scenario library in `root/scenarios/`: two quick shipped scenarios, one that misses its tolerances, and
/// the helicopters folder they refer to (`../helicopters/…`, not scenarios). Returns the scenario names, sorted by
/// file, with whether each must pass.
fn small_library(root: &Path) -> Vec<(&'static str, bool)> {
    let scenarios = root.join("scenarios");
    std::fs::create_dir_all(scenarios.join("reference")).unwrap();
    std::fs::create_dir_all(scenarios.join("helicopters")).unwrap();
    for f in ["reference.urdf", "reference.toml"] {
        std::fs::copy(
            repo("scenarios/helicopters").join(f),
            scenarios.join("helicopters").join(f),
        )
        .unwrap();
    }
    for f in ["dynamic_roll_deck_frame.toml", "gusts_rollover.toml"] {
        std::fs::copy(
            repo("scenarios/reference").join(f),
            scenarios.join("reference").join(f),
        )
        .unwrap();
    }
    // The deck-frame unload is 0.15 ms from the rigid-body crossing (its comments): a 1 µs tolerance must fail.
    let text = std::fs::read_to_string(repo("scenarios/reference/dynamic_roll_deck_frame.toml"))
        .unwrap()
        .replace("onset_time_s = 0.002", "onset_time_s = 0.000001");
    std::fs::write(scenarios.join("reference/strict_deck_frame.toml"), text).unwrap();
    vec![
        ("dynamic_roll_deck_frame", true),
        ("gusts_rollover", true),
        ("strict_deck_frame", false),
    ]
}

/// `helistab validate ARGS` in `cwd`: (exit code, stdout, stderr).
fn validate_in(cwd: &Path, args: &[&str]) -> (i32, String, String) {
    let o = crate::util::helistab_in(cwd, &[&["validate"], args].concat(), None);
    (o.code, o.stdout, o.stderr)
}

/// What a validation concludes about each scenario, without the timings (wall_s, real_time_factor).
fn verdicts(v: &serde_json::Value) -> Vec<serde_json::Value> {
    v["scenarios"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            let mut s = s.clone();
            let o = s.as_object_mut().unwrap();
            assert!(o.remove("wall_s").is_some() && o.remove("real_time_factor").is_some());
            s
        })
        .collect()
}

/// The rows of a validation's markdown table (after its header and separator): (scenario, pass column).
fn table_rows(table: &str) -> Vec<(String, String)> {
    let lines: Vec<&str> = table.lines().collect();
    assert!(lines[0].starts_with("| scenario | pass |"), "{table}");
    assert!(lines[1].starts_with("|---|---|"), "{table}");
    lines[2..]
        .iter()
        .map(|l| {
            let cells: Vec<&str> = l.split(" | ").collect();
            (
                cells[0].trim_start_matches("| ").to_string(),
                cells[1].to_string(),
            )
        })
        .collect()
}

/// Without arguments, validate runs `./scenarios` (skipping `helicopters/`) into `./out/validate`; each verdict is
/// its scenario's summary.json (agreement met and run completed); stdout is the table of validation.md, one row
/// per scenario with its verdict, then where the reports are.
#[test]
fn validate_defaults_to_scenarios_in_the_current_directory() {
    let cwd = tempfile::tempdir().unwrap();
    let expected = small_library(cwd.path());
    let (code, stdout, stderr) = validate_in(cwd.path(), &[]);
    // One scenario misses its tolerances: exit 1.
    assert_eq!(code, 1, "{stderr}");
    let out = cwd.path().join("out/validate");
    let v = read_json(&out.join("validation.json"));
    assert_eq!(v["pass"], false);
    assert_eq!(v["bad_input"], false);
    let scenarios = v["scenarios"].as_array().unwrap();
    let got: Vec<(&str, bool)> = scenarios
        .iter()
        .map(|s| {
            (
                s["scenario"].as_str().unwrap(),
                s["pass"].as_bool().unwrap(),
            )
        })
        .collect();
    assert_eq!(got, expected);
    for s in scenarios {
        let name = s["scenario"].as_str().unwrap();
        assert_eq!(
            s["file"].as_str().unwrap(),
            format!("scenarios/reference/{name}.toml")
        );
        let summary = read_json(&out.join(name).join("summary.json"));
        assert_eq!(
            s["pass"].as_bool().unwrap(),
            summary["agreement"]["pass"] == true && summary["completed"] == true,
            "{name}"
        );
        // Validation runs write no recordings.
        assert!(!out.join(name).join("recording.rrd").exists());
    }
    let md = std::fs::read_to_string(out.join("validation.md")).unwrap();
    assert_eq!(stdout, format!("{md}reports in out/validate\n"));
    let rows = table_rows(&md);
    let want: Vec<(String, String)> = expected
        .iter()
        .map(|(n, pass)| (n.to_string(), if *pass { "yes" } else { "**no**" }.into()))
        .collect();
    assert_eq!(rows, want, "{md}");
}

/// `--jobs 1` runs the same scenarios to the same verdicts as the default (one run per core).
#[test]
fn validate_with_one_job_gives_the_default_verdicts() {
    let cwd = tempfile::tempdir().unwrap();
    let expected = small_library(cwd.path());
    let (code_default, _, stderr) = validate_in(cwd.path(), &["scenarios", "--out", "default"]);
    assert_eq!(code_default, 1, "{stderr}");
    let (code_one, _, stderr) =
        validate_in(cwd.path(), &["scenarios", "--jobs", "1", "--out", "one"]);
    assert_eq!(code_one, code_default, "{stderr}");
    let one = read_json(&cwd.path().join("one/validation.json"));
    let default = read_json(&cwd.path().join("default/validation.json"));
    assert_eq!(one["pass"], default["pass"]);
    assert_eq!(verdicts(&one), verdicts(&default));
    assert_eq!(verdicts(&one).len(), expected.len());
    assert_eq!(
        table_rows(&std::fs::read_to_string(cwd.path().join("one/validation.md")).unwrap()),
        table_rows(&std::fs::read_to_string(cwd.path().join("default/validation.md")).unwrap())
    );
}

/// `--update-table FILE` puts the table between FILE's markers and keeps everything around them; a file without
/// the markers is an error naming it, and is left as it was.
#[test]
fn update_table_rewrites_only_the_marked_block() {
    let cwd = tempfile::tempdir().unwrap();
    small_library(cwd.path());
    let readme = cwd.path().join("README.md");
    let before = "# Title\n\nSome text | with a pipe.\n\n<!-- validation:begin -->\n";
    let after = "<!-- validation:end -->\n\nMore text after the table.\n";
    std::fs::write(
        &readme,
        format!("{before}| old | table |\n|---|---|\n{after}"),
    )
    .unwrap();
    let (code, stdout, stderr) = validate_in(
        cwd.path(),
        &["scenarios", "--out", "o", "--update-table", "README.md"],
    );
    assert_eq!(code, 1, "{stderr}");
    let md = std::fs::read_to_string(cwd.path().join("o/validation.md")).unwrap();
    assert!(stdout.starts_with(&md));
    assert_eq!(
        std::fs::read_to_string(&readme).unwrap(),
        format!("{before}{md}{after}")
    );
    assert!(!std::fs::read_to_string(&readme)
        .unwrap()
        .contains("| old |"));
    // Run again: the block is replaced, not added to.
    let (code, _, stderr) = validate_in(
        cwd.path(),
        &["scenarios", "--out", "o", "--update-table", "README.md"],
    );
    assert_eq!(code, 1, "{stderr}");
    let md = std::fs::read_to_string(cwd.path().join("o/validation.md")).unwrap();
    assert_eq!(
        std::fs::read_to_string(&readme).unwrap(),
        format!("{before}{md}{after}")
    );
    // No markers, or the markers in the wrong order: an error that names the file (a failed write, exit 1), and
    // the file is untouched.
    for text in [
        "no markers here\n",
        "A\n<!-- validation:end -->\nB\n<!-- validation:begin -->\nC\n",
    ] {
        let plain = cwd.path().join("plain.md");
        std::fs::write(&plain, text).unwrap();
        let (code, _, stderr) = validate_in(
            cwd.path(),
            &["scenarios", "--out", "o", "--update-table", "plain.md"],
        );
        assert_eq!(code, 1, "{stderr}");
        assert!(
            stderr.contains("plain.md") && stderr.contains("markers"),
            "{stderr}"
        );
        assert_eq!(std::fs::read_to_string(&plain).unwrap(), text);
    }
}

/// `validate --junit FILE` read back by junitparser: a suite per scenario, a case per mode and model with the
/// run's time; a scenario held to a tolerance it cannot meet fails each mode with the measured value against the
/// tolerance in the message; one that cannot be read is one errored case naming why. The exit codes stay those of
/// the validation (2: bad input).
#[test]
fn a_junit_report_is_read_back_by_a_junit_consumer() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("scenarios");
    std::fs::create_dir_all(&dir).unwrap();
    let roll = std::fs::read_to_string(repo("scenarios/reference/dynamic_roll_deck_frame.toml"))
        .unwrap()
        .replace(
            "\"../helicopters/",
            &format!("\"{}/", repo("scenarios/helicopters").display()),
        );
    std::fs::write(dir.join("roll.toml"), &roll).unwrap();
    assert!(roll.contains("ros_max_abs = 1e-3"));
    std::fs::write(
        dir.join("tight.toml"),
        roll.replace("ros_max_abs = 1e-3", "ros_max_abs = 1e-9"),
    )
    .unwrap();
    std::fs::write(dir.join("broken.toml"), "helicopter = \"nope.urdf\"\n").unwrap();
    let xml = tmp.path().join("report/junit.xml");
    let o = crate::util::helistab(&[
        OsString::from("validate"),
        OsString::from(&dir),
        OsString::from("--out"),
        OsString::from(tmp.path().join("out")),
        OsString::from("--junit"),
        OsString::from(&xml),
    ]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    let text = std::fs::read_to_string(&xml).unwrap();
    assert!(
        text.starts_with("<?xml") && text.contains("<testsuites"),
        "{text}"
    );
    let Some(report) = crate::util::read_junit(&xml) else {
        return;
    };
    let suites: Vec<&str> = report
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s[0].as_str().unwrap())
        .collect();
    assert_eq!(suites, ["broken", "roll", "tight"]);
    let cases = |k: usize| report[k][1].as_array().unwrap().clone();
    let broken = cases(0);
    assert_eq!(broken.len(), 1);
    assert_eq!(broken[0][2][0][0], "Error");
    assert!(
        broken[0][2][0][1].as_str().unwrap().contains("broken.toml"),
        "{broken:?}"
    );
    let modes = ["tip_NS", "tip_NP", "tip_PS", "slide_pivot", "slide_exact"];
    for (k, fails) in [(1, false), (2, true)] {
        let c = cases(k);
        let names: Vec<&str> = c.iter().map(|c| c[0].as_str().unwrap()).collect();
        assert_eq!(names, modes, "{c:?}");
        for case in &c {
            assert!(case[1].as_f64().unwrap() > 0.0, "the run's time: {case:?}");
            let results = case[2].as_array().unwrap();
            assert_eq!(results.is_empty(), !fails, "{case:?}");
            if fails {
                let message = results[0][1].as_str().unwrap();
                assert_eq!(results[0][0], "Failure");
                assert!(
                    message.contains("against ros_max_abs = 1.000e-9"),
                    "{message}"
                );
            }
        }
    }
}
