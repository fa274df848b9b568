//! The shipped studies' findings (docs/studies.md), asserted on their reduced versions (`scenarios/sweeps/ci/`).

use crate::util::{helistab, repo};

/// Runs the reduced study `file` (it must succeed) into a temporary folder; returns the folder and the output.
fn study(file: &str) -> (tempfile::TempDir, std::path::PathBuf) {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let o = helistab(&[
        "sweep",
        repo(file).to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    (tmp, out)
}

/// The points of a finished sweep, by index (points.jsonl holds them in the order they finished).
fn records(dir: &std::path::Path) -> Vec<serde_json::Value> {
    let mut points: Vec<serde_json::Value> = std::fs::read_to_string(dir.join("points.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    points.sort_by_key(|p| p["index"].as_u64());
    points
}

/// Quasi-static validity: the paper's point-mass model dates every compared onset late, by more than the study's
/// 10 ms or 0.05° (it lacks the rotational-inertia moment −I·α); the rigid-body model is within 2 ms and 0.05°
/// wherever the onset comes after the first half second (earlier ones are the start-up of a deck already swinging
/// at full rate, where the simulation is not converged).
#[test]
fn quasi_static_validity_point_mass_late_everywhere_rigid_body_within_its_tolerances() {
    let (_tmp, out) = study("scenarios/sweeps/ci/quasi_static_validity.toml");
    let points = records(&out);
    assert_eq!(points.len(), 8);
    let (mut point_mass, mut rigid) = (0, 0);
    for p in &points {
        assert_eq!(p["completed"], true, "{p}");
        for (mode, a) in p["agreement"]["point_mass"].as_object().unwrap() {
            let (Some(dt), Some(da)) = (a["onset_dt_s"].as_f64(), a["onset_dangle_deg"].as_f64())
            else {
                continue;
            };
            point_mass += 1;
            assert!(
                dt < 0.0,
                "point {} {mode}: the point-mass model is not late ({dt} s)",
                p["index"]
            );
            assert!(
                dt.abs() > 0.010 || da.abs() > 0.05,
                "point {} {mode}: {dt} s, {da}°",
                p["index"]
            );
        }
        for (mode, a) in p["agreement"]["rigid_body"].as_object().unwrap() {
            let (Some(dt), Some(da), Some(ts)) = (
                a["onset_dt_s"].as_f64(),
                a["onset_dangle_deg"].as_f64(),
                a["sim_onset_t"].as_f64(),
            ) else {
                continue;
            };
            if ts < 0.5 {
                continue;
            }
            rigid += 1;
            assert!(
                dt.abs() <= 0.002 && da.abs() <= 0.05,
                "point {} {mode}: {dt} s, {da}°",
                p["index"]
            );
        }
    }
    assert!(
        point_mass >= 4 && rigid >= 5,
        "{point_mass} point-mass and {rigid} rigid-body onsets compared"
    );
}

/// Sea-state Monte Carlo: with the simulation converged (the deck frame at 120 Hz), the quasi-static rigid-body
/// verdict and the simulation's agree in every realisation, and where both reach an onset the simulation's is never
/// earlier by more than a step (its sliding onsets are 1 mm slip events, which lag).
#[test]
fn sea_state_monte_carlo_verdicts_agree_and_the_simulated_onset_never_leads() {
    let (_tmp, out) = study("scenarios/sweeps/ci/sea_state_monte_carlo.toml");
    let first = |list: &serde_json::Value, model: &str| {
        list.as_array()
            .unwrap()
            .iter()
            .filter(|z| z["model"] == model)
            .filter_map(|z| z["t"].as_f64())
            .reduce(f64::min)
    };
    let mut both = 0;
    for p in records(&out) {
        let sim = first(&p["sim"]["zero_crossings"], "sim");
        let rigid = first(&p["analytic"], "rigid_body");
        assert_eq!(
            sim.is_some(),
            rigid.is_some(),
            "point {}: sim {sim:?}, rigid body {rigid:?}",
            p["index"]
        );
        if let (Some(s), Some(r)) = (sim, rigid) {
            both += 1;
            assert!(
                s - r > -1.0 / 120.0,
                "point {}: the simulated onset leads by {} s",
                p["index"],
                r - s
            );
        }
    }
    let report = crate::util::read_json(&out.join("sweep.json"));
    assert!(
        report["onset_probability"]["sim"]["n"] == 6 && both > 0,
        "{report}"
    );
}

/// The envelope check: on a deck tilting at 0.5°/s the simulated onset must not come earlier than the `limits`
/// envelope's critical tilt by more than the simulation's resolution on the ramp, 0.02° (measured: still air
/// −0.011°, a 20 m/s head wind −0.014°; the rigid-body model and the simulation agree to 0.02° on a tipping
/// onset). The envelope takes the deck at the effective inclination and the loads at that attitude; the paper's
/// form (a_z held at 1 g, level-deck loads) over-states the tilt: by 0.12° in still air, 3.3° in the head wind.
#[test]
fn envelope_check_the_simulated_onset_is_not_below_the_envelope() {
    let (_tmp, out) = study("scenarios/sweeps/ci/envelope_check.toml");
    let points = records(&out);
    let tilt = |p: &serde_json::Value, k: &str| p["envelope"][k].as_f64().unwrap();
    for p in &points {
        let (envelope, sim) = (tilt(p, "critical_tilt_deg"), tilt(p, "sim_onset_tilt_deg"));
        assert!(
            sim >= envelope - 0.02,
            "point {}: the simulation tips at {sim}°, the envelope says {envelope}°",
            p["index"]
        );
        assert!(
            (sim - envelope).abs() <= 0.02,
            "point {}: {sim}° against {envelope}°",
            p["index"]
        );
        let a = &p["agreement"]["rigid_body"]["tip_PS"];
        assert!(a["onset_dangle_deg"].as_f64().unwrap().abs() <= 0.02, "{a}");
    }
    let still = &points[0];
    assert_eq!(still["parameters"]["wind.speed_m_s"], 0.0);
    let over = tilt(still, "paper_tilt_deg") - tilt(still, "critical_tilt_deg");
    assert!(
        over > 0.1,
        "still air: the paper's form over-states by {over}°"
    );
    let head = &points[1];
    let over = tilt(head, "paper_tilt_deg") - tilt(head, "critical_tilt_deg");
    assert!(
        over > 3.0,
        "20 m/s head wind: the paper's form over-states by {over}°"
    );
}

/// The static tip-over angle about its N–P axis of the type of a point (`helicopter` as the sweep wrote it, relative
/// to `scenarios/sweeps/bases/`), degrees.
fn tip_over_deg(urdf: &str) -> f64 {
    let path = repo("scenarios/sweeps/bases").join(urdf);
    let model = helistab_models::HelicopterModel::load(&path, None).unwrap();
    let body = helistab_analytic::references::RockingBody::about(
        model.geometry(),
        &model.inertia_cog_body,
        model.mass,
        helistab_analytic::TipAxis::NP,
        model.wheels[1].radius,
    );
    body.tip_over_angle().to_degrees()
}

/// Onset to outcome: every point with an onset goes on to an outcome; no helicopter tips over or slides without its
/// quasi-static ROS having gone below zero; every one that tipped over turned past its type's tip-over angle; the
/// sweep's `onset_to_outcome` counts are those of the points; on the harmonic decks some onsets tip a helicopter
/// over and some points have none.
#[test]
fn onset_to_outcome_every_onset_has_an_outcome_and_no_failure_without_negative_ros() {
    let mut kinds = std::collections::BTreeMap::new();
    for file in [
        "scenarios/sweeps/ci/onset_vs_outcome.toml",
        "scenarios/sweeps/ci/onset_vs_outcome_sea.toml",
    ] {
        let (_tmp, out) = study(file);
        let points = records(&out);
        let report: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("sweep.json")).unwrap())
                .unwrap();
        let mut onsets = 0;
        for p in &points {
            let o = &p["outcome"];
            let kind = o["kind"].as_str();
            assert_eq!(
                o["onset_t_s"].is_null(),
                kind.is_none(),
                "{file} {}: {o}",
                p["index"]
            );
            let Some(kind) = kind else { continue };
            onsets += 1;
            *kinds.entry((file, kind.to_string())).or_insert(0) += 1;
            let below_zero = o["negative_ros_s"]
                .as_object()
                .unwrap()
                .values()
                .any(|v| v.as_f64().unwrap() > 0.0);
            if kind == "tipped_over" || kind == "slid" {
                assert!(
                    below_zero,
                    "{file} {}: {kind} without ROS < 0: {o}",
                    p["index"]
                );
            }
            if kind == "tipped_over" {
                let urdf = p["parameters"]["helicopter"]
                    .as_str()
                    .unwrap_or("../../helicopters/reference.urdf");
                let limit = tip_over_deg(urdf);
                let tilt = o["max_tilt_rel_deg"].as_f64().unwrap();
                assert!(
                    tilt > limit,
                    "{file} {}: tipped over at {tilt}° < {limit}°",
                    p["index"]
                );
            }
        }
        // The deck's HMS quantities are there for every point of the harmonic study, tipped over or not (they are of
        // the deck, over the planned duration): an MSI of at least 10 × the smallest amplitude's 24° (to 1 %: the
        // deck passes through that tilt at a 4 Hz sample; on the deck-level axis the helideck centre, on the axis, feels
        // no other acceleration, and the 10 m axis's swing adds to it at the extremes).
        if file.ends_with("ci/onset_vs_outcome.toml") {
            let msi = &report["metrics"]["hms.msi"];
            assert_eq!(msi["n"], points.len(), "{msi}");
            assert!(msi["min"].as_f64().unwrap() >= 0.99 * 240.0, "{msi}");
            assert_eq!(report["metrics"]["hms.wsi_pct"]["max"], 0.0, "no wind");
        }
        let o2o = &report["onset_to_outcome"];
        assert_eq!(o2o["onsets"], onsets, "{file}");
        let binned: u64 = o2o["by_impulse"]
            .as_array()
            .unwrap()
            .iter()
            .map(|b| b["onsets"].as_u64().unwrap())
            .sum();
        assert_eq!(binned, onsets, "{file}");
    }
    let harmonic = |k: &str| {
        kinds
            .get(&("scenarios/sweeps/ci/onset_vs_outcome.toml", k.to_string()))
            .copied()
    };
    assert!(harmonic("tipped_over").is_some_and(|n| n > 0), "{kinds:?}");
}

/// The type's MSI at `wsi` on a `limits.json` curve (linear between points), None past its end.
fn curve_msi(curve: &[(f64, f64)], wsi: f64) -> Option<f64> {
    curve.windows(2).find_map(|w| {
        let ((w0, m0), (w1, m1)) = (w[0], w[1]);
        (w0..=w1)
            .contains(&wsi)
            .then(|| m0 + (m1 - m0) * (wsi - w0) / (w1 - w0))
    })
}

/// Study 5: every point's MSI and WSI are tested against the generic line MSI/91 + WSI/100 = 1 (MSI ≤ 100) and
/// against its type's ±30° curve as `helistab limits` writes it in limits.json, both evaluated here on their own;
/// sweep.json's counts are those of the points; and the sweep cut in two shards and merged reports the same.
#[test]
fn generic_limit_check_verdicts_are_the_limits_and_the_counts_those_of_the_points() {
    let (tmp, out) = study("scenarios/sweeps/ci/generic_limit_check.toml");
    let mut curves = std::collections::BTreeMap::new();
    for t in ["reference", "s76"] {
        let dir = tmp.path().join(format!("limits_{t}"));
        let o = helistab(&[
            "limits",
            repo(&format!("scenarios/limits/{t}_mpog.toml"))
                .to_str()
                .unwrap(),
            "--out",
            dir.to_str().unwrap(),
        ]);
        assert_eq!(o.code, 0, "{}", o.stderr);
        let j: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("limits.json")).unwrap())
                .unwrap();
        let sector = j["msi_wsi_limit"]["sectors"]
            .as_array()
            .unwrap()
            .iter()
            .find(|s| s["half_width_deg"] == 30.0)
            .unwrap()
            .clone();
        let curve: Vec<(f64, f64)> = sector["points"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(|p| Some((p["wsi_pct"].as_f64()?, p["msi"].as_f64()?)))
            .collect();
        curves.insert(t.to_string(), curve);
    }
    let points = records(&out);
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("sweep.json")).unwrap()).unwrap();
    let mut expected: std::collections::BTreeMap<(String, &str, bool, bool), u64> =
        Default::default();
    for p in &points {
        let l = &p["limit_check"];
        let t = l["helicopter"].as_str().unwrap().to_string();
        let (msi, wsi) = (
            p["hms"]["msi"].as_f64().unwrap(),
            p["hms"]["wsi_pct"].as_f64().unwrap(),
        );
        assert_eq!(
            (l["msi"].as_f64(), l["wsi_pct"].as_f64()),
            (Some(msi), Some(wsi))
        );
        let generic = (91.0 * (1.0 - wsi / 100.0)).min(100.0);
        let generic_inside = msi / 91.0 + wsi / 100.0 <= 1.0 && msi <= 100.0;
        assert_eq!(l["generic"]["inside"], generic_inside, "{l}");
        // The same arithmetic in another order: rounding on MSI values of order 100 is ~1e-13.
        assert!((l["generic"]["margin_msi"].as_f64().unwrap() - (generic - msi)).abs() < 1e-9);
        let own = curve_msi(&curves[&t], wsi);
        assert_eq!(
            l["type_limit"]["inside"],
            own.is_some_and(|m| msi <= m),
            "{l}"
        );
        match own {
            Some(m) => {
                let margin = l["type_limit"]["margin_msi"].as_f64().unwrap();
                assert!((margin - (m - msi)).abs() < 1e-9, "{l}: {m}");
            }
            None => assert!(l["type_limit"]["margin_msi"].is_null(), "{l}"),
        }
        let onset = !p["sim"]["zero_crossings"].as_array().unwrap().is_empty();
        for (limit, inside) in [
            ("generic", generic_inside),
            ("type_limit", own.is_some_and(|m| msi <= m)),
        ] {
            *expected
                .entry((t.clone(), limit, inside, onset))
                .or_default() += 1;
        }
    }
    let types = report["limit_check"]["types"].as_object().unwrap();
    assert_eq!(types.keys().collect::<Vec<_>>(), ["reference", "s76"]);
    for (t, r) in types {
        for limit in ["generic", "type_limit"] {
            let c = &r[limit]["confusion"];
            let n = |inside, onset| {
                expected
                    .get(&(t.clone(), limit, inside, onset))
                    .copied()
                    .unwrap_or(0)
            };
            assert_eq!(c["inside_onset"], n(true, true), "{t} {limit}");
            assert_eq!(c["inside_no_onset"], n(true, false), "{t} {limit}");
            assert_eq!(c["outside_onset"], n(false, true), "{t} {limit}");
            assert_eq!(c["outside_no_onset"], n(false, false), "{t} {limit}");
            assert_eq!(
                r[limit]["inside"]["onset"]["onsets"],
                n(true, true),
                "{t} {limit}"
            );
        }
        assert!(out.join(format!("plots/limit_check_{t}.svg")).is_file());
    }
    // Cut in two shards and merged: the same limit_check, the type curves computed again by the merge.
    let sharded = tmp.path().join("sharded");
    for shard in ["0/2", "1/2"] {
        let o = helistab(&[
            "sweep",
            repo("scenarios/sweeps/ci/generic_limit_check.toml")
                .to_str()
                .unwrap(),
            "--out",
            sharded.to_str().unwrap(),
            "--shard",
            shard,
        ]);
        assert_eq!(o.code, 0, "{}", o.stderr);
    }
    let o = helistab(&["sweep", "merge", sharded.to_str().unwrap()]);
    assert_eq!(o.code, 0, "{}", o.stderr);
    let merged: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(sharded.join("sweep.json")).unwrap())
            .unwrap();
    assert_eq!(merged["limit_check"], report["limit_check"]);
    assert!(sharded.join("plots/limit_check_s76.svg").is_file());
}
