//! The `helistab` command line: parses arguments and calls the harness library.

use clap::{Parser, Subcommand};
use helistab::run_command::{run_scenario, RunOptions};
use std::path::PathBuf;
use std::process::ExitCode;

/// Reserve of Stability of a helicopter on a moving helideck: exact statics cross-validated by simulation.
#[derive(Parser)]
#[command(version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run one scenario: analytic and simulation in lockstep, compared; writes summary.json and recording.rrd.
    Run {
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
    },
    /// Run every scenario under DIR; write validation.json and validation.md; exit 1 if any misses its tolerances.
    Validate {
        /// Folder of scenarios (searched recursively; `helicopters/` and `trials/` are skipped).
        #[arg(default_value = "scenarios")]
        dir: PathBuf,
        /// Parallel runs (default: one per core).
        #[arg(long, default_value_t = 0)]
        jobs: usize,
        /// Report folder.
        #[arg(long, default_value = "out/validate")]
        out: PathBuf,
        /// Also write the results table into this markdown file, between its `<!-- validation:begin -->` and
        /// `<!-- validation:end -->` markers (the README's table).
        #[arg(long)]
        update_table: Option<PathBuf>,
    },
    /// Analyse a field trial's records (section 7.1): ROS_exp, mass, MPOG lift, updraft; prints JSON.
    Trial {
        /// Trial file (TOML).
        trial: PathBuf,
        /// Output folder (default: out/<trial name>).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// CGX, CGY, CGZ and mass from a weighing with a deliberate roll (section 5.5); prints JSON.
    Cgz {
        /// Weighing file (TOML).
        weighing: PathBuf,
    },
    /// The MPOG lift from collective pitch in hover at several weights (section 5.2); prints JSON.
    MpogLift {
        /// Hover file (TOML).
        hover: PathBuf,
    },
    /// Evaluate load states with the analytic model: a JSON array of cases in, a JSON array of results out.
    Ros {
        /// Cases file (JSON); `-` reads stdin.
        #[arg(long)]
        cases: PathBuf,
    },
}

fn main() -> ExitCode {
    helistab::heap_trim::keep_freed_heap();
    let cli = Cli::parse();
    match cli.command {
        Command::Validate {
            dir,
            jobs,
            out,
            update_table,
        } => match helistab::validate_command::validate(&dir, &out, jobs) {
            Ok(v) => {
                let table = helistab::validate_command::markdown(&v);
                print!("{table}");
                if let Some(file) = update_table {
                    if let Err(e) = helistab::validate_command::update_marked_table(&file, &table) {
                        eprintln!("error: {e}");
                        return ExitCode::from(e.exit_code() as u8);
                    }
                }
                println!("reports in {}", out.display());
                ExitCode::from(helistab::validate_command::exit_code(&v) as u8)
            }
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::from(e.exit_code() as u8)
            }
        },
        Command::Trial { trial, out } => {
            print_json(helistab::trial::command::run_trial(&trial, out))
        }
        Command::Cgz { weighing } => print_json(helistab::calibration::cgz::from_file(&weighing)),
        Command::MpogLift { hover } => {
            print_json(helistab::calibration::mpog_lift::from_file(&hover))
        }
        Command::Ros { cases } => match helistab::ros_command::evaluate_file(&cases) {
            Ok(results) => {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&results).expect("serialises")
                );
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::from(e.exit_code() as u8)
            }
        },
        Command::Run {
            scenario,
            out,
            rrd,
            no_rrd,
            json,
        } => {
            let opts = RunOptions {
                scenario,
                out_dir: out,
                rrd,
                no_rrd,
            };
            match run_scenario(&opts) {
                Ok(outcome) => {
                    if json {
                        println!(
                            "{}",
                            serde_json::to_string_pretty(&outcome.summary).expect("serialises")
                        );
                    } else {
                        print!("{}", helistab::summary::table(&outcome.summary));
                        println!("outputs in {}", outcome.out_dir.display());
                    }
                    match outcome.failure {
                        Some(e) => {
                            eprintln!("error: {e} (outputs hold what was computed)");
                            ExitCode::from(e.exit_code() as u8)
                        }
                        None => ExitCode::SUCCESS,
                    }
                }
                Err(e) => {
                    eprintln!("error: {e}");
                    ExitCode::from(e.exit_code() as u8)
                }
            }
        }
    }
}

/// Prints a result as JSON (exit 0) or its error on one line (its exit code).
fn print_json<T: serde::Serialize>(r: Result<T, helistab::error::HarnessError>) -> ExitCode {
    match r {
        Ok(v) => {
            println!("{}", serde_json::to_string_pretty(&v).expect("serialises"));
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code() as u8)
        }
    }
}
