//! `helistab trial` on the shipped synthetic trial (made by our simulation; `cargo run --release --example
//! synthetic_trial`), whose records are written as real instruments write them (load cells with tares and scales,
//! an MRU in marine axes reading acceleration with a mounting misalignment and attitude channels, an anemometer in
//! knots crossing north, excluded periods) and whose truth is known: the analysis must recover it within
//! tolerances derived from the injected noise. And the trial's bad input, its declared conventions against the
//! same records rewritten in helistab's own, and the diagnostics that must flag a misread record.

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

fn truth() -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(dir().join("truth.json")).unwrap()).unwrap()
}

fn summary(d: &tempfile::TempDir) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(d.path().join("out/trial_summary.json")).unwrap())
        .unwrap()
}

fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// The tolerances are four standard errors of each estimate from the noise the generator injected (truth.json),
/// propagated through the estimator as for independent samples; the expected values are what the method returns on
/// noise-free records (the least-squares mass of the simulated loads with the undeclared +50 N, which also sees the
/// fuselage's vertical drag as weight; the lift m̂·a_z − ΣF those loads give).
#[test]
fn the_synthetic_trial_gives_back_its_truth() {
    let (code, e, out) = edited(|_| {});
    assert_eq!(code, 0, "{e}");
    let s = summary(&out);
    let truth = truth();
    let noise = &truth["noise"];
    let g = 9.80665;
    // The sum of three cells' noise; the MRU's deck-normal channel with its rates' share through α × r (the rates
    // differenced over 0.1 s at 2 m: √2·σ_rate/0.1·2).
    let sigma_fzt = num(&noise["load_n"]) * 3f64.sqrt();
    let sigma_az = num(&noise["mru_linear_m_s2"])
        .hypot(2f64.sqrt() * num(&noise["mru_rate_deg_s"]).to_radians() / 0.1 * 2.0);
    let (n_still, n_mpog) = (num(&s["mass_fit"]["samples"]), num(&s["lift"]["samples"]));
    // The MRU at 20 Hz, the loads at 48 Hz: the MRU's noise averages over 20/48 as many samples.
    let (mru_still, mru_mpog) = (n_still * 20.0 / 48.0, n_mpog * 20.0 / 48.0);
    let mass_truth = num(&truth["mass_kg"]);
    let sigma_mass =
        (sigma_fzt / (g * n_still.sqrt())).hypot(mass_truth * sigma_az / (g * mru_still.sqrt()));
    let mass = num(&s["mass_fit"]["mass_kg"]);
    let expected = num(&truth["mass_fit_expected_kg"]);
    assert!(
        (mass - expected).abs() < 4.0 * sigma_mass,
        "mass {mass} against {expected} ± {}",
        4.0 * sigma_mass
    );
    // The bootstrap's standard error cannot be below what the load noise alone gives.
    let se = num(&s["mass_fit"]["std_error_kg"]);
    assert!(se > 0.8 * sigma_fzt / (g * n_still.sqrt()), "mass SE {se}");
    let sigma_lift = (sigma_fzt / n_mpog.sqrt())
        .hypot(g * sigma_mass)
        .hypot(mass_truth * sigma_az / mru_mpog.sqrt());
    let lift = num(&s["lift"]["mean_n"]);
    let lift_truth = num(&truth["lift_expected_n"]);
    assert!(
        (lift - lift_truth).abs() < 4.0 * sigma_lift,
        "lift {lift} against {lift_truth} ± {}",
        4.0 * sigma_lift
    );
    // The mean wind: the anemometer's noise over its 10 Hz samples.
    let sigma_u = num(&noise["wind_m_s"]) / (n_mpog * 10.0 / 48.0).sqrt();
    let u = num(&s["mpog_wind_m_s"]);
    let u_truth = num(&truth["mpog_wind_m_s"]);
    assert!(
        (u - u_truth).abs() < 4.0 * sigma_u,
        "wind {u} against {u_truth} ± {}",
        4.0 * sigma_u
    );
    // The updraft: the lift's and the wind's errors as a lift error (L ∝ U² about the mean), through the lift
    // model's slope in θ_u.
    let aero = helistab_models::HelicopterModel::load(
        &dir().join("../../helicopters/s76.urdf"),
        Some(&dir().join("../../helicopters/s76.toml")),
    )
    .unwrap()
    .aero
    .unwrap();
    let sigma_l = sigma_lift.hypot(2.0 * lift_truth * sigma_u / u_truth);
    let beta = num(&s["mpog_wind_beta_deg"]).to_radians();
    let theta = |l: f64| {
        helistab::trial::analysis::updraft_for_lift(&aero, u, beta, l)
            .unwrap()
            .to_degrees()
    };
    let tol = (theta(lift_truth + 4.0 * sigma_l) - theta(lift_truth)).abs();
    let updraft = num(&s["updraft_deg"]);
    let updraft_truth = num(&truth["updraft_expected_deg"]);
    assert!(
        (updraft - updraft_truth).abs() < tol,
        "updraft {updraft}° against {updraft_truth}° ± {tol}"
    );
    // The excluded periods (off the deck, the run-up) are left out: every load sample of the span inside them.
    let loads = std::fs::read_to_string(dir().join("loads.csv")).unwrap();
    let span = [num(&s["span_s"][0]), num(&s["span_s"][1])];
    let inside = |r: &serde_json::Value, t: f64| t >= num(&r[0]) && t < num(&r[1]);
    let excluded = column(&loads, "Time")
        .into_iter()
        .filter(|&t| t >= span[0] && t <= span[1])
        .filter(|&t| inside(&truth["airborne_s"], t) || inside(&truth["run_up_s"], t))
        .count();
    assert_eq!(s["samples_excluded"].as_u64(), Some(excluded as u64));
    // Off the deck, each cell reads its zero-load reading: the declared tare, plus the undeclared bias on P.
    let zero = s["zero_load_readings"].as_array().unwrap();
    assert_eq!(zero.len(), 3, "{zero:?}");
    for (k, z) in zero.iter().enumerate() {
        let n = num(&z["samples"]);
        let (load, bias) = (num(&z["load_mean_n"]), num(&truth["undeclared_bias_n"][k]));
        assert!(
            (load - bias).abs() < 4.0 * num(&noise["load_n"]) / n.sqrt(),
            "{z}: against the bias {bias} N"
        );
        // The run spans the off-deck period: from the span's first samples to the last sample before 10 s.
        assert!(
            num(&z["start_s"]) < 1.0 && (num(&z["end_s"]) - 10.0).abs() < 0.1,
            "{z}"
        );
    }
    assert_eq!(s["alignment"]["warnings"], serde_json::json!([]));
    // The accelerometers and the attitude, both read through the declared axes and mounting, agree: over the record
    // the deck's mean acceleration is nearly nil, so their mean difference is a small tilt (measured −0.031° of
    // roll: the mean centripetal acceleration of a deck 100 m from the centre of motion, ω²·r ≈ 0.005 m/s²; an axis
    // or sign misread by the attitude handling would be whole degrees).
    let tilt = &s["alignment"]["mru_attitude"]["accelerometer_tilt_deg"];
    assert!(
        num(&tilt[0]).abs() < 0.05 && num(&tilt[1]).abs() < 0.05,
        "{tilt}"
    );
    assert!((num(&s["alignment"]["mru_time_offset_best_s"]) - 0.35).abs() < 0.015);
    // ROS_exp against the simulation's ROS at the same load samples (align on time; ROS_exp is a 1 s average within
    // each interval, so compare away from the interval ends).
    let exp = std::fs::read_to_string(out.path().join("out/trial.csv")).unwrap();
    let tru = std::fs::read_to_string(dir().join("truth_ros.csv")).unwrap();
    let (t_exp, t_tru) = (column(&exp, "t_s"), column(&tru, "time_s"));
    let mut worst: f64 = 0.0;
    for axis in ["NS", "NP", "PS"] {
        let e = column(&exp, &format!("ros_exp_{axis}"));
        let t = moving_average(&column(&tru, &format!("ros_{axis}")), 49);
        for (j, a) in e.iter().enumerate() {
            let time = t_exp[j];
            let away = [10.0, 130.0, 150.0, 270.0]
                .iter()
                .all(|b| (time - b).abs() > 1.0);
            if away {
                let k = t_tru.iter().position(|x| (x - time).abs() < 1e-6).unwrap();
                worst = worst.max((a - t[k]).abs());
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
        let (still, turning) = (gap(0.0, 11.0, 129.0), gap(1.0, 151.0, 269.0));
        assert!(
            still < 0.01,
            "{axis}: stationary |ROS_mod − ROS_exp| up to {still}"
        );
        assert!(
            turning > 3.0 * still,
            "{axis}: MPOG {turning} vs stationary {still}"
        );
    }
    // The lateral force (section 7.1.5). Stationary, FLAT_exp − FLAT_mod is the load cells' undeclared +50 N on P
    // seen through the roll balance, −50·LY/CGZ; at MPOG it grows by the unmodelled lateral cyclic's
    // F_CY·z_hub/CGZ (truth.json): the paper's Figs. 12–13 with a known cause. The 1 s averages of the residual
    // scatter by the load noise, 50 N·√2·LY/CGZ/√48 ≈ 8 N, and the model's inputs (about 20 N measured): 15 N bounds
    // both means.
    let model = helistab_models::load_urdf(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/helicopters/s76.urdf"),
    )
    .unwrap();
    let (ly, cgz) = (model.geometry().ly(), model.geometry().cgz());
    let lateral = s["lateral"].as_array().unwrap();
    let residual = |i: usize| num(&lateral[i]["residual_mean_n"]);
    let bias = -50.0 * ly / cgz;
    assert!(
        (residual(0) - bias).abs() < 15.0,
        "stationary residual {} vs the bias's {bias}",
        residual(0)
    );
    let side = num(&truth["mpog_side_force_equivalent_n"]);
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
        num(&s["ros_exp"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["axis"] == axis)
            .unwrap()["mod_minus_exp_mean"])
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
    // A load of −12 kN on line 3 (a little below zero is a tared cell's noise on an unloaded wheel).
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
    let (code, e) = broken(edit_line(2, "-12000.5"));
    assert!(
        code == 2
            && e.contains("loads.csv")
            && e.contains("line 3")
            && e.contains("PortCell")
            && e.contains("-12000.5"),
        "{e}"
    );
    let (code, e) = broken(edit_line(1, "NaN"));
    assert!(
        code == 2 && e.contains("loads.csv") && e.contains("line 3") && e.contains("NoseCell"),
        "{e}"
    );
    // A missing column.
    let (code, e) = broken(|d| {
        let text = std::fs::read_to_string(d.join("wind.csv"))
            .unwrap()
            .replacen("WindVert_kn", "vertical", 1);
        std::fs::write(d.join("wind.csv"), text).unwrap();
    });
    assert!(
        code == 2 && e.contains("wind.csv") && e.contains("WindVert_kn") && e.contains("missing"),
        "{e}"
    );
    // Half an attitude: roll without pitch gives no gravity, and is named rather than ignored.
    let (code, e) = broken(|d| {
        let text = std::fs::read_to_string(d.join("mru.csv"))
            .unwrap()
            .replacen("Pitch", "Tilt", 1);
        std::fs::write(d.join("mru.csv"), text).unwrap();
    });
    assert!(
        code == 2 && e.contains("mru.csv") && e.contains("line 1") && e.contains("Pitch"),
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

/// A relation between keys is named at the key that breaks it, on its own line: an interval's end before its
/// start is `interval[0].end_s` at the end's line, not the `[[interval]]` header's.
#[test]
fn an_interval_ending_before_it_starts_is_named_at_its_end() {
    let text = std::fs::read_to_string(dir().join("trial.toml")).unwrap();
    let line = 1 + text.lines().position(|l| l.starts_with("end_s")).unwrap();
    let end = text.lines().nth(line - 1).unwrap().to_string();
    let (code, e) = broken(|d| edit_toml(d, &|t| t.replacen(&end, "end_s = -1.0", 1)));
    assert!(
        code == 2 && e.contains(&format!("line {line}: key `interval[0].end_s`")),
        "{e}"
    );
}

/// The trial file of `d` rewritten by `f`.
fn edit_toml(d: &Path, f: &dyn Fn(String) -> String) {
    let t = std::fs::read_to_string(d.join("trial.toml")).unwrap();
    std::fs::write(d.join("trial.toml"), f(t)).unwrap();
}

/// The trial file's intervals replaced by `intervals` (TOML), with `extra` before them.
fn with_intervals(d: &Path, extra: &str, intervals: &str) {
    edit_toml(d, &|t| {
        let (head, _) = t.split_once("[[interval]]").unwrap();
        format!("{head}{extra}{intervals}")
    });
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

/// The synthetic trial's wind comes from the bow and is written 0–360°, so it crosses north at every sign change
/// of the direction (58 times). Written signed instead (−4° to +3.6°) it crosses nothing: each sample is turned into a
/// velocity before it is interpolated, so the analysis must give the same trial.csv and the same summary but for
/// the format it names. A declared format that the record breaks is an error at the cell.
#[test]
fn a_direction_written_0_360_across_north_gives_the_same_analysis_as_signed() {
    let (code, e, wrapped) = edited(|_| {});
    assert_eq!(code, 0, "{e}");
    let crossings = {
        let wind = std::fs::read_to_string(dir().join("wind.csv")).unwrap();
        let from = column(&wind, "WindDir");
        from.windows(2)
            .filter(|w| (w[1] - w[0]).abs() > 180.0)
            .count()
    };
    assert!(crossings > 10, "{crossings} crossings of north");
    let (code, e, signed) = edited(|d| {
        rewrite_column(d, "wind.csv", 2, &|x: f64| {
            if x > 180.0 {
                x - 360.0
            } else {
                x
            }
        });
        edit_toml(d, &|t| t.replacen("direction_format = \"0_360\"\n", "", 1));
    });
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
    let (mut a, mut b) = (summary(&signed), summary(&wrapped));
    assert_eq!(a["anemometer_direction_format"], "signed");
    assert_eq!(b["anemometer_direction_format"], "0_360");
    for s in [&mut a, &mut b] {
        s.as_object_mut()
            .unwrap()
            .remove("anemometer_direction_format");
    }
    assert!(same(&a, &b, &close), "{a}\n{b}");
    // Declared signed but written 0–360: the first direction past 180° is named.
    let (code, e) = broken(|d| {
        edit_toml(d, &|t| {
            t.replacen(
                "direction_format = \"0_360\"",
                "direction_format = \"signed\"",
                1,
            )
        })
    });
    assert!(
        code == 2 && e.contains("wind.csv") && e.contains("WindDir") && e.contains("signed"),
        "{e}"
    );
}

/// With no rotors-stationary sample there is no mass to fit: the trial must declare it (`[loading] mass_kg`),
/// which the summary then says it used; it is never silently the URDF's. A declared CoG (`[loading] cg_body_m`)
/// is the one the analysis uses: the URDF's own gives the same results, another changes them.
#[test]
fn the_trials_loading_is_fitted_declared_or_an_error_never_the_urdfs() {
    let all_mpog = |d: &Path, extra: &str| {
        with_intervals(
            d,
            extra,
            "[[interval]]\nstart_s = -1e6\nend_s = 1e6\nstate = \"mpog\"\n",
        )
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
                "[[interval]]",
                &format!(
                    "[loading]\ncg_body_m = [{}, {}, {}]\n\n[[interval]]",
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

/// Every row of CSV `file` in `d` rewritten by `f` (its numbers in, the new row's out), under `header`.
/// `file`'s rows rewritten by `f` under `header`: the file's own header keeps the trial file's `columns` mapping
/// of that record; another (helistab's own channel headers) drops it.
fn rewrite_rows(d: &Path, file: &str, header: &str, f: &dyn Fn(&[f64]) -> Vec<f64>) {
    let own = std::fs::read_to_string(d.join(file)).unwrap();
    let keep = own.lines().next() == Some(header);
    edit_toml(d, &|t| {
        if keep {
            return t;
        }
        let mut out = String::new();
        let mut after_file = false;
        for l in t.lines() {
            if !(after_file && l.starts_with("columns =")) {
                out += l;
                out += "\n";
            }
            after_file = l == format!("file = \"{file}\"");
        }
        out
    });
    let text = std::fs::read_to_string(d.join(file)).unwrap();
    let mut out = vec![header.to_string()];
    for l in text.lines().skip(1) {
        let v: Vec<f64> = l.split(',').map(|c| c.parse().unwrap()).collect();
        out.push(
            f(&v)
                .iter()
                .map(|x| format!("{x}"))
                .collect::<Vec<_>>()
                .join(","),
        );
    }
    std::fs::write(d.join(file), out.join("\n") + "\n").unwrap();
}

/// The unit's misalignment as a rotation of the deck ← unit, built from the documented senses (roll > 0 starboard
/// down: −φ about x aft; pitch > 0 bow up: +θ about y starboard; yaw > 0 bow to starboard: −ψ about z up), applied
/// yaw · pitch · roll.
fn deck_from_unit(roll_pitch_yaw_deg: [f64; 3]) -> nalgebra::Rotation3<f64> {
    use nalgebra::{Rotation3, Vector3};
    let [r, p, y] = roll_pitch_yaw_deg.map(f64::to_radians);
    Rotation3::from_axis_angle(&Vector3::z_axis(), -y)
        * Rotation3::from_axis_angle(&Vector3::y_axis(), p)
        * Rotation3::from_axis_angle(&Vector3::x_axis(), -r)
}

/// The records rewritten in helistab's own conventions — loads in newtons, the MRU's specific force g − a and its
/// rates in deck axes (x aft, y starboard, z up) with the mounting taken out, the wind in m/s and signed — and
/// every declaration taken out of the trial file: the analysis must be the same to rounding. The attitude
/// channels go (they only feed the attitude check), as do the raw zero-load readings, which are in the file's unit.
#[test]
fn declared_instrument_conventions_give_the_analysis_of_the_records_in_helistabs_own() {
    let text = std::fs::read_to_string(dir().join("trial.toml")).unwrap();
    let table: toml::Value = toml::from_str(&text).unwrap();
    let array = |v: &toml::Value| -> [f64; 3] {
        let a = v.as_array().unwrap();
        [0, 1, 2].map(|k| {
            a[k].as_float()
                .or(a[k].as_integer().map(|i| i as f64))
                .unwrap()
        })
    };
    let (tare, scale) = (
        array(&table["loads"]["tare"]),
        array(&table["loads"]["scale"]),
    );
    let r = deck_from_unit(array(&table["mru"]["misalignment_deg"]));
    let (code, e, declared) = edited(|_| {});
    assert_eq!(code, 0, "{e}");
    let (code, e, plain) = edited(|d| {
        rewrite_rows(d, "loads.csv", "time_s,load_N_n,load_P_n,load_S_n", &|v| {
            vec![
                v[0],
                (v[1] - tare[0]) * scale[0],
                (v[2] - tare[1]) * scale[1],
                (v[3] - tare[2]) * scale[2],
            ]
        });
        rewrite_rows(
            d,
            "mru.csv",
            "time_s,f_x_m_s2,f_y_m_s2,f_z_m_s2,p_deg_s,q_deg_s,r_deg_s",
            &|v| {
                // Marine axes to x aft, y starboard, z up (a half turn about y), then the mounting; the
                // accelerometer's a − g negated.
                let to_deck = |x: f64, y: f64, z: f64| r * nalgebra::Vector3::new(-x, y, -z);
                let f = -to_deck(v[1], v[2], v[3]);
                let w = to_deck(v[4], v[5], v[6]);
                vec![v[0], f.x, f.y, f.z, w.x, w.y, w.z]
            },
        );
        let knots = 1852.0 / 3600.0;
        rewrite_rows(d, "wind.csv", "time_s,speed_m_s,from_deg,w_m_s", &|v| {
            let from = if v[2] > 180.0 { v[2] - 360.0 } else { v[2] };
            vec![v[0], v[1] * knots, from, v[3] * knots]
        });
        edit_toml(d, &|t| {
            t.lines()
                .filter(|l| {
                    ![
                        "columns",
                        "tare",
                        "scale",
                        "axes",
                        "linear",
                        "misalignment_deg",
                        "speed_unit",
                        "direction_format",
                    ]
                    .iter()
                    .any(|k| l.starts_with(&format!("{k} =")))
                })
                .map(|l| format!("{l}\n"))
                .collect::<String>()
                // The lever arm in the MRU's marine axes, as declared, is (−x, y, −z) of the deck's.
                .replace("lever_arm_m = [-2, 0, -1]", "lever_arm_deck_m = [2, 0, 1]")
        });
    });
    assert_eq!(code, 0, "{e}");
    let (mut a, mut b) = (summary(&declared), summary(&plain));
    assert!(a["alignment"]["mru_attitude"].is_object() && b["alignment"]["mru_attitude"].is_null());
    for s in [&mut a, &mut b] {
        s.as_object_mut()
            .unwrap()
            .remove("anemometer_direction_format");
        s["alignment"]
            .as_object_mut()
            .unwrap()
            .remove("mru_attitude");
        for z in s["zero_load_readings"].as_array_mut().unwrap() {
            let z = z.as_object_mut().unwrap();
            z.remove("reading_mean");
            z.remove("reading_std");
        }
    }
    // Each rewritten cell carries the rounding of its conversion (an ulp or so); the fits and averages over 10⁴
    // samples keep it far inside 1e-7 of each result.
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-7 * x.abs().max(1.0);
    assert!(same(&a, &b, &close), "{a}\n{b}");
    // Undeclared, the same records are misread, and the analysis says where. The MRU in marine axes read as
    // helistab's: its z is down, so gravity points up, an error at the first row.
    let (code, e) = broken(|d| {
        edit_toml(d, &|t| {
            t.replacen("axes = \"x_fwd_y_stbd_z_down\"\n", "", 1)
        })
    });
    assert!(
        code == 2 && e.contains("mru.csv") && e.contains("line 2") && e.contains("AccZ"),
        "{e}"
    );
    // The mounting left out: the accelerometers' 0.4° of roll on the deck is a lateral specific force of
    // g·sin 0.4°, which with the rotors stationary the lateral residual shows and the analysis flags.
    let (code, e, unmounted) = edited(|d| {
        edit_toml(d, &|t| {
            t.replacen("misalignment_deg = [0.4, -0.6, 1.5]\n", "", 1)
        })
    });
    assert_eq!(code, 0, "{e}");
    let s = summary(&unmounted);
    let moved = num(&s["lateral"][0]["residual_mean_n"]) - num(&a["lateral"][0]["residual_mean_n"]);
    // Measured −363 N, the m·g·sin 0.4° = 363 N of the roll; 200 N is past any load cell's offset seen through
    // the roll balance (the undeclared 50 N gives 37 N).
    assert!(
        moved.abs() > 200.0,
        "the stationary lateral residual moved by {moved} N"
    );
    let warnings = s["alignment"]["warnings"].to_string();
    assert!(
        warnings.contains("misalignment_deg") && e.contains("warning:"),
        "{warnings}"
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
    // Neighbours count within an interval: not across an excluded period (a gap in time) or a change of state.
    let joined = |a: usize, b: usize| mpog[a] == mpog[b] && t[b] - t[a] < 0.03;
    let w = |k: usize| {
        0.5 * (if k > 0 && joined(k - 1, k) {
            t[k] - t[k - 1]
        } else {
            0.0
        } + if k + 1 < n && joined(k, k + 1) {
            t[k + 1] - t[k]
        } else {
            0.0
        })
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

/// Samples outside every declared interval are left out, never counted as rotors-stationary: dropping the two
/// `exclude` intervals changes nothing. Declaring the run-up stationary instead puts its rising lift into the mass
/// fit, which moves the mass by far more than its standard error. Intervals that overlap, none at all, and the
/// earlier `[[mpog]]` form are errors that say what to write.
#[test]
fn samples_outside_every_interval_are_left_out_never_counted_as_stationary() {
    let truth = truth();
    let (a, b) = (num(&truth["run_up_s"][0]), num(&truth["run_up_s"][1]));
    let (code, e, plain) = edited(|_| {});
    assert_eq!(code, 0, "{e}");
    let interval = |start: f64, end: f64, state: &str| {
        format!("[[interval]]\nstart_s = {start}\nend_s = {end}\nstate = \"{state}\"\n")
    };
    let (code, e, undeclared) = edited(|d| {
        let kept = interval(10.0, a, "stationary") + &interval(b, 270.0, "mpog");
        with_intervals(d, "", &kept)
    });
    assert_eq!(code, 0, "{e}");
    assert_eq!(summary(&plain), summary(&undeclared));
    let (code, e, run_up_counted) = edited(|d| {
        let all = interval(10.0, b, "stationary") + &interval(b, 270.0, "mpog");
        with_intervals(d, "", &all)
    });
    assert_eq!(code, 0, "{e}");
    let (m0, m1) = (
        num(&summary(&plain)["mass_fit"]["mass_kg"]),
        num(&summary(&run_up_counted)["mass_fit"]["mass_kg"]),
    );
    let se = num(&summary(&plain)["mass_fit"]["std_error_kg"]);
    // Measured 5312.4 → 5265.5 kg, 338 standard errors: the run-up's lift, rising to 9.6 kN, read as lost weight.
    assert!((m1 - m0).abs() > 20.0 * se, "{m0} → {m1} kg (SE {se})");
    let (code, e) = broken(|d| {
        let overlapping = interval(10.0, 140.0, "stationary") + &interval(130.0, 270.0, "mpog");
        with_intervals(d, "", &overlapping)
    });
    assert!(
        code == 2 && e.contains("interval[1].start_s") && e.contains("overlaps interval[0]"),
        "{e}"
    );
    let (code, e) = broken(|d| with_intervals(d, "", ""));
    assert!(code == 2 && e.contains("no [[interval]]"), "{e}");
    let (code, e) = broken(|d| with_intervals(d, "", "[[mpog]]\nstart_s = 150.0\nend_s = 270.0\n"));
    assert!(
        code == 2 && e.contains("`mpog`") && e.contains("[[interval]]"),
        "{e}"
    );
}

/// The MRU's clock offset written with the wrong sign (−0.35 s for +0.35 s) puts a_z 0.7 s out of step with the
/// loads: the mass fit's residual grows to many times the load cells' noise, and the offset that minimises it is
/// the true one; both are warnings in the summary and on stderr, where the right offset gives none.
#[test]
fn an_mru_clock_offset_of_the_wrong_sign_is_flagged_with_the_offset_that_fits() {
    let (code, e, flipped) = edited(|d| {
        edit_toml(d, &|t| {
            t.replacen("time_offset_s = 0.35", "time_offset_s = -0.35", 1)
        })
    });
    assert_eq!(code, 0, "{e}");
    let a = &summary(&flipped)["alignment"];
    // Measured 10.6 (915 N against 86 N); right, 1.17. 5 and 1.5 sit well apart from both and from the warning's 2.
    assert!(num(&a["residual_to_noise"]) > 5.0, "{a}");
    assert!(
        (num(&a["mru_time_offset_best_s"]) - 0.35).abs() < 0.015,
        "{a}"
    );
    let warnings = a["warnings"].to_string();
    assert!(
        warnings.contains("times the load cells' noise") && warnings.contains("0.35 s"),
        "{warnings}"
    );
    assert_eq!(e.matches("warning:").count(), 2, "{e}");
    let (_, e, plain) = edited(|_| {});
    let p = &summary(&plain)["alignment"];
    assert!(
        num(&p["residual_to_noise"]) < 1.5 && !e.contains("warning"),
        "{p}\n{e}"
    );
}

/// A true-wind anemometer (speed over ground, from north) with the ship's velocity and heading declared gives the
/// analysis of the relative record it was made from: here the relative record turned true with the bow at 250° and
/// the ship making 4 m/s on a course of 200°. A true wind without the ship's velocity, or a declared heading beside
/// the MRU's heading channel, is an error.
#[test]
fn a_true_wind_anemometer_with_the_ships_velocity_gives_the_relative_analysis() {
    let (psi, v, chi) = (250f64.to_radians(), 4.0, 200f64.to_radians());
    let drop_heading = |d: &Path| {
        let header = "time_s,f_x_m_s2,f_y_m_s2,f_z_m_s2,p_deg_s,q_deg_s,r_deg_s,roll_deg,pitch_deg";
        rewrite_rows(d, "mru.csv", header, &|row| row[..9].to_vec());
    };
    let (code, e, relative) = edited(|d| {
        drop_heading(d);
        edit_toml(d, &|t| {
            t + "\n[ship]\nheading_deg = 250.0\nspeed_m_s = 4.0\ncourse_deg = 200.0\n"
        });
    });
    assert_eq!(code, 0, "{e}");
    let (code, e, true_wind) = edited(|d| {
        drop_heading(d);
        rewrite_rows(
            d,
            "wind.csv",
            "Time,WindSpeed_kn,WindDir,WindVert_kn",
            &|row| {
                let (u, from) = (row[1], row[2].to_radians());
                // Relative to the ship, forward and starboard (blowing from the bow is blowing aft), plus the ship's
                // velocity there (in knots, the record's unit); then north and east.
                let knots = 3600.0 / 1852.0;
                let (f, s) = (
                    -u * from.cos() + v * knots * (chi - psi).cos(),
                    -u * from.sin() + v * knots * (chi - psi).sin(),
                );
                let (n, e) = (f * psi.cos() - s * psi.sin(), f * psi.sin() + s * psi.cos());
                vec![
                    row[0],
                    n.hypot(e),
                    (-e).atan2(-n).to_degrees().rem_euclid(360.0),
                    row[3],
                ]
            },
        );
        edit_toml(d, &|t| {
            t.replacen("reference = \"relative\"", "reference = \"true\"", 1)
                + "\n[ship]\nheading_deg = 250.0\nspeed_m_s = 4.0\ncourse_deg = 200.0\n"
        });
    });
    assert_eq!(code, 0, "{e}");
    let (mut a, mut b) = (summary(&relative), summary(&true_wind));
    assert_eq!(
        (
            a["anemometer_reference"].as_str(),
            b["anemometer_reference"].as_str()
        ),
        (Some("relative"), Some("true"))
    );
    for s in [&mut a, &mut b] {
        for k in ["anemometer_reference", "anemometer_direction_format"] {
            s.as_object_mut().unwrap().remove(k);
        }
    }
    // The true record is the relative one turned through exact trigonometry and written at full precision: what
    // differs is rounding, an ulp per cell, far inside 1e-7 of each result.
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-7 * x.abs().max(1.0);
    assert!(same(&a, &b, &close), "{a}\n{b}");
    let (code, e) = broken(|d| {
        edit_toml(d, &|t| {
            t.replacen("reference = \"relative\"", "reference = \"true\"", 1)
        })
    });
    assert!(
        code == 2 && e.contains("anemometer.reference") && e.contains("speed_m_s"),
        "{e}"
    );
    let (code, e) = broken(|d| edit_toml(d, &|t| t + "\n[ship]\nheading_deg = 250.0\n"));
    assert!(
        code == 2 && e.contains("ship.heading_deg") && e.contains("heading_deg channel"),
        "{e}"
    );
}

/// With the anemometer's height declared, the horizontal wind is carried to the CoG's height by the Frøya mean
/// profile U(z) = U₀·(1 + C·ln(z/10)), C = 0.0573·√(1 + 0.148·U₀), U₀ fitted to the record's mean speed at the
/// anemometer (solved here by bisection): the factor is the profile's ratio, and the mean MPOG wind moves by it
/// (to the deck's rotation between the two points, which it does not scale).
#[test]
fn a_declared_anemometer_height_carries_the_wind_by_the_froya_profile() {
    let (z_a, z_g) = (30.0, 25.0);
    let (code, e, plain) = edited(|_| {});
    assert_eq!(code, 0, "{e}");
    let (code, e, high) = edited(|d| {
        edit_toml(d, &|t| {
            t.replacen("profile = \"uniform\"\n", "height_m = 30.0\n", 1)
        })
    });
    assert_eq!(code, 0, "{e}");
    let wind = std::fs::read_to_string(dir().join("wind.csv")).unwrap();
    let speeds = column(&wind, "WindSpeed_kn");
    let mean = speeds.iter().sum::<f64>() / speeds.len() as f64 * 1852.0 / 3600.0;
    let profile =
        |u0: f64, z: f64| u0 * (1.0 + 0.0573 * (1.0 + 0.148 * u0).sqrt() * (z / 10.0f64).ln());
    let (mut lo, mut hi) = (0.0, 100.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if profile(mid, z_a) > mean {
            hi = mid
        } else {
            lo = mid
        }
    }
    let factor = profile(lo, z_g) / mean;
    let s = summary(&high);
    assert!(
        (num(&s["anemometer_height_factor"]) - factor).abs() < 1e-9,
        "{} against {factor}",
        s["anemometer_height_factor"]
    );
    assert!(factor < 0.99, "{factor}");
    let ratio = num(&s["mpog_wind_m_s"]) / num(&summary(&plain)["mpog_wind_m_s"]);
    // Measured equal to 1e-6: the deck's rotation term ω × r, which the factor does not scale, averages to nearly
    // nothing over the MPOG samples; 1e-4 of the ratio is 1 mm/s of the 10 m/s mean.
    assert!((ratio - factor).abs() < 1e-4, "{ratio} against {factor}");
    let (code, e) = broken(|d| {
        edit_toml(d, &|t| {
            t.replacen("profile = \"uniform\"\n", "height_m = 3.0\n", 1)
        })
    });
    assert!(
        code == 2 && e.contains("anemometer.height_m") && e.contains("above the sea"),
        "{e}"
    );
}

/// An MRU whose linear channel is the kinematic acceleration (gravity taken out, 0 at rest) takes gravity from its
/// attitude channels: the synthetic record's accelerometer readings a − g turned into a by adding gravity in the
/// unit's marine axes, g·(−sin θ, sin φ·cos θ, cos φ·cos θ) from its own roll φ and pitch θ, give the analysis of the
/// accelerometer record to rounding: the analysis takes off the gravity of the same (noisy) attitude, through its
/// own rotations and the mounting, so the marine formula checks them. Without the attitude channels it is an error
/// naming `mru.linear`.
#[test]
fn a_kinematic_acceleration_channel_takes_its_gravity_from_the_attitude() {
    let g = 9.80665;
    let header =
        "time_s,f_x_m_s2,f_y_m_s2,f_z_m_s2,p_deg_s,q_deg_s,r_deg_s,roll_deg,pitch_deg,heading_deg";
    let to_kinematic = |d: &Path| {
        rewrite_rows(d, "mru.csv", header, &|v| {
            let (phi, theta) = (v[7].to_radians(), v[8].to_radians());
            let gravity = [
                -theta.sin(),
                phi.sin() * theta.cos(),
                phi.cos() * theta.cos(),
            ]
            .map(|c| g * c);
            let mut row = v.to_vec();
            for k in 0..3 {
                row[1 + k] += gravity[k];
            }
            row
        });
        edit_toml(d, &|t| {
            t.replacen(
                "linear = \"accelerometer\"",
                "linear = \"kinematic_acceleration\"",
                1,
            )
        });
    };
    let (code, e, accelerometer) = edited(|_| {});
    assert_eq!(code, 0, "{e}");
    let (code, e, kinematic) = edited(to_kinematic);
    assert_eq!(code, 0, "{e}");
    let (a, b) = (summary(&accelerometer), summary(&kinematic));
    assert!(
        b["alignment"]["mru_attitude"].is_null(),
        "no check of the attitude against itself"
    );
    let (mut a, mut b) = (a, b);
    for s in [&mut a, &mut b] {
        s["alignment"]
            .as_object_mut()
            .unwrap()
            .remove("mru_attitude");
    }
    // Each rewritten cell carries the rounding of its conversion (an ulp or so); the fits and averages over 10⁴
    // samples keep it far inside 1e-7 of each result (measured: the mass within 5e-5 kg, the ROS means within 3e-16).
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-7 * x.abs().max(1.0);
    assert!(same(&a, &b, &close), "{a}\n{b}");
    let (code, e) = broken(|d| {
        to_kinematic(d);
        rewrite_rows(
            d,
            "mru.csv",
            "time_s,f_x_m_s2,f_y_m_s2,f_z_m_s2,p_deg_s,q_deg_s,r_deg_s",
            &|v| v[..7].to_vec(),
        );
    });
    assert!(
        code == 2 && e.contains("mru.linear") && e.contains("roll_deg"),
        "{e}"
    );
}

/// The accelerometers checked against the attitude: the synthetic record's accelerometer columns turned by 1° of
/// roll (starboard down, +1° about the marine x forward), then by 1° of pitch (bow up, +1° about y starboard), as if
/// they sat so on the attitude sensor's axes, must be reported as that roll and that pitch (to the −0.03° the
/// untouched record shows, measured) and flagged; the mounting declared wrongly turns both alike and is not.
#[test]
fn accelerometers_turned_on_the_attitude_are_reported_as_that_roll_and_pitch() {
    let header =
        "time_s,f_x_m_s2,f_y_m_s2,f_z_m_s2,p_deg_s,q_deg_s,r_deg_s,roll_deg,pitch_deg,heading_deg";
    let (d, z) = (1f64.to_radians().sin(), 1f64.to_radians().cos());
    // The reading in axes turned by R is Rᵀ·f.
    let roll = |v: &[f64]| {
        let mut r = v.to_vec();
        (r[2], r[3]) = (v[2] * z + v[3] * d, -v[2] * d + v[3] * z);
        r
    };
    let pitch = |v: &[f64]| {
        let mut r = v.to_vec();
        (r[1], r[3]) = (v[1] * z - v[3] * d, v[1] * d + v[3] * z);
        r
    };
    for (turn, expected) in [
        (&roll as &dyn Fn(&[f64]) -> Vec<f64>, [1.0, 0.0]),
        (&pitch, [0.0, 1.0]),
    ] {
        let (code, e, out) = edited(|dir| rewrite_rows(dir, "mru.csv", header, turn));
        assert_eq!(code, 0, "{e}");
        let a = &summary(&out)["alignment"];
        let tilt = &a["mru_attitude"]["accelerometer_tilt_deg"];
        for k in 0..2 {
            assert!(
                (num(&tilt[k]) - expected[k]).abs() < 0.05,
                "{tilt} against {expected:?}"
            );
        }
        assert!(
            a["warnings"]
                .to_string()
                .contains("accelerometers read gravity turned"),
            "{a}"
        );
    }
}

/// The height is required where the profile uses it: left out, the Frøya default refuses the trial at
/// `anemometer.height_m` rather than carrying the wind by a factor of 1; given beside `profile = "uniform"`, which
/// does not use it, it is refused too.
#[test]
fn the_anemometer_height_is_required_where_the_profile_uses_it() {
    let (code, e) = broken(|d| edit_toml(d, &|t| t.replacen("profile = \"uniform\"\n", "", 1)));
    assert!(
        code == 2
            && e.contains("anemometer.height_m")
            && e.contains("required")
            && e.contains("uniform"),
        "{e}"
    );
    let (code, e) = broken(|d| {
        edit_toml(d, &|t| {
            t.replacen(
                "profile = \"uniform\"\n",
                "profile = \"uniform\"\nheight_m = 30.0\n",
                1,
            )
        })
    });
    assert!(
        code == 2 && e.contains("anemometer.height_m") && e.contains("not used"),
        "{e}"
    );
}

/// A record's own headers are read through `columns`; a channel the instrument does not have, two channels on one
/// header, knots under helistab's `speed_m_s`, and the old `tare_n` are each refused at their key.
#[test]
fn columns_and_units_are_declared_once_and_their_mistakes_named() {
    let (code, e) =
        broken(|d| edit_toml(d, &|t| t.replacen("roll = \"Roll\"", "rol = \"Roll\"", 1)));
    assert!(
        code == 2 && e.contains("mru.columns.rol") && e.contains("heave_rate"),
        "{e}"
    );
    let (code, e) = broken(|d| {
        edit_toml(d, &|t| {
            t.replacen("pitch = \"Pitch\"", "pitch = \"Roll\"", 1)
        })
    });
    assert!(
        code == 2 && e.contains("mru.columns.pitch") && e.contains("roll already"),
        "{e}"
    );
    // The wind's columns under helistab's headers, which say m/s, while the file declares knots.
    let (code, e) = broken(|d| {
        rewrite_rows(d, "wind.csv", "time_s,speed_m_s,from_deg,w_m_s", &|v| {
            v.to_vec()
        });
    });
    assert!(
        code == 2 && e.contains("anemometer.speed_unit") && e.contains("say m/s"),
        "{e}"
    );
    let (code, e) = broken(|d| edit_toml(d, &|t| t.replacen("tare =", "tare_n =", 1)));
    assert!(
        code == 2 && e.contains("loads.tare_n") && e.contains("reading unit"),
        "{e}"
    );
}

/// A cell read in mV/V: the readings divided by 25 000 N per mV/V (a 50 kN cell at 2 mV/V), its tare with them,
/// and the scale multiplied by it, is the same analysis; a scale of 0 is refused. What bounds the factor is the
/// load it gives, so a scale 1000 times too large is refused at the first load past what a wheel carries.
#[test]
fn a_load_cell_read_in_mv_per_v_takes_its_scale() {
    let text = std::fs::read_to_string(dir().join("trial.toml")).unwrap();
    let table: toml::Value = toml::from_str(&text).unwrap();
    let array = |v: &toml::Value| -> Vec<f64> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_float().or(x.as_integer().map(|i| i as f64)).unwrap())
            .collect()
    };
    let (tare, scale) = (
        array(&table["loads"]["tare"]),
        array(&table["loads"]["scale"]),
    );
    let per = 25_000.0;
    let list = |v: Vec<f64>| {
        v.iter()
            .map(|x| format!("{x:e}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let (code, e, declared) = edited(|_| {});
    assert_eq!(code, 0, "{e}");
    let mv_v = |scale_factor: f64| {
        let (tare, scale) = (tare.clone(), scale.clone());
        move |d: &Path| {
            let header = "Time,NoseCell,PortCell,StbdCell";
            let text = std::fs::read_to_string(d.join("loads.csv")).unwrap();
            let mut out = vec![header.to_string()];
            for l in text.lines().skip(1) {
                let v: Vec<f64> = l.split(',').map(|c| c.parse().unwrap()).collect();
                out.push(format!(
                    "{},{:e},{:e},{:e}",
                    v[0],
                    v[1] / per,
                    v[2] / per,
                    v[3] / per
                ));
            }
            std::fs::write(d.join("loads.csv"), out.join("\n") + "\n").unwrap();
            let (t2, s2) = (
                list(tare.iter().map(|t| t / per).collect()),
                list(scale.iter().map(|s| s * per * scale_factor).collect()),
            );
            edit_toml(d, &|t| {
                t.lines()
                    .map(|l| {
                        if l.starts_with("tare =") {
                            format!("tare = [{t2}]\n")
                        } else if l.starts_with("scale =") {
                            format!("scale = [{s2}]\n")
                        } else {
                            format!("{l}\n")
                        }
                    })
                    .collect()
            });
        }
    };
    let (code, e, mv) = edited(mv_v(1.0));
    assert_eq!(code, 0, "{e}");
    let (a, b) = (summary(&declared), summary(&mv));
    for key in ["mass_kg", "updraft_deg"] {
        let (x, y) = (num(&a[key]), num(&b[key]));
        // The readings are written to 16 significant figures: the fits agree far inside 1e-9 of each.
        assert!((x - y).abs() <= 1e-9 * x.abs(), "{key}: {x} against {y}");
    }
    // The mean lift, ~9.6 kN, to 1e-6 N: 1e-10 of it, the same rounding as the fits above.
    assert!((num(&a["lift"]["mean_n"]) - num(&b["lift"]["mean_n"])).abs() < 1e-6);
    let (code, e) = broken(mv_v(1000.0));
    assert!(
        code == 2 && e.contains("loads.csv") && e.contains("1e7"),
        "{e}"
    );
    let (code, e) = broken(|d| edit_toml(d, &|t| t.replacen("scale = [1, ", "scale = [0, ", 1)));
    assert!(
        code == 2 && e.contains("loads.scale[0]") && e.contains("not be 0"),
        "{e}"
    );
}

/// The lever arm is read in the axes declared for it: the MRU's, by default (`lever_arm_m` in marine axes is the
/// deck's (−x, y, −z), which the plain-conventions test checks against `lever_arm_deck_m`). Declared twice, or
/// without axes on an anemometer (which has none of its own), it is refused; the same numbers in the other axes
/// give another analysis.
#[test]
fn a_lever_arm_is_read_in_the_axes_declared_for_it() {
    let (code, e) = broken(|d| {
        edit_toml(d, &|t| {
            t.replacen(
                "lever_arm_m = [-2, 0, -1]",
                "lever_arm_m = [-2, 0, -1]\nlever_arm_deck_m = [2, 0, 1]",
                1,
            )
        })
    });
    assert!(
        code == 2 && e.contains("mru.lever_arm_m") && e.contains("once"),
        "{e}"
    );
    let (code, e) = broken(|d| {
        edit_toml(d, &|t| {
            t.replacen(
                "lever_arm_deck_m = [3, 10, -5]",
                "lever_arm_m = [3, 10, -5]",
                1,
            )
        })
    });
    assert!(
        code == 2 && e.contains("anemometer.lever_arm_axes") && e.contains("required"),
        "{e}"
    );
    let (code, e, marine) = edited(|_| {});
    assert_eq!(code, 0, "{e}");
    let (code, e, deck) = edited(|d| {
        edit_toml(d, &|t| {
            t.replacen(
                "lever_arm_m = [-2, 0, -1]",
                "lever_arm_m = [-2, 0, -1]\nlever_arm_axes = \"x_aft_y_stbd_z_up\"",
                1,
            )
        })
    });
    assert_eq!(code, 0, "{e}");
    // Read in the wrong axes the arm puts the CoG 4.5 m from where it is: the rigid-body terms carried to it no
    // longer follow the loads, and the mass fit's residual grows.
    let residual = |d: &tempfile::TempDir| num(&summary(d)["mass_fit"]["residual_rms_n"]);
    let (a, b) = (residual(&marine), residual(&deck));
    println!("mass fit residual: arm in its axes {a} N, in the wrong ones {b} N");
    // Measured 100.8 N against 106.7 N (5.8 % more); the inputs are fixed, so 5 % holds the whole effect but its
    // last tenth, and an arm read in its axes correctly can only lower the residual.
    assert!(b > 1.05 * a, "{a} against {b}");
}

/// A 0–360 record that writes 360.000 and a signed one that writes −180.000 (a logger's rounding) are read as the
/// directions they are: the analysis is that of the same wind written at 0 and 180.
#[test]
fn a_direction_at_the_closed_end_of_its_format_is_the_same_direction() {
    let near_north = |d: &Path, to: f64| {
        let text = std::fs::read_to_string(d.join("wind.csv")).unwrap();
        let mut lines: Vec<String> = text.lines().map(String::from).collect();
        let mut changed = 0;
        for line in lines.iter_mut().skip(1) {
            let mut cells: Vec<String> = line.split(',').map(String::from).collect();
            let from: f64 = cells[2].parse().unwrap();
            if from.min(360.0 - from) < 0.5 {
                cells[2] = format!("{to:.3}");
                changed += 1;
            }
            *line = cells.join(",");
        }
        assert!(changed > 0, "the record crosses north");
        std::fs::write(d.join("wind.csv"), lines.join("\n") + "\n").unwrap();
    };
    let (code, e, at_0) = edited(|d| near_north(d, 0.0));
    assert_eq!(code, 0, "{e}");
    let (code, e, at_360) = edited(|d| near_north(d, 360.0));
    assert_eq!(code, 0, "{e}");
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * x.abs().max(1.0);
    let strip = |mut s: serde_json::Value| {
        s.as_object_mut()
            .unwrap()
            .remove("anemometer_direction_format");
        s
    };
    assert!(same(
        &strip(summary(&at_0)),
        &strip(summary(&at_360)),
        &close
    ));
}

/// A unit whose vendor composes the mounting roll first (`rotation_order = "roll_pitch_yaw"`, R = R_x·R_y·R_z
/// from the documented senses): the shipped MRU record rewritten as that unit on the same mounting angles writes it,
/// declared so, is the same analysis; left at the default order, the same record moves the stationary lateral
/// residual, which is what the alignment check watches.
#[test]
fn a_declared_rotation_order_composes_the_mounting_as_the_vendor_does() {
    use nalgebra::{Rotation3, Vector3};
    let text = std::fs::read_to_string(dir().join("trial.toml")).unwrap();
    let table: toml::Value = toml::from_str(&text).unwrap();
    let angles: Vec<f64> = table["mru"]["misalignment_deg"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_float().or(x.as_integer().map(|i| i as f64)).unwrap())
        .collect();
    let ypr = deck_from_unit([angles[0], angles[1], angles[2]]);
    let [r, p, y] = [angles[0], angles[1], angles[2]].map(f64::to_radians);
    let rpy = Rotation3::from_axis_angle(&Vector3::x_axis(), -r)
        * Rotation3::from_axis_angle(&Vector3::y_axis(), p)
        * Rotation3::from_axis_angle(&Vector3::z_axis(), -y);
    // Marine axes ↔ deck axes: a half turn about y, its own inverse.
    let m = |v: Vector3<f64>| Vector3::new(-v.x, v.y, -v.z);
    let rewrite = |d: &Path| {
        rewrite_rows(
            d,
            "mru.csv",
            "time_s,f_x_m_s2,f_y_m_s2,f_z_m_s2,p_deg_s,q_deg_s,r_deg_s",
            &|v| {
                let to = |x, y, z| m(rpy.inverse() * (ypr * m(Vector3::new(x, y, z))));
                let (f, w) = (to(v[1], v[2], v[3]), to(v[4], v[5], v[6]));
                vec![v[0], f.x, f.y, f.z, w.x, w.y, w.z]
            },
        )
    };
    let drop_attitude = |d: &Path| {
        rewrite_rows(
            d,
            "mru.csv",
            "time_s,f_x_m_s2,f_y_m_s2,f_z_m_s2,p_deg_s,q_deg_s,r_deg_s",
            &|v| v[..7].to_vec(),
        )
    };
    let (code, e, original) = edited(drop_attitude);
    assert_eq!(code, 0, "{e}");
    let (code, e, declared) = edited(|d| {
        rewrite(d);
        edit_toml(d, &|t| {
            t.replacen(
                "misalignment_deg",
                "rotation_order = \"roll_pitch_yaw\"\nmisalignment_deg",
                1,
            )
        });
    });
    assert_eq!(code, 0, "{e}");
    let (code, e, undeclared) = edited(rewrite);
    assert_eq!(code, 0, "{e}");
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-7 * x.abs().max(1.0);
    let (a, b) = (summary(&original), summary(&declared));
    assert!(same(&a, &b, &close), "{a}\n{b}");
    let residual = |s: &serde_json::Value| num(&s["lateral"][0]["residual_mean_n"]);
    let shift = residual(&summary(&undeclared)) - residual(&a);
    // The orders differ by products of the angles (0.4°, −0.6°, 1.5°): a few N of the 52 kN weight's sideways share.
    println!("the undeclared order moves the stationary lateral residual by {shift:.1} N");
    assert!(shift.abs() > 5.0, "{shift}");
}

/// An MPOG interval that runs into the rotor run-down: over its last 40 s the lift falls linearly to 40 % (a
/// rotor slowing down), its loss carried by the wheels in the shares of the rotors-stationary loads. The mean lift
/// and the fitted updraft drop with no other sign, so the lift less its model must be seen to drift, and named; the
/// shipped trial, whose rotors hold MPOG, must not be.
#[test]
fn an_mpog_interval_that_runs_into_the_run_down_is_named() {
    let (code, e, steady) = edited(|_| {});
    assert_eq!(code, 0, "{e}");
    let s = summary(&steady);
    let drift = &s["mpog_drift"][0];
    println!("shipped trial: MPOG drift {drift}");
    assert!(!e.contains("did not hold their state"), "{e}");
    let text = std::fs::read_to_string(dir().join("trial.toml")).unwrap();
    let table: toml::Value = toml::from_str(&text).unwrap();
    let f = |v: &toml::Value| v.as_float().or(v.as_integer().map(|i| i as f64)).unwrap();
    let tare: Vec<f64> = table["loads"]["tare"]
        .as_array()
        .unwrap()
        .iter()
        .map(f)
        .collect();
    let scale: Vec<f64> = table["loads"]["scale"]
        .as_array()
        .unwrap()
        .iter()
        .map(f)
        .collect();
    let lift = num(&truth()["mean_lift_normal_n"]);
    let (code, e, run_down) = edited(|d| {
        let text = std::fs::read_to_string(d.join("loads.csv")).unwrap();
        let rows: Vec<Vec<f64>> = text
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
            .collect();
        let newtons = |r: &Vec<f64>, k: usize| (r[k + 1] - tare[k]) * scale[k];
        let still: Vec<&Vec<f64>> = rows
            .iter()
            .filter(|r| r[0] >= 10.0 && r[0] < 130.0)
            .collect();
        let totals: Vec<f64> = (0..3)
            .map(|k| still.iter().map(|r| newtons(r, k)).sum())
            .collect();
        let share: Vec<f64> = totals
            .iter()
            .map(|t| t / totals.iter().sum::<f64>())
            .collect();
        let mut out = vec![text.lines().next().unwrap().to_string()];
        for r in &rows {
            let lost = if (230.0..270.0).contains(&r[0]) {
                0.6 * lift * (r[0] - 230.0) / 40.0
            } else {
                0.0
            };
            let cells: Vec<String> = (0..3)
                .map(|k| format!("{}", r[k + 1] + lost * share[k] / scale[k]))
                .collect();
            out.push(format!("{},{}", r[0], cells.join(",")));
        }
        std::fs::write(d.join("loads.csv"), out.join("\n") + "\n").unwrap();
    });
    assert_eq!(code, 0, "{e}");
    let r = summary(&run_down);
    let drift = &r["mpog_drift"][0];
    println!(
        "run-down: MPOG drift {drift}, lift {} (steady {}), updraft {}° (steady {}°)",
        r["lift"]["mean_n"], s["lift"]["mean_n"], r["updraft_deg"], s["updraft_deg"]
    );
    assert!(num(&drift["drift_fraction"]) < -0.03, "{drift}");
    assert!(
        e.contains("did not hold their state") && e.contains("run-down"),
        "{e}"
    );
    assert!(
        r["alignment"]["warnings"]
            .as_array()
            .unwrap()
            .iter()
            .any(|w| w.as_str().unwrap().contains("run-down")),
        "{}",
        r["alignment"]["warnings"]
    );
}

/// A rotor state with too little of a record for an estimate: the MPOG interval left out (set to `exclude`), or
/// the wind record cut 0.9 s into it (4 samples). Neither gives an MPOG estimate — no lift, no updraft, no
/// block length — and the short one says why; every estimate given has its standard error.
#[test]
fn a_rotor_state_too_short_for_an_estimate_gives_none_and_says_why() {
    let check = |s: &serde_json::Value| {
        assert!(
            s["updraft_deg"].is_null() && s["updraft_se_deg"].is_null() && s["lift"].is_null(),
            "{s}"
        );
        assert!(
            s["uncertainty"]["block_s"][1].is_null() && s["uncertainty"]["block_s"][0].is_number()
        );
        assert!(s["mass_fit"]["std_error_kg"].is_number());
        let states: Vec<&str> = s["lateral"]
            .as_array()
            .unwrap()
            .iter()
            .map(|l| l["rotors"].as_str().unwrap())
            .collect();
        assert_eq!(states, ["stationary"]);
    };
    let (code, e, removed) = edited(|d| {
        edit_toml(d, &|t| {
            let (head, tail) = t.rsplit_once("state = \"mpog\"").unwrap();
            format!("{head}state = \"exclude\"{tail}")
        })
    });
    assert_eq!(code, 0, "{e}");
    check(&summary(&removed));
    let (code, e, short) = edited(|d| {
        let text = std::fs::read_to_string(d.join("wind.csv")).unwrap();
        // The anemometer's clock is 0.8 s behind the loads'.
        let kept: Vec<&str> = text
            .lines()
            .enumerate()
            .filter(|(k, l)| {
                *k == 0 || l.split(',').next().unwrap().parse::<f64>().unwrap() - 0.8 < 150.9
            })
            .map(|(_, l)| l)
            .collect();
        std::fs::write(d.join("wind.csv"), kept.join("\n") + "\n").unwrap();
    });
    assert_eq!(code, 0, "{e}");
    let s = summary(&short);
    check(&s);
    assert!(
        e.contains("the MPOG samples span") && e.contains("under the 10 s"),
        "{e}"
    );
}
