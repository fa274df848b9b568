//! The deck's motion and the air at the helicopter's CoG, from the MRU and the anemometer read at other points of
//! the deck, at given times on the loads' clock.
//!
//! - The specific force at the CoG is the MRU's less the rigid-body transfer terms: f_G = f_MRU − (α × r +
//!   ω × (ω × r)), r from the MRU to the CoG, and a_z = −f_G,z. α is the central difference of the MRU's own rate
//!   samples ([`Mru::alpha_deck`]), interpolated like the other channels.
//! - The air velocity relative to the deck at the CoG is the anemometer's less the deck's rotation between them,
//!   v_G = v_A − ω × r (the same wind at both points). A true-wind sensor is turned into the wind relative to the
//!   ship with the bow's heading and the ship's velocity over ground; with the anemometer's height declared, the
//!   wind over ground is carried to the CoG's height by the Frøya mean profile (DNV-RP-C205 §2.3.2).

use super::resample::vectors_at;
use crate::instruments::wind_axes::{air_over_ground_ship, ne_to_ship};
use crate::instruments::{Anemometer, Mru};
use helistab_analytic::point_acceleration;
use nalgebra::Vector3;

/// The deck's motion at the CoG at one instant.
#[derive(Debug, Clone, Copy)]
pub struct DeckMotionAt {
    /// The specific force g − a at the CoG, deck axes, m/s².
    pub f_cog_deck: Vector3<f64>,
    /// Angular velocity, rad/s, and acceleration, rad/s², deck axes.
    pub w_deck: Vector3<f64>,
    pub alpha_deck: Vector3<f64>,
}

/// The MRU's channels at the CoG, `r_deck` from the MRU (deck axes, m), at `times` shifted by `shift` s (the times
/// at which the MRU's clock reads `times` − `shift`; 0 for the declared offset).
pub fn deck_motion_at(
    mru: &Mru,
    r_deck: &Vector3<f64>,
    times: &[f64],
    shift: f64,
) -> Vec<DeckMotionAt> {
    let t_mru: Vec<f64> = mru.t.iter().map(|t| t + shift).collect();
    let f = vectors_at(&t_mru, &mru.f_deck, times);
    let w = vectors_at(&t_mru, &mru.w_deck, times);
    let alpha = vectors_at(&t_mru, &mru.alpha_deck, times);
    (0..times.len())
        .map(|j| DeckMotionAt {
            f_cog_deck: f[j] - point_acceleration(&Vector3::zeros(), &w[j], &alpha[j], r_deck),
            w_deck: w[j],
            alpha_deck: alpha[j],
        })
        .collect()
}

/// What the wind needs besides the anemometer: whether it reads the true wind, the bow's heading (degrees from
/// north, at the anemometer's times), the ship's velocity over ground (north, east, m/s), and the height factor.
pub struct WindFrame<'a> {
    pub true_wind: bool,
    pub heading_deg: Option<&'a [f64]>,
    pub ship_velocity_ne: [f64; 2],
    /// The anemometer's height above the sea and the CoG's, m, when declared.
    pub heights_m: Option<(f64, f64)>,
}

/// The air velocity relative to the deck at the anemometer (deck axes, m/s) at each of its samples, and the
/// Frøya height factor applied (1 without a declared height).
pub fn air_at_anemometer(wind: &Anemometer, frame: &WindFrame) -> (Vec<Vector3<f64>>, f64) {
    let n = wind.t.len();
    let psi = |j: usize| frame.heading_deg.map_or(0.0, |h| h[j].to_radians());
    // The ship's velocity in its own horizontal axes (forward, starboard) at sample j.
    let ship_fs = |j: usize| {
        let [vn, ve] = frame.ship_velocity_ne;
        ne_to_ship(vn, ve, psi(j))
    };
    let over_ground: Vec<(f64, f64)> = (0..n)
        .map(|j| {
            let (u, from) = (wind.speed_m_s[j], wind.from_deg[j].to_radians());
            air_over_ground_ship(u, from, frame.true_wind, psi(j), ship_fs(j))
        })
        .collect();
    let factor = frame.heights_m.map_or(1.0, |(z_a, z_g)| {
        let mean = over_ground.iter().map(|(f, s)| f.hypot(*s)).sum::<f64>() / n as f64;
        if mean > 1e-3 {
            let profile = helistab_models::Froya::with_mean_at(mean, z_a);
            profile.mean_at(z_g) / mean
        } else {
            1.0
        }
    });
    let v = (0..n)
        .map(|j| {
            let (fs, ss) = ship_fs(j);
            let (f, s) = over_ground[j];
            // Relative to the ship, forward/starboard, then deck axes x aft, y starboard.
            let (f, s) = (factor * f - fs, factor * s - ss);
            Vector3::new(-f, s, wind.w_m_s[j])
        })
        .collect();
    (v, factor)
}

/// The air velocity relative to the deck at the CoG (deck axes, m/s) at `times`, from the anemometer's
/// `v_air_deck` (at its samples), `r_deck` from the anemometer to the CoG and the deck's rotation `motion` at
/// `times`.
pub fn air_at_cog(
    wind: &Anemometer,
    v_air_deck: &[Vector3<f64>],
    r_deck: &Vector3<f64>,
    times: &[f64],
    motion: &[DeckMotionAt],
) -> Vec<Vector3<f64>> {
    vectors_at(&wind.t, v_air_deck, times)
        .into_iter()
        .zip(motion)
        .map(|(v, m)| v - m.w_deck.cross(r_deck))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn one(speed: f64, from_deg: f64) -> Anemometer {
        Anemometer {
            t: vec![0.0],
            speed_m_s: vec![speed],
            from_deg: vec![from_deg],
            w_m_s: vec![0.5],
            format: "signed",
        }
    }

    fn air(wind: &Anemometer, true_wind: bool, heading: f64, ship_ne: [f64; 2]) -> Vector3<f64> {
        let h = [heading];
        let frame = WindFrame {
            true_wind,
            heading_deg: Some(&h),
            ship_velocity_ne: ship_ne,
            heights_m: None,
        };
        air_at_anemometer(wind, &frame).0[0]
    }

    /// The air relative to the deck in deck axes (x aft, y starboard, z up), worked by hand: a wind from the bow
    /// blows aft, one from starboard to port; a true wind from north on a ship heading north is a wind from the
    /// bow, one from east on it a wind from starboard, one from north on a ship heading east a wind from port; a
    /// ship making way in still air meets a head wind of its speed, and it adds to a head wind.
    #[test]
    fn the_wind_relative_to_the_deck_is_worked_by_hand() {
        let close = |v: Vector3<f64>, x: f64, y: f64| {
            assert!(
                (v - Vector3::new(x, y, 0.5)).norm() < 1e-12,
                "{v:?} against ({x}, {y})"
            )
        };
        close(air(&one(10.0, 0.0), false, 0.0, [0.0; 2]), 10.0, 0.0);
        close(air(&one(10.0, 90.0), false, 0.0, [0.0; 2]), 0.0, -10.0);
        close(air(&one(10.0, 0.0), true, 0.0, [0.0; 2]), 10.0, 0.0);
        close(air(&one(10.0, 90.0), true, 0.0, [0.0; 2]), 0.0, -10.0);
        close(air(&one(10.0, 0.0), true, 90.0, [0.0; 2]), 0.0, 10.0);
        close(air(&one(0.0, 0.0), true, 0.0, [5.0, 0.0]), 5.0, 0.0);
        close(air(&one(0.0, 0.0), true, 0.0, [0.0, 5.0]), 0.0, -5.0);
        close(air(&one(10.0, 0.0), true, 0.0, [5.0, 0.0]), 15.0, 0.0);
        // Relative to the ship already: its velocity changes nothing without a height to carry the wind to.
        close(air(&one(10.0, 0.0), false, 0.0, [5.0, 0.0]), 10.0, 0.0);
    }
}
