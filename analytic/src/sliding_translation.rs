//! Sliding by translation, the paper's definition: the in-plane resultant against the friction of all three
//! wheels, ROS = 1 − |F_h| / (μ·Σ F_R) (Eq. 1).

use crate::error::StateError;
use crate::geometry::Geometry;
use crate::loads::LoadState;
use crate::reactions::Reactions;
use crate::sliding::{capacities, sliding_inputs, InPlaneLoad};

pub fn ros_slide_translation(
    geometry: &Geometry,
    load: &LoadState,
    mu: f64,
) -> Result<f64, StateError> {
    let (in_plane, reactions) = sliding_inputs(geometry, load)?;
    ros_slide_translation_from(&in_plane, &reactions, mu)
}

pub fn ros_slide_translation_from(
    in_plane: &InPlaneLoad,
    reactions: &Reactions,
    mu: f64,
) -> Result<f64, StateError> {
    let c = capacities(reactions, mu)?;
    Ok(1.0 - in_plane.f_h_body.norm() / c.iter().sum::<f64>())
}
