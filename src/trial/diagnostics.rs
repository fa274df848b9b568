//! What tells an analyst that the records are not what the trial file says: the load cells' readings where a
//! wheel carries nothing, the mass fit's residual against the load cells' own noise, the MRU clock offset that
//! would fit best, and the accelerometers against the attitude.

use super::instruments::{Loads, Mru};
use serde::Serialize;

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

/// The accelerometers against the attitude: the mean and RMS of the MRU's apparent gravity less the gravity its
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
        // A small turn δ of gravity (0, 0, −g) moves it by δ × g = (−g·δ_y, g·δ_x, 0); roll is −δ_x, pitch δ_y.
        accelerometer_tilt_deg: [
            (-mean.y / gravity).asin().to_degrees(),
            (-mean.x / gravity).asin().to_degrees(),
        ],
    })
}
