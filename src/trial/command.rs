//! `helistab trial TRIAL.toml [--out DIR]`: a field trial's records through the analyses of [`super::analysis`].
//! What each instrument's conventions mean for its channels is in `docs/trial-conventions.md`.
//!
//! The trial file ([`super::trial_file`]), key by key, is in `docs/trial-conventions.md`.
//!
//! ## Alignment (explicit)
//! Each channel's times are shifted by its offset; only the span all three cover is analysed (an error if they do
//! not overlap); the MRU and the anemometer are interpolated linearly at the loads' sample times
//! ([`super::motion`]). Within the span, only the samples inside a stationary or MPOG interval are analysed; each
//! contiguous run of them is a segment, and no moving average reaches across two.
//!
//! ## Outputs (`out/<trial>/`)
//! - `trial_summary.json` ([`super::summary`]): the estimates with their standard errors ([`super::uncertainty`]),
//!   the zero-load readings and the alignment diagnostics ([`super::diagnostics`]).
//! - `trial.csv`: t, FZT_exp, FGZ_mod, LIFT_exp (raw); ROS_exp and ROS_mod per axis, FLAT_exp, FLAT_mod (1 s
//!   moving averages); mpog. Analysed samples only.
//! - `plots/*.svg` ([`super::plots`]) and `recording.rrd`, written last: the summary and the CSV are on disk before
//!   either starts.

use super::analysis::{
    difference, fit_mass, inferred_lift, lateral_force_equivalent, lift_stats, median_step,
    min_mean_max, model_at, moving_average_in, ros_exp, time_weights, TrialSample,
};
use super::diagnostics::{alignment, zero_load_readings};
use super::estimates::{updraft_over, Analysed, BodyMotion, Replicate};
use super::intervals::Intervals;
use super::loads::read_loads;
use super::motion::{air_at_anemometer, air_at_cog, deck_motion_at};
use super::resample::overlap;
use super::series::TrialSeries;
use super::ship::wind_frame;
use super::steadiness::mpog_drifts;
use super::summary::{FittedUpdraftStats, RosStats, TrialSummary, Uncertainty};
use super::trial_file::{IntervalState, TrialFile, WindReference};
use super::uncertainty::{standard_error, REPLICATES, SEED};
use crate::error::HarnessError;
use crate::instruments::{read_anemometer, read_mru};
use crate::io::{write_atomic, write_atomic_with};
use helistab_models::HelicopterModel;
use nalgebra::Vector3;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// The least time a rotor state's samples must span for its estimates: the block bootstrap needs blocks, and an
/// updraft fitted to a fraction of a second is the lift's noise.
pub const MIN_STATE_S: f64 = 10.0;

pub fn run_trial(file: &Path, out: Option<PathBuf>) -> Result<TrialSummary, HarnessError> {
    let (mut raw, text): (TrialFile, String) = crate::io::read_toml(file)?;
    let base = file.parent().unwrap_or(Path::new("."));
    let check = crate::io::Check { file, text: &text };
    let bad = |key: &str, message: String| check.bad(key, message);
    if raw.mpog.is_some() {
        return Err(bad(
            "mpog",
            "`[[mpog]]` is replaced by `[[interval]] start_s, end_s, state = \"mpog\"`: declare the stationary \
             and excluded intervals too, since samples outside every interval are not analysed"
                .into(),
        ));
    }
    let intervals = Intervals::checked(std::mem::take(&mut raw.interval), &check)?;
    check.finite("mru.time_offset_s", raw.mru.time_offset_s)?;
    check.finite("anemometer.time_offset_s", raw.anemometer.time_offset_s)?;
    let r_mru_cog_deck = raw
        .mru
        .lever_arm()
        .deck("mru", Some(raw.mru.axes), &check)?;
    let r_anemometer_cog_deck = raw
        .anemometer
        .lever_arm()
        .deck("anemometer", None, &check)?;
    let rho = raw.air_density_kg_m3;
    if !(rho.is_finite() && rho > 0.0) {
        return Err(bad("air_density_kg_m3", format!("must be > 0 (got {rho})")));
    }
    let gravity = check.in_range("gravity_m_s2", raw.gravity_m_s2, 9.7, 9.9)?;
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
    let loads = read_loads(&loads_path, &raw.loads, &check)?;
    let mru = read_mru(&base.join(&raw.mru.file), &raw.mru, gravity, &check)?;
    let wind_path = base.join(&raw.anemometer.file);
    let wind = read_anemometer(&wind_path, &raw.anemometer, &check)?;
    let wind_frame = wind_frame(&raw, &mru, &wind, &r_anemometer_cog_deck, &check)?;
    let Some((start, end)) = overlap(&[&loads.t, &mru.t, &wind.t]) else {
        let span = |t: &[f64]| format!("{:.1}–{:.1} s", t[0], t[t.len() - 1]);
        return Err(bad(
            "loads, mru, anemometer",
            format!(
                "the channels do not overlap in time (loads {}, MRU {}, anemometer {} on the loads' clock)",
                span(&loads.t),
                span(&mru.t),
                span(&wind.t)
            ),
        ));
    };
    let in_span: Vec<usize> = (0..loads.t.len())
        .filter(|&i| loads.t[i] >= start && loads.t[i] <= end)
        .collect();
    let t_span: Vec<f64> = in_span.iter().map(|&i| loads.t[i]).collect();
    let motion_span = deck_motion_at(&mru, &r_mru_cog_deck, &t_span, 0.0);
    let (v_air_anemometer_deck, height_factor) = air_at_anemometer(&wind, &wind_frame.frame());
    let v_air_cog_deck = air_at_cog(
        &wind,
        &v_air_anemometer_deck,
        &r_anemometer_cog_deck,
        &t_span,
        &motion_span,
    );

    // The analysed samples: inside a stationary or MPOG interval. Body frame for the model.
    let heading = raw.placement.heading_deg.to_radians();
    let q_body_deck =
        nalgebra::UnitQuaternion::from_axis_angle(&Vector3::z_axis(), -heading).inverse();
    let (samples, motion, segments) = analysed_samples(
        &loads,
        &in_span,
        &intervals,
        &motion_span,
        &v_air_cog_deck,
        &q_body_deck,
    );
    let n = samples.len();
    if n < 2 {
        return Err(bad(
            "interval",
            format!(
                "the channels' common span {start:.3}–{end:.3} s (on the loads' clock) holds {n} wheel-load samples \
                 inside a stationary or MPOG interval; the analysis needs at least 2"
            ),
        ));
    }
    let state_idx =
        |mpog: bool| -> Vec<usize> { (0..n).filter(|&j| samples[j].mpog == mpog).collect() };
    let (mut still, mut turning) = (state_idx(false), state_idx(true));
    // 1 s of samples, from the median step: the span's mean step counts the excluded periods' gaps.
    let dt_median = median_step(&samples);
    let mut short_states = Vec::new();
    for (name, idx) in [("rotors-stationary", &mut still), ("MPOG", &mut turning)] {
        let span_s = idx.len() as f64 * dt_median;
        if !idx.is_empty() && span_s < MIN_STATE_S {
            short_states.push(format!(
                "the {name} samples span {span_s:.2} s, under the {MIN_STATE_S} s an estimate needs: no {name} \
                 estimates are given"
            ));
            idx.clear();
        }
    }
    let mass_fit = fit_mass(still.iter().map(|&j| &samples[j]));
    // Loads that carry no weight (all zero, say) fit no mass, and every ROS_exp would divide by it.
    if let Some(fit) = mass_fit
        .as_ref()
        .filter(|f| !(f.mass_kg.is_finite() && f.mass_kg > 0.0))
    {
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
    let (mass, mass_source) = match (&mass_fit, declared_mass) {
        (Some(fit), _) => (fit.mass_kg, "fit"),
        (None, Some(m)) => (m, "declared"),
        (None, None) => {
            return Err(check.bad(
                "loading.mass_kg",
                "no rotors-stationary samples to fit the mass from (a stationary interval needs 10 s of them): \
                 declare the trial's mass, [loading] mass_kg"
                    .into(),
            ))
        }
    };
    let model = model
        .with_loading(mass, Vector3::zeros())
        .map_err(|e| check.bad("loading.mass_kg", e.to_string()))?;
    let lift = lift_stats(&inferred_lift(turning.iter().map(|&j| &samples[j]), mass));
    let updraft = lift.and_then(|l| updraft_over(&aero, &motion, &turning, l.mean_n));
    let g = model.geometry();
    let axes = ["NS", "NP", "PS"];
    let window = ((1.0 / dt_median).round() as usize) | 1;
    let average = |v: &[f64]| moving_average_in(v, window, &segments);
    let ros_raw: Vec<[f64; 3]> = samples
        .iter()
        .map(|s| ros_exp(g, s.loads, mass, s.a_z).map(|r| r.unwrap_or(f64::NAN)))
        .collect();
    let ros_avg: Vec<Vec<f64>> = (0..3)
        .map(|k| average(&ros_raw.iter().map(|r| r[k]).collect::<Vec<_>>()))
        .collect();
    // ROS_mod and FLAT_mod: the analytic model on the measured motion and wind (the lift model without its
    // fluctuation); FLAT_exp from the measured loads. And ROS_mod with the fitted constant updraft in place of the
    // measured one (section 7.1.6 used the fitted angle: the deck-edge anemometer read 23°).
    let mut mod_series: Vec<Vec<f64>> = (0..3).map(|_| Vec::with_capacity(n)).collect();
    let mut fitted_series: Vec<Vec<f64>> = vec![Vec::new(); 3];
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
    let (flat_exp, flat_mod) = (average(&flat_exp), average(&flat_mod));
    let lift_avg = average(&samples.iter().map(|s| s.lift(mass)).collect::<Vec<_>>());
    let mod_avg: Vec<Vec<f64>> = mod_series.iter().map(|s| average(s)).collect();
    let fitted_avg: Vec<Vec<f64>> = fitted_series
        .iter()
        .filter(|s| !s.is_empty())
        .map(|s| average(s))
        .collect();
    let analysed = Analysed {
        samples: &samples,
        motion: &motion,
        states: [still, turning],
        ros_exp: &ros_avg,
        flat_exp: &flat_exp,
        flat_mod: &flat_mod,
        lift: &lift_avg,
        weights: time_weights(&samples, &segments),
        aero: &aero,
    };
    let (mean_u, mean_beta) = analysed.mean_wind(&analysed.states[1]).unzip();
    let blocks = analysed.block_lengths(mass);
    let reps = analysed.replicates(mass_fit.is_some(), mass, blocks);
    let se = |f: &dyn Fn(&Replicate) -> f64| standard_error(reps.iter().map(f));
    let mass_fit = mass_fit.map(|mut fit| {
        fit.std_error_kg = se(&|r| r.mass);
        fit
    });
    let lift = lift.map(|mut l| {
        l.mean_se_n = se(&|r| r.lift_mean);
        l.fluctuation_2sigma_se = se(&|r| r.lift_fluctuation);
        l
    });
    let lateral: Vec<_> = (0..2)
        .filter_map(|s| {
            analysed.lateral(s, &analysed.states[s]).map(|mut l| {
                l.residual_mean_se_n = se(&|r| r.lateral[s]);
                l
            })
        })
        .collect();
    let ros_stats = axes
        .iter()
        .enumerate()
        .map(|(k, axis)| {
            let (e, m) = (&ros_avg[k], &mod_avg[k]);
            let (min, mean, max) = min_mean_max(e);
            let (mod_min, mod_mean, mod_max) = min_mean_max(m);
            let (mod_minus_exp_mean, mod_minus_exp_max_abs) = difference(m, e);
            RosStats {
                axis,
                min,
                mean,
                max,
                mod_min,
                mod_mean,
                mod_max,
                mod_minus_exp_mean,
                mod_minus_exp_max_abs,
                fitted_updraft: fitted_avg.get(k).map(|f| {
                    let (mod_min, mod_mean, mod_max) = min_mean_max(f);
                    let (mod_minus_exp_mean, mod_minus_exp_max_abs) = difference(f, e);
                    FittedUpdraftStats {
                        mod_min,
                        mod_mean,
                        mod_max,
                        mod_minus_exp_mean,
                        mod_minus_exp_max_abs,
                    }
                }),
                by_rotor_state: (0..2)
                    .filter_map(|s| {
                        let mut st = analysed.ros_state(s, &analysed.states[s], k, 1.0)?;
                        st.min_se = se(&|r| r.ros[k][s][0]);
                        st.mean_se = se(&|r| r.ros[k][s][1]);
                        st.time_below_0_1_se = se(&|r| r.ros[k][s][2]);
                        st.time_below_0_se = se(&|r| r.ros[k][s][3]);
                        Some(st)
                    })
                    .collect(),
            }
        })
        .collect();
    let mut alignment = alignment(
        &samples,
        &segments,
        &analysed.states[0],
        mass_fit.as_ref().map(|f| f.residual_rms_n),
        &lateral,
        mass * gravity,
        (&mru, &r_mru_cog_deck, raw.mru.time_offset_s, (start, end)),
    );
    let mpog_drift = updraft.map_or_else(Vec::new, |theta_u| {
        mpog_drifts(&samples, &motion, &segments, &aero, mass, theta_u)
    });
    alignment.warnings.extend(short_states);
    alignment.warnings.extend(
        mpog_drift
            .iter()
            .filter(|d| d.exceeded())
            .map(|d| d.warning()),
    );
    for w in &alignment.warnings {
        eprintln!("warning: {w}");
    }
    let name = file
        .file_stem()
        .map_or("trial".into(), |s| s.to_string_lossy().into_owned());
    let out_dir = out.unwrap_or_else(|| PathBuf::from("out").join(&name));
    let summary = TrialSummary {
        trial: name,
        helicopter: model.name.clone(),
        span_s: [start, end],
        samples: n,
        samples_excluded: t_span.len() - n,
        anemometer_direction_format: wind.format,
        anemometer_reference: match raw.anemometer.reference {
            WindReference::Relative => "relative",
            WindReference::True => "true",
        },
        anemometer_height_factor: height_factor,
        mass_fit,
        mass_kg: mass,
        mass_source,
        declared_mass_kg: declared_mass,
        lift,
        mpog_wind_m_s: mean_u,
        mpog_wind_beta_deg: mean_beta,
        updraft_deg: updraft,
        updraft_se_deg: updraft.and(se(&|r| r.updraft_deg)),
        ros_exp: ros_stats,
        lateral,
        zero_load_readings: zero_load_readings(&loads),
        alignment,
        mpog_drift,
        uncertainty: Uncertainty {
            method: "circular block bootstrap per rotor state, block length by Politis & White (2004)",
            replicates: REPLICATES,
            seed: SEED,
            block_s: blocks.map(|b| b.map(|b| b as f64 * dt_median)),
            note: "every estimate is recomputed on each replicate, the mass included; FLAT_mod is held at the \
                   fitted mass (its effect on the lateral residual is through CGY/CGZ, ≈ 2 % of the mass's)",
        },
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

/// The samples of the span (`in_span`, indices into `loads`) inside a stationary or MPOG interval, each with the
/// deck's motion and the air at the CoG in body axes (f, ω, α, v_air), and the segments they fall into: a new one
/// where the record skips samples or the rotor state changes.
fn analysed_samples(
    loads: &super::loads::Loads,
    in_span: &[usize],
    intervals: &Intervals,
    motion_span: &[super::motion::DeckMotionAt],
    v_air_cog_deck: &[Vector3<f64>],
    q_body_deck: &nalgebra::UnitQuaternion<f64>,
) -> (Vec<TrialSample>, Vec<BodyMotion>, Vec<Range<usize>>) {
    let mut samples = Vec::with_capacity(in_span.len());
    let mut motion = Vec::with_capacity(in_span.len());
    let mut segments: Vec<Range<usize>> = Vec::new();
    let mut previous: Option<(usize, bool)> = None;
    for (j, &i) in in_span.iter().enumerate() {
        let mpog = match intervals.at(loads.t[i]) {
            Some(IntervalState::Stationary) => false,
            Some(IntervalState::Mpog) => true,
            Some(IntervalState::Exclude) | None => continue,
        };
        let m = &motion_span[j];
        if previous != Some((j.wrapping_sub(1), mpog)) {
            segments.push(samples.len()..samples.len());
        }
        previous = Some((j, mpog));
        segments.last_mut().expect("pushed").end += 1;
        motion.push([
            q_body_deck * m.f_cog_deck,
            q_body_deck * m.w_deck,
            q_body_deck * m.alpha_deck,
            q_body_deck * v_air_cog_deck[j],
        ]);
        samples.push(TrialSample {
            t: loads.t[i],
            loads: [0, 1, 2].map(|k| loads.newtons[k][i]),
            a_z: -m.f_cog_deck.z,
            mpog,
        });
    }
    (samples, motion, segments)
}
