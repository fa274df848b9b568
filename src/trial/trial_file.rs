//! The trial file as written (`helistab trial TRIAL.toml`): which records, and each instrument's conventions. The
//! table of every key is in [`super::command`]; what each convention means for a channel is in
//! `docs/trial-conventions.md`.

pub use crate::instruments::declaration::{
    AnemometerFile, DirectionFormatFile, MruAxes, MruFile, MruLinear, ShipFile, SpeedUnit,
    WindProfile, WindReference,
};
use serde::Deserialize;
use std::collections::BTreeMap;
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

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
/// The wheel loads: their clock is the reference, so they take no offset.
pub struct LoadsFile {
    pub file: PathBuf,
    /// Each load cell's reading at zero load (N, P, S), in the cell's reading unit; default 0.
    #[serde(default, deserialize_with = "crate::io::exact_option")]
    pub tare: Option<[f64; 3]>,
    /// The earlier name of `tare`, refused: its `_n` said newtons of what is a reading.
    #[serde(default)]
    pub tare_n: Option<toml::Value>,
    /// Each load cell's newtons per unit of reading once tared (N, P, S); default 1 (readings in newtons).
    #[serde(default, deserialize_with = "crate::io::exact_option")]
    pub scale: Option<[f64; 3]>,
    /// The file's header for each channel (`time`, `load_N`, `load_P`, `load_S`) not written under helistab's
    /// own name.
    #[serde(default)]
    pub columns: Option<BTreeMap<String, String>>,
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
