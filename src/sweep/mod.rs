//! `helistab sweep`: cross-validation over many points — a base scenario with some of its keys varied by a grid or
//! a sampled design — run in parallel, in shards (a Slurm job array) and resumably.
//!
//! Every point is built and validated before the first runs ([`points::build_all`]); each point's values and
//! random seeds come from the sweep file and its index alone ([`design`]), so its result does not depend on
//! `--jobs`, `--shard`, order or resumption. A finished point is one line of `points.jsonl`, flushed at once; the
//! tables (`points.csv`, `sweep.json`) and plots are written from those lines at the end, and again by `merge`.

pub mod design;
pub mod envelope;
pub mod file;
pub mod limit_check;
pub mod plots;
pub mod points;
mod progress;
pub mod record;
pub mod report;
pub mod slurm;

pub use file::{load, DesignKind, Sweep};
pub use record::PointRecord;
pub use report::SweepReport;

use crate::error::HarnessError;
use crate::{interrupt, pipeline, summary};
use points::Point;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Instant;

/// Shard `index` of `count` runs the points whose index ≡ `index` (mod `count`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ShardId {
    pub index: usize,
    pub count: usize,
}

impl ShardId {
    /// `I/N` as the command line writes it.
    pub fn parse(s: &str) -> Result<ShardId, String> {
        let (i, n) = s
            .split_once('/')
            .ok_or_else(|| format!("`{s}` is not I/N"))?;
        let index: usize = i
            .trim()
            .parse()
            .map_err(|_| format!("`{i}` is not a shard index"))?;
        let count: usize = n
            .trim()
            .parse()
            .map_err(|_| format!("`{n}` is not a shard count"))?;
        if count == 0 || index >= count {
            return Err(format!("shard {index} of {count}: need 0 ≤ I < N"));
        }
        Ok(ShardId { index, count })
    }

    /// The shard's folder inside the sweep's output folder.
    pub fn dir_name(self) -> String {
        format!("shard-{}-of-{}", self.index, self.count)
    }

    pub fn holds(self, index: usize) -> bool {
        index % self.count == self.index
    }
}

/// `manifest.json`: which sweep an output folder holds, so that `--resume` and `merge` never mix two sweeps.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    pub sweep: String,
    pub sweep_file: String,
    pub sweep_sha256: String,
    pub base_file: String,
    pub base_sha256: String,
    pub points: usize,
    pub shard: Option<ShardId>,
    /// The sweep file's text, from which `merge` rebuilds the report.
    pub sweep_text: String,
}

fn sha256(text: &str) -> String {
    format!("{:x}", Sha256::digest(text.as_bytes()))
}

impl Manifest {
    pub fn of(sweep: &Sweep, shard: Option<ShardId>) -> Manifest {
        Manifest {
            sweep: sweep.name.clone(),
            sweep_file: sweep.file.display().to_string(),
            sweep_sha256: sha256(&sweep.text),
            base_file: sweep.base_file.display().to_string(),
            base_sha256: sha256(&sweep.base_text),
            points: sweep.point_count(),
            shard,
            sweep_text: sweep.text.clone(),
        }
    }

    fn same_sweep(&self, other: &Manifest) -> bool {
        self.sweep_sha256 == other.sweep_sha256
            && self.base_sha256 == other.base_sha256
            && self.points == other.points
    }

    fn read(dir: &Path) -> Result<Option<Manifest>, HarnessError> {
        let path = dir.join("manifest.json");
        match std::fs::read_to_string(&path) {
            Ok(text) => serde_json::from_str(&text)
                .map(Some)
                .map_err(|e| HarnessError::Scenario {
                    file: path,
                    message: format!("not a sweep manifest: {e}"),
                }),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            Err(source) => Err(HarnessError::Read { file: path, source }),
        }
    }

    fn write(&self, dir: &Path) -> Result<(), HarnessError> {
        let text = serde_json::to_string_pretty(self).expect("the manifest serialises");
        crate::io::write_atomic(&dir.join("manifest.json"), text.as_bytes())
    }
}

#[derive(Debug, Clone)]
pub struct SweepOptions {
    /// The sweep's output folder (a shard writes into its `shard-I-of-N/` inside it).
    pub out: PathBuf,
    /// Parallel points (0: one per core).
    pub jobs: usize,
    pub shard: Option<ShardId>,
    /// Skip the points already in `points.jsonl`.
    pub resume: bool,
}

pub struct SweepOutcome {
    /// Where the outputs are.
    pub dir: PathBuf,
    pub report: SweepReport,
    /// Points of this run (or shard) still to do: not 0 when the sweep was stopped by Ctrl-C.
    pub remaining: usize,
}

/// Runs the points of the sweep (or of one shard) that are not done yet, then writes the tables and plots.
pub fn run(sweep: &Sweep, opts: &SweepOptions) -> Result<SweepOutcome, HarnessError> {
    let points = points::build_all(sweep)?;
    let limits = load_limits(sweep)?;
    let dir = match opts.shard {
        Some(s) => opts.out.join(s.dir_name()),
        None => opts.out.clone(),
    };
    let manifest = Manifest::of(sweep, opts.shard);
    let jsonl = dir.join("points.jsonl");
    match Manifest::read(&dir)? {
        Some(earlier)
            if opts.resume
                && (!earlier.same_sweep(&manifest) || earlier.shard != manifest.shard) =>
        {
            return Err(HarnessError::Scenario {
                file: dir.join("manifest.json"),
                message: format!(
                    "holds another sweep or shard ({} {:?}) than {} {:?}: resume it with its own file, or choose another --out",
                    earlier.sweep_file, earlier.shard, manifest.sweep_file, manifest.shard
                ),
            });
        }
        Some(_) | None if !opts.resume && jsonl.exists() => {
            return Err(HarnessError::Scenario {
                file: jsonl,
                message: "holds the points of an earlier run: continue it with --resume, or choose another --out"
                    .into(),
            });
        }
        _ => {}
    }
    crate::io::create_folder(&dir).map_err(|e| HarnessError::Write {
        file: dir.clone(),
        message: e.to_string(),
    })?;
    manifest.write(&dir)?;
    let done = record::read_jsonl(&jsonl, true)?;
    let mut seen = BTreeSet::new();
    for r in &done {
        if r.index >= points.len()
            || opts.shard.is_some_and(|s| !s.holds(r.index))
            || !seen.insert(r.index)
        {
            return Err(HarnessError::Scenario {
                file: jsonl,
                message: format!("point {} does not belong here (or is there twice)", r.index),
            });
        }
    }
    let pending: Vec<&Point> = points
        .iter()
        .filter(|p| opts.shard.is_none_or(|s| s.holds(p.index)) && !seen.contains(&p.index))
        .collect();
    let mine = seen.len() + pending.len();
    let appender = Mutex::new(record::JsonlAppender::open(&jsonl)?);
    let first_error: Mutex<Option<HarnessError>> = Mutex::new(None);
    let progress = progress::Progress::new(&sweep.name, mine, seen.len());
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.jobs)
        .build()
        .map_err(|e| HarnessError::Write {
            file: dir.clone(),
            message: e.to_string(),
        })?;
    let fresh: Vec<PointRecord> = pool.install(|| {
        pending
            .par_iter()
            .filter_map(|p| {
                if interrupt::requested() || first_error.lock().expect("not poisoned").is_some() {
                    return None;
                }
                let outcome = run_point(sweep, p, &dir, limits.as_ref());
                // A point the interrupt cut short is not a result; it runs again on --resume.
                if interrupt::requested() {
                    return None;
                }
                let written = outcome.and_then(|r| {
                    appender.lock().expect("not poisoned").append(&r)?;
                    Ok(r)
                });
                match written {
                    Ok(r) => {
                        progress.inc();
                        Some(r)
                    }
                    Err(e) => {
                        first_error.lock().expect("not poisoned").get_or_insert(e);
                        None
                    }
                }
            })
            .collect()
    });
    progress.finish();
    let mut records = done;
    records.extend(fresh);
    records.sort_by_key(|r| r.index);
    let remaining = mine - records.len();
    let report = write_outputs(sweep, &dir, &records, limits.as_ref())?;
    if let Some(e) = first_error.into_inner().expect("not poisoned") {
        return Err(e);
    }
    Ok(SweepOutcome {
        dir,
        report,
        remaining,
    })
}

/// One point: its scenario simulated and compared; with its full outputs and a recording when the sweep file asks.
/// The limits of `[report.limit_check]`, each type's curve computed once for the whole sweep.
fn load_limits(sweep: &Sweep) -> Result<Option<limit_check::Limits>, HarnessError> {
    sweep
        .limit_check
        .as_ref()
        .map(|spec| limit_check::Limits::load(sweep, spec))
        .transpose()
}

fn run_point(
    sweep: &Sweep,
    point: &Point,
    dir: &Path,
    limits: Option<&limit_check::Limits>,
) -> Result<PointRecord, HarnessError> {
    let started = Instant::now();
    let mut scenario = point.scenario(sweep)?;
    scenario.name = format!("{}_point_{}", sweep.name, point.index);
    let model = scenario.helicopter().map_err(|e| point.error(sweep, e))?;
    let summary = if sweep.record.contains(&point.index) {
        let out = dir.join("points").join(point.index.to_string());
        let rrd = out.join("recording.rrd");
        pipeline::run_loaded(&scenario, &model, out, Some(&rrd))?.summary
    } else {
        let (run, comparison) = pipeline::simulate(&scenario, &model);
        summary::build(&scenario, &model, &run, &comparison)
    };
    let mut record = PointRecord::new(point.index, &point.parameters, summary, 0.0);
    if sweep.envelope {
        record.envelope = Some(envelope::at(&scenario, &model, record.onset_t(None)));
    }
    if let Some(l) = limits {
        record.limit_check = l.check(&scenario.helicopter_urdf, &record);
    }
    record.wall_s = started.elapsed().as_secs_f64();
    Ok(record)
}

/// `points.csv`, `sweep.json` and `plots/` from the records.
fn write_outputs(
    sweep: &Sweep,
    dir: &Path,
    records: &[PointRecord],
    limits: Option<&limit_check::Limits>,
) -> Result<SweepReport, HarnessError> {
    report::write_csv(sweep, records, &dir.join("points.csv"))?;
    let report = report::build(sweep, records);
    report::write_json(&report, &dir.join("sweep.json"))?;
    plots::write_all(&dir.join("plots"), sweep, records)?;
    if let Some(l) = limits {
        let counted: Vec<&PointRecord> = records.iter().filter(|r| r.has_verdict()).collect();
        limit_check::write_plots(&dir.join("plots"), &counted, l)?;
    }
    Ok(report)
}

/// `sweep merge`: the shards of one sweep (folders `shard-I-of-N`, or folders holding them) checked to be of the
/// same sweep file and base scenario, all there and each complete, then written as one sweep into `out` (default:
/// the folder that holds the shards).
pub fn merge(dirs: &[PathBuf], out: Option<&Path>) -> Result<SweepOutcome, HarnessError> {
    let mut shards: Vec<(PathBuf, Manifest)> = Vec::new();
    for d in dirs {
        if let Some(m) = Manifest::read(d)? {
            shards.push((d.clone(), m));
            continue;
        }
        let mut found = false;
        let entries = std::fs::read_dir(d).map_err(|source| HarnessError::Read {
            file: d.clone(),
            source,
        })?;
        let mut children: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                p.file_name()
                    .and_then(|n| n.to_str())
                    .is_some_and(|n| n.starts_with("shard-"))
            })
            .collect();
        children.sort();
        for c in children {
            if let Some(m) = Manifest::read(&c)? {
                shards.push((c, m));
                found = true;
            }
        }
        if !found {
            return Err(HarnessError::Scenario {
                file: d.clone(),
                message: "holds no sweep shard (no manifest.json here or in a shard-I-of-N folder)"
                    .into(),
            });
        }
    }
    let (first_dir, first) = shards[0].clone();
    let bad = |file: &Path, message: String| HarnessError::Scenario {
        file: file.to_path_buf(),
        message,
    };
    let Some(ShardId { count, .. }) = first.shard else {
        return Err(bad(&first_dir, "is a whole sweep, not a shard".into()));
    };
    let mut by_index: Vec<Option<&Path>> = vec![None; count];
    for (d, m) in &shards {
        if !m.same_sweep(&first) {
            return Err(bad(
                d,
                format!(
                    "is a shard of another sweep or base scenario ({}) than {} ({})",
                    m.sweep_file,
                    first_dir.display(),
                    first.sweep_file
                ),
            ));
        }
        match m.shard {
            Some(s) if s.count == count => {
                if let Some(other) = by_index[s.index].replace(d) {
                    return Err(bad(
                        d,
                        format!(
                            "is shard {} of {count} again (also {})",
                            s.index,
                            other.display()
                        ),
                    ));
                }
            }
            _ => {
                return Err(bad(
                    d,
                    format!(
                        "is not one of {count} shards, as {} is",
                        first_dir.display()
                    ),
                ))
            }
        }
    }
    if let Some(missing) = by_index.iter().position(Option::is_none) {
        return Err(bad(
            &first_dir,
            format!("shard {missing} of {count} is missing from the folders given"),
        ));
    }
    let mut records = Vec::new();
    for (d, m) in &shards {
        let s = m.shard.expect("checked above");
        let rs = record::read_jsonl(&d.join("points.jsonl"), false)?;
        let expected = (0..m.points).filter(|&i| s.holds(i)).count();
        let indices: BTreeSet<usize> = rs.iter().map(|r| r.index).collect();
        if indices.len() != rs.len() || rs.iter().any(|r| !s.holds(r.index) || r.index >= m.points)
        {
            return Err(bad(d, "holds points that are not its own, or twice".into()));
        }
        if rs.len() != expected {
            return Err(bad(
                d,
                format!(
                    "is incomplete: {} of its {expected} points (run it again with --resume)",
                    rs.len()
                ),
            ));
        }
        records.extend(rs);
    }
    records.sort_by_key(|r| r.index);
    let mut sweep = file::from_text(Path::new(&first.sweep_file), &first.sweep_text)?;
    sweep.base_file = PathBuf::from(&first.base_file);
    let dir = match out {
        Some(o) => o.to_path_buf(),
        None => first_dir
            .parent()
            .filter(|p| shards.iter().all(|(d, _)| d.parent() == Some(p)))
            .map(Path::to_path_buf)
            .ok_or_else(|| {
                bad(
                    &first_dir,
                    "the shards are in different folders: say where the merge goes with --out"
                        .into(),
                )
            })?,
    };
    let merged = Manifest {
        shard: None,
        ..first
    };
    crate::io::create_folder(&dir).map_err(|e| HarnessError::Write {
        file: dir.clone(),
        message: e.to_string(),
    })?;
    let mut lines = String::new();
    for r in &records {
        lines.push_str(&serde_json::to_string(r).expect("a record serialises"));
        lines.push('\n');
    }
    crate::io::write_atomic(&dir.join("points.jsonl"), lines.as_bytes())?;
    merged.write(&dir)?;
    let limits = load_limits(&sweep)?;
    let report = write_outputs(&sweep, &dir, &records, limits.as_ref())?;
    Ok(SweepOutcome {
        dir,
        report,
        remaining: 0,
    })
}
