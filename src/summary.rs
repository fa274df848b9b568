//! `summary.json` (schema in `docs/outputs.md`) and the short table printed on stdout.

use crate::comparison::Comparison;
use crate::error::HarnessError;
use crate::runner::Run;
use crate::scenario::Scenario;
use helistab_models::{DeckAttitude, HelicopterModel};
use serde::{Deserialize, Serialize};
use std::path::Path;

#[derive(Debug, Serialize)]
pub struct Summary {
    pub scenario: String,
    pub scenario_file: String,
    pub helicopter: String,
    pub duration_s: f64,
    pub steps: u64,
    pub dt_s: f64,
    /// false when the run stopped early; `failure` then says where and why.
    pub completed: bool,
    pub failure: Option<String>,
    /// When the simulated helicopter capsized (a wheel lifted and the CoG past the contact points' axis), s.
    pub capsized_at_s: Option<f64>,
    /// What the onsets led to: tipped over, slid, recovered (`crate::outcome`).
    pub outcome: crate::outcome::Outcome,
    /// The deck's HMS quantities (MSI, WSI, SHR, …) over the run (`crate::hms::deck`); none for a run that never
    /// started.
    pub hms: Option<crate::hms::deck::HmsSummary>,
    pub analytic: AnalyticSummary,
    pub sim: SimSummary,
    pub agreement: AgreementSummary,
}

#[derive(Debug, Serialize)]
pub struct AnalyticSummary {
    pub zero_crossings: Vec<ZeroCrossingJson>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ZeroCrossingJson {
    pub mode: String,
    pub model: String,
    pub t: f64,
    pub deck_roll_deg: f64,
    pub deck_pitch_deg: f64,
}

#[derive(Debug, Serialize)]
pub struct SimSummary {
    pub onsets: Vec<OnsetJson>,
    /// First zero crossing of each mode's ROS computed from the measured wheel forces.
    pub zero_crossings: Vec<ZeroCrossingJson>,
    /// Half the largest step-to-step change of the rigid-body tipping ROS over the compared samples (the kinematic
    /// deck's lag costs this much; see `convergence`).
    pub ros_half_step_change: f64,
    /// Solver settings that depart from the validated defaults, and where the run is not converged, with why
    /// that matters and what would be.
    pub warnings: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OnsetJson {
    pub kind: String,
    pub wheel: Option<String>,
    pub t: f64,
    pub step: u64,
    pub deck_roll_deg: f64,
    pub deck_pitch_deg: f64,
}

#[derive(Debug, Serialize)]
pub struct AgreementSummary {
    pub pass: bool,
    pub modes: Vec<ModeJson>,
    /// Each mode's ROS_sim − ROS_rigid split at the quasi-static band's edge ([`crate::comparison::ResidualSplit`]).
    pub residual_split: ResidualSplitJson,
}

#[derive(Debug, Serialize)]
pub struct ResidualSplitJson {
    pub band_hz: f64,
    pub modes: std::collections::BTreeMap<&'static str, crate::band_split::Split>,
    pub deck_mms: crate::band_split::Split,
    pub aero_over_weight: crate::band_split::Split,
}

#[derive(Debug, Serialize)]
pub struct ModeJson {
    pub mode: String,
    /// The analytic model compared with: `rigid_body` (always) or `point_mass` (when the scenario asks).
    pub model: &'static str,
    /// max |ROS_sim − ROS_analytic(model)| before the first onset; null where nothing was compared or the simulated
    /// helicopter was off its wheels when comparing began.
    pub ros_max_abs_diff: Option<f64>,
    /// Step-to-step alternation of ROS_sim − ROS_analytic(model) over the same samples (RMS of a quarter of the
    /// second difference); absent without three consecutive samples.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ros_chatter: Option<f64>,
    /// The compared zero crossing of `model` and the simulated onset, s; null when that side did not fail first in
    /// this mode.
    pub analytic_onset_t: Option<f64>,
    pub sim_onset_t: Option<f64>,
    /// Sim onset time − analytic zero-crossing time, s.
    pub onset_dt_s: Option<f64>,
    /// Deck inclination at sim onset − at analytic zero crossing, degrees.
    pub onset_dangle_deg: Option<f64>,
    pub pass: bool,
    pub reason: Option<&'static str>,
    /// The scenario expects this mode to disagree (its documented finding); `pass` then means it did.
    pub expected_disagreement: bool,
    /// What `pass` held the measured values to.
    pub tolerance: ToleranceJson,
}

/// A model's agreement tolerances as the scenario sets them.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ToleranceJson {
    pub ros_max_abs: f64,
    /// Null: onset times are not compared.
    pub onset_time_s: Option<f64>,
    pub onset_angle_deg: f64,
}

impl ModeJson {
    /// The mode, prefixed by the model when it is not the rigid body (`point_mass tip_NS`).
    pub fn label(&self) -> String {
        match self.model {
            "rigid_body" => self.mode.clone(),
            model => format!("{model} {}", self.mode),
        }
    }
}

fn roll_pitch(a: &DeckAttitude) -> (f64, f64) {
    (a.roll.to_degrees(), a.pitch.to_degrees())
}

pub fn build(scenario: &Scenario, model: &HelicopterModel, run: &Run, cmp: &Comparison) -> Summary {
    let crossing_json = |z: &crate::comparison::ZeroCrossing| {
        let (r, p) = roll_pitch(&z.attitude);
        ZeroCrossingJson {
            mode: z.mode.name().to_string(),
            model: z.fidelity.name().to_string(),
            t: z.t,
            deck_roll_deg: r,
            deck_pitch_deg: p,
        }
    };
    let sim_crossings = cmp
        .sim_crossings
        .iter()
        .map(|z| ZeroCrossingJson {
            model: "sim".to_string(),
            ..crossing_json(z)
        })
        .collect();
    let zero_crossings = cmp.zero_crossings.iter().map(crossing_json).collect();
    let onsets = cmp
        .onsets
        .iter()
        .map(|o| {
            let (r, p) = roll_pitch(&o.attitude);
            OnsetJson {
                kind: o.event.kind.name().to_string(),
                wheel: Some(o.event.wheel.name().to_string()),
                t: o.event.t,
                step: o.event.step,
                deck_roll_deg: r,
                deck_pitch_deg: p,
            }
        })
        .collect();
    let tolerance = |model| {
        let t = scenario
            .agreement
            .compared
            .iter()
            .find(|t| t.model == model)
            .expect("a compared model has its tolerances");
        ToleranceJson {
            ros_max_abs: t.ros_max_abs,
            onset_time_s: t.onset_time_s.is_finite().then_some(t.onset_time_s),
            onset_angle_deg: t.onset_angle.to_degrees(),
        }
    };
    let modes = cmp
        .modes
        .iter()
        .map(|m| ModeJson {
            tolerance: tolerance(m.model),
            mode: m.mode.name().to_string(),
            model: m.model.name(),
            ros_max_abs_diff: m.ros_max_abs_diff,
            ros_chatter: m.chatter,
            analytic_onset_t: m.analytic_t,
            sim_onset_t: m.sim_t,
            onset_dt_s: m.onset_dt,
            onset_dangle_deg: m.onset_dangle.map(f64::to_degrees),
            pass: m.pass,
            reason: m.reason,
            expected_disagreement: m.expected_disagreement,
        })
        .collect();
    Summary {
        scenario: scenario.name.clone(),
        scenario_file: scenario.file.display().to_string(),
        helicopter: model.name.clone(),
        duration_s: scenario.duration_s,
        steps: run.steps,
        dt_s: scenario.solver.dt,
        completed: run.failure.is_none(),
        failure: run.failure.as_ref().map(|e| e.to_string()),
        capsized_at_s: run.capsized_at,
        outcome: run.outcome.clone(),
        hms: run.hms.clone(),
        analytic: AnalyticSummary { zero_crossings },
        sim: SimSummary {
            onsets,
            zero_crossings: sim_crossings,
            ros_half_step_change: cmp.half_step_change,
            warnings: [
                scenario.notes.clone(),
                scenario.solver.departures_from_default(),
                crate::convergence::warnings(&scenario.solver, scenario.deck_accelerates, cmp),
            ]
            .concat(),
        },
        agreement: AgreementSummary {
            pass: cmp.pass(),
            modes,
            residual_split: ResidualSplitJson {
                band_hz: cmp.residual_split.band_hz,
                modes: cmp
                    .residual_split
                    .modes
                    .iter()
                    .map(|(m, s)| (m.name(), *s))
                    .collect(),
                deck_mms: cmp.residual_split.deck_mms,
                aero_over_weight: cmp.residual_split.aero_over_weight,
            },
        },
    }
}

pub fn write_json(summary: &Summary, path: &Path) -> Result<(), HarnessError> {
    let text = serde_json::to_string_pretty(summary).expect("the summary serialises");
    crate::io::write_atomic(path, text.as_bytes())
}

/// The short human-readable comparison table.
pub fn table(summary: &Summary) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "scenario {}  helicopter {}  steps {}  dt {:.6} s",
        summary.scenario, summary.helicopter, summary.steps, summary.dt_s
    );
    if let Some(f) = &summary.failure {
        let _ = writeln!(s, "RUN STOPPED EARLY: {f}");
    }
    let _ = writeln!(
        s,
        "{:<12} {:>11} {:>10} {:>11} {:>10} {:>12} {:>6}",
        "mode", "analytic t", "tilt", "sim t", "tilt", "max|dROS|", "pass"
    );
    for (i, m) in summary.agreement.modes.iter().enumerate() {
        // The rigid-body rows come first; the point-mass ones (when the scenario asks for them) under a heading.
        if i > 0 && m.model != summary.agreement.modes[i - 1].model {
            let _ = writeln!(s, "against the {} model:", m.model.replace('_', "-"));
        }
        let angle = |t: Option<f64>, list: &[ZeroCrossingJson]| {
            t.and_then(|t| list.iter().find(|z| z.mode == m.mode && z.t == t))
                .map(|z| z.deck_roll_deg.hypot(z.deck_pitch_deg))
        };
        let f = |v: Option<f64>, unit: &str| {
            v.map(|x| format!("{x:.3}{unit}"))
                .unwrap_or_else(|| "—".into())
        };
        let _ = writeln!(
            s,
            "{:<12} {:>11} {:>10} {:>11} {:>10} {:>12} {:>6}",
            m.mode,
            f(m.analytic_onset_t, " s"),
            f(
                angle(m.analytic_onset_t, &summary.analytic.zero_crossings),
                "°"
            ),
            f(m.sim_onset_t, " s"),
            f(angle(m.sim_onset_t, &summary.sim.zero_crossings), "°"),
            m.ros_max_abs_diff
                .map_or("—".into(), |d| format!("{d:.2e}")),
            match (m.pass, m.expected_disagreement) {
                (true, false) => "yes",
                (true, true) => "yes (expected disagreement)",
                (false, _) => "NO",
            }
        );
    }
    let o = &summary.outcome;
    match o.describe() {
        Some(line) => {
            let _ = write!(s, "outcome {line}");
            if let Some(tb) = o.body_contact_t_s {
                let _ = write!(s, ", airframe on the deck at {tb:.3} s");
            }
            let _ = writeln!(s);
        }
        None => {
            let _ = writeln!(s, "outcome: no onset");
        }
    }
    for w in &summary.sim.warnings {
        let _ = writeln!(s, "warning: {w}");
    }
    s
}
