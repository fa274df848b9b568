//! `helistab sweep`: a point's result does not depend on how the sweep is cut (shards, a killed run resumed),
//! bad points are refused before any runs, and the shards of two sweeps are never merged.

use crate::util::{helistab, repo};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A small grid on the validity study's base: 12 points of 1.5 s, some tipping (36°) and some not (12°).
fn small_sweep(dir: &Path, extra: &str) -> PathBuf {
    let base = repo("scenarios/sweeps/bases/harmonic_deck.toml");
    let text = format!(
        r#"base = "{}"
[design]
kind = "grid"

[[parameter]]
key = "duration_s"
values = [1.5]

[[parameter]]
key = "deck_motion.period_s"
values = [6.0, 8.0, 12.0]

[[parameter]]
key = "deck_motion.amplitude_deg"
values = [12.0, 36.0]

[[parameter]]
key = "deck_motion.axis"
values = ["roll", "pitch"]

[report]
metrics = ["onset_dt_s.point_mass", "ros_max_abs_diff.rigid_body"]
{extra}"#,
        base.display()
    );
    let file = dir.join("small.toml");
    std::fs::write(&file, text).unwrap();
    file
}

/// points.csv without its last column (wall_s, the one field that differs between two runs of a point).
fn csv_without_wall(path: &Path) -> Vec<Vec<String>> {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
    assert_eq!(header.last().map(String::as_str), Some("wall_s"));
    let mut rows = vec![header[..header.len() - 1].to_vec()];
    for rec in r.records() {
        let rec = rec.unwrap();
        rows.push(rec.iter().take(rec.len() - 1).map(String::from).collect());
    }
    rows
}

fn run_ok(args: &[&str]) {
    let o = helistab(args);
    assert_eq!(o.code, 0, "{args:?}: {}", o.stderr);
}

#[test]
fn shards_merged_and_a_killed_run_resumed_give_the_unsharded_points() {
    let tmp = tempfile::tempdir().unwrap();
    let sweep = small_sweep(tmp.path(), "");
    let s = sweep.to_str().unwrap();
    let whole = tmp.path().join("whole");
    run_ok(&["sweep", s, "--out", whole.to_str().unwrap(), "--jobs", "2"]);
    let expected = csv_without_wall(&whole.join("points.csv"));
    assert_eq!(expected.len(), 13, "12 points and the header");
    // Some points tip and some do not: the sweep is not trivially uniform.
    let onsets = expected[1..]
        .iter()
        .filter(|r| !r[expected[0].iter().position(|h| h == "onset_t.sim").unwrap()].is_empty())
        .count();
    assert!(
        onsets > 0 && onsets < 12,
        "{onsets} of 12 points with an onset"
    );

    let sharded = tmp.path().join("sharded");
    for i in 0..3 {
        run_ok(&[
            "sweep",
            s,
            "--out",
            sharded.to_str().unwrap(),
            "--shard",
            &format!("{i}/3"),
            "--jobs",
            "1",
        ]);
    }
    run_ok(&["sweep", "merge", sharded.to_str().unwrap()]);
    assert_eq!(csv_without_wall(&sharded.join("points.csv")), expected);

    // Killed part way (SIGKILL: nothing is tidied up), then resumed.
    let resumed = tmp.path().join("resumed");
    let mut child = Command::new(env!("CARGO_BIN_EXE_helistab"))
        .args([
            "sweep",
            s,
            "--out",
            resumed.to_str().unwrap(),
            "--jobs",
            "1",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let jsonl = resumed.join("points.jsonl");
    let started = Instant::now();
    while std::fs::read_to_string(&jsonl).map_or(0, |t| t.lines().count()) < 3
        && started.elapsed() < Duration::from_secs(120)
    {
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    // A kill can land in the middle of a line: the partial line is what it leaves.
    let mut text = std::fs::read_to_string(&jsonl).unwrap();
    let done_before = text.lines().count();
    text.push_str("{\"index\": 7, \"parame");
    std::fs::write(&jsonl, text).unwrap();
    assert!(
        done_before < 12,
        "the kill came after the sweep had finished"
    );
    let o = helistab(&["sweep", s, "--out", resumed.to_str().unwrap()]);
    assert_eq!(
        o.code, 2,
        "a folder with points is not overwritten: {}",
        o.stderr
    );
    assert!(o.stderr.contains("--resume"), "{}", o.stderr);
    run_ok(&["sweep", s, "--out", resumed.to_str().unwrap(), "--resume"]);
    assert_eq!(csv_without_wall(&resumed.join("points.csv")), expected);
    let lines = std::fs::read_to_string(&jsonl).unwrap().lines().count();
    assert_eq!(lines, 12, "each point once in points.jsonl");
    let report = crate::util::read_json(&resumed.join("sweep.json"));
    assert_eq!(report["points"], 12);
    assert_eq!(report["completed"], 12);
    assert!(resumed.join("plots").read_dir().unwrap().count() > 0);
}

#[test]
fn a_sampled_design_draws_each_point_from_its_index_alone() {
    let tmp = tempfile::tempdir().unwrap();
    let base = repo("scenarios/sweeps/bases/harmonic_deck.toml");
    let text = format!(
        r#"base = "{}"
[design]
kind = "latin_hypercube"
n = 6
seed = 3
[[parameter]]
key = "duration_s"
values = [1.0]
[[parameter]]
key = "mu"
distribution = {{ kind = "uniform", low = 0.55, high = 0.75 }}
[[parameter]]
key = "deck_motion.period_s"
distribution = {{ kind = "lognormal", median = 8.0, sigma = 0.2 }}
"#,
        base.display()
    );
    let file = tmp.path().join("lhs.toml");
    std::fs::write(&file, text).unwrap();
    let f = file.to_str().unwrap();
    let a = tmp.path().join("a");
    let b = tmp.path().join("b");
    run_ok(&["sweep", f, "--out", a.to_str().unwrap(), "--jobs", "1"]);
    for i in 0..2 {
        run_ok(&[
            "sweep",
            f,
            "--out",
            b.to_str().unwrap(),
            "--shard",
            &format!("{i}/2"),
            "--jobs",
            "2",
        ]);
    }
    run_ok(&[
        "sweep",
        "merge",
        b.join("shard-1-of-2").to_str().unwrap(),
        b.join("shard-0-of-2").to_str().unwrap(),
    ]);
    let rows = csv_without_wall(&a.join("points.csv"));
    assert_eq!(csv_without_wall(&b.join("points.csv")), rows);
    // A Latin hypercube puts one point in each sixth of μ's range.
    let mu_col = rows[0].iter().position(|h| h == "mu").unwrap();
    let mut strata: Vec<usize> = rows[1..]
        .iter()
        .map(|r| ((r[mu_col].parse::<f64>().unwrap() - 0.55) / 0.2 * 6.0) as usize)
        .collect();
    strata.sort();
    assert_eq!(strata, vec![0, 1, 2, 3, 4, 5]);
    let report = crate::util::read_json(&a.join("sweep.json"));
    let p = &report["onset_probability"]["sim"];
    assert!(p["low"].as_f64().unwrap() <= p["p"].as_f64().unwrap());
}

#[test]
fn a_bad_point_is_refused_before_any_runs_naming_the_sweep_line_and_the_point() {
    let tmp = tempfile::tempdir().unwrap();
    let sweep = small_sweep(
        tmp.path(),
        "\n[[parameter]]\nkey = \"mu\"\nvalues = [0.6, -0.1]\n",
    );
    let out = tmp.path().join("out");
    let o = helistab(&[
        "sweep",
        sweep.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    let line = std::fs::read_to_string(&sweep)
        .unwrap()
        .lines()
        .position(|l| l == "key = \"mu\"")
        .unwrap()
        + 1;
    for part in [
        "small.toml",
        &format!("line {line}"),
        "point 1 (",
        "mu = -0.1",
        "`mu`",
    ] {
        assert!(o.stderr.contains(part), "no {part:?} in: {}", o.stderr);
    }
    assert!(
        !out.join("points.jsonl").exists(),
        "nothing runs before every point is valid"
    );

    let unknown = small_sweep(
        tmp.path(),
        "\n[[parameter]]\nkey = \"deck_motion.period\"\nvalues = [8.0]\n",
    );
    let o = helistab(&[
        "sweep",
        unknown.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    assert!(o.stderr.contains("period"), "{}", o.stderr);
}

#[test]
fn merge_refuses_a_missing_shard_and_shards_of_another_sweep() {
    let tmp = tempfile::tempdir().unwrap();
    let sweep = small_sweep(tmp.path(), "");
    let s = sweep.to_str().unwrap();
    let out = tmp.path().join("out");
    let o = out.to_str().unwrap();
    run_ok(&["sweep", s, "--out", o, "--shard", "0/2"]);
    let m = helistab(&["sweep", "merge", o]);
    assert_eq!(m.code, 2, "{}", m.stderr);
    assert!(m.stderr.contains("shard 1 of 2 is missing"), "{}", m.stderr);
    // The other half from a different sweep file (another μ).
    let other_dir = tmp.path().join("other");
    std::fs::create_dir(&other_dir).unwrap();
    let other = small_sweep(
        &other_dir,
        "\n[[parameter]]\nkey = \"mu\"\nvalues = [0.7]\n",
    );
    run_ok(&[
        "sweep",
        other.to_str().unwrap(),
        "--out",
        o,
        "--shard",
        "1/2",
    ]);
    let m = helistab(&["sweep", "merge", o]);
    assert_eq!(m.code, 2, "{}", m.stderr);
    assert!(m.stderr.contains("another sweep"), "{}", m.stderr);
}

#[test]
fn slurm_scripts_run_one_shard_per_task_and_merge_after_all_succeed() {
    let tmp = tempfile::tempdir().unwrap();
    let sweep = small_sweep(tmp.path(), "");
    let out = tmp.path().join("cluster out");
    run_ok(&[
        "sweep",
        "slurm",
        sweep.to_str().unwrap(),
        "--tasks",
        "4",
        "--out",
        out.to_str().unwrap(),
        "--partition",
        "short",
        "--time",
        "00:10:00",
        "--cpus-per-task",
        "2",
    ]);
    let read = |f: &str| std::fs::read_to_string(out.join("slurm").join(f)).unwrap();
    let array = read("array.sbatch");
    for part in [
        "#SBATCH --array=0-3",
        "#SBATCH --partition=short",
        "#SBATCH --time=00:10:00",
        "#SBATCH --cpus-per-task=2",
        "--shard \"$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT\"",
        "--resume",
    ] {
        assert!(array.contains(part), "no {part:?} in:\n{array}");
    }
    assert!(
        array.contains(&format!("'{}'", out.display())),
        "the folder is quoted: {array}"
    );
    assert!(read("merge.sbatch").contains("sweep merge"));
    assert!(read("submit.sh").contains("--dependency=afterok:"));
    let o = helistab(&["sweep", "slurm", sweep.to_str().unwrap(), "--tasks", "13"]);
    assert_eq!(o.code, 2, "more tasks than points: {}", o.stderr);
}

#[test]
fn a_recorded_point_writes_its_full_outputs_and_a_verified_recording() {
    let tmp = tempfile::tempdir().unwrap();
    let sweep = small_sweep(tmp.path(), "record = [3]\n");
    let out = tmp.path().join("out");
    run_ok(&[
        "sweep",
        sweep.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let point = out.join("points").join("3");
    let summary = crate::util::read_json(&point.join("summary.json"));
    assert_eq!(summary["scenario"], "small_point_3");
    assert!(point.join("timeseries.csv").exists());
    crate::util::verify_rrd(&point.join("recording.rrd"));
    assert!(
        !out.join("points").join("2").exists(),
        "only the points asked for"
    );
}

/// Every finished point counts: a 6-point Monte Carlo of the tilt ramp over μ ∈ [0.3, 0.7], where each point
/// reaches an onset (it slides below μ ≈ tan 31.4° and tips above it) and goes on to its outcome. Runs that had
/// stopped at "a wheel penetrates the deck" after their onset were left out of P(onset), which read 1 of 4 where
/// every realisation had one.
#[test]
fn a_monte_carlo_counts_every_point_that_reached_a_verdict() {
    let tmp = tempfile::tempdir().unwrap();
    let base = repo("scenarios/reference/tilt_ramp_tip.toml");
    let file = tmp.path().join("mu.toml");
    std::fs::write(
        &file,
        format!(
            r#"base = "{}"
[design]
kind = "monte_carlo"
n = 6
seed = 3
[[parameter]]
key = "mu"
distribution = {{ kind = "uniform", low = 0.3, high = 0.7 }}
"#,
            base.display()
        ),
    )
    .unwrap();
    let out = tmp.path().join("out");
    run_ok(&[
        "sweep",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--jobs",
        "2",
    ]);
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("sweep.json")).unwrap()).unwrap();
    assert_eq!(report["errors"], 0, "{}", report["error_points"]);
    assert_eq!(report["counted"], 6);
    let p = &report["onset_probability"]["sim"];
    assert_eq!(
        (p["onsets"].as_u64(), p["n"].as_u64()),
        (Some(6), Some(6)),
        "{p}"
    );
    // Each point ends in an outcome: it slid (low μ) or tipped over (high μ), and both happen in this draw.
    let o = &report["outcome_probability"];
    let n = |k: &str| o[k]["onsets"].as_u64().unwrap();
    assert_eq!(n("tipped_over") + n("slid"), 6, "{o}");
    assert!(n("tipped_over") > 0 && n("slid") > 0, "{o}");
}

#[test]
fn a_type_limit_without_a_curve_is_refused_before_any_runs_naming_its_key() {
    let tmp = tempfile::tempdir().unwrap();
    let urdf = repo("scenarios/helicopters/reference.urdf");
    let still = repo("scenarios/limits/reference_still.toml");
    let sweep = small_sweep(
        tmp.path(),
        &format!(
            "\n[report.limit_check]\ntype = [\n    {{ helicopter = \"{}\", file = \"{}\", sector_deg = 30.0 }},\n]\n",
            urdf.display(),
            still.display()
        ),
    );
    let out = tmp.path().join("out");
    let o = helistab(&[
        "sweep",
        sweep.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.code, 2, "{}", o.stderr);
    for part in [
        "small.toml",
        "report.limit_check.type[0].file",
        "has no [msi_wsi] table",
    ] {
        assert!(o.stderr.contains(part), "no {part:?} in: {}", o.stderr);
    }
    assert!(
        !out.exists(),
        "nothing is written before the limits are read"
    );
}
