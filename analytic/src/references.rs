//! Closed-form reference solutions (in the manner of Drake's `benchmarks/`): each is a small function with its
//! derivation, called by the tests of every crate so that the simulation is checked against an answer that does
//! not come from the code under test.

use crate::geometry::Geometry;
use crate::tipping::TipAxis;
use nalgebra::Vector2;

/// Static tilt at which the helicopter tips about `axis` on a still deck inclined by φ, with the downhill
/// direction `downhill_body` (a unit in-plane vector of the body frame), no other loads. Radians, or `None` if a
/// tilt in that direction never tips about that axis.
///
/// Derivation: the specific force is g·(sin φ·u, −cos φ), so MMS = tan φ and, with n the axis normal pointing at
/// the lifting wheel, ROS = 1 + CGZ·tan φ·(n·u)/d_G. ROS = 0 at tan φ = −d_G / (CGZ·(n·u)), for n·u < 0.
/// For a starboard-down roll (u = +y) about N–S on the symmetric tricycle: tan φ = (LY·CGX − FR·CGY)/(FR·CGZ).
pub fn static_tilt_tip_angle(
    geometry: &Geometry,
    axis: TipAxis,
    downhill_body: Vector2<f64>,
) -> Option<f64> {
    let ax = geometry.axis(axis);
    let n_u = ax.n_body.x * downhill_body.x + ax.n_body.y * downhill_body.y;
    if n_u >= 0.0 {
        return None;
    }
    Some((-ax.d_cog / (geometry.cgz() * n_u)).atan())
}

/// Starboard-down roll at which the helicopter tips about N–S on a still deck, radians
/// (the foundation scenario's reference: 31.383° for the reference body).
pub fn static_roll_tip_angle_ns(geometry: &Geometry) -> f64 {
    static_tilt_tip_angle(geometry, TipAxis::NS, Vector2::new(0.0, 1.0))
        .expect("a starboard-down roll always tips a standing helicopter about N–S")
}
