//! The Rerun recording (`recording.rrd`, Rerun 0.36): the deck and the helicopter in 3D, wheel reaction and friction
//! arrows, the aerodynamic forces at their points, the critical instantaneous centre of sliding on the deck,
//! ROS plots (analytic vs sim), wheel loads and MMS, onset events as text log entries, the scenario as static text.
//!
//! Timelines `sim_time` (the step's end time, integer nanoseconds) and `step`. Everything temporal is sent in
//! columns (`send_columns`) after the run, and the recording id is fixed, so two runs of a scenario carry the same
//! content (the file bytes differ: Rerun's row ids embed the wall clock). Contact forces and ROS are step
//! averages belonging to the step midpoint; they are plotted at the step's `sim_time`.

use crate::comparison::Comparison;
use crate::error::HarnessError;
use crate::modes::Mode;
use crate::runner::Run;
use crate::scenario::Scenario;
use helistab_analytic::Fidelity;
use helistab_models::HelicopterModel;
use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};
use rerun::archetypes::{
    Arrows3D, Boxes3D, Ellipsoids3D, Points3D, Scalars, SeriesLines, TextDocument, TextLog,
    Transform3D,
};
use rerun::components::{FillMode, TextLogLevel};
use rerun::datatypes::Quaternion;
use rerun::log::ChunkBatcherConfig;
use rerun::{RecordingStream, RecordingStreamBuilder, TimeCell, TimeColumn};
use std::path::Path;

/// Arrow length per newton of wheel reaction, m/N (10 kN ↔ 1 m).
const ARROW_M_PER_N: f64 = 1e-4;

fn f32x3(v: &Vector3<f64>) -> [f32; 3] {
    [v.x as f32, v.y as f32, v.z as f32]
}

fn quat(q: &UnitQuaternion<f64>) -> Quaternion {
    let c = q.coords;
    Quaternion::from_xyzw([c.x as f32, c.y as f32, c.z as f32, c.w as f32])
}

/// Rate of the 3D scene in the recording, Hz.
pub const SCENE_HZ: f64 = 60.0;
/// Highest rate of the plots in the recording, Hz.
pub const PLOT_HZ: f64 = 240.0;

fn nanos(t: f64) -> i64 {
    (t * 1e9).round() as i64
}

/// Writes the recording of a (possibly partial) run. The file is complete when this returns `Ok`.
pub fn write(
    path: &Path,
    scenario: &Scenario,
    model: &HelicopterModel,
    run: &Run,
    cmp: &Comparison,
) -> Result<(), HarnessError> {
    let rec = open(path, &format!("helistab-{}", scenario.name))?;
    let logged = log_all(&rec, scenario, model, run, cmp);
    close(rec, path, logged)
}

fn write_error(path: &Path, e: &dyn std::fmt::Display) -> HarnessError {
    HarnessError::Write {
        file: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// Opens a recording file, its folder created; `recording_id` is fixed by the caller so two runs on the same input
/// carry the same content. Wall-clock log times are off.
pub(crate) fn open(path: &Path, recording_id: &str) -> Result<RecordingStream, HarnessError> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| write_error(path, &e))?;
    }
    let rec = RecordingStreamBuilder::new("helistab")
        .recording_id(recording_id)
        .enabled(true)
        .batcher_config(ChunkBatcherConfig::DEFAULT)
        .save(path)
        .map_err(|e| write_error(path, &e))?;
    rec.set_log_time_enabled(false);
    Ok(rec)
}

/// Flushes and closes a recording, whether or not its logging (`logged`) succeeded: what was logged is kept. The
/// file is complete when this returns `Ok`.
pub(crate) fn close(
    rec: RecordingStream,
    path: &Path,
    logged: rerun::RecordingStreamResult<()>,
) -> Result<(), HarnessError> {
    let flushed = rec.flush_blocking();
    rec.disconnect();
    logged.map_err(|e| write_error(path, &e))?;
    flushed.map_err(|e| write_error(path, &e))
}

/// A named scalar series on `entity`, one value per time row (NaN: a gap in the line).
pub(crate) fn send_series<const N: usize>(
    rec: &RecordingStream,
    entity: &str,
    name: &str,
    color: Option<[u8; 3]>,
    times: [TimeColumn; N],
    values: Vec<f64>,
) -> rerun::RecordingStreamResult<()> {
    let lines = SeriesLines::new().with_names([name]);
    let lines = match color {
        Some(c) => lines.with_colors([c]),
        None => lines,
    };
    rec.log_static(entity, &lines)?;
    rec.send_columns(
        entity,
        times,
        Scalars::new(values).columns_of_unit_batches()?,
    )?;
    Ok(())
}

fn log_all(
    rec: &RecordingStream,
    scenario: &Scenario,
    model: &HelicopterModel,
    run: &Run,
    cmp: &Comparison,
) -> rerun::RecordingStreamResult<()> {
    rec.log_static(
        "scenario",
        &TextDocument::from_markdown(format!(
            "# {}\n\nfile `{}`, helicopter `{}`\n\n```toml\n{}\n```",
            scenario.name,
            scenario.file.display(),
            model.name,
            scenario.text
        )),
    )?;
    // Static geometry, in the frames of their parents.
    rec.log_static(
        "world/deck/surface",
        &Boxes3D::from_centers_and_half_sizes([[0.0f32, 0.0, -0.05]], [[12.0f32, 12.0, 0.05]])
            .with_colors([rerun::Color::from_rgb(90, 90, 100)])
            .with_fill_mode(FillMode::Solid),
    )?;
    if !model.visuals.is_empty() {
        rec.log_static(
            "world/helicopter/fuselage",
            &Boxes3D::from_centers_and_half_sizes(
                model.visuals.iter().map(|v| f32x3(&v.p_centre_body)),
                model.visuals.iter().map(|v| f32x3(&v.half_extents)),
            )
            .with_colors([rerun::Color::from_rgb(230, 160, 40)]),
        )?;
    }
    rec.log_static(
        "world/helicopter/wheels",
        &Ellipsoids3D::from_centers_and_radii(
            model.wheels.iter().map(|w| f32x3(&w.p_centre_body())),
            model.wheels.iter().map(|w| w.radius as f32),
        )
        .with_fill_mode(FillMode::Solid),
    )?;

    let samples = &run.samples;
    if samples.is_empty() {
        return Ok(());
    }
    // The plots at ≤ PLOT_HZ: every step of a 240 Hz run, every 4th of a 960 Hz one (timeseries.csv has them all).
    let plot_every = ((1.0 / scenario.solver.dt) / PLOT_HZ).round().max(1.0) as usize;
    let plotted: Vec<&crate::runner::Sample> = samples.iter().step_by(plot_every).collect();
    let t_ns: Vec<i64> = plotted.iter().map(|s| nanos(s.sim.t)).collect();
    let steps: Vec<i64> = plotted.iter().map(|s| s.sim.step as i64).collect();
    let times = || {
        [
            TimeColumn::new_duration_nanos("sim_time", t_ns.iter().copied()),
            TimeColumn::new_sequence("step", steps.iter().copied()),
        ]
    };
    // The 3D scene at ≤ SCENE_HZ (a viewer shows no more; at 960 Hz every step would make the recording four times
    // larger and its writing a quarter of the run); the plots below keep every step.
    let every = ((1.0 / scenario.solver.dt) / SCENE_HZ).round().max(1.0) as usize;
    let scene: Vec<&crate::runner::Sample> = samples.iter().step_by(every).collect();
    let scene_times = || {
        [
            TimeColumn::new_duration_nanos("sim_time", scene.iter().map(|s| nanos(s.sim.t))),
            TimeColumn::new_sequence("step", scene.iter().map(|s| s.sim.step as i64)),
        ]
    };
    let pose_columns = |isos: Vec<Isometry3<f64>>| {
        Transform3D::update_fields()
            .with_many_translation(
                isos.iter()
                    .map(|i| f32x3(&i.translation.vector))
                    .collect::<Vec<_>>(),
            )
            .with_many_quaternion(isos.iter().map(|i| quat(&i.rotation)).collect::<Vec<_>>())
            .columns_of_unit_batches()
    };
    rec.send_columns(
        "world/deck",
        scene_times(),
        pose_columns(
            scene
                .iter()
                .copied()
                .map(|s| s.sim.iso_world_deck)
                .collect(),
        )?,
    )?;
    rec.send_columns(
        "world/helicopter",
        scene_times(),
        pose_columns(
            scene
                .iter()
                .copied()
                .map(|s| s.sim.iso_world_body)
                .collect(),
        )?,
    )?;

    // Wheel reactions (normal + friction) as world-frame arrows from the contact points.
    let mut origins = Vec::with_capacity(3 * scene.len());
    let mut vectors = Vec::with_capacity(3 * scene.len());
    for s in scene.iter().copied() {
        let q = s.sim.iso_world_deck.rotation;
        for w in &s.sim.wheels {
            let p_world = s.sim.iso_world_deck * Point3::from(w.p_contact_deck);
            let f_deck = Vector3::new(w.friction_deck.x, w.friction_deck.y, w.normal);
            origins.push(f32x3(&p_world.coords));
            vectors.push(f32x3(&(q * f_deck * ARROW_M_PER_N)));
        }
    }
    rec.send_columns(
        "world/reactions",
        scene_times(),
        Arrows3D::from_vectors(vectors)
            .with_origins(origins)
            .columns(std::iter::repeat_n(3usize, scene.len()))?,
    )?;

    // Friction alone (10 × the scale: it is small beside the normal forces), and the aerodynamic forces at their
    // points (drag, lift, tail rotor, control), world frame.
    let mut f_origins = Vec::with_capacity(3 * scene.len());
    let mut f_vectors = Vec::with_capacity(3 * scene.len());
    for s in scene.iter().copied() {
        let q = s.sim.iso_world_deck.rotation;
        for w in &s.sim.wheels {
            f_origins.push(f32x3(
                &(s.sim.iso_world_deck * Point3::from(w.p_contact_deck)).coords,
            ));
            f_vectors.push(f32x3(&(q * w.friction_deck * (10.0 * ARROW_M_PER_N))));
        }
    }
    rec.send_columns(
        "world/friction",
        scene_times(),
        Arrows3D::from_vectors(f_vectors)
            .with_origins(f_origins)
            .columns(std::iter::repeat_n(3usize, scene.len()))?,
    )?;
    if scene.iter().copied().any(|s| {
        s.aero_world
            .iter()
            .any(|f| f.force_world != Vector3::zeros())
    }) {
        let origins: Vec<[f32; 3]> = scene
            .iter()
            .flat_map(|s| s.aero_world.iter().map(|f| f32x3(&f.p_world)))
            .collect();
        let vectors: Vec<[f32; 3]> = scene
            .iter()
            .flat_map(|s| {
                s.aero_world
                    .iter()
                    .map(|f| f32x3(&(f.force_world * ARROW_M_PER_N)))
            })
            .collect();
        rec.log_static(
            "world/aero",
            &TextDocument::new(
                "drag at the centre of pressure, lift at the hub, tail-rotor force, control force",
            ),
        )?;
        rec.send_columns(
            "world/aero/forces",
            scene_times(),
            Arrows3D::from_vectors(vectors)
                .with_origins(origins)
                .columns(std::iter::repeat_n(4usize, scene.len()))?,
        )?;
    }
    // The exact sliding analysis's critical instantaneous centre (rigid-body model), on the deck; none for a
    // translation.
    let iso_deck_body = scenario.placement.iso_deck_body();
    let centres: Vec<Option<[f32; 3]>> = scene
        .iter()
        .map(|s| {
            s.analytic.ros[Fidelity::RigidBody as usize]
                .slide_centre_body
                .map(|c| f32x3(&(iso_deck_body * Point3::new(c.x, c.y, 0.0)).coords))
        })
        .collect();
    rec.log_static(
        "world/deck/critical_centre",
        &Points3D::update_fields().with_radii([0.15f32]),
    )?;
    rec.send_columns(
        "world/deck/critical_centre",
        scene_times(),
        Points3D::new(centres.iter().flatten().copied().collect::<Vec<_>>())
            .columns(centres.iter().map(|c| usize::from(c.is_some())))?,
    )?;

    // Plots.
    for mode in Mode::ALL {
        let base = format!("plots/ros_{}", mode.name());
        type Series<'s> = (
            &'s str,
            [u8; 3],
            Box<dyn Fn(&crate::runner::Sample) -> Option<f64>>,
        );
        let series: [Series; 3] = [
            (
                "analytic_rigid_body",
                [40, 120, 230],
                Box::new(move |s| s.analytic.ros[Fidelity::RigidBody as usize].get(mode)),
            ),
            (
                "analytic_point_mass",
                [150, 150, 150],
                Box::new(move |s| s.analytic.ros[Fidelity::PointMass as usize].get(mode)),
            ),
            ("sim", [230, 60, 40], Box::new(move |s| s.ros_sim.get(mode))),
        ];
        for (name, color, f) in series {
            // Undefined values (sliding after a wheel unloaded) are gaps in the line: Rerun draws NaN as a gap.
            let values: Vec<f64> = plotted
                .iter()
                .copied()
                .map(|s| f(s).unwrap_or(f64::NAN))
                .collect();
            send_series(
                rec,
                &format!("{base}/{name}"),
                name,
                Some(color),
                times(),
                values,
            )?;
        }
    }
    for (i, name) in ["N", "P", "S"].iter().enumerate() {
        let values: Vec<f64> = plotted
            .iter()
            .copied()
            .map(|s| s.sim.wheels[i].normal)
            .collect();
        send_series(
            rec,
            &format!("plots/wheel_load/{name}"),
            name,
            None,
            times(),
            values,
        )?;
    }
    let mms = plotted
        .iter()
        .copied()
        .map(|s| s.analytic.severity.mms)
        .collect();
    send_series(rec, "plots/mms", "MMS", None, times(), mms)?;

    // The air at the helicopter: relative wind speed and main-rotor lift (when there are force models).
    if plotted.iter().copied().any(|s| s.air.is_some()) {
        for (path, name, f) in [
            (
                "plots/wind_speed",
                "relative wind, m/s",
                (|a: &crate::runner::AirSample| a.speed) as fn(&_) -> f64,
            ),
            ("plots/wind_beta", "relative wind from the nose, °", |a| {
                a.beta.to_degrees()
            }),
            ("plots/lift", "main-rotor lift, N", |a| a.lift),
        ] {
            let values: Vec<f64> = plotted
                .iter()
                .copied()
                .map(|s| s.air.as_ref().map_or(f64::NAN, f))
                .collect();
            send_series(rec, path, name, None, times(), values)?;
        }
    }

    // Events: text log entries, and a marker in the 3D view at the wheel of each simulated onset (deck frame).
    for o in &cmp.onsets {
        let Some(s) = samples.iter().find(|s| s.sim.step == o.event.step) else {
            continue;
        };
        let p = s.sim.wheels[o.event.wheel.index()].p_contact_deck;
        rec.set_time("sim_time", TimeCell::from_duration_nanos(nanos(o.event.t)));
        rec.set_time_sequence("step", o.event.step as i64);
        rec.log(
            format!(
                "world/deck/onsets/{}_{}",
                o.event.kind.name(),
                o.event.wheel.name()
            ),
            &Points3D::new([f32x3(&p)])
                .with_radii([0.25f32])
                .with_colors([rerun::Color::from_rgb(230, 40, 40)])
                .with_labels([format!("{} {}", o.event.kind.name(), o.event.wheel.name())]),
        )?;
    }
    for z in &cmp.zero_crossings {
        rec.set_time("sim_time", TimeCell::from_duration_nanos(nanos(z.t)));
        rec.set_time_sequence("step", (z.t / scenario.solver.dt).ceil() as i64);
        rec.log(
            "events/analytic",
            &TextLog::new(format!(
                "analytic ROS {} ({}) crosses 0 at t = {:.4} s, roll {:.3}°, pitch {:.3}°",
                z.mode.name(),
                z.fidelity.name(),
                z.t,
                z.attitude.roll.to_degrees(),
                z.attitude.pitch.to_degrees()
            ))
            .with_level(TextLogLevel::INFO),
        )?;
    }
    for o in &cmp.onsets {
        rec.set_time("sim_time", TimeCell::from_duration_nanos(nanos(o.event.t)));
        rec.set_time_sequence("step", o.event.step as i64);
        rec.log(
            "events/sim",
            &TextLog::new(format!(
                "sim {} of wheel {} at t = {:.4} s, roll {:.3}°, pitch {:.3}°",
                o.event.kind.name(),
                o.event.wheel.name(),
                o.event.t,
                o.attitude.roll.to_degrees(),
                o.attitude.pitch.to_degrees()
            ))
            .with_level(TextLogLevel::WARN),
        )?;
    }
    if let Some(f) = &run.failure {
        rec.log(
            "events/sim",
            &TextLog::new(f.to_string()).with_level(TextLogLevel::ERROR),
        )?;
    }
    Ok(())
}
