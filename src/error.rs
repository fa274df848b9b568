//! Harness errors. Bad input (exit code 2) is kept apart from a run that failed part way (exit code 1).

use std::path::PathBuf;
use thiserror::Error;

#[derive(Debug, Error)]
pub enum HarnessError {
    #[error("{}: cannot read: {source}", file.display())]
    Read {
        file: PathBuf,
        source: std::io::Error,
    },
    /// The message names the line, the column and the key (`helistab_models::toml_lines::describe`).
    #[error("{}: {message}", file.display())]
    Scenario { file: PathBuf, message: String },
    /// A value the checks after parsing reject; `line` is where `key` is written (none for a key left to its
    /// default).
    #[error("{}: {}key `{key}`: {message}", file.display(), at_line(*.line))]
    ScenarioValue {
        file: PathBuf,
        line: Option<usize>,
        key: String,
        message: String,
    },
    #[error("{}: no scenario files here (*.toml outside helicopters/, trials/, limits/ and sweeps/)", dir.display())]
    NoScenarios { dir: PathBuf },
    /// A sweep point that is not a valid scenario: the sweep file, the line of the swept key the error is about
    /// (when it is one), the point and its values, and the scenario's own error.
    #[error("{}: {}point {index} ({values}): {source}", file.display(), at_line(*line))]
    SweepPoint {
        file: PathBuf,
        line: Option<usize>,
        index: usize,
        values: String,
        source: Box<HarnessError>,
    },
    #[error("sweep stopped by Ctrl-C with {remaining} points still to run; their results are kept in {}: run the same command with --resume to finish", dir.display())]
    SweepStopped { dir: PathBuf, remaining: usize },
    #[error(transparent)]
    Model(#[from] helistab_models::ModelError),
    #[error("run stopped at t = {t:.4} s (step {step}): {reason}")]
    RunFailed { t: f64, step: u64, reason: String },
    #[error("{}: cannot write: {message}", file.display())]
    Write { file: PathBuf, message: String },
    /// A run that stopped early, after its outputs were written with what it computed.
    #[error("{0} (outputs hold what was computed)")]
    Stopped(Box<HarnessError>),
}

impl HarnessError {
    /// Process exit code: 2 for bad input, 1 for a failed run or a failed write.
    pub fn exit_code(&self) -> u8 {
        match self {
            HarnessError::Stopped(e) => e.exit_code(),
            HarnessError::SweepPoint { source, .. } => source.exit_code(),
            HarnessError::Read { .. }
            | HarnessError::Scenario { .. }
            | HarnessError::ScenarioValue { .. }
            | HarnessError::NoScenarios { .. }
            | HarnessError::Model(_) => 2,
            HarnessError::RunFailed { .. }
            | HarnessError::Write { .. }
            | HarnessError::SweepStopped { .. } => 1,
        }
    }
}

fn at_line(line: Option<usize>) -> String {
    line.map_or_else(String::new, |l| format!("line {l}: "))
}
