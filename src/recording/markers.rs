//! The onsets on the ROS plots: the ROS = 0 line on every mode's plot, and a marker at each side's first zero
//! crossing of that mode (the simulation's, the rigid-body and the point-mass model's), on entities under the
//! mode's plot (`plots/ros_<mode>/zero`, `…/onset_<side>`).

use super::run::ROS_SERIES;
use super::stream::{nanos, RecResult, Recording};
use crate::comparison::{Comparison, ZeroCrossing};
use crate::modes::Mode;
use crate::scenario::Scenario;
use helistab_analytic::Fidelity;
use rerun::archetypes::{Scalars, SeriesLines, SeriesPoints};
use rerun::components::MarkerShape;
use rerun::TimeColumn;

/// The sides marked: entity suffix, legend, the colour of the side's ROS line (`ROS_SERIES`), marker.
const SIDES: [(&str, &str, [u8; 3], MarkerShape); 3] = [
    ("sim", "sim onset", ROS_SERIES[2].1, MarkerShape::Diamond),
    (
        "rigid_body",
        "rigid-body zero crossing",
        ROS_SERIES[0].1,
        MarkerShape::Circle,
    ),
    (
        "point_mass",
        "point-mass zero crossing",
        ROS_SERIES[1].1,
        MarkerShape::Cross,
    ),
];

fn rows(rec: &Recording, entity: &str, at: &[(f64, u64)], values: Vec<f64>) -> RecResult {
    rec.send_columns(
        entity,
        [
            TimeColumn::new_duration_nanos("time", at.iter().map(|r| nanos(r.0))),
            TimeColumn::new_sequence("step", at.iter().map(|r| r.1 as i64)),
        ],
        Scalars::new(values).columns_of_unit_batches()?,
    )
}

pub(super) fn log(rec: &Recording, scenario: &Scenario, c: &Comparison) -> RecResult {
    let dt = scenario.solver.dt;
    let at = |t: f64| (t, (t / dt).round() as u64);
    let end = at(scenario.duration_s);
    for mode in Mode::ALL {
        let plot = format!("plots/ros_{}", mode.name());
        let zero = format!("{plot}/zero");
        rec.log_static(
            zero.as_str(),
            &SeriesLines::new()
                .with_names(["ROS = 0"])
                .with_colors([[120u8, 120, 120]])
                .with_widths([1.0f32]),
        )?;
        rows(rec, &zero, &[at(0.0), end], vec![0.0, 0.0])?;
        for (side, name, colour, shape) in SIDES {
            let list: &[ZeroCrossing] = if side == "sim" {
                &c.sim_crossings
            } else {
                &c.zero_crossings
            };
            let fidelity = match side {
                "rigid_body" => Some(Fidelity::RigidBody),
                "point_mass" => Some(Fidelity::PointMass),
                _ => None,
            };
            let Some(z) = list
                .iter()
                .find(|z| z.mode == mode && fidelity.is_none_or(|f| z.fidelity == f))
            else {
                continue;
            };
            let entity = format!("{plot}/onset_{side}");
            rec.log_static(
                entity.as_str(),
                &SeriesPoints::new()
                    .with_names([name])
                    .with_colors([colour])
                    .with_markers([shape])
                    .with_marker_sizes([6.0f32]),
            )?;
            rows(rec, &entity, &[at(z.t)], vec![0.0])?;
        }
    }
    Ok(())
}
