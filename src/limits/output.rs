//! The outputs of `limits`: `limits.json` (schema in `docs/outputs.md`), `limits.csv` (the envelope in long form),
//! and the table printed on stdout. Written atomically.

use super::file::LimitsSpec;
use super::Limits;
use crate::error::HarnessError;
use crate::io::{write_atomic, write_atomic_with};
use helistab_analytic::envelope::LimitMode;
use serde_json::{json, Map, Value};
use std::path::Path;

/// The modes' names, in the order of every per-mode array.
pub fn mode_names() -> [&'static str; 5] {
    LimitMode::ALL.map(LimitMode::name)
}

fn tilt_deg(mms: f64) -> f64 {
    mms.atan().to_degrees()
}

fn name_of(i: Option<usize>) -> Value {
    i.map_or(Value::Null, |i| json!(mode_names()[i]))
}

/// `limits.json`'s content.
pub fn to_json(spec: &LimitsSpec, l: &Limits) -> Value {
    let names = mode_names();
    let per_mode = |f: &dyn Fn(usize) -> Value| -> Value {
        let mut m = Map::new();
        for (i, n) in names.iter().enumerate() {
            m.insert((*n).into(), f(i));
        }
        Value::Object(m)
    };
    let polar: Vec<Value> = l
        .motion_polar
        .iter()
        .map(|r| {
            json!({"theta_h_deg": r.theta_h_deg,
                   "critical_mms": per_mode(&|i| json!(r.critical[i]))})
        })
        .collect();
    let envelope: Vec<Value> = l
        .envelope
        .iter()
        .map(|r| {
            json!({"rwd_deg": r.rwd_deg, "wind_m_s": r.wind_m_s,
                   "critical": per_mode(&|i| r.critical[i].map_or(Value::Null, |c| json!({
                       "mms": c.mms, "tilt_deg": tilt_deg(c.mms), "theta_h_deg": c.theta_h_deg}))),
                   "governing": name_of(r.governing())})
        })
        .collect();
    let wind: Vec<Value> = l
        .wind_limits
        .iter()
        .map(|r| {
            json!({"rwd_deg": r.rwd_deg, "mms": r.mms,
                   "critical_wind_m_s": per_mode(&|i| json!(r.critical_wind_m_s[i])),
                   "governing": name_of(r.governing())})
        })
        .collect();
    json!({
        "helicopter": spec.model.name,
        "limits_file": spec.file.display().to_string(),
        "mu": spec.mu,
        "rotors": spec.rotors_name(),
        "a_z_g": spec.a_z_g,
        "deck": match spec.deck {
            helistab_analytic::envelope::DeckModel::Tilted => "tilted",
            helistab_analytic::envelope::DeckModel::Accelerating => "accelerating",
        },
        "modes": names,
        "motion_polar": polar,
        "envelope": envelope,
        "wind_limits": wind,
        "msi_wsi_limit": spec.msi_wsi.as_ref().map(|m| json!({
            "gust": match m.gust_factor {
                None => json!({"model": "froya", "gust_s": m.gust_s, "height_m": m.helideck_height_m + 10.0}),
                Some(f) => json!({"factor": f}),
            },
            "ros_margin": m.ros_margin,
            "wsi_limit_kt": super::msi_wsi::WSI_LIMIT_KT,
            "sectors": l.msi_wsi.iter().map(|c| json!({
                "half_width_deg": c.half_width_deg,
                "points": c.points.iter().map(|p| json!({
                    "wind_kt": p.wind_kt, "wsi_pct": p.wsi_pct, "gust_factor": p.gust_factor,
                    "gust_m_s": p.gust_m_s, "mms": p.mms, "msi": p.msi, "mode": p.mode,
                    "rwd_deg": p.rwd_deg, "theta_h_deg": p.theta_h_deg,
                })).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
        })),
        "evaluations": l.evaluations,
        "wall_s": l.wall_s,
    })
}

fn cell(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| x.to_string())
}

/// Writes `limits.csv`: `rwd_deg,wind_m_s,mode,critical_mms,critical_tilt_deg,theta_h_deg`, one row per
/// (RWD, speed, mode); empty cells where the mode has no limit.
pub fn write_csv(path: &Path, l: &Limits) -> Result<(), HarnessError> {
    let names = mode_names();
    write_atomic_with(path, |w| {
        writeln!(
            w,
            "rwd_deg,wind_m_s,mode,critical_mms,critical_tilt_deg,theta_h_deg"
        )?;
        for r in &l.envelope {
            for (i, c) in r.critical.iter().enumerate() {
                writeln!(
                    w,
                    "{},{},{},{},{},{}",
                    r.rwd_deg,
                    r.wind_m_s,
                    names[i],
                    cell(c.map(|c| c.mms)),
                    cell(c.map(|c| tilt_deg(c.mms))),
                    cell(c.map(|c| c.theta_h_deg)),
                )?;
            }
        }
        Ok(())
    })
}

/// Writes `limits.json`.
pub fn write_json(path: &Path, value: &Value) -> Result<(), HarnessError> {
    let mut text = serde_json::to_string_pretty(value).expect("limits serialise");
    text.push('\n');
    write_atomic(path, text.as_bytes())
}

/// The index of the grid value nearest `target` (angles: nearest modulo 360° when `angle`).
fn nearest(values: &[f64], target: f64, angle: bool) -> Option<usize> {
    let d = |v: f64| {
        if angle {
            let x = (v - target).rem_euclid(360.0);
            x.min(360.0 - x)
        } else {
            (v - target).abs()
        }
    };
    (0..values.len()).min_by(|&a, &b| d(values[a]).total_cmp(&d(values[b])))
}

/// The short table: per RWD sector (head, 45° steps), the governing mode and its critical MMS at up to five
/// wind speeds of the grid.
pub fn table(spec: &LimitsSpec, l: &Limits) -> String {
    let mut out = format!(
        "limits {}  helicopter {}  rotors {}  mu {}  a_z {} g  evaluations {}  wall {:.3} s\n",
        spec.name,
        spec.model.name,
        spec.rotors_name(),
        spec.mu,
        spec.a_z_g,
        l.evaluations,
        l.wall_s
    );
    if l.envelope.is_empty() {
        return out;
    }
    let n = spec.wind.len();
    let mut cols: Vec<usize> = (0..5).map(|k| k * (n - 1) / 4).collect();
    cols.dedup();
    out.push_str("governing mode and critical MMS (tilt) per relative wind direction\n");
    out.push_str(&format!("{:>8}", "RWD"));
    for &j in &cols {
        out.push_str(&format!("  {:>24}", format!("{} m/s", spec.wind[j])));
    }
    out.push('\n');
    let mut rows: Vec<usize> = (0..8)
        .filter_map(|k| nearest(&spec.rwd_deg, 45.0 * k as f64, true))
        .collect();
    rows.dedup();
    let names = mode_names();
    for i in rows {
        out.push_str(&format!("{:>7}°", spec.rwd_deg[i]));
        for &j in &cols {
            let r = &l.envelope[i * n + j];
            let text = match r.governing() {
                Some(g) => {
                    let m = r.critical[g].expect("the governing mode has a limit").mms;
                    format!("{} {:.3} ({:.1}°)", names[g], m, tilt_deg(m))
                }
                None => "—".into(),
            };
            out.push_str(&format!("  {text:>24}"));
        }
        out.push('\n');
    }
    out
}
