//! A slow drift that starts smoothly: zero until `start_s`, then a rate that blends in over `ramp_s` with a cubic
//! smoothstep (so the value is C² and its acceleration is bounded), then constant — e.g. a vessel's heading
//! drifting after a dynamic-positioning failure, or a wind direction coming round.

use super::{Channel, Signal};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Drift {
    /// Time the drift starts, s.
    pub start_s: f64,
    /// Final rate, units of the signal per s.
    pub rate: f64,
    /// Time over which the rate blends in, s (0: a rate step, value C⁰ only).
    pub ramp_s: f64,
    /// Largest |change| of the value (the drift stops there, blending out the same way); ∞ for none.
    pub max_change: f64,
}

impl Drift {
    /// Value, rate and acceleration of a drift of unit final rate that started `tau` seconds ago, with the ramp.
    fn unit(tau: f64, ramp: f64) -> Channel {
        if tau <= 0.0 {
            Channel::default()
        } else if tau < ramp {
            // rate = 3s² − 2s³ with s = τ/ramp; value = ∫ rate dτ = ramp·(s³ − s⁴/2).
            let s = tau / ramp;
            Channel {
                value: ramp * (s * s * s - 0.5 * s * s * s * s),
                rate: 3.0 * s * s - 2.0 * s * s * s,
                accel: (6.0 * s - 6.0 * s * s) / ramp,
            }
        } else {
            Channel {
                value: 0.5 * ramp + (tau - ramp),
                rate: 1.0,
                accel: 0.0,
            }
        }
    }
}

impl Signal for Drift {
    fn at(&self, t: f64) -> Channel {
        if self.rate == 0.0 {
            return Channel::default();
        }
        let ramp = self.ramp_s.max(0.0);
        let up = Drift::unit(t - self.start_s, ramp);
        if !self.max_change.is_finite() {
            return up * self.rate;
        }
        // Stop symmetrically: subtract a unit drift delayed by t_stop; the difference settles at t_stop·rate.
        let t_stop = self.max_change / self.rate.abs();
        let down = Drift::unit(t - self.start_s - t_stop, ramp);
        Channel {
            value: up.value - down.value,
            rate: up.rate - down.rate,
            accel: up.accel - down.accel,
        } * self.rate
    }
}
