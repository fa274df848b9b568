//! `[wind]`: the wind source of a scenario.

use super::deck_motion_file::DriftFile;
use crate::error::HarnessError;
use crate::io::Check;
use helistab_models::signal::{Constant, Drift, Signal, Sum};
use helistab_models::wind::{load_wind_csv, RampWind, TurbulentWind, WindSource};
use serde::Deserialize;
use std::path::PathBuf;

#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum WindFile {
    /// A steady or ramping wind: `speed_m_s` until `start_s`, then rising at `rate_m_s2` up to `max_m_s`.
    Ramp(RampWindFile),
    /// Frøya turbulence about a mean at rotor height, seeded, with an optional direction drift.
    Turbulent(TurbulentWindFile),
    /// A recorded wind (CSV: time_s, speed_m_s, from_deg[, updraft_deg]).
    Csv(CsvWindFile),
}

/// A steady or ramping wind: `speed_m_s` until `start_s`, then rising at `rate_m_s2` up to `max_m_s`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RampWindFile {
    /// Where the wind comes from, measured from the vessel's bow, > 0 to starboard, degrees.
    pub from_deg: f64,
    pub speed_m_s: f64,
    #[serde(default)]
    pub rate_m_s2: f64,
    #[serde(default)]
    pub start_s: f64,
    pub max_m_s: Option<f64>,
    /// Updraft angle θ_u, degrees.
    #[serde(default)]
    pub updraft_deg: f64,
}

/// Frøya turbulence about a mean at rotor height, seeded, with an optional direction drift.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TurbulentWindFile {
    pub from_deg: f64,
    /// Mean horizontal speed at the rotor, m/s.
    pub mean_speed_m_s: f64,
    /// Rotor height above the sea, m (the Frøya spectrum depends on it). Default 40.
    #[serde(default = "default_height")]
    pub height_m: f64,
    #[serde(default)]
    pub updraft_deg: f64,
    /// Multiplies the spectrum's gust amplitude (1 = Frøya's intensity). Default 1.
    #[serde(default = "one")]
    pub gust_scale: f64,
    /// Longest gust period realised, s. Default 600 (slower variation belongs to the 10-minute mean).
    #[serde(default = "default_longest")]
    pub longest_period_s: f64,
    #[serde(default = "default_components")]
    pub components: usize,
    #[serde(default = "super::defaults::seed")]
    pub seed: u64,
    /// The direction coming round: `rate_deg_s` > 0 turns it towards starboard.
    pub direction_drift: Option<DriftFile>,
}

/// A recorded wind (CSV: time_s, speed_m_s, from_deg[, updraft_deg]).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CsvWindFile {
    pub file: PathBuf,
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

impl WindFile {
    /// Reads a `[wind]` table without its `kind` as the struct of that kind (see `super::kind_tables`); `None`
    /// for an unknown kind.
    pub(crate) fn read_kind(
        kind: &str,
        de: toml::de::ValueDeserializer<'_>,
    ) -> Option<Result<(), toml::de::Error>> {
        Some(match kind {
            "ramp" => RampWindFile::deserialize(de).map(drop),
            "turbulent" => TurbulentWindFile::deserialize(de).map(drop),
            "csv" => CsvWindFile::deserialize(de).map(drop),
            _ => return None,
        })
    }

    /// The source for a run of `duration_s`, and the time span a recording covers (if it is one).
    pub(crate) fn build(
        self,
        c: &Check,
        duration_s: f64,
    ) -> Result<(Box<dyn WindSource>, Option<f64>), HarnessError> {
        Ok(match self {
            WindFile::Ramp(RampWindFile {
                from_deg,
                speed_m_s,
                rate_m_s2,
                start_s,
                max_m_s,
                updraft_deg,
            }) => (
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
            WindFile::Turbulent(TurbulentWindFile {
                from_deg,
                mean_speed_m_s,
                height_m,
                updraft_deg,
                gust_scale,
                longest_period_s,
                components,
                seed,
                direction_drift,
            }) => {
                let from = Constant(c.finite("wind.from_deg", from_deg)?.to_radians());
                let from: Box<dyn Signal> = match direction_drift {
                    None => Box::new(from),
                    Some(d) => {
                        let d: Drift = d.build(c, "wind.direction_drift")?;
                        Box::new(Sum(vec![Box::new(from), Box::new(d)]))
                    }
                };
                if !(1..=super::defaults::limits::COMPONENTS).contains(&components) {
                    return Err(c.bad(
                        "wind.components",
                        format!(
                            "must be in [1, {}] (got {components})",
                            super::defaults::limits::COMPONENTS
                        ),
                    ));
                }
                (
                    Box::new(
                        TurbulentWind::froya(
                            c.positive("wind.mean_speed_m_s", mean_speed_m_s)?,
                            c.in_range("wind.height_m", height_m, 1.0, 300.0)?,
                            from,
                            c.in_range("wind.updraft_deg", updraft_deg, -30.0, 30.0)?
                                .to_radians(),
                            c.in_range("wind.longest_period_s", longest_period_s, 1.0, 3600.0)?,
                            components,
                            c.non_negative("wind.gust_scale", gust_scale)?,
                            seed,
                        )
                        .tabulated(duration_s + super::deck_motion_file::TABLE_MARGIN_S),
                    ),
                    None,
                )
            }
            WindFile::Csv(CsvWindFile { file }) => {
                let w = load_wind_csv(&c.input_file("wind.file", &file)?)?;
                let span = w.duration_s;
                (Box::new(w), Some(span))
            }
        })
    }
}
