//! `[wind]`: the wind source of a scenario.

use super::check::Check;
use super::deck_motion_file::DriftFile;
use crate::error::HarnessError;
use helistab_models::signal::{Constant, Drift, Signal, Sum};
use helistab_models::wind::{load_wind_csv, RampWind, TurbulentWind, WindSource};
use serde::Deserialize;
use std::path::PathBuf;

#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum WindFile {
    /// A steady or ramping wind: `speed_m_s` until `start_s`, then rising at `rate_m_s2` up to `max_m_s`.
    Ramp {
        /// Where the wind comes from, measured from the vessel's bow, > 0 to starboard, degrees.
        from_deg: f64,
        speed_m_s: f64,
        #[serde(default)]
        rate_m_s2: f64,
        #[serde(default)]
        start_s: f64,
        max_m_s: Option<f64>,
        /// Updraft angle θ_u, degrees.
        #[serde(default)]
        updraft_deg: f64,
    },
    /// Frøya turbulence about a mean at rotor height, seeded, with an optional direction drift.
    Turbulent {
        from_deg: f64,
        /// Mean horizontal speed at the rotor, m/s.
        mean_speed_m_s: f64,
        /// Rotor height above the sea, m (the Frøya spectrum depends on it). Default 40.
        #[serde(default = "default_height")]
        height_m: f64,
        #[serde(default)]
        updraft_deg: f64,
        /// Multiplies the spectrum's gust amplitude (1 = Frøya's intensity). Default 1.
        #[serde(default = "one")]
        gust_scale: f64,
        /// Longest gust period realised, s. Default 600 (slower variation belongs to the 10-minute mean).
        #[serde(default = "default_longest")]
        longest_period_s: f64,
        #[serde(default = "default_components")]
        components: usize,
        #[serde(default = "default_seed")]
        seed: u64,
        /// The direction coming round: `rate_deg_s` > 0 turns it towards starboard.
        direction_drift: Option<DriftFile>,
    },
    /// A recorded wind (CSV: time_s, speed_m_s, from_deg[, updraft_deg]).
    Csv { file: PathBuf },
}

fn default_height() -> f64 {
    40.0
}
fn one() -> f64 {
    1.0
}
fn default_longest() -> f64 {
    600.0
}
fn default_components() -> usize {
    256
}
fn default_seed() -> u64 {
    1
}

impl WindFile {
    /// The source and the time span a recording covers (if it is one).
    pub(crate) fn build(
        self,
        c: &Check,
    ) -> Result<(Box<dyn WindSource>, Option<f64>), HarnessError> {
        Ok(match self {
            WindFile::Ramp {
                from_deg,
                speed_m_s,
                rate_m_s2,
                start_s,
                max_m_s,
                updraft_deg,
            } => (
                Box::new(RampWind {
                    from: c.finite("wind.from_deg", from_deg)?.to_radians(),
                    speed0: c.non_negative("wind.speed_m_s", speed_m_s)?,
                    rate: c.finite("wind.rate_m_s2", rate_m_s2)?,
                    start_s: c.finite("wind.start_s", start_s)?,
                    max: c.finite("wind.max_m_s", max_m_s.unwrap_or(f64::MAX))?,
                    updraft: c
                        .in_range("wind.updraft_deg", updraft_deg, -30.0, 30.0)?
                        .to_radians(),
                }),
                None,
            ),
            WindFile::Turbulent {
                from_deg,
                mean_speed_m_s,
                height_m,
                updraft_deg,
                gust_scale,
                longest_period_s,
                components,
                seed,
                direction_drift,
            } => {
                let from = Constant(c.finite("wind.from_deg", from_deg)?.to_radians());
                let from: Box<dyn Signal> = match direction_drift {
                    None => Box::new(from),
                    Some(d) => {
                        let d: Drift = d.build(c, "wind.direction_drift")?;
                        Box::new(Sum(vec![Box::new(from), Box::new(d)]))
                    }
                };
                if components == 0 {
                    return Err(c.bad("wind.components", "must be ≥ 1 (got 0)".into()));
                }
                (
                    Box::new(TurbulentWind::froya(
                        c.positive("wind.mean_speed_m_s", mean_speed_m_s)?,
                        c.in_range("wind.height_m", height_m, 1.0, 300.0)?,
                        from,
                        c.in_range("wind.updraft_deg", updraft_deg, -30.0, 30.0)?
                            .to_radians(),
                        c.in_range("wind.longest_period_s", longest_period_s, 1.0, 3600.0)?,
                        components,
                        c.non_negative("wind.gust_scale", gust_scale)?,
                        seed,
                    )),
                    None,
                )
            }
            WindFile::Csv { file } => {
                let w = load_wind_csv(&c.relative(&file))?;
                let span = w.duration_s;
                (Box::new(w), Some(span))
            }
        })
    }
}
