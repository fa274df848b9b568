//! `helistab run`'s options through the command line: `--json` prints the summary that summary.json holds,
//! `--rrd PATH` puts the recording at PATH, `--no-rrd` writes none, and the default stdout table says what
//! summary.json says (one row per mode); a reader that closes stdout early is not an error.

use crate::util::{read_json, repo};
use std::path::{Path, PathBuf};

/// `helistab ARGS` from the repository root: (exit code, stdout, stderr).
fn helistab(args: &[&std::ffi::OsStr]) -> (i32, String, String) {
    let o = crate::util::helistab(args);
    (o.code, o.stdout, o.stderr)
}

/// `helistab run SCENARIO --out OUT EXTRA…`, which must succeed: its stdout.
fn run(scenario: &Path, out: &Path, extra: &[&str]) -> String {
    let mut args = vec![
        "run".as_ref(),
        scenario.as_os_str(),
        "--out".as_ref(),
        out.as_os_str(),
    ];
    args.extend(extra.iter().map(std::ffi::OsStr::new));
    let (code, stdout, stderr) = helistab(&args);
    assert_eq!(code, 0, "helistab {args:?}: {stderr}");
    stdout
}

/// The .rrd files anywhere under `dir`.
fn rrd_files(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rrd") {
                found.push(p);
            }
        }
    }
    found
}

#[test]
fn json_prints_the_summary_that_summary_json_holds() {
    let out = tempfile::tempdir().unwrap();
    let stdout = run(
        &repo("scenarios/reference/gusts_rollover.toml"),
        out.path(),
        &["--json", "--no-rrd"],
    );
    // stdout is the JSON document alone (no table, no "outputs in" line).
    let printed: serde_json::Value = serde_json::from_str(&stdout).expect("stdout is JSON");
    let written = read_json(&out.path().join("summary.json"));
    assert_eq!(printed, written);
    assert_eq!(printed["scenario"], "gusts_rollover");
    assert!(!stdout.contains("outputs in"));
}

#[test]
fn rrd_puts_the_recording_at_its_path_and_not_in_the_out_dir() {
    let out = tempfile::tempdir().unwrap();
    let elsewhere = tempfile::tempdir().unwrap();
    let rrd = elsewhere.path().join("sub/run.rrd");
    run(
        &repo("scenarios/reference/dynamic_roll_deck_frame.toml"),
        out.path(),
        &["--rrd", rrd.to_str().unwrap()],
    );
    assert!(
        std::fs::read(&rrd).unwrap().starts_with(b"RRF2"),
        "a recording at {}",
        rrd.display()
    );
    crate::util::verify_rrd(&rrd);
    assert_eq!(rrd_files(elsewhere.path()), vec![rrd]);
    assert!(out.path().join("summary.json").exists());
    assert!(out.path().join("timeseries.csv").exists());
    assert_eq!(rrd_files(out.path()), Vec::<PathBuf>::new());
}

#[test]
fn no_rrd_writes_no_recording_and_conflicts_with_rrd() {
    let out = tempfile::tempdir().unwrap();
    let scenario = repo("scenarios/reference/dynamic_roll_deck_frame.toml");
    run(&scenario, out.path(), &["--no-rrd"]);
    assert!(out.path().join("summary.json").exists());
    assert!(out.path().join("timeseries.csv").exists());
    assert_eq!(rrd_files(out.path()), Vec::<PathBuf>::new());
    // Without the option the same run writes <out>/recording.rrd (the option is what removed it).
    let with = tempfile::tempdir().unwrap();
    run(&scenario, with.path(), &[]);
    assert_eq!(
        rrd_files(with.path()),
        vec![with.path().join("recording.rrd")]
    );
    // Both at once is a usage error (clap: exit 2), and nothing is written.
    let both = tempfile::tempdir().unwrap();
    let o = both.path().join("o");
    let (code, _, stderr) = helistab(&[
        "run".as_ref(),
        scenario.as_os_str(),
        "--out".as_ref(),
        o.as_os_str(),
        "--no-rrd".as_ref(),
        "--rrd".as_ref(),
        both.path().join("r.rrd").as_os_str(),
    ]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("--no-rrd"), "{stderr}");
    assert!(!o.exists());
}

/// One parsed row of the stdout table: mode, analytic t, its tilt, sim t, its tilt, max|dROS|, pass column.
#[derive(Debug)]
struct TableRow {
    mode: String,
    analytic_t: Option<f64>,
    analytic_tilt: Option<f64>,
    sim_t: Option<f64>,
    sim_tilt: Option<f64>,
    max_dros: f64,
    pass: String,
}

fn parse_row(line: &str) -> TableRow {
    let tokens: Vec<&str> = line.split_whitespace().collect();
    let mut k = 0;
    // A time is "12.345 s" (two tokens), an angle "1.234°", an absent value "—".
    let time = |k: &mut usize| {
        *k += 1;
        match tokens[*k - 1] {
            "—" => None,
            v => {
                assert_eq!(tokens[*k], "s", "{line}");
                *k += 1;
                Some(v.parse::<f64>().unwrap())
            }
        }
    };
    let angle = |k: &mut usize| {
        *k += 1;
        match tokens[*k - 1] {
            "—" => None,
            v => Some(v.strip_suffix('°').unwrap().parse::<f64>().unwrap()),
        }
    };
    let mode = tokens[0].to_string();
    k += 1;
    let analytic_t = time(&mut k);
    let analytic_tilt = angle(&mut k);
    let sim_t = time(&mut k);
    let sim_tilt = angle(&mut k);
    let max_dros = tokens[k].parse::<f64>().unwrap();
    let pass = tokens[k + 1..].join(" ");
    TableRow {
        mode,
        analytic_t,
        analytic_tilt,
        sim_t,
        sim_tilt,
        max_dros,
        pass,
    }
}

/// The tilt (hypot of deck roll and pitch, degrees) of the zero crossing of `mode` at `t` in `list`, which must hold
/// one.
fn tilt_at(list: &serde_json::Value, mode: &str, model: &str, t: f64) -> f64 {
    let z = list
        .as_array()
        .unwrap()
        .iter()
        .find(|z| z["mode"] == mode && z["model"] == model && z["t"].as_f64() == Some(t))
        .unwrap_or_else(|| panic!("a {model} {mode} zero crossing at {t} s: {list:#}"));
    z["deck_roll_deg"]
        .as_f64()
        .unwrap()
        .hypot(z["deck_pitch_deg"].as_f64().unwrap())
}

/// The table's numbers are summary.json's, rounded as printed: times and tilts to 3 decimals (±0.0005), max|dROS|
/// to 3 significant digits.
fn check_table(scenario: &str) -> Vec<TableRow> {
    let out = tempfile::tempdir().unwrap();
    let stdout = run(&repo(scenario), out.path(), &["--no-rrd"]);
    let s = read_json(&out.path().join("summary.json"));
    let lines: Vec<&str> = stdout.lines().collect();
    let header: Vec<&str> = lines[0].split_whitespace().collect();
    assert_eq!(header[..2], ["scenario", s["scenario"].as_str().unwrap()]);
    assert_eq!(
        header[2..4],
        ["helicopter", s["helicopter"].as_str().unwrap()]
    );
    assert_eq!(header[4], "steps");
    assert_eq!(
        header[5].parse::<u64>().unwrap(),
        s["steps"].as_u64().unwrap()
    );
    assert_eq!(lines[1].split_whitespace().next(), Some("mode"));
    let modes = s["agreement"]["modes"].as_array().unwrap();
    // One row per entry; the rigid-body ones first, each other model's under its heading.
    let mut next = 2;
    let mut rows = Vec::new();
    for (i, m) in modes.iter().enumerate() {
        if i > 0 && m["model"] != modes[i - 1]["model"] {
            assert_eq!(m["model"], "point_mass");
            assert_eq!(lines[next], "against the point-mass model:", "{stdout}");
            next += 1;
        }
        rows.push(parse_row(lines[next]));
        next += 1;
    }
    assert_eq!(modes[0]["model"], "rigid_body");
    for block in rows.chunks(5) {
        assert_eq!(
            block.iter().map(|r| r.mode.as_str()).collect::<Vec<_>>(),
            ["tip_NS", "tip_NP", "tip_PS", "slide_pivot", "slide_exact"]
        );
    }
    // After the rows: the outcome, a line per solver warning, then where the outputs are.
    let o = &s["outcome"];
    let outcome = lines[next];
    match o["kind"].as_str() {
        Some(kind) => assert!(
            outcome.starts_with(&format!("outcome {kind}"))
                && outcome.contains(&format!("at {:.3} s", o["t_s"].as_f64().unwrap())),
            "{outcome} vs {o}"
        ),
        None => assert_eq!(outcome, "outcome: no onset"),
    }
    next += 1;
    let warnings = s["sim"]["warnings"].as_array().unwrap();
    let tail = &lines[next..];
    assert_eq!(tail.len(), warnings.len() + 1, "{stdout}");
    for (line, w) in tail.iter().zip(warnings) {
        assert_eq!(*line, format!("warning: {}", w.as_str().unwrap()));
    }
    assert_eq!(
        *tail.last().unwrap(),
        format!("outputs in {}", out.path().display())
    );
    let close = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (None, None) => true,
        (Some(a), Some(b)) => (a - b).abs() <= 5e-4 + 1e-9,
        _ => false,
    };
    for (row, m) in rows.iter().zip(modes) {
        assert_eq!(row.mode, m["mode"].as_str().unwrap());
        let (ta, ts) = (m["analytic_onset_t"].as_f64(), m["sim_onset_t"].as_f64());
        assert!(close(row.analytic_t, ta), "{row:?} vs {m:#}");
        assert!(close(row.sim_t, ts), "{row:?} vs {m:#}");
        // A printed analytic time is that of the mode's zero crossing in the row's model, with its tilt; the
        // sim's the crossing of the ROS from the measured forces.
        let model = m["model"].as_str().unwrap();
        let za = ta.map(|t| tilt_at(&s["analytic"]["zero_crossings"], &row.mode, model, t));
        let zs = ts.map(|t| tilt_at(&s["sim"]["zero_crossings"], &row.mode, "sim", t));
        assert!(close(row.analytic_tilt, za), "{row:?}");
        assert!(close(row.sim_tilt, zs), "{row:?}");
        let d = m["ros_max_abs_diff"].as_f64().unwrap();
        assert!((row.max_dros - d).abs() <= 5e-3 * d, "{row:?} vs {d}");
        let expected = match (m["pass"].as_bool(), m["expected_disagreement"].as_bool()) {
            (Some(true), Some(false)) => "yes",
            (Some(true), Some(true)) => "yes (expected disagreement)",
            _ => "NO",
        };
        assert_eq!(row.pass, expected, "{row:?} vs {m:#}");
    }
    // The analytic times are the row's model's zero crossings: a mode that model never crosses shows none.
    for (row, m) in rows.iter().zip(modes) {
        let crosses = s["analytic"]["zero_crossings"]
            .as_array()
            .unwrap()
            .iter()
            .any(|z| z["mode"] == row.mode.as_str() && z["model"] == m["model"]);
        assert!(crosses || row.analytic_t.is_none(), "{row:?}");
    }
    rows
}

#[test]
fn the_stdout_table_says_what_summary_json_says() {
    // A tip on both sides (tip_NP), and a run that capsizes and stops early.
    let rows = check_table("scenarios/reference/gusts_rollover.toml");
    assert!(
        rows[1].analytic_t.is_some() && rows[1].sim_t.is_some(),
        "{rows:?}"
    );
    // A solver warning line (deck_frame).
    check_table("scenarios/reference/dynamic_roll_deck_frame.toml");
    // An expected disagreement (slide_pivot: sim only).
    let rows = check_table("scenarios/reference/yaw_moment.toml");
    assert_eq!(rows[3].pass, "yes (expected disagreement)");
    // The point-mass rows under their heading ([agreement.point_mass]): late about N–S, the expected finding.
    let rows = check_table("scenarios/reference/dynamic_roll.toml");
    assert_eq!(rows.len(), 10);
    assert_eq!(rows[5].pass, "yes (expected disagreement)");
    assert!(
        rows[5].analytic_t.unwrap() > rows[0].analytic_t.unwrap(),
        "{rows:?}"
    );
}

/// A reader that has closed standard output (`helistab … | head`) is not an error: the command finishes with its
/// outputs written and exit 0, and says nothing on stderr (it used to panic, exit 101). The pipe's read end is
/// closed before the command starts, so its first write meets a broken pipe.
#[test]
fn a_closed_standard_output_is_not_a_panic() {
    let dir = tempfile::tempdir().unwrap();
    for args in [
        vec!["limits", "scenarios/limits/reference_still.toml", "--out"],
        vec!["hms", "scenarios/hms/hms.toml", "--out"],
    ] {
        let (reader, writer) = std::io::pipe().unwrap();
        drop(reader);
        let out = dir.path().join(args[0]);
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_helistab"))
            .args(&args)
            .arg(&out)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .stdout(writer)
            .stderr(std::process::Stdio::piped())
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(0), "{args:?}: {stderr}");
        assert!(stderr.is_empty(), "{args:?}: {stderr}");
        assert!(std::fs::read_dir(&out).unwrap().count() > 0);
    }
}
