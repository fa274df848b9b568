//! The relative wind: the air velocity in the body frame, its speed in the deck plane and its direction β.
//!
//! β is where the wind comes **from**, measured from the nose, positive to starboard: β = 0 head-on, 90° from
//! starboard, 180° tail-on. Air coming from direction β moves along (cos β, −sin β) in the body's x (aft), y
//! (starboard) axes, so β = atan2(−v_y, v_x) of the air velocity.

use nalgebra::{UnitQuaternion, Vector3};

/// The air velocity relative to the helicopter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RelativeWind {
    /// Air velocity relative to the helicopter, body frame, m/s (includes any updraft).
    pub v_air_body: Vector3<f64>,
    /// Speed in the body x–y plane, U, m/s.
    pub speed: f64,
    /// Relative wind direction β, rad, in (−π, π].
    pub beta: f64,
}

impl RelativeWind {
    /// From the air velocity and the helicopter's velocity at the point of interest, both in the world frame, and
    /// the helicopter's attitude.
    pub fn new(
        v_air_world: &Vector3<f64>,
        v_heli_world: &Vector3<f64>,
        q_world_body: &UnitQuaternion<f64>,
    ) -> Self {
        Self::from_body(q_world_body.inverse_transform_vector(&(v_air_world - v_heli_world)))
    }

    pub fn from_body(v_air_body: Vector3<f64>) -> Self {
        let speed = v_air_body.x.hypot(v_air_body.y);
        let beta = if speed > 0.0 {
            (-v_air_body.y).atan2(v_air_body.x)
        } else {
            0.0
        };
        RelativeWind {
            v_air_body,
            speed,
            beta,
        }
    }

    /// The air velocity (body frame) of a horizontal wind of speed `u` from relative direction `beta`.
    pub fn v_air_body_of(u: f64, beta: f64) -> Vector3<f64> {
        Vector3::new(u * beta.cos(), -u * beta.sin(), 0.0)
    }
}
