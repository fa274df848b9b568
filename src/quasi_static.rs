//! The analytic side of the lockstep: the quasi-static ROS of a helicopter fixed to the deck, evaluated from the
//! deck motion alone at any time (point-mass and rigid-body models).

use crate::modes::{self, ModeRos};
use helistab_analytic::{Fidelity, LoadState, MotionSeverity};
use helistab_models::{DeckAttitude, DeckMotion, HelicopterModel, Placement};
use nalgebra::{Isometry3, Vector3};

/// One analytic evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuasiStaticSample {
    pub attitude: DeckAttitude,
    pub severity: MotionSeverity,
    /// Indexed by `Fidelity as usize`: point mass, rigid body.
    pub ros: [ModeRos; 2],
}

/// The analytic model of one scenario.
pub struct QuasiStatic<'a> {
    pub model: &'a HelicopterModel,
    pub motion: &'a dyn DeckMotion,
    pub iso_deck_body: Isometry3<f64>,
    pub g_world: Vector3<f64>,
    pub mu: f64,
}

impl<'a> QuasiStatic<'a> {
    pub fn new(
        model: &'a HelicopterModel,
        placement: &Placement,
        motion: &'a dyn DeckMotion,
        g_world: Vector3<f64>,
        mu: f64,
    ) -> Self {
        QuasiStatic {
            model,
            motion,
            iso_deck_body: placement.iso_deck_body(),
            g_world,
            mu,
        }
    }

    /// The analytic ROS of every mode at time `t`, both fidelity levels (`None` where a mode is undefined).
    pub fn at(&self, t: f64) -> QuasiStaticSample {
        let deck = self.motion.state(t);
        let kin = deck.kinematics_at(&self.iso_deck_body, &self.model.p_cog_body, self.g_world);
        let f_specific_body = kin.f_specific_body();
        let mut ros = [ModeRos::default(); 2];
        for fidelity in Fidelity::ALL {
            let moments = [kin.fidelity_moment_body(fidelity, &self.model.inertia_cog_body)];
            let load = LoadState {
                mass: self.model.mass,
                f_specific_body,
                forces: &[],
                moments_body: &moments,
            };
            ros[fidelity as usize] = modes::analytic(self.model.geometry(), &load, self.mu);
        }
        QuasiStaticSample {
            attitude: deck.attitude(),
            severity: MotionSeverity::from_specific_force(&f_specific_body),
            ros,
        }
    }
}
