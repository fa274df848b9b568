//! `[rotors]`: what the rotors do over the run — stationary or at MPOG, cyclic inputs over time, lift fluctuation.

use crate::error::HarnessError;
use crate::io::Check;
use helistab_models::forces::control_schedule::{ControlInputs, ControlSchedule};
use helistab_models::forces::lift_fluctuation::LiftFluctuation;
use serde::Deserialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RotorStateFile {
    /// Rotors stopped: no lift, torque or control forces.
    #[default]
    Stationary,
    /// Turning at minimum pitch on ground.
    Mpog,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RotorsFile {
    pub state: RotorStateFile,
    /// Constant control inputs (–), when there is no `control_schedule`.
    pub cyclic_lon: f64,
    pub cyclic_lat: f64,
    pub pedal: f64,
    /// Control inputs over time: `[[t_s, cyclic_lon, cyclic_lat, pedal], ...]` (pedal may be left out), linear
    /// between points, held outside.
    pub control_schedule: Option<Vec<Vec<f64>>>,
    pub lift_fluctuation: Option<LiftFluctuationFile>,
    /// Run-up time from stationary to MPOG speed at the start of the run, s (0: at speed from the start).
    pub spin_up_s: f64,
    /// Multiplies the type's MPOG lift (Eqs. 14–15), –: its uncertainty in a study (section 5.2). Default 1.
    pub lift_scale: f64,
}

impl Default for RotorsFile {
    fn default() -> Self {
        RotorsFile {
            state: RotorStateFile::default(),
            cyclic_lon: 0.0,
            cyclic_lat: 0.0,
            pedal: 0.0,
            control_schedule: None,
            lift_fluctuation: None,
            spin_up_s: 0.0,
            lift_scale: 1.0,
        }
    }
}

/// See `helistab_models::forces::lift_fluctuation`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LiftFluctuationFile {
    /// σ of the relative fluctuation (0.1 ≈ the trials' ±20 % peaks).
    pub std_frac: f64,
    /// Correlation with the wind's gusts, in [−1, 1]. Default 0.
    #[serde(default)]
    pub gust_correlation: f64,
    #[serde(default = "default_shortest")]
    pub shortest_period_s: f64,
    #[serde(default = "default_longest")]
    pub longest_period_s: f64,
    #[serde(default = "super::defaults::seed")]
    pub seed: u64,
}

fn default_shortest() -> f64 {
    1.0
}
fn default_longest() -> f64 {
    30.0
}

impl RotorsFile {
    pub(crate) fn build(self, c: &Check) -> Result<crate::environment::Rotors, HarnessError> {
        let controls = match self.control_schedule {
            None => ControlSchedule::constant(ControlInputs {
                cyclic_lon: c.finite("rotors.cyclic_lon", self.cyclic_lon)?,
                cyclic_lat: c.finite("rotors.cyclic_lat", self.cyclic_lat)?,
                pedal: c.finite("rotors.pedal", self.pedal)?,
            }),
            Some(points) => {
                if points.is_empty() {
                    return Err(c.bad("rotors.control_schedule", "needs at least one point".into()));
                }
                let mut out: Vec<(f64, ControlInputs)> = Vec::with_capacity(points.len());
                for (i, p) in points.into_iter().enumerate() {
                    let key = format!("rotors.control_schedule[{i}]");
                    if !(3..=4).contains(&p.len()) {
                        return Err(c.bad(
                            &key,
                            format!("must be [t_s, cyclic_lon, cyclic_lat] or [.., pedal] (got {} numbers)", p.len()),
                        ));
                    }
                    let t = c.finite(&key, p[0])?;
                    if out.last().is_some_and(|&(q, _)| t <= q) {
                        return Err(c.bad(&key, format!("times must increase (got {t})")));
                    }
                    out.push((
                        t,
                        ControlInputs {
                            cyclic_lon: c.finite(&key, p[1])?,
                            cyclic_lat: c.finite(&key, p[2])?,
                            pedal: c.finite(&key, p.get(3).copied().unwrap_or(0.0))?,
                        },
                    ));
                }
                ControlSchedule { points: out }
            }
        };
        let fluctuation = match self.lift_fluctuation {
            None => None,
            Some(f) => {
                let shortest = c.positive(
                    "rotors.lift_fluctuation.shortest_period_s",
                    f.shortest_period_s,
                )?;
                let longest = c.positive(
                    "rotors.lift_fluctuation.longest_period_s",
                    f.longest_period_s,
                )?;
                if longest <= shortest {
                    return Err(c.bad(
                        "rotors.lift_fluctuation.longest_period_s",
                        format!("must exceed shortest_period_s = {shortest} (got {longest})"),
                    ));
                }
                Some(LiftFluctuation::new(
                    c.in_range("rotors.lift_fluctuation.std_frac", f.std_frac, 0.0, 0.5)?,
                    c.in_range(
                        "rotors.lift_fluctuation.gust_correlation",
                        f.gust_correlation,
                        -1.0,
                        1.0,
                    )?,
                    shortest,
                    longest,
                    f.seed,
                ))
            }
        };
        let mpog = self.state == RotorStateFile::Mpog;
        let spin_up_s = c.non_negative("rotors.spin_up_s", self.spin_up_s)?;
        if spin_up_s > 0.0 && !mpog {
            return Err(c.bad(
                "rotors.spin_up_s",
                format!("a run-up needs state = \"mpog\" (got {spin_up_s} s with the rotors stationary)"),
            ));
        }
        let lift_scale = c.in_range("rotors.lift_scale", self.lift_scale, 0.0, 10.0)?;
        Ok(crate::environment::Rotors {
            mpog,
            controls,
            fluctuation,
            spin_up_s,
            lift_scale,
        })
    }
}
