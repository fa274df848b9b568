//! Scenario files (TOML): what is simulated and what counts as agreement.
//!
//! Every key, its unit and its default is documented in `docs/scenario-format.md`. Unknown keys are errors;
//! every error names the file, the line and the dotted key (`helistab_models::toml_lines`).
//! Angles are degrees in the file (`_deg`) and radians everywhere after [`load`].

mod agreement_file;
mod deck_motion_file;
pub(crate) mod defaults;
mod kind_tables;
mod rotors_file;
mod wind_file;

pub use agreement_file::{Agreement, AgreementFile, Tolerances, TolerancesFile};
pub use deck_motion_file::{DeckMotionFile, DriftFile, HarmonicFile, TiltAxisFile};
pub use rotors_file::{LiftFluctuationFile, RotorStateFile, RotorsFile};
pub use wind_file::WindFile;

use crate::error::HarnessError;
pub(crate) use crate::io::Check;
use helistab_models::Placement;
use helistab_models::{DeckMotion, HelicopterModel, Helideck, HelideckShape};
use helistab_sim::{ContactSoftness, SolverSettings};
use nalgebra::{Vector2, Vector3};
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
    #[serde(default = "defaults::gravity")]
    pub gravity_m_s2: f64,
    /// The type's aerodynamic parameters file, relative to the scenario file (needed for wind or turning rotors).
    pub helicopter_params: Option<PathBuf>,
    /// Air density ρ, kg/m³ (default 1.225).
    #[serde(default = "defaults::air_density")]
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
    #[serde(default)]
    pub loading: LoadingFile,
    #[serde(default)]
    pub helideck: HelideckFile,
    #[serde(default)]
    pub outcome: OutcomeFile,
}

/// `[helideck]`: the deck as a body (CAP 437 sizes it by the D-value).
#[derive(Debug, Clone, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct HelideckFile {
    /// `circle`, `octagon` or `square` (default `circle`).
    pub shape: HelideckShapeFile,
    /// The D-value the deck is sized for, m. Default: the type's (`d_value_m` of its parameters file), or 22.
    pub d_value_m: Option<f64>,
    /// The TD/PM circle's centre (the deck's centre), deck frame (x aft, y starboard), m. Default: under the CoG.
    #[serde(deserialize_with = "crate::io::exact_option")]
    pub tdpm_centre_deck_m: Option<[f64; 2]>,
    /// Width of the perimeter safety net, m (default 1.5; 0: none).
    pub net_width_m: f64,
}

impl Default for HelideckFile {
    fn default() -> Self {
        HelideckFile {
            shape: HelideckShapeFile::Circle,
            d_value_m: None,
            tdpm_centre_deck_m: None,
            net_width_m: 1.5,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HelideckShapeFile {
    Circle,
    Octagon,
    Square,
}

/// `[outcome]`: how long a run goes on after an onset to see what it leads to (`crate::outcome`).
#[derive(Debug, Clone, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OutcomeFile {
    /// Time an episode has to be decided after its onset, s.
    pub after_onset_s: f64,
}

impl Default for OutcomeFile {
    fn default() -> Self {
        OutcomeFile {
            after_onset_s: defaults::AFTER_ONSET_S,
        }
    }
}

/// `[loading]`: this run's mass and CoG when they differ from the type's URDF (a trial loading, a study's
/// uncertainty), without a URDF of its own.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LoadingFile {
    /// Total mass, kg (default: the URDF's). The inertia about the CoG scales with it.
    pub mass_kg: Option<f64>,
    /// The CoG's shift from the URDF's, body frame (x aft, y starboard, z up), m. Default [0, 0, 0].
    #[serde(deserialize_with = "crate::io::exact")]
    pub cg_shift_body_m: [f64; 3],
}

/// `[undercarriage]`: whether to simulate the type's oleo struts and tyres.
#[derive(Debug, Clone, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct UndercarriageFile {
    /// Simulate the oleos when the type has oleo parameters (default true); false: rigid struts.
    pub oleos: bool,
    /// Stand on the type's tyres when it has tyre parameters (default true); false: rigid wheels on rapier's
    /// contacts, the paper's rigid undercarriage.
    pub tyres: bool,
}

impl Default for UndercarriageFile {
    fn default() -> Self {
        UndercarriageFile {
            oleos: true,
            tyres: true,
        }
    }
}

/// Onset-detector thresholds (see `helistab_sim::onset`).
#[derive(Debug, Clone, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OnsetFile {
    /// A wheel unloads when its normal force falls to this fraction of m·g. Default 0.01.
    pub unload_fraction: f64,
    /// Steps in the unload test's moving average (1: none). Default 1.
    pub unload_average_steps: usize,
    /// Lift-off gap, mm. Default 1.
    pub liftoff_mm: f64,
    /// Slip displacement along the deck, mm. Default 1.
    pub slip_mm: f64,
}

impl Default for OnsetFile {
    fn default() -> Self {
        OnsetFile {
            unload_fraction: 0.01,
            unload_average_steps: 1,
            liftoff_mm: 1.0,
            slip_mm: 1.0,
        }
    }
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlacementFile {
    /// Position of N on the deck (deck frame x aft, y starboard), m. Default [0, 0]: N at the deck reference point.
    #[serde(deserialize_with = "crate::io::exact")]
    pub n_deck_m: [f64; 2],
    /// Nose relative to the vessel's bow, > 0 to starboard, degrees. Default 0.
    pub heading_deg: f64,
    /// The fuselage's roll relative to the deck from uneven oleo deflection, > 0 starboard side down, degrees.
    /// Default 0.
    pub fuselage_roll_deg: f64,
}

impl PlacementFile {
    /// The placement on the deck, and the fuselage roll relative to the deck (rad, within ±10°).
    pub(crate) fn build(&self, c: &Check) -> Result<(Placement, f64), HarnessError> {
        let [nx, ny] = self.n_deck_m;
        let p_n_deck = Vector3::new(
            c.finite("placement.n_deck_m", nx)?,
            c.finite("placement.n_deck_m", ny)?,
            0.0,
        );
        let heading = c
            .finite("placement.heading_deg", self.heading_deg)?
            .to_radians();
        let fuselage_roll = c
            .in_range(
                "placement.fuselage_roll_deg",
                self.fuselage_roll_deg,
                -10.0,
                10.0,
            )?
            .to_radians();
        Ok((Placement { p_n_deck, heading }, fuselage_roll))
    }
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
    /// Default: true on a deck that accelerates (harmonic, vessel, MRU record, sea state), false on a still or
    /// tilting one (see [`DeckMotionFile::accelerates`]).
    pub deck_frame: Option<bool>,
    /// rapier's contact softness for every contact (Hz and damping ratio), both or neither; none: rapier's own.
    pub contact_frequency_hz: Option<f64>,
    pub contact_damping_ratio: Option<f64>,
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
            deck_frame: None,
            contact_frequency_hz: None,
            contact_damping_ratio: None,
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
    /// Fuselage roll relative to the deck, rad (> 0 starboard down).
    pub fuselage_roll: f64,
    pub deck_motion: Box<dyn DeckMotion>,
    /// The deck accelerates between its velocity jumps (every kind but a still or tilting deck).
    pub deck_accelerates: bool,
    /// What the summary must say of the inputs as declared (`sim.warnings`): translations zero by declaration.
    pub notes: Vec<String>,
    pub solver: SolverSettings,
    pub agreement: Agreement,
    pub onset: OnsetFile,
    /// Simulate the type's oleos and stand on its tyres (when it has them).
    pub oleos: bool,
    pub tyres: bool,
    /// The run's mass, kg (None: the URDF's), and its CoG shift from the URDF's, body frame, m.
    pub mass: Option<f64>,
    pub dp_cog_body: Vector3<f64>,
    /// The helideck as written (resolved against the type by [`Scenario::helideck`]).
    pub helideck: HelideckFile,
    /// Time an episode has to be decided after its onset, s.
    pub after_onset_s: f64,
    pub helicopter_params: Option<PathBuf>,
    /// The wind, the rotors and the air.
    pub environment: crate::environment::Environment,
}

/// Reads, parses and validates a scenario file.
pub fn load(file: &Path) -> Result<Scenario, HarnessError> {
    let text = crate::io::read_text(file)?;
    parse(file, text)
}

/// Parses and validates a scenario document as if it were `file` (errors name it, and its relative paths are
/// resolved from its folder).
pub fn parse(file: &Path, text: String) -> Result<Scenario, HarnessError> {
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
    // Below these bounds the models divide by nearly nothing (a heavy gravity stays: tests overload the contacts
    // with it).
    let mu = c.in_range("mu", raw.mu, 0.01, 10.0)?;
    let duration_s = positive("duration_s", raw.duration_s)?;
    let g = c.in_range("gravity_m_s2", raw.gravity_m_s2, 1.0, 1e4)?;
    let (placement, fuselage_roll) = raw.placement.build(&c)?;
    let p_n_deck = placement.p_n_deck;
    let deck_accelerates = raw.deck_motion.accelerates();
    let notes = raw.deck_motion.notes();
    let (deck_motion, deck_span) = raw.deck_motion.build(&c, p_n_deck, duration_s)?;
    if let Some(span) = deck_span {
        if duration_s > span {
            return Err(bad(
                "duration_s",
                format!("exceeds the deck-motion record, which covers {span} s (got {duration_s})"),
            ));
        }
    }
    let step_hz = c.in_range(
        "solver.step_hz",
        raw.solver.step_hz,
        1e-3,
        defaults::limits::STEP_HZ,
    )?;
    if !(1..=defaults::limits::ITERATIONS).contains(&raw.solver.iterations) {
        return Err(bad(
            "solver.iterations",
            format!(
                "must be in [1, {}] (got {})",
                defaults::limits::ITERATIONS,
                raw.solver.iterations
            ),
        ));
    }
    let steps = (duration_s * step_hz).round();
    if steps > defaults::limits::STEPS {
        return Err(bad(
            "duration_s",
            format!(
                "at solver.step_hz = {step_hz} makes {steps:.3e} steps, more than a run may have ({:.0e}; split the run or lower the rate)",
                defaults::limits::STEPS
            ),
        ));
    }
    if steps < 1.0 {
        return Err(bad(
            "duration_s",
            format!("at solver.step_hz = {step_hz} makes no step (got {duration_s} s)"),
        ));
    }
    let contact_softness = match (
        raw.solver.contact_frequency_hz,
        raw.solver.contact_damping_ratio,
    ) {
        (None, None) => None,
        (Some(f), Some(z)) => Some(ContactSoftness {
            natural_frequency_hz: c.in_range("solver.contact_frequency_hz", f, 1.0, 1e4)?,
            damping_ratio: c.in_range("solver.contact_damping_ratio", z, 1e-3, 1e3)?,
        }),
        (Some(f), None) => {
            return Err(bad(
                "solver.contact_frequency_hz",
                format!("needs solver.contact_damping_ratio beside it, rapier's spring has both (got {f} alone)"),
            ))
        }
        (None, Some(z)) => {
            return Err(bad(
                "solver.contact_damping_ratio",
                format!("needs solver.contact_frequency_hz beside it, rapier's spring has both (got {z} alone)"),
            ))
        }
    };
    let solver = SolverSettings {
        dt: 1.0 / step_hz,
        num_solver_iterations: raw.solver.iterations,
        contact_recycling: raw.solver.contact_recycling,
        friction_in_bias_pass: raw.solver.friction_in_bias_pass,
        coulomb_friction: raw.solver.coulomb_friction,
        can_sleep: raw.solver.can_sleep,
        frictionless_settle_steps: raw.solver.frictionless_settle_steps,
        oleo_multibody: raw.solver.oleo_multibody,
        // The kinematic deck's readings are not converged on an accelerating deck at any affordable step
        // (docs/convergence.md, fast decks); the deck frame at the default 240 Hz × 4 is.
        deck_frame: raw.solver.deck_frame.unwrap_or(deck_accelerates),
        contact_softness,
    };
    let agreement = raw.agreement.build(&c)?;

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
    let mass = raw
        .loading
        .mass_kg
        .map(|m| positive("loading.mass_kg", m))
        .transpose()?;
    let dp_cog_body = c.point("loading.cg_shift_body_m", raw.loading.cg_shift_body_m)?;
    let after_onset_s = c.in_range(
        "outcome.after_onset_s",
        raw.outcome.after_onset_s,
        0.0,
        defaults::limits::AFTER_ONSET_S,
    )?;
    if let Some(d) = raw.helideck.d_value_m {
        c.in_range("helideck.d_value_m", d, 3.0, 200.0)?;
    }
    if let Some(p) = raw.helideck.tdpm_centre_deck_m {
        c.finite("helideck.tdpm_centre_deck_m", p[0])?;
        c.finite("helideck.tdpm_centre_deck_m", p[1])?;
    }
    c.in_range("helideck.net_width_m", raw.helideck.net_width_m, 0.0, 10.0)?;
    let rotors = raw.rotors.build(&c)?;
    let wind = match raw.wind {
        None => None,
        Some(w) => {
            let (source, span) = w.build(&c, duration_s)?;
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
    let helicopter_urdf = c.input_file("helicopter", &raw.helicopter)?;
    let helicopter_params = raw
        .helicopter_params
        .map(|p| c.input_file("helicopter_params", &p))
        .transpose()?;
    let name = file
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "scenario".into());
    Ok(Scenario {
        name,
        file: file.to_path_buf(),
        text: text.clone(),
        helicopter_urdf,
        mu,
        duration_s,
        g_world: Vector3::new(0.0, 0.0, -g),
        placement,
        fuselage_roll,
        deck_motion,
        deck_accelerates,
        notes,
        solver,
        agreement,
        onset,
        oleos: raw.undercarriage.oleos,
        tyres: raw.undercarriage.tyres,
        mass,
        dp_cog_body,
        helideck: raw.helideck,
        after_onset_s,
        helicopter_params,
        environment: crate::environment::Environment {
            air_density,
            rotors,
            wind,
        },
    })
}

impl Scenario {
    /// The scenario's helicopter: its URDF, its parameters file (if any), the oleos and tyres only when the scenario asks
    /// for them, the loading (mass and CoG) and the fuselage roll relative to the deck.
    pub fn helicopter(&self) -> Result<HelicopterModel, HarnessError> {
        let mut model =
            HelicopterModel::load(&self.helicopter_urdf, self.helicopter_params.as_deref())?;
        if !self.oleos {
            model.oleos = None;
        }
        if !self.tyres {
            model.tyres = None;
        }
        let c = Check {
            file: &self.file,
            text: &self.text,
        };
        if self.mass.is_some() || self.dp_cog_body != Vector3::zeros() {
            let mass = self.mass.unwrap_or(model.mass);
            let key = if self.dp_cog_body != Vector3::zeros() {
                "loading.cg_shift_body_m"
            } else {
                "loading.mass_kg"
            };
            model = model
                .with_loading(mass, self.dp_cog_body)
                .map_err(|e| c.bad(key, e.to_string()))?;
        }
        let model = model
            .with_fuselage_roll(self.fuselage_roll)
            .map_err(|e| c.bad("placement.fuselage_roll_deg", e.to_string()))?;
        // A deck the helicopter does not fit on is refused here, before any run.
        self.helideck(&model)?;
        Ok(model)
    }

    /// The helideck under `model`: the file's `[helideck]` with its defaults resolved against the type, every wheel
    /// on it.
    pub fn helideck(&self, model: &HelicopterModel) -> Result<Helideck, HarnessError> {
        let c = Check {
            file: &self.file,
            text: &self.text,
        };
        let h = &self.helideck;
        let iso_deck_body = self.placement.iso_deck_body();
        let p_cog_deck = iso_deck_body * nalgebra::Point3::from(model.p_cog_body);
        let deck = Helideck {
            shape: match h.shape {
                HelideckShapeFile::Circle => HelideckShape::Circle,
                HelideckShapeFile::Octagon => HelideckShape::Octagon,
                HelideckShapeFile::Square => HelideckShape::Square,
            },
            d_value_m: h
                .d_value_m
                .or(model.d_value_m)
                .unwrap_or(defaults::D_VALUE_M),
            centre_deck: h
                .tdpm_centre_deck_m
                .map_or(Vector2::new(p_cog_deck.x, p_cog_deck.y), Vector2::from),
            net_width_m: (h.net_width_m > 0.0).then_some(h.net_width_m),
        };
        // To the centimetre the message prints, without a "-0.00".
        let tidy = |x: f64| (x * 100.0).round() / 100.0 + 0.0;
        for w in &model.wheels {
            let p = iso_deck_body * nalgebra::Point3::from(w.p_contact_body);
            let inside = deck.edge_distance(&Vector2::new(p.x, p.y));
            if inside < w.radius {
                let key = if h.d_value_m.is_some() || h.tdpm_centre_deck_m.is_none() {
                    "helideck.d_value_m"
                } else {
                    "helideck.tdpm_centre_deck_m"
                };
                return Err(c.bad(
                    key,
                    format!(
                        "the helideck ({}, D = {} m, centre [{:.2}, {:.2}] m) does not hold the helicopter: wheel {} \
                         stands at [{:.2}, {:.2}] m, {:.2} m inside its edge (at least its radius, {} m, is needed)",
                        deck.shape.name(),
                        deck.d_value_m,
                        tidy(deck.centre_deck.x),
                        tidy(deck.centre_deck.y),
                        w.wheel.name(),
                        tidy(p.x),
                        tidy(p.y),
                        inside,
                        w.radius
                    ),
                ));
            }
        }
        Ok(deck)
    }
}
