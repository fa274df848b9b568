//! Aligning channels recorded on different clocks and at different rates: each channel's times are shifted by its
//! clock offset onto the reference clock (the wheel loads'), then the channel is interpolated linearly at the
//! reference sample times. Linear, not a spline: a trial record is noisy, and a spline through noise overshoots.
//! Only the span every channel covers is analysed.

use nalgebra::Vector3;

/// The common span [start, end] of channels given by their (shifted) sample times; `None` if they do not overlap.
pub fn overlap(channels: &[&[f64]]) -> Option<(f64, f64)> {
    let start = channels
        .iter()
        .map(|t| t[0])
        .fold(f64::NEG_INFINITY, f64::max);
    let end = channels
        .iter()
        .map(|t| t[t.len() - 1])
        .fold(f64::INFINITY, f64::min);
    (end > start).then_some((start, end))
}

/// Vectors `values` (at `times`, increasing) interpolated linearly, component by component, at `at` (each within
/// [times₀, timesₙ]).
pub fn vectors_at(times: &[f64], values: &[Vector3<f64>], at: &[f64]) -> Vec<Vector3<f64>> {
    let c: Vec<Vec<f64>> = (0..3)
        .map(|k| linear_at(times, &values.iter().map(|x| x[k]).collect::<Vec<_>>(), at))
        .collect();
    (0..at.len())
        .map(|j| Vector3::new(c[0][j], c[1][j], c[2][j]))
        .collect()
}

/// `values` (at `times`, increasing) interpolated linearly at `at` (each within [times₀, timesₙ]).
pub fn linear_at(times: &[f64], values: &[f64], at: &[f64]) -> Vec<f64> {
    at.iter()
        .map(|&t| {
            let i = times.partition_point(|&x| x <= t).clamp(1, times.len() - 1);
            let (t0, t1) = (times[i - 1], times[i]);
            let s = ((t - t0) / (t1 - t0)).clamp(0.0, 1.0);
            values[i - 1] + s * (values[i] - values[i - 1])
        })
        .collect()
}
