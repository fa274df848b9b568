//! Shared by the scenario test crates.

use helistab::run_command::{run_scenario, RunOptions};
use helistab::summary::Summary;
use std::path::PathBuf;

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
