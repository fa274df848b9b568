//! Smooth scalar signals of time — the building blocks of the deck-motion and wind sources.
//!
//! Every signal answers its value and its first two time derivatives exactly ([`Channel`]), so that the
//! kinematic deck of the simulation and the analytic model see the same, consistently differentiated motion.

mod angles;
mod drift;
mod harmonics;
mod pulse;
mod spline;
mod tabulated;

pub use angles::{unwrap_degrees, DirectionFormat};
pub use drift::Drift;
pub use harmonics::{Harmonic, Harmonics};
pub use pulse::Pulse;
pub use spline::CubicSpline;
pub use tabulated::{step_for, Tabulated};

/// A signal's value, rate and second derivative at one instant (units of the signal, per s, per s²).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Channel {
    pub value: f64,
    pub rate: f64,
    pub accel: f64,
}

impl std::ops::Add for Channel {
    type Output = Channel;
    fn add(self, o: Channel) -> Channel {
        Channel {
            value: self.value + o.value,
            rate: self.rate + o.rate,
            accel: self.accel + o.accel,
        }
    }
}

impl std::ops::Mul<f64> for Channel {
    type Output = Channel;
    fn mul(self, k: f64) -> Channel {
        Channel {
            value: self.value * k,
            rate: self.rate * k,
            accel: self.accel * k,
        }
    }
}

/// A scalar signal of time, C² where the simulation needs accelerations.
pub trait Signal: Send + Sync + std::fmt::Debug {
    fn at(&self, t: f64) -> Channel;
}

/// No motion.
#[derive(Debug, Clone, Copy, Default)]
pub struct Zero;

impl Signal for Zero {
    fn at(&self, _t: f64) -> Channel {
        Channel::default()
    }
}

/// A constant value.
#[derive(Debug, Clone, Copy, Default)]
pub struct Constant(pub f64);

impl Signal for Constant {
    fn at(&self, _t: f64) -> Channel {
        Channel {
            value: self.0,
            ..Channel::default()
        }
    }
}

/// The sum of several signals.
#[derive(Debug, Default)]
pub struct Sum(pub Vec<Box<dyn Signal>>);

impl Signal for Sum {
    fn at(&self, t: f64) -> Channel {
        self.0
            .iter()
            .fold(Channel::default(), |acc, s| acc + s.at(t))
    }
}
