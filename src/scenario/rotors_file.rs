//! `[rotors]`: what the rotors do over the run — stationary or at MPOG, cyclic inputs over time, lift fluctuation.

use super::check::Check;
use crate::error::HarnessError;
use helistab_models::aero::RotorState;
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

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorsFile {
    #[serde(default)]
    pub state: RotorStateFile,
    /// Constant control inputs (–), when there is no `control_schedule`.
    #[serde(default)]
    pub cyclic_lon: f64,
    #[serde(default)]
    pub cyclic_lat: f64,
    #[serde(default)]
    pub pedal: f64,
    /// Control inputs over time: `[[t_s, cyclic_lon, cyclic_lat, pedal], ...]` (pedal may be left out), linear
    /// between points, held outside.
    pub control_schedule: Option<Vec<Vec<f64>>>,
    pub lift_fluctuation: Option<LiftFluctuationFile>,
    /// Run-up time from stationary to MPOG speed at the start of the run, s (0: at speed from the start).
    #[serde(default)]
    pub spin_up_s: f64,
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
    #[serde(default = "default_seed")]
    pub seed: u64,
}

fn default_shortest() -> f64 {
    1.0
}
fn default_longest() -> f64 {
    30.0
}
fn default_seed() -> u64 {
    1
}

/// The rotors over a run.
#[derive(Debug, Clone, Default)]
pub struct Rotors {
    pub mpog: bool,
    pub controls: ControlSchedule,
    pub fluctuation: Option<LiftFluctuation>,
    /// Run-up time, s: the rotor speed rises linearly from 0 at t = 0 to MPOG speed at `spin_up_s`.
    pub spin_up_s: f64,
}

impl Rotors {
    /// The rotor state at `t`, the wind's normalised gust being `gust_normalised`.
    pub fn at(&self, t: f64, gust_normalised: f64) -> RotorState {
        let u = self.controls.at(t);
        RotorState {
            mpog: self.mpog,
            cyclic: (u.cyclic_lon, u.cyclic_lat),
            pedal: u.pedal,
            lift_factor: self
                .fluctuation
                .as_ref()
                .map_or(1.0, |f| f.factor(t, gust_normalised)),
            speed_factor: self.speed_factor(t),
        }
    }

    /// (Ω/Ω_MPOG)² at `t`: the rotor speed rising linearly over the run-up, the rotor-borne loads with its square.
    pub fn speed_factor(&self, t: f64) -> f64 {
        if self.spin_up_s > 0.0 && t < self.spin_up_s {
            (t.max(0.0) / self.spin_up_s).powi(2)
        } else {
            1.0
        }
    }
}

impl RotorsFile {
    pub(crate) fn build(self, c: &Check) -> Result<Rotors, HarnessError> {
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
        Ok(Rotors {
            mpog,
            controls,
            fluctuation,
            spin_up_s,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rotor speed rises linearly over the run-up, so the loads' factor is its square: 0 at the start, 1/4 at
    /// half-time, 1 from the end on (and before the run, 0); without a run-up, 1 throughout.
    #[test]
    fn the_speed_factor_is_the_square_of_the_run_up_fraction() {
        let rotors = |spin_up_s| Rotors {
            mpog: true,
            spin_up_s,
            ..Rotors::default()
        };
        let r = rotors(4.0);
        for (t, k) in [
            (-1.0, 0.0),
            (0.0, 0.0),
            (1.0, 1.0 / 16.0),
            (2.0, 0.25),
            (4.0, 1.0),
            (9.0, 1.0),
        ] {
            assert_eq!(r.speed_factor(t), k, "t = {t}");
            assert_eq!(r.at(t, 0.0).speed_factor, k, "t = {t}");
        }
        for t in [0.0, 1e-9, 3.0] {
            assert_eq!(rotors(0.0).speed_factor(t), 1.0);
        }
    }
}
