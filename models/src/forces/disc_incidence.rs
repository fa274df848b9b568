//! The main-rotor disc's angle of attack α_s (section 5.2).
//!
//! The paper fixes α_s only head-on (α_s = γ, negative for a forward-tilted mast) and tail-on (α_s = −γ), and says
//! it depends on the mast tilt, the relative wind direction, the deck's inclination relative to the wind and any
//! updraft θ_u. **Assumption (documented):** α_s is the geometric angle between the air's velocity relative to the
//! helicopter and the disc plane, positive when the air comes from below (upflow through the disc):
//!   α_s = asin( v̂_air · n_disc ),
//! with n_disc the mast axis (tilted forward by γ_f from the body z axis) and v_air including the vertical
//! component (updraft). This reproduces both of the paper's ends (head-on: −γ_f; tail-on: +γ_f), gives
//! α_s ≈ −γ_f·cos β + θ_u for a level helicopter, and takes the helicopter's attitude and the updraft into account
//! without further rules. No induced-flow correction.

use super::relative_wind::RelativeWind;
use nalgebra::Vector3;

/// Mast axis (unit), body frame, for a forward tilt γ_f (rad, > 0 tilts the rotor head towards the nose, −x).
pub fn mast_axis_body(forward_tilt: f64) -> Vector3<f64> {
    Vector3::new(-forward_tilt.sin(), 0.0, forward_tilt.cos())
}

/// α_s, rad. Zero in still air.
pub fn disc_angle_of_attack(wind: &RelativeWind, n_disc_body: &Vector3<f64>) -> f64 {
    let speed = wind.v_air_body.norm();
    if speed == 0.0 {
        return 0.0;
    }
    (wind.v_air_body.dot(n_disc_body) / speed)
        .clamp(-1.0, 1.0)
        .asin()
}
