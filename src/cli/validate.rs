//! `helistab validate [DIR=scenarios] [--jobs N] [--junit FILE]`: run every scenario, write `validation.json` and
//! `validation.md` (and a JUnit report, [`super::junit`]), and say whether all of them meet their agreement
//! tolerances.
//!
//! Scenario files are the `*.toml` files under DIR, except under folders named `helicopters` (type parameter
//! files), `trials` (trial descriptions), `limits` (envelope files) or `sweeps` (sweep files and their bases).
//! Scenarios run in parallel (rayon, one per core by default) without
//! recordings; each one's summary and time series go to `<out>/<scenario>/`.

use crate::cli::stdout::{out, outln};
use crate::error::HarnessError;
use crate::io::write_atomic;
use crate::pipeline::{run_scenario, RunOptions};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// Folder of scenarios (searched recursively; `helicopters/`, `trials/`, `limits/` and `sweeps/` are skipped).
    #[arg(default_value = "scenarios")]
    dir: PathBuf,
    /// Parallel runs (default: one per core).
    #[arg(long, default_value_t = 0)]
    jobs: usize,
    /// Report folder.
    #[arg(long, default_value = "out/validate")]
    out: PathBuf,
    /// Also write a JUnit XML report here: one test suite per scenario, one test case per mode and model, a
    /// failure carrying the measured value against its tolerance.
    #[arg(long)]
    junit: Option<PathBuf>,
    /// Also write the results table into this markdown file, between its `<!-- validation:begin -->` and
    /// `<!-- validation:end -->` markers (the README's table).
    #[arg(long)]
    update_table: Option<PathBuf>,
}

pub fn execute(args: Args) -> Result<ExitCode, HarnessError> {
    let v = validate(&args.dir, &args.out, args.jobs)?;
    let table = markdown(&v);
    out!("{table}");
    // Exit 2 always says why on stderr: the scenarios that could not be read.
    for s in v.scenarios.iter().filter(|s| s.bad_input) {
        for p in &s.problems {
            eprintln!("error: {p}");
        }
    }
    if let Some(file) = &args.junit {
        write_atomic(file, super::junit::report(&v).as_bytes())?;
    }
    if let Some(file) = args.update_table {
        update_marked_table(&file, &table)?;
    }
    outln!("reports in {}", args.out.display());
    Ok(ExitCode::from(exit_code(&v)))
}

#[derive(Debug, Serialize)]
pub struct ScenarioResult {
    pub scenario: String,
    pub file: String,
    /// true when the scenario ran to its end and every mode met its tolerances.
    pub pass: bool,
    /// Why it did not pass: bad input, a run that stopped, or the failing modes.
    pub problems: Vec<String>,
    /// The scenario could not be read (its problem is the error, also printed on stderr).
    pub bad_input: bool,
    pub wall_s: f64,
    /// The first failure each side reports: "mode at t s" (rigid-body model / sim), or null.
    pub first_analytic: Option<String>,
    pub first_sim: Option<String>,
    /// The largest max|ROS_sim − ROS_rigid_body| over the modes that are expected to agree.
    pub max_ros_diff: Option<f64>,
    /// Modes whose disagreement is the scenario's expected finding.
    pub expected_disagreement: Vec<String>,
    /// Simulated seconds per wall second (recording off, analytic model included).
    pub real_time_factor: Option<f64>,
    /// Each mode against each compared model: what was measured and what it was held to (empty when the run
    /// could not start).
    pub modes: Vec<ModeResult>,
}

/// One mode's verdict, its measured agreement and the tolerances.
#[derive(Debug, Serialize)]
pub struct ModeResult {
    /// The mode, prefixed by the model when it is not the rigid body (`point_mass tip_NS`).
    pub label: String,
    pub pass: bool,
    pub reason: Option<&'static str>,
    pub expected_disagreement: bool,
    pub ros_max_abs_diff: Option<f64>,
    pub onset_dt_s: Option<f64>,
    pub onset_dangle_deg: Option<f64>,
    pub tolerance: crate::summary::ToleranceJson,
}

#[derive(Debug, Serialize)]
pub struct Validation {
    pub pass: bool,
    /// true when some scenario could not be read (exit code 2).
    pub bad_input: bool,
    pub scenarios: Vec<ScenarioResult>,
}

/// The scenario files under `dir`, sorted; none is bad input.
pub fn scenario_files(dir: &Path) -> Result<Vec<PathBuf>, HarnessError> {
    let mut files = Vec::new();
    for entry in walkdir::WalkDir::new(dir).sort_by_file_name() {
        let entry = entry.map_err(|e| HarnessError::Read {
            file: dir.to_path_buf(),
            source: e
                .into_io_error()
                .unwrap_or_else(|| std::io::Error::other("walk failed")),
        })?;
        let path = entry.path();
        let excluded = path.components().any(|c| {
            ["helicopters", "trials", "limits", "sweeps", "hms"]
                .contains(&c.as_os_str().to_str().unwrap_or(""))
        });
        if entry.file_type().is_file() && path.extension().is_some_and(|e| e == "toml") && !excluded
        {
            files.push(path.to_path_buf());
        }
    }
    if files.is_empty() {
        return Err(HarnessError::NoScenarios {
            dir: dir.to_path_buf(),
        });
    }
    Ok(files)
}

/// Runs every scenario under `dir` with `jobs` threads (0: one per core); writes the reports into `out`.
pub fn validate(dir: &Path, out: &Path, jobs: usize) -> Result<Validation, HarnessError> {
    let files = scenario_files(dir)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| HarnessError::Write {
            file: out.to_path_buf(),
            message: e.to_string(),
        })?;
    let bar = ProgressBar::new(files.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let mut results: Vec<(ScenarioResult, bool)> = pool.install(|| {
        files
            .par_iter()
            .map(|file| {
                let started = std::time::Instant::now();
                let name = file
                    .file_stem()
                    .map(|s| s.to_string_lossy().into_owned())
                    .unwrap_or_default();
                let opts = RunOptions {
                    scenario: file.clone(),
                    out_dir: Some(out.join(&name)),
                    no_rrd: true,
                    ..RunOptions::default()
                };
                let mut first_analytic = None;
                let mut first_sim = None;
                let mut max_ros_diff = None;
                let mut expected_disagreement = Vec::new();
                let mut real_time_factor = None;
                let mut mode_results = Vec::new();
                // After Ctrl-C or SIGTERM no scenario starts; those under way stop where they are.
                let outcome = if crate::interrupt::requested() {
                    Err(HarnessError::RunFailed {
                        t: 0.0,
                        step: 0,
                        reason: "not run: the validation was stopped (Ctrl-C or SIGTERM)".into(),
                    })
                } else {
                    run_scenario(&opts)
                };
                let (pass, problems, bad) = match outcome {
                    Err(e) => (false, vec![e.to_string()], e.exit_code() == 2),
                    Ok(o) => {
                        let modes = &o.summary.agreement.modes;
                        let first = |z: &[crate::summary::ZeroCrossingJson], model: &str| {
                            z.iter()
                                .filter(|z| z.model == model)
                                .min_by(|a, b| a.t.total_cmp(&b.t))
                                .map(|z| format!("{} at {:.3} s", z.mode, z.t))
                        };
                        first_analytic = first(&o.summary.analytic.zero_crossings, "rigid_body");
                        first_sim = first(&o.summary.sim.zero_crossings, "sim");
                        max_ros_diff = modes
                            .iter()
                            .filter(|m| m.model == "rigid_body" && !m.expected_disagreement)
                            .filter_map(|m| m.ros_max_abs_diff)
                            .reduce(f64::max);
                        expected_disagreement = modes
                            .iter()
                            .filter(|m| m.expected_disagreement)
                            .map(|m| m.label())
                            .collect();
                        mode_results = modes
                            .iter()
                            .map(|m| ModeResult {
                                label: m.label(),
                                pass: m.pass,
                                reason: m.reason,
                                expected_disagreement: m.expected_disagreement,
                                ros_max_abs_diff: m.ros_max_abs_diff,
                                onset_dt_s: m.onset_dt_s,
                                onset_dangle_deg: m.onset_dangle_deg,
                                tolerance: m.tolerance,
                            })
                            .collect();
                        let simulated = o.summary.steps as f64 * o.summary.dt_s;
                        real_time_factor = Some(simulated / started.elapsed().as_secs_f64());
                        let mut problems: Vec<String> = o
                            .summary
                            .agreement
                            .modes
                            .iter()
                            .filter(|m| !m.pass)
                            .map(|m| format!("{}: {}", m.label(), m.reason.unwrap_or("failed")))
                            .collect();
                        if let Some(f) = o.failure {
                            problems.push(f.to_string());
                        }
                        (problems.is_empty(), problems, false)
                    }
                };
                bar.inc(1);
                bar.set_message(name.clone());
                let result = ScenarioResult {
                    scenario: name,
                    file: file.display().to_string(),
                    pass,
                    bad_input: bad,
                    problems,
                    wall_s: started.elapsed().as_secs_f64(),
                    first_analytic,
                    first_sim,
                    max_ros_diff,
                    expected_disagreement,
                    real_time_factor,
                    modes: mode_results,
                };
                (result, bad)
            })
            .collect()
    });
    bar.finish_and_clear();
    results.sort_by(|a, b| a.0.file.cmp(&b.0.file));
    let bad_input = results.iter().any(|(_, bad)| *bad);
    let scenarios: Vec<ScenarioResult> = results.into_iter().map(|(r, _)| r).collect();
    let validation = Validation {
        pass: scenarios.iter().all(|s| s.pass),
        bad_input,
        scenarios,
    };
    let json = serde_json::to_string_pretty(&validation).expect("serialises");
    write_atomic(&out.join("validation.json"), json.as_bytes())?;
    write_atomic(&out.join("validation.md"), markdown(&validation).as_bytes())?;
    Ok(validation)
}

/// The markdown table of a validation.
pub fn markdown(v: &Validation) -> String {
    let mut s = String::from(
        "| scenario | pass | first zero crossing (rigid body) | first sim onset | max \\|ΔROS\\| | expected disagreement | problems |\n|---|---|---|---|---|---|---|\n",
    );
    let dash = || "—".to_string();
    for r in &v.scenarios {
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} |\n",
            r.scenario,
            if r.pass { "yes" } else { "**no**" },
            r.first_analytic.clone().unwrap_or_else(dash),
            r.first_sim.clone().unwrap_or_else(dash),
            r.max_ros_diff.map_or_else(dash, |d| format!("{d:.1e}")),
            if r.expected_disagreement.is_empty() {
                dash()
            } else {
                r.expected_disagreement.join(", ")
            },
            if r.problems.is_empty() {
                dash()
            } else {
                r.problems.join("; ")
            }
        ));
    }
    s
}

/// Replaces the text between the `<!-- validation:begin -->` and `<!-- validation:end -->` markers of `file`
/// (the README's results table) with `table`.
pub fn update_marked_table(file: &Path, table: &str) -> Result<(), HarnessError> {
    const BEGIN: &str = "<!-- validation:begin -->";
    const END: &str = "<!-- validation:end -->";
    let text = std::fs::read_to_string(file).map_err(|source| HarnessError::Read {
        file: file.to_path_buf(),
        source,
    })?;
    // The end marker is the first one after the begin marker: one in the wrong order is no block.
    let a = text.find(BEGIN);
    let b = a.and_then(|a| text[a..].find(END).map(|i| a + i));
    let (Some(a), Some(b)) = (a, b) else {
        return Err(HarnessError::Write {
            file: file.to_path_buf(),
            message: format!("no {BEGIN} … {END} markers, in that order"),
        });
    };
    let updated = format!("{}{BEGIN}\n{table}{}", &text[..a], &text[b..]);
    write_atomic(file, updated.as_bytes())
}

/// Exit code of a validation: 0 all pass, 2 bad input, 1 otherwise.
pub fn exit_code(v: &Validation) -> u8 {
    if v.pass {
        0
    } else if v.bad_input {
        2
    } else {
        1
    }
}
