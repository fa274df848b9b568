//! A batch of steps handed to the recording: consecutive samples of the run, and which of them the recording logs: every step up to [`PLOT_HZ`] in the plots,
//! up to [`SCENE_HZ`] in the 3D scene.

use super::stream::nanos;
use super::{PLOT_HZ, SCENE_HZ};
use crate::runner::Sample;
use crate::scenario::Scenario;
use rerun::TimeColumn;

/// Consecutive steps of a run, after those of the batch before, and the steps of them the recording logs.
#[derive(Debug)]
pub struct StepBatch<'a> {
    samples: &'a [Sample],
    plot_every: u64,
    scene_every: u64,
}

impl<'a> StepBatch<'a> {
    /// The steps `samples` of `scenario`'s run.
    pub fn new(scenario: &Scenario, samples: &'a [Sample]) -> Self {
        let every = |hz: f64| ((1.0 / scenario.solver.dt) / hz).round().max(1.0) as u64;
        StepBatch {
            samples,
            plot_every: every(PLOT_HZ),
            scene_every: every(SCENE_HZ),
        }
    }

    /// The last step of the batch: its end time, s, and its number.
    pub(super) fn last(&self) -> Option<(f64, u64)> {
        self.samples.last().map(|s| (s.sim.t, s.sim.step))
    }

    /// The steps in the plots: steps 1, 1 + every, … of the run.
    pub(super) fn plotted(&self) -> Vec<&Sample> {
        every_nth(self.samples, self.plot_every)
    }

    /// The steps in the 3D scene (as [`Self::plotted`], at the scene's rate).
    pub(super) fn scene(&self) -> Vec<&Sample> {
        every_nth(self.samples, self.scene_every)
    }
}

/// Picked once per batch: every entity's columns are then made from the picked steps, not from the whole segment.
fn every_nth(samples: &[Sample], n: u64) -> Vec<&Sample> {
    samples
        .iter()
        .filter(|s| s.sim.step.saturating_sub(1).is_multiple_of(n))
        .collect()
}

/// The two timelines of rows at (time ns, step).
pub(super) fn timelines(rows: impl Iterator<Item = (i64, i64)> + Clone) -> [TimeColumn; 2] {
    [
        TimeColumn::new_duration_nanos("time", rows.clone().map(|r| r.0)),
        TimeColumn::new_sequence("step", rows.map(|r| r.1)),
    ]
}

/// The two timelines of the rows of `steps`: each step's end time and number.
pub(super) fn step_timelines(steps: &[&Sample]) -> [TimeColumn; 2] {
    timelines(steps.iter().map(|s| (nanos(s.sim.t), s.sim.step as i64)))
}
