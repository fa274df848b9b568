//! `helistab hms HMS.toml [--out DIR] [--follow] [--connect URL]`: the helideck monitoring display of an MRU and anemometer record.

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
    /// Also stream the recording to the Rerun viewer at URL (e.g. rerun+http://127.0.0.1:9876/proxy).
    #[arg(long, value_name = "URL", value_parser = viewer_url)]
    connect: Option<String>,
}

fn viewer_url(url: &str) -> Result<String, String> {
    crate::recording::proxy_uri(url).map(|_| url.to_string())
}

pub fn execute(args: Args) -> Result<ExitCode, HarnessError> {
    let opts = crate::hms::command::HmsOptions {
        out: args.out,
        follow: args.follow,
        connect: args.connect,
    };
    let summary = crate::hms::command::run_hms(&args.hms, opts)?;
    if args.follow {
        return Ok(ExitCode::SUCCESS);
    }
    super::print_json(&summary)
}
