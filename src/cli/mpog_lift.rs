//! `helistab mpog-lift HOVER.toml`: the MPOG lift from collective pitch in hover at several weights (section 5.2).

use crate::error::HarnessError;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// Hover file (TOML).
    hover: PathBuf,
}

pub fn execute(args: Args) -> Result<ExitCode, HarnessError> {
    super::print_finite_json(
        &crate::calibration::mpog_lift::from_file(&args.hover)?,
        &args.hover,
    )
}
