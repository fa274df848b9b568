//! Normal reactions at N, P and S.
//!
//! Friction lies in the deck plane and acts at points of the deck plane, so it enters neither the normal force
//! balance nor the moments about the two in-plane axes. The three out-of-plane equilibrium equations therefore fix
//! the three normal reactions exactly (section 2; the "tipping" half of the problem is statically determinate):
//!
//! Σ F_R = −(m·f_z + Σ F_z),   Σ y_i·F_Ri = −M_x,   Σ x_i·F_Ri = M_y,
//!
//! where M is the total applied moment about N (body frame) and (x_i, y_i) the wheel contact points.

use crate::error::StateError;
use crate::geometry::{Geometry, Wheel};
use crate::loads::LoadState;
use nalgebra::Vector3;

/// Normal (deck-normal, +z) reaction of the deck on each wheel, N. Negative means the wheel would have to be
/// pulled down: the helicopter has already tipped in the quasi-static model.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Reactions {
    /// Indexed by [`Wheel::index`]: N, P, S.
    pub f_r: [f64; 3],
}

impl Reactions {
    pub fn get(&self, wheel: Wheel) -> f64 {
        self.f_r[wheel.index()]
    }

    /// FZT: the total normal reaction, N.
    pub fn total(&self) -> f64 {
        self.f_r.iter().sum()
    }
}

/// Normal reactions from the three out-of-plane equilibrium equations.
pub fn normal_reactions(geometry: &Geometry, load: &LoadState) -> Result<Reactions, StateError> {
    load.validate()?;
    Ok(normal_reactions_unchecked(geometry, load))
}

/// As [`normal_reactions`], without validating the state (for callers that already did).
pub fn normal_reactions_unchecked(geometry: &Geometry, load: &LoadState) -> Reactions {
    let m_n = load.moment_about(geometry, &Vector3::zeros());
    let f = load.total_force();
    let rhs = Vector3::new(-f.z, -m_n.x, m_n.y);
    let r = geometry.reaction_map_inv() * rhs;
    Reactions {
        f_r: [r.x, r.y, r.z],
    }
}
