//! The environment's loads on the helicopter at one instant, shared by the analytic model (helicopter fixed to the
//! deck) and the simulation (its actual state): the paper's force models fed with the relative wind.

use crate::scenario::Scenario;
use helistab_models::aero::AeroLoads;
use helistab_models::forces::relative_wind::RelativeWind;
use helistab_models::HelicopterModel;
use nalgebra::{UnitQuaternion, Vector3};

/// The loads and the relative wind they came from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AeroAt {
    pub loads: AeroLoads,
    pub wind: RelativeWind,
}

/// Whether the helicopter carries aerodynamic loads in this scenario: it has force models, and there is wind or the
/// rotors turn (what makes [`aero_loads`] `Some`).
pub fn has_aero_loads(model: &HelicopterModel, scenario: &Scenario) -> bool {
    model.aero.is_some() && (scenario.wind.is_some() || scenario.rotors.mpog)
}

/// Aerodynamic loads (body frame) at time `t` for a helicopter with attitude `q_world_body` whose CoG moves at
/// `v_cog_world`; `None` when the scenario has no wind and the rotors are stationary (or no force models).
pub fn aero_loads(
    model: &HelicopterModel,
    scenario: &Scenario,
    t: f64,
    q_world_body: &UnitQuaternion<f64>,
    v_cog_world: &Vector3<f64>,
) -> Option<AeroAt> {
    if !has_aero_loads(model, scenario) {
        return None;
    }
    let aero = model.aero.as_ref()?;
    let v_air_world = scenario
        .wind
        .as_ref()
        .map_or_else(Vector3::zeros, |w| w.v_air_world(t));
    let wind = RelativeWind::new(&v_air_world, v_cog_world, q_world_body);
    let gust = scenario.wind.as_ref().map_or(0.0, |w| w.gust_normalised(t));
    Some(AeroAt {
        loads: aero.loads(&wind, scenario.air_density, &scenario.rotors.at(t, gust)),
        wind,
    })
}
