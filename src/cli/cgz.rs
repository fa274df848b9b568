//! `helistab cgz WEIGHING.toml`: CGX, CGY, CGZ and mass from a weighing with a deliberate roll (section 5.5).

use crate::error::HarnessError;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// Weighing file (TOML).
    weighing: PathBuf,
}

pub fn execute(args: Args) -> Result<ExitCode, HarnessError> {
    super::print_finite_json(
        &crate::calibration::cgz::from_file(&args.weighing)?,
        &args.weighing,
    )
}
