//! What the recording keeps of each step, copied on the run's thread and logged on the recording thread: the plotted
//! values on the plotted steps (at most [`PLOT_HZ`]), the 3D scene on the scene steps (at most [`SCENE_HZ`]).
//!
//! Why not the whole [`Sample`] (1056 bytes): the copies are made on the run's thread, into fresh memory. A plot row
//! is 192 bytes, a scene row about 500: per step 2.4 times less than a sample at 120 Hz, 3.4 at 240 Hz, 13 at 960 Hz.
//! On heave_sway (57 600 steps at 960 Hz) the recording's cost fell from +5.2 % to +1.4 % of the run (24 interleaved
//! runs of each build, with and without `--no-rrd`); on the 283-step deck-frame run the change is within the noise.

use super::{PLOT_HZ, SCENE_HZ};
use crate::modes::Mode;
use crate::runner::Sample;
use crate::scenario::Scenario;
use helistab_analytic::Fidelity;
use helistab_sim::PointForceWorld;
use nalgebra::{Isometry3, Vector2, Vector3};

/// The plotted values of one step.
#[derive(Debug, Clone, Copy)]
pub(super) struct PlotRow {
    /// End of the step, s.
    pub t: f64,
    pub step: u64,
    /// Per mode (indexed by `Mode::index`), the three series of its plot in `ROS_SERIES` order (analytic rigid
    /// body, analytic point mass, sim); NaN where undefined.
    pub ros: [[f64; 3]; Mode::ALL.len()],
    /// Normal force on N, P and S.
    pub wheel_load: [f64; 3],
    pub mms: f64,
    /// The air at the helicopter, `AIR_SERIES` order; NaN without force models.
    pub air: [f64; 3],
}

/// One wheel's contact and its reaction, deck frame.
#[derive(Debug, Clone, Copy)]
pub(super) struct WheelForces {
    pub p_contact_deck: Vector3<f64>,
    /// Friction, N (deck frame, in the deck plane).
    pub friction_deck: Vector3<f64>,
    /// Normal force, N.
    pub normal: f64,
}

/// The 3D scene at one step.
#[derive(Debug, Clone, Copy)]
pub(super) struct SceneRow {
    /// End of the step, s.
    pub t: f64,
    pub step: u64,
    pub iso_world_deck: Isometry3<f64>,
    pub iso_world_body: Isometry3<f64>,
    pub wheels: [WheelForces; 3],
    /// Drag, lift, tail rotor, control, world frame.
    pub aero_world: [PointForceWorld; 4],
    /// The exact sliding analysis's critical instantaneous centre (rigid-body model), body frame; none for a
    /// translation.
    pub slide_centre_body: Option<Vector2<f64>>,
}

/// A batch of consecutive steps as the recording keeps them.
#[derive(Debug)]
pub struct StepBatch {
    pub(super) plots: Vec<PlotRow>,
    pub(super) scene: Vec<SceneRow>,
    /// Steps offered to the batch, kept or not.
    steps: usize,
    plot_every: u64,
    scene_every: u64,
}

impl StepBatch {
    /// An empty batch for `steps` steps of `scenario`'s run.
    pub fn new(scenario: &Scenario, steps: usize) -> Self {
        let every = |hz: f64| ((1.0 / scenario.solver.dt) / hz).round().max(1.0) as u64;
        let (plot_every, scene_every) = (every(PLOT_HZ), every(SCENE_HZ));
        StepBatch {
            plots: Vec::with_capacity(steps.div_ceil(plot_every as usize)),
            scene: Vec::with_capacity(steps.div_ceil(scene_every as usize)),
            steps: 0,
            plot_every,
            scene_every,
        }
    }

    /// Keeps what the recording logs of the step `s` (the next one): its plotted values on every `plot_every`-th
    /// step (steps 1, 1 + every, …), its scene on every `scene_every`-th.
    pub fn push(&mut self, s: &Sample) {
        self.steps += 1;
        let k = s.sim.step.saturating_sub(1);
        if k.is_multiple_of(self.plot_every) {
            self.plots.push(PlotRow::of(s));
        }
        if k.is_multiple_of(self.scene_every) {
            self.scene.push(SceneRow::of(s));
        }
    }

    /// Steps offered so far.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// The batch so far, leaving an empty one for as many steps.
    pub fn take(&mut self) -> StepBatch {
        let empty = StepBatch {
            plots: Vec::with_capacity(self.plots.capacity()),
            scene: Vec::with_capacity(self.scene.capacity()),
            steps: 0,
            plot_every: self.plot_every,
            scene_every: self.scene_every,
        };
        std::mem::replace(self, empty)
    }
}

impl PlotRow {
    fn of(s: &Sample) -> Self {
        let rigid = &s.analytic.ros[Fidelity::RigidBody as usize];
        let point = &s.analytic.ros[Fidelity::PointMass as usize];
        let nan = |v: Option<f64>| v.unwrap_or(f64::NAN);
        let mut ros = [[f64::NAN; 3]; Mode::ALL.len()];
        for m in Mode::ALL {
            ros[m.index()] = [nan(rigid.get(m)), nan(point.get(m)), nan(s.ros_sim.get(m))];
        }
        PlotRow {
            t: s.sim.t,
            step: s.sim.step,
            ros,
            wheel_load: s.sim.wheels.map(|w| w.normal),
            mms: s.analytic.severity.mms,
            air: super::AIR_SERIES.map(|(_, _, f)| s.air.as_ref().map_or(f64::NAN, f)),
        }
    }
}

impl SceneRow {
    fn of(s: &Sample) -> Self {
        SceneRow {
            t: s.sim.t,
            step: s.sim.step,
            iso_world_deck: s.sim.iso_world_deck,
            iso_world_body: s.sim.iso_world_body,
            wheels: s.sim.wheels.map(|w| WheelForces {
                p_contact_deck: w.p_contact_deck,
                friction_deck: w.friction_deck,
                normal: w.normal,
            }),
            aero_world: s.aero_world,
            slide_centre_body: s.analytic.ros[Fidelity::RigidBody as usize].slide_centre_body,
        }
    }
}
