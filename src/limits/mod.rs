//! `helistab limits`: the operating envelope of a helicopter on a deck (section 4) — per relative wind direction
//! and speed the critical motion severity of every mode and the governing one, the wind limits at given motion
//! severities, and the still-air motion polar. The statics are `helistab_analytic::envelope`; this module reads
//! the file ([`file`]), feeds the analytic model with the type's aerodynamic loads (section 5) for a helicopter at
//! rest on the deck — tilted to the effective inclination of each motion severity, or level in the paper's form —
//! and writes the outputs ([`output`], [`plots`]).

pub mod file;
pub mod msi_wsi;
pub mod output;
pub mod plots;

use file::LimitsSpec;
use helistab_analytic::envelope::{
    critical_mms, least_critical_mms, wind_limit, ExternalLoads, LimitMode, Loads, Setting,
    WindLoads,
};
use helistab_models::forces::relative_wind::RelativeWind;
use helistab_models::{HelicopterModel, RotorState};
use nalgebra::UnitQuaternion;
use rayon::prelude::*;
use std::sync::atomic::{AtomicU64, Ordering};

/// The sliding searches stop at this MMS when no wheel unloads before (–): a deck tilted atan(5) ≈ 79°.
pub const MMS_MAX: f64 = 5.0;

/// The type's aerodynamic loads for a helicopter at rest on the deck: the relative wind is the wind, turned into the
/// body frame by the deck's tilt.
pub struct AeroWind<'a> {
    pub model: &'a HelicopterModel,
    pub air_density: f64,
    pub rotors: RotorState,
}

impl WindLoads for AeroWind<'_> {
    fn loads_tilted(
        &self,
        rwd: f64,
        speed: f64,
        q_body_level: &UnitQuaternion<f64>,
    ) -> ExternalLoads {
        match &self.model.aero {
            Some(aero) if speed > 0.0 || self.rotors.mpog => {
                let v_air_body = q_body_level * RelativeWind::v_air_body_of(speed, rwd);
                let wind = RelativeWind::from_body(v_air_body);
                let l = aero.loads(&wind, self.air_density, &self.rotors);
                ExternalLoads {
                    forces: l.forces.to_vec(),
                    moments_body: l.moments_body.to_vec(),
                }
            }
            _ => ExternalLoads::default(),
        }
    }
}

/// A mode's least critical MMS at one (RWD, speed): the value and the θ_h (degrees, as in the grid).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CriticalPoint {
    pub mms: f64,
    pub theta_h_deg: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct PolarRow {
    pub theta_h_deg: f64,
    pub critical: [Option<f64>; 5],
}

#[derive(Debug, Clone, PartialEq)]
pub struct EnvelopeRow {
    pub rwd_deg: f64,
    pub wind_m_s: f64,
    pub critical: [Option<CriticalPoint>; 5],
}

#[derive(Debug, Clone, PartialEq)]
pub struct WindLimitRow {
    pub rwd_deg: f64,
    pub mms: f64,
    pub critical_wind_m_s: [Option<f64>; 5],
}

/// The index of the least value (the first of equal ones), `None` if all are `None`.
pub fn governing(values: impl IntoIterator<Item = Option<f64>>) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (i, v) in values.into_iter().enumerate() {
        if let Some(v) = v {
            if best.is_none_or(|(_, b)| v < b) {
                best = Some((i, v));
            }
        }
    }
    best.map(|(i, _)| i)
}

impl EnvelopeRow {
    pub fn governing(&self) -> Option<usize> {
        governing(self.critical.iter().map(|c| c.map(|p| p.mms)))
    }
}

impl WindLimitRow {
    pub fn governing(&self) -> Option<usize> {
        governing(self.critical_wind_m_s.iter().copied())
    }
}

/// Everything `limits` computes.
#[derive(Debug, Clone)]
pub struct Limits {
    pub motion_polar: Vec<PolarRow>,
    pub envelope: Vec<EnvelopeRow>,
    pub wind_limits: Vec<WindLimitRow>,
    /// The type-specific MSI/WSI limit curves, one per sector (none without `[msi_wsi]`).
    pub msi_wsi: Vec<msi_wsi::Curve>,
    pub evaluations: u64,
    pub wall_s: f64,
}

/// What to compute (the bench computes the parts alone).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Parts {
    pub polar: bool,
    pub envelope: bool,
    pub wind_limits: bool,
}

impl Parts {
    pub const ALL: Parts = Parts {
        polar: true,
        envelope: true,
        wind_limits: true,
    };
}

/// The rotor state of a limits file (constant inputs, at speed, mean lift).
pub fn rotor_state(spec: &LimitsSpec) -> RotorState {
    spec.rotors.at(0.0, 0.0)
}

impl LimitsSpec {
    /// The analytic setting of the searches, counting its ROS evaluations into `evaluations` when given.
    pub fn setting<'a>(&'a self, evaluations: Option<&'a AtomicU64>) -> Setting<'a> {
        Setting {
            geometry: self.model.geometry(),
            mass: self.model.mass,
            a_z: self.a_z_g * self.g,
            deck: self.deck,
            ros_margin: 0.0,
            mu: self.mu,
            mms_max: MMS_MAX,
            evaluations,
        }
    }

    /// The type's aerodynamic loads at any relative wind, with the file's rotors.
    pub fn wind_loads(&self) -> AeroWind<'_> {
        AeroWind {
            model: &self.model,
            air_density: self.air_density,
            rotors: rotor_state(self),
        }
    }
}

/// Computes the envelope of `spec` (rayon over the relative wind directions).
pub fn compute(spec: &LimitsSpec, parts: Parts) -> Limits {
    let start = std::time::Instant::now();
    let evaluations = AtomicU64::new(0);
    let s = spec.setting(Some(&evaluations));
    let wind = spec.wind_loads();
    let motion_polar = if parts.polar {
        let still = Loads::of_wind(&s, &wind, 0.0, 0.0);
        spec.theta_h
            .par_iter()
            .zip(&spec.theta_h_deg)
            .map(|(&th, &th_deg)| PolarRow {
                theta_h_deg: th_deg,
                critical: LimitMode::ALL
                    .map(|mode| critical_mms(&s, mode, &still, th, f64::INFINITY)),
            })
            .collect()
    } else {
        Vec::new()
    };
    let per_rwd: Vec<(Vec<EnvelopeRow>, Vec<WindLimitRow>)> = spec
        .rwd
        .par_iter()
        .zip(&spec.rwd_deg)
        .map(|(&rwd, &rwd_deg)| {
            let envelope = if parts.envelope {
                spec.wind
                    .iter()
                    .map(|&u| {
                        let ext = Loads::of_wind(&s, &wind, rwd, u);
                        EnvelopeRow {
                            rwd_deg,
                            wind_m_s: u,
                            critical: LimitMode::ALL.map(|mode| {
                                least_critical_mms(&s, mode, &ext, &spec.theta_h).map(|l| {
                                    CriticalPoint {
                                        mms: l.mms,
                                        theta_h_deg: degrees_of(spec, l.theta_h),
                                    }
                                })
                            }),
                        }
                    })
                    .collect()
            } else {
                Vec::new()
            };
            // The envelope's least critical MMS per grid speed brackets the wind limits.
            let least: Vec<Vec<Option<f64>>> = LimitMode::ALL
                .iter()
                .map(|m| {
                    envelope
                        .iter()
                        .map(|r: &EnvelopeRow| r.critical[m.index()].map(|c| c.mms))
                        .collect()
                })
                .collect();
            let limits = if parts.wind_limits {
                spec.mms_levels
                    .iter()
                    .map(|&mms| WindLimitRow {
                        rwd_deg,
                        mms,
                        critical_wind_m_s: LimitMode::ALL.map(|mode| {
                            let l = &least[mode.index()];
                            wind_limit(
                                &s,
                                mode,
                                &wind,
                                rwd,
                                mms,
                                &spec.theta_h,
                                &spec.wind,
                                (!l.is_empty()).then_some(l.as_slice()),
                            )
                        }),
                    })
                    .collect()
            } else {
                Vec::new()
            };
            (envelope, limits)
        })
        .collect();
    let (envelope, wind_limits): (Vec<_>, Vec<_>) = per_rwd.into_iter().unzip();
    let msi_wsi = match (&spec.msi_wsi, parts.envelope) {
        (Some(m), true) => msi_wsi::curves(spec, m, &s),
        _ => Vec::new(),
    };
    Limits {
        motion_polar,
        envelope: envelope.into_iter().flatten().collect(),
        wind_limits: wind_limits.into_iter().flatten().collect(),
        msi_wsi,
        evaluations: evaluations.load(Ordering::Relaxed),
        wall_s: start.elapsed().as_secs_f64(),
    }
}

/// The grid's degrees of the θ_h `theta_h` (rad) came from.
fn degrees_of(spec: &LimitsSpec, theta_h: f64) -> f64 {
    spec.theta_h
        .iter()
        .position(|&t| t == theta_h)
        .map_or(theta_h.to_degrees(), |i| spec.theta_h_deg[i])
}
