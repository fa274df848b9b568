//! The sweep's tables: `points.csv` (one row per point, sorted by index) and `sweep.json` (counts, each metric's
//! spread, and for sampled designs the probability of an onset per side with its 95 % Wilson interval, the
//! confusion matrix of the onset verdicts, and the onset-time differences). Schemas in `docs/outputs.md`.

use super::file::Sweep;
use super::record::PointRecord;
use crate::error::HarnessError;
use crate::modes::Mode;
use helistab_analytic::Fidelity;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::Path;

/// z of a two-sided 95 % interval.
const Z95: f64 = 1.959_963_984_540_054;

#[derive(Debug, Serialize)]
pub struct SweepReport {
    pub sweep: String,
    pub sweep_file: String,
    pub base: String,
    pub design: &'static str,
    pub points: usize,
    /// Points with a record (all of them unless the sweep was stopped).
    pub finished: usize,
    /// Runs that reached their end.
    pub completed: usize,
    /// Completed runs in which every compared mode met the base scenario's tolerances.
    pub passed: usize,
    /// Completed runs in which some mode did not.
    pub failed: usize,
    /// Runs that stopped early before any verdict (non-finite state before an onset, …): results of the sweep's
    /// machinery, not of the physics; each listed in `error_points`.
    pub errors: usize,
    pub error_points: Vec<ErrorPoint>,
    /// Points counted: every finished point with a verdict (it completed, or had an onset before it stopped).
    pub counted: usize,
    /// Each metric over the counted points where it is defined (a model compared, an onset on both sides): `n` of
    /// `points`.
    pub metrics: BTreeMap<String, MetricStats>,
    /// Sampled designs: the probability of an onset within the scenario's duration, per side, over the counted
    /// points.
    pub onset_probability: Option<BTreeMap<String, Proportion>>,
    /// Sampled designs: the probability of each simulated outcome (`tipped_over`, `slid`, `off_deck`, `into_net`,
    /// `recovered`, `undecided`) over the counted points.
    pub outcome_probability: Option<BTreeMap<String, Proportion>>,
    /// What the simulated onsets led to, against how far and how long the quasi-static ROS went below zero.
    pub onset_to_outcome: OnsetToOutcome,
    /// Per analytic model: the onset verdicts of the simulation against the model's, over the counted points.
    pub confusion: BTreeMap<String, Confusion>,
    /// Per analytic model: sim − model first onset time, s, where both have one.
    pub onset_dt_s: BTreeMap<String, Option<Spread>>,
    /// `[report.limit_check]`: per type, the points inside and outside the generic limit and the type's curve.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub limit_check: Option<super::limit_check::LimitCheckReport>,
}

/// A metric's statistics over the points where it is defined (`n`, in the spread), of the `points` counted.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MetricStats {
    pub points: usize,
    #[serde(flatten)]
    pub spread: Spread,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Spread {
    pub n: usize,
    pub min: f64,
    pub median: f64,
    pub max: f64,
    pub mean: f64,
    pub std: f64,
}

/// Over the counted points with a simulated onset: how often it became a failure, by the impulse of negative
/// quasi-static ROS (∫ −ROS dt of the rigid-body model, the largest over the modes), and the smallest impulse that
/// tipped a helicopter over — how conservative the ROS = 0 criterion is.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OnsetToOutcome {
    pub onsets: usize,
    /// P(tipped_over | onset), P(slid | onset), P(recovered | onset), with 95 % Wilson intervals.
    pub tipped_over: Proportion,
    pub slid: Proportion,
    pub recovered: Proportion,
    /// The same per bin of the negative-ROS impulse, s: [0, 0.01), [0.01, 0.03), [0.03, 0.1), [0.1, 0.3),
    /// [0.3, 1), [1, ∞).
    pub by_impulse: Vec<ImpulseBin>,
    /// The point with the smallest impulse that tipped over, and the one with the largest that did not fail
    /// (recovered), with the time its ROS spent below 0.
    pub smallest_tipping: Option<PointImpulse>,
    pub largest_recovered: Option<PointImpulse>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ImpulseBin {
    pub low: f64,
    pub high: f64,
    pub onsets: usize,
    pub tipped_over: usize,
    pub slid: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PointImpulse {
    pub index: usize,
    pub negative_ros_impulse_s: f64,
    pub negative_ros_s: f64,
    pub mode: String,
}

/// A point's largest negative-ROS impulse over the modes, its mode, and that mode's time below zero.
fn worst_impulse(r: &PointRecord) -> (f64, String, f64) {
    let o = &r.outcome;
    o.negative_ros_impulse
        .iter()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map(|(m, v)| {
            (
                *v,
                m.clone(),
                o.negative_ros_s.get(m).copied().unwrap_or(0.0),
            )
        })
        .unwrap_or((0.0, String::new(), 0.0))
}

/// Bin edges of the negative-ROS impulse, s.
const IMPULSE_EDGES: [f64; 7] = [0.0, 0.01, 0.03, 0.1, 0.3, 1.0, f64::INFINITY];

fn onset_to_outcome(counted: &[&PointRecord]) -> OnsetToOutcome {
    use crate::outcome::OutcomeKind;
    let with_onset: Vec<&PointRecord> = counted
        .iter()
        .copied()
        .filter(|r| r.outcome.onset_t_s.is_some())
        .collect();
    let n = with_onset.len();
    let is = |r: &PointRecord, k: OutcomeKind| r.outcome.kind == Some(k);
    let share = |k: OutcomeKind| wilson(with_onset.iter().filter(|r| is(r, k)).count(), n);
    let by_impulse = IMPULSE_EDGES
        .windows(2)
        .map(|e| {
            let inside: Vec<_> = with_onset
                .iter()
                .filter(|r| (e[0]..e[1]).contains(&worst_impulse(r).0))
                .collect();
            ImpulseBin {
                low: e[0],
                high: e[1],
                onsets: inside.len(),
                tipped_over: inside
                    .iter()
                    .filter(|r| is(r, OutcomeKind::TippedOver))
                    .count(),
                slid: inside.iter().filter(|r| is(r, OutcomeKind::Slid)).count(),
            }
        })
        .collect();
    let point = |r: &PointRecord| {
        let (v, mode, t) = worst_impulse(r);
        PointImpulse {
            index: r.index,
            negative_ros_impulse_s: v,
            negative_ros_s: t,
            mode,
        }
    };
    let by_value =
        |a: &&&PointRecord, b: &&&PointRecord| worst_impulse(a).0.total_cmp(&worst_impulse(b).0);
    OnsetToOutcome {
        onsets: n,
        tipped_over: share(OutcomeKind::TippedOver),
        slid: share(OutcomeKind::Slid),
        recovered: share(OutcomeKind::Recovered),
        by_impulse,
        smallest_tipping: with_onset
            .iter()
            .filter(|r| is(r, OutcomeKind::TippedOver))
            .min_by(by_value)
            .map(|r| point(r)),
        largest_recovered: with_onset
            .iter()
            .filter(|r| is(r, OutcomeKind::Recovered))
            .max_by(by_value)
            .map(|r| point(r)),
    }
}

/// A point that failed before any verdict.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ErrorPoint {
    pub index: usize,
    pub failure: String,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Proportion {
    /// Points where it happened (named for the onset counts it was first made for).
    pub onsets: usize,
    pub n: usize,
    pub p: f64,
    /// The 95 % Wilson score interval (Wilson 1927): well-behaved at p near 0 or 1 and for small n.
    pub low: f64,
    pub high: f64,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Confusion {
    /// Both the simulation and the model reach an onset.
    pub both: usize,
    pub sim_only: usize,
    pub model_only: usize,
    pub neither: usize,
}

/// The spread of some values (None when there are none).
pub fn spread(values: &[f64]) -> Option<Spread> {
    if values.is_empty() {
        return None;
    }
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let median = if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    };
    let mean = v.iter().sum::<f64>() / n as f64;
    let var = if n > 1 {
        v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64
    } else {
        0.0
    };
    Some(Spread {
        n,
        min: v[0],
        median,
        max: v[n - 1],
        mean,
        std: var.sqrt(),
    })
}

/// k successes in n trials with the 95 % Wilson score interval.
pub fn wilson(k: usize, n: usize) -> Proportion {
    if n == 0 {
        return Proportion {
            onsets: 0,
            n: 0,
            p: f64::NAN,
            low: 0.0,
            high: 1.0,
        };
    }
    let (kf, nf) = (k as f64, n as f64);
    let p = kf / nf;
    let z2 = Z95 * Z95;
    let centre = (p + z2 / (2.0 * nf)) / (1.0 + z2 / nf);
    let half = Z95 / (1.0 + z2 / nf) * (p * (1.0 - p) / nf + z2 / (4.0 * nf * nf)).sqrt();
    Proportion {
        onsets: k,
        n,
        p,
        low: (centre - half).max(0.0),
        high: (centre + half).min(1.0),
    }
}

pub fn build(sweep: &Sweep, records: &[PointRecord]) -> SweepReport {
    let finished_runs: Vec<&PointRecord> = records.iter().filter(|r| r.completed).collect();
    let passed = finished_runs.iter().filter(|r| r.pass).count();
    // Every point with a verdict counts, including a run stopped after its onset.
    let completed: Vec<&PointRecord> = records.iter().filter(|r| r.has_verdict()).collect();
    let error_points = records
        .iter()
        .filter(|r| !r.has_verdict())
        .map(|r| ErrorPoint {
            index: r.index,
            failure: r.failure.clone().unwrap_or_default(),
        })
        .collect();
    let metrics = sweep
        .metrics
        .iter()
        .filter_map(|m| {
            let values: Vec<f64> = completed.iter().filter_map(|r| r.metric(m)).collect();
            spread(&values).map(|spread| {
                let points = completed.len();
                (m.name.clone(), MetricStats { points, spread })
            })
        })
        .collect();
    use crate::outcome::{Edge, OutcomeKind};
    let count = |f: &dyn Fn(&PointRecord) -> bool| {
        wilson(completed.iter().filter(|r| f(r)).count(), completed.len())
    };
    let kind = |k: OutcomeKind| move |r: &PointRecord| r.outcome.kind == Some(k);
    let edge = |e: Edge| move |r: &PointRecord| r.outcome.edge == Some(e);
    let outcome_probability: BTreeMap<String, Proportion> = [
        ("tipped_over", count(&kind(OutcomeKind::TippedOver))),
        ("slid", count(&kind(OutcomeKind::Slid))),
        ("off_deck", count(&edge(Edge::OffDeck))),
        ("into_net", count(&edge(Edge::IntoNet))),
        ("recovered", count(&kind(OutcomeKind::Recovered))),
        ("undecided", count(&kind(OutcomeKind::Undecided))),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v))
    .collect();
    let mut confusion = BTreeMap::new();
    let mut onset_dt_s = BTreeMap::new();
    let mut onset_probability = BTreeMap::new();
    let sim_onset = |r: &PointRecord| r.onset_t(None);
    onset_probability.insert(
        "sim".to_string(),
        wilson(
            completed.iter().filter(|r| sim_onset(r).is_some()).count(),
            completed.len(),
        ),
    );
    for model in Fidelity::ALL.map(|f| f.name()) {
        let mut c = Confusion::default();
        let mut dts = Vec::new();
        for r in &completed {
            match (sim_onset(r), r.onset_t(Some(model))) {
                (Some(ts), Some(tm)) => {
                    c.both += 1;
                    dts.push(ts - tm);
                }
                (Some(_), None) => c.sim_only += 1,
                (None, Some(_)) => c.model_only += 1,
                (None, None) => c.neither += 1,
            }
        }
        onset_probability.insert(
            model.to_string(),
            wilson(c.both + c.model_only, completed.len()),
        );
        confusion.insert(model.to_string(), c);
        onset_dt_s.insert(model.to_string(), spread(&dts));
    }
    SweepReport {
        sweep: sweep.name.clone(),
        sweep_file: sweep.file.display().to_string(),
        base: sweep.base_file.display().to_string(),
        design: sweep.design.name(),
        points: sweep.point_count(),
        finished: records.len(),
        completed: finished_runs.len(),
        passed,
        failed: finished_runs.len() - passed,
        errors: records.len() - completed.len(),
        error_points,
        counted: completed.len(),
        metrics,
        onset_probability: sweep.design.is_sampled().then_some(onset_probability),
        outcome_probability: sweep.design.is_sampled().then_some(outcome_probability),
        onset_to_outcome: onset_to_outcome(&completed),
        confusion,
        onset_dt_s,
        limit_check: sweep
            .limit_check
            .as_ref()
            .map(|l| super::limit_check::report(l.msi_max, &completed)),
    }
}

/// `points.csv`: the records sorted by index; one column per parameter, then the verdicts and first onsets, then
/// per model and mode its agreement; `wall_s` last. An empty cell is a value the point does not have.
pub fn write_csv(sweep: &Sweep, records: &[PointRecord], path: &Path) -> Result<(), HarnessError> {
    let mut sorted: Vec<&PointRecord> = records.iter().collect();
    sorted.sort_by_key(|r| r.index);
    let models: Vec<&str> = Fidelity::ALL
        .map(|f| f.name())
        .into_iter()
        .filter(|m| records.iter().any(|r| r.agreement.contains_key(*m)))
        .collect();
    const FIELDS: [&str; 6] = [
        "analytic_onset_t",
        "sim_onset_t",
        "onset_dt_s",
        "onset_dangle_deg",
        "ros_max_abs_diff",
        "pass",
    ];
    let mut header: Vec<String> = vec!["index".into()];
    let keys: Vec<&str> = sweep.parameters.iter().flat_map(|p| p.keys()).collect();
    header.extend(keys.iter().map(|k| k.to_string()));
    header.extend(
        [
            "completed",
            "pass",
            "capsized_at_s",
            "outcome",
            "outcome_edge",
            "outcome_t_s",
            "onset_t.sim",
        ]
        .map(String::from),
    );
    header.extend(Fidelity::ALL.map(|f| format!("onset_t.{}", f.name())));
    for m in &models {
        for mode in Mode::ALL {
            header.extend(FIELDS.map(|f| format!("{m}.{}.{f}", mode.name())));
        }
    }
    let envelope = records.iter().any(|r| r.envelope.is_some());
    if envelope {
        header.extend(
            [
                "rwd_deg",
                "wind_m_s",
                "theta_h_deg",
                "mode",
                "critical_tilt_deg",
                "paper_tilt_deg",
                "sim_onset_tilt_deg",
                "dtilt_deg",
            ]
            .map(|f| format!("envelope.{f}")),
        );
    }
    header.extend(["failure", "wall_s"].map(String::from));
    let num = |v: Option<f64>| {
        v.map(|x| ryu::Buffer::new().format(x).to_string())
            .unwrap_or_default()
    };
    crate::io::write_atomic_with(path, |w| {
        let mut csv = csv::Writer::from_writer(w);
        csv.write_record(&header)?;
        for r in &sorted {
            let mut row: Vec<String> = vec![r.index.to_string()];
            for key in &keys {
                row.push(match r.parameters.get(*key) {
                    Some(serde_json::Value::String(s)) => s.clone(),
                    Some(v) => v.to_string(),
                    None => String::new(),
                });
            }
            row.push(r.completed.to_string());
            row.push(r.pass.to_string());
            row.push(num(r.capsized_at_s));
            row.push(
                r.outcome
                    .kind
                    .map(|k| k.name())
                    .unwrap_or_default()
                    .to_string(),
            );
            row.push(
                r.outcome
                    .edge
                    .map(|e| e.name())
                    .unwrap_or_default()
                    .to_string(),
            );
            row.push(num(r.outcome.t_s));
            row.push(num(r.onset_t(None)));
            row.extend(Fidelity::ALL.map(|f| num(r.onset_t(Some(f.name())))));
            for m in &models {
                for mode in Mode::ALL {
                    match r.agreement.get(*m).and_then(|a| a.get(mode.name())) {
                        Some(a) => {
                            row.push(num(a.analytic_onset_t));
                            row.push(num(a.sim_onset_t));
                            row.push(num(a.onset_dt_s));
                            row.push(num(a.onset_dangle_deg));
                            row.push(num(a.ros_max_abs_diff));
                            row.push(a.pass.to_string());
                        }
                        None => row.extend(FIELDS.map(|_| String::new())),
                    }
                }
            }
            if envelope {
                match &r.envelope {
                    Some(e) => {
                        row.extend([
                            num(Some(e.rwd_deg)),
                            num(Some(e.wind_m_s)),
                            num(Some(e.theta_h_deg)),
                        ]);
                        row.push(e.mode.clone().unwrap_or_default());
                        row.extend([
                            num(e.critical_tilt_deg),
                            num(e.paper_tilt_deg),
                            num(e.sim_onset_tilt_deg),
                            num(e.dtilt_deg),
                        ]);
                    }
                    None => row.extend((0..8).map(|_| String::new())),
                }
            }
            row.push(r.failure.clone().unwrap_or_default());
            row.push(num(Some(r.wall_s)));
            csv.write_record(&row)?;
        }
        csv.flush()?;
        Ok(())
    })
}

pub fn write_json(report: &SweepReport, path: &Path) -> Result<(), HarnessError> {
    let text = serde_json::to_string_pretty(report).expect("the report serialises");
    crate::io::write_atomic(path, text.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_interval_matches_its_closed_form_at_known_points() {
        // 0 of 10: [0, z²/(n + z²)] = [0, 0.2775]; 5 of 10: 0.5 ± 0.2634 (Wilson 1927, Newcombe 1998 table I).
        let w = wilson(0, 10);
        assert_eq!(w.low, 0.0);
        assert!((w.high - Z95 * Z95 / (10.0 + Z95 * Z95)).abs() < 1e-12);
        let w = wilson(5, 10);
        assert!((w.low - 0.2366).abs() < 1e-4 && (w.high - 0.7634).abs() < 1e-4);
        let w = wilson(81, 263);
        assert!((w.low - 0.2553).abs() < 1e-4 && (w.high - 0.3662).abs() < 1e-4);
    }

    #[test]
    fn spread_of_even_and_odd_counts() {
        let s = spread(&[3.0, 1.0, 2.0, 10.0]).unwrap();
        assert_eq!((s.min, s.median, s.max, s.n), (1.0, 2.5, 10.0, 4));
        assert_eq!(spread(&[2.0]).unwrap().std, 0.0);
        assert!(spread(&[]).is_none());
    }
}
