//! The HMS file as written (`helistab hms HMS.toml`): the instruments' records with `trial`'s tables, the vessel's
//! heading and way, and the `[hms]` settings. Every key is in `docs/hms.md`.

use crate::instruments::declaration::{AnemometerFile, MruFile, ShipFile};
use serde::Deserialize;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HmsFile {
    /// The MRU; its lever arm runs from the unit to the helideck centre.
    pub mru: MruFile,
    /// The anemometer; its lever arm runs from it to the helideck centre, and its `height_m` is required.
    pub anemometer: AnemometerFile,
    #[serde(default)]
    pub ship: ShipFile,
    #[serde(default)]
    pub hms: HmsTable,
    /// Gravity, m/s², for an MRU whose linear channel has it taken out (default 9.80665).
    #[serde(default = "crate::scenario::defaults::gravity")]
    pub gravity_m_s2: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HmsTable {
    /// The display's update interval, s.
    #[serde(default = "one")]
    pub update_s: f64,
    #[serde(default)]
    pub limits: Option<LimitsTable>,
    #[serde(default = "msi_max")]
    pub msi_max: f64,
    #[serde(default = "wsi_limit")]
    pub wsi_limit_kt: f64,
    #[serde(default = "one")]
    pub r_factor: f64,
    /// The helideck's height above the sea, m: the WSI's wind is at this height + 10 m.
    pub helideck_height_m: Option<f64>,
    pub touchdown: Option<TouchdownTable>,
    /// A type's own MSI/WSI limit instead of the generic line.
    pub type_limit: Option<TypeLimitTable>,
    /// East of true north is positive, degrees: a magnetic touchdown heading is turned to true by adding it.
    #[serde(default)]
    pub magnetic_declination_deg: f64,
}

impl Default for HmsTable {
    fn default() -> Self {
        HmsTable {
            update_s: 1.0,
            limits: None,
            msi_max: msi_max(),
            wsi_limit_kt: wsi_limit(),
            r_factor: 1.0,
            helideck_height_m: None,
            touchdown: None,
            type_limit: None,
            magnetic_declination_deg: 0.0,
        }
    }
}

fn one() -> f64 {
    1.0
}
fn msi_max() -> f64 {
    super::msi_wsi_limit::GENERIC_MSI_MAX
}
fn wsi_limit() -> f64 {
    43.0
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitsTable {
    pub roll_deg: f64,
    pub pitch_deg: f64,
    pub inclination_deg: f64,
    pub shr_m_s: f64,
}

/// `type_limit = { file, sector_deg }`: the curve of a `limits.json` (as `helistab limits` wrote it) or of a limits
/// file (computed here), for relative winds within ±`sector_deg` of the nose.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TypeLimitTable {
    pub file: std::path::PathBuf,
    #[serde(default = "thirty")]
    pub sector_deg: f64,
}

fn thirty() -> f64 {
    30.0
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TouchdownTable {
    /// When the helicopter touched down, on the MRU's clock, s.
    pub t_s: f64,
    /// The helicopter's heading at touchdown, degrees clockwise from north.
    pub heading_deg: f64,
    /// `true` (default) or `magnetic`.
    #[serde(default)]
    pub reference: HeadingReference,
    /// When it lifted off, s; the on-deck status is off after it.
    pub lift_off_s: Option<f64>,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
pub enum HeadingReference {
    #[default]
    #[serde(rename = "true")]
    True,
    #[serde(rename = "magnetic")]
    Magnetic,
}
