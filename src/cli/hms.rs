//! `helistab hms HMS.toml [--out DIR] [--follow]`: the helideck monitoring display of an MRU and anemometer record.

use crate::error::HarnessError;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// HMS file (TOML): the records and their instruments' conventions, the [hms] settings.
    hms: PathBuf,
    /// Output folder (default: out/<file name>).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Follow records still being written (as `tail -f`), a status line per update; Ctrl-C ends it with the
    /// outputs complete.
    #[arg(long)]
    follow: bool,
}

pub fn execute(args: Args) -> Result<ExitCode, HarnessError> {
    let summary = crate::hms::command::run_hms(&args.hms, args.out, args.follow)?;
    if args.follow {
        return Ok(ExitCode::SUCCESS);
    }
    super::print_json(&summary)
}
