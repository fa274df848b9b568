//! `helistab run`: one scenario end to end, outputs written even when the run stops early.

use crate::comparison::{compare, Comparison};
use crate::error::HarnessError;
use crate::quasi_static::QuasiStatic;
use crate::recording::{RunEnd, RunRecorder, StepBatch};
use crate::scenario::Scenario;
use crate::summary::{self, Summary};
use crate::{runner, scenario, thread_placement, timeseries};
use helistab_models::{load_urdf, HelicopterModel};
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

/// The scenario's helicopter: its URDF, its parameters file (if any), and the fuselage roll relative to the deck.
pub fn helicopter_of(scenario: &Scenario) -> Result<HelicopterModel, HarnessError> {
    let mut model = load_urdf(&scenario.helicopter_urdf)?;
    if let Some(params) = &scenario.helicopter_params {
        helistab_models::aero::load_aero(params, &mut model)?;
    }
    if !scenario.oleos {
        model.oleos = None;
    }
    model
        .with_fuselage_roll(scenario.fuselage_roll)
        .map_err(|e| {
            crate::scenario::Check {
                file: &scenario.file,
                text: &scenario.text,
            }
            .bad("placement.fuselage_roll_deg", e.to_string())
        })
}

pub fn run_scenario(opts: &RunOptions) -> Result<RunOutcome, HarnessError> {
    let scenario = scenario::load(&opts.scenario)?;
    let model = helicopter_of(&scenario)?;
    let out_dir = opts
        .out_dir
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(&scenario.name));
    let rrd = (!opts.no_rrd).then(|| {
        opts.rrd
            .clone()
            .unwrap_or_else(|| out_dir.join("recording.rrd"))
    });
    // The recording is logged on a second thread while the run goes on, in batches of steps, and its events and
    // closing while the summary and the time series are written: what a user waits for is the run, not the run and
    // then the recording.
    let batch_steps = recording_batch(&scenario);
    std::thread::scope(|scope| {
        let (tx, rx) = std::sync::mpsc::sync_channel::<ToRecorder>(4);
        let recorder = rrd.as_ref().map(|path| {
            let (scenario, model) = (&scenario, &model);
            let run_cpu = thread_placement::current_cpu();
            let recorder = std::thread::Builder::new()
                .name("recorder".into())
                .spawn_scoped(scope, move || {
                    if let Some(cpu) = run_cpu {
                        thread_placement::avoid_cpu(cpu);
                    }
                    record(path, scenario, model, rx)
                });
            // A recorder placed on this CPU runs now, and leaves it.
            std::thread::yield_now();
            recorder
        });
        // Without a recording the samples are one segment.
        let segment_steps = if recorder.is_some() {
            batch_steps
        } else {
            usize::MAX
        };
        let mut run = runner::run_observed(&scenario, &model, segment_steps, &mut |segment| {
            if recorder.is_some() {
                // A recorder that stopped (its error is reported below) no longer listens.
                let _ = tx.send(ToRecorder::Steps(StepBatch::new(
                    &scenario,
                    Arc::clone(segment),
                )));
            }
        });
        let analytic = QuasiStatic::new(&model, &scenario);
        let comparison = compare(
            &run,
            &analytic,
            scenario.deck_motion.as_ref(),
            &scenario.agreement,
        );
        if recorder.is_some() {
            let _ = tx.send(ToRecorder::End(RunEnd {
                comparison: comparison.clone(),
                failure: run.failure.as_ref().map(|f| f.to_string()),
            }));
        }
        drop(tx);
        let summary = summary::build(&scenario, &model, &run, &comparison);
        let written = summary::write_json(&summary, &out_dir.join("summary.json"))
            .and_then(|()| timeseries::write_csv(&run, &out_dir.join("timeseries.csv")));
        let recorded = recorder.map_or(Ok(()), |handle| {
            let handle = handle.map_err(|e| HarnessError::Write {
                file: rrd.clone().unwrap_or_default(),
                message: format!("the recording thread did not start: {e}"),
            })?;
            handle.join().unwrap_or_else(|_| {
                Err(HarnessError::Write {
                    file: rrd.clone().unwrap_or_default(),
                    message: "the recording thread panicked".into(),
                })
            })
        });
        written?;
        recorded?;
        Ok(RunOutcome {
            summary,
            comparison,
            out_dir,
            failure: run.failure.take(),
        })
    })
}

/// What the run hands the thread writing its recording.
enum ToRecorder {
    /// Consecutive steps, in order.
    Steps(StepBatch),
    /// How the run ended, for the recording's events: the last message.
    End(RunEnd),
}

/// Steps per batch handed to the recording thread: half the run, and at most 1024 steps. Every batch costs about
/// 0.5 ms whatever its length (rerun encodes each entity's columns as a chunk with its own schema): halves let
/// the first be logged while the run goes on and the last while the other outputs are written.
fn recording_batch(scenario: &Scenario) -> usize {
    let steps = (scenario.duration_s / scenario.solver.dt).round();
    ((steps / 2.0).ceil() as usize).clamp(1, 1024)
}

/// The recording thread: opens the recording, logs the batches of steps as they come and the events at the end,
/// and closes the file. What was logged is kept when a batch fails, or when the events never come.
fn record(
    path: &Path,
    scenario: &Scenario,
    model: &HelicopterModel,
    rx: std::sync::mpsc::Receiver<ToRecorder>,
) -> Result<(), HarnessError> {
    let mut recorder = RunRecorder::open(path, scenario, model)?;
    for message in rx {
        match message {
            ToRecorder::Steps(batch) => {
                if let Err(e) = recorder.log_batch(batch) {
                    return Err(recorder.abandon(e));
                }
            }
            ToRecorder::End(end) => return recorder.finish(&end),
        }
    }
    recorder.close()
}
