//! Shared by the integration tests: the repository's files, the `helistab` binary, and the summary of a run.

use helistab::summary::Summary;
use helistab::{run_scenario, RunOptions};
use std::ffi::OsStr;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// A file of the repository.
pub fn repo(p: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(p)
}

/// What a `helistab` process printed, and how it exited.
#[derive(Debug)]
pub struct Output {
    /// The exit code (-1 when the process was killed by a signal).
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

/// Runs `helistab ARGS…` from the repository root.
pub fn helistab<S: AsRef<OsStr>>(args: &[S]) -> Output {
    helistab_in(Path::new(env!("CARGO_MANIFEST_DIR")), args, None)
}

/// Runs `helistab ARGS…` from the repository root with `input` as its standard input.
pub fn helistab_with_stdin<S: AsRef<OsStr>>(args: &[S], input: &str) -> Output {
    helistab_in(Path::new(env!("CARGO_MANIFEST_DIR")), args, Some(input))
}

/// Runs `helistab ARGS…` in the folder `cwd`, with `stdin` as its standard input if there is one.
pub fn helistab_in<S: AsRef<OsStr>>(cwd: &Path, args: &[S], stdin: Option<&str>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_helistab"))
        .args(args)
        .current_dir(cwd)
        .stdin(if stdin.is_some() {
            Stdio::piped()
        } else {
            Stdio::null()
        })
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    if let Some(input) = stdin {
        child
            .stdin
            .take()
            .unwrap()
            .write_all(input.as_bytes())
            .unwrap();
    }
    let o = child.wait_with_output().unwrap();
    Output {
        code: o.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&o.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&o.stderr).into_owned(),
    }
}

/// The summary of a run of `scenario` (outputs in a temporary folder, no recording), which must not stop early.
pub fn summary_of(scenario: PathBuf) -> Summary {
    let out = tempfile::tempdir().unwrap();
    let opts = RunOptions {
        scenario,
        out_dir: Some(out.path().to_path_buf()),
        no_rrd: true,
        ..RunOptions::default()
    };
    let outcome = run_scenario(&opts).unwrap();
    assert!(outcome.failure.is_none());
    outcome.summary
}

/// A JSON file, parsed.
pub fn read_json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Checks the recording at `rrd` with Rerun's own verifier, `rerun rrd verify` (the `rerun` command of the
/// rerun-sdk wheel, on PATH or at `$HELISTAB_RERUN`). Without the command the check is skipped with a note, unless
/// `HELISTAB_REQUIRE_RRD_VERIFY` is set (as CI sets it): then it fails.
pub fn verify_rrd(rrd: &Path) {
    let bytes = std::fs::read(rrd).unwrap_or_else(|e| panic!("{}: {e}", rrd.display()));
    assert!(
        bytes.starts_with(b"RRF2"),
        "{} is no RRD file",
        rrd.display()
    );
    let rerun = std::env::var_os("HELISTAB_RERUN").unwrap_or_else(|| "rerun".into());
    match Command::new(&rerun)
        .args([OsStr::new("rrd"), OsStr::new("verify"), rrd.as_os_str()])
        .env("RERUN_ANALYTICS", "0")
        .output()
    {
        Ok(o) => assert!(
            o.status.success(),
            "rerun rrd verify {}: {}{}",
            rrd.display(),
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        ),
        Err(e) if std::env::var_os("HELISTAB_REQUIRE_RRD_VERIFY").is_some() => {
            panic!("`{} rrd verify` cannot run: {e}", rerun.to_string_lossy())
        }
        Err(_) => eprintln!(
            "note: no `rerun` command (pip install rerun-sdk==0.36.3): {} not verified",
            rrd.display()
        ),
    }
}

/// Runs a loaded scenario in process, keeping its samples, and builds its summary as `run` writes it (the run must
/// reach its end).
pub fn run_in_process(
    scenario: &helistab::scenario::Scenario,
    model: &helistab_models::HelicopterModel,
) -> (
    helistab::runner::Run,
    Vec<helistab::runner::Sample>,
    Summary,
) {
    let (run, samples) = helistab::runner::run(scenario, model);
    assert!(run.failure.is_none(), "{:?}", run.failure);
    let analytic = helistab::QuasiStatic::new(model, scenario);
    let cmp = helistab::compare(
        &run,
        &samples,
        &analytic,
        scenario.deck_motion.as_ref(),
        &scenario.agreement,
    );
    let summary = helistab::summary::build(scenario, model, &run, &cmp);
    (run, samples, summary)
}

/// A JUnit XML report read back by a real JUnit consumer, Python's `junitparser` (pip, in the CI venv): per
/// suite, its name and per case `[name, time, [[result kind, message, type]]]`. None without it, unless
/// `HELISTAB_REQUIRE_JUNITPARSER` is set (CI), when that is a failure.
pub fn read_junit(xml: &Path) -> Option<serde_json::Value> {
    let script = "import sys, json\nfrom junitparser import JUnitXml\nx = JUnitXml.fromfile(sys.argv[1])\n\
                  print(json.dumps([[s.name, [[c.name, c.time, [[type(r).__name__, r.message, r.type] \
                  for r in c.result]] for c in s]] for s in x]))";
    let python = std::env::var_os("HELISTAB_PYTHON").unwrap_or_else(|| "python3".into());
    let out = Command::new(&python)
        .arg("-c")
        .arg(script)
        .arg(xml)
        .output();
    match out {
        Ok(o) if o.status.success() => Some(serde_json::from_slice(&o.stdout).unwrap()),
        other if std::env::var_os("HELISTAB_REQUIRE_JUNITPARSER").is_some() => {
            panic!("junitparser cannot read {}: {other:?}", xml.display())
        }
        _ => {
            eprintln!(
                "note: no python3 with junitparser (pip install junitparser): {} not read",
                xml.display()
            );
            None
        }
    }
}
