//! `helistab run`: one scenario end to end, outputs written even when the run stops early.

use crate::cli::stdout::{out, outln};
use crate::error::HarnessError;
use crate::pipeline::{run_scenario, RunOptions};
use crate::summary;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// Scenario file (TOML).
    scenario: PathBuf,
    /// Output folder (default: out/<scenario name>).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Recording path (default: <out>/recording.rrd).
    #[arg(long)]
    rrd: Option<PathBuf>,
    /// Do not write a recording.
    #[arg(long, conflicts_with = "rrd")]
    no_rrd: bool,
    /// Print the summary JSON instead of the table.
    #[arg(long)]
    json: bool,
}

/// Runs the scenario, prints the summary (a table, or JSON), and reports a run that stopped early after its outputs
/// were written.
pub fn execute(args: Args) -> Result<ExitCode, HarnessError> {
    let outcome = run_scenario(&RunOptions {
        scenario: args.scenario,
        out_dir: args.out,
        rrd: args.rrd,
        no_rrd: args.no_rrd,
    })?;
    if args.json {
        outln!(
            "{}",
            serde_json::to_string_pretty(&outcome.summary).expect("the summary serialises")
        );
    } else {
        out!("{}", summary::table(&outcome.summary));
        outln!("outputs in {}", outcome.out_dir.display());
    }
    match outcome.failure {
        Some(e) => Err(HarnessError::Stopped(Box::new(e))),
        None => Ok(ExitCode::SUCCESS),
    }
}
