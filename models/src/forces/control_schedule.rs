//! Control inputs over time (section 5.4: controls drifting, or knocked out of centre): a piecewise-linear schedule
//! of (time, longitudinal cyclic, lateral cyclic, pedal) points, held constant before the first and after the last.
//! A step ("knocked") is two points a short time apart.

/// The pilot's inputs at one instant, – (0 = central).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ControlInputs {
    pub cyclic_lon: f64,
    pub cyclic_lat: f64,
    pub pedal: f64,
}

impl ControlInputs {
    fn lerp(a: &Self, b: &Self, s: f64) -> Self {
        ControlInputs {
            cyclic_lon: a.cyclic_lon + s * (b.cyclic_lon - a.cyclic_lon),
            cyclic_lat: a.cyclic_lat + s * (b.cyclic_lat - a.cyclic_lat),
            pedal: a.pedal + s * (b.pedal - a.pedal),
        }
    }
}

#[derive(Debug, Clone, PartialEq, Default)]
pub struct ControlSchedule {
    /// (t s, inputs), t strictly increasing; empty: central controls.
    pub points: Vec<(f64, ControlInputs)>,
}

impl ControlSchedule {
    /// A constant input.
    pub fn constant(inputs: ControlInputs) -> Self {
        ControlSchedule {
            points: vec![(0.0, inputs)],
        }
    }

    /// The inputs at `t`.
    pub fn at(&self, t: f64) -> ControlInputs {
        let p = &self.points;
        match p.len() {
            0 => ControlInputs::default(),
            _ if t <= p[0].0 => p[0].1,
            n if t >= p[n - 1].0 => p[n - 1].1,
            _ => {
                let i = p.partition_point(|q| q.0 <= t) - 1;
                let (a, b) = (&p[i], &p[i + 1]);
                ControlInputs::lerp(&a.1, &b.1, (t - a.0) / (b.0 - a.0))
            }
        }
    }
}
