//! Sums of harmonics sampled once on a uniform grid and read back by quintic Hermite interpolation.
//!
//! A run evaluates its deck motion and its wind a few times per step; summed directly, each of a sea state's or a
//! turbulent wind's hundreds of components costs a sine per evaluation. Sampled once, on a uniform grid each
//! component advances by a constant rotation e^{iωh} (one complex multiply a knot, no trigonometric call), and an
//! evaluation costs one quintic. The knots hold the exact value, rate and acceleration, so the interpolant and its
//! first two derivatives are continuous. For a component of amplitude A and angular frequency ω the Hermite
//! remainder f⁽⁶⁾/6!·h⁶·(u(1−u))³ and its derivatives give, to leading order, errors of A·(ωh)⁶/46080 in value,
//! A·ω·(ωh)⁵/13300 in rate and A·ω²·(ωh)⁴/1920 in acceleration (the maxima of (u(1−u))³ and of its first and
//! second derivatives, 1/64, 0.054 and 3/8, over 720), which [`step_for`] keeps far below every tolerance.

use super::{Channel, Harmonics};
use std::sync::OnceLock;

/// A grid step, s, that makes ωh = `OMEGA_H` at the highest angular frequency `omega_max` (rad/s): acceleration
/// errors below 1e-6 of each component's own (0.2⁴/1920 = 8.3e-7), values below 1e-9 (0.2⁶/46080 = 1.4e-9).
pub fn step_for(omega_max: f64) -> f64 {
    OMEGA_H / omega_max.max(1e-9)
}

const OMEGA_H: f64 = 0.2;
/// Knots per chunk. A chunk is computed when a time in it is first asked for, each component started exactly at the
/// chunk's first knot (which bounds the recurrence's accumulated rounding to ~1e-13): a scenario parsed to be
/// checked costs nothing, and a run pays for the times it reaches.
const CHUNK: usize = 512;
/// The longest span sampled, s; past it the sum is evaluated directly (a table of 4 h at the wind's step is ~22 MB).
pub const MAX_SPAN_S: f64 = 4.0 * 3600.0;

/// One component: (ωᵢ, εᵢ, [(aᵢd, bᵢd); N]), adding aᵢd·sin θᵢ + bᵢd·cos θᵢ, θᵢ = ωᵢ·t + εᵢ, to channel d.
pub type Component<const N: usize> = (f64, f64, [(f64, f64); N]);

/// `N` channels on the knots t₀ + k·h, k = 0 … n−1.
#[derive(Debug)]
pub struct Tabulated<const N: usize> {
    t0: f64,
    h: f64,
    n: usize,
    components: Vec<Component<N>>,
    /// Chunk c holds knots c·CHUNK ..= (c+1)·CHUNK (the next chunk's first too), so an interval lies in one chunk.
    chunks: Vec<OnceLock<Vec<[Channel; N]>>>,
}

impl<const N: usize> Tabulated<N> {
    /// The sum of `components` on the grid t₀ + k·h covering [t₀, t₁] (at most [`MAX_SPAN_S`] of it).
    pub fn of_components(components: Vec<Component<N>>, t0: f64, t1: f64, h: f64) -> Self {
        let span = (t1 - t0).clamp(0.0, MAX_SPAN_S);
        let n = (span / h).ceil() as usize + 2;
        Tabulated {
            t0,
            h,
            n,
            components,
            chunks: (0..(n - 2) / CHUNK + 1).map(|_| OnceLock::new()).collect(),
        }
    }

    fn chunk(&self, c: usize) -> Vec<[Channel; N]> {
        let first = c * CHUNK;
        let count = (CHUNK + 1).min(self.n - first);
        let mut knots = vec![[Channel::default(); N]; count];
        for &(w, eps, coef) in &self.components {
            let (rs, rc) = (w * self.h).sin_cos();
            let (mut s, mut c) = (w * (self.t0 + first as f64 * self.h) + eps).sin_cos();
            for knot in knots.iter_mut() {
                for (o, &(a, b)) in knot.iter_mut().zip(&coef) {
                    let v = a * s + b * c;
                    o.value += v;
                    o.rate += w * (a * c - b * s);
                    o.accel -= w * w * v;
                }
                // e^{iθ}·e^{iωh}.
                (s, c) = (s * rc + c * rs, c * rc - s * rs);
            }
        }
        knots
    }

    /// The channels at `t`; None outside the grid.
    pub fn at(&self, t: f64) -> Option<[Channel; N]> {
        let s = (t - self.t0) / self.h;
        if !(0.0..=(self.n - 1) as f64).contains(&s) {
            return None;
        }
        let i = (s as usize).min(self.n - 2);
        let u = s - i as f64;
        let knots = self.chunks[i / CHUNK].get_or_init(|| self.chunk(i / CHUNK));
        let (k0, k1) = (&knots[i % CHUNK], &knots[i % CHUNK + 1]);
        let (h, h2) = (self.h, self.h * self.h);
        let mut out = [Channel::default(); N];
        for ((o, a), b) in out.iter_mut().zip(k0).zip(k1) {
            // p(u) = Σ cⱼuʲ matching value, h·rate and h²·accel at u = 0 and 1.
            let (y0, d0, s0) = (a.value, h * a.rate, h2 * a.accel);
            let dy = b.value - y0 - d0 - 0.5 * s0;
            let dd = h * b.rate - d0 - s0;
            let ds = h2 * b.accel - s0;
            let c3 = 10.0 * dy - 4.0 * dd + 0.5 * ds;
            let c4 = -15.0 * dy + 7.0 * dd - ds;
            let c5 = 6.0 * dy - 3.0 * dd + 0.5 * ds;
            let p = y0 + u * (d0 + u * (0.5 * s0 + u * (c3 + u * (c4 + u * c5))));
            let dp = d0 + u * (s0 + u * (3.0 * c3 + u * (4.0 * c4 + u * 5.0 * c5)));
            let ddp = s0 + u * (6.0 * c3 + u * (12.0 * c4 + u * 20.0 * c5));
            *o = Channel {
                value: p,
                rate: dp / h,
                accel: ddp / h2,
            };
        }
        Some(out)
    }
}

impl Harmonics {
    /// This sum sampled over [t₀, t₁] at the step [`step_for`] its highest frequency needs.
    pub fn tabulated(&self, t0: f64, t1: f64) -> Tabulated<1> {
        let omega_max = self.0.iter().map(|c| c.omega).fold(0.0, f64::max);
        let components = self
            .0
            .iter()
            .map(|c| (c.omega, c.phase, [(c.amplitude, 0.0)]))
            .collect();
        Tabulated::of_components(components, t0, t1, step_for(omega_max))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::signal::{Harmonic, Signal};

    fn sum() -> Harmonics {
        Harmonics(vec![
            Harmonic {
                amplitude: 1.5,
                omega: 0.4,
                phase: 0.3,
            },
            Harmonic {
                amplitude: 0.7,
                omega: 2.0,
                phase: -1.1,
            },
            Harmonic {
                amplitude: 0.2,
                omega: 5.0,
                phase: 2.0,
            },
        ])
    }

    /// Between and at the knots, over 2000 s (98 chunks of 512 knots of recurrence), the table is the direct sum within the
    /// leading Hermite remainder summed over the components (+10 % for the next order), in value, rate and
    /// acceleration.
    #[test]
    fn the_table_is_the_sum_within_the_hermite_bound() {
        let f = sum();
        let table = f.tabulated(0.0, 2000.0);
        let h = step_for(5.0);
        let mut bound = [0.0; 3];
        for c in &f.0 {
            let (a, w) = (c.amplitude, c.omega);
            let wh: f64 = w * h;
            bound[0] += 1.1 * a * wh.powi(6) / 46080.0;
            bound[1] += 1.1 * a * w * wh.powi(5) / 13300.0;
            bound[2] += 1.1 * a * w * w * wh.powi(4) / 1920.0;
        }
        let mut worst = [0.0f64; 3];
        for k in 0..200_000 {
            let t = k as f64 * 0.01 + 0.0037;
            let (got, want) = (table.at(t).unwrap()[0], f.at(t));
            for (m, e) in worst.iter_mut().zip([
                got.value - want.value,
                got.rate - want.rate,
                got.accel - want.accel,
            ]) {
                *m = m.max(e.abs());
            }
        }
        for (m, b) in worst.iter().zip(bound) {
            assert!(*m < b, "{worst:?} against {bound:?}");
        }
        // The bound is the error's size, not loose by orders of magnitude.
        assert!(worst[2] > 0.5 * bound[2], "{worst:?} against {bound:?}");
    }

    #[test]
    fn outside_the_grid_there_is_no_value() {
        let table = sum().tabulated(10.0, 20.0);
        assert!(table.at(9.999).is_none() && table.at(20.5).is_none());
        let exact = sum().at(10.0);
        assert!((table.at(10.0).unwrap()[0].value - exact.value).abs() < 1e-12);
        assert!(table.at(20.0).is_some());
    }
}
