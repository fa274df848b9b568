//! How each instrument says it writes its record: the `[mru]` and `[anemometer]` tables that `trial` and `hms`
//! share. What each convention means for a channel is in `docs/trial-conventions.md`.

use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::PathBuf;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
/// The motion reference unit: where it is, its clock, its axes, what its linear channel measures, how it sits.
pub struct MruFile {
    pub file: PathBuf,
    /// Added to the record's times to put them on the reference clock, s.
    #[serde(default)]
    pub time_offset_s: f64,
    /// From the instrument to the point analysed (a trial's CoG, the HMS's helideck centre), m: in deck axes
    /// (`lever_arm_deck_m`), or in `lever_arm_axes` (`lever_arm_m`, by default in the channels' `axes`).
    #[serde(default, deserialize_with = "crate::io::exact_option")]
    pub lever_arm_deck_m: Option<[f64; 3]>,
    #[serde(default, deserialize_with = "crate::io::exact_option")]
    pub lever_arm_m: Option<[f64; 3]>,
    #[serde(default)]
    pub lever_arm_axes: Option<MruAxes>,
    #[serde(default)]
    pub axes: MruAxes,
    #[serde(default)]
    pub linear: MruLinear,
    /// The unit's roll, pitch and yaw relative to the deck, degrees (marine senses: starboard down, bow up, bow to
    /// starboard), composed in `rotation_order`; default level and square.
    #[serde(default, deserialize_with = "crate::io::exact_option")]
    pub misalignment_deg: Option<[f64; 3]>,
    /// The order in which roll, pitch and yaw compose, for the misalignment and the attitude channels alike.
    #[serde(default)]
    pub rotation_order: RotationOrder,
    /// The file's header for each channel that is not written under helistab's own name.
    #[serde(default)]
    pub columns: Option<BTreeMap<String, String>>,
    /// The sense of the `heave_m` and `heave_rate_m_s` channels (default up).
    #[serde(default)]
    pub heave_positive: HeaveSense,
}

/// A lever arm as declared: in deck axes, or in named axes (x forward, z down from an installation report, say).
/// Its axes are the deck's directions, not turned by an MRU's misalignment. Its three keys stand in each instrument's
/// table (serde's `flatten` would lose `deny_unknown_fields` and the keys' line numbers), and are gathered here.
#[derive(Debug, Default, Clone, Copy)]
pub struct LeverArmFile {
    pub lever_arm_deck_m: Option<[f64; 3]>,
    pub lever_arm_m: Option<[f64; 3]>,
    pub lever_arm_axes: Option<MruAxes>,
}

impl MruFile {
    pub fn lever_arm(&self) -> LeverArmFile {
        LeverArmFile {
            lever_arm_deck_m: self.lever_arm_deck_m,
            lever_arm_m: self.lever_arm_m,
            lever_arm_axes: self.lever_arm_axes,
        }
    }
}

impl AnemometerFile {
    pub fn lever_arm(&self) -> LeverArmFile {
        LeverArmFile {
            lever_arm_deck_m: self.lever_arm_deck_m,
            lever_arm_m: self.lever_arm_m,
            lever_arm_axes: self.lever_arm_axes,
        }
    }
}

impl LeverArmFile {
    /// The lever arm in deck axes; `default_axes` are those of `lever_arm_m` when `lever_arm_axes` is not
    /// declared (None: it must be). `table` is the instrument's key, `mru` or `anemometer`.
    pub(crate) fn deck(
        &self,
        table: &str,
        default_axes: Option<MruAxes>,
        check: &crate::io::Check,
    ) -> Result<nalgebra::Vector3<f64>, crate::error::HarnessError> {
        let key = |k: &str| format!("{table}.{k}");
        match (self.lever_arm_deck_m, self.lever_arm_m) {
            (Some(_), Some(_)) => Err(check.bad(
                &key("lever_arm_m"),
                "declare the lever arm once: lever_arm_deck_m (deck axes) or lever_arm_m (in lever_arm_axes)"
                    .into(),
            )),
            (None, None) => Err(check.bad(
                &key("lever_arm_m"),
                "is required (or lever_arm_deck_m): the arm from the instrument to the point analysed, m".into(),
            )),
            (Some(p), None) => {
                if self.lever_arm_axes.is_some() {
                    return Err(check.bad(
                        &key("lever_arm_axes"),
                        "applies to lever_arm_m; lever_arm_deck_m is in deck axes already".into(),
                    ));
                }
                check.deck_point(&key("lever_arm_deck_m"), p)
            }
            (None, Some(p)) => {
                let Some(axes) = self.lever_arm_axes.or(default_axes) else {
                    return Err(check.bad(
                        &key("lever_arm_axes"),
                        "is required beside lever_arm_m: \"x_aft_y_stbd_z_up\" or \"x_fwd_y_stbd_z_down\"".into(),
                    ));
                };
                Ok(axes.to_deck(check.deck_point(&key("lever_arm_m"), p)?))
            }
        }
    }
}

/// The order in which an attitude's roll φ, pitch θ and yaw ψ compose (intrinsic rotations).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
pub enum RotationOrder {
    /// Yaw about z, then pitch about the new y, then roll about the newest x: R = R_z(ψ)·R_y(θ)·R_x(φ), the
    /// Tait–Bryan order of most marine MRUs and of aerospace.
    #[default]
    #[serde(rename = "yaw_pitch_roll")]
    YawPitchRoll,
    /// Roll first, then pitch, then yaw: R = R_x(φ)·R_y(θ)·R_z(ψ).
    #[serde(rename = "roll_pitch_yaw")]
    RollPitchYaw,
}

impl RotationOrder {
    /// The rotation of the attitude `a` composed in this order.
    pub fn rotation(self, a: helistab_models::DeckAttitude) -> nalgebra::UnitQuaternion<f64> {
        use helistab_models::DeckAttitude as A;
        let only = |roll, pitch, yaw| A { roll, pitch, yaw }.to_rotation();
        match self {
            RotationOrder::YawPitchRoll => a.to_rotation(),
            RotationOrder::RollPitchYaw => {
                only(a.roll, 0.0, 0.0) * only(0.0, a.pitch, 0.0) * only(0.0, 0.0, a.yaw)
            }
        }
    }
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

impl MruAxes {
    /// A vector written in these axes, in the deck's (x aft, y starboard, z up). Marine axes to the deck's is a
    /// half turn about y, which maps vectors and angular velocities alike.
    pub fn to_deck(self, v: nalgebra::Vector3<f64>) -> nalgebra::Vector3<f64> {
        match self {
            MruAxes::XAftYStbdZUp => v,
            MruAxes::XFwdYStbdZDown => nalgebra::Vector3::new(-v.x, v.y, -v.z),
        }
    }
}

/// What the MRU's linear channels `f_x/y/z_m_s2` hold.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
pub enum MruLinear {
    /// g − a: the specific force, 9.81 m/s² downwards at rest.
    #[default]
    #[serde(rename = "specific_force", alias = "apparent_gravity")]
    ApparentGravity,
    /// a − g: what an accelerometer reads, 9.81 m/s² upwards at rest (the specific force's opposite).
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
    /// From the instrument to the point analysed (a trial's CoG, the HMS's helideck centre), m: in deck axes
    /// (`lever_arm_deck_m`) or in the declared `lever_arm_axes` (`lever_arm_m`).
    #[serde(default, deserialize_with = "crate::io::exact_option")]
    pub lever_arm_deck_m: Option<[f64; 3]>,
    #[serde(default, deserialize_with = "crate::io::exact_option")]
    pub lever_arm_m: Option<[f64; 3]>,
    #[serde(default)]
    pub lever_arm_axes: Option<MruAxes>,
    /// Told from the values when not declared (see `DirectionFormat::detect`).
    #[serde(default)]
    pub direction_format: Option<DirectionFormatFile>,
    /// The unit of `speed_m_s` and `w_m_s` in the file (default m/s).
    #[serde(default)]
    pub speed_unit: SpeedUnit,
    #[serde(default)]
    pub reference: WindReference,
    /// Its height above the sea, m, from which the horizontal wind is carried to the height analysed by the Frøya
    /// mean profile: required unless `profile = "uniform"`.
    pub height_m: Option<f64>,
    /// How the mean wind changes with height between the anemometer and the point analysed.
    #[serde(default)]
    pub profile: WindProfile,
    /// The file's header for each channel that is not written under helistab's own name.
    #[serde(default)]
    pub columns: Option<BTreeMap<String, String>>,
}

/// The mean wind's change with height between the anemometer and the point analysed.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
pub enum WindProfile {
    /// The Frøya mean profile (DNV-RP-C205 §2.3.2), which needs the anemometer's height above the sea.
    #[default]
    #[serde(rename = "froya")]
    Froya,
    /// The same wind at both heights: a synthetic record, or an anemometer at the height analysed.
    #[serde(rename = "uniform")]
    Uniform,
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
