//! Fluctuation of the MPOG lift about its mean (section 7.1.3: the Foinaven trials saw about ±20 %).
//!
//! The lift is L(t) = L̄·(1 + σ_L·n(t)), with n(t) a unit-variance random process: the gusts' own normalised
//! signal u′/σ_u with weight ρ (the correlation with the gusts) and an independent band-limited noise with weight
//! √(1 − ρ²). The noise has a flat spectrum between the band's periods, realised with seeded random phases
//! (smooth, identical for identical seeds). A peak of ±20 % is about ±2σ, so σ_L ≈ 0.1 reproduces the trials'
//! spread. The factor is floored at zero (a rotor at MPOG does not push down).

use crate::signal::{Harmonics, Signal};
use crate::spectra::{realise, stream, Spacing};
use std::f64::consts::TAU;

#[derive(Debug, Clone, PartialEq)]
pub struct LiftFluctuation {
    /// σ_L, the standard deviation of the relative fluctuation (–).
    pub std_frac: f64,
    /// ρ ∈ [−1, 1], the correlation with the normalised gust.
    pub gust_correlation: f64,
    /// The independent part, unit mean square.
    pub noise: Harmonics,
}

impl LiftFluctuation {
    /// Noise of periods between `shortest_period_s` and `longest_period_s`, 64 components, seeded.
    pub fn new(
        std_frac: f64,
        gust_correlation: f64,
        shortest_period_s: f64,
        longest_period_s: f64,
        seed: u64,
    ) -> Self {
        let mut noise = realise(
            |_| 1.0,
            TAU / longest_period_s,
            TAU / shortest_period_s,
            64,
            Spacing::Logarithmic,
            &mut stream(seed, 2),
        );
        let scale = 1.0 / noise.mean_square().sqrt();
        for h in &mut noise.0 {
            h.amplitude *= scale;
        }
        LiftFluctuation {
            std_frac,
            gust_correlation,
            noise,
        }
    }

    /// The lift factor 1 + σ_L·n(t) (≥ 0) given the normalised gust u′/σ_u at `t`.
    pub fn factor(&self, t: f64, gust_normalised: f64) -> f64 {
        let rho = self.gust_correlation;
        let n = rho * gust_normalised + (1.0 - rho * rho).max(0.0).sqrt() * self.noise.at(t).value;
        (1.0 + self.std_frac * n).max(0.0)
    }
}
