//! The `limits` envelope at a sweep point (`[report] envelope = true`): the critical deck tilt that the envelope
//! gives for the point's wind and downhill direction, against the simulated onset's. The envelope is what
//! `helistab limits` computes by default — the paper's point-mass statics on a deck at the effective inclination,
//! the aerodynamic loads of a helicopter at rest tilted with it — evaluated at the relative wind and the in-plane
//! direction θ_h the point has at its simulated onset; beside it the paper's form (a deck-normal specific force of
//! 1 g and the loads of a level deck).

use crate::comparison::inclination;
use crate::limits::{AeroWind, MMS_MAX};
use crate::scenario::Scenario;
use helistab_analytic::envelope::{critical_mms, DeckModel, LimitMode, Loads, Setting};
use helistab_models::forces::relative_wind::RelativeWind;
use helistab_models::HelicopterModel;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EnvelopeRecord {
    /// The instant the envelope is read at: the simulated onset (or the end of the run if there is none), s.
    pub t: f64,
    /// Relative wind direction (from the nose, > 0 from starboard) and speed of the helicopter on a level deck.
    pub rwd_deg: f64,
    pub wind_m_s: f64,
    /// The in-plane specific force's direction in the body frame, from +y towards +x (limits' θ_h), degrees.
    pub theta_h_deg: f64,
    /// The envelope's governing mode and its critical tilt atan(MMS), degrees; null: no limit in that orientation.
    pub mode: Option<String>,
    pub critical_tilt_deg: Option<f64>,
    /// The paper's form of the envelope (`[grid] deck = "accelerating"`: a_z held at 1 g, the loads of a level
    /// deck): its critical tilt, degrees. Its difference from `critical_tilt_deg` is what that form over-states.
    pub paper_tilt_deg: Option<f64>,
    /// The deck's inclination at the simulated onset, degrees.
    pub sim_onset_tilt_deg: Option<f64>,
    /// sim − envelope, degrees.
    pub dtilt_deg: Option<f64>,
}

/// The envelope at `scenario`'s state at `t_sim_onset` (None: at the run's end, for the critical tilt alone).
pub fn at(
    scenario: &Scenario,
    model: &HelicopterModel,
    t_sim_onset: Option<f64>,
) -> EnvelopeRecord {
    let t = t_sim_onset.unwrap_or(scenario.duration_s);
    let env = &scenario.environment;
    // The wind as the helicopter at rest on the level deck, placed with its heading, would feel it.
    let iso_deck_body = scenario.placement.iso_deck_body();
    let v_air_world = env
        .wind
        .as_ref()
        .map_or_else(Vector3::zeros, |w| w.v_air_world(t));
    let wind = RelativeWind::new(&v_air_world, &Vector3::zeros(), &iso_deck_body.rotation);
    let aero = AeroWind {
        model,
        air_density: env.air_density,
        rotors: env.rotors.at(t, 0.0),
    };
    // θ_h of the deck's tilt: the specific force of a helicopter at rest, g, in the body frame.
    let deck = scenario.deck_motion.state(t);
    let f_body =
        (deck.iso_world_deck.rotation * iso_deck_body.rotation).inverse() * scenario.g_world;
    let theta_h = f_body.x.atan2(f_body.y);
    let governing_on = |deck: DeckModel| {
        let setting = Setting {
            geometry: model.geometry(),
            mass: model.mass,
            a_z: scenario.g_world.norm(),
            deck,
            ros_margin: 0.0,
            mu: scenario.mu,
            mms_max: MMS_MAX,
            evaluations: None,
        };
        let loads = Loads::of_wind(&setting, &aero, wind.beta, wind.speed);
        LimitMode::ALL
            .into_iter()
            .filter_map(|m| {
                Some((
                    m,
                    critical_mms(&setting, m, &loads, theta_h, f64::INFINITY)?,
                ))
            })
            .min_by(|a, b| a.1.total_cmp(&b.1))
    };
    let governing = governing_on(DeckModel::Tilted);
    let critical_tilt_deg = governing.map(|(_, mms)| mms.atan().to_degrees());
    let paper_tilt_deg =
        governing_on(DeckModel::Accelerating).map(|(_, mms)| mms.atan().to_degrees());
    let sim_onset_tilt_deg =
        t_sim_onset.map(|t| inclination(&scenario.deck_motion.state(t).attitude()).to_degrees());
    EnvelopeRecord {
        t,
        rwd_deg: wind.beta.to_degrees(),
        wind_m_s: wind.speed,
        theta_h_deg: theta_h.to_degrees(),
        mode: governing.map(|(m, _)| m.name().to_string()),
        critical_tilt_deg,
        paper_tilt_deg,
        sim_onset_tilt_deg,
        dtilt_deg: sim_onset_tilt_deg
            .zip(critical_tilt_deg)
            .map(|(s, e)| s - e),
    }
}
