//! `helistab trial` on the shipped synthetic trial (made by our simulation; `cargo run --release --example
//! synthetic_trial`), whose truth is known: the analysis must recover the mass within 0.5 %, the mean lift within
//! 2 %, the updraft angle within 1°, and ROS_exp within 0.01 of the simulation's ROS (both through the same 1 s
//! moving average). And the trial channels' bad input: no overlap in time, a negative or non-numeric load, a
//! missing column.

use helistab::trial::analysis::moving_average;
use std::ffi::OsString;
use std::path::{Path, PathBuf};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/trials/s76_synthetic")
}

fn trial(file: &Path, out: &Path) -> (i32, String, String) {
    let o = crate::util::helistab(&[
        OsString::from("trial"),
        OsString::from(file),
        OsString::from("--out"),
        OsString::from(out),
    ]);
    (o.code, o.stdout.clone(), o.stderr.clone())
}

fn column(csv: &str, name: &str) -> Vec<f64> {
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let i = header.iter().position(|h| *h == name).unwrap();
    lines
        .map(|l| l.split(',').nth(i).unwrap().parse().unwrap_or(f64::NAN))
        .collect()
}

#[test]
fn the_synthetic_trial_gives_back_its_truth() {
    let out = tempfile::tempdir().unwrap();
    let (code, stdout, stderr) = trial(&dir().join("trial.toml"), out.path());
    assert_eq!(code, 0, "{stderr}");
    let s: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let truth: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir().join("truth.json")).unwrap()).unwrap();
    let rel = |a: f64, b: f64| (a - b) / b;
    let mass = s["mass_fit"]["mass_kg"].as_f64().unwrap();
    assert!(
        rel(mass, truth["mass_kg"].as_f64().unwrap()).abs() < 0.005,
        "mass {mass}"
    );
    let lift = s["lift"]["mean_n"].as_f64().unwrap();
    assert!(
        rel(lift, truth["mean_lift_normal_n"].as_f64().unwrap()).abs() < 0.02,
        "lift {lift}"
    );
    let updraft = s["updraft_deg"].as_f64().unwrap();
    assert!(
        (updraft - truth["updraft_deg"].as_f64().unwrap()).abs() < 1.0,
        "updraft {updraft}°"
    );
    // ROS_exp against the simulation's ROS at the same load samples (the analysed span starts where the MRU and the
    // anemometer cover the loads, so align on time).
    let exp = std::fs::read_to_string(out.path().join("trial.csv")).unwrap();
    let tru = std::fs::read_to_string(dir().join("truth_ros.csv")).unwrap();
    let (t_exp, t_tru) = (column(&exp, "t_s"), column(&tru, "time_s"));
    let first = t_tru
        .iter()
        .position(|t| (t - t_exp[0]).abs() < 1e-6)
        .expect("common samples");
    let mut worst: f64 = 0.0;
    for axis in ["NS", "NP", "PS"] {
        let e = column(&exp, &format!("ros_exp_{axis}"));
        let t = column(&tru, &format!("ros_{axis}"));
        let t = moving_average(&t[first..first + e.len()], 49);
        // Away from the run boundary at 120 s (the two simulated runs are joined there) and the ends.
        for (j, (a, b)) in e.iter().zip(&t).enumerate() {
            let time = t_exp[j];
            if (time - 120.0).abs() > 2.0 && time > 3.0 && time < 237.0 {
                worst = worst.max((a - b).abs());
            }
        }
    }
    eprintln!("max |ROS_exp − ROS_sim| = {worst:.4}");
    // ROS_mod (the model on the measured motion and wind) follows ROS_exp within 0.01 with the rotors stationary;
    // at MPOG the lift's ±20 % fluctuation, which the Eq. (14) model does not have, makes them part by more, while
    // their means agree (the paper's Fig. 14 reading).
    let mpog = column(&exp, "mpog");
    for axis in ["NS", "NP", "PS"] {
        let (e, m) = (
            column(&exp, &format!("ros_exp_{axis}")),
            column(&exp, &format!("ros_mod_{axis}")),
        );
        let gap = |on: f64, lo: f64, hi: f64| {
            (0..e.len())
                .filter(|&j| mpog[j] == on && t_exp[j] > lo && t_exp[j] < hi)
                .map(|j| (m[j] - e[j]).abs())
                .fold(0.0, f64::max)
        };
        let (still, turning) = (gap(0.0, 3.0, 118.0), gap(1.0, 122.0, 237.0));
        assert!(
            still < 0.01,
            "{axis}: stationary |ROS_mod − ROS_exp| up to {still}"
        );
        assert!(
            turning > 3.0 * still,
            "{axis}: MPOG {turning} vs stationary {still}"
        );
    }
    // The lateral force (section 7.1.5). Stationary, FLAT_exp − FLAT_mod is the load cells' +50 N bias on P seen
    // through the roll balance, −50·LY/CGZ; at MPOG it grows by the unmodelled lateral cyclic's F_CY·z_hub/CGZ
    // (truth.json): the paper's Figs. 12–13 with a known cause. The 1 s averages of the residual scatter by the
    // load noise, 50 N·√2·LY/CGZ/√48 ≈ 8 N, and the model's inputs (about 20 N measured): 15 N bounds both means.
    let model = helistab_models::load_urdf(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/helicopters/s76.urdf"),
    )
    .unwrap();
    let (ly, cgz) = (model.geometry().ly(), model.geometry().cgz());
    let lateral = s["lateral"].as_array().unwrap();
    let residual = |i: usize| lateral[i]["residual_mean_n"].as_f64().unwrap();
    let bias = -50.0 * ly / cgz;
    assert!(
        (residual(0) - bias).abs() < 15.0,
        "stationary residual {} vs the bias's {bias}",
        residual(0)
    );
    let side = truth["mpog_side_force_equivalent_n"].as_f64().unwrap();
    assert!(
        (residual(1) - residual(0) - side).abs() < 15.0,
        "MPOG residual {} − stationary {} vs the side force's {side}",
        residual(1),
        residual(0)
    );
    // ROS_mod against ROS_exp in the mean over the trial: the P–S axis is blind to a lateral force and agrees; the
    // starboard side force lowers the true ROS about NS (tipping to starboard) and raises it about NP, so the model
    // over-predicts NS and under-predicts NP (Fig. 14's reading: an unmodelled side force makes the model
    // over-predict the ROS towards the side it pushes).
    let mean_gap = |axis: &str| {
        s["ros_exp"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["axis"] == axis)
            .unwrap()["mod_minus_exp_mean"]
            .as_f64()
            .unwrap()
    };
    assert!(mean_gap("PS").abs() < 0.005, "PS: {}", mean_gap("PS"));
    assert!(mean_gap("NS") > 0.005 && mean_gap("NP") < -0.005);
    assert!(worst < 0.01, "max |ROS_exp − ROS_sim| = {worst}");
}

fn broken(edit: impl Fn(&Path)) -> (i32, String) {
    let (code, stderr, _) = edited(edit);
    (code, stderr)
}

/// The synthetic trial copied, edited by `edit` and analysed: (exit code, stderr, output folder).
fn edited(edit: impl Fn(&Path)) -> (i32, String, tempfile::TempDir) {
    let tmp = tempfile::tempdir().unwrap();
    for f in ["trial.toml", "loads.csv", "mru.csv", "wind.csv"] {
        std::fs::copy(dir().join(f), tmp.path().join(f)).unwrap();
    }
    let text = std::fs::read_to_string(tmp.path().join("trial.toml"))
        .unwrap()
        .replace(
            "../../helicopters",
            &Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("scenarios/helicopters")
                .display()
                .to_string(),
        );
    std::fs::write(tmp.path().join("trial.toml"), text).unwrap();
    edit(tmp.path());
    let (code, _, stderr) = trial(&tmp.path().join("trial.toml"), &tmp.path().join("out"));
    (code, stderr, tmp)
}

#[test]
fn trial_channels_bad_input_names_file_line_and_column() {
    // The MRU on a clock an hour away: no overlap.
    let (code, e) = broken(|d| {
        let t = std::fs::read_to_string(d.join("trial.toml"))
            .unwrap()
            .replace("time_offset_s = 0.35", "time_offset_s = 3600.0");
        std::fs::write(d.join("trial.toml"), t).unwrap();
    });
    assert!(
        code == 2 && e.contains("trial.toml") && e.contains("do not overlap"),
        "{e}"
    );
    // A NaN clock offset: named, not a silent "no overlap" with NaN times.
    let (code, e) = broken(|d| {
        let t = std::fs::read_to_string(d.join("trial.toml"))
            .unwrap()
            .replace("time_offset_s = 0.35", "time_offset_s = nan");
        std::fs::write(d.join("trial.toml"), t).unwrap();
    });
    assert!(
        code == 2 && e.contains("mru.time_offset_s") && e.contains("finite"),
        "{e}"
    );
    // Loads 1000 s apart: the channels overlap, but no load sample falls in the common span (this panicked).
    let (code, e) = broken(|d| {
        let text = std::fs::read_to_string(d.join("loads.csv")).unwrap();
        let mut lines: Vec<String> = text.lines().take(5).map(String::from).collect();
        for (k, line) in lines.iter_mut().enumerate().skip(1) {
            let mut cells: Vec<String> = line.split(',').map(String::from).collect();
            cells[0] = format!("{}", (k - 1) * 1000);
            *line = cells.join(",");
        }
        std::fs::write(d.join("loads.csv"), lines.join("\n") + "\n").unwrap();
    });
    assert!(
        code == 2 && e.contains("trial.toml") && e.contains("0 wheel-load samples"),
        "{e}"
    );
    // A negative load on line 3.
    let edit_line = |col: usize, value: &'static str| {
        move |d: &Path| {
            let text = std::fs::read_to_string(d.join("loads.csv")).unwrap();
            let mut lines: Vec<String> = text.lines().map(String::from).collect();
            let mut cells: Vec<String> = lines[2].split(',').map(String::from).collect();
            cells[col] = value.into();
            lines[2] = cells.join(",");
            std::fs::write(d.join("loads.csv"), lines.join("\n") + "\n").unwrap();
        }
    };
    let (code, e) = broken(edit_line(2, "-120.5"));
    assert!(
        code == 2
            && e.contains("loads.csv")
            && e.contains("line 3")
            && e.contains("load_P_n")
            && e.contains("-120.5"),
        "{e}"
    );
    let (code, e) = broken(edit_line(1, "NaN"));
    assert!(
        code == 2 && e.contains("loads.csv") && e.contains("line 3") && e.contains("load_N_n"),
        "{e}"
    );
    // A missing column.
    let (code, e) = broken(|d| {
        let text = std::fs::read_to_string(d.join("wind.csv"))
            .unwrap()
            .replacen("w_m_s", "vertical", 1);
        std::fs::write(d.join("wind.csv"), text).unwrap();
    });
    assert!(
        code == 2 && e.contains("wind.csv") && e.contains("w_m_s") && e.contains("missing"),
        "{e}"
    );
}

/// Loads that carry no weight (every cell 0) fit a mass of 0 kg, by which every ROS_exp would divide: an error
/// naming the loads file, not a summary of nulls and a trial.csv of NaN.
#[test]
fn loads_that_carry_no_weight_are_an_error_not_nan() {
    let (code, e) = broken(|d| {
        let text = std::fs::read_to_string(d.join("loads.csv")).unwrap();
        let zeroed: Vec<String> = text
            .lines()
            .enumerate()
            .map(|(k, line)| match (k, line.split_once(',')) {
                (0, _) | (_, None) => line.to_string(),
                (_, Some((t, _))) => format!("{t},0,0,0"),
            })
            .collect();
        std::fs::write(d.join("loads.csv"), zeroed.join("\n")).unwrap();
    });
    assert!(
        code == 2
            && e.contains("loads.csv")
            && e.contains("carry no weight")
            && e.lines().count() == 1,
        "{e}"
    );
}

/// A relation between keys is named at the key that breaks it, on its own line: an MPOG interval's end before its
/// start is `mpog[0].end_s` at the end's line, not the `[[mpog]]` header's.
#[test]
fn an_mpog_interval_ending_before_it_starts_is_named_at_its_end() {
    let text = std::fs::read_to_string(dir().join("trial.toml")).unwrap();
    let line = 1 + text.lines().position(|l| l.starts_with("end_s")).unwrap();
    let end = text.lines().nth(line - 1).unwrap().to_string();
    let (code, e) = broken(|d| {
        let t = std::fs::read_to_string(d.join("trial.toml")).unwrap();
        std::fs::write(d.join("trial.toml"), t.replacen(&end, "end_s = 1.0", 1)).unwrap();
    });
    assert!(
        code == 2 && e.contains(&format!("line {line}: key `mpog[0].end_s`")),
        "{e}"
    );
}

/// `a` and `b` alike, their numbers by `close`.
fn same(a: &serde_json::Value, b: &serde_json::Value, close: &dyn Fn(f64, f64) -> bool) -> bool {
    use serde_json::Value::*;
    match (a, b) {
        (Number(x), Number(y)) => close(x.as_f64().unwrap(), y.as_f64().unwrap()),
        (Array(x), Array(y)) => {
            x.len() == y.len() && x.iter().zip(y).all(|(p, q)| same(p, q, close))
        }
        (Object(x), Object(y)) => {
            x.len() == y.len()
                && x.iter()
                    .all(|(k, v)| y.get(k).is_some_and(|w| same(v, w, close)))
        }
        _ => a == b,
    }
}

/// The synthetic trial's wind comes from the bow and is written signed (−4° to +3.6°). Written 0–360° instead it
/// crosses 0/360° at every sign change (1238 of its 2400 samples): the direction is unwrapped before it is
/// interpolated, so the analysis must give the same trial.csv and the same summary but for the format it names.
/// A declared format that the record breaks is an error at the cell.
#[test]
fn a_direction_written_0_360_across_north_gives_the_same_analysis_as_signed() {
    let (code, e, signed) = edited(|_| {});
    assert_eq!(code, 0, "{e}");
    let (code, e, wrapped) =
        edited(|d| rewrite_column(d, "wind.csv", 2, &|x: f64| x.rem_euclid(360.0)));
    assert_eq!(code, 0, "{e}");
    let read = |d: &tempfile::TempDir, f: &str| {
        std::fs::read_to_string(d.path().join("out").join(f)).unwrap()
    };
    // The same to rounding: a direction a whole turn away has the same sine and cosine to an ulp or so.
    let close =
        |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(1.0) || (a.is_nan() && b.is_nan());
    let (a, b) = (read(&signed, "trial.csv"), read(&wrapped, "trial.csv"));
    assert_eq!(a.lines().count(), b.lines().count());
    for (la, lb) in a.lines().zip(b.lines()).skip(1) {
        for (x, y) in la.split(',').zip(lb.split(',')) {
            let (x, y) = (x.parse().unwrap_or(f64::NAN), y.parse().unwrap_or(f64::NAN));
            assert!(close(x, y), "{la}\n{lb}");
        }
    }
    let summary = |d: &tempfile::TempDir| -> serde_json::Value {
        serde_json::from_str(&read(d, "trial_summary.json")).unwrap()
    };
    let (mut a, mut b) = (summary(&signed), summary(&wrapped));
    assert_eq!(a["anemometer_direction_format"], "signed");
    assert_eq!(b["anemometer_direction_format"], "0_360");
    a.as_object_mut()
        .unwrap()
        .remove("anemometer_direction_format");
    b.as_object_mut()
        .unwrap()
        .remove("anemometer_direction_format");
    assert!(same(&a, &b, &close), "{a}\n{b}");
    // Declared 0–360 but written signed: the first negative direction is named.
    let (code, e) = broken(|d| {
        let t = std::fs::read_to_string(d.join("trial.toml")).unwrap();
        let t = t.replacen(
            "[anemometer]\n",
            "[anemometer]\ndirection_format = \"0_360\"\n",
            1,
        );
        std::fs::write(d.join("trial.toml"), t).unwrap();
    });
    assert!(
        code == 2 && e.contains("wind.csv") && e.contains("from_deg") && e.contains("0_360"),
        "{e}"
    );
}

/// With no rotors-stationary sample there is no mass to fit: the trial must declare it (`[loading] mass_kg`),
/// which the summary then says it used; it is never silently the URDF's. A declared CoG (`[loading] cg_body_m`)
/// is the one the analysis uses: the URDF's own gives the same results, another changes them.
#[test]
fn the_trials_loading_is_fitted_declared_or_an_error_never_the_urdfs() {
    let all_mpog = |d: &Path, extra: &str| {
        let t = std::fs::read_to_string(d.join("trial.toml")).unwrap();
        let (head, _) = t.split_once("[[mpog]]").unwrap();
        std::fs::write(
            d.join("trial.toml"),
            format!("{head}{extra}[[mpog]]\nstart_s = -1e6\nend_s = 1e6\n"),
        )
        .unwrap();
    };
    let (code, e) = broken(|d| all_mpog(d, ""));
    assert!(
        code == 2 && e.contains("loading.mass_kg") && e.contains("rotors-stationary"),
        "{e}"
    );
    let (code, e, out) = edited(|d| all_mpog(d, "[loading]\nmass_kg = 5300.0\n\n"));
    assert_eq!(code, 0, "{e}");
    let s: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out.path().join("out/trial_summary.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(
        (s["mass_source"].as_str(), s["mass_kg"].as_f64()),
        (Some("declared"), Some(5300.0))
    );
    assert!(s["mass_fit"].is_null());
    // The CoG: the URDF's own, then 0.2 m higher.
    let urdf = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/helicopters/s76.urdf");
    let cg = helistab_models::HelicopterModel::load(&urdf, None)
        .unwrap()
        .p_cog_body;
    let with_cg = |z: f64| {
        let (code, e, out) = edited(|d| {
            let t = std::fs::read_to_string(d.join("trial.toml")).unwrap();
            let t = t.replacen(
                "[[mpog]]",
                &format!(
                    "[loading]\ncg_body_m = [{}, {}, {}]\n\n[[mpog]]",
                    cg.x,
                    cg.y,
                    cg.z + z
                ),
                1,
            );
            std::fs::write(d.join("trial.toml"), t).unwrap();
        });
        assert_eq!(code, 0, "{e}");
        std::fs::read_to_string(out.path().join("out/trial.csv")).unwrap()
    };
    let (_, _, plain) = edited(|_| {});
    let plain = std::fs::read_to_string(plain.path().join("out/trial.csv")).unwrap();
    assert_eq!(with_cg(0.0), plain);
    assert_ne!(with_cg(0.2), plain);
}

/// Column `col` of CSV `file` in `d` rewritten by `f`.
fn rewrite_column(d: &Path, file: &str, col: usize, f: &dyn Fn(f64) -> f64) {
    let text = std::fs::read_to_string(d.join(file)).unwrap();
    let lines: Vec<String> = text
        .lines()
        .enumerate()
        .map(|(k, l)| {
            let mut cells: Vec<String> = l.split(',').map(String::from).collect();
            if k > 0 {
                cells[col] = format!("{}", f(cells[col].parse().unwrap()));
            }
            cells.join(",")
        })
        .collect();
    std::fs::write(d.join(file), lines.join("\n")).unwrap();
}

/// The instruments' own conventions, declared: load cells that read 500 N at zero load and 2 % high (reading =
/// load / 0.98 + 500), and an anemometer in knots (both speeds), give the analysis of the plain records to
/// rounding, once the trial file says so.
#[test]
fn declared_load_cell_tares_and_scales_and_an_anemometer_in_knots_give_the_plain_analysis() {
    let (code, e, plain) = edited(|_| {});
    assert_eq!(code, 0, "{e}");
    let (code, e, declared) = edited(|d| {
        for col in 1..=3 {
            rewrite_column(d, "loads.csv", col, &|v| v / 0.98 + 500.0);
        }
        for col in [1, 3] {
            rewrite_column(d, "wind.csv", col, &|v| v * 3600.0 / 1852.0);
        }
        let t = std::fs::read_to_string(d.join("trial.toml")).unwrap();
        let t = t
            .replacen(
                "[loads]\n",
                "[loads]\ntare_n = [500.0, 500.0, 500.0]\nscale = [0.98, 0.98, 0.98]\n",
                1,
            )
            .replacen(
                "[anemometer]\n",
                "[anemometer]\nspeed_unit = \"knots\"\n",
                1,
            );
        std::fs::write(d.join("trial.toml"), t).unwrap();
    });
    assert_eq!(code, 0, "{e}");
    let read = |d: &tempfile::TempDir, f: &str| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(d.path().join("out").join(f)).unwrap())
            .unwrap()
    };
    // Each rewritten cell is the exact value's shortest decimal, off by an ulp; the least-squares mass and the
    // 1 s averages carry that ulp through sums of 10⁴ samples, far inside 1e-7 of each result.
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-7 * a.abs().max(1.0);
    let (a, b) = (
        read(&plain, "trial_summary.json"),
        read(&declared, "trial_summary.json"),
    );
    assert!(same(&a, &b, &close), "{a}\n{b}");
    // Undeclared, the same records are read as they are: the mass comes out 2 % heavier, plus the tares.
    let (code, e, raw) = edited(|d| {
        for col in 1..=3 {
            rewrite_column(d, "loads.csv", col, &|v| v / 0.98 + 500.0);
        }
    });
    assert_eq!(code, 0, "{e}");
    let heavier = read(&raw, "trial_summary.json")["mass_kg"]
        .as_f64()
        .unwrap();
    let mass = a["mass_kg"].as_f64().unwrap();
    assert!(
        heavier > mass / 0.98 + 1000.0 / 9.81,
        "{heavier} against {mass}"
    );
}

/// ROS_exp per rotor state, recomputed here from trial.csv (its `t_s`, `mpog` and 1 s-averaged `ros_exp_*`
/// columns): each state's minimum, its time-weighted mean, and the fractions of its time below 0.1 and 0. On the
/// synthetic trial the MPOG minimum is the lower (the lateral cyclic and the lift take ROS from ≈ 1 to ≈ 0.75).
#[test]
fn ros_exp_is_reported_per_rotor_state() {
    let (code, e, out) = edited(|_| {});
    assert_eq!(code, 0, "{e}");
    let csv = std::fs::read_to_string(out.path().join("out/trial.csv")).unwrap();
    let s: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out.path().join("out/trial_summary.json")).unwrap(),
    )
    .unwrap();
    let (t, mpog) = (column(&csv, "t_s"), column(&csv, "mpog"));
    let n = t.len();
    let w = |k: usize| {
        0.5 * (if k > 0 { t[k] - t[k - 1] } else { 0.0 }
            + if k + 1 < n { t[k + 1] - t[k] } else { 0.0 })
    };
    for axis in s["ros_exp"].as_array().unwrap() {
        let name = axis["axis"].as_str().unwrap();
        let ros = column(&csv, &format!("ros_exp_{name}"));
        let states = axis["by_rotor_state"].as_array().unwrap();
        assert_eq!(states.len(), 2);
        for (state, flag) in states.iter().zip([0.0, 1.0]) {
            let k: Vec<usize> = (0..n).filter(|&k| mpog[k] == flag).collect();
            let total: f64 = k.iter().map(|&i| w(i)).sum();
            let min = k.iter().map(|&i| ros[i]).fold(f64::INFINITY, f64::min);
            let mean = k.iter().map(|&i| ros[i] * w(i)).sum::<f64>() / total;
            let below = |x: f64| {
                k.iter()
                    .filter(|&&i| ros[i] < x)
                    .map(|&i| w(i))
                    .sum::<f64>()
                    / total
            };
            let close = |key: &str, v: f64| (state[key].as_f64().unwrap() - v).abs() <= 1e-12;
            assert_eq!(state["samples"].as_u64(), Some(k.len() as u64));
            assert!(close("min", min) && close("mean", mean), "{name} {state}");
            assert!(
                close("time_below_0_1", below(0.1)) && close("time_below_0", below(0.0)),
                "{state}"
            );
        }
        assert_eq!(states[1]["rotors"], "mpog");
        assert!(
            states[1]["min"].as_f64() < states[0]["min"].as_f64(),
            "{name}: {states:?}"
        );
    }
}

/// ROS_mod with the fitted constant updraft uses that angle, not the anemometer's vertical wind: with the record's
/// `w_m_s` zeroed the fitted angle (from the loads' lift and the horizontal wind) and that ROS_mod are unchanged,
/// while the ROS_mod of the measured updraft moves.
#[test]
fn ros_mod_with_the_fitted_updraft_ignores_the_measured_one() {
    let summary = |d: &tempfile::TempDir| -> serde_json::Value {
        serde_json::from_str(
            &std::fs::read_to_string(d.path().join("out/trial_summary.json")).unwrap(),
        )
        .unwrap()
    };
    let (code, e, plain) = edited(|_| {});
    assert_eq!(code, 0, "{e}");
    let (code, e, still) = edited(|d| rewrite_column(d, "wind.csv", 3, &|_| 0.0));
    assert_eq!(code, 0, "{e}");
    let (a, b) = (summary(&plain), summary(&still));
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * x.abs().max(1.0);
    assert!(close(
        a["updraft_deg"].as_f64().unwrap(),
        b["updraft_deg"].as_f64().unwrap()
    ));
    for (x, y) in a["ros_exp"]
        .as_array()
        .unwrap()
        .iter()
        .zip(b["ros_exp"].as_array().unwrap())
    {
        assert!(
            same(&x["fitted_updraft"], &y["fitted_updraft"], &close),
            "{x}\n{y}"
        );
        assert!(x["fitted_updraft"]["mod_mean"].is_number());
    }
    let moved = |axis: usize| {
        let m = |s: &serde_json::Value| s["ros_exp"][axis]["mod_mean"].as_f64().unwrap();
        (m(&a) - m(&b)).abs()
    };
    assert!(
        (0..3).any(|k| moved(k) > 1e-4),
        "{} {} {}",
        moved(0),
        moved(1),
        moved(2)
    );
}
