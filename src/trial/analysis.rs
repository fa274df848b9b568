//! The analyses of a trial, on samples already aligned to one clock.
//!
//! - **ROS_exp** per tipping axis from the measured loads: Eq. (16) and its P–S analogue,
//!   ROS = F_RC·d_C / (m·a_z·d_G), with the modelled a_z (as the paper did); read through a 1 s
//!   [`moving_average`], since the nose-wheel load cell's noise alone moves ROS_PS by noise/(m·a_z·d_G/d_N).
//! - **FGZ_mod = m·a_z** (the effective weight from the deck motion) against **FZT_exp = Σ F_R**; over the
//!   rotors-stationary intervals the mass that reconciles them in least squares, m̂ = Σ FZT·a_z / Σ a_z², with its
//!   sensitivity to a load-cell offset or scale (section 7.1.2 adjusted it by hand).
//! - **LIFT_exp = FGZ_mod − FZT_exp = m̂·a_z − Σ F_R** over the MPOG intervals (the lift unloads the wheels) (section 7.1.3, Fig. 9): its mean and fluctuation. It is
//!   the deck-normal component of the lift, which for a mast tilted by γ is L·cos γ (to 0.4 % at 5°).
//! - **FLAT_exp**, the lateral force at the CoG equivalent to the roll moment the main wheels resist (section 7.1.5,
//!   Figs. 11–13), from the S − P load difference; **FLAT_mod** the same from the modelled reactions (deck motion,
//!   fuselage drag, the rotor models), and their residual: [`lateral_force_equivalent`].
//! - The **updraft angle θ_u** that makes the Eq. (14) lift at the mean wind equal the mean LIFT_exp (Fig. 10), by
//!   bisection on the type's lift model.

use helistab_analytic::ros_from_reactions;
use helistab_analytic::{normal_reactions_unchecked, Reactions};
use helistab_analytic::{Geometry, TipAxis, Wheel};
use helistab_models::forces::disc_incidence::disc_angle_of_attack;
use helistab_models::forces::relative_wind::RelativeWind;
use helistab_models::AeroModel;
use nalgebra::Vector3;
use serde::Serialize;
use std::ops::Range;

/// One aligned instant of a trial.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrialSample {
    pub t: f64,
    /// Measured vertical wheel loads N, P, S, N.
    pub loads: [f64; 3],
    /// Modelled deck-normal specific force at the CoG (from the MRU), m/s².
    pub a_z: f64,
    /// Rotors at MPOG during this sample.
    pub mpog: bool,
}

impl TrialSample {
    /// FZT_exp, N.
    pub fn total_load(&self) -> f64 {
        self.loads.iter().sum()
    }

    /// LIFT_exp = FGZ_mod − FZT_exp = m·a_z − Σ F_R for a mass `mass` (kg), N: the deck-normal load the wheels do
    /// not carry (the rotor lift when the rotors turn).
    pub fn lift(&self, mass: f64) -> f64 {
        mass * self.a_z - self.total_load()
    }
}

/// The least-squares mass.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MassFit {
    pub mass_kg: f64,
    /// Standard error from the block bootstrap (it respects the records' autocorrelation), kg.
    pub std_error_kg: Option<f64>,
    /// The least-squares formula's standard error, which takes the residuals as independent, kg: beside the
    /// bootstrap's, it shows how far the autocorrelation reaches.
    pub iid_std_error_kg: f64,
    /// RMS of FZT_exp − m̂·a_z, N.
    pub residual_rms_n: f64,
    pub samples: usize,
    /// How a load-cell error moves the fitted mass, per cell N, P, S: kg per newton of zero offset
    /// (Σa_z/Σa_z², the same for every cell) and kg per 1 % of scale (0.01·ΣF_i·a_z/Σa_z²).
    pub kg_per_n_offset: [f64; 3],
    pub kg_per_percent_scale: [f64; 3],
}

/// Fits m in FZT = m·a_z over the rotors-stationary samples `still`; `None` without at least two of them.
pub fn fit_mass<'a>(still: impl Iterator<Item = &'a TrialSample> + Clone) -> Option<MassFit> {
    let n = still.clone().count();
    if n < 2 {
        return None;
    }
    let saa: f64 = still.clone().map(|s| s.a_z * s.a_z).sum();
    let sa: f64 = still.clone().map(|s| s.a_z).sum();
    let sfa: f64 = still.clone().map(|s| s.total_load() * s.a_z).sum();
    let m = sfa / saa;
    let rss: f64 = still
        .clone()
        .map(|s| (s.total_load() - m * s.a_z).powi(2))
        .sum();
    let per_cell = |k: usize| still.clone().map(|s| s.loads[k] * s.a_z).sum::<f64>();
    Some(MassFit {
        mass_kg: m,
        std_error_kg: None,
        iid_std_error_kg: (rss / (n as f64 - 1.0) / saa).sqrt(),
        residual_rms_n: (rss / n as f64).sqrt(),
        samples: n,
        kg_per_n_offset: [sa / saa; 3],
        kg_per_percent_scale: [0, 1, 2].map(|k| 0.01 * per_cell(k) / saa),
    })
}

/// Statistics of the inferred lift over the MPOG samples.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LiftStats {
    pub mean_n: f64,
    /// The mean's standard error (block bootstrap), N.
    pub mean_se_n: Option<f64>,
    pub std_n: f64,
    pub min_n: f64,
    pub max_n: f64,
    /// ±2σ as a fraction of the mean (the paper's "±20 %").
    pub fluctuation_2sigma: f64,
    /// Its standard error (block bootstrap), –.
    pub fluctuation_2sigma_se: Option<f64>,
    pub samples: usize,
}

/// LIFT_exp = m·a_z − FZT_exp at each of the MPOG samples `mpog`: (t, lift N).
pub fn inferred_lift<'a>(
    mpog: impl Iterator<Item = &'a TrialSample>,
    mass: f64,
) -> Vec<(f64, f64)> {
    mpog.map(|s| (s.t, s.lift(mass))).collect()
}

pub fn lift_stats(lift: &[(f64, f64)]) -> Option<LiftStats> {
    if lift.len() < 2 {
        return None;
    }
    let n = lift.len() as f64;
    let mean = lift.iter().map(|l| l.1).sum::<f64>() / n;
    let std = (lift.iter().map(|l| (l.1 - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    Some(LiftStats {
        mean_n: mean,
        mean_se_n: None,
        std_n: std,
        min_n: lift.iter().map(|l| l.1).fold(f64::INFINITY, f64::min),
        max_n: lift.iter().map(|l| l.1).fold(f64::NEG_INFINITY, f64::max),
        fluctuation_2sigma: 2.0 * std / mean,
        fluctuation_2sigma_se: None,
        samples: lift.len(),
    })
}

/// ROS_exp of the three tipping axes (NS, NP, PS) from measured loads (Eq. 16).
pub fn ros_exp(geometry: &Geometry, loads: [f64; 3], mass: f64, a_z: f64) -> [Option<f64>; 3] {
    let r = Reactions { f_r: loads };
    TipAxis::ALL.map(|axis| ros_from_reactions(geometry, &r, mass, a_z, axis).ok())
}

/// The updraft angle θ_u (rad) for which the type's Eq. (14) lift, at the mean horizontal wind `u` (m/s) from the
/// relative direction `beta` (rad), equals `lift_n` along the mast (the deck-normal lift divided by the mast's
/// cos γ). Bisection on [−30°, 30°]; `None` when no angle there gives that lift.
pub fn updraft_for_lift(aero: &AeroModel, u: f64, beta: f64, lift_normal_n: f64) -> Option<f64> {
    let h = RelativeWind::v_air_body_of(u, beta);
    let lift_at = |theta_u: f64| model_lift_normal(aero, &h, theta_u) - lift_normal_n;
    let (mut lo, mut hi) = (-30f64.to_radians(), 30f64.to_radians());
    let (flo, fhi) = (lift_at(lo), lift_at(hi));
    if flo * fhi > 0.0 {
        return None;
    }
    let increasing = fhi > flo;
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if (lift_at(mid) > 0.0) == increasing {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// The type's Eq. (14) MPOG lift normal to the deck (N, the mast's lift times its cos γ) in the horizontal air
/// velocity of `v_air_body` (body axes, m/s; its z replaced) under the updraft angle `theta_u` (rad).
pub fn model_lift_normal(aero: &AeroModel, v_air_body: &Vector3<f64>, theta_u: f64) -> f64 {
    let u = v_air_body.x.hypot(v_air_body.y);
    let wind = RelativeWind::from_body(Vector3::new(v_air_body.x, v_air_body.y, u * theta_u.tan()));
    aero.lift
        .lift(u, disc_angle_of_attack(&wind, &aero.n_mast_body))
        * aero.n_mast_body.z
}

/// Pearson's correlation coefficient of two equally long series; `None` when either is constant or they are shorter
/// than two samples.
pub fn correlation(a: &[f64], b: &[f64]) -> Option<f64> {
    let n = a.len().min(b.len());
    if n < 2 {
        return None;
    }
    let (ma, mb) = (
        a[..n].iter().sum::<f64>() / n as f64,
        b[..n].iter().sum::<f64>() / n as f64,
    );
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in a[..n].iter().zip(&b[..n]) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma).powi(2);
        sbb += (y - mb).powi(2);
    }
    (saa > 0.0 && sbb > 0.0).then(|| sab / (saa * sbb).sqrt())
}

/// Centred moving average over `n` samples (odd n; shorter windows at the ends): how trial ROS traces are read
/// (a load cell's noise on one sample is not a change of stability).
pub fn moving_average(values: &[f64], n: usize) -> Vec<f64> {
    let half = n / 2;
    (0..values.len())
        .map(|i| {
            let (a, b) = (i.saturating_sub(half), (i + half + 1).min(values.len()));
            values[a..b].iter().sum::<f64>() / (b - a) as f64
        })
        .collect()
}

/// [`moving_average`] within each of `segments` (contiguous index ranges covering `values`): no window reaches
/// across a gap in the record or a change of rotor state.
pub fn moving_average_in(
    values: &[f64],
    n: usize,
    segments: &[std::ops::Range<usize>],
) -> Vec<f64> {
    segments
        .iter()
        .flat_map(|r| moving_average(&values[r.clone()], n))
        .collect()
}

/// FLAT (section 7.1.5): the lateral force (body y, > 0 to starboard) which, acting at the CoG, has the roll moment
/// the wheels resist, from deck-normal wheel loads N, P, S (N) and the deck-normal load m·a_z at the CoG.
///
/// Derivation (body frame: x aft, y starboard, z up, origin N). Quasi-statically every load on the helicopter sums to
/// no moment about the body x axis. The deck-normal reactions R_i at wheel points (x_i, y_i, 0) give Σ y_i·R_i; the
/// in-plane friction forces act in the deck plane, on points of the deck plane, and give none; the gravitational and
/// inertial load m·f at the CoG gives CGY·m·f_z − CGZ·m·f_y = −CGY·m·a_z − CGZ·m·f_y. Everything else (drag, rotor
/// forces, the rotational-inertia moment) is collected as an equivalent lateral force F_lat at the CoG, moment
/// −CGZ·F_lat, the lateral inertial load m·f_y included: Σ y_i·R_i − CGY·m·a_z − CGZ·F_lat = 0, so
///
/// ```text
/// F_lat = (Σ y_i·R_i − CGY·m·a_z) / CGZ  = ((R_S − R_P)·LY − CGY·m·a_z) / CGZ  for the symmetric tricycle.
/// ```
///
/// Fed with measured loads it is FLAT_exp; with the modelled reactions, FLAT_mod; a side force the model lacks at
/// height h appears in FLAT_exp − FLAT_mod as F·h/CGZ.
pub fn lateral_force_equivalent(geometry: &Geometry, loads: [f64; 3], mass: f64, a_z: f64) -> f64 {
    let roll: f64 = Wheel::ALL
        .iter()
        .map(|&w| geometry.p_wheel_body(w).y * loads[w.index()])
        .sum();
    (roll - geometry.cgy() * mass * a_z) / geometry.cgz()
}

/// FLAT_exp against FLAT_mod over one rotor state (section 7.1.5, Figs. 11–13).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LateralStats {
    /// "stationary" or "mpog".
    pub rotors: &'static str,
    pub samples: usize,
    /// Mean FLAT_exp and FLAT_mod, N (> 0 to starboard).
    pub exp_mean_n: f64,
    pub mod_mean_n: f64,
    /// FLAT_exp − FLAT_mod: mean, its standard error (block bootstrap), standard deviation, N.
    pub residual_mean_n: f64,
    pub residual_mean_se_n: Option<f64>,
    pub residual_std_n: f64,
    /// Pearson correlation of the residual with LIFT_exp (MPOG only; the paper saw them vary together).
    pub residual_lift_correlation: Option<f64>,
}

/// [`LateralStats`] over the samples `js` of one rotor state (`rotors`), from the per-sample series `flat_exp`,
/// `flat_mod` and `lift` (as read, e.g. 1 s moving averages); `None` with fewer than two samples.
pub fn lateral_stats(
    rotors: &'static str,
    js: &[usize],
    flat_exp: &[f64],
    flat_mod: &[f64],
    lift: &[f64],
) -> Option<LateralStats> {
    if js.len() < 2 {
        return None;
    }
    let n = js.len() as f64;
    let mean = |v: &[f64]| js.iter().map(|&j| v[j]).sum::<f64>() / n;
    let residual: Vec<f64> = js.iter().map(|&j| flat_exp[j] - flat_mod[j]).collect();
    let r_mean = residual.iter().sum::<f64>() / n;
    let r_std = (residual.iter().map(|r| (r - r_mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    let lift_here: Vec<f64> = js.iter().map(|&j| lift[j]).collect();
    Some(LateralStats {
        rotors,
        samples: js.len(),
        exp_mean_n: mean(flat_exp),
        mod_mean_n: mean(flat_mod),
        residual_mean_n: r_mean,
        residual_mean_se_n: None,
        residual_std_n: r_std,
        residual_lift_correlation: if rotors == "mpog" {
            correlation(&residual, &lift_here)
        } else {
            None
        },
    })
}

/// The analytic model at one trial instant ([`model_at`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Modelled {
    /// ROS_mod of NS, NP, PS.
    pub ros: [f64; 3],
    /// The modelled deck-normal reactions N, P, S, N.
    pub reactions: [f64; 3],
}

/// ROS_mod (Fig. 14): the analytic model fed with the measured motion and wind instead of the measured loads — the
/// specific force at the CoG `f_body`, the angular velocity and acceleration `w_body`, `alpha_body` (for the
/// rigid-body moment −(I·α + ω × I·ω)), the relative air velocity `v_air_body` (for the force models) and the
/// rotor state. Body frame. `None` where a_z ≤ 0.
#[allow(clippy::too_many_arguments)]
pub fn model_at(
    model: &helistab_models::HelicopterModel,
    mass: f64,
    f_body: &Vector3<f64>,
    w_body: &Vector3<f64>,
    alpha_body: &Vector3<f64>,
    v_air_body: &Vector3<f64>,
    mpog: bool,
    rho: f64,
) -> Option<Modelled> {
    let i = &model.inertia_cog_body;
    let inertial = -(i * alpha_body + w_body.cross(&(i * w_body)));
    let aero = model.aero.as_ref()?;
    let rotors = helistab_models::RotorState {
        mpog,
        ..Default::default()
    };
    let loads = aero.loads(&RelativeWind::from_body(*v_air_body), rho, &rotors);
    let moments = [inertial, loads.moments_body[0]];
    let load = helistab_analytic::LoadState {
        mass,
        f_specific_body: *f_body,
        forces: &loads.forces,
        moments_body: &moments,
    };
    let ros = helistab_analytic::ros_all(model.geometry(), &load).ok()?;
    Some(Modelled {
        ros: ros.ros,
        reactions: normal_reactions_unchecked(model.geometry(), &load).f_r,
    })
}

/// ROS_exp over the samples of one rotor state, each statistic with its standard error (block bootstrap; the
/// minimum's is only indicative: the bootstrap of an extreme is unreliable, a replicate holding no value below the
/// record's).
#[derive(Debug, Clone, Serialize)]
pub struct RosStateStats {
    pub rotors: &'static str,
    pub samples: usize,
    pub min: f64,
    pub min_se: Option<f64>,
    pub mean: f64,
    pub mean_se: Option<f64>,
    /// Fractions of the state's time with ROS_exp below 0.1 and below 0 (each sample weighted by the time
    /// halfway to its neighbours).
    pub time_below_0_1: f64,
    pub time_below_0_1_se: Option<f64>,
    pub time_below_0: f64,
    pub time_below_0_se: Option<f64>,
}

/// The vector mean of the horizontal relative wind (body frame, the 4th of `motion`) over `idx`: its speed (m/s)
/// and direction from the nose (deg); `None` over no sample.
pub fn mean_wind(motion: &[[Vector3<f64>; 4]], idx: &[usize]) -> Option<(f64, f64)> {
    (!idx.is_empty()).then(|| {
        let v = idx.iter().map(|&j| motion[j][3]).sum::<Vector3<f64>>() / idx.len() as f64;
        // v_air_body = U·(cos β, −sin β, ·).
        (v.x.hypot(v.y), (-v.y).atan2(v.x).to_degrees())
    })
}

/// Minimum, mean and maximum of `v`.
pub fn min_mean_max(v: &[f64]) -> (f64, f64, f64) {
    (
        v.iter().copied().fold(f64::INFINITY, f64::min),
        v.iter().sum::<f64>() / v.len() as f64,
        v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    )
}

/// The mean and the largest magnitude of `a − b`.
pub fn difference(a: &[f64], b: &[f64]) -> (f64, f64) {
    let d: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
    (
        d.iter().sum::<f64>() / d.len() as f64,
        d.iter().map(|x| x.abs()).fold(0.0, f64::max),
    )
}

/// Each sample's share of time: halfway to its neighbours within its segment.
pub fn time_weights(samples: &[TrialSample], segments: &[Range<usize>]) -> Vec<f64> {
    let mut w = vec![0.0; samples.len()];
    for r in segments {
        for k in r.clone() {
            let before = if k > r.start {
                samples[k].t - samples[k - 1].t
            } else {
                0.0
            };
            let after = if k + 1 < r.end {
                samples[k + 1].t - samples[k].t
            } else {
                0.0
            };
            w[k] = 0.5 * (before + after);
        }
    }
    w
}

/// The median interval between consecutive samples, s.
pub fn median_step(samples: &[TrialSample]) -> f64 {
    let mut d: Vec<f64> = samples.windows(2).map(|w| w[1].t - w[0].t).collect();
    d.sort_by(f64::total_cmp);
    d.get(d.len() / 2).copied().unwrap_or(0.0)
}

/// ROS_exp `ros` (1 s averages, one per sample) over the samples `idx` of one rotor state, scaled by `scale`, each
/// sample weighted by `weights` (its share of time); none over no sample. The standard errors are left to the
/// bootstrap.
pub fn state_stats(
    rotors: &'static str,
    idx: &[usize],
    ros: &[f64],
    weights: &[f64],
    scale: f64,
) -> Option<RosStateStats> {
    if idx.is_empty() {
        return None;
    }
    let total: f64 = idx.iter().map(|&k| weights[k]).sum();
    // Summed from +0: an empty f64 sum is −0, which would print as "-0.0".
    let below = |x: f64| {
        idx.iter()
            .filter(|&&k| scale * ros[k] < x)
            .fold(0.0, |sum, &k| sum + weights[k])
            / total
    };
    Some(RosStateStats {
        rotors,
        samples: idx.len(),
        min: idx
            .iter()
            .map(|&k| scale * ros[k])
            .fold(f64::INFINITY, f64::min),
        min_se: None,
        mean: idx
            .iter()
            .map(|&k| scale * ros[k] * weights[k])
            .sum::<f64>()
            / total,
        mean_se: None,
        time_below_0_1: below(0.1),
        time_below_0_1_se: None,
        time_below_0: below(0.0),
        time_below_0_se: None,
    })
}
