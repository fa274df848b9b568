//! The environment of a run — the wind, the rotors, the air — and its loads on the helicopter at one instant, shared
//! by the analytic model (helicopter fixed to the deck) and the simulation (its actual state): the paper's force
//! models (section 5) fed with the relative wind.

use helistab_models::forces::control_schedule::ControlSchedule;
use helistab_models::forces::lift_fluctuation::LiftFluctuation;
use helistab_models::forces::relative_wind::RelativeWind;
use helistab_models::wind::WindSource;
use helistab_models::{AeroLoads, HelicopterModel, RotorState};
use nalgebra::{UnitQuaternion, Vector3};

/// What the helicopter stands in, built once from the scenario.
#[derive(Debug)]
pub struct Environment {
    /// Air density ρ, kg/m³.
    pub air_density: f64,
    pub rotors: Rotors,
    /// The air's velocity over time; none: still air.
    pub wind: Option<Box<dyn WindSource>>,
}

/// The loads and the relative wind they came from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AeroAt {
    pub loads: AeroLoads,
    pub wind: RelativeWind,
}

impl Environment {
    /// Whether `model` carries aerodynamic loads here: it has force models, and there is wind or the rotors turn
    /// (what makes [`Environment::loads_on`] `Some`).
    pub fn loads(&self, model: &HelicopterModel) -> bool {
        model.aero.is_some() && (self.wind.is_some() || self.rotors.mpog)
    }

    /// Aerodynamic loads (body frame) at time `t` on `model` with attitude `q_world_body` whose CoG moves at
    /// `v_cog_world`; `None` when there is no wind and the rotors are stationary (or no force models).
    pub fn loads_on(
        &self,
        model: &HelicopterModel,
        t: f64,
        q_world_body: &UnitQuaternion<f64>,
        v_cog_world: &Vector3<f64>,
    ) -> Option<AeroAt> {
        if !self.loads(model) {
            return None;
        }
        let aero = model.aero.as_ref()?;
        let v_air_world = self
            .wind
            .as_ref()
            .map_or_else(Vector3::zeros, |w| w.v_air_world(t));
        let wind = RelativeWind::new(&v_air_world, v_cog_world, q_world_body);
        let gust = self.wind.as_ref().map_or(0.0, |w| w.gust_normalised(t));
        Some(AeroAt {
            loads: aero.loads(&wind, self.air_density, &self.rotors.at(t, gust)),
            wind,
        })
    }
}

/// The rotors over a run.
#[derive(Debug, Clone)]
pub struct Rotors {
    pub mpog: bool,
    pub controls: ControlSchedule,
    pub fluctuation: Option<LiftFluctuation>,
    /// Run-up time, s: the rotor speed rises linearly from 0 at t = 0 to MPOG speed at `spin_up_s`.
    pub spin_up_s: f64,
    /// Multiplies the lift, –.
    pub lift_scale: f64,
}

impl Default for Rotors {
    /// Stationary rotors.
    fn default() -> Self {
        Rotors {
            mpog: false,
            controls: ControlSchedule::default(),
            fluctuation: None,
            spin_up_s: 0.0,
            lift_scale: 1.0,
        }
    }
}

impl Rotors {
    /// The rotor state at `t`, the wind's normalised gust being `gust_normalised`.
    pub fn at(&self, t: f64, gust_normalised: f64) -> RotorState {
        let u = self.controls.at(t);
        RotorState {
            mpog: self.mpog,
            cyclic: (u.cyclic_lon, u.cyclic_lat),
            pedal: u.pedal,
            lift_factor: self.lift_scale
                * self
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
