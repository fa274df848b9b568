//! The wheel loads' record (their clock is the trial's reference): each cell's reading tared and scaled to newtons,
//! bounded by what a wheel can carry.

use super::trial_file::LoadsFile;
use crate::error::HarnessError;
use crate::instruments::columns::{channel, headers, Channel};
use crate::io::Check;
use helistab_models::read_table;
use std::path::Path;

/// The wheel loads, their clock the reference.
pub struct Loads {
    pub t: Vec<f64>,
    /// As the cells read, in the file's unit (N, P, S).
    pub raw: [Vec<f64>; 3],
    /// (reading − tare)·scale, N.
    pub newtons: [Vec<f64>; 3],
    pub tare: [f64; 3],
    pub scale: [f64; 3],
}

/// The load cells' channels: the time and each wheel's reading.
pub const LOAD_CHANNELS: [Channel; 4] = [
    channel("time", "time_s"),
    channel("load_N", "load_N_n"),
    channel("load_P", "load_P_n"),
    channel("load_S", "load_S_n"),
];

pub(crate) fn read_loads(
    path: &Path,
    file: &LoadsFile,
    check: &Check,
) -> Result<Loads, HarnessError> {
    if file.tare_n.is_some() {
        return Err(check.bad(
            "loads.tare_n",
            "is now `tare`: each cell's reading at zero load, in the cell's own reading unit"
                .into(),
        ));
    }
    let headers = headers(
        &LOAD_CHANNELS,
        file.columns.as_ref(),
        "loads.columns",
        check,
    )?;
    let names: Vec<&str> = headers.iter().map(String::as_str).collect();
    let table = read_table(path, &names, 4)?;
    let tare = file.tare.unwrap_or([0.0; 3]);
    let scale = file.scale.unwrap_or([1.0; 3]);
    // The factor is bounded only by being one (finite, not zero): a cell read in mV/V takes ~2.5e4 N per unit.
    // What is physical, the load it gives, is bounded below.
    for k in 0..3 {
        check.finite(&format!("loads.tare[{k}]"), tare[k])?;
        let s = check.finite(&format!("loads.scale[{k}]"), scale[k])?;
        if s == 0.0 {
            return Err(check.bad(&format!("loads.scale[{k}]"), "must not be 0".into()));
        }
    }
    let raw = [1, 2, 3].map(|k| table.columns[k].clone());
    let newtons = [0, 1, 2].map(|k| raw[k].iter().map(|v| (v - tare[k]) * scale[k]).collect());
    // A wheel carries at most the weight of the heaviest type the URDF check admits (1e6 kg): past it a cell is a
    // fault. A little below zero is a tared cell's noise on an unloaded wheel.
    for (k, name) in headers[1..].iter().enumerate() {
        let newtons: &Vec<f64> = &newtons[k];
        if let Some(i) = newtons.iter().position(|v| !(-1e4..=1e7).contains(v)) {
            return Err(helistab_models::ModelError::Csv {
                file: path.to_path_buf(),
                line: table.lines[i],
                column: name.clone(),
                message: format!(
                    "must give a wheel load in [−1e4, 1e7] N once tared and scaled (got {}, which is {} N)",
                    raw[k][i], newtons[i]
                ),
            }
            .into());
        }
    }
    Ok(Loads {
        t: table.columns[0].clone(),
        raw,
        newtons,
        tare,
        scale,
    })
}
