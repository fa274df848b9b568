//! One scenario end to end: loaded, simulated and compared in lockstep with the analytic model, its outputs
//! (summary.json, timeseries.csv, plots/ros.svg, recording.rrd) written even when the run stops early.

use crate::comparison::{compare, Comparison};
use crate::error::HarnessError;
use crate::quasi_static::QuasiStatic;
use crate::recording::{RunEnd, RunRecorder, StepBatch};
use crate::runner::Run;
use crate::scenario::Scenario;
use crate::summary::{self, Summary};
use crate::{runner, scenario, timeseries};
use helistab_models::HelicopterModel;
use std::path::{Path, PathBuf};
use std::sync::Arc;

#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    pub scenario: PathBuf,
    /// Output folder; default `out/<scenario name>`.
    pub out_dir: Option<PathBuf>,
    /// Recording path; default `<out_dir>/recording.rrd`.
    pub rrd: Option<PathBuf>,
    pub no_rrd: bool,
}

/// What a run produced.
pub struct RunOutcome {
    pub summary: Summary,
    pub comparison: Comparison,
    pub out_dir: PathBuf,
    /// Set when the simulation stopped early (the outputs hold what was computed).
    pub failure: Option<HarnessError>,
}

pub fn run_scenario(opts: &RunOptions) -> Result<RunOutcome, HarnessError> {
    let scenario = scenario::load(&opts.scenario)?;
    let model = scenario.helicopter()?;
    let out_dir = opts
        .out_dir
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(&scenario.name));
    let rrd = (!opts.no_rrd).then(|| {
        opts.rrd
            .clone()
            .unwrap_or_else(|| out_dir.join("recording.rrd"))
    });
    run_loaded(&scenario, &model, out_dir, rrd.as_deref())
}

/// The simulation and its comparison, in memory: no output is written.
pub fn simulate(scenario: &Scenario, model: &HelicopterModel) -> (Run, Comparison) {
    let run = runner::run(scenario, model);
    let comparison = compare_run(scenario, model, &run);
    (run, comparison)
}

fn compare_run(scenario: &Scenario, model: &HelicopterModel, run: &Run) -> Comparison {
    let analytic = QuasiStatic::new(model, scenario);
    compare(
        run,
        &analytic,
        scenario.deck_motion.as_ref(),
        &scenario.agreement,
    )
}

/// Runs a loaded scenario and writes its outputs into `out_dir` (and the recording to `rrd`, when given).
pub fn run_loaded(
    scenario: &Scenario,
    model: &HelicopterModel,
    out_dir: PathBuf,
    rrd: Option<&Path>,
) -> Result<RunOutcome, HarnessError> {
    // The recording is logged in batches while the run goes on (rerun's stream encodes and writes each batch on its
    // own threads while the next steps are computed). One that cannot be opened is reported at the end: the run and
    // its other outputs go on.
    let (mut recorder, mut recorded) = match rrd
        .map(|path| RunRecorder::open(path, scenario, model))
        .transpose()
    {
        Ok(recorder) => (recorder, Ok(())),
        Err(e) => (None, Err(e)),
    };
    let segment_steps = if recorder.is_some() {
        recording_batch(scenario)
    } else {
        usize::MAX
    };
    let mut run = runner::run_observed(scenario, model, segment_steps, &mut |segment| {
        if let (Some(r), Ok(())) = (recorder.as_mut(), &recorded) {
            recorded = r.log_batch(StepBatch::new(scenario, Arc::clone(segment)));
        }
    });
    let comparison = compare_run(scenario, model, &run);
    let summary = summary::build(scenario, model, &run, &comparison);
    let written = summary::write_json(&summary, &out_dir.join("summary.json"))
        .and_then(|()| timeseries::write_csv(&run, &out_dir.join("timeseries.csv")))
        .and_then(|()| {
            crate::ros_plot::write(
                &out_dir.join("plots").join("ros.svg"),
                &scenario.name,
                &run,
                &comparison,
            )
        });
    if let Some(recorder) = recorder {
        // What was logged is kept whether or not a batch failed; the first error is reported.
        let closed = match &recorded {
            Ok(()) => {
                let failure = run.failure.as_ref().map(|f| f.to_string());
                recorder.finish(RunEnd {
                    comparison: &comparison,
                    failure: failure.as_deref(),
                })
            }
            Err(_) => recorder.close(),
        };
        recorded = recorded.and(closed);
    }
    written?;
    recorded?;
    Ok(RunOutcome {
        summary,
        comparison,
        out_dir,
        failure: run.failure.take(),
    })
}

/// Steps per batch of the recording: half the run, and at most 1024 steps. Every batch costs about the same
/// whatever its length (each entity's columns are a chunk with its own schema), so batches are few; halves let the
/// first be written while the run goes on.
fn recording_batch(scenario: &Scenario) -> usize {
    let steps = (scenario.duration_s / scenario.solver.dt).round();
    ((steps / 2.0).ceil() as usize).clamp(1, 1024)
}
