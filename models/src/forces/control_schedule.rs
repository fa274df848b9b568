//! Cyclic inputs over time (section 5.4: controls drifting, or knocked out of centre): a piecewise-linear schedule
//! of (time, longitudinal, lateral) points, held constant before the first and after the last. A step ("knocked")
//! is two points a short time apart.

#[derive(Debug, Clone, PartialEq, Default)]
pub struct ControlSchedule {
    /// (t s, c_lon, c_lat), t strictly increasing; empty: central controls.
    pub points: Vec<(f64, f64, f64)>,
}

impl ControlSchedule {
    /// A constant input.
    pub fn constant(c_lon: f64, c_lat: f64) -> Self {
        ControlSchedule {
            points: vec![(0.0, c_lon, c_lat)],
        }
    }

    /// (c_lon, c_lat) at `t`.
    pub fn at(&self, t: f64) -> (f64, f64) {
        let p = &self.points;
        match p.len() {
            0 => (0.0, 0.0),
            _ if t <= p[0].0 => (p[0].1, p[0].2),
            n if t >= p[n - 1].0 => (p[n - 1].1, p[n - 1].2),
            _ => {
                let i = p.partition_point(|q| q.0 <= t) - 1;
                let (a, b) = (p[i], p[i + 1]);
                let s = (t - a.0) / (b.0 - a.0);
                (a.1 + s * (b.1 - a.1), a.2 + s * (b.2 - a.2))
            }
        }
    }
}
