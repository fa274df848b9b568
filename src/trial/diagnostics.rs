//! What tells an analyst that the records are not what the trial file says: the load cells' readings where a
//! wheel carries nothing, the mass fit's residual against the load cells' own noise, the MRU clock offset that
//! would fit best, and the accelerometers against the attitude.

use super::analysis::{fit_mass, LateralStats, TrialSample};
use super::loads::Loads;
use super::motion::deck_motion_at;
use crate::instruments::Mru;
use nalgebra::Vector3;
use serde::Serialize;
use std::ops::Range;

/// The mass fit's residual past this many times the load cells' noise is flagged: something the fit cannot
/// follow (a clock, a lever arm, an axis) is in the records.
const RESIDUAL_TO_NOISE_MAX: f64 = 2.0;
/// A stationary lateral residual past the weight's component at this tilt is flagged: a load cell's offset gives
/// tens of newtons, a misread MRU mounting m·g·sin(misalignment).
const LATERAL_TILT_MAX_DEG: f64 = 0.2;

/// A run of a wheel's samples carrying no load (lift-off, or the helicopter off the deck): the cell's reading
/// there is its zero-load reading, to compare with the declared tare.
#[derive(Debug, Clone, Serialize)]
pub struct ZeroLoadReading {
    pub wheel: &'static str,
    pub start_s: f64,
    pub end_s: f64,
    pub samples: usize,
    /// The cell's mean reading and its standard deviation, in the file's unit.
    pub reading_mean: f64,
    pub reading_std: f64,
    /// The mean once tared and scaled, N: ≈ 0 when the declared tare is right.
    pub load_mean_n: f64,
}

/// The shortest run counted as unloaded, s: a wheel's brief lift-off is too short to average the noise.
pub const UNLOADED_MIN_S: f64 = 1.0;
/// A wheel is unloaded below this fraction of its 90th-percentile load (a tare error smaller than it is seen).
pub const UNLOADED_FRACTION: f64 = 0.05;

/// Every run of at least [`UNLOADED_MIN_S`] over which a wheel's tared load stays below [`UNLOADED_FRACTION`] of
/// its 90th-percentile load, over the whole loads record.
pub fn zero_load_readings(loads: &Loads) -> Vec<ZeroLoadReading> {
    let mut out = Vec::new();
    for (k, wheel) in ["N", "P", "S"].into_iter().enumerate() {
        let v = &loads.newtons[k];
        let mut sorted = v.clone();
        sorted.sort_by(f64::total_cmp);
        let p90 = sorted[(0.9 * (sorted.len() - 1) as f64) as usize];
        let threshold = UNLOADED_FRACTION * p90.abs();
        let mut j = 0;
        while j < v.len() {
            if v[j] >= threshold {
                j += 1;
                continue;
            }
            let start = j;
            while j < v.len() && v[j] < threshold {
                j += 1;
            }
            let (a, b) = (start, j);
            if loads.t[b - 1] - loads.t[a] >= UNLOADED_MIN_S {
                let raw = &loads.raw[k][a..b];
                let n = raw.len() as f64;
                let mean = raw.iter().sum::<f64>() / n;
                out.push(ZeroLoadReading {
                    wheel,
                    start_s: loads.t[a],
                    end_s: loads.t[b - 1],
                    samples: b - a,
                    reading_mean: mean,
                    reading_std: (raw.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0))
                        .sqrt(),
                    load_mean_n: v[a..b].iter().sum::<f64>() / n,
                });
            }
        }
    }
    out
}

/// The sample-to-sample noise of a series, from its second differences: for white noise of σ on a slowly varying
/// signal, var(x₊ − 2x + x₋) = 6σ². `None` with fewer than three samples.
pub fn noise_rms(x: &[f64]) -> Option<f64> {
    (x.len() >= 3).then(|| {
        let d2: f64 = x
            .windows(3)
            .map(|w| (w[2] - 2.0 * w[1] + w[0]).powi(2))
            .sum();
        (d2 / (6.0 * (x.len() - 2) as f64)).sqrt()
    })
}

/// The accelerometers against the attitude: the mean and RMS of the MRU's specific force less the gravity its
/// attitude gives (deck axes). Over a record the deck's mean acceleration is nil, so a mean difference is the
/// accelerometers turned against the attitude, read as the roll and pitch that would turn gravity so.
#[derive(Debug, Clone, Serialize)]
pub struct AttitudeCheck {
    pub samples: usize,
    pub mean_difference_m_s2: [f64; 3],
    pub rms_difference_m_s2: f64,
    /// Roll (> 0 starboard down) and pitch (> 0 bow up) of the accelerometers relative to the attitude, degrees.
    pub accelerometer_tilt_deg: [f64; 2],
}

/// [`AttitudeCheck`] over the MRU samples within `span` (loads' clock); `None` without attitude channels, when the
/// linear channel took its gravity from them, or without samples in the span.
pub fn attitude_check(mru: &Mru, span: (f64, f64)) -> Option<AttitudeCheck> {
    if mru.gravity_from_attitude {
        return None;
    }
    let g = mru.g_attitude_deck.as_ref()?;
    let js: Vec<usize> = (0..mru.t.len())
        .filter(|&j| mru.t[j] >= span.0 && mru.t[j] <= span.1)
        .collect();
    if js.is_empty() {
        return None;
    }
    let n = js.len() as f64;
    let d: Vec<_> = js.iter().map(|&j| mru.f_deck[j] - g[j]).collect();
    let mean = d.iter().sum::<nalgebra::Vector3<f64>>() / n;
    let gravity = g[js[0]].norm();
    Some(AttitudeCheck {
        samples: js.len(),
        mean_difference_m_s2: [mean.x, mean.y, mean.z],
        rms_difference_m_s2: (d.iter().map(|v| v.norm_squared()).sum::<f64>() / n).sqrt(),
        // Accelerometers rolled by φ (starboard down) on the attitude's axes read gravity (0, 0, −g) as
        // (0, g·sin φ, −g·cos φ), and pitched by θ (bow up) as (g·sin θ, 0, −g·cos θ): the mean difference's y and
        // x are g·sin φ and g·sin θ.
        accelerometer_tilt_deg: [
            (mean.y / gravity).asin().to_degrees(),
            (mean.x / gravity).asin().to_degrees(),
        ],
    })
}

/// Whether the records line up as declared: always reported.
#[derive(Debug, Serialize)]
pub struct Alignment {
    /// The sample-to-sample noise of FZT_exp (from second differences), N: what the mass fit's residual would be
    /// with every channel aligned and every load modelled.
    pub load_noise_rms_n: Option<f64>,
    pub mass_fit_residual_rms_n: Option<f64>,
    pub residual_to_noise: Option<f64>,
    /// The MRU clock offset declared, and the one within ±2 s of it (0.01 s steps) that minimises the mass fit's
    /// residual, with that residual.
    pub mru_time_offset_declared_s: f64,
    pub mru_time_offset_best_s: Option<f64>,
    pub mass_fit_residual_rms_at_best_n: Option<f64>,
    /// The stationary lateral residual FLAT_exp − FLAT_mod, N: a side load with the rotors stationary is a load
    /// cell's offset, a misread axis or a lever arm.
    pub stationary_lateral_residual_mean_n: Option<f64>,
    /// The accelerometers against the attitude channels (absent without them, or when the linear channel is the
    /// kinematic acceleration, which takes its gravity from the attitude).
    pub mru_attitude: Option<AttitudeCheck>,
    /// What the figures above point at, each a sentence; empty when nothing does.
    pub warnings: Vec<String>,
}

/// The alignment diagnostics: the load noise, the mass fit's residual against it, the MRU offset that fits best
/// (the MRU's channels re-read within ±2 s of the declared offset, to 0.01 s), the stationary lateral
/// residual and the attitude check; and what they point at.
pub fn alignment(
    samples: &[TrialSample],
    segments: &[Range<usize>],
    still: &[usize],
    residual_rms: Option<f64>,
    lateral: &[LateralStats],
    weight: f64,
    (mru, r_mru_cog_deck, declared_offset, span): (&Mru, &Vector3<f64>, f64, (f64, f64)),
) -> Alignment {
    // The load noise, pooled over the segments' second differences.
    let (mut sum, mut count) = (0.0, 0usize);
    for r in segments {
        let fzt: Vec<f64> = samples[r.clone()]
            .iter()
            .map(TrialSample::total_load)
            .collect();
        if let Some(rms) = noise_rms(&fzt) {
            sum += rms * rms * (fzt.len() - 2) as f64;
            count += fzt.len() - 2;
        }
    }
    let load_noise = (count > 0).then(|| (sum / count as f64).sqrt());
    let t_still: Vec<f64> = still.iter().map(|&j| samples[j].t).collect();
    let residual_at = |shift: f64| -> Option<f64> {
        let motion = deck_motion_at(mru, r_mru_cog_deck, &t_still, shift);
        let moved: Vec<TrialSample> = still
            .iter()
            .zip(&motion)
            .map(|(&j, m)| TrialSample {
                a_z: -m.f_cog_deck.z,
                ..samples[j]
            })
            .collect();
        fit_mass(moved.iter()).map(|f| f.residual_rms_n)
    };
    // Coarse (0.1 s) then fine (0.01 s) about the coarse minimum: the residual varies on the deck motion's time
    // scale, seconds, so a 0.1 s grid brackets its minimum.
    let least = |shifts: &mut dyn Iterator<Item = f64>| {
        shifts
            .filter_map(|shift| residual_at(shift).map(|r| (shift, r)))
            .min_by(|a, b| a.1.total_cmp(&b.1))
    };
    let best = (still.len() >= 2)
        .then(|| least(&mut (-20..=20).map(|k| k as f64 * 0.1)))
        .flatten()
        .and_then(|(coarse, _)| least(&mut (-10..=10).map(|k| coarse + k as f64 * 0.01)));
    let residual_to_noise = residual_rms.zip(load_noise).map(|(r, n)| r / n);
    let mut warnings = Vec::new();
    let stationary_lateral = lateral
        .iter()
        .find(|l| l.rotors == "stationary")
        .map(|l| l.residual_mean_n);
    let attitude = attitude_check(mru, span);
    if let Some(r) =
        stationary_lateral.filter(|r| r.abs() > weight * LATERAL_TILT_MAX_DEG.to_radians().sin())
    {
        warnings.push(format!(
            "with the rotors stationary the lateral residual FLAT_exp − FLAT_mod is {r:.0} N, as if the specific \
             force at the CoG were tilted by {:.2}° about the body x axis (check mru.misalignment_deg, mru.axes, \
             the load cells' tares and the placement)",
            (r / weight).asin().to_degrees()
        ));
    }
    if let Some(ratio) = residual_to_noise.filter(|r| *r > RESIDUAL_TO_NOISE_MAX) {
        warnings.push(format!(
            "the mass fit's residual is {ratio:.1} times the load cells' noise: the loads and m·a_z do not follow \
             each other (check the MRU's clock offset, axes, linear channel and lever arm)"
        ));
    }
    if let Some((shift, r)) = best.filter(|(shift, _)| shift.abs() > 0.05) {
        warnings.push(format!(
            "the mass fit's residual is least ({r:.1} N) with the MRU's clock offset at {:.2} s, not the declared \
             {declared_offset} s",
            declared_offset + shift
        ));
    }
    if let Some(a) = attitude
        .as_ref()
        .filter(|a| a.accelerometer_tilt_deg.iter().any(|x| x.abs() > 0.2))
    {
        warnings.push(format!(
            "the accelerometers read gravity turned by roll {:.2}°, pitch {:.2}° from the attitude channels \
             (check that both come from one unit in the declared axes, and the accelerometers' bias; a wrong \
             mru.misalignment_deg turns both alike and shows in the stationary lateral residual instead)",
            a.accelerometer_tilt_deg[0], a.accelerometer_tilt_deg[1]
        ));
    }
    Alignment {
        load_noise_rms_n: load_noise,
        mass_fit_residual_rms_n: residual_rms,
        residual_to_noise,
        mru_time_offset_declared_s: declared_offset,
        mru_time_offset_best_s: best
            .map(|(shift, _)| ((declared_offset + shift) * 100.0).round() / 100.0),
        mass_fit_residual_rms_at_best_n: best.map(|(_, r)| r),
        stationary_lateral_residual_mean_n: stationary_lateral,
        mru_attitude: attitude,
        warnings,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use helistab_models::GaussianNoise;

    /// White noise of 2 N on a slow swell (10 s period, 48 Hz) is read as 2 N, to the estimate's scatter.
    #[test]
    fn the_noise_is_read_from_second_differences() {
        let mut noise = GaussianNoise::new(1, 0);
        let x: Vec<f64> = (0..20_000)
            .map(|k| {
                5e4 + 3e3 * (k as f64 / 480.0 * std::f64::consts::TAU).sin() + 2.0 * noise.normal()
            })
            .collect();
        let rms = noise_rms(&x).unwrap();
        assert!((rms - 2.0).abs() < 0.05, "{rms}");
    }

    /// A wheel lifted for 2 s of a 10 s record reads its cell's tare there: one run, at its times, with the tare as
    /// the mean reading; the wheels that stay loaded have none, and a 0.5 s lift-off is too short to count.
    #[test]
    fn an_unloaded_wheel_reads_its_zero_load_reading() {
        let t: Vec<f64> = (0..480).map(|k| k as f64 / 48.0).collect();
        let load = |k: usize, off: bool| if off { 0.0 } else { 8000.0 + k as f64 };
        let n: Vec<f64> = (0..480)
            .map(|k| load(k, (96..192).contains(&k) || (300..324).contains(&k)))
            .collect();
        let tare = 312.0;
        let loads = Loads {
            t,
            raw: [
                n.iter().map(|v| v + tare).collect(),
                vec![2e4; 480],
                vec![2e4; 480],
            ],
            newtons: [n, vec![2e4; 480], vec![2e4; 480]],
            tare: [0.0; 3],
            scale: [1.0; 3],
        };
        let zero = zero_load_readings(&loads);
        assert_eq!(zero.len(), 1, "{zero:?}");
        let z = &zero[0];
        assert_eq!((z.wheel, z.samples), ("N", 96));
        assert_eq!((z.start_s, z.end_s), (2.0, 191.0 / 48.0));
        assert_eq!((z.reading_mean, z.load_mean_n), (tare, 0.0));
    }
}
