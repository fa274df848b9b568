//! A pulse of acceleration: `amplitude` from `start_s` for `duration_s`, with optional smooth edges — the deck
//! motion of the rocking-body test (a rigid body on its wheels overturns only if the pulse is long enough).
//!
//! Each edge blends the acceleration in (or out) over `edge_s` with a cubic smoothstep. The falling edge starts at
//! `start_s + duration_s`, the rising one at `start_s`, so the velocity change is `amplitude·duration_s` whatever the
//! edges (the rise's deficit equals the fall's excess); with `edge_s = 0` the acceleration is rectangular and the
//! velocity C⁰ with kinks only.

use super::{Channel, Signal};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pulse {
    /// Acceleration during the pulse, units of the signal per s².
    pub amplitude: f64,
    pub start_s: f64,
    /// The acceleration's integral over the pulse divided by `amplitude`, s.
    pub duration_s: f64,
    /// Time over which each edge blends in or out, s (0: rectangular).
    pub edge_s: f64,
}

impl Pulse {
    /// A unit step of acceleration that started `tau` seconds ago, blended over `edge` (value, rate, accel of its
    /// double integral).
    fn unit_step(tau: f64, edge: f64) -> Channel {
        if tau <= 0.0 {
            return Channel::default();
        }
        if tau < edge {
            // accel = 3s² − 2s³ (s = τ/edge); rate = edge·(s³ − s⁴/2); value = edge²·(s⁴/4 − s⁵/10).
            let s = tau / edge;
            let (s2, s3) = (s * s, s * s * s);
            return Channel {
                value: edge * edge * (0.25 * s3 * s - 0.1 * s3 * s2),
                rate: edge * (s3 - 0.5 * s3 * s),
                accel: 3.0 * s2 - 2.0 * s3,
            };
        }
        // Past the edge: the blend's end state carried on at unit acceleration.
        let (v0, x0) = (0.5 * edge, 0.15 * edge * edge);
        let d = tau - edge;
        Channel {
            value: x0 + v0 * d + 0.5 * d * d,
            rate: v0 + d,
            accel: 1.0,
        }
    }
}

impl Signal for Pulse {
    fn at(&self, t: f64) -> Channel {
        let edge = self.edge_s.max(0.0);
        let up = Pulse::unit_step(t - self.start_s, edge);
        let down = Pulse::unit_step(t - self.start_s - self.duration_s, edge);
        Channel {
            value: up.value - down.value,
            rate: up.rate - down.rate,
            accel: up.accel - down.accel,
        } * self.amplitude
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Value, rate and acceleration agree with central differences of each other, and the velocity change is
    /// amplitude × duration, with and without edges.
    #[test]
    fn a_pulse_is_consistently_differentiated_and_changes_the_velocity_by_its_area() {
        for edge_s in [0.0, 0.05] {
            let p = Pulse {
                amplitude: 3.0,
                start_s: 0.5,
                duration_s: 0.2,
                edge_s,
            };
            let h = 1e-6;
            for k in 0..200 {
                let t = 0.4 + k as f64 * 0.002 + 1e-4;
                let (a, b, c) = (p.at(t - h), p.at(t), p.at(t + h));
                assert!(
                    ((c.value - a.value) / (2.0 * h) - b.rate).abs() < 1e-6,
                    "rate at {t}"
                );
                assert!(
                    ((c.rate - a.rate) / (2.0 * h) - b.accel).abs() < 1e-5,
                    "accel at {t}"
                );
            }
            assert!((p.at(2.0).rate - 3.0 * 0.2).abs() < 1e-12);
            assert!(p.at(2.0).accel.abs() < 1e-12 && p.at(0.6).accel == 3.0);
            assert_eq!(p.at(0.5), Channel::default());
        }
    }
}
