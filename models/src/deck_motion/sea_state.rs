//! A spectral sea state: a JONSWAP spectrum of the wave elevation through a vessel's response table (RAOs), with
//! seeded random phases. Linear seakeeping: every degree of freedom responds to each wave component with the
//! table's amplitude and phase at that frequency, so the six motions are correlated as on a real vessel.
//!
//! ## Response table (CSV, see [`crate::csv_table`])
//! Columns: `omega_rad_s`, then for each DOF `<dof>_amp` and `<dof>_phase_deg`, dof ∈ surge, sway, heave (amp in m
//! per m of wave amplitude) and roll, pitch, yaw (amp in degrees per m). The phase is the response's lead over the
//! wave elevation at the vessel's reference point: response = |H|·ζ·sin(ωt + ε + φ_H) for a wave ζ·sin(ωt + ε).
//! Between rows the complex RAO H = |H|·e^{iφ} is interpolated linearly (so phases never wrap the long way round);
//! outside the table's band the response is zero.

use super::vessel::Dof6;
use crate::csv_table::read_table;
use crate::error::ModelError;
use crate::signal::{step_for, Channel, Harmonic, Harmonics, Tabulated};
use crate::spectra::{jonswap, realise, stream, Spacing};
use std::path::Path;

/// The DOF names in table order: translations (m/m) then rotations (deg/m).
pub const DOFS: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];

/// A vessel response table: complex RAO per DOF against frequency. Rotations in rad per m internally.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseTable {
    pub omega: Vec<f64>,
    /// (re, im) of H per DOF per row.
    pub h: [Vec<(f64, f64)>; 6],
}

impl ResponseTable {
    pub fn load(path: &Path) -> Result<Self, ModelError> {
        let mut names = vec!["omega_rad_s".to_string()];
        for d in DOFS {
            names.push(format!("{d}_amp"));
            names.push(format!("{d}_phase_deg"));
        }
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        let t = read_table(path, &refs, 2)?;
        if t.columns[0][0] <= 0.0 {
            return Err(ModelError::Csv {
                file: path.to_path_buf(),
                line: 2,
                column: "omega_rad_s".into(),
                message: format!("frequencies must be > 0 (got {})", t.columns[0][0]),
            });
        }
        let h = std::array::from_fn(|d| {
            let scale = if d >= 3 { 1f64.to_radians() } else { 1.0 };
            let amp = &t.columns[1 + 2 * d];
            let phase = &t.columns[2 + 2 * d];
            amp.iter()
                .zip(phase)
                .map(|(a, p)| {
                    let (s, c) = p.to_radians().sin_cos();
                    (a * scale * c, a * scale * s)
                })
                .collect()
        });
        Ok(ResponseTable {
            omega: t.columns[0].clone(),
            h,
        })
    }

    /// |H| and phase (rad) of DOF `d` at ω; zero outside the table.
    pub fn at(&self, d: usize, omega: f64) -> (f64, f64) {
        let w = &self.omega;
        if omega < w[0] || omega > w[w.len() - 1] {
            return (0.0, 0.0);
        }
        let i = (w.partition_point(|&x| x <= omega).max(1) - 1).min(w.len() - 2);
        let s = (omega - w[i]) / (w[i + 1] - w[i]);
        let (a, b) = (self.h[d][i], self.h[d][i + 1]);
        let re = a.0 + s * (b.0 - a.0);
        let im = a.1 + s * (b.1 - a.1);
        (re.hypot(im), im.atan2(re))
    }
}

/// A JONSWAP sea state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeaState {
    /// Significant wave height Hs, m.
    pub hs_m: f64,
    /// Peak period Tp, s.
    pub tp_s: f64,
    /// Peak enhancement γ (3.3 by default).
    pub gamma: f64,
    /// Number of wave components.
    pub components: usize,
    pub seed: u64,
}

impl SeaState {
    /// The wave elevation at the vessel's reference point, m, realised over the response table's band.
    pub fn elevation(&self, table: &ResponseTable) -> Harmonics {
        let lo = table.omega[0];
        let hi = table.omega[table.omega.len() - 1];
        realise(
            |w| jonswap(w, self.hs_m, self.tp_s, self.gamma),
            lo,
            hi,
            self.components,
            Spacing::Linear,
            &mut stream(self.seed, 0),
        )
    }

    /// The vessel's six motions: each wave component through the table.
    pub fn vessel_motion(&self, table: &ResponseTable) -> SpectralMotion {
        let waves = self.elevation(table);
        let mut m = SpectralMotion {
            omega: Vec::with_capacity(waves.0.len()),
            phase: Vec::with_capacity(waves.0.len()),
            coef: Default::default(),
        };
        for c in &waves.0 {
            m.omega.push(c.omega);
            m.phase.push(c.phase);
            for d in 0..6 {
                let (amp, phase) = table.at(d, c.omega);
                let (s, co) = phase.sin_cos();
                // |H|·ζ·sin(θ + φ) = ζ|H|cos φ · sin θ + ζ|H|sin φ · cos θ.
                m.coef[d].push((amp * c.amplitude * co, amp * c.amplitude * s));
            }
        }
        m
    }
}

/// The six motions of a sea state: per wave component i, θᵢ = ωᵢ·t + εᵢ is evaluated once and each DOF d adds
/// aᵢd·sin θᵢ + bᵢd·cos θᵢ (its RAO's amplitude and phase folded into aᵢd, bᵢd).
#[derive(Debug, Clone, PartialEq)]
pub struct SpectralMotion {
    pub omega: Vec<f64>,
    pub phase: Vec<f64>,
    pub coef: [Vec<(f64, f64)>; 6],
}

impl SpectralMotion {
    /// DOF `d` as a plain sum of harmonics (for tests and inspection).
    pub fn dof(&self, d: usize) -> Harmonics {
        Harmonics(
            self.omega
                .iter()
                .zip(&self.phase)
                .zip(&self.coef[d])
                .map(|((&omega, &eps), &(a, b))| Harmonic {
                    amplitude: a.hypot(b),
                    omega,
                    phase: eps + b.atan2(a),
                })
                .collect(),
        )
    }
}

impl Dof6 for SpectralMotion {
    fn at(&self, t: f64) -> [Channel; 6] {
        let mut out = [Channel::default(); 6];
        for (i, (&w, &eps)) in self.omega.iter().zip(&self.phase).enumerate() {
            let (s, c) = (w * t + eps).sin_cos();
            for (d, o) in out.iter_mut().enumerate() {
                let (a, b) = self.coef[d][i];
                let v = a * s + b * c;
                o.value += v;
                o.rate += w * (a * c - b * s);
                o.accel -= w * w * v;
            }
        }
        out
    }
}

impl SpectralMotion {
    /// These motions sampled once over [t₀, t₁] at the step their fastest component needs
    /// ([`crate::signal::Tabulated`]); evaluated directly outside it.
    pub fn tabulated(self, t0: f64, t1: f64) -> TabulatedMotion {
        let omega_max = self.omega.iter().copied().fold(0.0, f64::max);
        let components = (0..self.omega.len())
            .map(|i| {
                (
                    self.omega[i],
                    self.phase[i],
                    std::array::from_fn(|d| self.coef[d][i]),
                )
            })
            .collect();
        let table = Tabulated::of_components(components, t0, t1, step_for(omega_max));
        TabulatedMotion { table, exact: self }
    }
}

/// A sea state's six motions read from their table where it covers the time.
#[derive(Debug)]
pub struct TabulatedMotion {
    table: Tabulated<6>,
    exact: SpectralMotion,
}

impl Dof6 for TabulatedMotion {
    fn at(&self, t: f64) -> [Channel; 6] {
        self.table.at(t).unwrap_or_else(|| self.exact.at(t))
    }
}
