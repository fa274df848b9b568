//! Where the helicopter stands on the deck.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

/// Position of N on the deck and heading.
///
/// | field | meaning | unit |
/// |---|---|---|
/// | `p_n_deck` | nose-wheel contact point N, deck frame (on the deck surface, z = 0) | m |
/// | `heading` | helicopter nose relative to the vessel's bow, > 0 to starboard (clockwise seen from above) | rad |
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Placement {
    pub p_n_deck: Vector3<f64>,
    pub heading: f64,
}

impl Placement {
    /// Pose of the body frame in the deck frame: translation to N, then Rz(−heading)
    /// (both frames are x aft, so heading 0 aligns them).
    pub fn iso_deck_body(&self) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::from(self.p_n_deck),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), -self.heading),
        )
    }
}
