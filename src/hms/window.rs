//! A trailing time window over a sampled channel, in constant memory in the record's length (the samples of one
//! window at most): its maximum and minimum (monotonic deques), mean and RMS (running sums), and how much of its span
//! the samples cover.
//!
//! Coverage is time, not a count: each sample covers the interval back to the sample before it, up to `max_gap_s`
//! (a longer gap is data missing), and the first sample in the window only the part of that interval inside it.

use std::collections::VecDeque;

#[derive(Debug, Clone)]
pub struct TrailingWindow {
    span_s: f64,
    max_gap_s: f64,
    /// (t, value, the time it covers back to the sample before it).
    samples: VecDeque<(f64, f64, f64)>,
    /// Indices into the stream (a running count) of candidates for the max and the min, with their values.
    max_q: VecDeque<(u64, f64)>,
    min_q: VecDeque<(u64, f64)>,
    pushed: u64,
    sum: f64,
    sum_sq: f64,
    covered: f64,
    last_t: Option<f64>,
}

impl TrailingWindow {
    pub fn new(span_s: f64, max_gap_s: f64) -> Self {
        TrailingWindow {
            span_s,
            max_gap_s,
            samples: VecDeque::new(),
            max_q: VecDeque::new(),
            min_q: VecDeque::new(),
            pushed: 0,
            sum: 0.0,
            sum_sq: 0.0,
            covered: 0.0,
            last_t: None,
        }
    }

    pub fn span_s(&self) -> f64 {
        self.span_s
    }

    /// The next sample (times increasing).
    pub fn push(&mut self, t: f64, value: f64) {
        let cover = self
            .last_t
            .map_or(0.0, |t0| (t - t0).clamp(0.0, self.max_gap_s));
        self.last_t = Some(t);
        let k = self.pushed;
        self.pushed += 1;
        while self.max_q.back().is_some_and(|&(_, v)| v <= value) {
            self.max_q.pop_back();
        }
        self.max_q.push_back((k, value));
        while self.min_q.back().is_some_and(|&(_, v)| v >= value) {
            self.min_q.pop_back();
        }
        self.min_q.push_back((k, value));
        self.samples.push_back((t, value, cover));
        self.sum += value;
        self.sum_sq += value * value;
        self.covered += cover;
        // Samples at or before t − span leave the window.
        let first_kept = k + 1 - self.samples.len() as u64;
        let mut dropped = 0;
        while self
            .samples
            .front()
            .is_some_and(|&(ts, _, _)| ts <= t - self.span_s)
        {
            let (_, v, c) = self.samples.pop_front().expect("non-empty");
            self.sum -= v;
            self.sum_sq -= v * v;
            self.covered -= c;
            dropped += 1;
        }
        let first = first_kept + dropped;
        while self.max_q.front().is_some_and(|&(i, _)| i < first) {
            self.max_q.pop_front();
        }
        while self.min_q.front().is_some_and(|&(i, _)| i < first) {
            self.min_q.pop_front();
        }
    }

    /// The fraction of the span the samples cover, at the last sample's time.
    pub fn coverage(&self) -> f64 {
        let Some(&(t0, _, c0)) = self.samples.front() else {
            return 0.0;
        };
        let t_end = self.last_t.unwrap_or(t0);
        // The first sample's interval, clipped to the window.
        let start = t_end - self.span_s;
        let first = c0.min((t0 - start).max(0.0));
        ((self.covered - c0 + first) / self.span_s).clamp(0.0, 1.0)
    }

    pub fn len(&self) -> usize {
        self.samples.len()
    }

    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }

    pub fn max(&self) -> Option<f64> {
        self.max_q.front().map(|&(_, v)| v)
    }

    pub fn min(&self) -> Option<f64> {
        self.min_q.front().map(|&(_, v)| v)
    }

    pub fn mean(&self) -> Option<f64> {
        (!self.samples.is_empty()).then(|| self.sum / self.samples.len() as f64)
    }

    pub fn rms(&self) -> Option<f64> {
        (!self.samples.is_empty())
            .then(|| (self.sum_sq / self.samples.len() as f64).max(0.0).sqrt())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against a pass over the samples in the window, on a noisy series with a gap.
    #[test]
    fn the_window_statistics_are_those_of_the_samples_in_it() {
        let mut w = TrailingWindow::new(10.0, 1.0);
        let mut all = Vec::new();
        let mut t = 0.0;
        for k in 0..400 {
            t += if k == 200 { 5.0 } else { 0.5 };
            let v = ((k * 37 % 101) as f64 - 50.0) * 0.1;
            w.push(t, v);
            all.push((t, v));
            let inside: Vec<f64> = all
                .iter()
                .filter(|(ts, _)| *ts > t - 10.0)
                .map(|p| p.1)
                .collect();
            let max = inside.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let min = inside.iter().copied().fold(f64::INFINITY, f64::min);
            let mean = inside.iter().sum::<f64>() / inside.len() as f64;
            assert_eq!(w.max(), Some(max), "at {t}");
            assert_eq!(w.min(), Some(min));
            assert!((w.mean().unwrap() - mean).abs() < 1e-9);
            assert_eq!(w.len(), inside.len());
        }
        // Full coverage away from the gap; the 5 s gap counts 1 s (max_gap) while it is in the window.
        let mut w = TrailingWindow::new(10.0, 1.0);
        for k in 0..=40 {
            w.push(k as f64 * 0.5, 0.0);
        }
        assert!((w.coverage() - 1.0).abs() < 1e-12);
        w.push(25.0, 0.0);
        assert!(
            (w.coverage() - (10.0 - 5.0 + 1.0 + 0.0) / 10.0).abs() < 1e-9,
            "{}",
            w.coverage()
        );
    }
}
