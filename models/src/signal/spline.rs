//! Natural cubic spline through samples (tᵢ, yᵢ): C² everywhere, so a replayed record has a continuous
//! acceleration and its rate and acceleration are the exact derivatives of the interpolant.

use super::{Channel, Signal};

#[derive(Debug, Clone, PartialEq)]
pub struct CubicSpline {
    t: Vec<f64>,
    y: Vec<f64>,
    /// Second derivatives at the knots (natural: zero at both ends).
    m: Vec<f64>,
}

impl CubicSpline {
    /// The spline through `t` (strictly increasing, at least 2 samples) and `y`. Outside [t₀, tₙ] it holds the end
    /// value at zero rate; on [t₀, tₙ], ends included, it is the spline.
    ///
    /// # Panics
    /// If the lengths differ, fewer than 2 samples are given or `t` is not strictly increasing: callers validate
    /// files first and report such input with its line (see `csv_table`).
    pub fn new(t: Vec<f64>, y: Vec<f64>) -> Self {
        assert_eq!(t.len(), y.len(), "spline: one value per knot");
        assert!(t.len() >= 2, "spline: at least two knots");
        assert!(
            t.windows(2).all(|w| w[1] > w[0]),
            "spline: increasing knots"
        );
        let n = t.len();
        let mut m = vec![0.0; n];
        if n > 2 {
            // Tridiagonal system for the interior second derivatives (Thomas algorithm).
            let h: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
            let k = n - 2;
            let mut diag = vec![0.0; k];
            let mut rhs = vec![0.0; k];
            for i in 0..k {
                diag[i] = 2.0 * (h[i] + h[i + 1]);
                rhs[i] = 6.0 * ((y[i + 2] - y[i + 1]) / h[i + 1] - (y[i + 1] - y[i]) / h[i]);
            }
            for i in 1..k {
                let w = h[i] / diag[i - 1];
                diag[i] -= w * h[i];
                rhs[i] -= w * rhs[i - 1];
            }
            m[k] = rhs[k - 1] / diag[k - 1];
            for i in (0..k - 1).rev() {
                m[i + 1] = (rhs[i] - h[i + 1] * m[i + 2]) / diag[i];
            }
        }
        CubicSpline { t, y, m }
    }

    pub fn t_first(&self) -> f64 {
        self.t[0]
    }
    pub fn t_last(&self) -> f64 {
        self.t[self.t.len() - 1]
    }
}

impl Signal for CubicSpline {
    fn at(&self, t: f64) -> Channel {
        let n = self.t.len();
        // Outside the samples the end value holds; at the end knots themselves the spline's own rate (a record's
        // first sample is a run's start, and the deck is moving then).
        if t < self.t[0] {
            return Channel {
                value: self.y[0],
                ..Channel::default()
            };
        }
        if t > self.t[n - 1] {
            return Channel {
                value: self.y[n - 1],
                ..Channel::default()
            };
        }
        let i = (self.t.partition_point(|&k| k <= t) - 1).min(n - 2);
        let h = self.t[i + 1] - self.t[i];
        let a = (self.t[i + 1] - t) / h;
        let b = (t - self.t[i]) / h;
        let (m0, m1) = (self.m[i], self.m[i + 1]);
        let (y0, y1) = (self.y[i], self.y[i + 1]);
        Channel {
            value: a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0,
            rate: (y1 - y0) / h + ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0,
            accel: a * m0 + b * m1,
        }
    }
}
