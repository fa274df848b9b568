//! What the sliding modes share: the in-plane part of the applied loads and the friction capacity of each wheel.
//!
//! Friction acts at the contact points, in the deck plane. The loads it must balance are the in-plane resultant
//! F_h of everything applied (m·f at the CoG, every point force) and the yaw moment M_z about N of everything
//! applied (including the z part of pure moments). Normal reactions are fixed by statics ([`crate::reactions`]);
//! wheel i can hold a friction force up to μ·F_Ri.

use crate::error::StateError;
use crate::geometry::{cross2, Geometry, Wheel};
use crate::loads::LoadState;
use crate::reactions::{normal_reactions, Reactions};
use nalgebra::{Vector2, Vector3};

/// The in-plane loads friction must balance, body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InPlaneLoad {
    /// Resultant in-plane applied force (x aft, y starboard), N.
    pub f_h_body: Vector2<f64>,
    /// Yaw moment of the applied loads about N, N·m (+ about +z: tail to starboard).
    pub m_z_n: f64,
}

impl InPlaneLoad {
    pub fn from_load(geometry: &Geometry, load: &LoadState) -> Self {
        let f = load.total_force();
        let m = load.moment_about(geometry, &Vector3::zeros());
        InPlaneLoad {
            f_h_body: Vector2::new(f.x, f.y),
            m_z_n: m.z,
        }
    }

    /// Yaw moment of the applied loads about the deck point `c_body`, N·m.
    pub fn moment_about(&self, c_body: &Vector2<f64>) -> f64 {
        self.m_z_n - cross2(c_body, &self.f_h_body)
    }
}

/// μ·F_Ri per wheel, N, after checking μ > 0 and that every wheel is loaded.
pub(crate) fn capacities(reactions: &Reactions, mu: f64) -> Result<[f64; 3], StateError> {
    if !(mu.is_finite() && mu > 0.0) {
        return Err(StateError::Friction { mu });
    }
    for w in Wheel::ALL {
        let r = reactions.get(w);
        if !(r > 0.0) {
            return Err(StateError::WheelUnloaded {
                wheel: w.name(),
                f_r: r,
            });
        }
    }
    Ok(reactions.f_r.map(|r| mu * r))
}

/// Statics, then the in-plane loads: the common first step of every sliding evaluation.
pub fn sliding_inputs(
    geometry: &Geometry,
    load: &LoadState,
) -> Result<(InPlaneLoad, Reactions), StateError> {
    let reactions = normal_reactions(geometry, load)?;
    Ok((InPlaneLoad::from_load(geometry, load), reactions))
}

pub(crate) fn wheel_xy(geometry: &Geometry, w: Wheel) -> Vector2<f64> {
    let p = geometry.p_wheel_body(w);
    Vector2::new(p.x, p.y)
}
