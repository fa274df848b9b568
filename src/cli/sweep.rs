//! `helistab sweep`: a parameter study or Monte Carlo over a base scenario (`docs/sweep-format.md`), run here in
//! parallel, as one shard of a job array, or merged from shards; `sweep slurm` writes the job array's scripts.

use crate::cli::stdout::outln;
use crate::error::HarnessError;
use crate::sweep::{self, slurm, ShardId, SweepOptions, SweepOutcome};
use clap::Subcommand;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(clap::Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct Args {
    #[command(subcommand)]
    command: Option<SweepCommand>,
    /// Sweep file (TOML).
    #[arg(required = true)]
    sweep: Option<PathBuf>,
    /// Output folder (default: out/<sweep name>); a shard writes into its shard-I-of-N/ inside it.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Points run in parallel (default: one per core).
    #[arg(long, default_value_t = 0)]
    jobs: usize,
    /// Run only the points whose index ≡ I (mod N).
    #[arg(long, value_name = "I/N", value_parser = ShardId::parse)]
    shard: Option<ShardId>,
    /// Skip the points already in points.jsonl (a sweep that was stopped or killed).
    #[arg(long)]
    resume: bool,
}

#[derive(Subcommand)]
enum SweepCommand {
    /// Merge the shards of one sweep (shard-I-of-N folders, or the folder holding them) into one.
    Merge {
        #[arg(required = true)]
        dirs: Vec<PathBuf>,
        /// Output folder (default: the folder holding the shards).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// Write a Slurm job array (one shard per task) and its merge job: <out>/slurm/{array,merge}.sbatch, submit.sh.
    Slurm {
        sweep: PathBuf,
        /// Array tasks (= shards).
        #[arg(long)]
        tasks: usize,
        /// Output folder, on a file system every node sees (default: out/<sweep name>).
        #[arg(long)]
        out: Option<PathBuf>,
        #[arg(long)]
        partition: Option<String>,
        /// Time limit per task, HH:MM:SS.
        #[arg(long)]
        time: Option<String>,
        #[arg(long, default_value_t = 1)]
        cpus_per_task: usize,
    },
}

pub fn execute(args: Args) -> Result<ExitCode, HarnessError> {
    match args.command {
        Some(SweepCommand::Merge { dirs, out }) => {
            let outcome = sweep::merge(&dirs, out.as_deref())?;
            report(&outcome);
            Ok(ExitCode::SUCCESS)
        }
        Some(SweepCommand::Slurm {
            sweep,
            tasks,
            out,
            partition,
            time,
            cpus_per_task,
        }) => write_slurm(&sweep, tasks, out, partition, time, cpus_per_task),
        None => {
            let file = args.sweep.expect("clap requires the sweep file");
            let s = sweep::load(&file)?;
            let out = args.out.unwrap_or_else(|| default_out(&s.name));
            let outcome = sweep::run(
                &s,
                &SweepOptions {
                    out,
                    jobs: args.jobs,
                    shard: args.shard,
                    resume: args.resume,
                },
            )?;
            report(&outcome);
            if outcome.remaining > 0 {
                return Err(HarnessError::SweepStopped {
                    dir: outcome.dir,
                    remaining: outcome.remaining,
                });
            }
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn default_out(name: &str) -> PathBuf {
    PathBuf::from("out").join(name)
}

fn report(o: &SweepOutcome) {
    let r = &o.report;
    outln!(
        "sweep {}: {} of {} points; {} completed ({} passed, {} failed their tolerances), {} counted, {} stopped \
         early without a verdict",
        r.sweep, r.finished, r.points, r.completed, r.passed, r.failed, r.counted, r.errors
    );
    for e in &r.error_points {
        outln!("  point {}: {}", e.index, e.failure);
    }
    for (name, m) in &r.metrics {
        let s = &m.spread;
        outln!(
            "  {name}: min {:.4e}  median {:.4e}  max {:.4e}  (defined at {} of {} points)",
            s.min,
            s.median,
            s.max,
            s.n,
            m.points
        );
    }
    if let Some(p) = &r.onset_probability {
        for (side, q) in p {
            outln!(
                "  P(onset) {side}: {:.3} [{:.3}, {:.3}] ({} of {})",
                q.p,
                q.low,
                q.high,
                q.onsets,
                q.n
            );
        }
    }
    if let Some(p) = &r.outcome_probability {
        for (what, q) in p.iter().filter(|(_, q)| q.onsets > 0) {
            outln!(
                "  P({what}): {:.3} [{:.3}, {:.3}] ({} of {})",
                q.p,
                q.low,
                q.high,
                q.onsets,
                q.n
            );
        }
    }
    outln!("outputs in {}", o.dir.display());
}

fn absolute(p: &Path) -> Result<PathBuf, HarnessError> {
    std::path::absolute(p).map_err(|source| HarnessError::Read {
        file: p.to_path_buf(),
        source,
    })
}

fn write_slurm(
    file: &Path,
    tasks: usize,
    out: Option<PathBuf>,
    partition: Option<String>,
    time: Option<String>,
    cpus_per_task: usize,
) -> Result<ExitCode, HarnessError> {
    let s = sweep::load(file)?;
    // Bad input is found here, not in the tasks on the cluster.
    sweep::points::build_all(&s)?;
    let flag = |key: &str, message: String| HarnessError::Scenario {
        file: file.to_path_buf(),
        message: format!("--{key}: {message}"),
    };
    if tasks == 0 || tasks > s.point_count() {
        return Err(flag(
            "tasks",
            format!(
                "must be in [1, {}] (the sweep's points; got {tasks})",
                s.point_count()
            ),
        ));
    }
    if cpus_per_task == 0 {
        return Err(flag("cpus-per-task", "must be ≥ 1 (got 0)".into()));
    }
    if let Some(t) = &time {
        let ok = t.split(':').count() == 3
            && t.split(':')
                .all(|p| !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit()));
        if !ok {
            return Err(flag("time", format!("must be HH:MM:SS (got `{t}`)")));
        }
    }
    let helistab = std::env::current_exe().map_err(|source| HarnessError::Read {
        file: PathBuf::from("helistab"),
        source,
    })?;
    let out = absolute(&out.unwrap_or_else(|| default_out(&s.name)))?;
    let dir = slurm::write(&slurm::SlurmOptions {
        helistab,
        sweep_file: absolute(file)?,
        out,
        tasks,
        partition,
        time,
        cpus_per_task,
        job_name: s.name.clone(),
    })?;
    outln!(
        "{} points in {tasks} array tasks; scripts in {}\nsubmit with: bash {}",
        s.point_count(),
        dir.display(),
        dir.join("submit.sh").display()
    );
    Ok(ExitCode::SUCCESS)
}
