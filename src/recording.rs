//! The Rerun recording (`recording.rrd`, Rerun 0.36): the deck and the helicopter in 3D, wheel reaction and friction
//! arrows, the aerodynamic forces at their points, the critical instantaneous centre of sliding on the deck,
//! ROS plots (analytic vs sim), wheel loads and MMS, onset events as text log entries, the scenario as static text.
//!
//! Timelines `sim_time` (the step's end time, integer nanoseconds) and `step`. Everything temporal is sent in
//! columns (`send_columns`), a batch of steps at a time while the run goes on ([`RunRecorder`]), and the recording
//! id is fixed, so two runs of a scenario carry the same content (the file bytes differ: Rerun's row ids embed the
//! wall clock). Contact forces and ROS are step averages belonging to the step midpoint; they are plotted at the
//! step's `sim_time`.
//!
//! What the recording costs a run is mostly rerun's work per chunk (an entity's columns, encoded as an Arrow IPC
//! stream with its own schema: about 44 µs each in a `helistab run` on the CI machine, whatever its length), so it
//! is kept to few chunks: one per entity per batch (each plot's lines are the instances of one entity, the onset
//! markers one entity, the events one text log), the styles once, with the static scene. The 283-step deck-frame run
//! makes 39: 13 static, 12 per batch, 2 for the events.

use crate::comparison::Comparison;
use crate::environment::has_aero_loads;
use crate::error::HarnessError;
use crate::modes::Mode;
use crate::runner::{Sample, Segment};
use crate::scenario::Scenario;
use helistab_analytic::Fidelity;
use helistab_models::HelicopterModel;
use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};
use re_protos::log_msg::v1alpha1::{self as proto, log_msg::Msg};
use rerun::archetypes::{
    Arrows3D, Boxes3D, Ellipsoids3D, Points3D, Scalars, SeriesLines, TextDocument, TextLog,
    Transform3D,
};
use rerun::components::{FillMode, TextLogLevel};
use rerun::datatypes::Quaternion;
use rerun::external::arrow::ipc::writer::StreamWriter;
use rerun::external::re_log_encoding::{Encoder, EncodingOptions};
use rerun::external::re_log_types::{SetStoreInfo, StoreId, StoreInfo, StoreSource};
use rerun::log::{Chunk, ChunkComponents, ChunkId, LogMsg, RowId};
use rerun::{AsComponents, EntityPath, SerializedComponentColumn, TimeColumn, TimePoint};
use std::path::{Path, PathBuf};

mod steps;
pub use steps::StepBatch;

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

/// The two timelines of a run's temporal rows, from each row's (sim_time ns, step).
fn timelines(rows: impl Iterator<Item = (i64, i64)> + Clone) -> [TimeColumn; 2] {
    [
        TimeColumn::new_duration_nanos("sim_time", rows.clone().map(|r| r.0)),
        TimeColumn::new_sequence("step", rows.map(|r| r.1)),
    ]
}

/// The two timelines of the rows of `steps`: each step's end time and number.
fn step_timelines(steps: &[&Sample]) -> [TimeColumn; 2] {
    timelines(steps.iter().map(|s| (nanos(s.sim.t), s.sim.step as i64)))
}

fn write_error(path: &Path, e: &dyn std::fmt::Display) -> HarnessError {
    HarnessError::Write {
        file: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// What logging into a recording can fail with (serialising a column, building a chunk, encoding it).
pub(crate) type RecError = Box<dyn std::error::Error + Send + Sync>;
pub(crate) type RecResult = Result<(), RecError>;

/// A recording being written: chunks are built and encoded into the file (beside its final name until [`close`]
/// renames it) on the caller's thread, as they are logged.
///
/// Why not rerun's `RecordingStream`: every log call crosses to its batcher and sink threads, and each flush waits
/// for them (1–4 ms per flush, measured: most of a short run's recording cost), and its file sink compresses every
/// chunk with LZ4, which on our f64 columns costs more than it saves (6 % of beam_wind_ramp's CPU time). Here the
/// store is announced (`SetStoreInfo`) as the stream announces it, the chunks are built as its `send_columns` and
/// `log_static` build them, and they are encoded uncompressed (`PROTOBUF_UNCOMPRESSED`, which every 0.36 viewer
/// reads) and without a footer (its chunk manifest only lets a viewer open large files lazily); each chunk's transport
/// message is made here ([`transport`]), as rerun makes it but without parsing the chunk again.
pub(crate) struct Recording {
    store_id: StoreId,
    encoder: Encoder<std::io::BufWriter<std::fs::File>>,
    tmp: PathBuf,
}

impl Recording {
    fn append(&mut self, chunk: Chunk) -> RecResult {
        let msg = Msg::ArrowMsg(transport(&self.store_id, &chunk)?);
        // SAFETY: the message's compression is the encoder's (`transport` and `open` both take it from `ENCODING`,
        // which is uncompressed: `transport` does not compress); the footer it turns off is off already (`open`).
        unsafe { self.encoder.append_transport_without_footer(&msg)? };
        Ok(())
    }

    /// Temporal columns on `entity`, one row per entry of the time columns.
    pub(crate) fn send_columns(
        &mut self,
        entity: impl Into<EntityPath>,
        indexes: impl IntoIterator<Item = TimeColumn>,
        columns: impl IntoIterator<Item = SerializedComponentColumn>,
    ) -> RecResult {
        self.append(temporal_chunk(entity, indexes, columns)?)
    }

    /// Static components on `entity` (on every timeline).
    pub(crate) fn log_static(
        &mut self,
        entity: impl Into<EntityPath>,
        components: &dyn AsComponents,
    ) -> RecResult {
        self.append(static_chunk(entity, components)?)
    }
}

/// A chunk of temporal columns on `entity`, one row per entry of the time columns (as `RecordingStream::send_columns`
/// builds it).
fn temporal_chunk(
    entity: impl Into<EntityPath>,
    indexes: impl IntoIterator<Item = TimeColumn>,
    columns: impl IntoIterator<Item = SerializedComponentColumn>,
) -> Result<Chunk, RecError> {
    let indexes = indexes
        .into_iter()
        .map(|col| (*col.timeline().name(), col))
        .collect();
    let components: ChunkComponents = columns
        .into_iter()
        .map(|column| (column.descriptor, column.list_array))
        .collect();
    Ok(Chunk::from_auto_row_ids(
        ChunkId::new(),
        entity.into(),
        indexes,
        components,
    )?)
}

/// A chunk of static components on `entity` (as `RecordingStream::log_static` builds it).
fn static_chunk(
    entity: impl Into<EntityPath>,
    components: &dyn AsComponents,
) -> Result<Chunk, RecError> {
    Ok(Chunk::builder(entity)
        .with_archetype(RowId::new(), TimePoint::default(), components)
        .build()?)
}

/// How the recording is encoded: protobuf, uncompressed (see [`Recording`]). [`transport`] does not compress, so
/// this must stay uncompressed (checked at compile time).
const ENCODING: EncodingOptions = EncodingOptions::PROTOBUF_UNCOMPRESSED;
const _: () = assert!(matches!(
    ENCODING.compression,
    rerun::external::re_log_encoding::rrd::Compression::Off
));

/// The transport message of `chunk` (uncompressed), as rerun's `Encoder::append` makes it, but for the flag that says
/// whether the chunk is static: rerun learns it by parsing the encoded batch again (`re_sorbet::is_static_chunk`, a
/// sixth of the recording thread's time, measured with perf), the chunk knows it. The test
/// `transport_is_reruns_own` holds the two to each other.
fn transport(store_id: &StoreId, chunk: &Chunk) -> Result<proto::ArrowMsg, RecError> {
    let batch = chunk.to_record_batch()?;
    let mut payload = Vec::new();
    let mut writer = StreamWriter::try_new(&mut payload, batch.schema_ref())?;
    writer.write(&batch)?;
    writer.finish()?;
    drop(writer);
    Ok(proto::ArrowMsg {
        store_id: Some(store_id.clone().into()),
        chunk_id: Some((*chunk.id()).into()),
        compression: re_protos::common::v1alpha1::Compression::from(ENCODING.compression) as i32,
        uncompressed_size: payload.len() as u64,
        encoding: proto::Encoding::ArrowIpc as i32,
        payload: payload.into(),
        is_static: Some(chunk.is_static()),
    })
}

/// Opens a recording for the file `path` (its folder created); `recording_id` is fixed by the caller so two runs on
/// the same input carry the same content.
pub(crate) fn open(path: &Path, recording_id: &str) -> Result<Recording, HarnessError> {
    if let Some(dir) = path.parent() {
        crate::summary::create_folder(dir).map_err(|e| write_error(path, &e))?;
    }
    // The store's identity, announced first as a stream announces it.
    let store_id = StoreId::recording("helistab", recording_id);
    let announce = LogMsg::SetStoreInfo(SetStoreInfo {
        row_id: *RowId::new(),
        info: StoreInfo {
            store_id: store_id.clone(),
            cloned_from: None,
            store_source: StoreSource::RustSdk {
                rustc_version: String::new(),
                llvm_version: String::new(),
            },
            store_version: Some(rerun::build_info().version),
        },
    });
    // A recording left by an earlier run is removed now, while the run goes on, rather than replaced by the rename in
    // `close`: ext4 (auto_da_alloc) writes a file back before a rename that replaces another, and that wait
    // (0.5–1 ms measured) would come after the run.
    match std::fs::remove_file(path) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => return Err(write_error(path, &e)),
        _ => {}
    }
    let tmp = path.with_extension("rrd.tmp");
    let file = std::fs::File::create(&tmp).map_err(|e| write_error(path, &e))?;
    let mut encoder = Encoder::new_eager(
        rerun::build_info().version,
        ENCODING,
        std::io::BufWriter::new(file),
    )
    .map_err(|e| write_error(path, &e))?;
    encoder.do_not_emit_footer();
    encoder
        .append(&announce)
        .map_err(|e| write_error(path, &e))?;
    Ok(Recording {
        store_id,
        encoder,
        tmp,
    })
}

/// Finishes the file `path`, whether or not the logging (`logged`) succeeded: what was logged is kept. The file is
/// renamed into place when complete, so it is complete whenever it exists.
pub(crate) fn close(rec: Recording, path: &Path, logged: RecResult) -> Result<(), HarnessError> {
    let Recording {
        mut encoder, tmp, ..
    } = rec;
    let encoded = (|| -> Result<(), String> {
        encoder.finish().map_err(|e| e.to_string())?;
        let mut w = encoder.into_inner().map_err(|e| e.to_string())?;
        std::io::Write::flush(&mut w).map_err(|e| e.to_string())?;
        drop(w);
        std::fs::rename(&tmp, path).map_err(|e| e.to_string())
    })();
    if encoded.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    logged.map_err(|e| write_error(path, &e))?;
    encoded.map_err(|e| write_error(path, &e))
}

/// Keeps what was logged into `rec` before `error` (writing the file as far as it goes) and returns the error.
fn abandon(rec: Recording, path: &Path, error: HarnessError) -> HarnessError {
    let _ = close(rec, path, Ok(()));
    error
}

/// Named scalar series on `entity`, one line per name: `series[k]` holds line k's value at each time row (NaN: a gap
/// in the line); sent as the instances of one row per time (one chunk, whatever the number of lines).
pub(crate) fn send_lines<const N: usize>(
    rec: &mut Recording,
    entity: &str,
    names: &[&str],
    colors: Option<&[[u8; 3]]>,
    times: [TimeColumn; N],
    series: &[&[f64]],
) -> RecResult {
    style_lines(rec, entity, names, colors)?;
    let rows = series.first().map_or(0, |s| s.len());
    let values = (0..rows)
        .flat_map(|r| series.iter().map(move |s| s[r]))
        .collect();
    send_rows(rec, entity, times, values, series.len())
}

/// The static style (name, colour) of the series on `entity`.
fn style_series(
    rec: &mut Recording,
    entity: &str,
    name: &str,
    color: Option<[u8; 3]>,
) -> RecResult {
    style_lines(
        rec,
        entity,
        &[name],
        color.as_ref().map(std::slice::from_ref),
    )
}

/// The static style of the series on `entity`, one name (and colour) per instance.
fn style_lines(
    rec: &mut Recording,
    entity: &str,
    names: &[&str],
    colors: Option<&[[u8; 3]]>,
) -> RecResult {
    let lines = SeriesLines::new().with_names(names.iter().copied());
    let lines = match colors {
        Some(c) => lines.with_colors(c.iter().copied()),
        None => lines,
    };
    rec.log_static(entity, &lines)
}

/// Values of the series on `entity`, one per time row.
fn send_values<const N: usize>(
    rec: &mut Recording,
    entity: &str,
    times: [TimeColumn; N],
    values: Vec<f64>,
) -> RecResult {
    send_rows(rec, entity, times, values, 1)
}

/// Rows of `per_row` values (the instances of the series on `entity`), row-major, one row per time.
fn send_rows<const N: usize>(
    rec: &mut Recording,
    entity: &str,
    times: [TimeColumn; N],
    values: Vec<f64>,
    per_row: usize,
) -> RecResult {
    let rows = values.len() / per_row;
    rec.send_columns(
        entity,
        times,
        Scalars::new(values).columns(std::iter::repeat_n(per_row, rows))?,
    )
}

/// A run's recording logged while the run goes on: [`RunRecorder::open`] logs the static scene, every
/// [`RunRecorder::log_batch`] the temporal columns of a batch of steps (on whatever thread owns the recorder), and
/// [`RunRecorder::finish`] the events, which it makes from the steps it logged and the [`RunEnd`], before closing
/// the file.
pub struct RunRecorder<'a> {
    rec: Recording,
    path: PathBuf,
    scenario: &'a Scenario,
    /// Whether the steps carry aerodynamic loads (and the air at the helicopter).
    aero: bool,
    /// The steps logged so far (shared with the run), for the events.
    logged: Vec<Segment>,
}

impl<'a> RunRecorder<'a> {
    pub fn open(
        path: &Path,
        scenario: &'a Scenario,
        model: &HelicopterModel,
    ) -> Result<Self, HarnessError> {
        let mut rec = open(path, &format!("helistab-{}", scenario.name))?;
        let aero = has_aero_loads(model, scenario);
        if let Err(e) = log_statics(&mut rec, scenario, model, aero) {
            return Err(abandon(rec, path, write_error(path, &e)));
        }
        Ok(RunRecorder {
            rec,
            path: path.to_path_buf(),
            scenario,
            aero,
            logged: Vec::new(),
        })
    }

    /// Logs the steps `batch` (consecutive, in order, after those logged before).
    /// The batch is encoded into the file before this returns (on the caller's thread).
    pub fn log_batch(&mut self, batch: StepBatch) -> Result<(), HarnessError> {
        log_steps(&mut self.rec, self.scenario, &batch, self.aero)
            .map_err(|e| write_error(&self.path, &e))?;
        self.logged.push(batch.into_samples());
        Ok(())
    }

    /// Logs the events of the run (whose steps have all been logged) and closes the file; what was logged is kept
    /// even when this fails.
    pub fn finish(mut self, end: &RunEnd) -> Result<(), HarnessError> {
        let events = Events::of(self.scenario, &self.logged, end);
        let logged = log_events(&mut self.rec, &events);
        close(self.rec, &self.path, logged)
    }

    /// Closes the file without events (the run's comparison never came): what was logged is kept.
    pub fn close(self) -> Result<(), HarnessError> {
        close(self.rec, &self.path, Ok(()))
    }

    /// Writes what was logged and reports `error` (a batch that failed to log).
    pub fn abandon(self, error: HarnessError) -> HarnessError {
        abandon(self.rec, &self.path, error)
    }
}

/// The scene's static geometry and the plots' styles (a series' name and colour), logged once, before the steps.
fn log_statics(
    rec: &mut Recording,
    scenario: &Scenario,
    model: &HelicopterModel,
    aero: bool,
) -> RecResult {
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
    rec.log_static(
        "world/deck/critical_centre",
        &Points3D::update_fields().with_radii([0.15f32]),
    )?;
    rec.log_static(
        "world/deck/onsets",
        &Points3D::update_fields()
            .with_radii([0.25f32])
            .with_colors([rerun::Color::from_rgb(230, 40, 40)]),
    )?;
    for mode in Mode::ALL {
        style_lines(
            rec,
            &format!("plots/ros_{}", mode.name()),
            &ROS_SERIES.map(|s| s.0),
            Some(&ROS_SERIES.map(|s| s.1)),
        )?;
    }
    style_lines(rec, "plots/wheel_load", &["N", "P", "S"], None)?;
    style_series(rec, "plots/mms", "MMS", None)?;
    if aero {
        rec.log_static(
            "world/aero",
            &TextDocument::new(
                "drag at the centre of pressure, lift at the hub, tail-rotor force, control force",
            ),
        )?;
        for (path, name, _) in AIR_SERIES {
            style_series(rec, path, name, None)?;
        }
    }
    Ok(())
}

/// The three series of each mode's ROS plot (the instances of its rows, in this order): name and colour.
const ROS_SERIES: [(&str, [u8; 3]); 3] = [
    ("analytic_rigid_body", [40, 120, 230]),
    ("analytic_point_mass", [150, 150, 150]),
    ("sim", [230, 60, 40]),
];

/// A plot of the air at the helicopter: entity, series name, value.
type AirSeries = (
    &'static str,
    &'static str,
    fn(&crate::runner::AirSample) -> f64,
);

/// The plots of the air at the helicopter (with aerodynamic loads).
const AIR_SERIES: [AirSeries; 3] = [
    ("plots/wind_speed", "relative wind, m/s", |a| a.speed),
    ("plots/wind_beta", "relative wind from the nose, °", |a| {
        a.beta.to_degrees()
    }),
    ("plots/lift", "main-rotor lift, N", |a| a.lift),
];

fn log_steps(rec: &mut Recording, scenario: &Scenario, batch: &StepBatch, aero: bool) -> RecResult {
    // The plots at ≤ PLOT_HZ: every step of a 240 Hz run, every 4th of a 960 Hz one (timeseries.csv has them all).
    let plotted = batch.plotted();
    if plotted.is_empty() {
        return Ok(());
    }
    let times = || step_timelines(&plotted);
    // The 3D scene at ≤ SCENE_HZ (a viewer shows no more; at 960 Hz every step would make the recording four times
    // larger and its writing a quarter of the run); the plots below keep every plotted step.
    let scene = batch.scene();
    let scene_rows = scene.len();
    let scene_times = || step_timelines(&scene);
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
        pose_columns(scene.iter().map(|s| s.sim.iso_world_deck).collect())?,
    )?;
    rec.send_columns(
        "world/helicopter",
        scene_times(),
        pose_columns(scene.iter().map(|s| s.sim.iso_world_body).collect())?,
    )?;

    // Wheel reactions (normal + friction) as world-frame arrows from the contact points; friction alone (10 × the
    // scale: it is small beside the normal forces).
    let mut origins = Vec::with_capacity(3 * scene_rows);
    let mut reactions = Vec::with_capacity(3 * scene_rows);
    let mut frictions = Vec::with_capacity(3 * scene_rows);
    for s in &scene {
        let q = s.sim.iso_world_deck.rotation;
        for w in &s.sim.wheels {
            let p_world = s.sim.iso_world_deck * Point3::from(w.p_contact_deck);
            let f_deck = Vector3::new(w.friction_deck.x, w.friction_deck.y, w.normal);
            origins.push(f32x3(&p_world.coords));
            reactions.push(f32x3(&(q * f_deck * ARROW_M_PER_N)));
            frictions.push(f32x3(&(q * w.friction_deck * (10.0 * ARROW_M_PER_N))));
        }
    }
    rec.send_columns(
        "world/reactions",
        scene_times(),
        Arrows3D::from_vectors(reactions)
            .with_origins(origins.iter().copied())
            .columns(std::iter::repeat_n(3usize, scene_rows))?,
    )?;
    rec.send_columns(
        "world/friction",
        scene_times(),
        Arrows3D::from_vectors(frictions)
            .with_origins(origins)
            .columns(std::iter::repeat_n(3usize, scene_rows))?,
    )?;
    // The aerodynamic forces at their points (drag, lift, tail rotor, control), world frame.
    if aero {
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
        rec.send_columns(
            "world/aero/forces",
            scene_times(),
            Arrows3D::from_vectors(vectors)
                .with_origins(origins)
                .columns(std::iter::repeat_n(4usize, scene_rows))?,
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
    rec.send_columns(
        "world/deck/critical_centre",
        scene_times(),
        Points3D::new(centres.iter().flatten().copied().collect::<Vec<_>>())
            .columns(centres.iter().map(|c| usize::from(c.is_some())))?,
    )?;

    // Plots. One entity per mode, its three series (ROS_SERIES) as the instances of each row (one chunk, not
    // three); undefined values (sliding after a wheel unloaded) are NaN, a gap in the line.
    for mode in Mode::ALL {
        let values = plotted.iter().flat_map(|s| ros_series(s, mode)).collect();
        send_rows(
            rec,
            &format!("plots/ros_{}", mode.name()),
            times(),
            values,
            3,
        )?;
    }
    let loads = plotted
        .iter()
        .flat_map(|s| s.sim.wheels.map(|w| w.normal))
        .collect();
    send_rows(rec, "plots/wheel_load", times(), loads, 3)?;
    send_values(
        rec,
        "plots/mms",
        times(),
        plotted.iter().map(|s| s.analytic.severity.mms).collect(),
    )?;

    // The air at the helicopter: relative wind speed and direction, main-rotor lift (when there are force models).
    if aero {
        for (path, _, value) in AIR_SERIES {
            send_values(
                rec,
                path,
                times(),
                plotted
                    .iter()
                    .map(|s| s.air.as_ref().map_or(f64::NAN, value))
                    .collect(),
            )?;
        }
    }

    Ok(())
}

/// The three series of `mode`'s ROS plot at one step, in `ROS_SERIES` order (analytic rigid body, analytic point
/// mass, sim); NaN where undefined.
fn ros_series(s: &Sample, mode: Mode) -> [f64; 3] {
    let nan = |v: Option<f64>| v.unwrap_or(f64::NAN);
    [
        nan(s.analytic.ros[Fidelity::RigidBody as usize].get(mode)),
        nan(s.analytic.ros[Fidelity::PointMass as usize].get(mode)),
        nan(s.ros_sim.get(mode)),
    ]
}

/// Rows of one entity: (sim_time ns, step), and what each row holds.
#[derive(Debug)]
struct Rows<T> {
    times: Vec<(i64, i64)>,
    items: Vec<T>,
}

impl<T> Default for Rows<T> {
    fn default() -> Self {
        Rows {
            times: Vec::new(),
            items: Vec::new(),
        }
    }
}

impl<T> Rows<T> {
    fn push(&mut self, t: f64, step: i64, item: T) {
        self.times.push((nanos(t), step));
        self.items.push(item);
    }

    /// The rows in time order (`sim_time`, then `step`); rows at the same time keep their order.
    fn sorted_by_time(self) -> Self {
        let mut rows: Vec<_> = self.times.into_iter().zip(self.items).collect();
        rows.sort_by_key(|row| row.0);
        let (times, items) = rows.into_iter().unzip();
        Rows { times, items }
    }

    fn columns(&self) -> [TimeColumn; 2] {
        timelines(self.times.iter().copied())
    }
}

/// How a run ended, as the recording needs it for its events: the comparison (onsets and zero crossings), and where
/// the run stopped early, if it did. Owned, so that the thread writing the recording makes the events from it (and
/// from the steps it logged) while the caller writes the other outputs.
#[derive(Debug)]
pub struct RunEnd {
    pub comparison: Comparison,
    /// Why the run stopped early.
    pub failure: Option<String>,
}

/// A run's events as the recording shows them: text log entries, and a marker in the 3D view at the wheel of each
/// simulated onset (deck frame).
#[derive(Debug, Default)]
struct Events {
    /// The simulated onsets in step order, each at its step's end time (an unload's own time is interpolated
    /// back into its step, so it could come before an onset of the step before and the rows would be out of
    /// order on `sim_time`): the wheel's position on the deck and a label.
    markers: Rows<([f32; 3], String)>,
    /// One log, in time order, so that a simulated onset and the analytic crossing it is compared with read side by
    /// side: the onsets (warnings), where the run stopped early (an error), the analytic zero crossings (info).
    log: Rows<(String, TextLogLevel)>,
}

impl Events {
    /// The events of the run whose steps are `segments` (all of them, in order).
    fn of(scenario: &Scenario, segments: &[Segment], end: &RunEnd) -> Self {
        let samples = segments.iter().flat_map(|s| s.iter());
        let cmp = &end.comparison;
        let mut events = Events::default();
        let mut onsets: Vec<_> = cmp.onsets.iter().collect();
        onsets.sort_by_key(|o| o.event.step);
        for o in onsets {
            let (kind, wheel) = (o.event.kind.name(), o.event.wheel.name());
            if let Some(s) = samples.clone().find(|s| s.sim.step == o.event.step) {
                let p = s.sim.wheels[o.event.wheel.index()].p_contact_deck;
                events.markers.push(
                    s.sim.t,
                    o.event.step as i64,
                    (f32x3(&p), format!("{kind} {wheel}")),
                );
            }
            events.log.push(
                o.event.t,
                o.event.step as i64,
                (
                    format!(
                        "sim {kind} of wheel {wheel} at t = {:.4} s, roll {:.3}°, pitch {:.3}°",
                        o.event.t,
                        o.attitude.roll.to_degrees(),
                        o.attitude.pitch.to_degrees()
                    ),
                    TextLogLevel::from(TextLogLevel::WARN),
                ),
            );
        }
        let last = segments.last().and_then(|s| s.last());
        if let (Some(f), Some(last)) = (&end.failure, last) {
            events.log.push(
                last.sim.t,
                last.sim.step as i64,
                (f.clone(), TextLogLevel::from(TextLogLevel::ERROR)),
            );
        }
        for z in &cmp.zero_crossings {
            events.log.push(
                z.t,
                (z.t / scenario.solver.dt).ceil() as i64,
                (
                    format!(
                        "analytic ROS {} ({}) crosses 0 at t = {:.4} s, roll {:.3}°, pitch {:.3}°",
                        z.mode.name(),
                        z.fidelity.name(),
                        z.t,
                        z.attitude.roll.to_degrees(),
                        z.attitude.pitch.to_degrees()
                    ),
                    TextLogLevel::from(TextLogLevel::INFO),
                ),
            );
        }
        events.log = events.log.sorted_by_time();
        events
    }
}

/// Sent as columns, like the rest: a row-by-row `log` would wait for rerun's batcher thread when the file is closed.
///
/// The markers are one entity, `world/deck/onsets`, whose row at each onset holds every onset so far (one chunk,
/// and the markers stay on the deck as they accumulate); the text log is one entity, `events`.
fn log_events(rec: &mut Recording, events: &Events) -> RecResult {
    let rows = &events.markers;
    if !rows.items.is_empty() {
        let n = rows.items.len();
        let so_far = || (1..=n).flat_map(|k| rows.items[..k].iter());
        rec.send_columns(
            "world/deck/onsets",
            rows.columns(),
            Points3D::new(so_far().map(|i| i.0))
                .with_labels(so_far().map(|i| i.1.clone()))
                .columns(1..=n)?,
        )?;
    }
    let rows = &events.log;
    if !rows.items.is_empty() {
        rec.send_columns(
            "events",
            rows.columns(),
            TextLog::update_fields()
                .with_many_text(rows.items.iter().map(|i| i.0.clone()))
                .with_many_level(rows.items.iter().map(|i| i.1.clone()))
                .columns_of_unit_batches()?,
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use rerun::external::re_log_encoding::{rrd::Compression, ToTransport};

    /// The transport message of a chunk, static or temporal, is the one rerun's own encoder makes of it: the same
    /// payload bytes and the same static flag.
    #[test]
    fn transport_is_reruns_own() {
        let store_id = StoreId::recording("helistab", "test");
        let chunks = [
            static_chunk("scenario", &TextDocument::new("a scenario")).unwrap(),
            temporal_chunk(
                "plots/mms",
                [
                    TimeColumn::new_duration_nanos("sim_time", [4_166_667, 8_333_333]),
                    TimeColumn::new_sequence("step", [1, 2]),
                ],
                Scalars::new([0.1, 0.2])
                    .columns(std::iter::repeat_n(1, 2))
                    .unwrap(),
            )
            .unwrap(),
        ];
        for (chunk, is_static) in chunks.iter().zip([true, false]) {
            let ours = transport(&store_id, chunk).unwrap();
            let reruns = chunk
                .to_arrow_msg()
                .unwrap()
                .to_transport((store_id.clone(), Compression::Off))
                .unwrap();
            assert_eq!(ours.is_static, Some(is_static));
            assert_eq!(ours, reruns);
        }
    }
}
