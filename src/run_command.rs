//! `helistab run`: one scenario end to end, outputs written even when the run stops early.

use crate::comparison::{compare, Comparison};
use crate::error::HarnessError;
use crate::quasi_static::QuasiStatic;
use crate::recording::RunRecorder;
use crate::runner::Sample;
use crate::scenario::Scenario;
use crate::summary::{self, Summary};
use crate::{runner, scenario, timeseries};
use helistab_models::{load_urdf, HelicopterModel};
use std::path::PathBuf;

/// Steps per batch handed to the recording thread during a run.
const RECORDING_BATCH: usize = 1024;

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
        .map_err(|e| HarnessError::ScenarioValue {
            file: scenario.file.clone(),
            key: "placement.fuselage_roll_deg".into(),
            message: e.to_string(),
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
    // The recording is logged on a second thread while the run goes on, in batches of RECORDING_BATCH steps, so
    // that what a user waits for is the run, not the run and then the recording.
    let (mut run, recorder) = std::thread::scope(|scope| {
        let (tx, rx) = std::sync::mpsc::sync_channel::<Vec<Sample>>(4);
        let recorder = rrd.as_ref().map(|path| {
            let (scenario, model) = (&scenario, &model);
            scope.spawn(move || -> Result<RunRecorder<'_>, HarnessError> {
                let mut recorder = RunRecorder::open(path, scenario, model)?;
                for batch in rx {
                    if let Err(e) = recorder.log_batch(&batch) {
                        return Err(recorder.abandon(e));
                    }
                }
                Ok(recorder)
            })
        });
        let mut batch = Vec::with_capacity(RECORDING_BATCH);
        let run = runner::run_observed(&scenario, &model, &mut |s| {
            if recorder.is_some() {
                batch.push(*s);
                if batch.len() == RECORDING_BATCH {
                    // A recorder that stopped (its error is reported below) no longer listens.
                    let _ = tx.send(std::mem::replace(
                        &mut batch,
                        Vec::with_capacity(RECORDING_BATCH),
                    ));
                }
            }
        });
        if !batch.is_empty() {
            let _ = tx.send(batch);
        }
        drop(tx);
        let recorder = recorder.map(|h| {
            h.join().unwrap_or_else(|_| {
                Err(HarnessError::Write {
                    file: rrd.clone().unwrap_or_default(),
                    message: "the recording thread panicked".into(),
                })
            })
        });
        (run, recorder)
    });
    let analytic = QuasiStatic::new(&model, &scenario);
    let comparison = compare(
        &run,
        &analytic,
        scenario.deck_motion.as_ref(),
        &scenario.agreement,
    );
    let summary = summary::build(&scenario, &model, &run, &comparison);
    // The recording's events and its encoding run beside the summary and the time series (two threads).
    std::thread::scope(|scope| -> Result<(), HarnessError> {
        let recording = recorder.map(|r| {
            let (run, comparison) = (&run, &comparison);
            scope.spawn(move || r.and_then(|r| r.finish(run, comparison)))
        });
        summary::write_json(&summary, &out_dir.join("summary.json"))?;
        timeseries::write_csv(&run, &out_dir.join("timeseries.csv"))?;
        if let Some(handle) = recording {
            handle.join().map_err(|_| HarnessError::Write {
                file: rrd.clone().unwrap_or_default(),
                message: "the recording thread panicked".into(),
            })??;
        }
        Ok(())
    })?;
    Ok(RunOutcome {
        summary,
        comparison,
        out_dir,
        failure: run.failure.take(),
    })
}
