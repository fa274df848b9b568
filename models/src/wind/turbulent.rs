//! Turbulent wind: a mean speed at rotor height with Frøya gusts (see [`crate::spectra`]), a direction that may
//! drift, and an updraft angle.
//!
//! Only the longitudinal gust component is modelled (the one Frøya specifies); it acts along the mean direction.
//! The realisation covers periods from `longest_period_s` down to 0.5 s, log-spaced: the helicopter's contact
//! dynamics filter out faster gusts, and the paper's mean wind is a 10-minute or 1-hour mean, so slower
//! variations are part of the mean.

use super::{air_velocity_world, WindSource};
use crate::signal::{Harmonics, Signal, Tabulated};
use crate::spectra::{realise, stream, Froya, Spacing};
use nalgebra::Vector3;
use std::f64::consts::TAU;

#[derive(Debug)]
pub struct TurbulentWind {
    /// Mean horizontal speed at the rotor, m/s.
    pub mean_speed: f64,
    /// Direction the wind comes from, rad (mean plus any drift).
    pub from: Box<dyn Signal>,
    /// Updraft angle θ_u, rad.
    pub updraft: f64,
    /// The gust u′(t), m/s.
    pub gust: Harmonics,
    /// The gust sampled over the run ([`Self::tabulated`]), read where it covers the time.
    pub gust_table: Option<Tabulated<1>>,
    /// σ_u of the realisation (√ of its mean square), m/s.
    pub sigma_u: f64,
}

impl TurbulentWind {
    /// Frøya gusts for a mean `mean_speed` (m/s) at `height_m` above the sea, `components` harmonics between
    /// 1/`longest_period_s` and 2 Hz, seeded; `gust_scale` multiplies the gust (1 = the spectrum's intensity).
    #[allow(clippy::too_many_arguments)] // the scenario's `[wind]` keys, one argument each
    pub fn froya(
        mean_speed: f64,
        height_m: f64,
        from: Box<dyn Signal>,
        updraft: f64,
        longest_period_s: f64,
        components: usize,
        gust_scale: f64,
        seed: u64,
    ) -> Self {
        let model = Froya::with_mean_at(mean_speed, height_m);
        // S(ω) = S(f)/(2π) for ω = 2πf.
        let gust = realise(
            |w| gust_scale * gust_scale * model.spectrum(w / TAU, height_m) / TAU,
            TAU / longest_period_s,
            TAU * 2.0,
            components,
            Spacing::Logarithmic,
            &mut stream(seed, 1),
        );
        let sigma_u = gust.mean_square().sqrt();
        TurbulentWind {
            mean_speed,
            from,
            updraft,
            gust,
            gust_table: None,
            sigma_u,
        }
    }

    /// The same wind with its gust sampled once over [0, `t_end`] (s): the run's evaluations then cost one quintic
    /// each instead of a sine per component ([`Tabulated`]).
    pub fn tabulated(mut self, t_end: f64) -> Self {
        self.gust_table = Some(self.gust.tabulated(0.0, t_end));
        self
    }

    /// The gust u′(t), m/s.
    fn gust_at(&self, t: f64) -> f64 {
        match self.gust_table.as_ref().and_then(|g| g.at(t)) {
            Some([c]) => c.value,
            None => self.gust.at(t).value,
        }
    }

    /// Horizontal speed at `t`, m/s (never negative).
    pub fn speed(&self, t: f64) -> f64 {
        (self.mean_speed + self.gust_at(t)).max(0.0)
    }
}

impl WindSource for TurbulentWind {
    fn v_air_world(&self, t: f64) -> Vector3<f64> {
        air_velocity_world(self.speed(t), self.from.at(t).value, self.updraft)
    }

    fn gust_normalised(&self, t: f64) -> f64 {
        if self.sigma_u > 0.0 {
            self.gust_at(t) / self.sigma_u
        } else {
            0.0
        }
    }
}
