//! Deck attitude: roll, pitch and yaw, and their rotation.
//!
//! Conventions (deck frame x aft, y starboard, z up):
//! - roll φ > 0: starboard side down, a rotation by −φ about the deck x (aft) axis;
//! - pitch θ > 0: bow up, a rotation by +θ about the deck y (starboard) axis;
//! - yaw ψ > 0: bow swinging to starboard (clockwise seen from above), a rotation by −ψ about z.
//!
//! q_world_deck = Rz(−ψ)·Ry(θ)·Rx(−φ). Radians inside; `_deg` only at the I/O boundary.

use nalgebra::{UnitQuaternion, Vector3};

#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DeckAttitude {
    /// Roll φ, rad, > 0 starboard down.
    pub roll: f64,
    /// Pitch θ, rad, > 0 bow up.
    pub pitch: f64,
    /// Yaw ψ, rad, > 0 bow to starboard.
    pub yaw: f64,
}

impl DeckAttitude {
    pub fn to_rotation(self) -> UnitQuaternion<f64> {
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), -self.yaw)
            * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), self.pitch)
            * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), -self.roll)
    }

    pub fn from_rotation(q_world_deck: &UnitQuaternion<f64>) -> Self {
        // nalgebra: q = Rz(y)·Ry(p)·Rx(r).
        let (r, p, y) = q_world_deck.euler_angles();
        DeckAttitude {
            roll: -r,
            pitch: p,
            yaw: -y,
        }
    }
}
