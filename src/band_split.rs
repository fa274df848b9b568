//! Splitting a sampled signal at a frequency: its slow part (the quasi-static band) and the rest (the body's own
//! dynamic response, or an input's content that excites it), in constant memory as the run goes on.
//!
//! The slow part is the signal smoothed by a triangular window of total width 2/f_c — two centred moving averages
//! of width T = 1/f_c in cascade, zero-phase, its gain sinc²(f·T): 0.96 at f_c/6, 0.41 at f_c/2, 0 at f_c — and the
//! fast part what is left, both taken at the window's centre (T late). A gap (a sample not compared) restarts the
//! window; the first and last T of each stretch are not split.

use std::collections::VecDeque;

/// Maxima of the two parts of one signal.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Split {
    /// max |slow part|.
    pub quasi_static_max: f64,
    /// max |fast part| and its RMS.
    pub dynamic_max: f64,
    pub dynamic_rms: f64,
    /// Samples split.
    pub samples: u64,
}

/// A signal being split at `1/(n·dt)`.
#[derive(Debug, Clone)]
pub struct BandSplit {
    n: usize,
    /// The raw samples of the current stretch (the last 2n − 1), and the first average's outputs (the last n).
    raw: VecDeque<f64>,
    first: VecDeque<f64>,
    raw_sum: f64,
    first_sum: f64,
    sum_sq: f64,
    split: Split,
}

impl BandSplit {
    /// Splits at `band_hz` a signal sampled every `dt` s.
    pub fn new(band_hz: f64, dt: f64) -> BandSplit {
        let n = ((1.0 / (band_hz * dt)).round() as usize).max(1);
        BandSplit {
            n,
            raw: VecDeque::with_capacity(2 * n),
            first: VecDeque::with_capacity(n + 1),
            raw_sum: 0.0,
            first_sum: 0.0,
            sum_sq: 0.0,
            split: Split::default(),
        }
    }

    /// The next sample, or `None` for a gap.
    pub fn push(&mut self, x: Option<f64>) {
        let Some(x) = x else {
            self.raw.clear();
            self.first.clear();
            self.raw_sum = 0.0;
            self.first_sum = 0.0;
            return;
        };
        let n = self.n;
        self.raw.push_back(x);
        // Running sum over the newest n samples.
        self.raw_sum += x;
        if self.raw.len() > n {
            self.raw_sum -= self.raw[self.raw.len() - 1 - n];
        }
        // The raw buffer keeps 2n − 1 samples, so that the one at the centre of the two averages' combined window
        // (n − 1 back from the newest the first average used) is still there.
        if self.raw.len() > 2 * n - 1 {
            self.raw.pop_front();
        }
        if self.raw.len() < n {
            return;
        }
        let a1 = self.raw_sum / n as f64;
        self.first.push_back(a1);
        self.first_sum += a1;
        if self.first.len() > n {
            self.first_sum -= self.first.pop_front().unwrap_or(0.0);
        }
        if self.first.len() < n || self.raw.len() < 2 * n - 1 {
            return;
        }
        let slow = self.first_sum / n as f64;
        let centre = self.raw[self.raw.len() - n];
        let fast = centre - slow;
        let s = &mut self.split;
        s.quasi_static_max = s.quasi_static_max.max(slow.abs());
        s.dynamic_max = s.dynamic_max.max(fast.abs());
        self.sum_sq += fast * fast;
        s.samples += 1;
        s.dynamic_rms = (self.sum_sq / s.samples as f64).sqrt();
    }

    pub fn result(&self) -> Split {
        self.split
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A constant plus a sine well above the band: the constant is the slow part, the sine the fast one.
    #[test]
    fn a_fast_sine_on_an_offset_splits_into_the_two() {
        let dt = 1.0 / 240.0;
        let mut b = BandSplit::new(0.5, dt);
        for k in 0..(60.0 / dt) as usize {
            let t = k as f64 * dt;
            b.push(Some(0.01 + 0.004 * (std::f64::consts::TAU * 3.0 * t).sin()));
        }
        let s = b.result();
        // sinc²(3 Hz · 2 s) = 0: the window holds whole periods of the sine.
        assert!((s.quasi_static_max - 0.01).abs() < 1e-6, "{s:?}");
        assert!((s.dynamic_max - 0.004).abs() < 1e-5, "{s:?}");
        assert!((s.dynamic_rms - 0.004 / 2f64.sqrt()).abs() < 1e-5, "{s:?}");
    }

    /// A slow sine (a tenth of the band) stays in the slow part, within the window's gain sinc²(0.1) = 0.968.
    #[test]
    fn a_slow_sine_stays_slow() {
        let dt = 1.0 / 240.0;
        let mut b = BandSplit::new(0.5, dt);
        for k in 0..(200.0 / dt) as usize {
            let t = k as f64 * dt;
            b.push(Some((std::f64::consts::TAU * 0.05 * t).sin()));
        }
        let s = b.result();
        let gain = (std::f64::consts::PI * 0.1).sin() / (std::f64::consts::PI * 0.1);
        assert!((s.quasi_static_max - gain * gain).abs() < 1e-3, "{s:?}");
        assert!(s.dynamic_max < 0.04, "{s:?}");
    }

    #[test]
    fn a_gap_restarts_the_window() {
        let mut b = BandSplit::new(1.0, 0.1);
        for _ in 0..25 {
            b.push(Some(1.0));
        }
        b.push(None);
        for _ in 0..5 {
            b.push(Some(5.0));
        }
        // 2n − 1 = 19 samples are needed before anything is split: the 1.0s are, the 5.0s after the gap never.
        assert_eq!(b.result().quasi_static_max, 1.0);
    }
}
