//! `plots/ros.svg` of a run: every mode's ROS against time — the simulation's (from the measured wheel forces) and
//! both analytic models' — with the ROS = 0 line and each side's first zero crossing marked; for papers and for
//! readers without the viewer. At most [`MAX_POINTS`] points per line (timeseries.csv has every step).

use crate::comparison::Comparison;
use crate::error::HarnessError;
use crate::modes::Mode;
use crate::runner::Sample;
use crate::svg::{s, write_svg};
use helistab_analytic::Fidelity;
use plotters::prelude::*;
use std::path::Path;

pub const MAX_POINTS: usize = 2000;

/// Line name and colour of each side: the simulation and the two analytic models.
const SIDES: [(&str, RGBColor); 3] = [
    ("sim", RGBColor(230, 60, 40)),
    ("rigid body", RGBColor(40, 120, 230)),
    ("point mass", RGBColor(150, 150, 150)),
];

/// The plotted points of a run, taken as it goes: every n-th step's ROS of each side, for at most [`MAX_POINTS`]
/// per line over the planned steps.
#[derive(Debug)]
pub struct RosTrace {
    every: u64,
    /// Per picked step: its end time, and the ROS of each side (sim, rigid body, point mass).
    points: Vec<(f64, [crate::modes::ModeRos; 3])>,
    t_end: f64,
}

impl RosTrace {
    pub fn new(planned_steps: u64) -> Self {
        let every = planned_steps.div_ceil(MAX_POINTS as u64).max(1);
        RosTrace {
            every,
            points: Vec::with_capacity(MAX_POINTS.min(planned_steps as usize) + 1),
            t_end: 0.0,
        }
    }

    pub fn push(&mut self, s: &Sample) {
        // Steps count from 1: the first, then every n-th.
        if (s.sim.step - 1).is_multiple_of(self.every) {
            let ros = &s.analytic.ros;
            let sides = [
                s.ros_sim,
                ros[Fidelity::RigidBody as usize],
                ros[Fidelity::PointMass as usize],
            ];
            self.points.push((s.sim.t, sides));
        }
        self.t_end = s.sim.t;
    }
}

pub fn write(
    path: &Path,
    name: &str,
    trace: &RosTrace,
    c: &Comparison,
) -> Result<(), HarnessError> {
    let t_end = trace.t_end.max(1e-9);
    write_svg(path, (1000, 40 + 220 * Mode::ALL.len() as u32), |root| {
        let root = root
            .titled(
                &format!("{name}: ROS of every mode, simulation and analytic models"),
                ("sans-serif", 18),
            )
            .map_err(s)?;
        for (area, mode) in root
            .split_evenly((Mode::ALL.len(), 1))
            .iter()
            .zip(Mode::ALL)
        {
            let lines: [Vec<(f64, f64)>; 3] = [0, 1, 2].map(|side| {
                trace
                    .points
                    .iter()
                    .filter_map(|(t, sides)| Some((*t, sides[side].get(mode)?)))
                    .collect()
            });
            let (lo, hi) = lines
                .iter()
                .flatten()
                .fold((0.0f64, 0.0f64), |(a, b), p| (a.min(p.1), b.max(p.1)));
            let pad = 0.05 * (hi - lo).max(1e-3);
            let mut chart = ChartBuilder::on(area)
                .margin(10)
                .x_label_area_size(35)
                .y_label_area_size(55)
                .caption(mode.name(), ("sans-serif", 14))
                .build_cartesian_2d(0.0..t_end, (lo - pad)..(hi + pad))
                .map_err(s)?;
            chart
                .configure_mesh()
                .x_desc("time, s")
                .y_desc("ROS")
                .draw()
                .map_err(s)?;
            chart
                .draw_series(LineSeries::new([(0.0, 0.0), (t_end, 0.0)], BLACK.mix(0.3)))
                .map_err(s)?;
            // The simulation drawn last, on top.
            for ((label, colour), line) in SIDES.iter().zip(&lines).rev() {
                chart
                    .draw_series(LineSeries::new(line.iter().copied(), colour))
                    .map_err(s)?
                    .label(*label)
                    .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], colour));
            }
            // Each side's first zero crossing of this mode.
            let crossings = c
                .sim_crossings
                .iter()
                .filter(|z| z.mode == mode)
                .map(|z| (z.t, SIDES[0].1))
                .chain(c.zero_crossings.iter().filter(|z| z.mode == mode).map(|z| {
                    (
                        z.t,
                        if z.fidelity == Fidelity::RigidBody {
                            SIDES[1].1
                        } else {
                            SIDES[2].1
                        },
                    )
                }));
            chart
                .draw_series(crossings.map(|(t, colour)| Circle::new((t, 0.0), 4, colour.filled())))
                .map_err(s)?;
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .border_style(BLACK)
                .background_style(WHITE.mix(0.9))
                .draw()
                .map_err(s)?;
        }
        Ok(())
    })
}
