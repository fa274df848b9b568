//! Whether the rotors held their state over each MPOG interval: the lift that the loads give, less what the type's
//! Eq. (14) model gives in the measured wind at the fitted updraft, must not drift. A run-down (or run-up) inside
//! an interval declared MPOG lowers the mean lift and the fitted updraft with no other sign, so its drift is
//! measured here and named.

use super::analysis::{model_lift_normal, TrialSample};
use super::estimates::BodyMotion;
use helistab_models::AeroModel;
use serde::Serialize;
use std::ops::Range;

/// The blocks an interval is cut into: their means carry the gusts' correlation, so the drift's standard error
/// comes from their scatter about the line, not from samples taken as independent.
pub const BLOCKS: usize = 12;
/// A drift is named past this many of its standard errors and this fraction of the mean lift, both.
pub const DRIFT_SE_MAX: f64 = 3.0;
pub const DRIFT_FRACTION_MAX: f64 = 0.05;

/// The drift of the lift residual over one MPOG interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MpogDrift {
    pub start_s: f64,
    pub end_s: f64,
    /// LIFT_exp − the model's lift, its straight-line change from the interval's start to its end, N, and that
    /// change's standard error from the block means' scatter about the line.
    pub drift_n: f64,
    pub drift_se_n: f64,
    /// The drift as a fraction of the interval's mean LIFT_exp.
    pub drift_fraction: f64,
}

impl MpogDrift {
    pub fn exceeded(&self) -> bool {
        self.drift_n.abs() > DRIFT_SE_MAX * self.drift_se_n
            && self.drift_fraction.abs() > DRIFT_FRACTION_MAX
    }

    pub fn warning(&self) -> String {
        format!(
            "over the MPOG interval {:.1}–{:.1} s the lift less its Eq. (14) model changes by {:+.0} N ({:+.1} % of \
             the mean lift, {:.1} standard errors) from its start to its end: the rotors did not hold their state \
             (check that the interval ends before the run-down and starts after the run-up)",
            self.start_s,
            self.end_s,
            self.drift_n,
            100.0 * self.drift_fraction,
            (self.drift_n / self.drift_se_n).abs()
        )
    }
}

/// The drift over each MPOG segment long enough for [`BLOCKS`] blocks of two samples, at the fitted updraft
/// `theta_u_deg`.
pub fn mpog_drifts(
    samples: &[TrialSample],
    motion: &[BodyMotion],
    segments: &[Range<usize>],
    aero: &AeroModel,
    mass: f64,
    theta_u_deg: f64,
) -> Vec<MpogDrift> {
    let theta_u = theta_u_deg.to_radians();
    segments
        .iter()
        .filter(|r| r.len() >= 2 * BLOCKS && samples[r.start].mpog)
        .filter_map(|r| {
            let lift: Vec<f64> = r.clone().map(|j| samples[j].lift(mass)).collect();
            let residual: Vec<f64> = r
                .clone()
                .zip(&lift)
                .map(|(j, l)| l - model_lift_normal(aero, &motion[j][3], theta_u))
                .collect();
            let t: Vec<f64> = r.clone().map(|j| samples[j].t).collect();
            let n = residual.len();
            let block = |k: usize| (k * n / BLOCKS)..((k + 1) * n / BLOCKS);
            let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
            let points: Vec<(f64, f64)> = (0..BLOCKS)
                .map(|k| (mean(&t[block(k)]), mean(&residual[block(k)])))
                .collect();
            let (slope, slope_se) = line_slope(&points)?;
            let duration = t[n - 1] - t[0];
            let lift_mean = mean(&lift);
            Some(MpogDrift {
                start_s: t[0],
                end_s: t[n - 1],
                drift_n: slope * duration,
                drift_se_n: slope_se * duration,
                drift_fraction: slope * duration / lift_mean,
            })
        })
        .collect()
}

/// The least-squares slope of `points` (x, y) and its standard error, the points' scatter taken from their
/// successive differences (von Neumann's estimator: a smooth departure from the line, a run-down's bend, does not
/// inflate it as the residuals about the line would); None under three points or with every x alike.
fn line_slope(points: &[(f64, f64)]) -> Option<(f64, f64)> {
    let n = points.len();
    if n < 3 {
        return None;
    }
    let x_mean = points.iter().map(|p| p.0).sum::<f64>() / n as f64;
    let y_mean = points.iter().map(|p| p.1).sum::<f64>() / n as f64;
    let sxx: f64 = points.iter().map(|p| (p.0 - x_mean).powi(2)).sum();
    if !(sxx > 0.0) {
        return None;
    }
    let slope = points
        .iter()
        .map(|p| (p.0 - x_mean) * (p.1 - y_mean))
        .sum::<f64>()
        / sxx;
    // The differences of the residuals about the line, so that the slope's own steps do not count as scatter.
    let e: Vec<f64> = points
        .iter()
        .map(|p| p.1 - y_mean - slope * (p.0 - x_mean))
        .collect();
    let variance =
        e.windows(2).map(|w| (w[1] - w[0]).powi(2)).sum::<f64>() / (2.0 * (n - 1) as f64);
    Some((slope, (variance / sxx).sqrt()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// y = 2 + 3x exactly has slope 3 and no error; alternating ±1 about y = 2x on x = 0..4 has no slope of its
    /// own, and its successive differences of 2 give a variance of 4·4/(2·4) = 2, so a standard error √(2/Sxx) with
    /// Sxx = 10.
    #[test]
    fn the_slope_and_its_standard_error_are_the_textbook_ones() {
        let exact: Vec<(f64, f64)> = (0..5).map(|k| (k as f64, 2.0 + 3.0 * k as f64)).collect();
        let (s, se) = line_slope(&exact).unwrap();
        assert!((s - 3.0).abs() < 1e-12 && se < 1e-12);
        let signs = [1.0, -1.0, 1.0, -1.0, 1.0];
        let noisy: Vec<(f64, f64)> = (0..5)
            .map(|k| (k as f64, 2.0 * k as f64 + signs[k]))
            .collect();
        let (s, se) = line_slope(&noisy).unwrap();
        assert!((s - 2.0).abs() < 1e-12, "{s}");
        assert!((se - (2.0f64 / 10.0).sqrt()).abs() < 1e-12, "{se}");
        assert!(line_slope(&exact[..2]).is_none());
    }
}
