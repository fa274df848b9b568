//! Replay of a recorded MRU time series (CSV) as a six-DOF vessel motion.
//!
//! Columns (see [`crate::csv_table`] for the rules): `time_s`, `roll_deg`, `pitch_deg`, `yaw_deg` (the attitude,
//! which an MRU always outputs), and for each translation either its displacement or its acceleration:
//! `surge_m` or `surge_acc_m_s2`, `sway_m` or `sway_acc_m_s2`, `heave_m` or `heave_acc_m_s2` — of the MRU's
//! position, with the signs of [`VesselMotion`](super::VesselMotion) (surge forward, sway to starboard, heave up).
//! A record that holds only some translations (most helideck MRUs give heave alone) is read with
//! [`load_mru_csv_holding`]: the others are zero by declaration. Time zero of the run is the first sample.
//!
//! Every channel becomes a natural cubic spline, so the replayed motion is C² and its rates and accelerations are
//! the exact derivatives of the interpolant (never a separate, inconsistent differentiation of noisy samples). The
//! attitude rates come from the attitude spline; rate channels in the file are not read.
//!
//! An acceleration channel is integrated twice (on its spline, 16 trapezoids per sample interval) and the result's
//! least-squares straight line is removed: the initial velocity and position are unknown, and wave-frequency motion
//! has no mean drift. The displacement spline through the result then has, as its second derivative, the recorded
//! acceleration within the spline's interpolation error.

use super::vessel::SixDof;
use crate::csv_table::read_table_with_optional;
use crate::error::ModelError;
use crate::signal::{CubicSpline, Signal};
use std::path::Path;

/// Required columns.
pub const MRU_COLUMNS: [&str; 4] = ["time_s", "roll_deg", "pitch_deg", "yaw_deg"];
/// Per translation: (displacement column, acceleration column).
pub const MRU_TRANSLATIONS: [(&str, &str); 3] = [
    ("surge_m", "surge_acc_m_s2"),
    ("sway_m", "sway_acc_m_s2"),
    ("heave_m", "heave_acc_m_s2"),
];

/// A loaded record: the six channels and the duration it covers, s.
#[derive(Debug)]
pub struct MruRecord {
    pub dof: SixDof,
    pub duration_s: f64,
}

/// Displacement samples at `t` from acceleration samples `a`: twice integrated on the acceleration's spline, the
/// least-squares line removed.
pub fn displacement_from_acceleration(t: &[f64], a: &[f64]) -> Vec<f64> {
    const SUB: usize = 16;
    let s = CubicSpline::new(t.to_vec(), a.to_vec());
    let (mut v, mut x) = (0.0, 0.0);
    let mut out = vec![0.0; t.len()];
    for k in 1..t.len() {
        let h = (t[k] - t[k - 1]) / SUB as f64;
        for j in 0..SUB {
            let t0 = t[k - 1] + j as f64 * h;
            let (a0, a1) = (s.at(t0).value, s.at(t0 + h).value);
            let v1 = v + 0.5 * h * (a0 + a1);
            x += 0.5 * h * (v + v1);
            v = v1;
        }
        out[k] = x;
    }
    let n = t.len() as f64;
    let (mt, mx) = (t.iter().sum::<f64>() / n, out.iter().sum::<f64>() / n);
    let stt: f64 = t.iter().map(|ti| (ti - mt).powi(2)).sum();
    let stx: f64 = t
        .iter()
        .zip(&out)
        .map(|(ti, xi)| (ti - mt) * (xi - mx))
        .sum();
    let slope = stx / stt;
    t.iter()
        .zip(&out)
        .map(|(ti, xi)| xi - mx - slope * (ti - mt))
        .collect()
}

/// Reads an MRU record holding every translation. Needs at least 4 samples.
pub fn load_mru_csv(path: &Path) -> Result<MruRecord, ModelError> {
    load_mru_csv_holding(path, [true; 3])
}

/// Reads an MRU record that holds the translations `holds` (surge, sway, heave): each held one needs its column, the
/// others are zero by declaration and must have none (a column the declaration leaves out is a mistake, not data to
/// drop). Most helideck MRUs output roll, pitch, heading and heave only.
pub fn load_mru_csv_holding(path: &Path, holds: [bool; 3]) -> Result<MruRecord, ModelError> {
    let optional: Vec<&str> = MRU_TRANSLATIONS
        .iter()
        .flat_map(|(d, a)| [*d, *a])
        .collect();
    let t = read_table_with_optional(path, &MRU_COLUMNS, &optional, 4)?;
    let t0 = t.columns[0][0];
    let time: Vec<f64> = t.columns[0].iter().map(|x| x - t0).collect();
    let spline =
        |values: Vec<f64>| -> Box<dyn Signal> { Box::new(CubicSpline::new(time.clone(), values)) };
    let rad = 1f64.to_radians();
    let angle = |k: usize| spline(t.columns[k].iter().map(|v| v * rad).collect());
    let mut translation = Vec::with_capacity(3);
    for (i, (disp, acc)) in MRU_TRANSLATIONS.iter().enumerate() {
        if !holds[i] {
            if let Some(col) = [disp, acc]
                .iter()
                .zip([2 * i, 2 * i + 1])
                .find(|(_, k)| t.optional[*k].is_some())
            {
                return Err(ModelError::Csv {
                    file: path.to_path_buf(),
                    line: 1,
                    column: (*col.0).to_string(),
                    message: "the record has this column, but the scenario declares that it holds no such \
                              translation (deck_motion.translations)"
                        .into(),
                });
            }
            translation.push(Box::new(crate::signal::Zero) as Box<dyn Signal>);
            continue;
        }
        let values = match (&t.optional[2 * i], &t.optional[2 * i + 1]) {
            (Some(x), _) => x.clone(),
            (None, Some(a)) => displacement_from_acceleration(&time, a),
            (None, None) => {
                return Err(ModelError::Csv {
                    file: path.to_path_buf(),
                    line: 1,
                    column: (*disp).to_string(),
                    message: format!("missing column: give `{disp}` or `{acc}`"),
                })
            }
        };
        translation.push(spline(values));
    }
    let [surge, sway, heave]: [Box<dyn Signal>; 3] =
        translation.try_into().expect("three translations");
    Ok(MruRecord {
        duration_s: time[time.len() - 1],
        dof: SixDof {
            roll: angle(1),
            pitch: angle(2),
            yaw: angle(3),
            surge,
            sway,
            heave,
        },
    })
}
