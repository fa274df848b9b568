//! `helistab run`: one scenario end to end, outputs written even when the run stops early.

use crate::comparison::{compare, Comparison};
use crate::error::HarnessError;
use crate::quasi_static::QuasiStatic;
use crate::scenario::Scenario;
use crate::summary::{self, Summary};
use crate::{recording, runner, scenario, timeseries};
use helistab_models::{load_urdf, HelicopterModel};
use std::path::PathBuf;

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
    let mut run = runner::run(&scenario, &model);
    let analytic = QuasiStatic::new(&model, &scenario);
    let comparison = compare(
        &run,
        &analytic,
        scenario.deck_motion.as_ref(),
        &scenario.agreement,
    );
    let summary = summary::build(&scenario, &model, &run, &comparison);
    let out_dir = opts
        .out_dir
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(&scenario.name));
    // The recording is encoded while the summary and the time series are written (two threads): what a user waits
    // for is the longer of the two, not their sum.
    let rrd = (!opts.no_rrd).then(|| {
        opts.rrd
            .clone()
            .unwrap_or_else(|| out_dir.join("recording.rrd"))
    });
    std::thread::scope(|scope| -> Result<(), HarnessError> {
        let recording = rrd
            .as_ref()
            .map(|rrd| scope.spawn(|| recording::write(rrd, &scenario, &model, &run, &comparison)));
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
