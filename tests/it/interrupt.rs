//! Ctrl-C during a run: the run stops at the step it is on, and every output is written with what was computed —
//! a summary saying where it stopped, the time series, and a recording Rerun's own verifier accepts.

#![cfg(unix)]

use crate::util::{read_json, repo, verify_rrd};
use std::process::{Command, Stdio};
use std::time::Duration;

/// Runs `helistab ARGS…`, sends it `signal` (`INT`, `TERM`) once `ready()` holds, and returns its exit code and
/// stderr.
fn signalled(
    args: &[&std::ffi::OsStr],
    signal: &str,
    ready: impl Fn() -> bool,
) -> (Option<i32>, String) {
    let child = Command::new(env!("CARGO_BIN_EXE_helistab"))
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    while !ready() && started.elapsed() < Duration::from_secs(120) {
        std::thread::sleep(Duration::from_millis(20));
    }
    let killed = Command::new("kill")
        .args([&format!("-{signal}"), &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let o = child.wait_with_output().unwrap();
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// Two seconds after the start: far into a 780 s run at 240 Hz.
fn after_two_seconds() -> impl Fn() -> bool {
    let started = std::time::Instant::now();
    move || started.elapsed() >= Duration::from_secs(2)
}

#[test]
fn sigint_stops_the_run_and_writes_every_output() {
    let out = tempfile::tempdir().unwrap();
    let scenario = repo("scenarios/as332l2/west_navion_like.toml");
    let args = [
        "run".as_ref(),
        scenario.as_os_str(),
        "--out".as_ref(),
        out.path().as_os_str(),
    ];
    let (code, stderr) = signalled(&args, "INT", after_two_seconds());
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.contains("interrupted") && stderr.contains("outputs hold what was computed"),
        "{stderr}"
    );
    let summary = read_json(&out.path().join("summary.json"));
    assert_eq!(summary["completed"], false, "{summary}");
    assert!(
        summary["failure"].as_str().unwrap().contains("interrupted"),
        "{summary}"
    );
    let stopped_at = summary["steps"].as_u64().unwrap();
    assert!(stopped_at > 0 && stopped_at < 780 * 240, "{stopped_at}");
    let rows = std::fs::read_to_string(out.path().join("timeseries.csv"))
        .unwrap()
        .lines()
        .count();
    assert_eq!(rows as u64, stopped_at + 1, "a header and a row per step");
    verify_rrd(&out.path().join("recording.rrd"));
    // Nothing is left under a temporary name.
    let names: Vec<String> = std::fs::read_dir(out.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(names.iter().all(|n| !n.ends_with(".tmp")), "{names:?}");
}

/// Ctrl-C during a sweep: the points under way are dropped (not recorded as failures), the finished ones stay in
/// points.jsonl with the tables written from them, exit 1; `--resume` then runs only what is missing.
#[test]
fn sigint_stops_a_sweep_and_resume_finishes_it() {
    let out = tempfile::tempdir().unwrap();
    let sweep = repo("scenarios/sweeps/ci/parallel_efficiency.toml");
    let jsonl = out.path().join("points.jsonl");
    let args = [
        "sweep".as_ref(),
        sweep.as_os_str(),
        "--jobs".as_ref(),
        "1".as_ref(),
        "--out".as_ref(),
        out.path().as_os_str(),
    ];
    // Stopped once two points are done.
    let (code, stderr) = signalled(&args, "INT", || {
        std::fs::read_to_string(&jsonl).map_or(0, |t| t.lines().count()) >= 2
    });
    assert_eq!(code, Some(1), "{stderr}");
    assert!(stderr.contains("--resume"), "{stderr}");
    let report = read_json(&out.path().join("sweep.json"));
    let finished = report["finished"].as_u64().unwrap();
    assert!(
        (2..20).contains(&finished),
        "{finished} of 20 points before the stop"
    );
    assert_eq!(
        report["errors"], 0,
        "an interrupted point is not recorded as a failed one"
    );
    let o = Command::new(env!("CARGO_BIN_EXE_helistab"))
        .arg("sweep")
        .arg(&sweep)
        .args(["--resume", "--out"])
        .arg(out.path())
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert_eq!(read_json(&out.path().join("sweep.json"))["finished"], 20);
}

/// SIGTERM (a scheduler's stop, `kill`) ends a run as Ctrl-C does: its outputs written, exit 1.
#[test]
fn sigterm_stops_the_run_as_ctrl_c_does() {
    let out = tempfile::tempdir().unwrap();
    let scenario = repo("scenarios/as332l2/west_navion_like.toml");
    let args = [
        "run".as_ref(),
        scenario.as_os_str(),
        "--out".as_ref(),
        out.path().as_os_str(),
    ];
    let (code, stderr) = signalled(&args, "TERM", after_two_seconds());
    assert_eq!(code, Some(1), "{stderr}");
    let summary = read_json(&out.path().join("summary.json"));
    assert_eq!(summary["completed"], false, "{summary}");
    verify_rrd(&out.path().join("recording.rrd"));
}
