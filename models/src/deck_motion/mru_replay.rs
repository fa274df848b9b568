//! Replay of a recorded MRU time series (CSV) as a six-DOF vessel motion.
//!
//! Columns (see [`crate::csv_table`] for the rules): `time_s`, `roll_deg`, `pitch_deg`, `yaw_deg`, `surge_m`,
//! `sway_m`, `heave_m` — the attitude and the displacement of the MRU's position, with the signs of
//! [`VesselMotion`](super::VesselMotion). Time zero of the run is the first sample. Each channel is interpolated
//! by a natural cubic spline, so the replayed motion is C² and its rates and accelerations are the exact
//! derivatives of the interpolant (never a separate, inconsistent differentiation of noisy samples).

use super::vessel::SixDof;
use crate::csv_table::read_table;
use crate::error::ModelError;
use crate::signal::CubicSpline;
use std::path::Path;

pub const MRU_COLUMNS: [&str; 7] = [
    "time_s",
    "roll_deg",
    "pitch_deg",
    "yaw_deg",
    "surge_m",
    "sway_m",
    "heave_m",
];

/// A loaded record: the six channels and the duration it covers, s.
#[derive(Debug)]
pub struct MruRecord {
    pub dof: SixDof,
    pub duration_s: f64,
}

/// Reads an MRU record. Needs at least 4 samples.
pub fn load_mru_csv(path: &Path) -> Result<MruRecord, ModelError> {
    let t = read_table(path, &MRU_COLUMNS, 4)?;
    let t0 = t.columns[0][0];
    let time: Vec<f64> = t.columns[0].iter().map(|x| x - t0).collect();
    let spline = |k: usize, scale: f64| -> Box<dyn crate::signal::Signal> {
        Box::new(CubicSpline::new(
            time.clone(),
            t.columns[k].iter().map(|v| v * scale).collect(),
        ))
    };
    let rad = 1f64.to_radians();
    Ok(MruRecord {
        duration_s: time[time.len() - 1],
        dof: SixDof {
            roll: spline(1, rad),
            pitch: spline(2, rad),
            yaw: spline(3, rad),
            surge: spline(4, 1.0),
            sway: spline(5, 1.0),
            heave: spline(6, 1.0),
        },
    })
}
