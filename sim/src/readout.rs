//! What one step of the scene measures.

use nalgebra::{Isometry3, Vector3};

/// One wheel after a step.
///
/// | field | meaning | unit |
/// |---|---|---|
/// | `normal` | deck-normal force of the deck on the wheel, averaged over the step (contact impulse ÷ dt) | N |
/// | `friction_deck` | in-plane (x, y) force of the deck on the wheel, deck frame, averaged over the step | N |
/// | `gap` | height of the wheel's lowest point above the deck surface: the sphere's (< 0: penetration), or with a tyre the free tyre's (< 0: the tyre's deflection) | m |
/// | `tyre_deflection` | the tyre's deflection, 0 for a rigid wheel (so `gap + tyre_deflection` < 0 is the sphere through the deck) | m |
/// | `p_contact_deck` | the sphere's lowest point, deck frame | m |
/// | `slip_deck` | in-plane displacement of `p_contact_deck` since the start of the run (with a tyre: of its footprint), deck frame | m |
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelReading {
    pub normal: f64,
    pub friction_deck: Vector3<f64>,
    pub gap: f64,
    pub tyre_deflection: f64,
    pub p_contact_deck: Vector3<f64>,
    pub slip_deck: Vector3<f64>,
}

/// The state after one step.
///
/// Contact forces are impulses over the whole step divided by dt: they are averages over [t − dt, t], best
/// attributed to the step's midpoint `t_mid`. Poses are those at the end of the step, `t`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepReadout {
    /// Index of the step (1 for the first).
    pub step: u64,
    /// End-of-step time, s.
    pub t: f64,
    /// Midpoint of the step, s: the time the averaged contact forces belong to.
    pub t_mid: f64,
    /// Helicopter body frame (origin N) in the world frame, end of step.
    pub iso_world_body: Isometry3<f64>,
    /// Deck frame in the world frame, end of step.
    pub iso_world_deck: Isometry3<f64>,
    /// CoG velocity, world frame, m/s.
    pub v_cog_world: Vector3<f64>,
    /// Angular velocity of the helicopter body, world frame, rad/s.
    pub w_body_world: Vector3<f64>,
    /// N, P, S.
    pub wheels: [WheelReading; 3],
    /// Magnitude of the deck's contact force on the airframe's shapes (not the wheels), averaged over the step,
    /// N: > 0 once the fuselage, the tail boom or the rotor head is on the deck.
    pub body_contact_n: f64,
}

impl StepReadout {
    /// Pose of the body frame relative to the deck frame.
    pub fn iso_deck_body(&self) -> Isometry3<f64> {
        self.iso_world_deck.inverse() * self.iso_world_body
    }
}
