//! Replay of a recorded wind (an anemometer at rotor height) from CSV: columns `time_s`, `speed_m_s`, `from_deg`
//! and optionally `updraft_deg` (see [`crate::csv_table`]). Time zero of the run is the first sample; channels are
//! interpolated by natural cubic splines. The direction is unwrapped first so that 359° → 1° is a 2° change.

use super::{air_velocity_world, WindSource};
use crate::csv_table::read_table_with_optional;
use crate::error::ModelError;
use crate::signal::{unwrap_degrees, CubicSpline, DirectionFormat, Signal};
use nalgebra::Vector3;
use std::path::Path;

pub const WIND_COLUMNS: [&str; 3] = ["time_s", "speed_m_s", "from_deg"];

#[derive(Debug)]
pub struct ReplayedWind {
    speed: CubicSpline,
    from: CubicSpline,
    updraft: Option<CubicSpline>,
    pub duration_s: f64,
}

/// Reads a wind record (at least 4 samples; speeds ≥ 0).
pub fn load_wind_csv(path: &Path) -> Result<ReplayedWind, ModelError> {
    let mut t = read_table_with_optional(path, &WIND_COLUMNS, &["updraft_deg"], 4)?;
    let updraft_col = t.optional[0].take();
    let t0 = t.columns[0][0];
    let time: Vec<f64> = t.columns[0].iter().map(|x| x - t0).collect();
    if let Some(i) = t.columns[1].iter().position(|&u| u < 0.0) {
        return Err(ModelError::Csv {
            file: path.to_path_buf(),
            line: t.lines[i],
            column: "speed_m_s".into(),
            message: format!("must be ≥ 0 (got {})", t.columns[1][i]),
        });
    }
    if let Err((i, message)) = DirectionFormat::check(&t.columns[2], None) {
        return Err(ModelError::Csv {
            file: path.to_path_buf(),
            line: t.lines[i],
            column: "from_deg".into(),
            message,
        });
    }
    let from: Vec<f64> = unwrap_degrees(&t.columns[2])
        .iter()
        .map(|d| d.to_radians())
        .collect();
    Ok(ReplayedWind {
        duration_s: time[time.len() - 1],
        speed: CubicSpline::new(time.clone(), t.columns[1].clone()),
        from: CubicSpline::new(time.clone(), from),
        updraft: updraft_col
            .map(|u| CubicSpline::new(time, u.iter().map(|d| d.to_radians()).collect())),
    })
}

impl WindSource for ReplayedWind {
    fn v_air_world(&self, t: f64) -> Vector3<f64> {
        let updraft = self.updraft.as_ref().map_or(0.0, |u| u.at(t).value);
        air_velocity_world(
            self.speed.at(t).value.max(0.0),
            self.from.at(t).value,
            updraft,
        )
    }
}
