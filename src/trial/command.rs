//! `helistab trial TRIAL.toml [--out DIR]`: a field trial's records through the analyses of [`super::analysis`].
//!
//! ## The trial file
//! | key | meaning |
//! |---|---|
//! | `helicopter`, `helicopter_params` | the type (URDF and parameters file), relative to the trial file |
//! | `[placement] heading_deg` | nose relative to the bow, > 0 to starboard (default 0) |
//! | `[loads] file`, `tare_n`, `scale` | CSV `time_s, load_N_n, load_P_n, load_S_n`: vertical wheel loads, N once each cell's declared tare (its reading at zero load, default 0) is taken off and its scale (default 1) applied. Its clock is the reference |
//! | `[mru] file`, `time_offset_s`, `lever_arm_deck_m` | CSV `time_s, f_x_m_s2, f_y_m_s2, f_z_m_s2, p_deg_s, q_deg_s, r_deg_s`: specific force at the MRU and angular rates, deck axes; the offset is added to its times to put them on the loads' clock; the lever arm runs from the MRU to the helicopter's CoG (deck frame, m) |
//! | `[anemometer] file`, `time_offset_s`, `lever_arm_deck_m`, `direction_format` | CSV `time_s, speed_m_s, from_deg, w_m_s`: the air's velocity relative to the deck at the anemometer (as a ship's anemometer measures it), horizontal speed, direction from the bow (> 0 starboard), vertical component (> 0 up); the lever arm runs from the anemometer to the CoG (deck frame, m); the direction `signed` (−180°, 180°] or `0_360` (default: told from the values); `speed_unit` `m_s` (default) or `knots` for both speeds |
//! | `[loading] mass_kg`, `cg_body_m` | the trial's mass, kg — used only when no rotors-stationary sample fits it, and then required — and its CoG, body frame (origin N, x aft, y starboard, z up), m (default: the URDF's) |
//! | `[[mpog]] start_s, end_s` | intervals (loads' clock) with the rotors at MPOG; stationary elsewhere |
//! | `air_density_kg_m3` | ρ for the force models in ROS_mod, kg/m³ (default 1.225) |
//!
//! ## Alignment (explicit)
//! Each channel's times are shifted by its offset; only the span all three cover is analysed (an error if they do
//! not overlap); the MRU and the anemometer are interpolated linearly at the loads' sample times. Angular
//! accelerations are central differences of the interpolated rates. The specific force at the CoG is the MRU's
//! less the rigid-body transfer terms: f_G = f_MRU − (α × r + ω × (ω × r)), and a_z = −f_G,z. The relative air
//! velocity at the CoG is the anemometer's less the deck's rotation between them, v_G = v_A − ω × r (the same wind
//! at both points).
//!
//! ## Outputs (`out/<trial>/`)
//! - `trial_summary.json`: the mass fit, the lift statistics, the updraft angle; per axis the statistics of ROS_exp
//!   and of ROS_mod (the analytic model fed with the measured motion and wind, Fig. 14) and their difference; per
//!   rotor state the lateral force FLAT_exp (from S − P) against FLAT_mod and their residual, with the residual's
//!   correlation with the inferred lift over MPOG (Figs. 11–13).
//! - `trial.csv`: t, FZT_exp, FGZ_mod, LIFT_exp (raw); ROS_exp and ROS_mod per axis, FLAT_exp, FLAT_mod (1 s
//!   moving averages); mpog.
//! - `plots/*.svg` ([`super::plots`]) and `recording.rrd` ([`super::recording`]), written last: the summary and the
//!   CSV are on disk before either starts.

use super::analysis::{
    fit_mass, inferred_lift, lateral_force_equivalent, lateral_stats, lift_stats, model_at,
    moving_average, ros_exp, updraft_for_lift, LateralStats, LiftStats, MassFit, TrialSample,
};
use super::resample::{linear_at, overlap};
use super::series::TrialSeries;
use crate::error::HarnessError;
use crate::io::{write_atomic, write_atomic_with};
use helistab_analytic::point_acceleration;
use helistab_models::read_table;
use helistab_models::signal::{unwrap_degrees, DirectionFormat};
use helistab_models::HelicopterModel;
use nalgebra::Vector3;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct TrialFile {
    helicopter: PathBuf,
    helicopter_params: PathBuf,
    #[serde(default)]
    placement: PlacementFile,
    loads: LoadsFile,
    mru: RemoteChannelFile,
    anemometer: AnemometerFile,
    #[serde(default)]
    mpog: Vec<IntervalFile>,
    #[serde(default)]
    loading: LoadingFile,
    /// Air density ρ for the force models, kg/m³ (default 1.225).
    #[serde(default = "crate::scenario::defaults::air_density")]
    air_density_kg_m3: f64,
}

/// The trial's loading, when it differs from the URDF's (every trial loading does).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct LoadingFile {
    /// Used when there is no rotors-stationary sample to fit the mass from; reported beside the fit otherwise.
    mass_kg: Option<f64>,
    /// The CoG, body frame (origin N, x aft, y starboard, z up), m.
    #[serde(default, deserialize_with = "crate::io::exact_option")]
    cg_body_m: Option<[f64; 3]>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct PlacementFile {
    #[serde(default)]
    heading_deg: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
/// The wheel loads: their clock is the reference, so they take no offset.
struct LoadsFile {
    file: PathBuf,
    /// Each load cell's reading at zero load (N, P, S), in the file's unit; default 0.
    #[serde(default, deserialize_with = "crate::io::exact_option")]
    tare_n: Option<[f64; 3]>,
    /// Each load cell's newtons per unit of reading once tared (N, P, S); default 1.
    #[serde(default, deserialize_with = "crate::io::exact_option")]
    scale: Option<[f64; 3]>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
/// A channel measured at a point of the deck away from the helicopter (the MRU, the anemometer).
struct RemoteChannelFile {
    file: PathBuf,
    #[serde(default)]
    time_offset_s: f64,
    #[serde(deserialize_with = "crate::io::exact")]
    lever_arm_deck_m: [f64; 3],
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
/// The anemometer: a remote channel whose direction is written signed, (−180°, 180°], or 0–360°.
struct AnemometerFile {
    file: PathBuf,
    #[serde(default)]
    time_offset_s: f64,
    #[serde(deserialize_with = "crate::io::exact")]
    lever_arm_deck_m: [f64; 3],
    /// Told from the values when not declared (see `DirectionFormat::detect`).
    #[serde(default)]
    direction_format: Option<DirectionFormatFile>,
    /// The unit of `speed_m_s` and `w_m_s` in the file (default m/s).
    #[serde(default)]
    speed_unit: SpeedUnit,
}

#[derive(Debug, Clone, Copy, Default, Deserialize)]
enum SpeedUnit {
    #[default]
    #[serde(rename = "m_s")]
    MetresPerSecond,
    #[serde(rename = "knots")]
    Knots,
}

#[derive(Debug, Clone, Copy, Deserialize)]
enum DirectionFormatFile {
    #[serde(rename = "signed")]
    Signed,
    #[serde(rename = "0_360")]
    ZeroTo360,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct IntervalFile {
    start_s: f64,
    end_s: f64,
}

#[derive(Debug, Serialize)]
pub struct RosStats {
    pub axis: &'static str,
    /// ROS_exp (measured loads, Eq. 16), 1 s moving average.
    pub min: f64,
    pub mean: f64,
    pub max: f64,
    /// ROS_mod (the analytic model on the measured motion and wind), the same average.
    pub mod_min: f64,
    pub mod_mean: f64,
    pub mod_max: f64,
    pub mod_minus_exp_mean: f64,
    pub mod_minus_exp_max_abs: f64,
    /// ROS_mod with the fitted constant updraft (`updraft_deg`) in place of the measured one, against ROS_exp;
    /// absent when no updraft was fitted.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fitted_updraft: Option<FittedUpdraftStats>,
    /// ROS_exp (the same average) per rotor state: stationary, then MPOG, each when the trial has any.
    pub by_rotor_state: Vec<RosStateStats>,
}

/// ROS_mod with the fitted constant updraft, 1 s moving average, and its difference from ROS_exp.
#[derive(Debug, Serialize)]
pub struct FittedUpdraftStats {
    pub mod_min: f64,
    pub mod_mean: f64,
    pub mod_max: f64,
    pub mod_minus_exp_mean: f64,
    pub mod_minus_exp_max_abs: f64,
}

/// ROS_exp over the samples of one rotor state.
#[derive(Debug, Serialize)]
pub struct RosStateStats {
    pub rotors: &'static str,
    pub samples: usize,
    pub min: f64,
    pub mean: f64,
    /// Fractions of the state's time with ROS_exp below 0.1 and below 0 (each sample weighted by the time
    /// halfway to its neighbours).
    pub time_below_0_1: f64,
    pub time_below_0: f64,
}

#[derive(Debug, Serialize)]
pub struct TrialSummary {
    pub trial: String,
    pub helicopter: String,
    /// The analysed span, s (loads' clock).
    pub span_s: [f64; 2],
    pub samples: usize,
    /// How the anemometer writes its direction: `signed`, `0_360`, or `either` (every value in [0°, 180°]); the
    /// direction is unwrapped before it is interpolated, so both give the same results.
    pub anemometer_direction_format: &'static str,
    pub mass_fit: Option<MassFit>,
    /// The mass the analysis used, kg, and where it came from: `fit` (the rotors-stationary samples) or
    /// `declared` (`[loading] mass_kg`, with no stationary sample).
    pub mass_kg: f64,
    pub mass_source: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub declared_mass_kg: Option<f64>,
    pub lift: Option<LiftStats>,
    /// Mean relative wind over the MPOG samples: horizontal speed (m/s) and direction from the nose (deg).
    pub mpog_wind_m_s: Option<f64>,
    pub mpog_wind_beta_deg: Option<f64>,
    /// The updraft angle that makes the Eq. (14) lift match the mean inferred lift, degrees.
    pub updraft_deg: Option<f64>,
    /// ROS_exp (1 s moving average) per axis.
    pub ros_exp: Vec<RosStats>,
    /// The lateral force per rotor state (stationary, then MPOG when there is any), 1 s moving averages.
    pub lateral: Vec<LateralStats>,
}

pub fn run_trial(file: &Path, out: Option<PathBuf>) -> Result<TrialSummary, HarnessError> {
    let (raw, text): (TrialFile, String) = crate::io::read_toml(file)?;
    let base = file.parent().unwrap_or(Path::new("."));
    let check = crate::io::Check { file, text: &text };
    let bad = |key: &str, message: String| check.bad(key, message);
    check.finite("mru.time_offset_s", raw.mru.time_offset_s)?;
    check.finite("anemometer.time_offset_s", raw.anemometer.time_offset_s)?;
    check.deck_point("mru.lever_arm_deck_m", raw.mru.lever_arm_deck_m)?;
    check.deck_point(
        "anemometer.lever_arm_deck_m",
        raw.anemometer.lever_arm_deck_m,
    )?;
    for (k, m) in raw.mpog.iter().enumerate() {
        if !(m.end_s > m.start_s) {
            return Err(bad(
                &format!("mpog[{k}].end_s"),
                format!("must exceed start_s = {} s (got {})", m.start_s, m.end_s),
            ));
        }
    }
    let rho = raw.air_density_kg_m3;
    if !(rho.is_finite() && rho > 0.0) {
        return Err(bad("air_density_kg_m3", format!("must be > 0 (got {rho})")));
    }
    let mut model = HelicopterModel::load(
        &base.join(&raw.helicopter),
        Some(&base.join(&raw.helicopter_params)),
    )?;
    let declared_mass = raw
        .loading
        .mass_kg
        .map(|m| check.in_range("loading.mass_kg", m, f64::MIN_POSITIVE, 1e6))
        .transpose()?;
    if let Some(cg) = raw.loading.cg_body_m {
        let cg = check.deck_point("loading.cg_body_m", cg)?;
        model = model
            .with_loading(model.mass, cg - model.p_cog_body)
            .map_err(|e| check.bad("loading.cg_body_m", e.to_string()))?;
    }
    let aero = model
        .aero
        .expect("a parameters file gives the force models");

    let loads_path = base.join(&raw.loads.file);
    let mut loads = read_table(
        &loads_path,
        &["time_s", "load_N_n", "load_P_n", "load_S_n"],
        4,
    )?;
    // The load cells' declared calibration: load = (reading − tare)·scale.
    let tare = raw.loads.tare_n.unwrap_or([0.0; 3]);
    let scale = raw.loads.scale.unwrap_or([1.0; 3]);
    for k in 0..3 {
        check.in_range(&format!("loads.tare_n[{k}]"), tare[k], -1e7, 1e7)?;
        check.in_range(&format!("loads.scale[{k}]"), scale[k], 1e-3, 1e3)?;
        for v in &mut loads.columns[k + 1] {
            *v = (*v - tare[k]) * scale[k];
        }
    }
    // Every channel within what its instrument can read (a wheel carries at most the weight of the heaviest type
    // the URDF check admits, 1e6 kg): past it a cell is a fault, and would make the analysis non-finite.
    for (k, name) in ["load_N_n", "load_P_n", "load_S_n"].into_iter().enumerate() {
        in_range(
            &loads,
            &loads_path,
            (k + 1, name),
            0.0..=1e7,
            "a wheel load, N, in [0, 1e7]",
        )?;
    }
    let mru_path = base.join(&raw.mru.file);
    let mru = read_table(
        &mru_path,
        &[
            "time_s", "f_x_m_s2", "f_y_m_s2", "f_z_m_s2", "p_deg_s", "q_deg_s", "r_deg_s",
        ],
        4,
    )?;
    for (k, name) in ["f_x_m_s2", "f_y_m_s2"].into_iter().enumerate() {
        let what = "a specific force, m/s², in [−50, 50] (5 g)";
        in_range(&mru, &mru_path, (k + 1, name), -50.0..=50.0, what)?;
    }
    // a_z = −f_z must press the helicopter onto the deck, or ROS divides by nothing.
    let what = "in [−50, −0.1] m/s²: the deck presses the helicopter down";
    in_range(&mru, &mru_path, (3, "f_z_m_s2"), -50.0..=-0.1, what)?;
    for (k, name) in ["p_deg_s", "q_deg_s", "r_deg_s"].into_iter().enumerate() {
        let what = "an angular rate, °/s, in [−360, 360]";
        in_range(&mru, &mru_path, (k + 4, name), -360.0..=360.0, what)?;
    }
    let wind_path = base.join(&raw.anemometer.file);
    let mut wind = read_table(&wind_path, &["time_s", "speed_m_s", "from_deg", "w_m_s"], 4)?;
    // The anemometer's unit: its speeds (horizontal and vertical) in m/s from here on.
    let unit = match raw.anemometer.speed_unit {
        SpeedUnit::MetresPerSecond => 1.0,
        SpeedUnit::Knots => 1852.0 / 3600.0,
    };
    for k in [1, 3] {
        wind.columns[k].iter_mut().for_each(|v| *v *= unit);
    }
    for (column, range, what) in [
        (
            (1, "speed_m_s"),
            0.0..=100.0,
            "a wind speed, m/s, in [0, 100]",
        ),
        (
            (2, "from_deg"),
            -360.0..=360.0,
            "a direction, °, in [−360, 360]",
        ),
        (
            (3, "w_m_s"),
            -50.0..=50.0,
            "a vertical wind, m/s, in [−50, 50]",
        ),
    ] {
        in_range(&wind, &wind_path, column, range, what)?;
    }
    let shift = |t: &[f64], off: f64| t.iter().map(|x| x + off).collect::<Vec<f64>>();
    let t_loads = loads.columns[0].clone();
    let t_mru = shift(&mru.columns[0], raw.mru.time_offset_s);
    let t_wind = shift(&wind.columns[0], raw.anemometer.time_offset_s);
    let Some((start, end)) = overlap(&[&t_loads, &t_mru, &t_wind]) else {
        return Err(bad(
            "loads, mru, anemometer",
            format!(
                "the channels do not overlap in time (loads {:.1}–{:.1} s, MRU {:.1}–{:.1} s, anemometer {:.1}–{:.1} s on the loads' clock)",
                t_loads[0], t_loads[t_loads.len() - 1], t_mru[0], t_mru[t_mru.len() - 1], t_wind[0], t_wind[t_wind.len() - 1]
            ),
        ));
    };
    let idx: Vec<usize> = (0..t_loads.len())
        .filter(|&i| t_loads[i] >= start && t_loads[i] <= end)
        .collect();
    let t: Vec<f64> = idx.iter().map(|&i| t_loads[i]).collect();
    if t.len() < 2 {
        return Err(bad(
            "loads",
            format!(
                "the channels' common span {start:.3}–{end:.3} s (on the loads' clock) holds {} wheel-load samples; the analysis needs at least 2",
                t.len()
            ),
        ));
    }
    let at = |tt: &[f64], col: &[f64]| linear_at(tt, col, &t);
    let f_mru: Vec<Vec<f64>> = (1..=3).map(|k| at(&t_mru, &mru.columns[k])).collect();
    let rates: Vec<Vec<f64>> = (4..=6)
        .map(|k| {
            at(&t_mru, &mru.columns[k])
                .iter()
                .map(|v| v.to_radians())
                .collect()
        })
        .collect();
    let direction_format = direction_format(&wind, &wind_path, raw.anemometer.direction_format)?;
    let speed = at(&t_wind, &wind.columns[1]);
    // Unwrapped first: interpolating across 359° → 1° (or 179° → −179°) as plain numbers would swing through 180°.
    let from = at(&t_wind, &unwrap_degrees(&wind.columns[2]));
    let r = Vector3::from(raw.mru.lever_arm_deck_m);
    let r_wind = Vector3::from(raw.anemometer.lever_arm_deck_m);
    let heading = raw.placement.heading_deg.to_radians();
    let n = t.len();
    let mut samples = Vec::with_capacity(n);
    let w_wind = at(&t_wind, &wind.columns[3]);
    // Per sample, body frame: specific force at the CoG, ω, α, relative air velocity at the CoG (for ROS_mod).
    let q_body_deck =
        nalgebra::UnitQuaternion::from_axis_angle(&Vector3::z_axis(), -heading).inverse();
    let mut motion: Vec<[Vector3<f64>; 4]> = Vec::with_capacity(n);
    for j in 0..n {
        let w = Vector3::new(rates[0][j], rates[1][j], rates[2][j]);
        let (a, b) = (j.saturating_sub(1), (j + 1).min(n - 1));
        let alpha = (Vector3::new(rates[0][b], rates[1][b], rates[2][b])
            - Vector3::new(rates[0][a], rates[1][a], rates[2][a]))
            / (t[b] - t[a]).max(f64::MIN_POSITIVE);
        // f_G = f_MRU − (a_G − a_MRU): the rigid-body transfer from the MRU to the CoG.
        let f = Vector3::new(f_mru[0][j], f_mru[1][j], f_mru[2][j])
            - point_acceleration(&Vector3::zeros(), &w, &alpha, &r);
        let from_bow = from[j].to_radians();
        let v_air_anemometer_deck = Vector3::new(
            speed[j] * from_bow.cos(),
            -speed[j] * from_bow.sin(),
            w_wind[j],
        );
        let v_air_deck = v_air_anemometer_deck - w.cross(&r_wind);
        motion.push([
            q_body_deck * f,
            q_body_deck * w,
            q_body_deck * alpha,
            q_body_deck * v_air_deck,
        ]);
        let i = idx[j];
        samples.push(TrialSample {
            t: t[j],
            loads: [
                loads.columns[1][i],
                loads.columns[2][i],
                loads.columns[3][i],
            ],
            a_z: -f.z,
            mpog: raw.mpog.iter().any(|m| t[j] >= m.start_s && t[j] < m.end_s),
        });
    }
    let mass_fit = fit_mass(&samples);
    // Loads that carry no weight (all zero, say) fit no mass, and every ROS_exp would divide by it.
    if let Some(fit) = mass_fit.filter(|f| !(f.mass_kg.is_finite() && f.mass_kg > 0.0)) {
        return Err(HarnessError::Scenario {
            file: loads_path.clone(),
            message: format!(
                "the wheel loads of the {} rotors-stationary samples fit a mass of {} kg: they carry no weight \
                 (check the load columns and their unit, N)",
                fit.samples, fit.mass_kg
            ),
        });
    }
    // The fit when there are rotors-stationary samples; else the declared mass; never silently the URDF's.
    let (mass, mass_source) = match (mass_fit, declared_mass) {
        (Some(fit), _) => (fit.mass_kg, "fit"),
        (None, Some(m)) => (m, "declared"),
        (None, None) => {
            return Err(check.bad(
                "loading.mass_kg",
                "no rotors-stationary sample to fit the mass from (every sample is in an [[mpog]] interval): \
                 declare the trial's mass, [loading] mass_kg"
                    .into(),
            ))
        }
    };
    let model = model
        .with_loading(mass, Vector3::zeros())
        .map_err(|e| check.bad("loading.mass_kg", e.to_string()))?;
    let lift = lift_stats(&inferred_lift(&samples, mass));
    // Mean relative wind at the CoG over the MPOG samples (vector mean of the horizontal air velocity), body frame.
    let mpog_idx: Vec<usize> = (0..n).filter(|&j| samples[j].mpog).collect();
    let (mut mean_u, mut mean_beta, mut updraft) = (None, None, None);
    if !mpog_idx.is_empty() {
        let sum: Vector3<f64> = mpog_idx.iter().map(|&j| motion[j][3]).sum();
        let v = sum / mpog_idx.len() as f64;
        // v_air_body = U·(cos β, −sin β, ·).
        let (u, beta) = (v.x.hypot(v.y), (-v.y).atan2(v.x));
        mean_u = Some(u);
        mean_beta = Some(beta.to_degrees());
        updraft = lift
            .and_then(|l| updraft_for_lift(&aero, u, beta, l.mean_n))
            .map(f64::to_degrees);
    }
    let g = model.geometry();
    let axes = ["NS", "NP", "PS"];
    let mut ros_series: Vec<Vec<f64>> = (0..3).map(|_| Vec::with_capacity(n)).collect();
    for s in &samples {
        let r = ros_exp(g, s.loads, mass, s.a_z);
        for k in 0..3 {
            ros_series[k].push(r[k].unwrap_or(f64::NAN));
        }
    }
    let window = {
        let dt = (t[n - 1] - t[0]) / (n as f64 - 1.0).max(1.0);
        ((1.0 / dt).round() as usize) | 1
    };
    let ros_avg: Vec<Vec<f64>> = ros_series
        .iter()
        .map(|s| moving_average(s, window))
        .collect();
    // ROS_mod and FLAT_mod: the analytic model on the measured motion and wind (the lift model without its
    // fluctuation); FLAT_exp from the measured loads.
    let mut mod_series: Vec<Vec<f64>> = (0..3).map(|_| Vec::with_capacity(n)).collect();
    // And ROS_mod with the fitted constant updraft in place of the measured one (section 7.1.6 used the fitted
    // angle: the deck-edge anemometer read 23°).
    let mut fitted_series: Vec<Vec<f64>> = (0..3).map(|_| Vec::with_capacity(n)).collect();
    let (mut flat_exp, mut flat_mod) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for (s, [f, w, alpha, v]) in samples.iter().zip(&motion) {
        let m = model_at(&model, mass, f, w, alpha, v, s.mpog, rho);
        for (k, series) in mod_series.iter_mut().enumerate() {
            series.push(m.map_or(f64::NAN, |m| m.ros[k]));
        }
        if let Some(theta_u) = updraft {
            let v_fitted = Vector3::new(v.x, v.y, v.x.hypot(v.y) * theta_u.to_radians().tan());
            let m = model_at(&model, mass, f, w, alpha, &v_fitted, s.mpog, rho);
            for (k, series) in fitted_series.iter_mut().enumerate() {
                series.push(m.map_or(f64::NAN, |m| m.ros[k]));
            }
        }
        flat_exp.push(lateral_force_equivalent(g, s.loads, mass, s.a_z));
        flat_mod.push(m.map_or(f64::NAN, |m| {
            lateral_force_equivalent(g, m.reactions, mass, s.a_z)
        }));
    }
    let (flat_exp, flat_mod) = (
        moving_average(&flat_exp, window),
        moving_average(&flat_mod, window),
    );
    let lift_avg = moving_average(
        &samples.iter().map(|s| s.lift(mass)).collect::<Vec<_>>(),
        window,
    );
    let lateral = [false, true]
        .into_iter()
        .filter_map(|mpog| lateral_stats(&samples, &flat_exp, &flat_mod, &lift_avg, mpog))
        .collect();
    let mod_avg: Vec<Vec<f64>> = mod_series
        .iter()
        .map(|s| moving_average(s, window))
        .collect();
    let fitted_avg: Vec<Vec<f64>> = fitted_series
        .iter()
        .map(|s| moving_average(s, window))
        .collect();
    let ros_stats = axes
        .iter()
        .zip(&ros_avg)
        .zip(&mod_avg)
        .enumerate()
        .map(|(k, ((axis, s), m))| {
            let stats = |v: &[f64]| {
                (
                    v.iter().copied().fold(f64::INFINITY, f64::min),
                    v.iter().sum::<f64>() / v.len() as f64,
                    v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                )
            };
            let (min, mean, max) = stats(s);
            let (mod_min, mod_mean, mod_max) = stats(m);
            let diff: Vec<f64> = m.iter().zip(s).map(|(a, b)| a - b).collect();
            RosStats {
                axis,
                min,
                mean,
                max,
                mod_min,
                mod_mean,
                mod_max,
                mod_minus_exp_mean: diff.iter().sum::<f64>() / diff.len() as f64,
                mod_minus_exp_max_abs: diff.iter().map(|d| d.abs()).fold(0.0, f64::max),
                fitted_updraft: fitted_avg.get(k).map(|f| {
                    let (min, mean, max) = stats(f);
                    let diff: Vec<f64> = f.iter().zip(s).map(|(a, b)| a - b).collect();
                    FittedUpdraftStats {
                        mod_min: min,
                        mod_mean: mean,
                        mod_max: max,
                        mod_minus_exp_mean: diff.iter().sum::<f64>() / diff.len() as f64,
                        mod_minus_exp_max_abs: diff.iter().map(|d| d.abs()).fold(0.0, f64::max),
                    }
                }),
                by_rotor_state: [("stationary", false), ("mpog", true)]
                    .into_iter()
                    .filter_map(|(rotors, mpog)| {
                        state_stats(rotors, &samples, s, |x| x.mpog == mpog)
                    })
                    .collect(),
            }
        })
        .collect();
    let name = file
        .file_stem()
        .map_or("trial".into(), |s| s.to_string_lossy().into_owned());
    let out_dir = out.unwrap_or_else(|| PathBuf::from("out").join(&name));
    let summary = TrialSummary {
        trial: name,
        helicopter: model.name.clone(),
        span_s: [start, end],
        samples: n,
        anemometer_direction_format: direction_format,
        mass_fit,
        mass_kg: mass,
        mass_source,
        declared_mass_kg: declared_mass,
        lift,
        mpog_wind_m_s: mean_u,
        mpog_wind_beta_deg: mean_beta,
        updraft_deg: updraft,
        ros_exp: ros_stats,
        lateral,
    };
    let json = serde_json::to_string_pretty(&summary).expect("serialises");
    write_atomic(&out_dir.join("trial_summary.json"), json.as_bytes())?;
    let series = TrialSeries {
        name: summary.trial.clone(),
        mass_kg: mass,
        samples: &samples,
        ros_exp: &ros_avg,
        ros_mod: &mod_avg,
        flat_exp: &flat_exp,
        flat_mod: &flat_mod,
    };
    write_atomic_with(&out_dir.join("trial.csv"), |w| series.write_csv(w))?;
    super::plots::write_all(&out_dir.join("plots"), &series)?;
    crate::recording::write_trial(&out_dir.join("recording.rrd"), &series, &text)?;
    Ok(summary)
}

/// The first cell of column `(k, name)` of `table` (read from `path`) outside `range`, as an error at its line and
/// column.
fn in_range(
    table: &helistab_models::Table,
    path: &Path,
    (k, name): (usize, &str),
    range: std::ops::RangeInclusive<f64>,
    what: &str,
) -> Result<(), HarnessError> {
    match table.columns[k].iter().position(|v| !range.contains(v)) {
        None => Ok(()),
        Some(i) => Err(helistab_models::ModelError::Csv {
            file: path.to_path_buf(),
            line: table.lines[i],
            column: name.to_string(),
            message: format!("must be {what} (got {})", table.columns[k][i]),
        }
        .into()),
    }
}

/// The anemometer's direction format: the declared one, every value checked against it, or the one its values
/// show; an error at the first value that breaks it.
fn direction_format(
    wind: &helistab_models::Table,
    path: &Path,
    declared: Option<DirectionFormatFile>,
) -> Result<&'static str, HarnessError> {
    let declared = declared.map(|d| match d {
        DirectionFormatFile::Signed => DirectionFormat::Signed,
        DirectionFormatFile::ZeroTo360 => DirectionFormat::ZeroTo360,
    });
    match DirectionFormat::check(&wind.columns[2], declared) {
        Ok(f) => Ok(f.map_or("either", DirectionFormat::name)),
        Err((i, why)) => Err(helistab_models::ModelError::Csv {
            file: path.to_path_buf(),
            line: wind.lines[i],
            column: "from_deg".into(),
            message: if declared.is_some() {
                why
            } else {
                format!("{why} (declare anemometer.direction_format)")
            },
        }
        .into()),
    }
}

/// ROS_exp `ros` (one per sample of `samples`) over the samples `in_state` picks, with each sample weighted by the
/// time halfway to its neighbours; none when it picks none.
fn state_stats(
    rotors: &'static str,
    samples: &[TrialSample],
    ros: &[f64],
    in_state: impl Fn(&TrialSample) -> bool,
) -> Option<RosStateStats> {
    let n = samples.len();
    let weight = |k: usize| {
        let before = if k > 0 {
            samples[k].t - samples[k - 1].t
        } else {
            0.0
        };
        let after = if k + 1 < n {
            samples[k + 1].t - samples[k].t
        } else {
            0.0
        };
        0.5 * (before + after)
    };
    let picked: Vec<usize> = (0..n).filter(|&k| in_state(&samples[k])).collect();
    if picked.is_empty() {
        return None;
    }
    let total: f64 = picked.iter().map(|&k| weight(k)).sum();
    let below = |x: f64| {
        picked
            .iter()
            .filter(|&&k| ros[k] < x)
            .map(|&k| weight(k))
            .sum::<f64>()
            / total
    };
    Some(RosStateStats {
        rotors,
        samples: picked.len(),
        min: picked.iter().map(|&k| ros[k]).fold(f64::INFINITY, f64::min),
        mean: picked.iter().map(|&k| ros[k] * weight(k)).sum::<f64>() / total,
        time_below_0_1: below(0.1),
        time_below_0: below(0.0),
    })
}
