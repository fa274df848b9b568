//! `helistab limits LIMITS.toml [--out DIR] [--json]`: the operating envelope of a helicopter on a deck — per
//! relative wind direction and speed the critical motion severity of every mode, the wind limits at given motion
//! severities, the still-air motion polar (section 4). Writes `limits.json`, `limits.csv`, `plots/*.svg`.

use crate::cli::stdout::out;
use crate::error::HarnessError;
use crate::limits::{self, output, plots, Parts};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// The limits file (TOML; keys in docs/commands.md).
    file: PathBuf,
    /// Output folder (default `out/<file name>`).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Print limits.json's content instead of the table.
    #[arg(long)]
    json: bool,
}

pub fn execute(args: Args) -> Result<ExitCode, HarnessError> {
    let spec = limits::file::load(&args.file)?;
    let result = limits::compute(&spec, Parts::ALL);
    let out = args
        .out
        .unwrap_or_else(|| PathBuf::from("out").join(&spec.name));
    // Every write creates its folder.
    let plots_dir = out.join("plots");
    let json = output::to_json(&spec, &result);
    output::write_json(&out.join("limits.json"), &json)?;
    output::write_csv(&out.join("limits.csv"), &result)?;
    plots::write_all(&plots_dir, &spec, &result)?;
    if args.json {
        super::print_json(&json)
    } else {
        out!("{}", output::table(&spec, &result));
        Ok(ExitCode::SUCCESS)
    }
}
