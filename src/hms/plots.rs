//! The HMS record's SVG plots (`plots/` in the output folder):
//! - `msi_wsi.svg`: the MSI–WSI trace over the record against the generic limit line, coloured by landing status;
//! - `hms_time.svg`: MSI and WSI, SHR, and the inclination maximum over time, the landing status beneath.
//!
//! The points are kept in constant memory: past [`MAX_POINTS`], every other one is dropped and the stride doubled
//! (a plot to look at; `hms.csv` has every update).

use super::monitor::{HmsRow, HmsSettings};
use super::status::Light;
use crate::error::HarnessError;
use crate::svg::{s, write_svg, Area};
use plotters::prelude::*;
use std::path::Path;

pub const MAX_POINTS: usize = 4000;

#[derive(Debug, Clone, Copy)]
struct Point {
    t: f64,
    msi: Option<f64>,
    wsi: Option<f64>,
    shr: Option<f64>,
    incl: Option<f64>,
    light: Light,
}

#[derive(Debug, Default)]
pub struct PlotPoints {
    points: Vec<Point>,
    stride: u64,
    seen: u64,
}

impl PlotPoints {
    pub fn push(&mut self, r: &HmsRow) {
        let stride = self.stride.max(1);
        if self.seen.is_multiple_of(stride) {
            self.points.push(Point {
                t: r.t_s,
                msi: r.msi,
                wsi: r.wsi_pct,
                shr: r.shr_m_s,
                incl: r.inclination_max_deg,
                light: r.landing_status,
            });
            if self.points.len() > MAX_POINTS {
                let kept: Vec<Point> = self.points.iter().step_by(2).copied().collect();
                self.points = kept;
                self.stride = stride * 2;
            }
        }
        self.seen += 1;
    }
}

fn colour(l: Light) -> RGBColor {
    let [r, g, b] = l.rgb();
    RGBColor(r, g, b)
}

pub fn write_plots(dir: &Path, p: &PlotPoints, settings: &HmsSettings) -> Result<(), HarnessError> {
    write_svg(&dir.join("msi_wsi.svg"), (800, 700), |root| {
        chart(root, p, settings)
    })?;
    write_svg(&dir.join("hms_time.svg"), (1100, 900), |root| {
        history(root, p)
    })
}

fn chart(root: &Area, p: &PlotPoints, settings: &HmsSettings) -> Result<(), String> {
    let wsi_top = p
        .points
        .iter()
        .filter_map(|q| q.wsi)
        .fold(120.0f64, f64::max);
    let msi_top = p
        .points
        .iter()
        .filter_map(|q| q.msi)
        .fold(120.0f64, f64::max);
    let mut c = ChartBuilder::on(root)
        .caption(
            "MSI against WSI over the record, and the generic limit",
            ("sans-serif", 20),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(0.0..wsi_top, 0.0..msi_top)
        .map_err(s)?;
    c.configure_mesh()
        .x_desc("WSI, % (10-min mean wind at helideck height + 10 m over the WSI limit)")
        .y_desc("MSI (20-min maximum)")
        .draw()
        .map_err(s)?;
    // MSI/msi_max + WSI/100 = 1, and MSI ≤ 100.
    let m = settings.msi_max;
    c.draw_series(LineSeries::new(
        [
            (0.0, m.min(100.0)),
            (100.0 * (1.0 - m.min(100.0) / m), m.min(100.0)),
            (100.0, 0.0),
        ],
        BLACK.stroke_width(2),
    ))
    .map_err(s)?
    .label(format!("generic limit: MSI/{m} + WSI/100 = 1, MSI ≤ 100"))
    .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK.stroke_width(2)));
    for light in [Light::Blue, Light::Amber, Light::Red, Light::Off] {
        let pts: Vec<(f64, f64)> = p
            .points
            .iter()
            .filter(|q| q.light == light)
            .filter_map(|q| Some((q.wsi?, q.msi?)))
            .collect();
        if pts.is_empty() {
            continue;
        }
        let col = colour(light);
        c.draw_series(pts.into_iter().map(|xy| Circle::new(xy, 2, col.filled())))
            .map_err(s)?
            .label(format!("landing status {}", light.name()))
            .legend(move |(x, y)| Circle::new((x + 10, y), 4, col.filled()));
    }
    c.configure_series_labels()
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(s)
}

fn history(root: &Area, p: &PlotPoints) -> Result<(), String> {
    let (t0, t1) = match (p.points.first(), p.points.last()) {
        (Some(a), Some(b)) if b.t > a.t => (a.t, b.t),
        (Some(a), _) => (a.t, a.t + 1.0),
        _ => (0.0, 1.0),
    };
    let panels = root.split_evenly((4, 1));
    type Get = fn(&Point) -> Option<f64>;
    type Panel<'a> = (&'a str, &'a str, Vec<(&'a str, Get, RGBColor)>);
    let series: [Panel; 3] = [
        (
            "MSI and WSI",
            "MSI, WSI %",
            vec![
                ("MSI", |q| q.msi, RGBColor(200, 40, 40)),
                ("WSI %", |q| q.wsi, RGBColor(40, 90, 220)),
            ],
        ),
        (
            "significant heave rate",
            "SHR, m/s",
            vec![("SHR", |q| q.shr, RGBColor(30, 140, 60))],
        ),
        (
            "inclination, 20-min maximum",
            "degrees",
            vec![("inclination", |q| q.incl, RGBColor(120, 60, 160))],
        ),
    ];
    for (area, (title, unit, lines)) in panels.iter().zip(series) {
        let top = lines
            .iter()
            .flat_map(|(_, get, _)| p.points.iter().filter_map(get))
            .fold(1e-3f64, f64::max);
        let mut c = ChartBuilder::on(area)
            .caption(title, ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(55)
            .build_cartesian_2d(t0..t1, 0.0..top * 1.1)
            .map_err(s)?;
        c.configure_mesh()
            .x_desc("t, s")
            .y_desc(unit)
            .draw()
            .map_err(s)?;
        for (label, get, col) in lines {
            // A gap (an invalid quantity) breaks the line.
            let mut run: Vec<(f64, f64)> = Vec::new();
            let mut runs = Vec::new();
            for q in &p.points {
                match get(q) {
                    Some(v) => run.push((q.t, v)),
                    None if !run.is_empty() => runs.push(std::mem::take(&mut run)),
                    None => {}
                }
            }
            runs.push(run);
            for (k, r) in runs.into_iter().enumerate() {
                let drawn = c
                    .draw_series(LineSeries::new(r, col.stroke_width(2)))
                    .map_err(s)?;
                if k == 0 {
                    drawn.label(label).legend(move |(x, y)| {
                        PathElement::new([(x, y), (x + 20, y)], col.stroke_width(2))
                    });
                }
            }
        }
        c.configure_series_labels()
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .draw()
            .map_err(s)?;
    }
    let mut c = ChartBuilder::on(&panels[3])
        .caption("landing status", ("sans-serif", 16))
        .margin(8)
        .x_label_area_size(30)
        .y_label_area_size(55)
        .build_cartesian_2d(t0..t1, 0.0..1.0)
        .map_err(s)?;
    c.configure_mesh()
        .x_desc("t, s")
        .disable_y_mesh()
        .draw()
        .map_err(s)?;
    c.draw_series(
        p.points
            .windows(2)
            .map(|w| Rectangle::new([(w[0].t, 0.0), (w[1].t, 1.0)], colour(w[0].light).filled())),
    )
    .map_err(s)?;
    Ok(())
}
