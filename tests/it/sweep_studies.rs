//! The shipped studies' findings (docs/studies.md), asserted on their reduced versions (`scenarios/sweeps/ci/`).

use crate::util::{helistab, repo};

fn records(dir: &std::path::Path) -> Vec<serde_json::Value> {
    std::fs::read_to_string(dir.join("points.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

/// Quasi-static validity: the paper's point-mass model dates every compared onset late, by more than the study's
/// 10 ms or 0.05° (it lacks the rotational-inertia moment −I·α); the rigid-body model is within 2 ms and 0.05°
/// wherever the onset comes after the first half second (earlier ones are the start-up of a deck already swinging
/// at full rate, where the simulation is not converged).
#[test]
fn quasi_static_validity_point_mass_late_everywhere_rigid_body_within_its_tolerances() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("qsv");
    let o = helistab(&[
        "sweep",
        repo("scenarios/sweeps/ci/quasi_static_validity.toml")
            .to_str()
            .unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.code, 0, "{}", o.stderr);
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
