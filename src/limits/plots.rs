//! SVG plots of `limits` (`plots/` in the output folder), plotters' SVG backend as the trial plots:
//! - `wind_limits.svg`: a polar plot of the critical wind speed (least over the modes) against RWD, one line per
//!   MMS level, each point coloured by its governing mode;
//! - `envelope.svg`: critical MMS against wind speed for the cardinal RWDs (head, beam starboard, tail, beam port),
//!   one panel each, one line per mode;
//! - `motion_polar.svg`: the still-air critical MMS against θ_h, one line per mode;
//! - `msi_wsi_limit.svg`: the type's MSI/WSI limit curve per relative wind sector against the generic line
//!   MSI/91 + WSI/100 = 1.

use super::file::LimitsSpec;
use super::output::mode_names;
use super::Limits;
use crate::error::HarnessError;
use crate::hms::msi_wsi_limit::{MsiWsiLimit, GENERIC_MSI_MAX};
use crate::svg::{s, write_svg as write, Area};
use plotters::prelude::*;
use std::path::Path;

const MODE_COLOURS: [RGBColor; 5] = [
    RGBColor(220, 50, 40),
    RGBColor(40, 110, 220),
    RGBColor(30, 160, 60),
    RGBColor(150, 60, 180),
    RGBColor(230, 140, 20),
];
const LEVEL_COLOURS: [RGBColor; 6] = [
    RGBColor(0, 0, 0),
    RGBColor(90, 90, 90),
    RGBColor(0, 120, 140),
    RGBColor(140, 90, 0),
    RGBColor(120, 0, 90),
    RGBColor(60, 60, 160),
];

/// Writes the three plots into `dir`.
pub fn write_all(dir: &Path, spec: &LimitsSpec, l: &Limits) -> Result<(), HarnessError> {
    if !l.wind_limits.is_empty() {
        write(&dir.join("wind_limits.svg"), (900, 900), |a| {
            wind_limits(a, spec, l)
        })?;
    }
    if !l.envelope.is_empty() {
        write(&dir.join("envelope.svg"), (1100, 900), |a| {
            envelope(a, spec, l)
        })?;
    }
    if !l.motion_polar.is_empty() {
        write(&dir.join("motion_polar.svg"), (1000, 500), |a| {
            motion_polar(a, spec, l)
        })?;
    }
    if !l.msi_wsi.is_empty() {
        write(&dir.join("msi_wsi_limit.svg"), (900, 700), |a| {
            msi_wsi_limit(a, spec, l)
        })?;
    }
    Ok(())
}

fn msi_wsi_limit(root: &Area<'_>, spec: &LimitsSpec, l: &Limits) -> Result<(), String> {
    let msi_top = l
        .msi_wsi
        .iter()
        .flat_map(|c| c.points.iter().filter_map(|p| p.msi))
        .fold(100.0f64, f64::max)
        * 1.05;
    let wsi_top = l
        .msi_wsi
        .iter()
        .flat_map(|c| c.points.iter().map(|p| p.wsi_pct))
        .fold(100.0f64, f64::max);
    let margin = spec.msi_wsi.as_ref().map_or(0.0, |m| m.ros_margin);
    let mut chart = ChartBuilder::on(root)
        .caption(
            format!(
                "{}: type-specific MSI/WSI limit (ROS = {margin}) per relative wind sector, and the generic limit",
                spec.name
            ),
            ("sans-serif", 15),
        )
        .margin(20)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(0.0..wsi_top, 0.0..msi_top)
        .map_err(s)?;
    chart
        .configure_mesh()
        .x_desc("WSI, % (100 × the 10-min mean wind at helideck + 10 m / 43 kt)")
        .y_desc("MSI (10·atan(MMS), degrees)")
        .draw()
        .map_err(s)?;
    let generic = MsiWsiLimit::Generic {
        msi_max: GENERIC_MSI_MAX,
    };
    chart
        .draw_series(LineSeries::new(
            (0..=100).filter_map(|w| Some((w as f64, generic.msi_at(w as f64)?))),
            BLACK.stroke_width(2),
        ))
        .map_err(s)?
        .label(format!(
            "generic limit: MSI/{GENERIC_MSI_MAX} + WSI/100 = 1"
        ))
        .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK.stroke_width(2)));
    for (k, c) in l.msi_wsi.iter().enumerate() {
        let col = LEVEL_COLOURS[(k + 2) % LEVEL_COLOURS.len()];
        let pts: Vec<(f64, f64)> = c
            .points
            .iter()
            .filter_map(|p| Some((p.wsi_pct, p.msi?)))
            .collect();
        chart
            .draw_series(LineSeries::new(pts.clone(), col.stroke_width(2)))
            .map_err(s)?
            .label(format!(
                "{}: RWD within ±{}° of the nose",
                spec.name, c.half_width_deg
            ))
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], col.stroke_width(2)));
        chart
            .draw_series(pts.into_iter().map(|p| Circle::new(p, 2, col.filled())))
            .map_err(s)?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()
        .map_err(s)
}

fn wind_limits(root: &Area<'_>, spec: &LimitsSpec, l: &Limits) -> Result<(), String> {
    let top = spec.wind.last().copied().unwrap_or(1.0).max(1e-9);
    let r = top * 1.08;
    let mut chart = ChartBuilder::on(root)
        .caption(
            format!(
                "{}: critical wind speed, m/s, against relative wind direction (head up, starboard right); colour of a point: its governing mode",
                spec.name
            ),
            ("sans-serif", 14),
        )
        .margin(20)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(-r..r, -r..r)
        .map_err(s)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("wind speed from starboard, m/s (U·sin RWD)")
        .y_desc("wind speed from ahead, m/s (U·cos RWD)")
        .draw()
        .map_err(s)?;
    // Speed rings every quarter of the top speed.
    for k in 1..=4 {
        let rr = top * k as f64 / 4.0;
        chart
            .draw_series(LineSeries::new(
                (0..=72).map(|i| {
                    let a = (i as f64 * 5.0).to_radians();
                    (rr * a.sin(), rr * a.cos())
                }),
                RGBColor(200, 200, 200),
            ))
            .map_err(s)?;
    }
    let names = mode_names();
    let mut levels: Vec<f64> = l.wind_limits.iter().map(|w| w.mms).collect();
    levels.sort_by(f64::total_cmp);
    levels.dedup();
    for (k, &mms) in levels.iter().enumerate() {
        let colour = LEVEL_COLOURS[k % LEVEL_COLOURS.len()];
        let rows: Vec<_> = l.wind_limits.iter().filter(|w| w.mms == mms).collect();
        let point = |rwd_deg: f64, u: f64| {
            let a = rwd_deg.to_radians();
            (u * a.sin(), u * a.cos())
        };
        let mut first = true;
        // A gap where the helicopter holds to the top speed.
        let runs: Vec<Vec<(f64, f64)>> = rows
            .split(|w| w.governing().is_none())
            .filter(|r| !r.is_empty())
            .map(|r| {
                r.iter()
                    .map(|w| {
                        let g = w.governing().expect("split on none");
                        point(w.rwd_deg, w.critical_wind_m_s[g].expect("governing"))
                    })
                    .collect()
            })
            .collect();
        for run in runs {
            let series = chart
                .draw_series(LineSeries::new(run, colour.stroke_width(2)))
                .map_err(s)?;
            if first {
                series.label(format!("MMS {mms}")).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                });
                first = false;
            }
        }
        chart
            .draw_series(rows.iter().filter_map(|w| {
                let g = w.governing()?;
                let (x, y) = point(w.rwd_deg, w.critical_wind_m_s[g]?);
                Some(Circle::new((x, y), 3, MODE_COLOURS[g].filled()))
            }))
            .map_err(s)?;
    }
    for (i, n) in names.iter().enumerate() {
        let c = MODE_COLOURS[i];
        chart
            .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
            .map_err(s)?
            .label(format!("governing: {n}"))
            .legend(move |(x, y)| Circle::new((x + 10, y), 4, c.filled()));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(s)
}

/// One chart of per-mode lines against `x`.
fn mode_lines(
    area: &Area<'_>,
    caption: &str,
    x_desc: &str,
    x: &[f64],
    lines: &[Vec<Option<f64>>; 5],
) -> DrawResultAny {
    let finite = lines
        .iter()
        .flatten()
        .flatten()
        .copied()
        .filter(|v| v.is_finite());
    let hi = finite.fold(0.0_f64, f64::max).max(0.1) * 1.05;
    let (x0, x1) = (
        x.iter().copied().fold(f64::INFINITY, f64::min),
        x.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    );
    let (x0, x1) = if x0.is_finite() {
        (x0, x1.max(x0 + 1e-9))
    } else {
        (0.0, 1.0)
    };
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 15))
        .margin(8)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, 0.0..hi)
        .map_err(s)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc("critical MMS = a_h/a_z, –")
        .draw()
        .map_err(s)?;
    for (i, name) in mode_names().iter().enumerate() {
        let colour = MODE_COLOURS[i];
        let points: Vec<(f64, Option<f64>)> =
            x.iter().copied().zip(lines[i].iter().copied()).collect();
        let mut first = true;
        for run in points.split(|p| p.1.is_none()).filter(|r| !r.is_empty()) {
            let series = chart
                .draw_series(LineSeries::new(
                    run.iter().map(|&(a, b)| (a, b.expect("split on none"))),
                    colour.stroke_width(2),
                ))
                .map_err(s)?;
            if first {
                series.label(*name).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                });
                first = false;
            }
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(s)
}

type DrawResultAny = Result<(), String>;

fn envelope(root: &Area<'_>, spec: &LimitsSpec, l: &Limits) -> Result<(), String> {
    let root = root
        .titled(
            &format!(
                "{}: critical MMS against wind speed (least over θ_h)",
                spec.name
            ),
            ("sans-serif", 18),
        )
        .map_err(s)?;
    let n = spec.wind.len();
    let panels = [
        (0.0, "head wind (RWD 0°)"),
        (90.0, "beam wind from starboard (RWD 90°)"),
        (180.0, "tail wind (RWD 180°)"),
        (270.0, "beam wind from port (RWD −90°)"),
    ];
    for (area, (target, label)) in root.split_evenly((2, 2)).iter().zip(panels) {
        let Some(i) = nearest_angle(&spec.rwd_deg, target) else {
            continue;
        };
        let rows = &l.envelope[i * n..(i + 1) * n];
        let lines: [Vec<Option<f64>>; 5] =
            std::array::from_fn(|m| rows.iter().map(|r| r.critical[m].map(|c| c.mms)).collect());
        mode_lines(
            area,
            &format!("{label}: grid RWD {}°", spec.rwd_deg[i]),
            "wind speed, m/s",
            &spec.wind,
            &lines,
        )?;
    }
    Ok(())
}

fn nearest_angle(values: &[f64], target: f64) -> Option<usize> {
    let d = |v: f64| {
        let x = (v - target).rem_euclid(360.0);
        x.min(360.0 - x)
    };
    (0..values.len()).min_by(|&a, &b| d(values[a]).total_cmp(&d(values[b])))
}

fn motion_polar(root: &Area<'_>, spec: &LimitsSpec, l: &Limits) -> Result<(), String> {
    let x: Vec<f64> = l.motion_polar.iter().map(|r| r.theta_h_deg).collect();
    let lines: [Vec<Option<f64>>; 5] =
        std::array::from_fn(|m| l.motion_polar.iter().map(|r| r.critical[m]).collect());
    mode_lines(
        root,
        &format!(
            "{}: still-air critical MMS against θ_h (rotors {})",
            spec.name,
            spec.rotors_name()
        ),
        "θ_h, degrees from starboard towards aft",
        &x,
        &lines,
    )
}
