//! The commands of the `helistab` binary, one file each: the arguments (clap) and what the command does with them.
//! [`execute`] dispatches; every command returns its exit code or an error, which `main` prints once.

mod cgz;
mod hms;
mod limits;
mod mpog_lift;
pub mod ros;
pub mod run;
pub(crate) mod stdout;
mod sweep;
mod trial;
use stdout::outln;
pub mod junit;
pub mod validate;

use crate::error::HarnessError;
use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Reserve of Stability of a helicopter on a moving helideck: exact statics cross-validated by simulation.
#[derive(Parser)]
#[command(version, about)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run one scenario: analytic and simulation in lockstep, compared; writes summary.json and recording.rrd.
    Run(run::Args),
    /// Run every scenario under DIR; write validation.json and validation.md; exit 1 if any misses its tolerances.
    Validate(validate::Args),
    /// Analyse a field trial's records (section 7.1): ROS_exp, mass, MPOG lift, updraft; prints JSON.
    Trial(trial::Args),
    /// The helideck monitoring display (MSI, WSI, SHR, status lights) of an MRU and anemometer record; prints JSON.
    Hms(hms::Args),
    /// CGX, CGY, CGZ and mass from a weighing with a deliberate roll (section 5.5); prints JSON.
    Cgz(cgz::Args),
    /// The MPOG lift from collective pitch in hover at several weights (section 5.2); prints JSON.
    MpogLift(mpog_lift::Args),
    /// Evaluate load states with the analytic model: a JSON array of cases in, a JSON array of results out.
    Ros(ros::Args),
    /// The operating envelope: critical MMS and wind per mode and wind direction; writes limits.json, plots.
    Limits(limits::Args),
    /// A parameter study or Monte Carlo over a base scenario, in parallel, sharded or on Slurm; writes
    /// points.jsonl, points.csv, sweep.json, plots.
    Sweep(sweep::Args),
}

/// Runs the command `cli` asks for.
pub fn execute(cli: Cli) -> Result<ExitCode, HarnessError> {
    match cli.command {
        Command::Run(args) => run::execute(args),
        Command::Validate(args) => validate::execute(args),
        Command::Trial(args) => trial::execute(args),
        Command::Hms(args) => hms::execute(args),
        Command::Cgz(args) => cgz::execute(args),
        Command::MpogLift(args) => mpog_lift::execute(args),
        Command::Ros(args) => ros::execute(args),
        Command::Limits(args) => limits::execute(args),
        Command::Sweep(args) => sweep::execute(args),
    }
}

/// The dotted path of the first null in `v` (where serde_json put a NaN or an infinity), if any.
fn first_null(v: &serde_json::Value, path: &str) -> Option<String> {
    match v {
        serde_json::Value::Null => Some(path.to_string()),
        serde_json::Value::Array(a) => a
            .iter()
            .enumerate()
            .find_map(|(i, x)| first_null(x, &format!("{path}[{i}]"))),
        serde_json::Value::Object(o) => o.iter().find_map(|(k, x)| {
            first_null(
                x,
                &if path.is_empty() {
                    k.clone()
                } else {
                    format!("{path}.{k}")
                },
            )
        }),
        _ => None,
    }
}

/// Prints `value` as pretty JSON on stdout, when every number of it is finite: a result that overflowed is the
/// input's fault (a value beyond any physical range), an error naming `input`, not a `null` in the output.
fn print_finite_json<T: serde::Serialize>(
    value: &T,
    input: &std::path::Path,
) -> Result<ExitCode, HarnessError> {
    let v = serde_json::to_value(value).expect("results serialise");
    if let Some(field) = first_null(&v, "") {
        return Err(HarnessError::Scenario {
            file: input.to_path_buf(),
            message: format!(
                "these inputs give a non-finite `{field}`: some value is beyond any physical range"
            ),
        });
    }
    print_json(&v)
}

/// Prints `value` as pretty JSON on stdout.
fn print_json<T: serde::Serialize>(value: &T) -> Result<ExitCode, HarnessError> {
    outln!(
        "{}",
        serde_json::to_string_pretty(value).expect("results serialise")
    );
    Ok(ExitCode::SUCCESS)
}
