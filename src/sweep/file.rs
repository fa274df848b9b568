//! Sweep files (TOML): a base scenario, a design, the parameters it varies and what the report shows. The format
//! is documented in `docs/sweep-format.md`; every error names the sweep file, the line and the key.

use crate::error::HarnessError;
use crate::io::{read_toml, Check};
use crate::modes::Mode;
use helistab_analytic::Fidelity;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// The most points a sweep may have: beyond it a design is a typing error, not a study.
pub const MAX_POINTS: usize = 1_000_000;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SweepFile {
    /// The scenario every point starts from, relative to the sweep file.
    base: PathBuf,
    design: DesignFile,
    #[serde(rename = "parameter")]
    parameters: Vec<ParameterFile>,
    #[serde(default)]
    report: ReportFile,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct DesignFile {
    kind: DesignKind,
    n: Option<usize>,
    #[serde(default = "crate::scenario::defaults::seed")]
    seed: u64,
}

/// How the points are chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DesignKind {
    /// Every combination of the parameters' values.
    Grid,
    /// n points, each parameter's range cut in n equally probable strata and each stratum used once.
    LatinHypercube,
    /// n independent draws.
    MonteCarlo,
}

impl DesignKind {
    pub fn name(self) -> &'static str {
        match self {
            DesignKind::Grid => "grid",
            DesignKind::LatinHypercube => "latin_hypercube",
            DesignKind::MonteCarlo => "monte_carlo",
        }
    }

    /// A sampled design draws its points at random; a grid lists them.
    pub fn is_sampled(self) -> bool {
        self != DesignKind::Grid
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ParameterFile {
    key: String,
    values: Option<Vec<toml::Value>>,
    from: Option<f64>,
    to: Option<f64>,
    step: Option<f64>,
    distribution: Option<DistributionFile>,
    /// Keys that take their k-th value whenever this parameter takes its k-th (`{ "other.key" = [...] }`).
    with: Option<toml::Table>,
}

#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
enum DistributionFile {
    Uniform { low: f64, high: f64 },
    Normal { mean: f64, std: f64 },
    Lognormal { median: f64, sigma: f64 },
}

#[derive(Debug, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct ReportFile {
    metrics: Vec<String>,
    record: Vec<usize>,
    envelope: bool,
    limit_check: Option<LimitCheckFile>,
}

/// `[report.limit_check]`: each point's HMS MSI and WSI tested against the generic limit and its type's curve.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LimitCheckFile {
    #[serde(default = "default_msi_max")]
    msi_max: f64,
    #[serde(default, rename = "type")]
    types: Vec<TypeLimitFile>,
}

fn default_msi_max() -> f64 {
    crate::hms::monitor::HmsSettings::default().msi_max
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct TypeLimitFile {
    /// The URDF of the points this curve is for, relative to the sweep file.
    helicopter: PathBuf,
    /// A limits file with `[msi_wsi]`, or its `limits.json`, relative to the sweep file.
    file: PathBuf,
    sector_deg: f64,
}

/// What `[report.limit_check]` asks for (`super::limit_check`).
#[derive(Debug, Clone, PartialEq)]
pub struct LimitCheckSpec {
    /// The generic line's MSI at WSI 0 (91 in CAP 437).
    pub msi_max: f64,
    pub types: Vec<TypeLimitSpec>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct TypeLimitSpec {
    /// The points' `helicopter` this curve applies to, and the curve's source, both resolved against the sweep file.
    pub helicopter: PathBuf,
    pub file: PathBuf,
    pub sector_deg: f64,
    /// This entry's key in the sweep file (`report.limit_check.type[2]`), for errors in the curve's source.
    pub key: String,
}

/// A parameter's distribution in a sampled design; sampled through its inverse CDF (see `super::design`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Distribution {
    Uniform { low: f64, high: f64 },
    Normal { mean: f64, std: f64 },
    Lognormal { median: f64, sigma: f64 },
}

/// Where a parameter's values come from.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    /// Listed (or from/to/step): a grid takes each; a sampled design draws among them with equal probability.
    List(Vec<toml::Value>),
    Distribution(Distribution),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// Dotted key of the scenario document (`deck_motion.period_s`).
    pub key: String,
    /// The line of its `key = …` in the sweep file.
    pub line: Option<usize>,
    pub values: Values,
    /// Keys varied together with this one, each with as many values as it has: its k-th value goes with this
    /// parameter's k-th (a deck-motion amplitude chosen per period, say).
    pub with: Vec<(String, Vec<toml::Value>)>,
}

impl Parameter {
    /// This parameter's key and the keys varied with it.
    pub fn keys(&self) -> impl Iterator<Item = &str> {
        std::iter::once(self.key.as_str()).chain(self.with.iter().map(|(k, _)| k.as_str()))
    }
}

/// What a metric reads from a point's result (see [`Metric::parse`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MetricField {
    OnsetDt,
    OnsetDangle,
    RosMaxAbsDiff,
    /// The first onset time of the simulation (`side` None) or of an analytic model.
    OnsetT,
    /// The `limits` envelope's critical tilt at the point, and the simulated onset tilt's difference from it.
    EnvelopeTilt,
    EnvelopeDTilt,
    /// The deck's HMS quantities over the run (`summary.json`'s `hms`): MSI, WSI (%), SHR (m/s).
    HmsMsi,
    HmsWsi,
    HmsShr,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Metric {
    /// As written: `onset_dt_s.point_mass.tip_NS`.
    pub name: String,
    pub field: MetricField,
    /// The analytic model; None for the simulation's own onset time (`onset_t.sim`).
    pub model: Option<Fidelity>,
    /// One mode, or None: the first failing mode (onset fields) or the largest over the modes (ROS difference).
    pub mode: Option<Mode>,
}

impl Metric {
    /// `FIELD.MODEL[.MODE]` with FIELD one of `onset_dt_s`, `onset_dangle_deg`, `ros_max_abs_diff` and MODEL
    /// `rigid_body` or `point_mass`; or `onset_t.sim` / `onset_t.MODEL`, the first onset time of either side.
    pub fn parse(name: &str) -> Result<Metric, String> {
        let parts: Vec<&str> = name.split('.').collect();
        let model_of = |s: &str| {
            Fidelity::ALL
                .into_iter()
                .find(|f| f.name() == s)
                .ok_or_else(|| format!("unknown model `{s}` (rigid_body or point_mass)"))
        };
        let mode_of = |s: &str| {
            Mode::ALL
                .into_iter()
                .find(|m| m.name() == s)
                .ok_or_else(|| {
                    format!("unknown mode `{s}` (tip_NS, tip_NP, tip_PS, slide_pivot, slide_exact)")
                })
        };
        match parts.as_slice() {
            ["envelope", "critical_tilt_deg"] | ["envelope", "dtilt_deg"] => {
                return Ok(Metric {
                    name: name.to_string(),
                    field: if parts[1] == "dtilt_deg" {
                        MetricField::EnvelopeDTilt
                    } else {
                        MetricField::EnvelopeTilt
                    },
                    model: None,
                    mode: None,
                })
            }
            ["envelope", ..] => {
                return Err("is `envelope.critical_tilt_deg` or `envelope.dtilt_deg`".into())
            }
            ["hms", q] => {
                let field = match *q {
                    "msi" => MetricField::HmsMsi,
                    "wsi_pct" => MetricField::HmsWsi,
                    "shr_m_s" => MetricField::HmsShr,
                    _ => return Err("is `hms.msi`, `hms.wsi_pct` or `hms.shr_m_s`".into()),
                };
                return Ok(Metric {
                    name: name.to_string(),
                    field,
                    model: None,
                    mode: None,
                });
            }
            ["hms", ..] => return Err("is `hms.msi`, `hms.wsi_pct` or `hms.shr_m_s`".into()),
            _ => {}
        }
        let field = match parts[0] {
            "onset_dt_s" => MetricField::OnsetDt,
            "onset_dangle_deg" => MetricField::OnsetDangle,
            "ros_max_abs_diff" => MetricField::RosMaxAbsDiff,
            "onset_t" => MetricField::OnsetT,
            other => {
                return Err(format!(
                    "unknown metric `{other}` (onset_dt_s, onset_dangle_deg, ros_max_abs_diff, onset_t, envelope, hms)"
                ))
            }
        };
        let (model, mode) = match (field, &parts[1..]) {
            (MetricField::OnsetT, ["sim"]) => (None, None),
            (MetricField::OnsetT, [model]) => (Some(model_of(model)?), None),
            (MetricField::OnsetT, _) => {
                return Err("is `onset_t.sim` or `onset_t.MODEL`".into());
            }
            (_, [model]) => (Some(model_of(model)?), None),
            (_, [model, mode]) => (Some(model_of(model)?), Some(mode_of(mode)?)),
            _ => {
                return Err(format!(
                    "is `{}.MODEL` or `{}.MODEL.MODE`",
                    parts[0], parts[0]
                ))
            }
        };
        Ok(Metric {
            name: name.to_string(),
            field,
            model,
            mode,
        })
    }

    /// The metric's unit, for axis labels.
    pub fn unit(&self) -> &'static str {
        match self.field {
            MetricField::OnsetDt | MetricField::OnsetT => "s",
            MetricField::OnsetDangle | MetricField::EnvelopeTilt | MetricField::EnvelopeDTilt => {
                "°"
            }
            MetricField::RosMaxAbsDiff | MetricField::HmsMsi => "–",
            MetricField::HmsWsi => "%",
            MetricField::HmsShr => "m/s",
        }
    }
}

/// A validated sweep file.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// File stem.
    pub name: String,
    pub file: PathBuf,
    pub text: String,
    pub base_file: PathBuf,
    pub base_text: String,
    pub design: DesignKind,
    /// Points of a sampled design (the grid's count is the product of its lists).
    pub n: usize,
    pub seed: u64,
    pub parameters: Vec<Parameter>,
    pub metrics: Vec<Metric>,
    /// Points that also write their full outputs and a recording.
    pub record: Vec<usize>,
    /// Read the `limits` envelope at every point (`super::envelope`).
    pub envelope: bool,
    /// Test every point's MSI and WSI against the generic limit and its type's curve (`super::limit_check`).
    pub limit_check: Option<LimitCheckSpec>,
}

/// Reads and validates a sweep file (the base scenario is read; the points are built by `super::points`).
pub fn load(file: &Path) -> Result<Sweep, HarnessError> {
    let (raw, text): (SweepFile, String) = read_toml(file)?;
    let mut sweep = parse(file, &text, raw)?;
    sweep.base_text =
        std::fs::read_to_string(&sweep.base_file).map_err(|source| HarnessError::Read {
            file: sweep.base_file.clone(),
            source,
        })?;
    Ok(sweep)
}

/// The sweep of a text read before (a shard's manifest keeps it), without reading its base scenario.
pub fn from_text(file: &Path, text: &str) -> Result<Sweep, HarnessError> {
    let raw: SweepFile = toml::from_str(text).map_err(|e| HarnessError::Scenario {
        file: file.to_path_buf(),
        message: helistab_models::toml_lines::describe(text, &e),
    })?;
    parse(file, text, raw)
}

fn parse(file: &Path, text: &str, raw: SweepFile) -> Result<Sweep, HarnessError> {
    let c = Check { file, text };
    let design = raw.design.kind;
    let n = match (design.is_sampled(), raw.design.n) {
        (true, Some(n)) if (1..=MAX_POINTS).contains(&n) => n,
        (true, n) => {
            return Err(c.bad(
                "design.n",
                format!("a sampled design needs n in [1, {MAX_POINTS}] (got {n:?})"),
            ))
        }
        (false, None) => 0,
        (false, Some(_)) => {
            return Err(c.bad(
                "design.n",
                "is for sampled designs; a grid has every combination of its values".into(),
            ))
        }
    };
    if raw.parameters.is_empty() {
        return Err(c.bad(
            "parameter",
            "a sweep needs at least one [[parameter]]".into(),
        ));
    }
    let mut parameters: Vec<Parameter> = Vec::new();
    for (i, p) in raw.parameters.iter().enumerate() {
        let at = |k: &str| format!("parameter[{i}].{k}");
        let param = parameter(&c, p, &at, design)?;
        for key in param.keys() {
            if parameters
                .iter()
                .flat_map(Parameter::keys)
                .any(|k| k == key)
                || param.keys().filter(|k| *k == key).count() > 1
            {
                return Err(c.bad(&at("key"), format!("`{key}` is swept twice")));
            }
        }
        parameters.push(param);
    }
    if design == DesignKind::Grid {
        let count = parameters
            .iter()
            .try_fold(1usize, |acc, p| match &p.values {
                Values::List(v) => acc.checked_mul(v.len()),
                Values::Distribution(_) => Some(acc),
            });
        if count.is_none_or(|n| n > MAX_POINTS) {
            return Err(c.bad(
                "parameter",
                format!("the grid has more than {MAX_POINTS} points"),
            ));
        }
    }
    let metrics = raw
        .report
        .metrics
        .iter()
        .enumerate()
        .map(|(i, m)| {
            let key = format!("report.metrics[{i}]");
            let metric = Metric::parse(m).map_err(|e| c.bad(&key, e))?;
            let of_envelope = matches!(
                metric.field,
                MetricField::EnvelopeTilt | MetricField::EnvelopeDTilt
            );
            if of_envelope && !raw.report.envelope {
                return Err(c.bad(&key, format!("`{m}` needs `envelope = true` in [report]")));
            }
            Ok(metric)
        })
        .collect::<Result<Vec<_>, _>>()?;
    let limit_check = raw
        .report
        .limit_check
        .as_ref()
        .map(|l| limit_check(&c, l))
        .transpose()?;
    let sweep = Sweep {
        name: file
            .file_stem()
            .map_or_else(|| "sweep".into(), |s| s.to_string_lossy().into_owned()),
        file: file.to_path_buf(),
        text: text.to_string(),
        base_file: c.relative(&raw.base),
        base_text: String::new(),
        design,
        n,
        seed: raw.design.seed,
        parameters,
        metrics,
        record: raw.report.record,
        envelope: raw.report.envelope,
        limit_check,
    };
    let points = sweep.point_count();
    if let Some((i, &r)) = sweep.record.iter().enumerate().find(|(_, &r)| r >= points) {
        return Err(c.bad(
            &format!("report.record[{i}]"),
            format!("the sweep has points 0 to {} (got {r})", points - 1),
        ));
    }
    Ok(sweep)
}

fn limit_check(c: &Check, l: &LimitCheckFile) -> Result<LimitCheckSpec, HarnessError> {
    c.positive("report.limit_check.msi_max", l.msi_max)?;
    let mut types: Vec<TypeLimitSpec> = Vec::new();
    for (i, t) in l.types.iter().enumerate() {
        let at = |k: &str| format!("report.limit_check.type[{i}].{k}");
        let helicopter = c.input_file(&at("helicopter"), &t.helicopter)?;
        if types.iter().any(|u| same_file(&u.helicopter, &helicopter)) {
            let why = format!("{} has a curve already", t.helicopter.display());
            return Err(c.bad(&at("helicopter"), why));
        }
        types.push(TypeLimitSpec {
            helicopter,
            file: c.input_file(&at("file"), &t.file)?,
            sector_deg: c.in_range(&at("sector_deg"), t.sector_deg, 0.0, 180.0)?,
            key: format!("report.limit_check.type[{i}]"),
        });
    }
    Ok(LimitCheckSpec {
        msi_max: l.msi_max,
        types,
    })
}

/// Whether two paths name the same file (however each was written).
pub fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(a), Ok(b)) => a == b,
        _ => a == b,
    }
}

fn parameter(
    c: &Check,
    p: &ParameterFile,
    at: &dyn Fn(&str) -> String,
    design: DesignKind,
) -> Result<Parameter, HarnessError> {
    if p.key.is_empty() || p.key.split('.').any(str::is_empty) {
        return Err(c.bad(&at("key"), format!("is not a dotted key (got `{}`)", p.key)));
    }
    let range = [p.from, p.to, p.step];
    let values = match (&p.values, range, p.distribution) {
        (Some(v), [None, None, None], None) => {
            if v.is_empty() {
                return Err(c.bad(&at("values"), "is empty".into()));
            }
            for (k, x) in v.iter().enumerate() {
                if let toml::Value::Float(f) = x {
                    c.finite(&at(&format!("values[{k}]")), *f)?;
                }
            }
            Values::List(v.clone())
        }
        (None, [Some(from), Some(to), Some(step)], None) => {
            Values::List(stepped(c, at, from, to, step)?)
        }
        (None, [None, None, None], Some(d)) if design.is_sampled() => {
            Values::Distribution(distribution(c, &at("distribution"), d)?)
        }
        (None, [None, None, None], Some(_)) => {
            return Err(c.bad(
                &at("distribution"),
                "is for sampled designs (latin_hypercube, monte_carlo); a grid lists values".into(),
            ))
        }
        _ => {
            return Err(c.bad(
                &at("key"),
                format!(
                "`{}` needs exactly one of: values = [...], from/to/step, distribution = {{...}}",
                p.key
            ),
            ))
        }
    };
    let mut with = Vec::new();
    for (key, v) in p.with.iter().flatten() {
        let here = at(&format!("with.{key}"));
        let n = match &values {
            Values::List(v) => v.len(),
            Values::Distribution(_) => {
                return Err(c.bad(&here, "goes with listed values, not a distribution".into()))
            }
        };
        let list = match v {
            toml::Value::Array(list) if list.len() == n => list.clone(),
            _ => {
                return Err(c.bad(
                    &here,
                    format!("must be a list of {n} values, one per value of `{}`", p.key),
                ))
            }
        };
        if key.is_empty() || key.split('.').any(str::is_empty) {
            return Err(c.bad(&here, format!("is not a dotted key (got `{key}`)")));
        }
        with.push((key.clone(), list));
    }
    Ok(Parameter {
        key: p.key.clone(),
        line: helistab_models::toml_lines::key_line(c.text, &at("key")),
        values,
        with,
    })
}

/// from, from + step, …, to (to included when the steps reach it within a millionth of a step).
fn stepped(
    c: &Check,
    at: &dyn Fn(&str) -> String,
    from: f64,
    to: f64,
    step: f64,
) -> Result<Vec<toml::Value>, HarnessError> {
    c.finite(&at("from"), from)?;
    c.finite(&at("to"), to)?;
    c.positive(&at("step"), step)?;
    if to < from {
        return Err(c.bad(&at("to"), format!("must be ≥ from = {from} (got {to})")));
    }
    let steps = ((to - from) / step + 1e-6).floor();
    if steps >= MAX_POINTS as f64 {
        return Err(c.bad(
            &at("step"),
            format!("gives more than {MAX_POINTS} values (got {step})"),
        ));
    }
    Ok((0..=steps as usize)
        .map(|k| toml::Value::Float(from + k as f64 * step))
        .collect())
}

fn distribution(c: &Check, key: &str, d: DistributionFile) -> Result<Distribution, HarnessError> {
    let finite = |name: &str, v: f64| c.finite(&format!("{key}.{name}"), v);
    let positive = |name: &str, v: f64| c.positive(&format!("{key}.{name}"), v);
    Ok(match d {
        DistributionFile::Uniform { low, high } => {
            finite("low", low)?;
            finite("high", high)?;
            if !(high > low) {
                return Err(c.bad(
                    &format!("{key}.high"),
                    format!("must be > low = {low} (got {high})"),
                ));
            }
            Distribution::Uniform { low, high }
        }
        DistributionFile::Normal { mean, std } => Distribution::Normal {
            mean: finite("mean", mean)?,
            std: positive("std", std)?,
        },
        DistributionFile::Lognormal { median, sigma } => Distribution::Lognormal {
            median: positive("median", median)?,
            sigma: positive("sigma", sigma)?,
        },
    })
}

impl Sweep {
    /// How many points the design has.
    pub fn point_count(&self) -> usize {
        match self.design {
            DesignKind::Grid => self
                .parameters
                .iter()
                .map(|p| match &p.values {
                    Values::List(v) => v.len(),
                    Values::Distribution(_) => 1,
                })
                .product(),
            _ => self.n,
        }
    }
}
