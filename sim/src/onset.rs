//! Onset detection: when each wheel unloads, lifts off or slips.
//!
//! - **unload**: the wheel's normal force — or its moving average over the last `unload_average` readings, to
//!   ignore single-step chatter — falls to `unload_threshold_n` (the harness uses 1 % of m·g). Contact forces are
//!   step averages stamped at the step midpoint; the reported time is the threshold crossing of the straight line
//!   through the last two readings above it (extrapolated, never past the step that detected it), so the
//!   quantisation of one step (0.002° of roll at 0.5°/s and 240 Hz) does not bias the comparison.
//! - **lift-off**: the sphere's lowest point rises more than `liftoff_gap_m` (1 mm) above the deck.
//! - **slip**: the contact point has moved more than `slip_m` (1 mm) along the deck since the start (first time
//!   only: after a slide the displacement stays). On tyres ([`OnsetDetector::with_slip_wheels`]) a wheel's slip
//!   is its footprint's travel since it last held still (for [`HOLD_S`]), and it counts only once `slip_wheels`
//!   (2) footprints are past `slip_m` together: one tyre slipping while the other two hold is partial slip, the
//!   helicopter standing on two elastic tyres; every mechanism by which it slides (about a wheel, or in
//!   translation) drags at least two footprints at once. Partial slips that ratchet one footprint at a time over
//!   a long record (the nose tyre in one heave trough, a main tyre in another) are not a slide.
//!
//! Unload and lift-off re-arm once the wheel is back (normal force above twice the threshold, gap below half the
//! lift-off gap), so every excursion — a brief ROS < 0 in a gust, then the next — is an event.
//! - **capsize**: the point of no return of a roll-over: a tipping axis's lifting wheel is off the deck (past the
//!   lift-off gap) and the CoG has passed over that axis, so gravity turns the helicopter further over instead of
//!   back (its moment about the axis is destabilising). Gravity alone decides it, not the deck's accelerations,
//!   which reverse within a motion period. The event names the wheel that lifted. Only with
//!   [`OnsetDetector::with_capsize`].

use crate::readout::StepReadout;
use helistab_analytic::{Geometry, TipAxis, Wheel};
use nalgebra::Vector3;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum OnsetKind {
    Unload,
    Liftoff,
    Slip,
    Capsize,
}

impl OnsetKind {
    pub fn name(self) -> &'static str {
        match self {
            OnsetKind::Unload => "unload",
            OnsetKind::Liftoff => "liftoff",
            OnsetKind::Slip => "slip",
            OnsetKind::Capsize => "capsize",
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
    /// Where on the deck: the wheel's contact point at the end of that step, deck frame, m.
    pub p_contact_deck: Vector3<f64>,
}

/// How long a footprint must stand still before its slip is counted afresh, s (tyres): far longer than a step,
/// far shorter than the time between two deck-motion extremes.
pub const HOLD_S: f64 = 0.25;

/// Thresholds, and the state of the detectors.
#[derive(Debug, Clone)]
pub struct OnsetDetector {
    pub unload_threshold_n: f64,
    /// Readings in the unload test's moving average (1: none).
    pub unload_average: usize,
    pub liftoff_gap_m: f64,
    pub slip_m: f64,
    /// How many wheels must have slipped before a slip is an onset (1 on rigid wheels).
    pub slip_wheels: usize,
    /// Last two (t_mid, tested normal force) readings per wheel above the threshold.
    history: [[(f64, f64); 2]; 3],
    /// The last `unload_average` normal forces per wheel (ring buffer) and their count.
    recent: [Vec<f64>; 3],
    seen: [[bool; 3]; 3],
    /// Tyres: per wheel, the footprint's position where it last held, its position at the last reading, and since
    /// when it has stood still.
    anchor: [Vector3<f64>; 3],
    last_slip: [Vector3<f64>; 3],
    still_since: [Option<f64>; 3],
    n_readings: u64,
    /// Per tipping axis: its direction (body frame; a positive moment presses the lifting wheel down), a point
    /// on it (body frame) and its lifting wheel.
    capsize_axes: Vec<(Vector3<f64>, Vector3<f64>, Wheel)>,
    /// The CoG (body frame) and gravity (world frame) for the capsize test.
    p_cog_body: Vector3<f64>,
    g_world: Vector3<f64>,
    capsized: bool,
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
            unload_average: 1,
            liftoff_gap_m,
            slip_m,
            slip_wheels: 1,
            history: [[(0.0, 0.0); 2]; 3],
            recent: [Vec::new(), Vec::new(), Vec::new()],
            seen: [[false; 3]; 3],
            anchor: [Vector3::zeros(); 3],
            last_slip: [Vector3::zeros(); 3],
            still_since: [None; 3],
            n_readings: 0,
            capsize_axes: Vec::new(),
            p_cog_body: Vector3::zeros(),
            g_world: Vector3::zeros(),
            capsized: false,
        }
    }

    /// Test the moving average of the last `n` normal-force readings (n ≥ 1) instead of the last one.
    pub fn with_unload_average(mut self, n: usize) -> Self {
        self.unload_average = n.max(1);
        for r in &mut self.recent {
            *r = Vec::with_capacity(self.unload_average);
        }
        self
    }

    /// A slip is an onset only once `n` wheels have slipped (tyres: 2; see the module's notes).
    pub fn with_slip_wheels(mut self, n: usize) -> Self {
        self.slip_wheels = n.clamp(1, 3);
        self
    }

    /// Also detect capsize about the three tipping axes of `geometry`, under gravity `g_world`.
    pub fn with_capsize(mut self, geometry: &Geometry, g_world: Vector3<f64>) -> Self {
        self.capsize_axes = TipAxis::ALL
            .iter()
            .map(|&a| {
                let ax = geometry.axis(a);
                (ax.e_body, ax.p_on_axis_body, a.lifting_wheel())
            })
            .collect();
        self.p_cog_body = geometry.p_cog_body();
        self.g_world = g_world;
        self
    }

    /// Feeds one step; pushes any new onsets to `out`.
    pub fn update(&mut self, r: &StepReadout, out: &mut Vec<OnsetEvent>) {
        let slip = self.episode_slips(r);
        let slipped = slip.iter().filter(|s| **s > self.slip_m).count();
        for wheel in Wheel::ALL {
            let i = wheel.index();
            let w = &r.wheels[i];
            let normal = self.averaged(i, w.normal);
            let kinds = [
                (OnsetKind::Unload, normal <= self.unload_threshold_n),
                (OnsetKind::Liftoff, w.gap > self.liftoff_gap_m),
                (
                    OnsetKind::Slip,
                    slip[i] > self.slip_m && slipped >= self.slip_wheels,
                ),
            ];
            // Re-arm unload and lift-off once the wheel is clearly back on the deck.
            if normal > 2.0 * self.unload_threshold_n.max(0.0) && normal > 0.0 {
                self.seen[i][0] = false;
            }
            if w.gap < 0.5 * self.liftoff_gap_m {
                self.seen[i][1] = false;
            }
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
                        p_contact_deck: w.p_contact_deck,
                    });
                }
            }
            if normal > self.unload_threshold_n {
                self.history[i] = [self.history[i][1], (r.t_mid, normal)];
            }
        }
        if !self.capsize_axes.is_empty() && !self.capsized {
            let q = r.iso_world_body.rotation;
            let g_body = q.inverse_transform_vector(&self.g_world);
            for (e, p_axis, wheel) in &self.capsize_axes {
                let lifted = r.wheels[wheel.index()].gap > self.liftoff_gap_m;
                // Gravity's moment about the axis per unit mass; > 0 restores (presses the lifting wheel down).
                let restoring = (self.p_cog_body - p_axis).cross(&g_body).dot(e);
                if lifted && restoring < 0.0 {
                    self.capsized = true;
                    out.push(OnsetEvent {
                        kind: OnsetKind::Capsize,
                        wheel: *wheel,
                        t: r.t,
                        step: r.step,
                        p_contact_deck: r.wheels[wheel.index()].p_contact_deck,
                    });
                    break;
                }
            }
        }
        self.n_readings += 1;
    }

    /// Per wheel, the slip the slip test reads: its displacement since the start on rigid wheels; on tyres its
    /// footprint's since it last held still for [`HOLD_S`].
    fn episode_slips(&mut self, r: &StepReadout) -> [f64; 3] {
        if self.slip_wheels <= 1 {
            return r.wheels.map(|w| w.slip_deck.norm());
        }
        std::array::from_fn(|i| {
            let s = r.wheels[i].slip_deck;
            // A footprint is dragged only past its friction limit; a held one keeps its position exactly.
            if s != self.last_slip[i] {
                self.still_since[i] = None;
            } else if r.t - *self.still_since[i].get_or_insert(r.t) >= HOLD_S {
                self.anchor[i] = s;
            }
            self.last_slip[i] = s;
            (s - self.anchor[i]).norm()
        })
    }

    /// The tested normal force of wheel `i`: the moving average including `latest`.
    fn averaged(&mut self, i: usize, latest: f64) -> f64 {
        if self.unload_average <= 1 {
            return latest;
        }
        let buf = &mut self.recent[i];
        if buf.len() == self.unload_average {
            buf.remove(0);
        }
        buf.push(latest);
        buf.iter().sum::<f64>() / buf.len() as f64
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::readout::WheelReading;
    use nalgebra::Isometry3;

    /// A reading at `t` with each wheel's footprint displaced by `slip_mm[i]` mm along x, fully loaded.
    fn reading(step: u64, t: f64, slip_mm: [f64; 3]) -> StepReadout {
        StepReadout {
            step,
            t,
            t_mid: t,
            iso_world_body: Isometry3::identity(),
            iso_world_deck: Isometry3::identity(),
            v_cog_world: Vector3::zeros(),
            w_body_world: Vector3::zeros(),
            wheels: slip_mm.map(|s| WheelReading {
                normal: 1e4,
                slip_deck: Vector3::new(s * 1e-3, 0.0, 0.0),
                ..WheelReading::default()
            }),
            body_contact_n: 0.0,
        }
    }

    /// Feeds `path(t)` at 100 Hz for `seconds`; the slip onsets' wheels and times.
    fn slips(
        detector: OnsetDetector,
        seconds: f64,
        path: impl Fn(f64) -> [f64; 3],
    ) -> Vec<(Wheel, f64)> {
        let mut d = detector;
        let mut out = Vec::new();
        for k in 0..(seconds * 100.0) as u64 {
            let t = k as f64 * 0.01;
            d.update(&reading(k + 1, t, path(t)), &mut out);
        }
        out.iter()
            .filter(|e| e.kind == OnsetKind::Slip)
            .map(|e| (e.wheel, e.t))
            .collect()
    }

    /// Ramps from 0 to `mm` over [t0, t0 + 0.1 s], then holds.
    fn ramp(t: f64, t0: f64, mm: f64) -> f64 {
        mm * ((t - t0) / 0.1).clamp(0.0, 1.0)
    }

    /// On tyres, footprints that slip 2 mm one at a time, seconds apart, are partial slips; two that slip together
    /// are a slide, each wheel's onset when it passes 1 mm with the other past it too.
    #[test]
    fn tyres_slide_when_two_footprints_slip_together_not_one_after_another() {
        let tyres = || OnsetDetector::new(0.0, 1e-3, 1e-3).with_slip_wheels(2);
        let ratchet = |t| [ramp(t, 5.0, 2.0), ramp(t, 1.0, 2.0), ramp(t, 9.0, 2.0)];
        assert!(slips(tyres(), 12.0, ratchet).is_empty());
        let together = |t| {
            [
                ramp(t, 5.0, 2.0),
                ramp(t, 1.0, 2.0) + ramp(t, 5.0, 2.0),
                0.0,
            ]
        };
        let got = slips(tyres(), 8.0, together);
        assert_eq!(got.len(), 2, "{got:?}");
        assert!(
            got.iter().all(|&(_, t)| (5.05..=5.07).contains(&t)),
            "{got:?}"
        );
        // On rigid wheels one wheel's displacement since the start is an onset by itself.
        let rigid = slips(OnsetDetector::new(0.0, 1e-3, 1e-3), 12.0, ratchet);
        assert_eq!(rigid.first().map(|s| s.0), Some(Wheel::P), "{rigid:?}");
    }
}
