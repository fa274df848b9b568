//! Scenario files (TOML): what is simulated and what counts as agreement.
//!
//! Every key, its unit and its default is documented in the README ("Scenario files"). Unknown keys are errors;
//! every error names the file, the line and the dotted key (`helistab_models::toml_lines`).
//! Angles are degrees in the file (`_deg`) and radians everywhere after [`load`].

mod check;
mod deck_motion_file;
mod kind_tables;
mod rotors_file;
mod wind_file;

pub use deck_motion_file::{DeckMotionFile, DriftFile, HarmonicFile, TiltAxisFile};
pub use rotors_file::{LiftFluctuationFile, RotorStateFile, Rotors, RotorsFile};
pub use wind_file::WindFile;

use crate::error::HarnessError;
pub(crate) use check::Check;
use helistab_analytic::Fidelity;
use helistab_models::DeckMotion;
use helistab_models::Placement;
use helistab_sim::SolverSettings;
use nalgebra::Vector3;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// The file as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Helicopter URDF, relative to the scenario file.
    pub helicopter: PathBuf,
    /// Deck friction coefficient μ (–).
    pub mu: f64,
    /// Simulated time, s.
    pub duration_s: f64,
    /// Gravitational acceleration, m/s² (default 9.80665).
    #[serde(default = "default_gravity")]
    pub gravity_m_s2: f64,
    /// The type's aerodynamic parameters file, relative to the scenario file (needed for wind or turning rotors).
    pub helicopter_params: Option<PathBuf>,
    /// Air density ρ, kg/m³ (default 1.225).
    #[serde(default = "default_rho")]
    pub air_density_kg_m3: f64,
    #[serde(default)]
    pub rotors: RotorsFile,
    pub wind: Option<WindFile>,
    #[serde(default)]
    pub placement: PlacementFile,
    pub deck_motion: DeckMotionFile,
    #[serde(default)]
    pub solver: SolverFile,
    #[serde(default)]
    pub agreement: AgreementFile,
    #[serde(default)]
    pub onset: OnsetFile,
    #[serde(default)]
    pub undercarriage: UndercarriageFile,
}

/// `[undercarriage]`: whether to simulate the type's oleo struts.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UndercarriageFile {
    /// Simulate the oleos when the type has oleo parameters (default true); false: rigid wheels.
    #[serde(default = "yes")]
    pub oleos: bool,
}

fn yes() -> bool {
    true
}

impl Default for UndercarriageFile {
    fn default() -> Self {
        UndercarriageFile { oleos: true }
    }
}

/// Onset-detector thresholds (see `helistab_sim::onset`).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OnsetFile {
    /// A wheel unloads when its normal force falls to this fraction of m·g. Default 0.01.
    #[serde(default = "default_unload_fraction")]
    pub unload_fraction: f64,
    /// Steps in the unload test's moving average (1: none). Default 1.
    #[serde(default = "default_average")]
    pub unload_average_steps: usize,
    /// Lift-off gap, mm. Default 1.
    #[serde(default = "default_mm")]
    pub liftoff_mm: f64,
    /// Slip displacement along the deck, mm. Default 1.
    #[serde(default = "default_mm")]
    pub slip_mm: f64,
}

fn default_unload_fraction() -> f64 {
    0.01
}
fn default_average() -> usize {
    1
}
fn default_mm() -> f64 {
    1.0
}

impl Default for OnsetFile {
    fn default() -> Self {
        OnsetFile {
            unload_fraction: default_unload_fraction(),
            unload_average_steps: default_average(),
            liftoff_mm: default_mm(),
            slip_mm: default_mm(),
        }
    }
}

fn default_gravity() -> f64 {
    helistab_analytic::STANDARD_GRAVITY
}
fn default_rho() -> f64 {
    1.225
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlacementFile {
    /// Position of N on the deck (deck frame x aft, y starboard), m. Default [0, 0]: N at the deck reference point.
    #[serde(default)]
    pub n_deck_m: [f64; 2],
    /// Nose relative to the vessel's bow, > 0 to starboard, degrees. Default 0.
    #[serde(default)]
    pub heading_deg: f64,
    /// The fuselage's roll relative to the deck from uneven oleo deflection, > 0 starboard side down, degrees.
    /// Default 0.
    #[serde(default)]
    pub fuselage_roll_deg: f64,
}

/// Solver settings; see `helistab_sim::SolverSettings` for what each trades. A missing key takes the validated
/// default of `SolverSettings::default()` (240 Hz, 4 iterations, …), so the defaults live in one place.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SolverFile {
    /// Steps per second (dt = 1/step_hz).
    pub step_hz: f64,
    /// Solver iterations (= substeps).
    pub iterations: usize,
    pub contact_recycling: bool,
    pub friction_in_bias_pass: bool,
    pub coulomb_friction: bool,
    pub can_sleep: bool,
    pub frictionless_settle_steps: u32,
    pub oleo_multibody: bool,
    pub deck_frame: bool,
}

impl Default for SolverFile {
    fn default() -> Self {
        let d = SolverSettings::default();
        SolverFile {
            step_hz: 1.0 / d.dt,
            iterations: d.num_solver_iterations,
            contact_recycling: d.contact_recycling,
            friction_in_bias_pass: d.friction_in_bias_pass,
            coulomb_friction: d.coulomb_friction,
            can_sleep: d.can_sleep,
            frictionless_settle_steps: d.frictionless_settle_steps,
            oleo_multibody: d.oleo_multibody,
            deck_frame: d.deck_frame,
        }
    }
}

/// What counts as agreement between the simulation and the analytic models: the rigid-body model always (the keys
/// of `[agreement]`), the paper's point-mass model too when `[agreement.point_mass]` gives its tolerances.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AgreementFile {
    /// Max |deck angle at sim unload − deck angle at the analytic zero crossing|, degrees. Default 0.02.
    #[serde(default = "default_onset_angle_deg")]
    pub onset_angle_deg: f64,
    /// Max |sim onset time − analytic crossing time|, s. Default: not checked (∞).
    #[serde(default = "default_onset_time_s")]
    pub onset_time_s: f64,
    /// Max |ROS_sim − ROS_analytic(rigid body)| before the first onset, after `settle_s`. Default 1e-3.
    #[serde(default = "default_ros_max_abs")]
    pub ros_max_abs: f64,
    /// Settling window after the start and after every jump of the deck velocity, in which ROS is not compared, s.
    /// Default 0.5.
    #[serde(default = "default_settle_s")]
    pub settle_s: f64,
    /// Modes whose disagreement is this scenario's expected finding (a limitation of the quasi-static model or
    /// of the paper's modes it demonstrates): such a mode passes only if it does disagree, so the finding stays
    /// asserted. Default none.
    #[serde(default)]
    pub expect_disagreement: Vec<String>,
    /// `[agreement.point_mass]`: compare the simulation with the point-mass model as well, with these tolerances
    /// (the settling windows are the ones above). Default: not compared.
    pub point_mass: Option<Tolerances>,
}

/// The tolerances of the comparison with one analytic model; each key as in `[agreement]`, with its default.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tolerances {
    #[serde(default = "default_onset_angle_deg")]
    pub onset_angle_deg: f64,
    #[serde(default = "default_onset_time_s")]
    pub onset_time_s: f64,
    #[serde(default = "default_ros_max_abs")]
    pub ros_max_abs: f64,
    #[serde(default)]
    pub expect_disagreement: Vec<String>,
}

impl AgreementFile {
    /// The compared models, the rigid body first, each with its tolerances.
    pub fn compared(&self) -> Vec<(Fidelity, Tolerances)> {
        let rigid_body = Tolerances {
            onset_angle_deg: self.onset_angle_deg,
            onset_time_s: self.onset_time_s,
            ros_max_abs: self.ros_max_abs,
            expect_disagreement: self.expect_disagreement.clone(),
        };
        std::iter::once((Fidelity::RigidBody, rigid_body))
            .chain(self.point_mass.clone().map(|t| (Fidelity::PointMass, t)))
            .collect()
    }
}

fn default_onset_angle_deg() -> f64 {
    0.02
}
fn default_onset_time_s() -> f64 {
    f64::INFINITY
}
fn default_ros_max_abs() -> f64 {
    1e-3
}
fn default_settle_s() -> f64 {
    0.5
}

impl Default for AgreementFile {
    fn default() -> Self {
        AgreementFile {
            onset_angle_deg: default_onset_angle_deg(),
            onset_time_s: default_onset_time_s(),
            ros_max_abs: default_ros_max_abs(),
            settle_s: default_settle_s(),
            expect_disagreement: Vec::new(),
            point_mass: None,
        }
    }
}

/// Checks one model's tolerances; `prefix` is their table (`agreement`, `agreement.point_mass`).
fn check_tolerances(c: &Check, prefix: &str, t: &Tolerances) -> Result<(), HarnessError> {
    let key = |k: &str| format!("{prefix}.{k}");
    c.positive(&key("onset_angle_deg"), t.onset_angle_deg)?;
    c.positive(&key("ros_max_abs"), t.ros_max_abs)?;
    if !(t.onset_time_s > 0.0) {
        return Err(c.bad(
            &key("onset_time_s"),
            format!("must be > 0 (got {})", t.onset_time_s),
        ));
    }
    for m in &t.expect_disagreement {
        if !crate::modes::Mode::ALL.iter().any(|x| x.name() == m) {
            return Err(c.bad(
                &key("expect_disagreement"),
                format!(
                    "unknown mode {m:?} (one of: {})",
                    crate::modes::Mode::ALL.map(|x| x.name()).join(", ")
                ),
            ));
        }
    }
    Ok(())
}

/// A validated scenario, SI units.
#[derive(Debug)]
pub struct Scenario {
    /// File stem, e.g. `tilt_ramp_tip`.
    pub name: String,
    pub file: PathBuf,
    /// The file's text, for the recording.
    pub text: String,
    pub helicopter_urdf: PathBuf,
    pub mu: f64,
    pub duration_s: f64,
    pub g_world: Vector3<f64>,
    pub placement: Placement,
    /// Fuselage roll relative to the deck, rad (> 0 starboard down).
    pub fuselage_roll: f64,
    pub deck_motion: Box<dyn DeckMotion>,
    pub solver: SolverSettings,
    pub agreement: AgreementFile,
    pub onset: OnsetFile,
    /// Simulate the type's oleos (when it has them).
    pub oleos: bool,
    pub helicopter_params: Option<PathBuf>,
    pub air_density: f64,
    pub rotors: Rotors,
    pub wind: Option<Box<dyn helistab_models::wind::WindSource>>,
}

/// Reads, parses and validates a scenario file.
pub fn load(file: &Path) -> Result<Scenario, HarnessError> {
    let text = std::fs::read_to_string(file).map_err(|source| HarnessError::Read {
        file: file.to_path_buf(),
        source,
    })?;
    let raw: ScenarioFile = toml::from_str(&text).map_err(|e| HarnessError::Scenario {
        file: file.to_path_buf(),
        message: helistab_models::toml_lines::describe(
            &text,
            &kind_tables::located(&text, &e).unwrap_or(e),
        ),
    })?;
    let c = Check { file, text: &text };
    let bad = |key: &str, message: String| c.bad(key, message);
    let positive = |key: &str, v: f64| c.positive(key, v);
    let finite = |key: &str, v: f64| c.finite(key, v);
    let mu = positive("mu", raw.mu)?;
    let duration_s = positive("duration_s", raw.duration_s)?;
    let g = positive("gravity_m_s2", raw.gravity_m_s2)?;
    let [nx, ny] = raw.placement.n_deck_m;
    let p_n_deck = Vector3::new(
        finite("placement.n_deck_m", nx)?,
        finite("placement.n_deck_m", ny)?,
        0.0,
    );
    let heading = finite("placement.heading_deg", raw.placement.heading_deg)?.to_radians();
    let placement = Placement { p_n_deck, heading };
    let fuselage_roll = c
        .in_range(
            "placement.fuselage_roll_deg",
            raw.placement.fuselage_roll_deg,
            -10.0,
            10.0,
        )?
        .to_radians();
    let (deck_motion, deck_span) = raw.deck_motion.build(&c, p_n_deck)?;
    if let Some(span) = deck_span {
        if duration_s > span {
            return Err(bad(
                "duration_s",
                format!("exceeds the deck-motion record, which covers {span} s (got {duration_s})"),
            ));
        }
    }
    let step_hz = positive("solver.step_hz", raw.solver.step_hz)?;
    if raw.solver.iterations == 0 {
        return Err(bad("solver.iterations", "must be ≥ 1 (got 0)".into()));
    }
    let solver = SolverSettings {
        dt: 1.0 / step_hz,
        num_solver_iterations: raw.solver.iterations,
        contact_recycling: raw.solver.contact_recycling,
        friction_in_bias_pass: raw.solver.friction_in_bias_pass,
        coulomb_friction: raw.solver.coulomb_friction,
        can_sleep: raw.solver.can_sleep,
        frictionless_settle_steps: raw.solver.frictionless_settle_steps,
        oleo_multibody: raw.solver.oleo_multibody,
        deck_frame: raw.solver.deck_frame,
    };
    let agreement = raw.agreement;
    for (fidelity, t) in agreement.compared() {
        let prefix = match fidelity {
            Fidelity::RigidBody => "agreement".to_string(),
            f => format!("agreement.{}", f.name()),
        };
        check_tolerances(&c, &prefix, &t)?;
    }
    finite("agreement.settle_s", agreement.settle_s)?;

    let onset = raw.onset;
    c.in_range("onset.unload_fraction", onset.unload_fraction, 0.0, 0.5)?;
    if !(1..=1000).contains(&onset.unload_average_steps) {
        return Err(bad(
            "onset.unload_average_steps",
            format!("must be in [1, 1000] (got {})", onset.unload_average_steps),
        ));
    }
    positive("onset.liftoff_mm", onset.liftoff_mm)?;
    positive("onset.slip_mm", onset.slip_mm)?;
    let air_density = positive("air_density_kg_m3", raw.air_density_kg_m3)?;
    let rotors = raw.rotors.build(&c)?;
    let wind = match raw.wind {
        None => None,
        Some(w) => {
            let (source, span) = w.build(&c)?;
            if let Some(span) = span {
                if duration_s > span {
                    return Err(bad(
                        "duration_s",
                        format!(
                            "exceeds the wind record, which covers {span} s (got {duration_s})"
                        ),
                    ));
                }
            }
            Some(source)
        }
    };
    if (wind.is_some() || rotors.mpog) && raw.helicopter_params.is_none() {
        return Err(bad(
            "helicopter_params",
            "is needed for `wind` or turning rotors (the force models' parameters)".into(),
        ));
    }
    let name = file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "scenario".into());
    Ok(Scenario {
        name,
        file: file.to_path_buf(),
        text: text.clone(),
        helicopter_urdf: c.relative(&raw.helicopter),
        mu,
        duration_s,
        g_world: Vector3::new(0.0, 0.0, -g),
        placement,
        fuselage_roll,
        deck_motion,
        solver,
        agreement,
        onset,
        oleos: raw.undercarriage.oleos,
        helicopter_params: raw.helicopter_params.map(|p| c.relative(&p)),
        air_density,
        rotors,
        wind,
    })
}
