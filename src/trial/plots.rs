//! SVG plots of an analysed trial (`plots/` in the trial's output folder), the paper's figures for a new trial:
//! - `ros.svg`: ROS_exp against ROS_mod per tipping axis (Fig. 14);
//! - `vertical.svg`: FZT_exp against FGZ_mod, and LIFT_exp over MPOG (Figs. 8–9);
//! - `lateral.svg`: FLAT_exp against FLAT_mod, and their residual (Figs. 11–13).
//!
//! At most [`MAX_POINTS`] points per line (every k-th sample): a plot to look at, not data (trial.csv has every
//! sample).

use super::series::{TrialSeries, AXES};
use crate::error::HarnessError;
use crate::svg::{s, write_svg, Area};
use plotters::prelude::*;
use std::path::Path;

/// Points per line, at most.
pub const MAX_POINTS: usize = 2000;

const EXP: RGBColor = RGBColor(220, 50, 40);
const MODEL: RGBColor = RGBColor(40, 110, 220);

/// One line of a panel: its legend, values (NaN: a gap), colour.
type Line<'a> = (&'a str, &'a [f64], RGBColor);

/// Writes the three plots into `dir`.
pub fn write_all(dir: &Path, s: &TrialSeries) -> Result<(), HarnessError> {
    let t = s.t();
    let ros: Vec<[Line; 2]> = (0..3)
        .map(|k| {
            [
                ("ROS_exp", s.ros_exp[k].as_slice(), EXP),
                ("ROS_mod", s.ros_mod[k].as_slice(), MODEL),
            ]
        })
        .collect();
    let titles: Vec<String> = AXES.iter().map(|a| format!("ROS, {a} axis")).collect();
    write_plot(
        &dir.join("ros.svg"),
        &format!(
            "{}: ROS_exp (measured loads) and ROS_mod (model), 1 s averages",
            s.name
        ),
        &t,
        &[
            (titles[0].as_str(), "ROS", &ros[0][..]),
            (titles[1].as_str(), "ROS", &ros[1][..]),
            (titles[2].as_str(), "ROS", &ros[2][..]),
        ],
    )?;
    let (fzt, fgz, lift) = (s.fzt_exp(), s.fgz_mod(), s.lift_exp());
    write_plot(
        &dir.join("vertical.svg"),
        &format!("{}: vertical loads", s.name),
        &t,
        &[
            (
                "sum of the wheel loads against m·a_z",
                "N",
                &[("FZT_exp", &fzt, EXP), ("FGZ_mod", &fgz, MODEL)],
            ),
            (
                "inferred main-rotor lift (MPOG)",
                "N",
                &[("LIFT_exp", &lift, EXP)],
            ),
        ],
    )?;
    let residual = s.flat_residual();
    write_plot(
        &dir.join("lateral.svg"),
        &format!(
            "{}: lateral force at the CoG (> 0 to starboard), 1 s averages",
            s.name
        ),
        &t,
        &[
            (
                "from S − P against the model",
                "N",
                &[
                    ("FLAT_exp", s.flat_exp, EXP),
                    ("FLAT_mod", s.flat_mod, MODEL),
                ],
            ),
            (
                "residual FLAT_exp − FLAT_mod",
                "N",
                &[("residual", &residual, BLACK)],
            ),
        ],
    )
}

/// A stack of panels sharing the time axis, written atomically.
fn write_plot(
    path: &Path,
    title: &str,
    t: &[f64],
    panels: &[(&str, &str, &[Line])],
) -> Result<(), HarnessError> {
    let height = 40 + 260 * panels.len() as u32;
    write_svg(path, (1000, height), |root| {
        let root = root.titled(title, ("sans-serif", 18)).map_err(s)?;
        let every = t.len().div_ceil(MAX_POINTS).max(1);
        for (area, (name, unit, lines)) in root.split_evenly((panels.len(), 1)).iter().zip(panels) {
            panel(area, name, unit, t, lines, every).map_err(s)?;
        }
        Ok(())
    })
}

fn panel<'b>(
    area: &Area<'b>,
    name: &str,
    unit: &str,
    t: &[f64],
    lines: &[Line],
    every: usize,
) -> Result<(), DrawingAreaErrorKind<<SVGBackend<'b> as DrawingBackend>::ErrorType>> {
    let finite = || {
        lines
            .iter()
            .flat_map(|l| l.1.iter().copied())
            .filter(|v| v.is_finite())
    };
    let (lo, hi) = finite().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    let (lo, hi) = if lo.is_finite() { (lo, hi) } else { (0.0, 1.0) };
    let pad = ((hi - lo) * 0.05).max(1e-9 * hi.abs().max(1.0));
    let (t0, t1) = (
        t.first().copied().unwrap_or(0.0),
        t.last().copied().unwrap_or(1.0),
    );
    let mut chart = ChartBuilder::on(area)
        .caption(name, ("sans-serif", 15))
        .margin(8)
        .x_label_area_size(30)
        .y_label_area_size(70)
        .build_cartesian_2d(t0..t1.max(t0 + 1e-9), (lo - pad)..(hi + pad))?;
    chart
        .configure_mesh()
        .x_desc("t, s (the loads' clock)")
        .y_desc(unit)
        .draw()?;
    for &(label, values, color) in lines {
        // NaN is a gap: one line per finite run.
        let points: Vec<(f64, f64)> = t
            .iter()
            .zip(values)
            .step_by(every)
            .map(|(&x, &y)| (x, y))
            .collect();
        // And a break in time (an excluded period) is a gap: past twice the median step between points.
        let mut steps: Vec<f64> = points.windows(2).map(|w| w[1].0 - w[0].0).collect();
        steps.sort_by(f64::total_cmp);
        let gap = 2.0 * steps.get(steps.len() / 2).copied().unwrap_or(f64::INFINITY);
        let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
        for (k, &p) in points.iter().enumerate() {
            let broken = !p.1.is_finite() || (k > 0 && p.0 - points[k - 1].0 > gap);
            if broken && !runs.last().is_some_and(Vec::is_empty) {
                runs.push(Vec::new());
            }
            if p.1.is_finite() {
                runs.last_mut().expect("one run at least").push(p);
            }
        }
        let mut first = true;
        for run in runs.iter().filter(|r| !r.is_empty()) {
            let series = chart.draw_series(LineSeries::new(run.iter().copied(), color))?;
            if first {
                series
                    .label(label)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
                first = false;
            }
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
}
