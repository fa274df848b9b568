//! `helistab limits`: the shipped examples run, their numbers meet the closed forms, every critical point taken
//! from limits.json is a root when re-evaluated through the independent `ros --cases` evaluator, the envelope is
//! mirror-symmetric for a symmetric type without rotors, MPOG lift makes a limit rise with wind speed, and bad
//! input is exit 2 naming file, line and key.

use crate::util::{helistab, helistab_with_stdin, read_json, repo};
use helistab_models::forces::relative_wind::RelativeWind;
use helistab_models::{HelicopterModel, RotorState};
use serde_json::{json, Value};
use std::path::Path;

const G: f64 = 9.80665;
const MODES: [&str; 5] = ["tip_NS", "tip_NP", "tip_PS", "slide_exact", "slide_paper"];

/// Runs `limits FILE --out <tmp>` and returns limits.json and the folder.
fn run(file: &Path) -> (Value, tempfile::TempDir) {
    let out = tempfile::tempdir().unwrap();
    let o = helistab(&[
        "limits".as_ref(),
        file.as_os_str(),
        "--out".as_ref(),
        out.path().as_os_str(),
    ]);
    assert_eq!(o.code, 0, "{}{}", o.stdout, o.stderr);
    for f in [
        "limits.json",
        "limits.csv",
        "plots/wind_limits.svg",
        "plots/envelope.svg",
        "plots/motion_polar.svg",
    ] {
        let p = out.path().join(f);
        if f.ends_with("svg") && f != "plots/motion_polar.svg" && !p.exists() {
            continue; // a file without wind grid or levels draws no wind plots
        }
        assert!(p.exists(), "{f} missing");
    }
    (read_json(&out.path().join("limits.json")), out)
}

/// The type, its loads, and cases for `ros --cases` at a state of the envelope.
struct Type {
    model: HelicopterModel,
    mu: f64,
    a_z: f64,
    mpog: bool,
}

impl Type {
    fn new(urdf: &str, params: Option<&str>, mu: f64, a_z_g: f64, mpog: bool) -> Self {
        let params = params.map(repo);
        Type {
            model: HelicopterModel::load(&repo(urdf), params.as_deref()).unwrap(),
            mu,
            a_z: a_z_g * G,
            mpog,
        }
    }

    /// A `ros --cases` case: MMS `mms` in orientation `theta_deg`, wind `u` from `rwd_deg`, the helicopter at rest
    /// on a deck at the effective inclination β = atan(MMS) (limits' default): the specific force of magnitude
    /// a_z, a_z·cos β normal to the deck, the air's velocity turned into the tilted body frame.
    fn case(&self, mms: f64, theta_deg: f64, rwd_deg: f64, u: f64) -> Value {
        let g = self.model.geometry();
        let th = theta_deg.to_radians();
        let a_z = self.a_z / mms.hypot(1.0);
        let a_h = mms * a_z;
        let f_body = nalgebra::Vector3::new(a_h * th.sin(), a_h * th.cos(), -a_z);
        let (mut forces, mut moments) = (vec![], vec![]);
        if let Some(aero) = &self.model.aero {
            if u > 0.0 || self.mpog {
                let q = helistab_analytic::envelope::q_body_level(&f_body);
                let wind = RelativeWind::from_body(
                    q * RelativeWind::v_air_body_of(u, rwd_deg.to_radians()),
                );
                let rotors = RotorState {
                    mpog: self.mpog,
                    ..RotorState::default()
                };
                let l = aero.loads(&wind, 1.225, &rotors);
                for f in l.forces {
                    forces.push(
                        json!({"force": [f.force_body.x, f.force_body.y, f.force_body.z],
                                       "point": [f.p_body.x, f.p_body.y, f.p_body.z]}),
                    );
                }
                for m in l.moments_body {
                    moments.push(json!([m.x, m.y, m.z]));
                }
            }
        }
        json!({"geometry": {"FR": g.fr(), "LY": g.ly(), "CGX": g.cgx(), "CGY": g.cgy(), "CGZ": g.cgz()},
               "mass": self.model.mass, "mu": self.mu,
               "specific_force": [f_body.x, f_body.y, f_body.z],
               "forces": forces, "moments": moments})
    }
}

/// Evaluates the cases with `helistab ros --cases -`.
fn evaluate(cases: &[Value]) -> Vec<Value> {
    let o = helistab_with_stdin(
        &["ros", "--cases", "-"],
        &Value::Array(cases.to_vec()).to_string(),
    );
    assert_eq!(o.code, 0, "{}", o.stderr);
    serde_json::from_str::<Vec<Value>>(&o.stdout).unwrap()
}

/// A mode's ROS from a `ros --cases` result (`None`: undefined).
fn mode_ros(r: &Value, mode: &str) -> Option<f64> {
    assert!(r["error"].is_null(), "{r}");
    match mode {
        "tip_NS" | "tip_NP" | "tip_PS" => r["ros_tip"][&mode[4..]].as_f64(),
        "slide_exact" => r["ros_slide_exact"]["ros"].as_f64(),
        "slide_paper" => {
            let pivots = r["ros_slide_pivot"].as_object()?;
            let t = r["ros_slide_translation"].as_f64()?;
            Some(pivots.values().filter_map(Value::as_f64).fold(t, f64::min))
        }
        _ => unreachable!(),
    }
}

/// A critical MMS to check: the mode, the MMS, θ_h, RWD and speed.
type Point = (&'static str, f64, f64, f64, f64);

/// Every point is a root: ROS within 1e-9 of 0 at it and > 0 a relative 1e-6 below (through `ros --cases`).
fn assert_roots(t: &Type, points: &[Point]) {
    assert!(!points.is_empty());
    let mut cases = vec![];
    for &(_, mms, th, rwd, u) in points {
        cases.push(t.case(mms, th, rwd, u));
        cases.push(t.case(mms * (1.0 - 1e-6), th, rwd, u));
    }
    let results = evaluate(&cases);
    for (k, &(mode, mms, th, rwd, u)) in points.iter().enumerate() {
        let at = mode_ros(&results[2 * k], mode).expect("defined at the limit");
        let below = mode_ros(&results[2 * k + 1], mode).expect("defined below the limit");
        let what = format!("{mode} MMS {mms} θ {th} RWD {rwd} U {u}");
        assert!(at.abs() <= 1e-9, "{what}: ROS {at}");
        assert!(below > 0.0, "{what}: ROS just below {below}");
    }
}

/// Every positive critical MMS of the envelope rows with `rwd_deg` in `rwds` and speed in `speeds`.
fn envelope_points(j: &Value, rwds: &[f64], speeds: &[f64]) -> Vec<Point> {
    let mut out = vec![];
    for r in j["envelope"].as_array().unwrap() {
        let (rwd, u) = (
            r["rwd_deg"].as_f64().unwrap(),
            r["wind_m_s"].as_f64().unwrap(),
        );
        if !rwds.contains(&rwd) || !speeds.contains(&u) {
            continue;
        }
        for m in MODES {
            if let Some(c) = r["critical"][m].as_object() {
                let mms = c["mms"].as_f64().unwrap();
                assert!((c["tilt_deg"].as_f64().unwrap() - mms.atan().to_degrees()).abs() < 1e-12);
                if mms > 0.0 {
                    out.push((m, mms, c["theta_h_deg"].as_f64().unwrap(), rwd, u));
                }
            }
        }
    }
    out
}

/// Still air on the reference type: tip_NS at θ_h = 0 is (LY·CGX − FR·CGY)/(FR·CGZ) = 0.61, its least over θ_h
/// d_G/CGZ perpendicular to N–S (to within the 5° grid), tip_NP its mirror image, and every polar value a root.
#[test]
fn still_air_polar_meets_the_closed_forms_and_its_points_are_roots() {
    let (j, _out) = run(&repo("scenarios/limits/reference_still.toml"));
    assert_eq!(j["modes"], json!(MODES));
    assert_eq!(j["helicopter"], "reference");
    let polar = j["motion_polar"].as_array().unwrap();
    assert_eq!(polar.len(), 72);
    let at = |deg: f64, m: &str| {
        polar
            .iter()
            .find(|r| r["theta_h_deg"].as_f64() == Some(deg))
            .unwrap()["critical_mms"][m]
            .as_f64()
    };
    let (fr, ly, cgx, cgy, cgz) = (5.0, 1.22, 4.0, 0.0, 1.6);
    let closed = (ly * cgx - fr * cgy) / (fr * cgz);
    assert!((closed - 0.61_f64).abs() < 1e-12);
    assert!((at(0.0, "tip_NS").unwrap() - closed).abs() < 1e-12);
    // The least over θ_h: d_G/CGZ, at the grid point nearest the perpendicular to N–S.
    let d_g = (ly * cgx - fr * cgy) / fr.hypot(ly);
    let least = polar
        .iter()
        .filter_map(|r| r["critical_mms"]["tip_NS"].as_f64())
        .fold(f64::INFINITY, f64::min);
    assert!(
        least >= d_g / cgz - 1e-12 && least < d_g / cgz * 1.005,
        "{least}"
    );
    let env = &j["envelope"][0];
    assert!((env["critical"]["tip_NS"]["mms"].as_f64().unwrap() - least).abs() < 1e-12);
    // tip_NS at θ is tip_NP at 180° − θ (CGY = 0).
    for k in 0..72 {
        let th = 5.0 * k as f64;
        let mirror = (180.0 - th).rem_euclid(360.0);
        match (at(th, "tip_NS"), at(mirror, "tip_NP")) {
            (Some(a), Some(b)) => assert!((a - b).abs() < 1e-12, "θ {th}"),
            (None, None) => {}
            other => panic!("θ {th}: {other:?}"),
        }
    }
    // Motion straight to port (θ_h = 180°) does not drive N–S (it loads S).
    assert_eq!(at(180.0, "tip_NS"), None);
    let t = Type::new(
        "scenarios/helicopters/reference.urdf",
        None,
        0.65,
        1.0,
        false,
    );
    let mut points: Vec<Point> = vec![];
    for r in polar {
        let th = r["theta_h_deg"].as_f64().unwrap();
        for m in MODES {
            if let Some(mms) = r["critical_mms"][m].as_f64() {
                points.push((m, mms, th, 0.0, 0.0));
            }
        }
    }
    assert_roots(&t, &points);
}

/// Translation sliding under deck motion alone is MMS* = μ: a low-friction deck makes it come before tipping.
#[test]
fn translation_sliding_under_motion_alone_is_mu() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("slippery.toml");
    let urdf = repo("scenarios/helicopters/reference.urdf");
    std::fs::write(
        &file,
        format!(
            "helicopter = {:?}\nmu = 0.2\n[grid]\nrwd_deg = [0]\nwind_m_s = [0]\ntheta_h_deg = [0, 90, 180, 270]\n",
            urdf.display().to_string()
        ),
    )
    .unwrap();
    let (j, _out) = run(&file);
    for r in j["motion_polar"].as_array().unwrap() {
        for m in ["slide_exact", "slide_paper"] {
            let mms = r["critical_mms"][m].as_f64().unwrap();
            assert!((mms - 0.2).abs() < 1e-9, "{m}: {mms}");
        }
    }
}

/// With wind and turning rotors: envelope points and wind limits from limits.json are roots through `ros --cases`,
/// and the MPOG lift makes tip_NS's critical MMS in a head wind fall and then rise with speed (not monotonic).
#[test]
fn mpog_envelope_points_and_wind_limits_are_roots_and_not_monotonic() {
    let (j, out) = run(&repo("scenarios/limits/s76_mpog.toml"));
    assert_eq!(j["rotors"], "mpog");
    let t = Type::new(
        "scenarios/helicopters/s76.urdf",
        Some("scenarios/helicopters/s76.toml"),
        0.65,
        1.0,
        true,
    );
    assert_roots(
        &t,
        &envelope_points(&j, &[0.0, 90.0, 225.0], &[0.0, 7.0, 20.0, 33.0, 40.0]),
    );

    // Head wind, tip_NS: falls over part of the range and rises over another.
    let series: Vec<f64> = j["envelope"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["rwd_deg"].as_f64() == Some(0.0))
        .map(|r| r["critical"]["tip_NS"]["mms"].as_f64().unwrap())
        .collect();
    assert_eq!(series.len(), 41);
    let steps: Vec<f64> = series.windows(2).map(|w| w[1] - w[0]).collect();
    assert!(steps.iter().any(|&d| d < -1e-4), "never falls: {series:?}");
    assert!(steps.iter().any(|&d| d > 1e-4), "never rises: {series:?}");

    // Wind limits: the least ROS over the θ_h grid is 0 (within 1e-9) at the reported speed and > 0 just below.
    let thetas: Vec<f64> = (0..72).map(|k| 5.0 * k as f64).collect();
    let mut checked = 0;
    for w in j["wind_limits"].as_array().unwrap() {
        let (rwd, mms) = (w["rwd_deg"].as_f64().unwrap(), w["mms"].as_f64().unwrap());
        if ![90.0, 225.0].contains(&rwd) {
            continue;
        }
        for m in MODES {
            let Some(u) = w["critical_wind_m_s"][m].as_f64().filter(|&u| u > 0.0) else {
                continue;
            };
            let least = |u: f64| {
                let cases: Vec<Value> = thetas.iter().map(|&th| t.case(mms, th, rwd, u)).collect();
                evaluate(&cases)
                    .iter()
                    .filter_map(|r| mode_ros(r, m))
                    .fold(f64::INFINITY, f64::min)
            };
            let (at, below) = (least(u), least(u - 1e-6));
            assert!(at.abs() <= 1e-9, "{m} RWD {rwd} MMS {mms}: U {u}, ROS {at}");
            assert!(below > 0.0, "{m} RWD {rwd} MMS {mms}: below {below}");
            checked += 1;
        }
    }
    assert!(checked >= 4, "{checked}");
    let csv = std::fs::read_to_string(out.path().join("limits.csv")).unwrap();
    assert!(csv.starts_with("rwd_deg,wind_m_s,mode,critical_mms,critical_tilt_deg,theta_h_deg\n"));
    assert_eq!(csv.lines().count(), 1 + 72 * 41 * 5);
}

/// CGY = 0 and no rotor: the envelope at RWD is the envelope at −RWD with N–S and N–P swapped and θ_h mirrored.
#[test]
fn a_symmetric_type_without_rotors_has_a_mirror_symmetric_envelope() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("mirror.toml");
    std::fs::write(
        &file,
        format!(
            "helicopter = {:?}\nhelicopter_params = {:?}\nmu = 0.65\n[grid]\nrwd_deg = [30, 90, 150, 210, 270, 330]\n\
             wind_m_s = {{ from = 0, to = 40, step = 10 }}\ntheta_h_deg = {{ from = 0, to = 355, step = 5 }}\nmms_levels = [0.0, 0.1]\n",
            repo("scenarios/helicopters/reference.urdf").display().to_string(),
            repo("scenarios/helicopters/reference.toml").display().to_string(),
        ),
    )
    .unwrap();
    let (j, _out) = run(&file);
    fn swap(m: &'static str) -> &'static str {
        match m {
            "tip_NS" => "tip_NP",
            "tip_NP" => "tip_NS",
            m => m,
        }
    }
    let env = j["envelope"].as_array().unwrap();
    let find = |rwd: f64, u: f64| {
        env.iter()
            .find(|r| r["rwd_deg"].as_f64() == Some(rwd) && r["wind_m_s"].as_f64() == Some(u))
            .unwrap()
    };
    let mut compared = 0;
    for r in env {
        let (rwd, u) = (
            r["rwd_deg"].as_f64().unwrap(),
            r["wind_m_s"].as_f64().unwrap(),
        );
        let m_row = find((360.0 - rwd).rem_euclid(360.0), u);
        for m in MODES {
            let (a, b) = (&r["critical"][m], &m_row["critical"][swap(m)]);
            assert_eq!(a.is_null(), b.is_null(), "{m} RWD {rwd} U {u}");
            if a.is_null() {
                continue;
            }
            let (ma, mb) = (a["mms"].as_f64().unwrap(), b["mms"].as_f64().unwrap());
            assert!(
                (ma - mb).abs() < 1e-9 * ma.max(1.0),
                "{m} RWD {rwd} U {u}: {ma} {mb}"
            );
            compared += 1;
        }
    }
    assert!(compared > 100);
    for w in j["wind_limits"].as_array().unwrap() {
        let rwd = w["rwd_deg"].as_f64().unwrap();
        let other = j["wind_limits"]
            .as_array()
            .unwrap()
            .iter()
            .find(|x| {
                x["rwd_deg"].as_f64() == Some((360.0 - rwd).rem_euclid(360.0))
                    && x["mms"] == w["mms"]
            })
            .unwrap();
        for m in MODES {
            match (
                w["critical_wind_m_s"][m].as_f64(),
                other["critical_wind_m_s"][swap(m)].as_f64(),
            ) {
                (Some(a), Some(b)) => assert!((a - b).abs() < 1e-6, "{m} RWD {rwd}: {a} {b}"),
                (None, None) => {}
                x => panic!("{m} RWD {rwd}: {x:?}"),
            }
        }
    }
}

/// Bad input is exit 2 and names the file, the line and the key.
#[test]
fn bad_limits_files_are_exit_2_naming_file_line_and_key() {
    let dir = tempfile::tempdir().unwrap();
    let urdf = repo("scenarios/helicopters/reference.urdf")
        .display()
        .to_string();
    let grid = "[grid]\nrwd_deg = [0]\nwind_m_s = [0]\ntheta_h_deg = [0]\n";
    for (name, text, key, line) in [
        ("typo", format!("helicopter = {urdf:?}\nmu = 0.65\nmu_x = 1\n{grid}"), "mu_x", "line 3"),
        ("mu", format!("helicopter = {urdf:?}\nmu = -0.5\n{grid}"), "mu", "line 2"),
        (
            "step",
            format!("helicopter = {urdf:?}\nmu = 0.5\n[grid]\nrwd_deg = {{ from = 0, to = 10, step = 0 }}\nwind_m_s = [0]\ntheta_h_deg = [0]\n"),
            "grid.rwd_deg",
            "line 4",
        ),
        (
            "params",
            format!("helicopter = {urdf:?}\nmu = 0.5\n[grid]\nrwd_deg = [0]\nwind_m_s = [0, 5]\ntheta_h_deg = [0]\n"),
            "helicopter_params",
            "",
        ),
        (
            "decreasing",
            format!("helicopter = {urdf:?}\nhelicopter_params = \"x.toml\"\nmu = 0.5\n[grid]\nrwd_deg = [0]\nwind_m_s = [5, 0]\ntheta_h_deg = [0]\n"),
            "grid.wind_m_s",
            "line 6",
        ),
    ] {
        let file = dir.path().join(format!("{name}.toml"));
        std::fs::write(&file, text).unwrap();
        let o = helistab(&["limits".as_ref(), file.as_os_str()]);
        assert_eq!(o.code, 2, "{name}: {}", o.stderr);
        assert!(o.stderr.contains(&format!("{name}.toml")), "{name}: {}", o.stderr);
        assert!(o.stderr.contains(key), "{name}: {}", o.stderr);
        assert!(o.stderr.contains(line), "{name}: {}", o.stderr);
        assert!(!o.stderr.contains("panicked"), "{name}: {}", o.stderr);
    }
}

/// On the tilted deck the loads move with the MMS, so the envelope's searches take each mode's safe set in MMS to be
/// one interval from 0 still. Checked where it matters, on the S-76 at MPOG: at every envelope point of three wind
/// directions and five speeds, the ROS (through `ros --cases`, on the deck tilted to each MMS) is positive at 200
/// equal steps from 0 up to the critical MMS — no earlier zero that the bracket could have stepped over.
#[test]
fn on_the_tilted_deck_no_zero_lies_below_the_critical_mms() {
    let (j, _out) = run(&repo("scenarios/limits/s76_mpog.toml"));
    assert_eq!(j["deck"], "tilted");
    let t = Type::new(
        "scenarios/helicopters/s76.urdf",
        Some("scenarios/helicopters/s76.toml"),
        0.65,
        1.0,
        true,
    );
    let points = envelope_points(&j, &[0.0, 90.0, 225.0], &[0.0, 7.0, 20.0, 33.0, 40.0]);
    let steps = 200;
    let mut cases = vec![];
    for &(_, mms, th, rwd, u) in &points {
        for k in 0..steps {
            cases.push(t.case(mms * k as f64 / steps as f64, th, rwd, u));
        }
    }
    let results = evaluate(&cases);
    for (p, &(mode, mms, th, rwd, u)) in points.iter().enumerate() {
        for k in 0..steps {
            let r = mode_ros(&results[p * steps + k], mode);
            assert!(
                r.is_some_and(|r| r > 0.0),
                "{mode} at RWD {rwd} U {u} θ {th}: ROS {r:?} at MMS {} below the critical {mms}",
                mms * k as f64 / steps as f64
            );
        }
    }
}

/// The type-specific MSI/WSI limit of the S-76 at MPOG: each point's MSI is 10·atan(MMS) in degrees and its WSI
/// 100·V/43 kt; its gust is the Frøya 3-s gust at helideck + 10 m; each is a root of its governing mode's ROS at the
/// gust speed on the tilted deck (through `ros --cases`); the sector of any direction is never above the ±30° one;
/// at V = 0 the curve is the still-air envelope's governing limit. With a margin of 0.2 on ROS the points are where
/// that mode's ROS is 0.2, and the curve lies below.
#[test]
fn the_msi_wsi_limit_points_are_roots_at_their_gust() {
    let (j, _out) = run(&repo("scenarios/limits/s76_mpog.toml"));
    let m = &j["msi_wsi_limit"];
    assert_eq!(m["gust"]["model"], "froya");
    let t = Type::new(
        "scenarios/helicopters/s76.urdf",
        Some("scenarios/helicopters/s76.toml"),
        0.65,
        1.0,
        true,
    );
    let sectors = m["sectors"].as_array().unwrap();
    let (narrow, wide) = (&sectors[0], &sectors[1]);
    assert_eq!(narrow["half_width_deg"], 30.0);
    let mut roots = vec![];
    let kt = 1852.0 / 3600.0;
    for (p, q) in narrow["points"]
        .as_array()
        .unwrap()
        .iter()
        .zip(wide["points"].as_array().unwrap())
    {
        let (v, mms, msi) = (
            p["wind_kt"].as_f64().unwrap(),
            p["mms"].as_f64().unwrap(),
            p["msi"].as_f64().unwrap(),
        );
        assert!((msi - 10.0 * mms.atan().to_degrees()).abs() < 1e-9);
        assert!((p["wsi_pct"].as_f64().unwrap() - 100.0 * v / 43.0).abs() < 1e-9);
        let g = helistab_models::Froya::gust_factor(v * kt, 35.0, 3.0);
        assert!((p["gust_m_s"].as_f64().unwrap() - g * v * kt).abs() < 1e-9);
        assert!(p["rwd_deg"].as_f64().unwrap().abs() <= 30.0 + 1e-9);
        assert!(q["msi"].as_f64().unwrap() <= msi + 1e-9, "{q} above {p}");
        let mode = match p["mode"].as_str().unwrap() {
            "tip_NS" => "tip_NS",
            "tip_NP" => "tip_NP",
            "tip_PS" => "tip_PS",
            "slide_exact" => "slide_exact",
            _ => "slide_paper",
        };
        roots.push((
            mode,
            mms,
            p["theta_h_deg"].as_f64().unwrap(),
            p["rwd_deg"].as_f64().unwrap(),
            p["gust_m_s"].as_f64().unwrap(),
        ));
    }
    assert_roots(&t, &roots);
    let still = j["envelope"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["rwd_deg"] == 0.0 && r["wind_m_s"] == 0.0)
        .unwrap();
    let gov = still["governing"].as_str().unwrap();
    let at0 = &narrow["points"][0];
    assert!(
        (at0["mms"].as_f64().unwrap() - still["critical"][gov]["mms"].as_f64().unwrap()).abs()
            < 1e-12
    );

    // A margin of 0.2 on ROS.
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(repo("scenarios/limits/s76_mpog.toml")).unwrap();
    let text = text
        .replace(
            "\"../helicopters/",
            &format!("\"{}/", repo("scenarios/helicopters").display()),
        )
        .replace("[msi_wsi]", "[msi_wsi]\nros_margin = 0.2");
    let path = dir.path().join("s76_margin.toml");
    std::fs::write(&path, text).unwrap();
    let (jm, _o) = run(&path);
    let p = &jm["msi_wsi_limit"]["sectors"][0]["points"][5];
    let case = t.case(
        p["mms"].as_f64().unwrap(),
        p["theta_h_deg"].as_f64().unwrap(),
        p["rwd_deg"].as_f64().unwrap(),
        p["gust_m_s"].as_f64().unwrap(),
    );
    let r = mode_ros(&evaluate(&[case])[0], p["mode"].as_str().unwrap()).unwrap();
    assert!((r - 0.2).abs() < 1e-9, "ROS {r} at the margin's curve");
    assert!(p["msi"].as_f64().unwrap() < narrow["points"][5]["msi"].as_f64().unwrap());
}
