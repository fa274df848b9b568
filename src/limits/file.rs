//! LIMITS.toml: the helicopter, its placement and rotors, and the grid of the envelope (`docs/commands.md`,
//! "limits"). Paths are relative to the file, unknown keys are errors, angles are degrees in the file and radians
//! after [`load`]; every value error names the file, the line and the dotted key.

use crate::environment::Rotors;
use crate::error::HarnessError;
use crate::io::{read_toml, Check};
use crate::scenario::{PlacementFile, RotorStateFile, RotorsFile};
use helistab_models::HelicopterModel;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// The most values one range may expand to.
pub const MAX_RANGE_VALUES: usize = 100_000;

/// The file as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitsFile {
    /// Helicopter URDF, relative to the file.
    pub helicopter: PathBuf,
    /// The type's aerodynamic parameters; required when a wind speed is > 0 or the rotors turn.
    pub helicopter_params: Option<PathBuf>,
    /// Deck friction coefficient μ (–).
    pub mu: f64,
    #[serde(default = "default_gravity")]
    pub gravity_m_s2: f64,
    #[serde(default = "default_rho")]
    pub air_density_kg_m3: f64,
    #[serde(default)]
    pub placement: PlacementFile,
    #[serde(default)]
    pub rotors: RotorsFile,
    pub grid: GridFile,
    /// The type-specific MSI/WSI limit curves, when asked for.
    pub msi_wsi: Option<MsiWsiFile>,
}

/// `[msi_wsi]`: the type-specific MSI/WSI limit (docs/limits.md).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MsiWsiFile {
    /// Half-widths of the relative wind direction sectors about the nose the curves are for, degrees.
    #[serde(default = "default_sectors")]
    pub sectors_deg: Vec<f64>,
    /// The 10-min mean wind speeds at helideck height + 10 m the curve is given at, kt.
    #[serde(default = "default_curve_wind")]
    pub wind_kt: RangeFile,
    /// The gust the loads come from: `"froya"` (the Frøya model's gust of `gust_s` over the 10-min mean at
    /// helideck height + 10 m, the default) or a factor ≥ 1.
    #[serde(default)]
    pub gust_factor: GustFile,
    /// The gust's averaging time, s (Frøya).
    #[serde(default = "default_gust_s")]
    pub gust_s: f64,
    /// The helideck above the sea, m: the Frøya gust is taken at this + 10 m.
    #[serde(default = "default_helideck_height")]
    pub helideck_height_m: f64,
    /// The ROS the curve is taken at (a safety margin on ROS, in [0, 1)).
    #[serde(default)]
    pub ros_margin: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum GustFile {
    Model(String),
    Factor(f64),
}

impl Default for GustFile {
    fn default() -> Self {
        GustFile::Model("froya".into())
    }
}

fn default_sectors() -> Vec<f64> {
    vec![30.0]
}
fn default_curve_wind() -> RangeFile {
    RangeFile::Range(StepRange {
        from: 0.0,
        to: 60.0,
        step: 2.0,
    })
}
fn default_gust_s() -> f64 {
    3.0
}
fn default_helideck_height() -> f64 {
    25.0
}

fn default_gravity() -> f64 {
    helistab_analytic::STANDARD_GRAVITY
}
fn default_rho() -> f64 {
    1.225
}
fn default_a_z_g() -> f64 {
    1.0
}

/// `[grid]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GridFile {
    /// Relative wind directions, degrees from the nose, > 0 from starboard.
    pub rwd_deg: RangeFile,
    /// Wind speeds, m/s (≥ 0, increasing).
    pub wind_m_s: RangeFile,
    /// Orientations θ_h of the in-plane specific force, degrees from +y (starboard) towards +x (aft).
    pub theta_h_deg: RangeFile,
    /// Deck-normal specific force in g (default 1): at every MMS on an `accelerating` deck, at MMS 0 (the specific
    /// force's magnitude) on a `tilted` one.
    #[serde(default = "default_a_z_g")]
    pub a_z_g: f64,
    /// What a motion severity means: `tilted` (default; a deck at the effective inclination atan(MMS), the loads at
    /// that attitude) or `accelerating` (the paper's form: a_z held, the loads of a level deck).
    #[serde(default)]
    pub deck: DeckFile,
    /// The motion severities at which the wind limits are given.
    #[serde(default)]
    pub mms_levels: Vec<f64>,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
pub enum DeckFile {
    #[default]
    #[serde(rename = "tilted")]
    Tilted,
    #[serde(rename = "accelerating")]
    Accelerating,
}

/// The checked `[msi_wsi]`.
#[derive(Debug, Clone, PartialEq)]
pub struct MsiWsiSpec {
    pub sectors_deg: Vec<f64>,
    pub wind_kt: Vec<f64>,
    /// None: the Frøya gust of `gust_s` at helideck height + 10 m; else the declared factor.
    pub gust_factor: Option<f64>,
    pub gust_s: f64,
    pub helideck_height_m: f64,
    pub ros_margin: f64,
}

impl MsiWsiSpec {
    fn checked(
        m: &MsiWsiFile,
        c: &Check,
        rwd_deg: &[f64],
        has_params: bool,
    ) -> Result<Self, HarnessError> {
        if m.sectors_deg.is_empty() {
            return Err(c.bad("msi_wsi.sectors_deg", "needs at least one sector".into()));
        }
        for &w in &m.sectors_deg {
            c.in_range("msi_wsi.sectors_deg", w, 0.0, 180.0)?;
            let within = rwd_deg.iter().any(|&r| wrap180(r).abs() <= w + 1e-9);
            if !within {
                return Err(c.bad(
                    "msi_wsi.sectors_deg",
                    format!("±{w}° holds no relative wind direction of grid.rwd_deg"),
                ));
            }
        }
        let wind_kt = m.wind_kt.values(c, "msi_wsi.wind_kt")?;
        if wind_kt.iter().any(|&v| !(0.0..=150.0).contains(&v))
            || wind_kt.windows(2).any(|w| w[1] <= w[0])
        {
            return Err(c.bad(
                "msi_wsi.wind_kt",
                "speeds must be in [0, 150] kt and increase".into(),
            ));
        }
        if wind_kt.iter().any(|&v| v > 0.0) && !has_params {
            return Err(c.bad(
                "msi_wsi.wind_kt",
                "wind speeds > 0 need helicopter_params (the force models' parameters)".into(),
            ));
        }
        let gust_factor = match &m.gust_factor {
            GustFile::Model(name) if name == "froya" => None,
            GustFile::Model(name) => {
                return Err(c.bad(
                    "msi_wsi.gust_factor",
                    format!("is \"froya\" or a factor ≥ 1 (got {name:?})"),
                ))
            }
            GustFile::Factor(f) => Some(c.in_range("msi_wsi.gust_factor", *f, 1.0, 3.0)?),
        };
        Ok(MsiWsiSpec {
            sectors_deg: m.sectors_deg.clone(),
            wind_kt,
            gust_factor,
            gust_s: c.in_range("msi_wsi.gust_s", m.gust_s, 0.5, 600.0)?,
            helideck_height_m: c.in_range(
                "msi_wsi.helideck_height_m",
                m.helideck_height_m,
                0.0,
                500.0,
            )?,
            ros_margin: c.in_range("msi_wsi.ros_margin", m.ros_margin, 0.0, 0.99)?,
        })
    }
}

/// An angle in (−180°, 180°].
pub fn wrap180(d: f64) -> f64 {
    let w = (d + 180.0).rem_euclid(360.0) - 180.0;
    if w == -180.0 {
        180.0
    } else {
        w
    }
}

/// A range `{from, to, step}` (both ends included when `to − from` is a whole number of steps) or a list.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum RangeFile {
    List(Vec<f64>),
    Range(StepRange),
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StepRange {
    pub from: f64,
    pub to: f64,
    pub step: f64,
}

impl RangeFile {
    fn values(&self, c: &Check, key: &str) -> Result<Vec<f64>, HarnessError> {
        let v = match self {
            RangeFile::List(v) => {
                for &x in v {
                    c.finite(key, x)?;
                }
                v.clone()
            }
            RangeFile::Range(r) => {
                let from = c.finite(key, r.from)?;
                let to = c.finite(key, r.to)?;
                let step = c.positive(key, r.step)?;
                if to < from {
                    return Err(c.bad(key, format!("`to` = {to} is below `from` = {from}")));
                }
                let n = ((to - from) / step + 1e-9).floor() + 1.0;
                if !(n <= MAX_RANGE_VALUES as f64) {
                    return Err(c.bad(
                        key,
                        format!("expands to {n} values, at most {MAX_RANGE_VALUES}"),
                    ));
                }
                (0..n as usize).map(|k| from + k as f64 * step).collect()
            }
        };
        if v.is_empty() {
            return Err(c.bad(key, "needs at least one value".into()));
        }
        if v.len() > MAX_RANGE_VALUES {
            return Err(c.bad(
                key,
                format!("has {} values, at most {MAX_RANGE_VALUES}", v.len()),
            ));
        }
        Ok(v)
    }
}

/// A validated limits file, SI.
#[derive(Debug)]
pub struct LimitsSpec {
    pub name: String,
    pub file: PathBuf,
    pub model: HelicopterModel,
    pub mu: f64,
    pub g: f64,
    pub air_density: f64,
    pub rotors: Rotors,
    /// Nose relative to the vessel's bow, rad (reported; the aerodynamic angles are relative to the nose).
    pub heading: f64,
    /// Relative wind directions, rad, and as written (degrees).
    pub rwd: Vec<f64>,
    pub rwd_deg: Vec<f64>,
    /// Wind speeds, m/s, increasing.
    pub wind: Vec<f64>,
    /// θ_h, rad, and as written (degrees).
    pub theta_h: Vec<f64>,
    pub theta_h_deg: Vec<f64>,
    pub a_z_g: f64,
    pub deck: helistab_analytic::envelope::DeckModel,
    pub mms_levels: Vec<f64>,
    pub msi_wsi: Option<MsiWsiSpec>,
}

impl LimitsSpec {
    pub fn rotors_name(&self) -> &'static str {
        if self.rotors.mpog {
            "mpog"
        } else {
            "stationary"
        }
    }
}

/// Reads, parses and validates a limits file and loads its helicopter.
pub fn load(file: &Path) -> Result<LimitsSpec, HarnessError> {
    let (raw, text): (LimitsFile, String) = read_toml(file)?;
    let c = Check { file, text: &text };
    let mu = c.positive("mu", raw.mu)?;
    let g = c.positive("gravity_m_s2", raw.gravity_m_s2)?;
    let air_density = c.positive("air_density_kg_m3", raw.air_density_kg_m3)?;
    let (placement, fuselage_roll) = raw.placement.build(&c)?;
    let heading = placement.heading;
    if raw.rotors.control_schedule.is_some() {
        return Err(c.bad(
            "rotors.control_schedule",
            "is for runs over time; limits takes constant cyclic_lon, cyclic_lat, pedal".into(),
        ));
    }
    if raw.rotors.lift_fluctuation.is_some() {
        return Err(c.bad(
            "rotors.lift_fluctuation",
            "is for runs over time; limits uses the mean lift (Eq. 14)".into(),
        ));
    }
    if raw.rotors.spin_up_s != 0.0 {
        return Err(c.bad(
            "rotors.spin_up_s",
            format!(
                "is for runs over time; limits takes the rotors at speed (got {})",
                raw.rotors.spin_up_s
            ),
        ));
    }
    let mpog = raw.rotors.state == RotorStateFile::Mpog;
    let rotors = raw.rotors.build(&c)?;

    let grid = &raw.grid;
    let rwd_deg = grid.rwd_deg.values(&c, "grid.rwd_deg")?;
    let wind = grid.wind_m_s.values(&c, "grid.wind_m_s")?;
    if let Some(&u) = wind.iter().find(|&&u| u < 0.0) {
        return Err(c.bad("grid.wind_m_s", format!("speeds must be ≥ 0 (got {u})")));
    }
    if wind.windows(2).any(|w| w[1] <= w[0]) {
        return Err(c.bad("grid.wind_m_s", "speeds must increase".into()));
    }
    let theta_deg = grid.theta_h_deg.values(&c, "grid.theta_h_deg")?;
    let a_z_g = c.in_range("grid.a_z_g", grid.a_z_g, 1e-3, 10.0)?;
    for &m in &grid.mms_levels {
        c.in_range("grid.mms_levels", m, 0.0, 10.0)?;
    }
    let needs_params = mpog || wind.iter().any(|&u| u > 0.0);
    if needs_params && raw.helicopter_params.is_none() {
        return Err(c.bad(
            "helicopter_params",
            "is needed for wind speeds > 0 or turning rotors (the force models' parameters)".into(),
        ));
    }
    let params = raw
        .helicopter_params
        .as_ref()
        .map(|p| c.input_file("helicopter_params", p))
        .transpose()?;
    let model = HelicopterModel::load(
        &c.input_file("helicopter", &raw.helicopter)?,
        params.as_deref(),
    )?
    .with_fuselage_roll(fuselage_roll)
    .map_err(|e| c.bad("placement.fuselage_roll_deg", e.to_string()))?;
    let name = file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "limits".into());
    let msi_wsi = raw
        .msi_wsi
        .as_ref()
        .map(|m| MsiWsiSpec::checked(m, &c, &rwd_deg, raw.helicopter_params.is_some()))
        .transpose()?;
    Ok(LimitsSpec {
        name,
        file: file.to_path_buf(),
        model,
        mu,
        g,
        air_density,
        rotors,
        heading,
        rwd: rwd_deg.iter().map(|d| d.to_radians()).collect(),
        rwd_deg,
        wind,
        theta_h: theta_deg.iter().map(|d| d.to_radians()).collect(),
        theta_h_deg: theta_deg,
        a_z_g,
        deck: match grid.deck {
            DeckFile::Tilted => helistab_analytic::envelope::DeckModel::Tilted,
            DeckFile::Accelerating => helistab_analytic::envelope::DeckModel::Accelerating,
        },
        mms_levels: grid.mms_levels.clone(),
        msi_wsi,
    })
}
