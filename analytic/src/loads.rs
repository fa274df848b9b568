//! The load state of a helicopter standing on the deck: the specific force at the CoG, external point forces and
//! pure moments, all in the body frame (origin N, x aft, y starboard, z up).

use crate::error::StateError;
use crate::geometry::Geometry;
use nalgebra::Vector3;

/// A force and its point of action, body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointForce {
    /// Force, body frame, N.
    pub force_body: Vector3<f64>,
    /// Point of action, body frame, m (x = CFX aft of N, y = CFY to starboard, z = CFZ above the deck).
    pub p_body: Vector3<f64>,
}

/// Everything that loads the helicopter except the deck reactions.
///
/// | field | meaning | unit |
/// |---|---|---|
/// | `mass` | helicopter mass m | kg |
/// | `f_specific_body` | specific force at the CoG: gravity minus the CoG's acceleration, body frame ([0, 0, −g] on a level still deck) | m/s² |
/// | `forces` | external point forces (drag, lift, control, ...) | N at m |
/// | `moments_body` | pure moments (rotor torque, rigid-body inertial moment, ...), right-hand rule | N·m |
#[derive(Debug, Clone, Copy)]
pub struct LoadState<'a> {
    pub mass: f64,
    pub f_specific_body: Vector3<f64>,
    pub forces: &'a [PointForce],
    pub moments_body: &'a [Vector3<f64>],
}

impl<'a> LoadState<'a> {
    /// Deck motion only.
    pub fn motion_only(mass: f64, f_specific_body: Vector3<f64>) -> Self {
        LoadState {
            mass,
            f_specific_body,
            forces: &[],
            moments_body: &[],
        }
    }

    /// a_z: the specific force component pressing the helicopter onto the deck, m/s² (paper: a_z, z down).
    #[inline]
    pub fn a_z(&self) -> f64 {
        -self.f_specific_body.z
    }

    /// Checks the state has a ROS: finite, m > 0 and a_z > 0.
    #[inline]
    pub fn validate(&self) -> Result<(), StateError> {
        if !(self.mass.is_finite() && self.mass > 0.0) {
            return Err(StateError::Mass { mass: self.mass });
        }
        if !all_finite(&self.f_specific_body) {
            return Err(StateError::NotFinite {
                what: "specific force",
            });
        }
        if self
            .forces
            .iter()
            .any(|f| !all_finite(&f.force_body) || !all_finite(&f.p_body))
        {
            return Err(StateError::NotFinite {
                what: "point force",
            });
        }
        if self.moments_body.iter().any(|m| !all_finite(m)) {
            return Err(StateError::NotFinite { what: "moment" });
        }
        let a_z = self.a_z();
        if a_z <= 0.0 {
            return Err(StateError::NoNormalLoad { a_z });
        }
        Ok(())
    }

    /// Total moment about `p_about_body` of the weight/inertia m·f at the CoG, of every point force and of every
    /// pure moment, body frame, N·m.
    #[inline]
    pub fn moment_about(&self, geometry: &Geometry, p_about_body: &Vector3<f64>) -> Vector3<f64> {
        let mut m =
            (geometry.p_cog_body() - p_about_body).cross(&(self.mass * self.f_specific_body));
        for f in self.forces {
            m += (f.p_body - p_about_body).cross(&f.force_body);
        }
        for mo in self.moments_body {
            m += mo;
        }
        m
    }

    /// Total applied force (m·f plus every point force), body frame, N.
    #[inline]
    pub fn total_force(&self) -> Vector3<f64> {
        let mut f = self.mass * self.f_specific_body;
        for pf in self.forces {
            f += pf.force_body;
        }
        f
    }
}

fn all_finite(v: &Vector3<f64>) -> bool {
    v.iter().all(|x| x.is_finite())
}
