//! One finished point, as a line of `points.jsonl` (field names as in `summary.json`), and reading such a file back
//! for `--resume` and `sweep merge`.

use super::envelope::EnvelopeRecord;
use super::file::{Metric, MetricField};
use super::limit_check::LimitCheckRecord;
use crate::error::HarnessError;
use crate::summary::{OnsetJson, Summary, ZeroCrossingJson};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PointRecord {
    pub index: usize,
    /// Each swept key and the point's value.
    pub parameters: BTreeMap<String, serde_json::Value>,
    /// false when the run stopped early (`failure` says why): an error of the sweep, not a disagreement.
    pub completed: bool,
    pub failure: Option<String>,
    /// true when the run completed and every compared mode met the base scenario's tolerances.
    pub pass: bool,
    pub capsized_at_s: Option<f64>,
    /// What the onsets led to (as `summary.json`'s `outcome`).
    pub outcome: crate::outcome::Outcome,
    /// The deck's HMS quantities (as `summary.json`'s `hms`).
    pub hms: Option<crate::hms::deck::HmsSummary>,
    /// The analytic models' first zero crossing per mode.
    pub analytic: Vec<ZeroCrossingJson>,
    pub sim: SimRecord,
    /// Per analytic model (`rigid_body`, and `point_mass` when the base compares it), per mode.
    pub agreement: BTreeMap<String, BTreeMap<String, ModeRecord>>,
    /// The `limits` envelope at the point, when the sweep asks for it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub envelope: Option<EnvelopeRecord>,
    /// The point's MSI and WSI against the limits, when the sweep asks for it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub limit_check: Option<LimitCheckRecord>,
    /// Wall time of the point, s (the one field that differs between two runs of the same point).
    pub wall_s: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimRecord {
    pub zero_crossings: Vec<ZeroCrossingJson>,
    /// The onset detector's events (each kind and wheel once, at its first occurrence).
    pub first_onsets: Vec<OnsetJson>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ModeRecord {
    pub analytic_onset_t: Option<f64>,
    pub sim_onset_t: Option<f64>,
    pub onset_dt_s: Option<f64>,
    pub onset_dangle_deg: Option<f64>,
    /// None where it is not defined (see `ModeJson::ros_max_abs_diff`).
    pub ros_max_abs_diff: Option<f64>,
    pub pass: bool,
}

impl PointRecord {
    pub fn new(
        index: usize,
        parameters: &[(String, toml::Value)],
        summary: Summary,
        wall_s: f64,
    ) -> PointRecord {
        let mut agreement: BTreeMap<String, BTreeMap<String, ModeRecord>> = BTreeMap::new();
        for m in &summary.agreement.modes {
            agreement.entry(m.model.to_string()).or_default().insert(
                m.mode.clone(),
                ModeRecord {
                    analytic_onset_t: m.analytic_onset_t,
                    sim_onset_t: m.sim_onset_t,
                    onset_dt_s: m.onset_dt_s,
                    onset_dangle_deg: m.onset_dangle_deg,
                    ros_max_abs_diff: m.ros_max_abs_diff,
                    pass: m.pass,
                },
            );
        }
        PointRecord {
            index,
            parameters: parameters
                .iter()
                .map(|(k, v)| (k.clone(), json_of(v)))
                .collect(),
            completed: summary.completed,
            failure: summary.failure,
            pass: summary.completed && summary.agreement.pass,
            capsized_at_s: summary.capsized_at_s,
            outcome: summary.outcome,
            hms: summary.hms,
            analytic: summary.analytic.zero_crossings,
            sim: SimRecord {
                zero_crossings: summary.sim.zero_crossings,
                first_onsets: summary.sim.onsets,
            },
            agreement,
            envelope: None,
            limit_check: None,
            wall_s,
        }
    }

    /// Whether the point has a verdict: its run reached its end, or had a settled simulated onset before it stopped
    /// (what stopped it afterwards does not undo the onset).
    pub fn has_verdict(&self) -> bool {
        self.completed || self.outcome.onset_t_s.is_some() || !self.sim.zero_crossings.is_empty()
    }

    /// The first onset time of the simulation (`model` None) or of an analytic model, within the run.
    pub fn onset_t(&self, model: Option<&str>) -> Option<f64> {
        let list = match model {
            None => &self.sim.zero_crossings,
            Some(_) => &self.analytic,
        };
        list.iter()
            .filter(|z| model.is_none_or(|m| z.model == m))
            .map(|z| z.t)
            .reduce(f64::min)
    }

    /// A metric's value at this point; None where it has none (no onset on one side, a model not compared).
    pub fn metric(&self, m: &Metric) -> Option<f64> {
        let model = m.model.map(|f| f.name());
        match m.field {
            MetricField::OnsetT => return self.onset_t(model),
            MetricField::EnvelopeTilt => return self.envelope.as_ref()?.critical_tilt_deg,
            MetricField::EnvelopeDTilt => return self.envelope.as_ref()?.dtilt_deg,
            MetricField::HmsMsi => return self.hms.as_ref()?.msi,
            MetricField::HmsWsi => return self.hms.as_ref()?.wsi_pct,
            MetricField::HmsShr => return self.hms.as_ref()?.shr_m_s,
            _ => {}
        }
        let modes = self.agreement.get(model?)?;
        let read = |r: &ModeRecord| match m.field {
            MetricField::OnsetDt => r.onset_dt_s,
            MetricField::OnsetDangle => r.onset_dangle_deg,
            MetricField::RosMaxAbsDiff => r.ros_max_abs_diff,
            MetricField::OnsetT
            | MetricField::EnvelopeTilt
            | MetricField::EnvelopeDTilt
            | MetricField::HmsMsi
            | MetricField::HmsWsi
            | MetricField::HmsShr => unreachable!("handled above"),
        };
        match (m.mode, m.field) {
            (Some(mode), _) => read(modes.get(mode.name())?),
            (None, MetricField::RosMaxAbsDiff) => modes.values().filter_map(read).reduce(f64::max),
            // The mode compared at the first onset: the one whose simulated onset comes first.
            (None, _) => modes
                .values()
                .filter(|r| read(r).is_some())
                .min_by(|a, b| {
                    a.sim_onset_t
                        .unwrap_or(f64::INFINITY)
                        .total_cmp(&b.sim_onset_t.unwrap_or(f64::INFINITY))
                })
                .and_then(read),
        }
    }
}

fn json_of(v: &toml::Value) -> serde_json::Value {
    match v {
        toml::Value::String(s) => s.clone().into(),
        toml::Value::Integer(i) => (*i).into(),
        toml::Value::Float(f) => (*f).into(),
        toml::Value::Boolean(b) => (*b).into(),
        other => serde_json::to_value(other).unwrap_or_else(|_| other.to_string().into()),
    }
}

/// `points.jsonl` open for appending: each record is one line, written and flushed as its point finishes, so a
/// crash loses at most the line being written.
pub struct JsonlAppender {
    file: std::fs::File,
    path: std::path::PathBuf,
}

impl JsonlAppender {
    pub fn open(path: &Path) -> Result<JsonlAppender, HarnessError> {
        let file = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .map_err(|e| HarnessError::Write {
                file: path.to_path_buf(),
                message: e.to_string(),
            })?;
        Ok(JsonlAppender {
            file,
            path: path.to_path_buf(),
        })
    }

    pub fn append(&mut self, r: &PointRecord) -> Result<(), HarnessError> {
        let mut line = serde_json::to_string(r).expect("a record serialises");
        line.push('\n');
        // One write of the whole line: lines of points finishing together never interleave.
        self.file
            .write_all(line.as_bytes())
            .and_then(|()| self.file.flush())
            .map_err(|e| HarnessError::Write {
                file: self.path.clone(),
                message: e.to_string(),
            })
    }
}

/// The records of a `points.jsonl` (none if it does not exist). A last line without its newline is what a killed
/// run leaves: it is cut off the file (with `repair`) and its point runs again; any other unreadable line is an
/// error naming it.
pub fn read_jsonl(path: &Path, repair: bool) -> Result<Vec<PointRecord>, HarnessError> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(source) => {
            return Err(HarnessError::Read {
                file: path.to_path_buf(),
                source,
            })
        }
    };
    let complete = text.rfind('\n').map_or(0, |i| i + 1);
    if complete < text.len() && repair {
        let file = std::fs::OpenOptions::new()
            .write(true)
            .open(path)
            .and_then(|f| f.set_len(complete as u64));
        file.map_err(|e| HarnessError::Write {
            file: path.to_path_buf(),
            message: format!("cannot cut the unfinished last line: {e}"),
        })?;
    }
    text[..complete]
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, l)| {
            serde_json::from_str(l).map_err(|e| HarnessError::Scenario {
                file: path.to_path_buf(),
                message: format!("line {}: not a point record: {e}", i + 1),
            })
        })
        .collect()
}
