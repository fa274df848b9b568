//! Wind sources: the air velocity in the world frame at any time.
//!
//! Direction convention: `from` is where the wind comes from, measured from the vessel's bow at rest (world −x),
//! positive to starboard — the same sense as the relative wind direction β. Air from `from` moves along
//! (cos from, −sin from, 0) in the world frame (x towards the stern, y starboard); an updraft angle θ_u tilts it
//! upwards.

mod replay;
mod turbulent;

pub use replay::{load_wind_csv, ReplayedWind, WIND_COLUMNS};
pub use turbulent::TurbulentWind;

use nalgebra::Vector3;

pub trait WindSource: Send + Sync + std::fmt::Debug {
    /// Air velocity, world frame, m/s.
    fn v_air_world(&self, t: f64) -> Vector3<f64>;

    /// The gust at `t` as a multiple of its standard deviation (u′/σ_u; zero for a wind without turbulence), for
    /// loads correlated with the gusts such as the lift fluctuation.
    fn gust_normalised(&self, _t: f64) -> f64 {
        0.0
    }
}

/// The air velocity of a horizontal speed `u` (m/s) from direction `from` (rad) with updraft angle `updraft` (rad).
pub fn air_velocity_world(u: f64, from: f64, updraft: f64) -> Vector3<f64> {
    Vector3::new(u * from.cos(), -u * from.sin(), u * updraft.tan())
}

/// Constant direction, speed `speed0` until `start_s`, then rising at `rate` up to `max`, with updraft θ_u.
///
/// | field | unit |
/// |---|---|
/// | `from` | rad |
/// | `speed0`, `max` | m/s (horizontal speed) |
/// | `rate` | m/s² |
/// | `start_s` | s |
/// | `updraft` | rad |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RampWind {
    pub from: f64,
    pub speed0: f64,
    pub rate: f64,
    pub start_s: f64,
    pub max: f64,
    pub updraft: f64,
}

impl RampWind {
    pub fn speed(&self, t: f64) -> f64 {
        (self.speed0 + self.rate * (t - self.start_s).max(0.0)).min(self.max.max(self.speed0))
    }
}

impl WindSource for RampWind {
    fn v_air_world(&self, t: f64) -> Vector3<f64> {
        air_velocity_world(self.speed(t), self.from, self.updraft)
    }
}
