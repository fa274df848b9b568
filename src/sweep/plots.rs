//! SVG plots of a sweep (`plots/` in its output folder):
//! - a grid over one parameter: each metric against it (`<metric>.svg`);
//! - a grid over two or more: a heat map of each metric over the first two parameters, the cell's value written
//!   in it, one map per combination of the other parameters' values (`<metric>[__key=value…].svg`);
//! - a sampled design: the simulated first onset time against each analytic model's (`onset_t_<model>.svg`) and a
//!   histogram of their difference (`onset_dt_<model>.svg`).

use super::file::{Metric, Sweep, Values};
use super::record::PointRecord;
use crate::error::HarnessError;
use crate::svg::{s, write_svg, Area};
use helistab_analytic::Fidelity;
use plotters::prelude::*;
use plotters::style::colors::colormaps::ViridisRGB;
use std::path::Path;

const NO_VALUE: RGBColor = RGBColor(225, 225, 225);
const SIM: RGBColor = RGBColor(40, 110, 220);

pub fn write_all(dir: &Path, sweep: &Sweep, records: &[PointRecord]) -> Result<(), HarnessError> {
    let done: Vec<&PointRecord> = records.iter().filter(|r| r.has_verdict()).collect();
    if done.is_empty() {
        return Ok(());
    }
    if sweep.design.is_sampled() {
        for model in Fidelity::ALL.map(|f| f.name()) {
            let pairs: Vec<(f64, f64)> = done
                .iter()
                .filter_map(|r| Some((r.onset_t(Some(model))?, r.onset_t(None)?)))
                .collect();
            if pairs.is_empty() {
                continue;
            }
            write_svg(&dir.join(format!("onset_t_{model}.svg")), (800, 800), |a| {
                onset_scatter(a, sweep, model, &pairs)
            })?;
            let dts: Vec<f64> = pairs.iter().map(|(m, s)| s - m).collect();
            write_svg(
                &dir.join(format!("onset_dt_{model}.svg")),
                (900, 600),
                |a| histogram(a, sweep, model, &dts),
            )?;
        }
        return Ok(());
    }
    for m in &sweep.metrics {
        if sweep.parameters.len() == 1 {
            write_svg(&dir.join(format!("{}.svg", m.name)), (900, 600), |a| {
                against_one(a, sweep, m, &done)
            })?;
        } else {
            for facet in facets(sweep) {
                let cells: Vec<&PointRecord> = done
                    .iter()
                    .copied()
                    .filter(|r| facet.iter().all(|(k, v)| r.parameters.get(k) == Some(v)))
                    .collect();
                let suffix: String = facet
                    .iter()
                    .map(|(k, v)| format!("__{k}={}", label(v)))
                    .collect();
                let file = format!("{}{}.svg", m.name, sanitise(&suffix));
                write_svg(&dir.join(file), (1200, 800), |a| {
                    heat_map(a, sweep, m, &cells, &facet)
                })?;
            }
        }
    }
    Ok(())
}

/// Every combination of the values of the parameters after the first two (one empty facet when there are two).
fn facets(sweep: &Sweep) -> Vec<Vec<(String, serde_json::Value)>> {
    let mut out = vec![Vec::new()];
    for p in sweep.parameters.iter().skip(2) {
        let values = listed(&p.values);
        out = out
            .into_iter()
            .flat_map(|f| {
                values.iter().map(move |v| {
                    let mut f = f.clone();
                    f.push((p.key.clone(), v.clone()));
                    f
                })
            })
            .collect();
    }
    out
}

fn listed(v: &Values) -> Vec<serde_json::Value> {
    match v {
        Values::List(v) => v
            .iter()
            .map(|x| serde_json::to_value(x).unwrap_or(serde_json::Value::Null))
            .collect(),
        Values::Distribution(_) => Vec::new(),
    }
}

fn label(v: &serde_json::Value) -> String {
    match v {
        serde_json::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

fn sanitise(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_alphanumeric() || "._=-".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// The position of a point's value among a parameter's listed values.
fn position(values: &[serde_json::Value], v: Option<&serde_json::Value>) -> Option<usize> {
    values.iter().position(|x| Some(x) == v)
}

fn axis_title(sweep: &Sweep, j: usize) -> String {
    sweep.parameters[j].key.clone()
}

fn against_one(
    a: &Area<'_>,
    sweep: &Sweep,
    m: &Metric,
    done: &[&PointRecord],
) -> Result<(), String> {
    let p = &sweep.parameters[0];
    let mut values = listed(&p.values);
    // A list of explicit points (a value repeated, the point told apart by the keys tied to it) is plotted point
    // by point, each labelled with all its values.
    let explicit = values
        .iter()
        .enumerate()
        .any(|(i, v)| values[..i].contains(v));
    if explicit {
        values = (0..values.len())
            .map(|k| {
                let mut l = label(&listed(&p.values)[k]);
                for (_, tied) in &p.with {
                    l.push_str(&format!(" / {}", tied[k]));
                }
                serde_json::Value::String(l)
            })
            .collect();
    }
    let numeric = !explicit && values.iter().all(serde_json::Value::is_number);
    let x_of = |r: &PointRecord| -> Option<f64> {
        if explicit {
            return Some(r.index as f64);
        }
        let v = r.parameters.get(&p.key)?;
        if numeric {
            v.as_f64()
        } else {
            position(&values, Some(v)).map(|i| i as f64)
        }
    };
    let keys: Vec<&str> = p.keys().collect();
    let mut pts: Vec<(f64, f64)> = done
        .iter()
        .filter_map(|r| Some((x_of(r)?, r.metric(m)?)))
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (x0, x1) = bounds(pts.iter().map(|p| p.0));
    let (y0, y1) = bounds(pts.iter().map(|p| p.1));
    let mut chart = ChartBuilder::on(a)
        .caption(
            format!("{}: {} against {}", sweep.name, m.name, keys.join(" / ")),
            ("sans-serif", 16),
        )
        .margin(20)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(s)?;
    let names = values.clone();
    let mut mesh = chart.configure_mesh();
    if !numeric {
        mesh.x_labels(values.len());
    }
    mesh.x_desc(keys.join(" / "))
        .y_desc(format!("{}, {}", m.name, m.unit()))
        .x_label_formatter(&|x| {
            if numeric {
                format!("{x}")
            } else {
                tick(&names, *x)
            }
        })
        .draw()
        .map_err(s)?;
    if !explicit {
        chart
            .draw_series(LineSeries::new(pts.iter().copied(), SIM))
            .map_err(s)?;
    }
    chart
        .draw_series(pts.iter().map(|&p| Circle::new(p, 4, SIM.filled())))
        .map_err(s)?;
    Ok(())
}

fn heat_map(
    a: &Area<'_>,
    sweep: &Sweep,
    m: &Metric,
    cells: &[&PointRecord],
    facet: &[(String, serde_json::Value)],
) -> Result<(), String> {
    let (px, py) = (&sweep.parameters[0], &sweep.parameters[1]);
    let (xs, ys) = (listed(&px.values), listed(&py.values));
    let value_of = |r: &PointRecord| r.metric(m);
    let (lo, hi) = cells
        .iter()
        .filter_map(|r| value_of(r))
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    let at: String = facet
        .iter()
        .map(|(k, v)| format!(", {k} = {}", label(v)))
        .collect();
    let mut chart = ChartBuilder::on(a)
        .caption(
            format!(
                "{}: {}, {}{at} (dark {lo:.3e} … yellow {hi:.3e}; grey: none)",
                sweep.name,
                m.name,
                m.unit()
            ),
            ("sans-serif", 13),
        )
        .margin(20)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(-0.5..xs.len() as f64 - 0.5, -0.5..ys.len() as f64 - 0.5)
        .map_err(s)?;
    let (xn, yn) = (xs.clone(), ys.clone());
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(xs.len())
        .y_labels(ys.len())
        .x_desc(axis_title(sweep, 0))
        .y_desc(axis_title(sweep, 1))
        .x_label_formatter(&|x| tick(&xn, *x))
        .y_label_formatter(&|y| tick(&yn, *y))
        .draw()
        .map_err(s)?;
    for r in cells {
        let (Some(i), Some(j)) = (
            position(&xs, r.parameters.get(&px.key)),
            position(&ys, r.parameters.get(&py.key)),
        ) else {
            continue;
        };
        let (x, y) = (i as f64, j as f64);
        let v = value_of(r);
        let colour = match v {
            Some(v) if hi > lo => ViridisRGB::get_color_normalized(v, lo, hi),
            Some(_) => ViridisRGB::get_color(0.5),
            None => NO_VALUE,
        };
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(x - 0.5, y - 0.5), (x + 0.5, y + 0.5)],
                colour.filled(),
            )))
            .map_err(s)?;
        let text = v.map_or_else(|| "–".to_string(), |v| format!("{v:.3e}"));
        let ink = match v {
            Some(v) if hi > lo && (v - lo) / (hi - lo) > 0.6 => BLACK,
            _ if v.is_none() => BLACK,
            _ => WHITE,
        };
        chart
            .draw_series(std::iter::once(Text::new(
                text,
                (x - 0.3, y),
                ("sans-serif", 11).into_font().color(&ink),
            )))
            .map_err(s)?;
    }
    Ok(())
}

/// A listed value's label at an integer tick; nothing between ticks.
fn tick(values: &[serde_json::Value], x: f64) -> String {
    if (x - x.round()).abs() > 1e-6 {
        return String::new();
    }
    values
        .get(x.round() as usize)
        .map(label)
        .unwrap_or_default()
}

fn onset_scatter(
    a: &Area<'_>,
    sweep: &Sweep,
    model: &str,
    pairs: &[(f64, f64)],
) -> Result<(), String> {
    let (lo, hi) = bounds(pairs.iter().flat_map(|&(m, s)| [m, s]));
    let mut chart = ChartBuilder::on(a)
        .caption(
            format!(
                "{}: first onset, simulation against the {} model ({} points with both)",
                sweep.name,
                model.replace('_', "-"),
                pairs.len()
            ),
            ("sans-serif", 15),
        )
        .margin(20)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(lo..hi, lo..hi)
        .map_err(s)?;
    chart
        .configure_mesh()
        .x_desc(format!("{model} first onset, s"))
        .y_desc("simulated first onset, s")
        .draw()
        .map_err(s)?;
    chart
        .draw_series(LineSeries::new([(lo, lo), (hi, hi)], BLACK.mix(0.4)))
        .map_err(s)?
        .label("equal times")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK.mix(0.4)));
    chart
        .draw_series(pairs.iter().map(|&p| Circle::new(p, 3, SIM.filled())))
        .map_err(s)?
        .label("a realisation")
        .legend(|(x, y)| Circle::new((x + 10, y), 3, SIM.filled()));
    chart
        .configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE.mix(0.9))
        .draw()
        .map_err(s)
}

fn histogram(a: &Area<'_>, sweep: &Sweep, model: &str, dts: &[f64]) -> Result<(), String> {
    let (lo, hi) = bounds(dts.iter().copied());
    let bins = ((dts.len() as f64).sqrt().ceil() as usize).clamp(5, 40);
    let width = (hi - lo) / bins as f64;
    let mut counts = vec![0usize; bins];
    for &d in dts {
        counts[(((d - lo) / width) as usize).min(bins - 1)] += 1;
    }
    let top = counts.iter().copied().max().unwrap_or(1) as f64 * 1.1;
    let mut chart = ChartBuilder::on(a)
        .caption(
            format!(
                "{}: simulated − {} first onset time ({} points)",
                sweep.name,
                model.replace('_', "-"),
                dts.len()
            ),
            ("sans-serif", 15),
        )
        .margin(20)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(lo..hi, 0.0..top)
        .map_err(s)?;
    chart
        .configure_mesh()
        .x_desc("onset time difference, s")
        .y_desc("points")
        .draw()
        .map_err(s)?;
    chart
        .draw_series(counts.iter().enumerate().map(|(k, &c)| {
            let x = lo + k as f64 * width;
            Rectangle::new([(x, 0.0), (x + width, c as f64)], SIM.mix(0.7).filled())
        }))
        .map_err(s)?;
    Ok(())
}

/// A padded range holding every value (a unit range around a single value).
fn bounds(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-12 * lo.abs().max(1.0) {
        let pad = 0.5 * lo.abs().max(1e-3);
        return (lo - pad, hi + pad);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}
