//! Scenario files (TOML): what is simulated and what counts as agreement.
//!
//! Every key, its unit and its default is documented in the README ("Scenario files"). Unknown keys are errors;
//! the toml parser's messages name the line, the column and the key, and [`load`] prefixes the file name.
//! Angles are degrees in the file (`_deg`) and radians everywhere after [`load`].

use crate::error::HarnessError;
use helistab_models::{AngleProfile, DeckMotion, Placement, SingleAxisRotation};
use helistab_sim::SolverSettings;
use nalgebra::{Unit, Vector3};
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
}

fn default_gravity() -> f64 {
    helistab_analytic::STANDARD_GRAVITY
}
fn default_rho() -> f64 {
    1.225
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RotorStateFile {
    /// Rotors stopped: no lift, torque or control forces.
    #[default]
    Stationary,
    /// Turning at minimum pitch on ground.
    Mpog,
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorsFile {
    #[serde(default)]
    pub state: RotorStateFile,
    /// Cyclic inputs (–), constant over the run.
    #[serde(default)]
    pub cyclic_lon: f64,
    #[serde(default)]
    pub cyclic_lat: f64,
}

/// A steady or ramping wind: `speed_m_s` until `start_s`, then rising at `rate_m_s2` up to `max_m_s`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindFile {
    /// Where the wind comes from, measured from the vessel's bow, > 0 to starboard, degrees.
    pub from_deg: f64,
    pub speed_m_s: f64,
    #[serde(default)]
    pub rate_m_s2: f64,
    #[serde(default)]
    pub start_s: f64,
    pub max_m_s: Option<f64>,
    /// Updraft angle θ_u, degrees.
    #[serde(default)]
    pub updraft_deg: f64,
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
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TiltAxisFile {
    /// Roll, > 0 starboard side down (rotation about the deck's longitudinal axis).
    Roll,
    /// Pitch, > 0 bow up (rotation about the deck's lateral axis).
    Pitch,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum DeckMotionFile {
    /// Still for `hold_s`, then tilting at `rate_deg_s` until `max_deg`, about an axis through `pivot_deck_m`.
    TiltRamp {
        axis: TiltAxisFile,
        hold_s: f64,
        rate_deg_s: f64,
        max_deg: f64,
        /// Point of the deck (deck frame) the axis passes through, m. Default: the nose-wheel contact N.
        pivot_deck_m: Option<[f64; 3]>,
    },
    /// A fixed helideck.
    Still,
    /// `amplitude_deg`·sin(2π t / `period_s`) about an axis through `pivot_deck_m`, moving at t = 0.
    Harmonic {
        axis: TiltAxisFile,
        amplitude_deg: f64,
        period_s: f64,
        pivot_deck_m: Option<[f64; 3]>,
    },
}

/// Solver settings; see `helistab_sim::SolverSettings` for what each trades.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolverFile {
    /// Steps per second (dt = 1/step_hz). Default 240.
    #[serde(default = "default_step_hz")]
    pub step_hz: f64,
    /// Solver iterations (= substeps). Default 4.
    #[serde(default = "default_iterations")]
    pub iterations: usize,
    #[serde(default)]
    pub contact_recycling: bool,
    #[serde(default = "yes")]
    pub friction_in_bias_pass: bool,
    #[serde(default = "yes")]
    pub coulomb_friction: bool,
    #[serde(default)]
    pub can_sleep: bool,
    #[serde(default = "one")]
    pub frictionless_settle_steps: u32,
}

fn default_step_hz() -> f64 {
    240.0
}
fn default_iterations() -> usize {
    4
}
fn yes() -> bool {
    true
}
fn one() -> u32 {
    1
}

impl Default for SolverFile {
    fn default() -> Self {
        SolverFile {
            step_hz: default_step_hz(),
            iterations: default_iterations(),
            contact_recycling: false,
            friction_in_bias_pass: true,
            coulomb_friction: true,
            can_sleep: false,
            frictionless_settle_steps: 1,
        }
    }
}

/// What counts as agreement between the simulation and the rigid-body analytic model.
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
        }
    }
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
    pub deck_motion: Box<dyn DeckMotion>,
    pub solver: SolverSettings,
    pub agreement: AgreementFile,
    pub helicopter_params: Option<PathBuf>,
    pub air_density: f64,
    pub rotors: helistab_models::aero::RotorState,
    pub wind: Option<Box<dyn helistab_models::wind::WindSource>>,
}

/// The toml error as one line: `line L, column C: key `K`: message`. The key is the dotted path of the table
/// and the key on the offending line (the parser's span points at it).
fn one_line(text: &str, e: &toml::de::Error) -> String {
    let message = e.message().trim().replace('\n', " ");
    let Some(span) = e.span() else { return message };
    let before = &text[..span.start.min(text.len())];
    let line_no = before.matches('\n').count() + 1;
    let col = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
    let line = text.lines().nth(line_no - 1).unwrap_or("").trim();
    let table = text
        .lines()
        .take(line_no)
        .map(str::trim)
        .filter(|l| l.starts_with('['))
        .last()
        .map(|l| l.trim_matches(|c| c == '[' || c == ']').trim().to_string());
    let key = if line.starts_with('[') {
        table.clone().unwrap_or_default()
    } else {
        let k = line.split('=').next().unwrap_or("").trim();
        match &table {
            Some(t) => format!("{t}.{k}"),
            None => k.to_string(),
        }
    };
    format!("line {line_no}, column {col}: key `{key}`: {message}")
}

/// Reads, parses and validates a scenario file.
pub fn load(file: &Path) -> Result<Scenario, HarnessError> {
    let text = std::fs::read_to_string(file).map_err(|source| HarnessError::Read {
        file: file.to_path_buf(),
        source,
    })?;
    let raw: ScenarioFile = toml::from_str(&text).map_err(|e| HarnessError::Scenario {
        file: file.to_path_buf(),
        message: one_line(&text, &e),
    })?;
    let bad = |key: &str, message: String| HarnessError::ScenarioValue {
        file: file.to_path_buf(),
        key: key.to_string(),
        message,
    };
    let positive = |key: &str, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(bad(key, format!("must be a finite number > 0 (got {v})")))
        }
    };
    let finite = |key: &str, v: f64| {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(bad(key, format!("must be finite (got {v})")))
        }
    };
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

    let axis_of = |a: TiltAxisFile| match a {
        // Roll > 0 starboard down: +rotation about the forward axis (−x of the x-aft deck frame).
        TiltAxisFile::Roll => Unit::new_unchecked(-Vector3::x()),
        // Pitch > 0 bow up: +rotation about the starboard axis.
        TiltAxisFile::Pitch => Unit::new_unchecked(Vector3::y()),
    };
    let pivot_of = |key: &str, p: Option<[f64; 3]>| -> Result<Vector3<f64>, HarnessError> {
        match p {
            None => Ok(p_n_deck),
            Some([x, y, z]) => Ok(Vector3::new(
                finite(key, x)?,
                finite(key, y)?,
                finite(key, z)?,
            )),
        }
    };
    let deck_motion: Box<dyn DeckMotion> = match raw.deck_motion {
        DeckMotionFile::TiltRamp {
            axis,
            hold_s,
            rate_deg_s,
            max_deg,
            pivot_deck_m,
        } => {
            let hold_s = finite("deck_motion.hold_s", hold_s)?;
            if hold_s < 0.0 {
                return Err(bad(
                    "deck_motion.hold_s",
                    format!("must be ≥ 0 (got {hold_s})"),
                ));
            }
            Box::new(SingleAxisRotation {
                axis_deck: axis_of(axis),
                pivot_deck: pivot_of("deck_motion.pivot_deck_m", pivot_deck_m)?,
                profile: AngleProfile::Ramp {
                    hold_s,
                    rate: positive("deck_motion.rate_deg_s", rate_deg_s)?.to_radians(),
                    max: positive("deck_motion.max_deg", max_deg)?.to_radians(),
                },
            })
        }
        DeckMotionFile::Still => Box::new(SingleAxisRotation {
            axis_deck: Unit::new_unchecked(Vector3::x()),
            pivot_deck: p_n_deck,
            profile: AngleProfile::Still,
        }),
        DeckMotionFile::Harmonic {
            axis,
            amplitude_deg,
            period_s,
            pivot_deck_m,
        } => Box::new(SingleAxisRotation {
            axis_deck: axis_of(axis),
            pivot_deck: pivot_of("deck_motion.pivot_deck_m", pivot_deck_m)?,
            profile: AngleProfile::Harmonic {
                amplitude: finite("deck_motion.amplitude_deg", amplitude_deg)?.to_radians(),
                period_s: positive("deck_motion.period_s", period_s)?,
            },
        }),
    };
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
    };
    let agreement = raw.agreement;
    positive("agreement.onset_angle_deg", agreement.onset_angle_deg)?;
    positive("agreement.ros_max_abs", agreement.ros_max_abs)?;
    if !(agreement.onset_time_s > 0.0) {
        return Err(bad(
            "agreement.onset_time_s",
            format!("must be > 0 (got {})", agreement.onset_time_s),
        ));
    }
    finite("agreement.settle_s", agreement.settle_s)?;

    let air_density = positive("air_density_kg_m3", raw.air_density_kg_m3)?;
    let rotors = helistab_models::aero::RotorState {
        mpog: raw.rotors.state == RotorStateFile::Mpog,
        cyclic: (
            finite("rotors.cyclic_lon", raw.rotors.cyclic_lon)?,
            finite("rotors.cyclic_lat", raw.rotors.cyclic_lat)?,
        ),
    };
    let wind: Option<Box<dyn helistab_models::wind::WindSource>> = match raw.wind {
        None => None,
        Some(w) => {
            let speed0 = finite("wind.speed_m_s", w.speed_m_s)?;
            if speed0 < 0.0 {
                return Err(bad("wind.speed_m_s", format!("must be ≥ 0 (got {speed0})")));
            }
            Some(Box::new(helistab_models::wind::RampWind {
                from: finite("wind.from_deg", w.from_deg)?.to_radians(),
                speed0,
                rate: finite("wind.rate_m_s2", w.rate_m_s2)?,
                start_s: finite("wind.start_s", w.start_s)?,
                max: finite("wind.max_m_s", w.max_m_s.unwrap_or(f64::MAX))?,
                updraft: finite("wind.updraft_deg", w.updraft_deg)?.to_radians(),
            }))
        }
    };
    if (wind.is_some() || rotors.mpog) && raw.helicopter_params.is_none() {
        return Err(bad(
            "helicopter_params",
            "is needed for `wind` or turning rotors (the force models' parameters)".into(),
        ));
    }
    let base = file.parent().unwrap_or(Path::new("."));
    let name = file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "scenario".into());
    Ok(Scenario {
        name,
        file: file.to_path_buf(),
        text,
        helicopter_urdf: base.join(&raw.helicopter),
        mu,
        duration_s,
        g_world: Vector3::new(0.0, 0.0, -g),
        placement,
        deck_motion,
        solver,
        agreement,
        helicopter_params: raw.helicopter_params.map(|p| base.join(p)),
        air_density,
        rotors,
        wind,
    })
}
