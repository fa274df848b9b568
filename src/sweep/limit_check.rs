//! Does an MSI/WSI limit protect a type? (`[report.limit_check]`, docs/sweeps.md). Each point's HMS quantities
//! over its run — the MSI of its deck and the WSI of its wind, as an HMS would have shown them — are tested against
//! the generic limit of CAP 437 and against its type's own curve (`helistab limits`); `sweep.json`'s
//! `limit_check` then sets "inside the limit" against what the simulation did: an onset, a failure (tipped over or
//! slid), or neither.

use super::file::{same_file, LimitCheckSpec, Sweep};
use super::record::PointRecord;
use super::report::{wilson, Proportion};
use crate::error::HarnessError;
use crate::hms::msi_wsi_limit::MsiWsiLimit;
use crate::outcome::OutcomeKind;
use helistab_analytic::Fidelity;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The limits a sweep tests its points against: the generic one, and per helicopter its type's curve.
#[derive(Debug, Clone)]
pub struct Limits {
    pub generic: MsiWsiLimit,
    pub types: Vec<(PathBuf, MsiWsiLimit)>,
}

impl Limits {
    /// The limits `spec` names, each type's curve read or computed once.
    pub fn load(sweep: &Sweep, spec: &LimitCheckSpec) -> Result<Limits, HarnessError> {
        let c = crate::io::Check {
            file: &sweep.file,
            text: &sweep.text,
        };
        let types = spec
            .types
            .iter()
            .map(|t| {
                let bad = |key: &str, m: String| c.bad(&format!("{}.{key}", t.key), m);
                Ok((
                    t.helicopter.clone(),
                    MsiWsiLimit::of_type(&t.file, t.sector_deg, &bad)?,
                ))
            })
            .collect::<Result<_, HarnessError>>()?;
        Ok(Limits {
            generic: MsiWsiLimit::Generic {
                msi_max: spec.msi_max,
            },
            types,
        })
    }

    fn of_type(&self, urdf: &Path) -> Option<&MsiWsiLimit> {
        self.types
            .iter()
            .find(|(h, _)| same_file(h, urdf))
            .map(|(_, l)| l)
    }

    /// The verdicts of a point whose helicopter is `urdf`; None when its run gave no MSI.
    pub fn check(&self, urdf: &Path, record: &PointRecord) -> Option<LimitCheckRecord> {
        let hms = record.hms.as_ref()?;
        let msi = hms.msi?;
        // No wind: WSI 0.
        let wsi = hms.wsi_pct.unwrap_or(0.0);
        let verdict = |l: &MsiWsiLimit| {
            let margin_msi = l.margin_msi(msi, wsi);
            LimitVerdict {
                inside: !l.exceeded(msi, wsi),
                margin_msi,
            }
        };
        Some(LimitCheckRecord {
            helicopter: urdf
                .file_stem()
                .map_or_else(String::new, |s| s.to_string_lossy().into_owned()),
            msi,
            wsi_pct: wsi,
            generic: verdict(&self.generic),
            type_limit: self.of_type(urdf).map(verdict),
        })
    }
}

/// A point's MSI and WSI against the limits (`points.jsonl`'s `limit_check`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LimitCheckRecord {
    /// The helicopter's URDF file stem: the type the point is counted under.
    pub helicopter: String,
    pub msi: f64,
    pub wsi_pct: f64,
    pub generic: LimitVerdict,
    /// Against its type's curve, when the sweep declares one for the point's helicopter.
    pub type_limit: Option<LimitVerdict>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LimitVerdict {
    pub inside: bool,
    /// The limit's MSI at the point's WSI minus its MSI (< 0: outside); None past a type's curve.
    pub margin_msi: Option<f64>,
}

/// `sweep.json`'s `limit_check`, per type (the helicopter's file stem).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LimitCheckReport {
    pub msi_max: f64,
    pub types: BTreeMap<String, TypeReport>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TypeReport {
    /// Counted points of the type with an MSI.
    pub points: usize,
    pub generic: LimitStats,
    pub type_limit: Option<LimitStats>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LimitStats {
    pub inside: Side,
    pub outside: Side,
    /// "Inside the limit" against "had a simulated onset".
    pub confusion: LimitConfusion,
    /// The simulated onset furthest inside the limit (the largest margin among points with one): a margin > 0 is an
    /// onset the limit did not prevent; < 0, every onset lay at least that far outside.
    pub closest_onset: Option<MarginPoint>,
    /// The same for failures (tipped over or slid).
    pub closest_failure: Option<MarginPoint>,
}

/// The points on one side of a limit: P(simulated onset), P(failure: tipped over or slid) and P(onset of the
/// rigid-body quasi-static model), each with its 95 % Wilson interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Side {
    pub n: usize,
    pub onset: Proportion,
    pub failure: Proportion,
    pub quasi_static_onset: Proportion,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct LimitConfusion {
    pub inside_onset: usize,
    pub inside_no_onset: usize,
    pub outside_onset: usize,
    pub outside_no_onset: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MarginPoint {
    pub index: usize,
    pub margin_msi: f64,
    pub msi: f64,
    pub wsi_pct: f64,
    pub outcome: Option<String>,
}

fn failed(r: &PointRecord) -> bool {
    matches!(
        r.outcome.kind,
        Some(OutcomeKind::TippedOver | OutcomeKind::Slid)
    )
}

fn sim_onset(r: &PointRecord) -> bool {
    r.onset_t(None).is_some()
}

/// The report over the counted points that have a limit check.
pub fn report(msi_max: f64, counted: &[&PointRecord]) -> LimitCheckReport {
    let mut by_type: BTreeMap<String, Vec<(&PointRecord, &LimitCheckRecord)>> = BTreeMap::new();
    for r in counted {
        if let Some(l) = &r.limit_check {
            by_type
                .entry(l.helicopter.clone())
                .or_default()
                .push((r, l));
        }
    }
    let types = by_type
        .into_iter()
        .map(|(name, points)| {
            let generic = stats(&points, |l| Some(l.generic));
            let type_limit = points
                .iter()
                .all(|(_, l)| l.type_limit.is_some())
                .then(|| stats(&points, |l| l.type_limit));
            let report = TypeReport {
                points: points.len(),
                generic,
                type_limit,
            };
            (name, report)
        })
        .collect();
    LimitCheckReport { msi_max, types }
}

fn stats(
    points: &[(&PointRecord, &LimitCheckRecord)],
    verdict: impl Fn(&LimitCheckRecord) -> Option<LimitVerdict>,
) -> LimitStats {
    let side = |inside: bool| {
        let on: Vec<&PointRecord> = points
            .iter()
            .filter(|(_, l)| verdict(l).is_some_and(|v| v.inside == inside))
            .map(|(r, _)| *r)
            .collect();
        let share =
            |f: &dyn Fn(&PointRecord) -> bool| wilson(on.iter().filter(|r| f(r)).count(), on.len());
        Side {
            n: on.len(),
            onset: share(&sim_onset),
            failure: share(&failed),
            quasi_static_onset: share(&|r| r.onset_t(Some(Fidelity::RigidBody.name())).is_some()),
        }
    };
    let mut confusion = LimitConfusion::default();
    for (r, l) in points {
        let Some(v) = verdict(l) else { continue };
        match (v.inside, sim_onset(r)) {
            (true, true) => confusion.inside_onset += 1,
            (true, false) => confusion.inside_no_onset += 1,
            (false, true) => confusion.outside_onset += 1,
            (false, false) => confusion.outside_no_onset += 1,
        }
    }
    let closest = |f: &dyn Fn(&PointRecord) -> bool| {
        points
            .iter()
            .filter(|(r, _)| f(r))
            .filter_map(|(r, l)| Some((r, l, verdict(l)?.margin_msi?)))
            .max_by(|a, b| a.2.total_cmp(&b.2))
            .map(|(r, l, margin_msi)| MarginPoint {
                index: r.index,
                margin_msi,
                msi: l.msi,
                wsi_pct: l.wsi_pct,
                outcome: r.outcome.kind.map(|k| k.name().to_string()),
            })
    };
    LimitStats {
        inside: side(true),
        outside: side(false),
        confusion,
        closest_onset: closest(&sim_onset),
        closest_failure: closest(&failed),
    }
}

/// `plots/limit_check_<type>.svg`: the points on the MSI/WSI plane coloured by what the simulation did, with the
/// generic line and the type's curve.
pub fn write_plots(
    dir: &Path,
    records: &[&PointRecord],
    limits: &Limits,
) -> Result<(), HarnessError> {
    let mut names: Vec<&str> = records
        .iter()
        .filter_map(|r| Some(r.limit_check.as_ref()?.helicopter.as_str()))
        .collect();
    names.sort_unstable();
    names.dedup();
    for name in names {
        let curve = limits
            .types
            .iter()
            .find(|(h, _)| h.file_stem().is_some_and(|s| s.to_string_lossy() == name))
            .map(|(_, l)| l);
        let points: Vec<(&PointRecord, &LimitCheckRecord)> = records
            .iter()
            .filter_map(|r| Some((*r, r.limit_check.as_ref()?)))
            .filter(|(_, l)| l.helicopter == name)
            .collect();
        let file = dir.join(format!("limit_check_{name}.svg"));
        crate::svg::write_svg(&file, (900, 750), |a| {
            chart(a, name, &points, &limits.generic, curve)
        })?;
    }
    Ok(())
}

/// What the simulation did at a point, as the chart colours it.
fn category(r: &PointRecord) -> (&'static str, plotters::style::RGBColor) {
    use plotters::style::RGBColor;
    match (sim_onset(r), r.outcome.kind) {
        (false, _) => ("no onset", RGBColor(150, 150, 150)),
        (true, Some(OutcomeKind::TippedOver)) => ("onset, tipped over", RGBColor(215, 40, 40)),
        (true, Some(OutcomeKind::Slid)) => ("onset, slid", RGBColor(235, 140, 20)),
        (true, Some(OutcomeKind::Recovered)) => ("onset, recovered", RGBColor(40, 110, 220)),
        (true, _) => ("onset, undecided", RGBColor(140, 60, 170)),
    }
}

fn chart(
    root: &crate::svg::Area,
    name: &str,
    points: &[(&PointRecord, &LimitCheckRecord)],
    generic: &MsiWsiLimit,
    curve: Option<&MsiWsiLimit>,
) -> Result<(), String> {
    use crate::svg::s;
    use plotters::prelude::*;
    let curve_points: &[(f64, f64)] = match curve {
        Some(MsiWsiLimit::Type { points, .. }) => points,
        _ => &[],
    };
    let wsi_top = points
        .iter()
        .map(|(_, l)| l.wsi_pct)
        .fold(110.0f64, f64::max)
        * 1.05;
    let msi_top = points
        .iter()
        .map(|(_, l)| l.msi)
        .chain(curve_points.iter().map(|p| p.1))
        .fold(100.0f64, f64::max)
        * 1.05;
    let mut c = ChartBuilder::on(root)
        .caption(
            format!("{name}: each realisation's MSI and WSI, coloured by what the simulation did"),
            ("sans-serif", 17),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(0.0..wsi_top, 0.0..msi_top)
        .map_err(s)?;
    c.configure_mesh()
        .x_desc("WSI, % (the 10-min mean wind over the deck / 43 kt)")
        .y_desc("MSI (the 20-min maximum of 10·atan(MMS), degrees)")
        .draw()
        .map_err(s)?;
    let generic_line: Vec<(f64, f64)> = (0..=200)
        .map(|i| f64::from(i) * 0.5)
        .filter_map(|w| Some((w, generic.msi_at(w)?.max(0.0))))
        .collect();
    c.draw_series(LineSeries::new(generic_line, BLACK.stroke_width(2)))
        .map_err(s)?
        .label("generic limit (CAP 437)")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK.stroke_width(2)));
    if let Some(MsiWsiLimit::Type {
        sector_half_width_deg,
        ..
    }) = curve
    {
        let col = RGBColor(30, 150, 60);
        c.draw_series(LineSeries::new(
            curve_points.iter().copied(),
            col.stroke_width(3),
        ))
        .map_err(s)?
        .label(format!(
            "{name}'s own curve, winds within ±{sector_half_width_deg}° of the nose"
        ))
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], col.stroke_width(3)));
    }
    let mut seen: Vec<&str> = Vec::new();
    for (r, l) in points {
        let (label, col) = category(r);
        let drawn = c
            .draw_series(std::iter::once(Circle::new(
                (l.wsi_pct, l.msi),
                4,
                col.filled(),
            )))
            .map_err(s)?;
        if !seen.contains(&label) {
            seen.push(label);
            drawn
                .label(label)
                .legend(move |(x, y)| Circle::new((x + 10, y), 4, col.filled()));
        }
    }
    c.configure_series_labels()
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(s)
}
