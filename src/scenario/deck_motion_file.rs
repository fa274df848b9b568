//! `[deck_motion]`: which deck-motion source a scenario uses, and its parameters.

use crate::error::HarnessError;
use crate::io::Check;
use helistab_models::deck_motion::mru_replay::load_mru_csv_holding;
use helistab_models::deck_motion::sea_state::{ResponseTable, SeaState, TabulatedMotion};
use helistab_models::deck_motion::{Dof6, WithYaw};
use helistab_models::signal::{Drift, Harmonic, Harmonics, Pulse, Signal, Zero};
use helistab_models::{AngleProfile, DeckMotion, SingleAxisRotation, SixDof, VesselMotion};
use nalgebra::{Unit, Vector3};
use serde::Deserialize;
use std::path::PathBuf;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TiltAxisFile {
    /// Roll, > 0 starboard side down (rotation about the deck's longitudinal axis).
    Roll,
    /// Pitch, > 0 bow up (rotation about the deck's lateral axis).
    Pitch,
}

use super::defaults::limits;
/// The bounds of a deck angle and of its rate, degrees and °/s (`defaults::limits`).
const ANGLE: f64 = limits::DECK_ANGLE_DEG;
const RATE: f64 = limits::DECK_RATE_DEG_S;

/// One harmonic of a degree of freedom: `amplitude`·sin(2π t / `period_s` + `phase_deg`); amplitude in m for
/// surge/sway/heave, degrees for roll/pitch/yaw.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HarmonicFile {
    pub amplitude: f64,
    pub period_s: f64,
    #[serde(default)]
    pub phase_deg: f64,
}

/// A heading drift (e.g. after a dynamic-positioning failure): from `start_s` the yaw rate blends in over `ramp_s`
/// to `rate_deg_s`, and stops after `max_deg` (default: never).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DriftFile {
    pub start_s: f64,
    pub rate_deg_s: f64,
    #[serde(default = "default_ramp_s")]
    pub ramp_s: f64,
    pub max_deg: Option<f64>,
}

fn default_ramp_s() -> f64 {
    10.0
}

fn default_components() -> usize {
    200
}
fn default_gamma() -> f64 {
    3.3
}

#[derive(Debug, Clone, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum DeckMotionFile {
    /// Still for `hold_s`, then tilting at `rate_deg_s` until `max_deg`, about an axis through `pivot_deck_m`.
    TiltRamp(TiltRampFile),
    /// A fixed helideck. A struct variant with no fields, not a unit variant: serde ignores extra keys beside
    /// the tag of a unit variant, so `kind = "still"` with a stray key would be accepted silently.
    Still(StillFile),
    /// `amplitude_deg`·sin(2π t / `period_s`) about an axis through `pivot_deck_m`, moving at t = 0.
    Harmonic(HarmonicMotionFile),
    /// Six-DOF vessel motion: sums of harmonics per DOF about the motion centre `centre_deck_m`.
    Vessel(VesselFile),
    /// A recorded MRU time series (CSV), the MRU at `mru_deck_m`.
    MruCsv(MruCsvFile),
    /// A JONSWAP sea state through a vessel response table (CSV), seeded.
    SeaState(SeaStateFile),
    /// A pulse of horizontal acceleration of the level deck (the rocking-body test).
    Pulse(PulseFile),
}

/// A pulse of horizontal acceleration: `amplitude_m_s2` from `start_s` for `duration_s` (its integral over the
/// amplitude), in the deck-plane direction `direction_deg`, each edge blended over `edge_s`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PulseFile {
    pub amplitude_m_s2: f64,
    pub duration_s: f64,
    /// Default 1 s: the contacts settle first.
    #[serde(default = "default_pulse_start_s")]
    pub start_s: f64,
    /// The deck's acceleration direction, degrees from starboard (+y) towards aft (+x), as a tilt ramp's: 0
    /// accelerates the deck to starboard, which loads the helicopter to port (tipping it about N–P).
    #[serde(default)]
    pub direction_deg: f64,
    /// Time each edge blends in or out, s (default 0: rectangular).
    #[serde(default)]
    pub edge_s: f64,
}

fn default_pulse_start_s() -> f64 {
    1.0
}

/// Still for `hold_s`, then tilting at `rate_deg_s` until `max_deg`, about an axis through `pivot_deck_m`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TiltRampFile {
    /// `roll` or `pitch`; or, instead, `direction_deg`.
    pub axis: Option<TiltAxisFile>,
    /// The downhill direction in the deck plane, degrees from starboard (+y) towards aft (+x) — the θ_h of
    /// `limits` for a helicopter facing the bow: 0 is roll starboard down, 90 pitch bow up.
    pub direction_deg: Option<f64>,
    pub hold_s: f64,
    pub rate_deg_s: f64,
    pub max_deg: f64,
    /// Point of the deck (deck frame) the axis passes through, m. Default: the nose-wheel contact N.
    #[serde(default, deserialize_with = "crate::io::exact_option")]
    pub pivot_deck_m: Option<[f64; 3]>,
}

/// A fixed helideck. A struct variant with no fields, not a unit variant: serde ignores extra keys beside
/// the tag of a unit variant, so `kind = "still"` with a stray key would be accepted silently.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StillFile {}

/// `amplitude_deg`·sin(2π t / `period_s`) about an axis through `pivot_deck_m`, moving at t = 0.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HarmonicMotionFile {
    pub axis: TiltAxisFile,
    pub amplitude_deg: f64,
    pub period_s: f64,
    #[serde(default, deserialize_with = "crate::io::exact_option")]
    pub pivot_deck_m: Option<[f64; 3]>,
}

/// Six-DOF vessel motion: sums of harmonics per DOF about the motion centre `centre_deck_m`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VesselFile {
    /// The vessel's centre of motion, deck frame (x aft, y starboard, z up), m.
    #[serde(deserialize_with = "crate::io::exact")]
    pub centre_deck_m: [f64; 3],
    #[serde(default)]
    pub surge: Vec<HarmonicFile>,
    #[serde(default)]
    pub sway: Vec<HarmonicFile>,
    #[serde(default)]
    pub heave: Vec<HarmonicFile>,
    #[serde(default)]
    pub roll: Vec<HarmonicFile>,
    #[serde(default)]
    pub pitch: Vec<HarmonicFile>,
    #[serde(default)]
    pub yaw: Vec<HarmonicFile>,
    pub yaw_drift: Option<DriftFile>,
}

/// A recorded MRU time series (CSV), the MRU at `mru_deck_m`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MruCsvFile {
    pub file: PathBuf,
    /// The MRU's position, deck frame, m (its translations are those of this point).
    #[serde(deserialize_with = "crate::io::exact")]
    pub mru_deck_m: [f64; 3],
    pub yaw_drift: Option<DriftFile>,
    /// The translations the record holds, of `surge`, `sway`, `heave` (default all three); the others are zero by
    /// this declaration, and the run's summary says so.
    pub translations: Option<Vec<TranslationFile>>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TranslationFile {
    Surge,
    Sway,
    Heave,
}

/// A JONSWAP sea state through a vessel response table (CSV), seeded.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeaStateFile {
    pub hs_m: f64,
    pub tp_s: f64,
    #[serde(default = "default_gamma")]
    pub gamma: f64,
    pub response_table: PathBuf,
    /// The response table's reference point (the vessel's centre of motion), deck frame, m.
    #[serde(deserialize_with = "crate::io::exact")]
    pub centre_deck_m: [f64; 3],
    #[serde(default = "default_components")]
    pub components: usize,
    #[serde(default = "super::defaults::seed")]
    pub seed: u64,
    pub yaw_drift: Option<DriftFile>,
}

/// Roll > 0 starboard down: +rotation about the forward axis (−x of the x-aft deck frame); pitch > 0 bow up:
/// +rotation about the starboard axis.
fn axis_of(a: TiltAxisFile) -> Unit<Vector3<f64>> {
    match a {
        TiltAxisFile::Roll => Unit::new_unchecked(-Vector3::x()),
        TiltAxisFile::Pitch => Unit::new_unchecked(Vector3::y()),
    }
}

/// The tilt axis that sends the deck's downhill direction d = (sin θ, cos θ, 0) (θ from +y towards +x) down:
/// ẑ × d, so that θ = 0 is `axis_of(Roll)` and θ = 90° `axis_of(Pitch)`.
fn downhill_axis(theta: f64) -> Unit<Vector3<f64>> {
    let d = Vector3::new(theta.sin(), theta.cos(), 0.0);
    Unit::new_normalize(Vector3::z().cross(&d))
}

impl DriftFile {
    pub(crate) fn build(&self, c: &Check, key: &str) -> Result<Drift, HarnessError> {
        Ok(Drift {
            start_s: c.finite(&format!("{key}.start_s"), self.start_s)?,
            rate: c
                .in_range(&format!("{key}.rate_deg_s"), self.rate_deg_s, -RATE, RATE)?
                .to_radians(),
            ramp_s: c.non_negative(&format!("{key}.ramp_s"), self.ramp_s)?,
            max_change: match self.max_deg {
                None => f64::INFINITY,
                Some(m) => c.positive(&format!("{key}.max_deg"), m)?.to_radians(),
            },
        })
    }
}

/// `v` if it is > 0 and at most `max`.
fn positive_within(c: &Check, key: &str, v: f64, max: f64) -> Result<f64, HarnessError> {
    c.positive(key, v)?;
    c.in_range(key, v, 0.0, max)
}

fn harmonics(
    c: &Check,
    key: &str,
    list: &[HarmonicFile],
    scale: f64,
) -> Result<Box<dyn Signal>, HarnessError> {
    if list.is_empty() {
        return Ok(Box::new(Zero));
    }
    let mut out = Vec::with_capacity(list.len());
    // Angles in degrees (scale to radians), displacements in metres (scale 1).
    let max = if scale == 1.0 {
        limits::DECK_DISPLACEMENT_M
    } else {
        ANGLE
    };
    for (i, h) in list.iter().enumerate() {
        let k = format!("deck_motion.{key}[{i}]");
        out.push(Harmonic::with_period(
            c.in_range(&format!("{k}.amplitude"), h.amplitude, -max, max)? * scale,
            c.positive(&format!("{k}.period_s"), h.period_s)?,
            c.finite(&format!("{k}.phase_deg"), h.phase_deg)?
                .to_radians(),
        ));
    }
    Ok(Box::new(Harmonics(out)))
}

/// Adds the drift (if any) to the yaw.
/// A sea state's motions, sampled once over the run (and a margin past its end).
fn sea_motion(sea: &SeaState, table: &ResponseTable, duration_s: f64) -> TabulatedMotion {
    sea.vessel_motion(table)
        .tabulated(0.0, duration_s + TABLE_MARGIN_S)
}

/// How far past a run's planned end its sampled sources reach, s (beyond, they are summed directly).
pub(crate) const TABLE_MARGIN_S: f64 = 1.0;

fn with_drift(
    c: &Check,
    dof: Box<dyn Dof6>,
    drift: &Option<DriftFile>,
) -> Result<Box<dyn Dof6>, HarnessError> {
    Ok(match drift {
        None => dof,
        Some(d) => Box::new(WithYaw {
            inner: dof,
            yaw: Box::new(d.build(c, "deck_motion.yaw_drift")?),
        }),
    })
}

impl DeckMotionFile {
    /// What the run's summary must say about the deck motion as declared: the translations an MRU record does not
    /// hold, zero by declaration.
    pub fn notes(&self) -> Vec<String> {
        let DeckMotionFile::MruCsv(MruCsvFile {
            translations: Some(list),
            ..
        }) = self
        else {
            return Vec::new();
        };
        let absent: Vec<&str> = [
            (TranslationFile::Surge, "surge"),
            (TranslationFile::Sway, "sway"),
            (TranslationFile::Heave, "heave"),
        ]
        .into_iter()
        .filter(|(k, _)| !list.contains(k))
        .map(|(_, n)| n)
        .collect();
        if absent.is_empty() {
            return Vec::new();
        }
        vec![format!(
            "deck motion: the MRU record holds no {}; zero by the scenario's declaration (deck_motion.translations)",
            absent.join(" or ")
        )]
    }

    /// Whether the deck accelerates between its velocity jumps: every kind but a still or tilting deck.
    pub fn accelerates(&self) -> bool {
        !matches!(self, DeckMotionFile::TiltRamp(_) | DeckMotionFile::Still(_))
    }

    /// Reads a `[deck_motion]` table without its `kind` as the struct of that kind (see `super::kind_tables`);
    /// `None` for an unknown kind. The names are the variants' (`rename_all = "snake_case"`).
    pub(crate) fn read_kind(
        kind: &str,
        de: toml::de::ValueDeserializer<'_>,
    ) -> Option<Result<(), toml::de::Error>> {
        Some(match kind {
            "tilt_ramp" => TiltRampFile::deserialize(de).map(drop),
            "still" => StillFile::deserialize(de).map(drop),
            "harmonic" => HarmonicMotionFile::deserialize(de).map(drop),
            "vessel" => VesselFile::deserialize(de).map(drop),
            "mru_csv" => MruCsvFile::deserialize(de).map(drop),
            "sea_state" => SeaStateFile::deserialize(de).map(drop),
            "pulse" => PulseFile::deserialize(de).map(drop),
            _ => return None,
        })
    }

    /// The source, with `p_n_deck` the default pivot, for a run of `duration_s`; also the time span a recording
    /// covers (if it is one).
    pub(crate) fn build(
        self,
        c: &Check,
        p_n_deck: Vector3<f64>,
        duration_s: f64,
    ) -> Result<(Box<dyn DeckMotion>, Option<f64>), HarnessError> {
        let pivot = |p: Option<[f64; 3]>| match p {
            None => Ok(p_n_deck),
            Some(p) => c.deck_point("deck_motion.pivot_deck_m", p),
        };
        let rad = 1f64.to_radians();
        Ok(match self {
            DeckMotionFile::TiltRamp(TiltRampFile {
                axis,
                direction_deg,
                hold_s,
                rate_deg_s,
                max_deg,
                pivot_deck_m,
            }) => (
                Box::new(SingleAxisRotation {
                    axis_deck: match (axis, direction_deg) {
                        (Some(a), None) => axis_of(a),
                        (None, Some(d)) => {
                            downhill_axis(c.finite("deck_motion.direction_deg", d)?.to_radians())
                        }
                        _ => {
                            return Err(c.bad(
                                "deck_motion.axis",
                                "a tilt ramp needs exactly one of `axis` and `direction_deg`"
                                    .into(),
                            ))
                        }
                    },
                    pivot_deck: pivot(pivot_deck_m)?,
                    profile: AngleProfile::Ramp {
                        hold_s: c.non_negative("deck_motion.hold_s", hold_s)?,
                        rate: positive_within(c, "deck_motion.rate_deg_s", rate_deg_s, RATE)?
                            .to_radians(),
                        max: positive_within(c, "deck_motion.max_deg", max_deg, ANGLE)?
                            .to_radians(),
                    },
                }),
                None,
            ),
            DeckMotionFile::Still(StillFile {}) => (
                Box::new(SingleAxisRotation {
                    axis_deck: Unit::new_unchecked(Vector3::x()),
                    pivot_deck: p_n_deck,
                    profile: AngleProfile::Still,
                }),
                None,
            ),
            DeckMotionFile::Harmonic(HarmonicMotionFile {
                axis,
                amplitude_deg,
                period_s,
                pivot_deck_m,
            }) => (
                Box::new(SingleAxisRotation {
                    axis_deck: axis_of(axis),
                    pivot_deck: pivot(pivot_deck_m)?,
                    profile: AngleProfile::Harmonic {
                        amplitude: c
                            .in_range("deck_motion.amplitude_deg", amplitude_deg, -ANGLE, ANGLE)?
                            .to_radians(),
                        period_s: c.positive("deck_motion.period_s", period_s)?,
                    },
                }),
                None,
            ),
            DeckMotionFile::Vessel(VesselFile {
                centre_deck_m,
                surge,
                sway,
                heave,
                roll,
                pitch,
                yaw,
                yaw_drift,
            }) => {
                let dof = SixDof {
                    surge: harmonics(c, "surge", &surge, 1.0)?,
                    sway: harmonics(c, "sway", &sway, 1.0)?,
                    heave: harmonics(c, "heave", &heave, 1.0)?,
                    roll: harmonics(c, "roll", &roll, rad)?,
                    pitch: harmonics(c, "pitch", &pitch, rad)?,
                    yaw: harmonics(c, "yaw", &yaw, rad)?,
                };
                (
                    Box::new(VesselMotion {
                        p_centre_deck: c.deck_point("deck_motion.centre_deck_m", centre_deck_m)?,
                        dof: with_drift(c, Box::new(dof), &yaw_drift)?,
                        jumps: Vec::new(),
                    }),
                    None,
                )
            }
            DeckMotionFile::MruCsv(MruCsvFile {
                file,
                mru_deck_m,
                yaw_drift,
                translations,
            }) => {
                let holds = match &translations {
                    None => [true; 3],
                    Some(list) => [
                        TranslationFile::Surge,
                        TranslationFile::Sway,
                        TranslationFile::Heave,
                    ]
                    .map(|k| list.contains(&k)),
                };
                let record =
                    load_mru_csv_holding(&c.input_file("deck_motion.file", &file)?, holds)?;
                (
                    Box::new(VesselMotion {
                        p_centre_deck: c.deck_point("deck_motion.mru_deck_m", mru_deck_m)?,
                        dof: with_drift(c, Box::new(record.dof), &yaw_drift)?,
                        jumps: Vec::new(),
                    }),
                    Some(record.duration_s),
                )
            }
            DeckMotionFile::SeaState(SeaStateFile {
                hs_m,
                tp_s,
                gamma,
                response_table,
                centre_deck_m,
                components,
                seed,
                yaw_drift,
            }) => {
                let table = ResponseTable::load(
                    &c.input_file("deck_motion.response_table", &response_table)?,
                )?;
                if !(1..=super::defaults::limits::COMPONENTS).contains(&components) {
                    return Err(c.bad(
                        "deck_motion.components",
                        format!(
                            "must be in [1, {}] (got {components})",
                            super::defaults::limits::COMPONENTS
                        ),
                    ));
                }
                let sea = SeaState {
                    // The seas a ship meets: a peak period outside [1, 40] s is no sea state.
                    hs_m: c.in_range("deck_motion.hs_m", hs_m, 1e-3, 30.0)?,
                    tp_s: c.in_range("deck_motion.tp_s", tp_s, 1.0, 40.0)?,
                    gamma: c.in_range("deck_motion.gamma", gamma, 1.0, 10.0)?,
                    components,
                    seed,
                };
                (
                    Box::new(VesselMotion {
                        p_centre_deck: c.deck_point("deck_motion.centre_deck_m", centre_deck_m)?,
                        dof: with_drift(
                            c,
                            Box::new(sea_motion(&sea, &table, duration_s)),
                            &yaw_drift,
                        )?,
                        jumps: Vec::new(),
                    }),
                    None,
                )
            }
            DeckMotionFile::Pulse(PulseFile {
                amplitude_m_s2,
                duration_s,
                start_s,
                direction_deg,
                edge_s,
            }) => {
                // 10 g: far past any deck, and past any tipping threshold.
                let a = c.in_range("deck_motion.amplitude_m_s2", amplitude_m_s2, -100.0, 100.0)?;
                let duration_s = c.positive("deck_motion.duration_s", duration_s)?;
                let start_s = c.non_negative("deck_motion.start_s", start_s)?;
                let edge_s = c.non_negative("deck_motion.edge_s", edge_s)?;
                if edge_s > duration_s {
                    return Err(c.bad(
                        "deck_motion.edge_s",
                        format!("must not exceed duration_s = {duration_s} s (got {edge_s})"),
                    ));
                }
                let theta = c
                    .finite("deck_motion.direction_deg", direction_deg)?
                    .to_radians();
                let pulse = |k: f64| -> Box<dyn Signal> {
                    Box::new(Pulse {
                        amplitude: a * k,
                        start_s,
                        duration_s,
                        edge_s,
                    })
                };
                // Deck x aft, y starboard; surge is forward (−x), sway starboard (+y).
                let dof = SixDof {
                    surge: pulse(-theta.sin()),
                    sway: pulse(theta.cos()),
                    heave: Box::new(Zero),
                    roll: Box::new(Zero),
                    pitch: Box::new(Zero),
                    yaw: Box::new(Zero),
                };
                (
                    Box::new(VesselMotion {
                        p_centre_deck: Vector3::zeros(),
                        dof: Box::new(dof),
                        jumps: Vec::new(),
                    }),
                    None,
                )
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn a_downhill_direction_gives_the_roll_and_pitch_axes_at_0_and_90_degrees() {
        assert_relative_eq!(
            downhill_axis(0.0).into_inner(),
            axis_of(TiltAxisFile::Roll).into_inner(),
            epsilon = 1e-15
        );
        assert_relative_eq!(
            downhill_axis(90f64.to_radians()).into_inner(),
            axis_of(TiltAxisFile::Pitch).into_inner(),
            epsilon = 1e-15
        );
        // Tilting by a small angle about the axis of 30° sends the 30° direction down (−z) and keeps its normal level.
        let theta = 30f64.to_radians();
        let r = nalgebra::Rotation3::from_axis_angle(&downhill_axis(theta), 0.1);
        let d = Vector3::new(theta.sin(), theta.cos(), 0.0);
        assert!((r * d).z < -0.09);
        assert_relative_eq!((r * Vector3::z().cross(&d)).z, 0.0, epsilon = 1e-15);
    }
}
