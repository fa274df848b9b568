//! What the anemometer's reference and height need from the trial file and the MRU: the bow's true heading at the
//! anemometer's samples (the MRU's heading channel, or `[ship] heading_deg`), the ship's velocity over ground
//! (`[ship] speed_m_s`, `course_deg`), and the anemometer's and the CoG's heights above the sea.

use super::motion::WindFrame;
use super::resample::linear_at;
use super::trial_file::{TrialFile, WindProfile, WindReference};
use crate::error::HarnessError;
use crate::instruments::{Anemometer, Mru};

/// The checked inputs of the wind's frame: the true-wind conversion and the height transfer.
pub struct CheckedWindFrame {
    true_wind: bool,
    heading_deg: Option<Vec<f64>>,
    ship_velocity_ne: [f64; 2],
    heights_m: Option<(f64, f64)>,
}

impl CheckedWindFrame {
    pub fn frame(&self) -> WindFrame<'_> {
        WindFrame {
            true_wind: self.true_wind,
            heading_deg: self.heading_deg.as_deref(),
            ship_velocity_ne: self.ship_velocity_ne,
            heights_m: self.heights_m,
        }
    }
}

/// What the anemometer's reference and height need: the bow's heading at the anemometer's samples (from the
/// MRU's heading channel, or declared), the ship's velocity over ground, the two heights.
pub(crate) fn wind_frame(
    raw: &TrialFile,
    mru: &Mru,
    wind: &Anemometer,
    r_anemometer_cog_deck: &nalgebra::Vector3<f64>,
    check: &crate::io::Check,
) -> Result<CheckedWindFrame, HarnessError> {
    let ship = raw.ship.checked(check, mru.heading_deg.is_some())?;
    let true_wind = raw.anemometer.reference == WindReference::True;
    let (speed, course) = (ship.speed_m_s, ship.course_deg);
    if true_wind && speed.is_none() {
        return Err(check.bad(
            "anemometer.reference",
            "a true-wind anemometer needs the ship's velocity over ground to give the wind relative to the ship: \
             declare [ship] speed_m_s and course_deg (0 and any course for a ship without way on)"
                .into(),
        ));
    }
    let declared_heading = ship.heading_deg;
    let z_arm = r_anemometer_cog_deck.z;
    let heights_m = match (raw.anemometer.profile, raw.anemometer.height_m) {
        (WindProfile::Uniform, None) => None,
        (WindProfile::Uniform, Some(_)) => {
            return Err(check.bad(
                "anemometer.height_m",
                "is not used with profile = \"uniform\" (the same wind at the anemometer and the CoG): \
                 leave one out"
                    .into(),
            ))
        }
        (WindProfile::Froya, None) => {
            return Err(check.bad(
                "anemometer.height_m",
                format!(
                    "is required: the wind is carried from the anemometer's height above the sea to the CoG's \
                     ({z_arm:+} m by the lever arm) by the Frøya profile; declare it, or profile = \"uniform\" \
                     for the same wind at both"
                ),
            ))
        }
        (WindProfile::Froya, Some(z)) => {
            let z = check.in_range("anemometer.height_m", z, 0.5, 500.0)?;
            let z_cog = z + z_arm;
            if !(z_cog >= 0.5) {
                return Err(check.bad(
                    "anemometer.height_m",
                    format!(
                        "with the lever arm's {z_arm} m it puts the CoG at {z_cog} m above the sea (at least 0.5 m)"
                    ),
                ));
            }
            Some((z, z_cog))
        }
    };
    // A relative wind is carried to the CoG's height over ground: then the ship's way turns with its heading.
    let moving = speed.is_some_and(|v| v > 0.0) && heights_m.is_some();
    let heading_deg = match (&mru.heading_deg, declared_heading) {
        (Some(h), _) => Some(linear_at(&mru.t, h, &wind.t)),
        (None, Some(h)) => Some(vec![h; wind.t.len()]),
        (None, None) if true_wind || moving => {
            return Err(check.bad(
                "ship.heading_deg",
                "the ship's heading is needed (a true-wind anemometer, or a ship under way whose relative wind is carried to another height) and the MRU record has \
                 no heading_deg channel: declare [ship] heading_deg"
                    .into(),
            ))
        }
        (None, None) => None,
    };
    let ship_velocity_ne = match (speed, course) {
        (Some(v), Some(c)) => [v * c.to_radians().cos(), v * c.to_radians().sin()],
        _ => [0.0, 0.0],
    };
    Ok(CheckedWindFrame {
        true_wind,
        heading_deg,
        ship_velocity_ne,
        heights_m,
    })
}
