//! Reading a recording back: the .rrd holds, for every ROS plot entity, one row per logged step on the `step`
//! timeline — every 8th step of this 1920 Hz scenario (plots at ≤ 240 Hz) — with the same values as
//! timeseries.csv (decoded with rerun's own decoder, so the check is about what a viewer will load, not about what
//! we meant to send).

use rerun::components::Text;
use rerun::external::re_log_encoding::Decoder;
use rerun::log::{Chunk, LogMsg};
use rerun::{Arrows3D, ComponentIdentifier, Points3D, Scalars, TextDocument, TextLog};
use std::collections::BTreeMap;
use std::path::Path;

/// Runs `helistab ARGS --out DIR` from the repository root (it must succeed) and returns DIR.
fn helistab(args: &[&str]) -> tempfile::TempDir {
    let out = tempfile::tempdir().unwrap();
    let dir = out.path().to_str().unwrap();
    let o = crate::util::helistab(&[args, &["--out", dir]].concat());
    assert_eq!(o.code, 0, "helistab {args:?}: {}", o.stderr);
    crate::util::verify_rrd(&out.path().join("recording.rrd"));
    out
}

/// (time → value) of instance `instance` of the scalar entity `entity` (rows of `per_row` scalars) in the
/// recording at `rrd`, on the sequence timeline `timeline`.
fn scalar_series(
    rrd: &Path,
    entity: &str,
    timeline: &'static str,
    (instance, per_row): (usize, usize),
) -> BTreeMap<i64, f64> {
    let file = std::io::BufReader::new(std::fs::File::open(rrd).unwrap());
    let component = Scalars::descriptor_scalars().component;
    let mut out = BTreeMap::new();
    let mut rows = 0usize;
    for msg in Decoder::<LogMsg>::decode_lazy(file) {
        let LogMsg::ArrowMsg(_, arrow) = msg.expect("decodes") else {
            continue;
        };
        let chunk = Chunk::from_arrow_msg(&arrow).expect("a chunk");
        if chunk.entity_path().to_string() != format!("/{entity}") {
            continue;
        }
        let Some(steps) = chunk.timelines().get(&timeline.into()) else {
            continue;
        };
        let values: Vec<&[f64]> = chunk.iter_slices::<f64>(component).collect();
        assert_eq!(values.len(), chunk.num_rows());
        for (step, v) in steps.times_raw().iter().zip(values) {
            assert_eq!(v.len(), per_row, "{per_row} scalars per row");
            out.insert(*step, v[instance]);
            rows += 1;
        }
    }
    assert_eq!(rows, out.len(), "no time logged twice");
    out
}

/// (step, time ns, texts) of every row of the text component `component` on `entity` in the recording at
/// `rrd`, in the order of the file's rows.
fn text_rows(
    rrd: &Path,
    entity: &str,
    component: ComponentIdentifier,
) -> Vec<(i64, i64, Vec<String>)> {
    let file = std::io::BufReader::new(std::fs::File::open(rrd).unwrap());
    let mut out = Vec::new();
    for msg in Decoder::<LogMsg>::decode_lazy(file) {
        let LogMsg::ArrowMsg(_, arrow) = msg.expect("decodes") else {
            continue;
        };
        let chunk = Chunk::from_arrow_msg(&arrow).expect("a chunk");
        if chunk.entity_path().to_string() != format!("/{entity}") || chunk.is_static() {
            continue;
        }
        let steps = chunk.timelines()[&"step".into()].times_raw().to_vec();
        let times = chunk.timelines()[&"time".into()].times_raw().to_vec();
        let texts: Vec<_> = chunk.iter_component::<Text>(component).collect();
        assert_eq!(texts.len(), steps.len());
        for ((step, t), row) in steps.into_iter().zip(times).zip(texts) {
            out.push((step, t, row.iter().map(|t| t.as_str().to_owned()).collect()));
        }
    }
    out
}

/// The chunks of `entity` in the recording at `rrd`, in the order of the file.
fn chunks_of(rrd: &Path, entity: &str) -> Vec<Chunk> {
    let file = std::io::BufReader::new(std::fs::File::open(rrd).unwrap());
    Decoder::<LogMsg>::decode_lazy(file)
        .filter_map(|msg| match msg.expect("decodes") {
            LogMsg::ArrowMsg(_, arrow) => Some(Chunk::from_arrow_msg(&arrow).expect("a chunk")),
            _ => None,
        })
        .filter(|chunk| chunk.entity_path().to_string() == format!("/{entity}"))
        .collect()
}

/// (step, 3-vectors) of every temporal row of the component `component` on `entity`, in the order of the file's
/// rows.
fn vec3_rows(
    rrd: &Path,
    entity: &str,
    component: ComponentIdentifier,
) -> Vec<(i64, Vec<[f32; 3]>)> {
    let mut out = Vec::new();
    for chunk in chunks_of(rrd, entity) {
        if chunk.is_static() {
            continue;
        }
        let steps = chunk.timelines()[&"step".into()].times_raw().to_vec();
        let rows: Vec<&[[f32; 3]]> = chunk.iter_slices::<[f32; 3]>(component).collect();
        assert_eq!(rows.len(), steps.len(), "{entity}");
        out.extend(steps.into_iter().zip(rows.into_iter().map(<[_]>::to_vec)));
    }
    out
}

#[test]
fn ros_plots_hold_one_row_per_step_with_the_csv_values() {
    let out = helistab(&["run", "scenarios/reference/dynamic_roll.toml"]);
    let csv = std::fs::read_to_string(out.path().join("timeseries.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    // Each mode's entity holds its three series as the instances of a row: analytic rigid body, analytic point
    // mass, sim; the wheel loads N, P, S.
    for (entity, instance, column) in [
        ("plots/ros_tip_NS", 2, "ros_tip_NS_sim"),
        ("plots/ros_tip_NS", 0, "ros_tip_NS_rigid_body"),
        ("plots/ros_slide_exact", 1, "ros_slide_exact_point_mass"),
        ("plots/wheel_load", 1, "normal_P_n"),
    ] {
        let series = scalar_series(
            &out.path().join("recording.rrd"),
            entity,
            "step",
            (instance, 3),
        );
        let (i_step, i_val) = (col("step"), col(column));
        // Steps 1, 9, 17, …: every 8th (1920 Hz plotted at 240 Hz).
        let expected: Vec<i64> = rows
            .iter()
            .map(|r| r[i_step].parse::<i64>().unwrap())
            .filter(|k| (k - 1) % 8 == 0)
            .collect();
        assert_eq!(
            series.keys().copied().collect::<Vec<_>>(),
            expected,
            "{entity}: one row per logged step"
        );
        for r in &rows {
            let step: i64 = r[i_step].parse().unwrap();
            let Some(&logged) = series.get(&step) else {
                continue;
            };
            match r[i_val] {
                // An undefined ROS is an empty CSV cell and a NaN (a gap) in the plot.
                "" => assert!(logged.is_nan(), "{entity} step {step}: {logged}"),
                v => assert_eq!(logged, v.parse::<f64>().unwrap(), "{entity} step {step}"),
            }
        }
    }
}

/// The trial's recording holds every sample of the analysed series, with the values of trial.csv; its SVG plots
/// are complete documents with the series' legends.
#[test]
fn the_trial_recording_holds_every_sample_with_the_csv_values() {
    let out = helistab(&["trial", "scenarios/trials/s76_synthetic/trial.toml"]);
    let csv = std::fs::read_to_string(out.path().join("trial.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    // (entity, instance, instances per row, column): each plot's lines are the instances of one entity.
    for (entity, instance, per_row, column) in [
        ("plots/ros_NS", 0, 2, "ros_exp_NS"),
        ("plots/ros_PS", 1, 2, "ros_mod_PS"),
        ("plots/lateral", 0, 2, "flat_exp_n"),
        ("plots/vertical", 1, 2, "fgz_mod_n"),
        ("plots/lift", 0, 1, "lift_exp_n"),
    ] {
        let i = header.iter().position(|h| *h == column).unwrap();
        let series = scalar_series(
            &out.path().join("recording.rrd"),
            entity,
            "sample",
            (instance, per_row),
        );
        assert_eq!(series.len(), rows.len(), "{entity}: one row per sample");
        for (k, r) in rows.iter().enumerate() {
            let logged = series[&(k as i64)];
            match r[i] {
                "" => assert!(logged.is_nan(), "{entity} sample {k}: {logged}"),
                v => assert_eq!(logged, v.parse::<f64>().unwrap(), "{entity} sample {k}"),
            }
        }
    }
    for (file, legends) in [
        ("ros.svg", &["ROS_exp", "ROS_mod", "NS axis", "PS axis"][..]),
        ("vertical.svg", &["FZT_exp", "FGZ_mod", "LIFT_exp"]),
        ("lateral.svg", &["FLAT_exp", "FLAT_mod", "residual"]),
    ] {
        let svg = std::fs::read_to_string(out.path().join("plots").join(file)).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
            "{file}"
        );
        for l in legends {
            assert!(svg.contains(l), "{file} lacks {l}");
        }
    }
}

/// The events of a run in its recording: a marker per simulated onset on `world/deck/onsets`, whose row at each onset
/// holds every onset so far with its label, and one text log (`events`), in time order, with an entry per onset, the
/// outcome, the airframe's touch and per analytic zero crossing, at the steps summary.json gives.
#[test]
fn the_events_are_the_summarys_onsets_and_crossings() {
    let out = helistab(&["run", "scenarios/reference/dynamic_roll.toml"]);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.path().join("summary.json")).unwrap())
            .unwrap();
    let onsets = summary["sim"]["onsets"].as_array().unwrap();
    let crossings = summary["analytic"]["zero_crossings"].as_array().unwrap();
    assert!(
        onsets.len() >= 3 && !crossings.is_empty(),
        "a run with events"
    );
    let rrd = out.path().join("recording.rrd");
    let labels: Vec<String> = onsets
        .iter()
        .map(|o| {
            format!(
                "{} {}",
                o["kind"].as_str().unwrap(),
                o["wheel"].as_str().unwrap()
            )
        })
        .collect();
    let markers = text_rows(
        &rrd,
        "world/deck/onsets",
        Points3D::descriptor_labels().component,
    );
    assert_eq!(markers.len(), onsets.len(), "one marker row per onset");
    for (k, (step, _, row)) in markers.iter().enumerate() {
        assert_eq!(*step, onsets[k]["step"].as_i64().unwrap());
        assert_eq!(row, &labels[..=k], "row {k}: the onsets so far");
    }
    // In order on time too (a viewer shows the latest row at a time: a later row stamped earlier would hide
    // the markers of the rows between).
    assert!(markers.windows(2).all(|w| w[0].1 <= w[1].1), "{markers:?}");
    let text = TextLog::descriptor_text().component;
    let log = text_rows(&rrd, "events", text);
    assert!(
        log.windows(2).all(|w| w[0].1 <= w[1].1),
        "in time order: {log:?}"
    );
    let (sim, rest): (Vec<_>, Vec<_>) = log
        .into_iter()
        .partition(|(_, _, row)| row[0].starts_with("sim "));
    // The outcome (this run tips over) and the airframe's first touch, each once, as summary.json says.
    let (outcome, analytic): (Vec<_>, Vec<_>) = rest
        .into_iter()
        .partition(|(_, _, row)| !row[0].starts_with("analytic "));
    let o = &summary["outcome"];
    let said = |prefix: String| {
        outcome
            .iter()
            .filter(|(_, _, r)| r[0].starts_with(&prefix))
            .count()
    };
    assert_eq!(
        said(format!("outcome: {} ", o["kind"].as_str().unwrap())),
        1,
        "{outcome:?} vs {o}"
    );
    let touched = o["body_contact_t_s"].as_f64().map_or(0, |_| 1);
    assert_eq!(
        said("the airframe touches the deck".into()),
        touched,
        "{outcome:?}"
    );
    assert_eq!(outcome.len(), 1 + touched, "{outcome:?}");
    // Each onset once, at its step (the log is in time order, and an unload's interpolated time can put it before
    // an onset of the step before: matched by step and text, not by position).
    assert_eq!(sim.len(), onsets.len());
    assert!(sim.iter().all(|(_, _, row)| row.len() == 1), "{sim:?}");
    for o in onsets {
        let wheel = o["wheel"].as_str().unwrap();
        let expected = format!("sim {} of wheel {wheel}", o["kind"].as_str().unwrap());
        let step = o["step"].as_i64().unwrap();
        let matching = sim
            .iter()
            .filter(|(s, _, row)| *s == step && row[0].starts_with(&expected))
            .count();
        assert_eq!(matching, 1, "{expected} at step {step}: {sim:?}");
    }
    assert_eq!(analytic.len(), crossings.len());
    for (_, _, row) in &analytic {
        assert!(
            crossings.iter().any(|z| row[0].starts_with(&format!(
                "analytic ROS {} ({})",
                z["mode"].as_str().unwrap(),
                z["model"].as_str().unwrap()
            ))),
            "{row:?}"
        );
    }
}

/// Beyond the ROS plots: the static `scenario` document holds the scenario file's text; `plots/mms` one row per
/// logged step with timeseries.csv's MMS, `plots/hms` with its `hms_msi`; the wheel-reaction arrows (`world/reactions`) one row per 3D-scene step
/// (every 32nd step of this 1920 Hz run: the scene is at 60 Hz), N, P and S, of lengths in proportion to the
/// reactions of the CSV; the critical instantaneous centre (`world/deck/critical_centre`) one row per scene step
/// with at most one point.
#[test]
fn the_recording_holds_the_scenario_text_the_mms_and_the_3d_scene() {
    let scenario = "scenarios/reference/dynamic_roll.toml";
    let out = helistab(&["run", scenario]);
    let rrd = out.path().join("recording.rrd");
    let file_text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(scenario)).unwrap();

    // The scenario's text, once, static.
    let text = TextDocument::descriptor_text().component;
    let docs: Vec<String> = chunks_of(&rrd, "scenario")
        .iter()
        .inspect(|c| assert!(c.is_static(), "the scenario document is static"))
        .flat_map(|c| {
            c.iter_component::<Text>(text)
                .flat_map(|row| {
                    row.iter()
                        .map(|t| t.as_str().to_owned())
                        .collect::<Vec<_>>()
                })
                .collect::<Vec<_>>()
        })
        .collect();
    assert_eq!(docs.len(), 1, "{docs:?}");
    assert!(docs[0].starts_with("# dynamic_roll\n"), "{}", docs[0]);
    assert!(
        docs[0].contains(&format!("```toml\n{file_text}\n```")),
        "the document holds the file's text: {}",
        docs[0]
    );

    let csv = std::fs::read_to_string(out.path().join("timeseries.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let num = |r: &[&str], name: &str| r[col(name)].parse::<f64>().unwrap();
    let step_of = |r: &[&str]| r[col("step")].parse::<i64>().unwrap();

    // MMS: every 8th step (1920 Hz plotted at 240 Hz), the CSV's values.
    let mms = scalar_series(&rrd, "plots/mms", "step", (0, 1));
    let plotted: Vec<&Vec<&str>> = rows.iter().filter(|r| (step_of(r) - 1) % 8 == 0).collect();
    assert_eq!(
        mms.keys().copied().collect::<Vec<_>>(),
        plotted.iter().map(|r| step_of(r)).collect::<Vec<_>>(),
        "plots/mms: one row per logged step"
    );
    for r in &plotted {
        assert_eq!(
            mms[&step_of(r)],
            num(r, "mms"),
            "mms at step {}",
            step_of(r)
        );
    }

    // The HMS display (MSI, then WSI, each row): the CSV's `hms_msi` where it is valid, a gap (NaN) where not.
    let msi = scalar_series(&rrd, "plots/hms", "step", (0, 2));
    assert_eq!(
        msi.len(),
        plotted.len(),
        "plots/hms: one row per logged step"
    );
    for r in &plotted {
        let cell = r[col("hms_msi")];
        let logged = msi[&step_of(r)];
        match cell.parse::<f64>() {
            Ok(v) => assert_eq!(logged, v, "hms_msi at step {}", step_of(r)),
            Err(_) => assert!(
                logged.is_nan(),
                "step {}: {logged} for an empty cell",
                step_of(r)
            ),
        }
    }

    // The 3D scene: steps 1, 33, 65, … (1920 Hz / 60 Hz).
    let every = (1920.0 / helistab::SCENE_HZ).round() as i64;
    assert_eq!(every, 32);
    let scene: Vec<&Vec<&str>> = rows
        .iter()
        .filter(|r| (step_of(r) - 1) % every == 0)
        .collect();
    let scene_steps: Vec<i64> = scene.iter().map(|r| step_of(r)).collect();
    let arrows = vec3_rows(
        &rrd,
        "world/reactions",
        Arrows3D::descriptor_vectors().component,
    );
    let origins = vec3_rows(
        &rrd,
        "world/reactions",
        Arrows3D::descriptor_origins().component,
    );
    assert_eq!(
        arrows.iter().map(|a| a.0).collect::<Vec<_>>(),
        scene_steps,
        "world/reactions: one row per scene step"
    );
    assert_eq!(origins.len(), arrows.len());
    assert!(origins.iter().all(|(_, o)| o.len() == 3));
    // Each arrow is the wheel's reaction (normal and friction) at a common scale: the largest fixes it.
    let reaction = |r: &[&str], w: &str| {
        let (n, fx, fy) = (
            num(r, &format!("normal_{w}_n")),
            num(r, &format!("friction_x_{w}_n")),
            num(r, &format!("friction_y_{w}_n")),
        );
        (n * n + fx * fx + fy * fy).sqrt()
    };
    let pairs: Vec<(f64, f64)> = arrows
        .iter()
        .zip(&scene)
        .flat_map(|((step, row), r)| {
            assert_eq!(row.len(), 3, "N, P, S at step {step}");
            row.iter()
                .zip(["N", "P", "S"])
                .map(|(a, w)| {
                    let a = a.map(f64::from);
                    (
                        (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt(),
                        reaction(r, w),
                    )
                })
                .collect::<Vec<_>>()
        })
        .collect();
    let &(a_max, f_max) = pairs.iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
    assert!(f_max > 0.0 && a_max > 0.0);
    let scale = a_max / f_max;
    // f32 components: 1e-6 of the largest arrow.
    for (a, f) in &pairs {
        assert!((a - scale * f).abs() <= 1e-6 * a_max, "{a} vs {} N", f);
    }
    // Some wheel unloads in this run: the arrows follow the reactions down, not a constant.
    assert!(pairs.iter().any(|(_, f)| *f < 0.1 * f_max));

    // This slide is a translation or a pivot about a wheel (its exact ROS is the paper's pivot/translation
    // ROS at every step); undefined after a wheel unloads.
    let centres = check_centres(&rrd, &header, &rows, every);
    assert!(centres.iter().any(|(_, p)| p.is_empty()));
    // yaw_moment slides by rotating about a point that is not a wheel: its centre is in the scene.
    let out = helistab(&["run", "scenarios/reference/yaw_moment.toml"]);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.path().join("summary.json")).unwrap())
            .unwrap();
    let every = (1.0 / summary["dt_s"].as_f64().unwrap() / helistab::SCENE_HZ).round() as i64;
    let csv = std::fs::read_to_string(out.path().join("timeseries.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let centres = check_centres(&out.path().join("recording.rrd"), &header, &rows, every);
    assert!(
        centres.iter().filter(|(_, p)| p.len() == 1).count() > centres.len() / 4,
        "a centre for much of the run"
    );
}

/// `world/deck/critical_centre` has one row per scene step (every `every`-th step, from step 1), each with at most
/// one point: none where the exact sliding ROS is undefined (timeseries.csv's empty cell), one where the exact ROS is
/// below the paper's pivot/translation ROS (the critical motion is then a rotation about a point that is not a
/// wheel: a centre, not a translation). Returns the rows.
fn check_centres(
    rrd: &Path,
    header: &[&str],
    rows: &[Vec<&str>],
    every: i64,
) -> Vec<(i64, Vec<[f32; 3]>)> {
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (i_step, i_exact, i_pivot) = (
        col("step"),
        col("ros_slide_exact_rigid_body"),
        col("ros_slide_pivot_rigid_body"),
    );
    let scene: Vec<&Vec<&str>> = rows
        .iter()
        .filter(|r| (r[i_step].parse::<i64>().unwrap() - 1) % every == 0)
        .collect();
    let centres = vec3_rows(
        rrd,
        "world/deck/critical_centre",
        Points3D::descriptor_positions().component,
    );
    assert_eq!(
        centres.iter().map(|c| c.0).collect::<Vec<_>>(),
        scene
            .iter()
            .map(|r| r[i_step].parse::<i64>().unwrap())
            .collect::<Vec<_>>(),
        "world/deck/critical_centre: one row per scene step"
    );
    let mut interior = 0;
    for ((step, points), r) in centres.iter().zip(&scene) {
        assert!(points.len() <= 1, "step {step}: {points:?}");
        match (r[i_exact], r[i_pivot]) {
            ("", _) => assert!(points.is_empty(), "step {step}: no exact slide, {points:?}"),
            (exact, pivot) => {
                let (exact, pivot) = (exact.parse::<f64>().unwrap(), pivot.parse::<f64>().unwrap());
                assert!(exact <= pivot + 1e-12, "step {step}: {exact} > {pivot}");
                if exact < pivot - 1e-9 {
                    interior += 1;
                    assert_eq!(points.len(), 1, "step {step}: a centre");
                }
            }
        }
    }
    eprintln!(
        "{interior} of {} scene steps slide about an interior centre",
        centres.len()
    );
    centres
}

/// The recording id of every message of the recording (not of its layout, whose store, container and view ids are
/// random), and every chunk's entity and columns with its row ids zeroed (row and chunk ids embed the wall clock),
/// in the order of the file.
fn content(
    rrd: &Path,
) -> (
    Vec<String>,
    Vec<(String, Vec<rerun::external::arrow::array::ArrayRef>)>,
) {
    let file = std::io::BufReader::new(std::fs::File::open(rrd).unwrap());
    let (mut ids, mut chunks) = (Vec::new(), Vec::new());
    for msg in Decoder::<LogMsg>::decode_lazy(file) {
        let msg = msg.expect("decodes");
        if msg.store_id().is_blueprint() {
            continue;
        }
        ids.push(msg.store_id().recording_id().to_string());
        if let LogMsg::ArrowMsg(_, arrow) = msg {
            let chunk = Chunk::from_arrow_msg(&arrow).expect("a chunk").zeroed();
            let batch = chunk.to_record_batch().expect("a record batch");
            chunks.push((chunk.entity_path().to_string(), batch.columns().to_vec()));
        }
    }
    (ids, chunks)
}

/// Two runs of a scenario write the same recording: the id is the scenario's, and the content repeats chunk by
/// chunk.
#[test]
fn the_recording_id_is_pinned_and_two_runs_record_the_same() {
    let scenario = "scenarios/reference/dynamic_roll_deck_frame.toml";
    let (a, b) = (helistab(&["run", scenario]), helistab(&["run", scenario]));
    let (ids_a, chunks_a) = content(&a.path().join("recording.rrd"));
    let (ids_b, chunks_b) = content(&b.path().join("recording.rrd"));
    assert!(!ids_a.is_empty());
    assert!(
        ids_a
            .iter()
            .all(|id| id == "helistab-dynamic_roll_deck_frame"),
        "{ids_a:?}"
    );
    assert_eq!(ids_a, ids_b);
    assert!(chunks_a.len() > 10, "{} chunks", chunks_a.len());
    assert_eq!(chunks_a.len(), chunks_b.len());
    for (x, y) in chunks_a.iter().zip(&chunks_b) {
        assert_eq!(x.0, y.0);
        assert!(x.1 == y.1, "{} differs between the runs", x.0);
    }
}

/// What a recording's layout and identity hold: the blueprint store's views (class and name), its time panel's
/// timeline, whether it was sent as the default blueprint; the recording's name and properties (entity path →
/// the texts logged there under `__properties`); and the timelines of its data.
struct Identity {
    views: Vec<(String, String)>,
    time_panel_timeline: Option<String>,
    made_default: bool,
    properties: BTreeMap<String, Vec<String>>,
    timelines: std::collections::BTreeSet<String>,
}

/// Every string a chunk holds, whatever its components.
fn texts(chunk: &Chunk) -> Vec<String> {
    chunk
        .components()
        .values()
        .flat_map(|column| {
            column
                .list_array
                .values()
                .as_any()
                .downcast_ref::<rerun::external::arrow::array::StringArray>()
                .map(|a| a.iter().flatten().map(String::from).collect::<Vec<_>>())
                .unwrap_or_default()
        })
        .collect()
}

fn identity(rrd: &Path) -> Identity {
    let file = std::io::BufReader::new(std::fs::File::open(rrd).unwrap());
    let mut id = Identity {
        views: Vec::new(),
        time_panel_timeline: None,
        made_default: false,
        properties: BTreeMap::new(),
        timelines: Default::default(),
    };
    for msg in Decoder::<LogMsg>::decode_lazy(file) {
        match msg.expect("decodes") {
            LogMsg::BlueprintActivationCommand(c) => id.made_default |= c.make_default,
            LogMsg::ArrowMsg(store, arrow) => {
                let chunk = Chunk::from_arrow_msg(&arrow).expect("a chunk");
                let path = chunk.entity_path().to_string();
                if store.is_blueprint() {
                    let text_of = |component: &'static str| {
                        chunk
                            .iter_component::<Text>(ComponentIdentifier::from(component))
                            .flat_map(|row| {
                                row.iter()
                                    .map(|t| t.as_str().to_owned())
                                    .collect::<Vec<_>>()
                            })
                            .next()
                    };
                    if let (Some(class), Some(name)) = (
                        text_of("ViewBlueprint:class_identifier"),
                        text_of("ViewBlueprint:display_name"),
                    ) {
                        id.views.push((class, name));
                    } else if path == "/time_panel" {
                        id.time_panel_timeline = text_of("TimePanelBlueprint:timeline");
                    }
                } else if path.starts_with("/__properties") {
                    id.properties.entry(path).or_default().extend(texts(&chunk));
                } else {
                    id.timelines
                        .extend(chunk.timelines().keys().map(|t| t.to_string()));
                }
            }
            LogMsg::SetStoreInfo(_) => {}
        }
    }
    id
}

/// A run's recording opens in its own layout (a 3D scene, the event log, the ROS plots), on the `time` timeline in
/// seconds, under the scenario's name with its properties and verdict; and the run writes plots/ros.svg.
#[test]
fn a_run_recording_carries_its_layout_name_and_properties() {
    let out = helistab(&["run", "scenarios/reference/dynamic_roll.toml"]);
    let id = identity(&out.path().join("recording.rrd"));
    assert!(
        id.made_default,
        "the layout is sent as the default blueprint"
    );
    assert_eq!(id.time_panel_timeline.as_deref(), Some("time"));
    for (class, name) in [
        ("3D", "scene"),
        ("TextLog", "events"),
        ("TimeSeries", "ROS tip N–S"),
        ("TimeSeries", "ROS sliding"),
        ("TimeSeries", "wheel loads, N"),
    ] {
        assert!(
            id.views.iter().any(|v| v.0 == class && v.1 == name),
            "no {class} view {name:?} in {:?}",
            id.views
        );
    }
    assert!(
        id.timelines.contains("time") && id.timelines.contains("step"),
        "{:?}",
        id.timelines
    );
    let all: Vec<&String> = id.properties.values().flatten().collect();
    for expected in [
        "dynamic_roll",
        "reference",
        "0.65",
        "true",
        "tip_NS at 0.977 s",
    ] {
        assert!(
            all.iter().any(|t| t.contains(expected)),
            "no {expected:?} in {:?}",
            id.properties
        );
    }
    // The onsets on the plot: the ROS = 0 line over the run, and a marker at 0 at the simulated crossing.
    let rrd = out.path().join("recording.rrd");
    let zero = scalar_series(&rrd, "plots/ros_tip_NS/zero", "step", (0, 1));
    assert_eq!(zero.values().copied().collect::<Vec<_>>(), vec![0.0, 0.0]);
    let onset = scalar_series(&rrd, "plots/ros_tip_NS/onset_sim", "step", (0, 1));
    let summary = crate::util::read_json(&out.path().join("summary.json"));
    let t_sim = summary["sim"]["zero_crossings"]
        .as_array()
        .unwrap()
        .iter()
        .find(|z| z["mode"] == "tip_NS")
        .unwrap()["t"]
        .as_f64()
        .unwrap();
    let dt = summary["dt_s"].as_f64().unwrap();
    assert_eq!(onset.len(), 1);
    assert_eq!(*onset.keys().next().unwrap(), (t_sim / dt).round() as i64);
    let svg = std::fs::read_to_string(out.path().join("plots").join("ros.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("tip_NS") && svg.contains("slide_exact"));
}

#[test]
fn a_trial_recording_carries_its_layout() {
    let out = helistab(&["trial", "scenarios/trials/s76_synthetic/trial.toml"]);
    let id = identity(&out.path().join("recording.rrd"));
    assert!(id.made_default);
    assert_eq!(id.time_panel_timeline.as_deref(), Some("time"));
    for name in ["ROS_exp and ROS_mod, NS", "lift, N", "lateral force, N"] {
        assert!(
            id.views.iter().any(|v| v.1 == name),
            "no view {name:?} in {:?}",
            id.views
        );
    }
    assert!(id.timelines.contains("time"), "{:?}", id.timelines);
}
