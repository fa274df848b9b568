//! Sums of harmonics: Σ aᵢ·sin(ωᵢ·t + φᵢ), exact derivatives.

use super::{Channel, Signal};
use std::f64::consts::TAU;

/// One component aᵢ·sin(ωᵢ·t + φᵢ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonic {
    /// Amplitude, units of the signal.
    pub amplitude: f64,
    /// Angular frequency ω, rad/s.
    pub omega: f64,
    /// Phase φ, rad.
    pub phase: f64,
}

impl Harmonic {
    /// A component of period `period_s` (s) and phase `phase` (rad).
    pub fn with_period(amplitude: f64, period_s: f64, phase: f64) -> Self {
        Harmonic {
            amplitude,
            omega: TAU / period_s,
            phase,
        }
    }
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct Harmonics(pub Vec<Harmonic>);

impl Harmonics {
    /// The long-time mean square, Σ aᵢ²/2 (for distinct frequencies).
    pub fn mean_square(&self) -> f64 {
        self.0.iter().map(|h| 0.5 * h.amplitude * h.amplitude).sum()
    }
}

impl Signal for Harmonics {
    fn at(&self, t: f64) -> Channel {
        let mut c = Channel::default();
        for h in &self.0 {
            let (s, co) = (h.omega * t + h.phase).sin_cos();
            c.value += h.amplitude * s;
            c.rate += h.amplitude * h.omega * co;
            c.accel -= h.amplitude * h.omega * h.omega * s;
        }
        c
    }
}
