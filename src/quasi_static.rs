//! The analytic side of the lockstep: the quasi-static ROS of a helicopter fixed to the deck, evaluated from the
//! deck motion alone at any time (point-mass and rigid-body models).

use crate::environment::Environment;
use crate::modes::{self, ModeRos};
use crate::scenario::Scenario;
use helistab_analytic::{
    normal_reactions_unchecked, DeckKinematics, Fidelity, InPlaneLoad, LoadState, MotionSeverity,
    PointForce,
};
use helistab_models::{DeckAttitude, DeckMotion, DeckState, HelicopterModel};
use nalgebra::{Isometry3, Vector3};

/// One analytic evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuasiStaticSample {
    pub attitude: DeckAttitude,
    /// The deck reference point O, world frame, m (the deck's surge, sway and heave displacements when the
    /// motion has its centre at rest).
    pub p_o_world: Vector3<f64>,
    pub severity: MotionSeverity,
    /// Indexed by `Fidelity as usize`: point mass, rigid body.
    pub ros: [ModeRos; 2],
}

/// The analytic model of one scenario.
pub struct QuasiStatic<'a> {
    pub model: &'a HelicopterModel,
    pub environment: &'a Environment,
    pub motion: &'a dyn DeckMotion,
    pub iso_deck_body: Isometry3<f64>,
    pub g_world: Vector3<f64>,
    pub mu: f64,
    /// The run's step, s.
    pub dt: f64,
}

impl<'a> QuasiStatic<'a> {
    pub fn new(model: &'a HelicopterModel, scenario: &'a Scenario) -> Self {
        QuasiStatic {
            model,
            environment: &scenario.environment,
            motion: scenario.deck_motion.as_ref(),
            iso_deck_body: scenario.placement.iso_deck_body(),
            g_world: scenario.g_world,
            mu: scenario.mu,
            dt: scenario.solver.dt,
        }
    }

    /// The rigid-body model's wheel reactions at time `t` (N, P, S; N) and the in-plane loads friction must
    /// balance there: what the tyres carry when the helicopter stands in equilibrium.
    pub fn wheel_loads(&self, t: f64) -> ([f64; 3], InPlaneLoad) {
        let (f_specific_body, forces, moments) = self.loads(t, Fidelity::RigidBody);
        let load = LoadState {
            mass: self.model.mass,
            f_specific_body,
            forces: &forces,
            moments_body: &moments,
        };
        let geometry = self.model.geometry();
        (
            normal_reactions_unchecked(geometry, &load).f_r,
            InPlaneLoad::from_load(geometry, &load),
        )
    }

    /// The specific force at the CoG, the point forces and the pure moments (inertial and rotor) at `t`, body
    /// frame, for one inertia model.
    fn loads(
        &self,
        t: f64,
        fidelity: Fidelity,
    ) -> (Vector3<f64>, [PointForce; 4], [Vector3<f64>; 2]) {
        let deck = self.motion.state(t);
        let kin = deck.kinematics_at(&self.iso_deck_body, &self.model.p_cog_body, self.g_world);
        let (forces, torque) = self.aero_loads(t, &deck, &kin);
        let moments = [
            kin.fidelity_moment_body(fidelity, &self.model.inertia_cog_body),
            torque,
        ];
        (kin.f_specific_body(), forces, moments)
    }

    /// The analytic ROS of every mode at time `t`, both fidelity levels (`None` where a mode is undefined).
    pub fn at(&self, t: f64) -> QuasiStaticSample {
        self.at_after(t, None)
    }

    /// As [`Self::at`], after the sample `previous` of a nearby time: its sliding centres seed the exact sliding
    /// analysis, which is then cheaper and gives the same answer.
    pub fn at_after(&self, t: f64, previous: Option<&QuasiStaticSample>) -> QuasiStaticSample {
        let deck = self.motion.state(t);
        let kin = deck.kinematics_at(&self.iso_deck_body, &self.model.p_cog_body, self.g_world);
        let f_specific_body = kin.f_specific_body();
        let (forces, torque) = self.aero_loads(t, &deck, &kin);
        let mut ros = [ModeRos::default(); 2];
        for fidelity in Fidelity::ALL {
            let moments = [
                kin.fidelity_moment_body(fidelity, &self.model.inertia_cog_body),
                torque,
            ];
            let load = LoadState {
                mass: self.model.mass,
                f_specific_body,
                forces: &forces,
                moments_body: &moments,
            };
            let near = previous.and_then(|p| p.ros[fidelity as usize].slide_centre_body);
            ros[fidelity as usize] = modes::analytic(self.model.geometry(), &load, self.mu, near);
        }
        QuasiStaticSample {
            attitude: deck.attitude(),
            p_o_world: deck.iso_world_deck.translation.vector,
            severity: MotionSeverity::from_specific_force(&f_specific_body),
            ros,
        }
    }

    /// The aerodynamic point forces and the rotor's pure moment at `t`, body frame (zeros without a model).
    fn aero_loads(
        &self,
        t: f64,
        deck: &DeckState,
        kin: &DeckKinematics,
    ) -> ([PointForce; 4], Vector3<f64>) {
        // The wind as seen by a helicopter riding with the deck: its CoG moves with the deck point under it.
        let iso_world_body = deck.iso_world_deck * self.iso_deck_body;
        let p_cog_world = iso_world_body * nalgebra::Point3::from(self.model.p_cog_body);
        let v_cog_world = deck.v_o_world
            + deck
                .w_deck_world
                .cross(&(p_cog_world.coords - deck.iso_world_deck.translation.vector));
        let aero = self
            .environment
            .loads_on(self.model, t, &kin.q_world_body, &v_cog_world);
        let no_forces = [PointForce {
            force_body: Vector3::zeros(),
            p_body: Vector3::zeros(),
        }; 4];
        aero.map_or((no_forces, Vector3::zeros()), |a| {
            (a.loads.forces, a.loads.moments_body[0])
        })
    }
}
