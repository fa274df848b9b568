//! The wheel loads' record (their clock is the trial's reference): each cell's reading tared and scaled to newtons,
//! bounded by what a wheel can carry.

use super::trial_file::LoadsFile;
use crate::error::HarnessError;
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

pub(crate) fn read_loads(
    path: &Path,
    file: &LoadsFile,
    check: &Check,
) -> Result<Loads, HarnessError> {
    let table = read_table(path, &["time_s", "load_N_n", "load_P_n", "load_S_n"], 4)?;
    let tare = file.tare_n.unwrap_or([0.0; 3]);
    let scale = file.scale.unwrap_or([1.0; 3]);
    for k in 0..3 {
        check.in_range(&format!("loads.tare_n[{k}]"), tare[k], -1e7, 1e7)?;
        check.in_range(&format!("loads.scale[{k}]"), scale[k], 1e-3, 1e3)?;
    }
    let raw = [1, 2, 3].map(|k| table.columns[k].clone());
    let newtons = [0, 1, 2].map(|k| raw[k].iter().map(|v| (v - tare[k]) * scale[k]).collect());
    // A wheel carries at most the weight of the heaviest type the URDF check admits (1e6 kg): past it a cell is a
    // fault. A little below zero is a tared cell's noise on an unloaded wheel.
    for (k, name) in ["load_N_n", "load_P_n", "load_S_n"].into_iter().enumerate() {
        let newtons: &Vec<f64> = &newtons[k];
        if let Some(i) = newtons.iter().position(|v| !(-1e4..=1e7).contains(v)) {
            return Err(helistab_models::ModelError::Csv {
                file: path.to_path_buf(),
                line: table.lines[i],
                column: name.to_string(),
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
