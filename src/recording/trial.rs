//! The Rerun recording of an analysed trial (`recording.rrd`, Rerun 0.36), on the timeline `time` (the loads'
//! clock, s) and `sample`: the wheel loads, FZT_exp against FGZ_mod, LIFT_exp, ROS_exp against ROS_mod per axis,
//! FLAT_exp against FLAT_mod and their residual, the rotor state; the trial file as static text. Every sample is
//! logged, in columns; the lines of a plot are the instances of one entity (`plots/ros_NS`: ROS_exp, ROS_mod).

use super::series::send_lines;
use super::stream::{RecResult, Recording};
use crate::error::HarnessError;
use crate::trial::series::{TrialSeries, AXES};
use rerun::archetypes::TextDocument;
use rerun::TimeColumn;
use std::path::Path;

const EXP: [u8; 3] = [220, 50, 40];
const MODEL: [u8; 3] = [40, 110, 220];

/// Writes the recording of the analysed trial `s`; what was logged is kept even when logging fails part way.
pub fn write(path: &Path, s: &TrialSeries, trial_text: &str) -> Result<(), HarnessError> {
    let rec = Recording::create(
        path,
        &format!("helistab-trial-{}", s.name),
        &if s.name.contains("trial") {
            s.name.clone()
        } else {
            format!("trial {}", s.name)
        },
        super::layout::trial(),
    )?;
    let logged = log_all(&rec, s, trial_text);
    rec.close(logged)
}

fn log_all(rec: &Recording, s: &TrialSeries, trial_text: &str) -> RecResult {
    rec.log_static(
        "trial",
        &TextDocument::from_markdown(format!(
            "# trial {}\n\nmass used for FGZ_mod: {:.1} kg\n\n```toml\n{trial_text}\n```",
            s.name, s.mass_kg
        )),
    )?;
    let t_ns: Vec<i64> = s
        .samples
        .iter()
        .map(|x| (x.t * 1e9).round() as i64)
        .collect();
    let times = || {
        [
            TimeColumn::new_duration_nanos("time", t_ns.iter().copied()),
            TimeColumn::new_sequence("sample", 0..t_ns.len() as i64),
        ]
    };
    // One entity per plot, its lines as the instances of each row (as in a run's recording).
    let loads: Vec<Vec<f64>> = (0..3)
        .map(|i| s.samples.iter().map(|x| x.loads[i]).collect())
        .collect();
    send_lines(
        rec,
        "plots/wheel_load",
        &["N", "P", "S"],
        None,
        times(),
        &[&loads[0], &loads[1], &loads[2]],
    )?;
    send_lines(
        rec,
        "plots/vertical",
        &["FZT_exp", "FGZ_mod"],
        Some(&[EXP, MODEL]),
        times(),
        &[&s.fzt_exp(), &s.fgz_mod()],
    )?;
    send_lines(
        rec,
        "plots/lift",
        &["LIFT_exp"],
        Some(&[EXP]),
        times(),
        &[&s.lift_exp()],
    )?;
    for (k, axis) in AXES.iter().enumerate() {
        send_lines(
            rec,
            &format!("plots/ros_{axis}"),
            &["ROS_exp", "ROS_mod"],
            Some(&[EXP, MODEL]),
            times(),
            &[&s.ros_exp[k], &s.ros_mod[k]],
        )?;
    }
    send_lines(
        rec,
        "plots/lateral",
        &["FLAT_exp", "FLAT_mod"],
        Some(&[EXP, MODEL]),
        times(),
        &[s.flat_exp, s.flat_mod],
    )?;
    let residual = s.flat_residual();
    send_lines(
        rec,
        "plots/lateral_residual",
        &["FLAT_exp − FLAT_mod"],
        None,
        times(),
        &[&residual],
    )?;
    let mpog: Vec<f64> = s
        .samples
        .iter()
        .map(|x| f64::from(u8::from(x.mpog)))
        .collect();
    send_lines(
        rec,
        "plots/mpog",
        &["rotors at MPOG"],
        None,
        times(),
        &[&mpog],
    )
}
