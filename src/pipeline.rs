//! One scenario end to end: loaded, simulated and compared in lockstep with the analytic model, its outputs
//! (summary.json, timeseries.csv, plots/ros.svg, recording.rrd) written even when the run stops early.

use crate::comparison::{Comparator, Comparison};
use crate::error::HarnessError;
use crate::quasi_static::QuasiStatic;
use crate::recording::{RunEnd, RunRecorder, StepBatch};
use crate::ros_plot::RosTrace;
use crate::runner::{Run, Sample};
use crate::scenario::Scenario;
use crate::summary::{self, Summary};
use crate::timeseries::TimeseriesWriter;
use crate::{runner, scenario};
use helistab_models::HelicopterModel;
use helistab_sim::OnsetEvent;
use std::path::{Path, PathBuf};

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

/// The simulation and its comparison, nothing written and no sample kept.
pub fn simulate(scenario: &Scenario, model: &HelicopterModel) -> (Run, Comparison) {
    let analytic = QuasiStatic::new(model, scenario);
    let mut comparator = Comparator::new(
        &analytic,
        scenario.deck_motion.as_ref(),
        &scenario.agreement,
    );
    let run = runner::run_with(scenario, model, &mut |s, onsets| comparator.push(s, onsets));
    let comparison = comparator.finish(&run);
    (run, comparison)
}

/// Runs a loaded scenario and writes its outputs into `out_dir` (and the recording to `rrd`, when given).
///
/// Every sample goes, as it is computed, to the comparison, to timeseries.csv, to the ROS plot's trace and, in
/// batches, to the recording, and is then dropped: memory does not grow with the run. An output that cannot be
/// written is reported at the end; the run and the other outputs go on.
pub fn run_loaded(
    scenario: &Scenario,
    model: &HelicopterModel,
    out_dir: PathBuf,
    rrd: Option<&Path>,
) -> Result<RunOutcome, HarnessError> {
    // rerun's stream encodes and writes each batch on its own threads while the next steps are computed.
    let (mut recorder, mut recorded) = match rrd
        .map(|path| RunRecorder::open(path, scenario, model))
        .transpose()
    {
        Ok(recorder) => (recorder, Ok(())),
        Err(e) => (None, Err(e)),
    };
    let analytic = QuasiStatic::new(model, scenario);
    let planned_steps = (scenario.duration_s / scenario.solver.dt).round() as u64;
    let mut out = Streams {
        comparator: Comparator::new(
            &analytic,
            scenario.deck_motion.as_ref(),
            &scenario.agreement,
        ),
        trace: RosTrace::new(planned_steps),
        csv: TimeseriesWriter::create(&out_dir.join("timeseries.csv")),
        batch: Vec::new(),
        batch_steps: if recorder.is_some() {
            recording_batch(planned_steps)
        } else {
            0
        },
        recorder: recorder.as_mut().filter(|_| recorded.is_ok()),
        recorded: &mut recorded,
        scenario,
    };
    let mut run = runner::run_with(scenario, model, &mut |s, onsets| out.step(s, onsets));
    out.log_batch();
    let Streams {
        comparator,
        trace,
        csv,
        ..
    } = out;
    let comparison = comparator.finish(&run);
    let summary = summary::build(scenario, model, &run, &comparison);
    let tabled = csv.and_then(TimeseriesWriter::finish);
    let written = summary::write_json(&summary, &out_dir.join("summary.json"))
        .and(tabled)
        .and_then(|()| {
            crate::ros_plot::write(
                &out_dir.join("plots").join("ros.svg"),
                &scenario.name,
                &trace,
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
                    outcome: &run.outcome,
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

/// Where a run's samples go as they are computed.
struct Streams<'a, 'r> {
    comparator: Comparator<'a>,
    trace: RosTrace,
    /// timeseries.csv, or why it could not be written (the first error; the rows after it are dropped).
    csv: Result<TimeseriesWriter, HarnessError>,
    /// The recording's next batch, of `batch_steps` (0: no recording).
    batch: Vec<Sample>,
    batch_steps: usize,
    recorder: Option<&'r mut RunRecorder<'a>>,
    /// The recording's first error: no batch is logged after it.
    recorded: &'r mut Result<(), HarnessError>,
    scenario: &'a Scenario,
}

impl Streams<'_, '_> {
    fn step(&mut self, s: &Sample, onsets: &[OnsetEvent]) {
        self.comparator.push(s, onsets);
        self.trace.push(s);
        if let Ok(w) = &mut self.csv {
            if let Err(e) = w.row(s) {
                self.csv = Err(e);
            }
        }
        if self.batch_steps > 0 && self.recorded.is_ok() {
            self.batch.push(*s);
            if self.batch.len() == self.batch_steps {
                self.log_batch();
            }
        }
    }

    /// Logs the steps gathered for the recording.
    fn log_batch(&mut self) {
        if let (Some(r), Ok(()), false) = (
            self.recorder.as_mut(),
            &*self.recorded,
            self.batch.is_empty(),
        ) {
            *self.recorded = r.log_batch(StepBatch::new(self.scenario, &self.batch));
        }
        self.batch.clear();
    }
}

/// Steps per batch of the recording: half the run, and at most 1024 steps. Every batch costs about the same
/// whatever its length (each entity's columns are a chunk with its own schema), so batches are few; halves let the
/// first be written while the run goes on.
fn recording_batch(planned_steps: u64) -> usize {
    (planned_steps.div_ceil(2) as usize).clamp(1, 1024)
}
