//! Onset detection: the first time each wheel unloads, lifts off or slips.
//!
//! - **unload**: the wheel's normal force reaches `unload_threshold_n` (0 by default: the contact no longer
//!   pushes). Contact forces are step averages stamped at the step midpoint; the reported time is the zero
//!   crossing of the straight line through the last two readings above the threshold (extrapolated, never past the
//!   step that detected it), so the quantisation of one step (0.002° of roll at 0.5°/s and 240 Hz) does not bias
//!   the comparison with the analytic zero crossing.
//! - **lift-off**: the sphere's lowest point rises more than `liftoff_gap_m` (1 mm) above the deck.
//! - **slip**: the contact point has moved more than `slip_m` (1 mm) along the deck since the start.

use crate::readout::StepReadout;
use helistab_analytic::Wheel;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum OnsetKind {
    Unload,
    Liftoff,
    Slip,
}

impl OnsetKind {
    pub fn name(self) -> &'static str {
        match self {
            OnsetKind::Unload => "unload",
            OnsetKind::Liftoff => "liftoff",
            OnsetKind::Slip => "slip",
        }
    }
}

/// An onset: what happened, to which wheel, when (s), and at which step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OnsetEvent {
    pub kind: OnsetKind,
    pub wheel: Wheel,
    /// Time of the onset, s (interpolated for unload, end of the detecting step otherwise).
    pub t: f64,
    /// The step that detected it.
    pub step: u64,
}

/// Thresholds, and the state of the detectors.
#[derive(Debug, Clone)]
pub struct OnsetDetector {
    pub unload_threshold_n: f64,
    pub liftoff_gap_m: f64,
    pub slip_m: f64,
    /// Last two (t_mid, normal force) readings per wheel.
    history: [[(f64, f64); 2]; 3],
    seen: [[bool; 3]; 3],
    n_readings: u64,
}

impl Default for OnsetDetector {
    fn default() -> Self {
        OnsetDetector::new(0.0, 1e-3, 1e-3)
    }
}

impl OnsetDetector {
    pub fn new(unload_threshold_n: f64, liftoff_gap_m: f64, slip_m: f64) -> Self {
        OnsetDetector {
            unload_threshold_n,
            liftoff_gap_m,
            slip_m,
            history: [[(0.0, 0.0); 2]; 3],
            seen: [[false; 3]; 3],
            n_readings: 0,
        }
    }

    /// Feeds one step; pushes any new onsets to `out`.
    pub fn update(&mut self, r: &StepReadout, out: &mut Vec<OnsetEvent>) {
        for wheel in Wheel::ALL {
            let i = wheel.index();
            let w = &r.wheels[i];
            let kinds = [
                (OnsetKind::Unload, w.normal <= self.unload_threshold_n),
                (OnsetKind::Liftoff, w.gap > self.liftoff_gap_m),
                (OnsetKind::Slip, w.slip_deck.norm() > self.slip_m),
            ];
            for (k, (kind, fired)) in kinds.into_iter().enumerate() {
                if fired && !self.seen[i][k] {
                    self.seen[i][k] = true;
                    let t = match kind {
                        OnsetKind::Unload => self.unload_time(i, r),
                        _ => r.t,
                    };
                    out.push(OnsetEvent {
                        kind,
                        wheel,
                        t,
                        step: r.step,
                    });
                }
            }
            if w.normal > self.unload_threshold_n {
                self.history[i] = [self.history[i][1], (r.t_mid, w.normal)];
            }
        }
        self.n_readings += 1;
    }

    fn unload_time(&self, i: usize, r: &StepReadout) -> f64 {
        if self.n_readings < 2 {
            return r.t_mid;
        }
        let [(t0, f0), (t1, f1)] = self.history[i];
        let th = self.unload_threshold_n;
        extrapolated_crossing((t0, f0 - th), (t1, f1 - th), r.t_mid)
    }
}

/// Where a quantity that reads (t0, v0) then (t1, v1), both above 0, and is found ≤ 0 at `t_found` crossed 0: on
/// the straight line through the two readings, clamped to [t1, t_found]. Readings at or below 0 are not used: a
/// contact force (or a friction utilisation) is clipped there and would bias the crossing late.
pub fn extrapolated_crossing((t0, v0): (f64, f64), (t1, v1): (f64, f64), t_found: f64) -> f64 {
    if !(t1 > t0 && v0 > v1 && v1 > 0.0) {
        // Not decreasing towards 0: no line to follow.
        return t_found;
    }
    (t1 + v1 * (t1 - t0) / (v0 - v1)).clamp(t1, t_found)
}
