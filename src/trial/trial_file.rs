//! The trial file as written (`helistab trial TRIAL.toml`): which records, and each instrument's conventions. The
//! table of every key is in [`super::command`]; what each convention means for a channel is in
//! `docs/trial-conventions.md`.

use serde::Deserialize;
use std::path::PathBuf;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrialFile {
    pub helicopter: PathBuf,
    pub helicopter_params: PathBuf,
    #[serde(default)]
    pub placement: PlacementFile,
    pub loads: LoadsFile,
    pub mru: MruFile,
    pub anemometer: AnemometerFile,
    #[serde(default)]
    pub ship: ShipFile,
    /// The record's intervals by rotor state; samples outside every interval are not analysed.
    #[serde(default)]
    pub interval: Vec<IntervalFile>,
    /// The earlier form of the intervals, refused with a pointer to `[[interval]]` (it counted every sample outside
    /// it as rotors-stationary).
    #[serde(default)]
    pub mpog: Option<toml::Value>,
    #[serde(default)]
    pub loading: LoadingFile,
    /// Air density ρ for the force models, kg/m³ (default 1.225).
    #[serde(default = "crate::scenario::defaults::air_density")]
    pub air_density_kg_m3: f64,
    /// Gravity, m/s², for the gravity the MRU's attitude gives (default 9.80665).
    #[serde(default = "crate::scenario::defaults::gravity")]
    pub gravity_m_s2: f64,
}

/// The trial's loading, when it differs from the URDF's (every trial loading does).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadingFile {
    /// Used when there is no rotors-stationary sample to fit the mass from; reported beside the fit otherwise.
    pub mass_kg: Option<f64>,
    /// The CoG, body frame (origin N, x aft, y starboard, z up), m.
    #[serde(default, deserialize_with = "crate::io::exact_option")]
    pub cg_body_m: Option<[f64; 3]>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlacementFile {
    #[serde(default)]
    pub heading_deg: f64,
}

/// The ship's motion over ground, needed only to turn a true-wind anemometer into the wind relative to the ship.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShipFile {
    /// The bow's true heading, degrees clockwise from north, when the MRU writes no `heading_deg` channel.
    pub heading_deg: Option<f64>,
    /// Speed over ground, m/s, and its course, degrees clockwise from north.
    pub speed_m_s: Option<f64>,
    pub course_deg: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
/// The wheel loads: their clock is the reference, so they take no offset.
pub struct LoadsFile {
    pub file: PathBuf,
    /// Each load cell's reading at zero load (N, P, S), in the file's unit; default 0.
    #[serde(default, deserialize_with = "crate::io::exact_option")]
    pub tare_n: Option<[f64; 3]>,
    /// Each load cell's newtons per unit of reading once tared (N, P, S); default 1.
    #[serde(default, deserialize_with = "crate::io::exact_option")]
    pub scale: Option<[f64; 3]>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
/// The motion reference unit: where it is, its clock, its axes, what its linear channel measures, how it sits.
pub struct MruFile {
    pub file: PathBuf,
    #[serde(default)]
    pub time_offset_s: f64,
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
    #[serde(default)]
    pub time_offset_s: f64,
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

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IntervalFile {
    pub start_s: f64,
    pub end_s: f64,
    pub state: IntervalState,
}

/// What the rotors do over an interval, or that it is left out (run-ups, control exercises, lift-off).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub enum IntervalState {
    #[serde(rename = "stationary")]
    Stationary,
    #[serde(rename = "mpog")]
    Mpog,
    #[serde(rename = "exclude")]
    Exclude,
}
