//! Sliding by rotation about one wheel, the paper's definition (section 3 and 4.2).
//!
//! About pivot wheel j, in sense s (+: rotation about +z, the tail swinging to starboard):
//! - restoring moment M_R = the maximum friction moment of the two sliding wheels, Σ_{i≠j} μ·F_Ri·|p_i − p_j|;
//! - destabilising moment = the yaw moment of every applied in-plane load about p_j, M_j = M_z,N − (p_j × F_h)_z,
//!   which drives sense + when positive;
//!
//! ROS_j+ = 1 − M_j / M_R,   ROS_j− = 1 + M_j / M_R   (Eq. 1).
//!
//! The paper's mode ignores whether the pivot wheel itself can hold the force it must carry; [`crate::sliding_exact`]
//! does not, and is never higher than the minimum of these modes and translation.

use crate::error::StateError;
use crate::geometry::{Geometry, Wheel};
use crate::loads::LoadState;
use crate::reactions::Reactions;
use crate::sliding::{capacities, sliding_inputs, wheel_xy, InPlaneLoad};

/// Sense of a yaw rotation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum YawSense {
    /// About +z (up) by the right-hand rule: the tail swings to starboard.
    Plus,
    /// About −z: the tail swings to port.
    Minus,
}

impl YawSense {
    pub const ALL: [YawSense; 2] = [YawSense::Plus, YawSense::Minus];

    pub fn index(self) -> usize {
        self as usize
    }

    pub fn symbol(self) -> &'static str {
        match self {
            YawSense::Plus => "+",
            YawSense::Minus => "-",
        }
    }
}

/// ROS of the six pivot modes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PivotRos {
    /// `[wheel.index()][sense.index()]`.
    pub ros: [[f64; 2]; 3],
}

impl PivotRos {
    pub fn get(&self, wheel: Wheel, sense: YawSense) -> f64 {
        self.ros[wheel.index()][sense.index()]
    }

    /// The lowest of the six.
    pub fn min(&self) -> f64 {
        self.ros
            .iter()
            .flatten()
            .copied()
            .fold(f64::INFINITY, f64::min)
    }
}

/// The paper's pivot modes from the load state (reactions from statics).
pub fn ros_slide_pivot(
    geometry: &Geometry,
    load: &LoadState,
    mu: f64,
) -> Result<PivotRos, StateError> {
    let (in_plane, reactions) = sliding_inputs(geometry, load)?;
    ros_slide_pivot_from(geometry, &in_plane, &reactions, mu)
}

/// The paper's pivot modes from given in-plane loads and normal reactions (e.g. measured ones).
pub fn ros_slide_pivot_from(
    geometry: &Geometry,
    in_plane: &InPlaneLoad,
    reactions: &Reactions,
    mu: f64,
) -> Result<PivotRos, StateError> {
    let c = capacities(reactions, mu)?;
    let mut out = PivotRos::default();
    for pivot in Wheel::ALL {
        let p_j = wheel_xy(geometry, pivot);
        let m_r: f64 = Wheel::ALL
            .iter()
            .filter(|&&w| w != pivot)
            .map(|&w| c[w.index()] * (wheel_xy(geometry, w) - p_j).norm())
            .sum();
        let m_j = in_plane.moment_about(&p_j);
        out.ros[pivot.index()][YawSense::Plus.index()] = 1.0 - m_j / m_r;
        out.ros[pivot.index()][YawSense::Minus.index()] = 1.0 + m_j / m_r;
    }
    Ok(out)
}
