//! CGZ from a weighing (section 5.5): three jacks under known jacking points, read once with the helicopter level
//! and once with it deliberately rolled by a small, accurately measured angle.
//!
//! Body frame (x aft, y starboard, z up; the paper's CGX, CGY, CGZ are then measured from the frame's origin — give
//! the jacking points relative to the nose-wheel contact N and the deck plane to get the paper's values). The
//! jacks push vertically (world frame). Level: W = ΣFᵢ, CGX = ΣFᵢxᵢ/W, CGY = ΣFᵢyᵢ/W. Rolled by φ (> 0 starboard
//! down: the body turns by −φ about x, so a body point (y, z) is at world y_w = y·cos φ + z·sin φ): the lateral
//! moment balance ΣFᵢ·(yᵢ cos φ + zᵢ sin φ) = W·(CGY cos φ + CGZ sin φ) gives
//!
//!   CGZ = (A − CGY)·cot φ + B,  A = ΣFᵢ′yᵢ / W′, B = ΣFᵢ′zᵢ / W′ (the rolled loads Fᵢ′),
//!
//! and ∂CGZ/∂φ = −(A − CGY)/sin²φ ≈ −(CGZ − B)/(sin φ·cos φ): an angle error δφ costs (CGZ − B)·δφ/φ, so the
//! roll must be measured accurately and the jacking points should be high. At φ = 0 CGZ is unobservable.

use crate::error::HarnessError;
use serde::{Deserialize, Serialize};
use std::path::Path;

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WeighingFile {
    /// g, m/s² (default 9.80665).
    #[serde(default = "g0")]
    pub gravity_m_s2: f64,
    /// The roll of the second reading, degrees, > 0 starboard down.
    pub roll_deg: f64,
    /// Its measurement uncertainty (one standard deviation), degrees.
    #[serde(default)]
    pub roll_uncertainty_deg: f64,
    /// Exactly three jacks.
    pub jack: Vec<JackFile>,
}

fn g0() -> f64 {
    helistab_analytic::STANDARD_GRAVITY
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JackFile {
    pub name: String,
    /// Jacking point, body frame, m.
    #[serde(deserialize_with = "crate::io::exact")]
    pub position_body_m: [f64; 3],
    /// Load with the helicopter level, N.
    pub level_n: f64,
    /// Load with it rolled, N.
    pub rolled_n: f64,
}

/// The weighing's results.
#[derive(Debug, Clone, Serialize)]
pub struct CgResult {
    pub mass_kg: f64,
    pub cgx_m: f64,
    pub cgy_m: f64,
    pub cgz_m: f64,
    /// ∂CGZ/∂φ, m per degree of roll.
    pub dcgz_droll_m_per_deg: f64,
    /// |∂CGZ/∂φ|·roll_uncertainty_deg, m: CGZ's uncertainty from the angle alone.
    pub cgz_uncertainty_m: f64,
}

/// The computation, on validated numbers: jacks (position, level load, rolled load), roll (rad), g.
pub fn solve(jacks: &[([f64; 3], f64, f64); 3], roll: f64, g: f64) -> CgResult {
    let w: f64 = jacks.iter().map(|j| j.1).sum();
    let cgx = jacks.iter().map(|j| j.1 * j.0[0]).sum::<f64>() / w;
    let cgy = jacks.iter().map(|j| j.1 * j.0[1]).sum::<f64>() / w;
    let w_r: f64 = jacks.iter().map(|j| j.2).sum();
    let a = jacks.iter().map(|j| j.2 * j.0[1]).sum::<f64>() / w_r;
    let b = jacks.iter().map(|j| j.2 * j.0[2]).sum::<f64>() / w_r;
    CgResult {
        mass_kg: w / g,
        cgx_m: cgx,
        cgy_m: cgy,
        cgz_m: (a - cgy) / roll.tan() + b,
        dcgz_droll_m_per_deg: -(a - cgy) / roll.sin().powi(2) * 1f64.to_radians(),
        cgz_uncertainty_m: 0.0,
    }
}

/// Reads a weighing file and computes the CoG.
pub fn from_file(file: &Path) -> Result<CgResult, HarnessError> {
    let (raw, text): (WeighingFile, String) = crate::io::read_toml(file)?;
    let check = crate::io::Check { file, text: &text };
    let bad = |key: &str, message: String| check.bad(key, message);
    if raw.jack.len() != 3 {
        return Err(bad(
            "jack",
            format!("needs exactly three jacks (got {})", raw.jack.len()),
        ));
    }
    if !(raw.roll_deg.is_finite() && raw.roll_deg.abs() <= 10.0) {
        return Err(bad(
            "roll_deg",
            format!("must be within ±10° (got {})", raw.roll_deg),
        ));
    }
    if raw.roll_deg.abs() < 0.1 {
        return Err(bad(
            "roll_deg",
            format!(
                "{}°: CGZ is unobservable without a roll (the level and rolled readings then say the same); \
                 roll the helicopter by 1–2° and measure the angle accurately",
                raw.roll_deg
            ),
        ));
    }
    if !(raw.roll_uncertainty_deg.is_finite() && raw.roll_uncertainty_deg >= 0.0) {
        return Err(bad(
            "roll_uncertainty_deg",
            format!("must be ≥ 0 (got {})", raw.roll_uncertainty_deg),
        ));
    }
    if !(raw.gravity_m_s2.is_finite() && raw.gravity_m_s2 > 0.0) {
        return Err(bad(
            "gravity_m_s2",
            format!("must be > 0 (got {})", raw.gravity_m_s2),
        ));
    }
    let mut jacks = [([0.0; 3], 0.0, 0.0); 3];
    for (i, j) in raw.jack.iter().enumerate() {
        // The key is the document's path (so that the error can name its line); the message names the jack.
        let key = |f: &str| format!("jack[{i}].{f}");
        if !j.position_body_m.iter().all(|v| v.is_finite()) {
            return Err(bad(
                &key("position_body_m"),
                format!(
                    "jack {:?}: must be finite (got {:?})",
                    j.name, j.position_body_m
                ),
            ));
        }
        for (f, v) in [("level_n", j.level_n), ("rolled_n", j.rolled_n)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(
                    &key(f),
                    format!("jack {:?}: a jack load must be > 0 N (got {v})", j.name),
                ));
            }
        }
        jacks[i] = (j.position_body_m, j.level_n, j.rolled_n);
    }
    // The jacks must not be in a line seen from above (CGX, CGY would be undetermined).
    let [p0, p1, p2] = [jacks[0].0, jacks[1].0, jacks[2].0];
    let area = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (p1[1] - p0[1]);
    if area.abs() < 1e-3 {
        return Err(bad(
            "jack",
            "the three jacking points are in a line seen from above".into(),
        ));
    }
    let mut r = solve(&jacks, raw.roll_deg.to_radians(), raw.gravity_m_s2);
    r.cgz_uncertainty_m = r.dcgz_droll_m_per_deg.abs() * raw.roll_uncertainty_deg;
    Ok(r)
}
