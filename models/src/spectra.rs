//! Spectra of the environment and their random-phase realisation.
//!
//! - Waves: JONSWAP (DNV-RP-C205 §3.5.5), with the normalising factor A_γ = 1 − 0.287·ln γ so that
//!   m₀ = ∫S dω ≈ Hs²/16.
//! - Wind: the Frøya spectrum of the longitudinal gust component (DNV-RP-C205 §2.3.4; Andersen & Løvseth, measured
//!   over the sea off Norway). It is the one the offshore standards prescribe for wind over open water, which is
//!   where a helideck is; Kaimal and von Kármán were fitted over land.
//!
//! A realisation is a sum of harmonics with seeded random phases (and frequencies jittered within their bins so
//! the record does not repeat): smooth (C^∞) and identical for identical seeds.

use crate::signal::{Harmonic, Harmonics};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// JONSWAP spectral density S(ω), m²·s/rad, of waves with significant height `hs_m`, peak period `tp_s` and peak
/// enhancement `gamma` (3.3 typical of the North Sea).
pub fn jonswap(omega: f64, hs_m: f64, tp_s: f64, gamma: f64) -> f64 {
    if omega <= 0.0 {
        return 0.0;
    }
    let wp = std::f64::consts::TAU / tp_s;
    let r = omega / wp;
    let s_pm = 5.0 / 16.0 * hs_m * hs_m * wp.powi(4) / omega.powi(5) * (-1.25 / r.powi(4)).exp();
    let sigma = if omega <= wp { 0.07 } else { 0.09 };
    let peak = gamma.powf((-0.5 * ((omega - wp) / (sigma * wp)).powi(2)).exp());
    (1.0 - 0.287 * gamma.ln()) * s_pm * peak
}

/// The Frøya wind model (DNV-RP-C205 Eq. 2.3.4-…): 1-hour mean `u0` (m/s) at 10 m above the sea.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Froya {
    pub u0: f64,
}

impl Froya {
    /// Mean wind speed at height `z_m` above the sea, m/s: U₀·(1 + C·ln(z/10)), C = 0.0573·√(1 + 0.148·U₀).
    pub fn mean_at(&self, z_m: f64) -> f64 {
        let c = 0.0573 * (1.0 + 0.148 * self.u0).sqrt();
        self.u0 * (1.0 + c * (z_m / 10.0).ln())
    }

    /// The turbulence intensity at height `z_m`: I_u = 0.06·(1 + 0.043·U₀)·(z/10)^(−0.22).
    pub fn intensity_at(&self, z_m: f64) -> f64 {
        0.06 * (1.0 + 0.043 * self.u0) * (z_m / 10.0).powf(-0.22)
    }

    /// The mean over `t_s` seconds at height `z_m`, m/s: the 1-hour mean × (1 − 0.41·I_u·ln(t/3600)).
    pub fn mean_over(&self, t_s: f64, z_m: f64) -> f64 {
        self.mean_at(z_m) * (1.0 - 0.41 * self.intensity_at(z_m) * (t_s / 3600.0).ln())
    }

    /// The gust over `gust_s` seconds that comes with a 10-min mean of `v10` (m/s) at height `z_m`, as a factor on
    /// `v10` (1 in still air). U₀ is found so that the model's 10-min mean at `z_m` is `v10` (fixed-point
    /// iteration: the mean is nearly proportional to U₀).
    pub fn gust_factor(v10: f64, z_m: f64, gust_s: f64) -> f64 {
        if !(v10 > 0.0) {
            return 1.0;
        }
        let mut m = Froya { u0: v10 };
        for _ in 0..60 {
            m.u0 *= v10 / m.mean_over(600.0, z_m);
        }
        m.mean_over(gust_s, z_m) / m.mean_over(600.0, z_m)
    }

    /// The model whose mean at height `z_m` is `u_z` (m/s): the inverse of [`Froya::mean_at`], by fixed-point
    /// iteration (a contraction: the profile factor varies slowly with U₀).
    pub fn with_mean_at(u_z: f64, z_m: f64) -> Self {
        let mut m = Froya { u0: u_z };
        for _ in 0..50 {
            m.u0 = u_z * m.u0 / m.mean_at(z_m);
        }
        m
    }

    /// Longitudinal gust spectral density S(f) at height `z_m`, (m/s)²/Hz, f in Hz:
    /// 320·(U₀/10)²·(z/10)^0.45 / (1 + f̃ⁿ)^(5/(3n)), f̃ = 172·f·(z/10)^(2/3)·(U₀/10)^(−3/4), n = 0.468.
    pub fn spectrum(&self, f_hz: f64, z_m: f64) -> f64 {
        const N: f64 = 0.468;
        let zr = z_m / 10.0;
        let ur = self.u0 / 10.0;
        let ft = 172.0 * f_hz * zr.powf(2.0 / 3.0) * ur.powf(-0.75);
        320.0 * ur * ur * zr.powf(0.45) / (1.0 + ft.powf(N)).powf(5.0 / (3.0 * N))
    }
}

/// How the band is divided into bins.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spacing {
    Linear,
    Logarithmic,
}

/// A random-phase realisation of the one-sided spectral density `s(ω)` (units²·s/rad) over [ω_lo, ω_hi] (rad/s)
/// with `n` components: one per bin, at a frequency drawn uniformly in the bin, amplitude √(2·S(ωᵢ)·Δωᵢ), phase
/// uniform in [0, 2π). Its long-time mean square is Σ S(ωᵢ)·Δωᵢ ≈ ∫S dω over the band.
pub fn realise(
    s: impl Fn(f64) -> f64,
    omega_lo: f64,
    omega_hi: f64,
    n: usize,
    spacing: Spacing,
    rng: &mut ChaCha8Rng,
) -> Harmonics {
    let edge = |i: usize| {
        let x = i as f64 / n as f64;
        match spacing {
            Spacing::Linear => omega_lo + (omega_hi - omega_lo) * x,
            Spacing::Logarithmic => omega_lo * (omega_hi / omega_lo).powf(x),
        }
    };
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let (a, b) = (edge(i), edge(i + 1));
        let omega = a + (b - a) * rng.random::<f64>();
        let phase = std::f64::consts::TAU * rng.random::<f64>();
        out.push(Harmonic {
            amplitude: (2.0 * s(omega) * (b - a)).sqrt(),
            omega,
            phase,
        });
    }
    Harmonics(out)
}

/// The random stream for one purpose of one seed (the purposes are independent of each other).
pub fn stream(seed: u64, purpose: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(purpose);
    rng
}

/// Seeded standard-normal samples (Box–Muller on the ChaCha stream `purpose` of `seed`): measurement noise for
/// synthetic trials, identical for identical seeds.
pub struct GaussianNoise(ChaCha8Rng);

impl GaussianNoise {
    pub fn new(seed: u64, purpose: u64) -> Self {
        GaussianNoise(stream(seed, purpose))
    }

    /// One N(0, 1) sample.
    pub fn normal(&mut self) -> f64 {
        let u1: f64 = self.0.random::<f64>().max(1e-300);
        let u2: f64 = self.0.random();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

#[cfg(test)]
mod froya_tests {
    use super::*;

    /// The Frøya gust worked by hand for U₀ = 20 m/s at z = 35 m: C = 0.0573·√3.96 = 0.11403, the 1-h mean
    /// 20·(1 + C·ln 3.5) = 22.857; I_u = 0.06·1.86·3.5^(−0.22) = 0.08472; the 10-min mean is the 1-h mean ×
    /// (1 + 0.41·I_u·ln 6) and the 3-s gust × (1 + 0.41·I_u·ln 1200), so the factor is
    /// (1 + 0.034734·7.0901)/(1 + 0.034734·1.7918) = 1.17325.
    #[test]
    fn the_froya_gust_factor_is_worked_by_hand() {
        let m = Froya { u0: 20.0 };
        assert!(
            (m.mean_at(35.0) - 22.857).abs() < 1e-3,
            "{}",
            m.mean_at(35.0)
        );
        assert!((m.intensity_at(35.0) - 0.08472).abs() < 1e-5);
        let v10 = m.mean_over(600.0, 35.0);
        let g = Froya::gust_factor(v10, 35.0, 3.0);
        assert!((g - 1.17325).abs() < 1e-5, "{g}");
        assert_eq!(Froya::gust_factor(0.0, 35.0, 3.0), 1.0);
    }
}
