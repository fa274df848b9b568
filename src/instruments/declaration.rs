//! How each instrument says it writes its record: the `[mru]` and `[anemometer]` tables that `trial` and `hms`
//! share. What each convention means for a channel is in `docs/trial-conventions.md`.

use serde::Deserialize;
use std::path::PathBuf;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
/// The motion reference unit: where it is, its clock, its axes, what its linear channel measures, how it sits.
pub struct MruFile {
    pub file: PathBuf,
    /// Added to the record's times to put them on the reference clock, s.
    #[serde(default)]
    pub time_offset_s: f64,
    /// From the instrument to the point analysed (a trial's CoG, the HMS's helideck centre), deck frame, m.
    #[serde(deserialize_with = "crate::io::exact")]
    pub lever_arm_deck_m: [f64; 3],
    #[serde(default)]
    pub axes: MruAxes,
    #[serde(default)]
    pub linear: MruLinear,
    /// The unit's roll, pitch and yaw relative to the deck, degrees (marine senses: starboard down, bow up, bow to
    /// starboard); default level and square.
    #[serde(default, deserialize_with = "crate::io::exact_option")]
    pub misalignment_deg: Option<[f64; 3]>,
    /// The sense of the `heave_m` and `heave_rate_m_s` channels (default up).
    #[serde(default)]
    pub heave_positive: HeaveSense,
}

/// Which way the MRU's heave channels count positive.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
pub enum HeaveSense {
    #[default]
    #[serde(rename = "up")]
    Up,
    #[serde(rename = "down")]
    Down,
}

/// The axes the MRU writes its vectors in.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
pub enum MruAxes {
    /// helistab's deck axes: x aft, y starboard, z up.
    #[default]
    #[serde(rename = "x_aft_y_stbd_z_up")]
    XAftYStbdZUp,
    /// The common marine convention: x forward, y starboard, z down.
    #[serde(rename = "x_fwd_y_stbd_z_down")]
    XFwdYStbdZDown,
}

/// What the MRU's linear channels `f_x/y/z_m_s2` hold.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
pub enum MruLinear {
    /// g − a: the apparent gravity, 9.81 m/s² downwards at rest.
    #[default]
    #[serde(rename = "apparent_gravity")]
    ApparentGravity,
    /// a − g: what an accelerometer reads (the navigation literature's specific force), 9.81 m/s² upwards at rest.
    #[serde(rename = "accelerometer")]
    Accelerometer,
    /// a: the acceleration with gravity taken out, 0 at rest; gravity then comes from the attitude channels.
    #[serde(rename = "kinematic_acceleration")]
    KinematicAcceleration,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
/// The anemometer: where it is, its clock, how it writes speed and direction, and what the wind is relative to.
pub struct AnemometerFile {
    pub file: PathBuf,
    /// Added to the record's times to put them on the reference clock, s.
    #[serde(default)]
    pub time_offset_s: f64,
    /// From the instrument to the point analysed (a trial's CoG, the HMS's helideck centre), deck frame, m.
    #[serde(deserialize_with = "crate::io::exact")]
    pub lever_arm_deck_m: [f64; 3],
    /// Told from the values when not declared (see `DirectionFormat::detect`).
    #[serde(default)]
    pub direction_format: Option<DirectionFormatFile>,
    /// The unit of `speed_m_s` and `w_m_s` in the file (default m/s).
    #[serde(default)]
    pub speed_unit: SpeedUnit,
    #[serde(default)]
    pub reference: WindReference,
    /// Its height above the sea, m: when given, the horizontal wind is carried to the CoG's height by the Frøya
    /// mean profile.
    pub height_m: Option<f64>,
}

#[derive(Debug, Clone, Copy, Default, Deserialize)]
pub enum SpeedUnit {
    #[default]
    #[serde(rename = "m_s")]
    MetresPerSecond,
    #[serde(rename = "knots")]
    Knots,
}

impl SpeedUnit {
    /// Metres per second in one of the unit.
    pub fn m_s(self) -> f64 {
        match self {
            SpeedUnit::MetresPerSecond => 1.0,
            SpeedUnit::Knots => 1852.0 / 3600.0,
        }
    }
}

/// What the anemometer's speed and direction are relative to.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
pub enum WindReference {
    /// Relative to the ship, the direction from the bow (> 0 from starboard): what a ship's sensor reads.
    #[default]
    #[serde(rename = "relative")]
    Relative,
    /// The true wind over ground, the direction it comes from clockwise from north.
    #[serde(rename = "true")]
    True,
}

#[derive(Debug, Clone, Copy, Deserialize)]
pub enum DirectionFormatFile {
    #[serde(rename = "signed")]
    Signed,
    #[serde(rename = "0_360")]
    ZeroTo360,
}

/// The ship's heading and motion over ground: what turns a true-wind anemometer into the wind relative to the
/// ship, and back.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShipFile {
    /// The bow's true heading, degrees clockwise from north, when the MRU writes no `heading_deg` channel.
    pub heading_deg: Option<f64>,
    /// Speed over ground, m/s, and its course, degrees clockwise from north.
    pub speed_m_s: Option<f64>,
    pub course_deg: Option<f64>,
}

/// `[ship]` checked: its values in range, the velocity given whole, no constant heading beside an MRU heading
/// channel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ship {
    pub speed_m_s: Option<f64>,
    pub course_deg: Option<f64>,
    pub heading_deg: Option<f64>,
}

impl ShipFile {
    pub(crate) fn checked(
        &self,
        check: &crate::io::Check,
        mru_has_heading: bool,
    ) -> Result<Ship, crate::error::HarnessError> {
        let speed = self
            .speed_m_s
            .map(|v| check.in_range("ship.speed_m_s", v, 0.0, 30.0))
            .transpose()?;
        let course = self
            .course_deg
            .map(|v| check.in_range("ship.course_deg", v, -360.0, 360.0))
            .transpose()?;
        if speed.is_some() != course.is_some() {
            let key = if speed.is_some() {
                "ship.course_deg"
            } else {
                "ship.speed_m_s"
            };
            return Err(check.bad(
                key,
                "the ship's velocity needs both speed_m_s and course_deg".into(),
            ));
        }
        let heading = self
            .heading_deg
            .map(|v| check.in_range("ship.heading_deg", v, -360.0, 360.0))
            .transpose()?;
        if heading.is_some() && mru_has_heading {
            return Err(check.bad(
                "ship.heading_deg",
                "the MRU record has a heading_deg channel: the heading is that, not a constant"
                    .into(),
            ));
        }
        Ok(Ship {
            speed_m_s: speed,
            course_deg: course,
            heading_deg: heading,
        })
    }
}
