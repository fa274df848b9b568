//! `helistab validate [DIR=scenarios] [--jobs N]`: run every scenario, write `validation.json` and
//! `validation.md`, and say whether all of them meet their agreement tolerances.
//!
//! Scenario files are the `*.toml` files under DIR, except under folders named `helicopters` (type parameter
//! files) or `trials` (trial descriptions). Scenarios run in parallel (rayon, one per core by default) without
//! recordings; each one's summary and time series go to `<out>/<scenario>/`.

use crate::error::HarnessError;
use crate::run_command::{run_scenario, RunOptions};
use crate::summary::write_atomic;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde::Serialize;
use std::path::{Path, PathBuf};

#[derive(Debug, Serialize)]
pub struct ScenarioResult {
    pub scenario: String,
    pub file: String,
    /// true when the scenario ran to its end and every mode met its tolerances.
    pub pass: bool,
    /// Why it did not pass: bad input, a run that stopped, or the failing modes.
    pub problems: Vec<String>,
    pub wall_s: f64,
}

#[derive(Debug, Serialize)]
pub struct Validation {
    pub pass: bool,
    /// true when some scenario could not be read (exit code 2).
    pub bad_input: bool,
    pub scenarios: Vec<ScenarioResult>,
}

/// The scenario files under `dir`, sorted.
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
        let excluded = path
            .components()
            .any(|c| c.as_os_str() == "helicopters" || c.as_os_str() == "trials");
        if entry.file_type().is_file() && path.extension().is_some_and(|e| e == "toml") && !excluded
        {
            files.push(path.to_path_buf());
        }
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
                let (pass, problems, bad) = match run_scenario(&opts) {
                    Err(e) => (false, vec![e.to_string()], e.exit_code() == 2),
                    Ok(o) => {
                        let mut problems: Vec<String> = o
                            .summary
                            .agreement
                            .modes
                            .iter()
                            .filter(|m| !m.pass)
                            .map(|m| format!("{}: {}", m.mode, m.reason.unwrap_or("failed")))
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
                    problems,
                    wall_s: started.elapsed().as_secs_f64(),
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
    let mut s = String::from("| scenario | pass | problems |\n|---|---|---|\n");
    for r in &v.scenarios {
        s.push_str(&format!(
            "| {} | {} | {} |\n",
            r.scenario,
            if r.pass { "yes" } else { "**no**" },
            if r.problems.is_empty() {
                "—".to_string()
            } else {
                r.problems.join("; ")
            }
        ));
    }
    s
}

/// Exit code of a validation: 0 all pass, 2 bad input, 1 otherwise.
pub fn exit_code(v: &Validation) -> i32 {
    if v.pass {
        0
    } else if v.bad_input {
        2
    } else {
        1
    }
}
