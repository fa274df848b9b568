//! The environment sources: every motion source's velocity and acceleration against finite differences of its
//! pose, the spline and CSV round trips, the spectra against hand values and their moments, seeds, and the CSV
//! errors that name file, line and column.

use approx::assert_relative_eq;
use helistab_models::deck_motion::mru_replay::{load_mru_csv, MRU_COLUMNS};
use helistab_models::{parse_table, write_table};

const MRU_DISPLACEMENT_COLUMNS: [&str; 7] = [
    "time_s",
    "roll_deg",
    "pitch_deg",
    "yaw_deg",
    "surge_m",
    "sway_m",
    "heave_m",
];
use helistab_models::deck_motion::sea_state::{ResponseTable, SeaState};
use helistab_models::forces::lift_fluctuation::LiftFluctuation;
use helistab_models::signal::{
    Channel, Constant, CubicSpline, Drift, Harmonic, Harmonics, Signal, Sum, Zero,
};
use helistab_models::wind::{load_wind_csv, TurbulentWind, WindSource};
use helistab_models::{jonswap, Froya};
use helistab_models::{DeckMotion, SixDof, VesselMotion};
use nalgebra::{UnitQuaternion, Vector3};
use std::f64::consts::TAU;
use std::path::Path;

fn h(a: f64, period: f64, phase: f64) -> Box<dyn Signal> {
    Box::new(Harmonics(vec![Harmonic::with_period(a, period, phase)]))
}

/// A six-DOF motion with every DOF moving and a heading drift, about a centre 60 m aft and 25 m below the deck.
fn busy_vessel() -> VesselMotion {
    let rad = 1f64.to_radians();
    VesselMotion {
        p_centre_deck: Vector3::new(60.0, -4.0, -25.0),
        dof: Box::new(SixDof {
            surge: h(1.5, 11.0, 0.3),
            sway: h(2.0, 9.0, 1.1),
            heave: h(3.0, 10.0, -0.4),
            roll: h(6.0 * rad, 12.0, 0.2),
            pitch: h(3.0 * rad, 8.5, 2.0),
            yaw: Box::new(Sum(vec![
                h(2.0 * rad, 30.0, 0.0),
                Box::new(Drift {
                    start_s: 1.0,
                    rate: 0.5 * rad,
                    ramp_s: 4.0,
                    max_change: f64::INFINITY,
                }),
            ])),
        }),
        jumps: vec![],
    }
}

/// Checks v, a, ω, α of `motion` against central differences of its pose and of its own rates.
fn check_against_finite_differences(motion: &dyn DeckMotion, times: &[f64], tol: f64) {
    let dt = 1e-4;
    for &t in times {
        let (m, s0, p) = (motion.state(t - dt), motion.state(t), motion.state(t + dt));
        let pos = |s: &helistab_models::DeckState| s.iso_world_deck.translation.vector;
        let v_fd = (pos(&p) - pos(&m)) / (2.0 * dt);
        let a_fd = (pos(&p) - 2.0 * pos(&s0) + pos(&m)) / (dt * dt);
        let scale_v = 1.0 + s0.v_o_world.norm();
        let scale_a = 1.0 + s0.a_o_world.norm();
        assert!(
            (v_fd - s0.v_o_world).norm() < tol * scale_v,
            "v at t={t}: fd {v_fd} vs {}",
            s0.v_o_world
        );
        assert!(
            (a_fd - s0.a_o_world).norm() < 1e3 * tol * scale_a,
            "a at t={t}: fd {a_fd} vs {}",
            s0.a_o_world
        );
        // ω from the rotation's change: q(t+dt)·q(t−dt)⁻¹ = exp(ω·2dt) in the world frame.
        let dq: UnitQuaternion<f64> =
            p.iso_world_deck.rotation * m.iso_world_deck.rotation.inverse();
        let w_fd = dq.scaled_axis() / (2.0 * dt);
        assert!(
            (w_fd - s0.w_deck_world).norm() < tol * (1.0 + s0.w_deck_world.norm()),
            "ω at t={t}: fd {w_fd} vs {}",
            s0.w_deck_world
        );
        let alpha_fd = (p.w_deck_world - m.w_deck_world) / (2.0 * dt);
        assert!(
            (alpha_fd - s0.alpha_deck_world).norm() < tol * (1.0 + s0.alpha_deck_world.norm()),
            "α at t={t}: fd {alpha_fd} vs {}",
            s0.alpha_deck_world
        );
    }
}

#[test]
fn vessel_motion_rates_match_finite_differences_of_its_pose() {
    let v = busy_vessel();
    let times: Vec<f64> = (0..40).map(|i| 0.37 + 1.3 * i as f64).collect();
    check_against_finite_differences(&v, &times, 1e-6);
}

#[test]
fn vessel_at_rest_is_the_world_frame_and_pure_roll_about_an_offset_centre_is_a_circle() {
    let zero = || -> Box<dyn Signal> { Box::new(Zero) };
    let rest = VesselMotion {
        p_centre_deck: Vector3::new(10.0, 3.0, -20.0),
        dof: Box::new(SixDof {
            surge: zero(),
            sway: zero(),
            heave: zero(),
            roll: zero(),
            pitch: zero(),
            yaw: zero(),
        }),
        jumps: vec![],
    };
    let s = rest.state(3.0);
    assert_relative_eq!(
        s.iso_world_deck.translation.vector,
        Vector3::zeros(),
        epsilon = 1e-12
    );
    assert_relative_eq!(s.iso_world_deck.rotation.angle(), 0.0, epsilon = 1e-12);
    // Roll about a centre 10 m below: the deck origin moves on a circle of radius 10 m in the y–z plane; a
    // starboard-down roll leans the vessel to starboard, so the deck (above the centre) moves to starboard.
    let rad = 1f64.to_radians();
    let roll = VesselMotion {
        p_centre_deck: Vector3::new(0.0, 0.0, -10.0),
        dof: Box::new(SixDof {
            surge: zero(),
            sway: zero(),
            heave: zero(),
            roll: h(20.0 * rad, 8.0, 0.0),
            pitch: zero(),
            yaw: zero(),
        }),
        jumps: vec![],
    };
    let s = roll.state(2.0); // quarter period: φ = +20°
    let p = s.iso_world_deck.translation.vector;
    assert_relative_eq!(
        p,
        Vector3::new(
            0.0,
            10.0 * (20.0 * rad).sin(),
            -10.0 + 10.0 * (20.0 * rad).cos()
        ),
        epsilon = 1e-12
    );
    assert_relative_eq!(s.attitude().roll, 20.0 * rad, epsilon = 1e-12);
    // At the turning point ω = 0 and the tangential acceleration is α × r: |a| = 10·φ̈.
    let phi_dd = 20.0 * rad * (TAU / 8.0).powi(2);
    assert_relative_eq!(s.a_o_world.norm(), 10.0 * phi_dd, max_relative = 1e-12);
}

#[test]
fn drift_is_smooth_reaches_its_rate_and_stops_at_its_limit() {
    let d = Drift {
        start_s: 2.0,
        rate: 0.3,
        ramp_s: 5.0,
        max_change: 6.0,
    };
    assert_eq!(d.at(1.0), Channel::default());
    // After the ramp the rate is the final one; the change over the ramp is rate·ramp/2.
    let c = d.at(7.0);
    assert_relative_eq!(c.rate, 0.3, epsilon = 1e-12);
    assert_relative_eq!(c.value, 0.3 * 2.5, epsilon = 1e-12);
    // It stops at exactly max_change.
    assert_relative_eq!(d.at(100.0).value, 6.0, epsilon = 1e-12);
    assert_relative_eq!(d.at(100.0).rate, 0.0, epsilon = 1e-12);
    // Rate and acceleration are the derivatives of the value everywhere (C² through the blends).
    let eps = 1e-5;
    for i in 0..400 {
        let t = 0.05 * i as f64 + 0.013;
        let (m, c, p) = (d.at(t - eps), d.at(t), d.at(t + eps));
        assert!(
            ((p.value - m.value) / (2.0 * eps) - c.rate).abs() < 1e-8,
            "rate at {t}"
        );
        assert!(
            ((p.rate - m.rate) / (2.0 * eps) - c.accel).abs() < 1e-6,
            "accel at {t}"
        );
    }
}

#[test]
fn natural_spline_is_exact_for_lines_interpolates_knots_and_is_c2() {
    let t: Vec<f64> = (0..12).map(|i| (i as f64).powf(1.3)).collect();
    let line = CubicSpline::new(t.clone(), t.iter().map(|x| 2.0 - 0.5 * x).collect());
    for x in [0.2, 3.3, 11.0, 20.0] {
        let c = line.at(x);
        assert_relative_eq!(c.value, 2.0 - 0.5 * x, epsilon = 1e-12);
        assert_relative_eq!(c.rate, -0.5, epsilon = 1e-12);
        assert_relative_eq!(c.accel, 0.0, epsilon = 1e-12);
    }
    // At the end knots themselves it is still the spline (a replayed record starts at its first sample, moving);
    // beyond them the end value holds, at rest.
    for x in [t[0], t[t.len() - 1]] {
        assert_relative_eq!(line.at(x).rate, -0.5, epsilon = 1e-12);
    }
    for x in [t[0] - 1.0, t[t.len() - 1] + 1.0] {
        assert_eq!(line.at(x).rate, 0.0);
    }
    let y: Vec<f64> = t.iter().map(|x| (0.4 * x).sin()).collect();
    let s = CubicSpline::new(t.clone(), y.clone());
    for (k, (&tk, &yk)) in t.iter().zip(&y).enumerate() {
        assert_relative_eq!(s.at(tk).value, yk, epsilon = 1e-12);
        if k > 0 && k + 1 < t.len() {
            // Value, rate and acceleration continuous across an interior knot.
            let (l, r) = (s.at(tk - 1e-9), s.at(tk + 1e-9));
            assert!(
                (l.rate - r.rate).abs() < 1e-7 && (l.accel - r.accel).abs() < 1e-7,
                "C² at knot {k}"
            );
        }
    }
}

fn mru_columns(v: &VesselMotion, times: &[f64]) -> Vec<Vec<f64>> {
    let mut cols = vec![
        times.to_vec(),
        vec![],
        vec![],
        vec![],
        vec![],
        vec![],
        vec![],
    ];
    for &t in times {
        let [surge, sway, heave, roll, pitch, yaw] = v.dof.at(t);
        let vals = [
            roll.value.to_degrees(),
            pitch.value.to_degrees(),
            yaw.value.to_degrees(),
            surge.value,
            sway.value,
            heave.value,
        ];
        for (k, x) in vals.into_iter().enumerate() {
            cols[k + 1].push(x);
        }
    }
    cols
}

#[test]
fn mru_csv_round_trip_reproduces_the_motion_and_differentiates_consistently() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("mru.csv");
    let truth = busy_vessel();
    let times: Vec<f64> = (0..=1200).map(|i| 100.0 + 0.05 * i as f64).collect(); // 20 Hz for 60 s
    write_table(
        &path,
        &MRU_DISPLACEMENT_COLUMNS,
        &mru_columns(&truth, &times),
    )
    .unwrap();
    let record = load_mru_csv(&path).unwrap();
    assert_relative_eq!(record.duration_s, 60.0, epsilon = 1e-9);
    let replay = VesselMotion {
        p_centre_deck: truth.p_centre_deck,
        dof: Box::new(record.dof),
        jumps: vec![],
    };
    // Away from the natural ends the replay follows the truth (time shifted to the record's start).
    for i in 0..50 {
        let t = 5.0 + 1.0 * i as f64 + 0.025;
        let (a, b) = (replay.state(t), truth.state(t + 100.0));
        assert!(
            (a.iso_world_deck.translation.vector - b.iso_world_deck.translation.vector).norm()
                < 1e-4,
            "pose at {t}"
        );
        assert!((a.v_o_world - b.v_o_world).norm() < 1e-3, "velocity at {t}");
        assert!(
            (a.a_o_world - b.a_o_world).norm() < 2e-2 * (1.0 + b.a_o_world.norm()),
            "acceleration at {t}"
        );
    }
    // And the replay's own rates are the exact derivatives of its pose.
    let times: Vec<f64> = (0..30).map(|i| 1.0 + 1.9 * i as f64).collect();
    check_against_finite_differences(&replay, &times, 1e-6);
}

#[test]
fn mru_csv_with_accelerations_is_integrated_to_the_same_motion() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("mru_acc.csv");
    let truth = busy_vessel();
    let times: Vec<f64> = (0..=2400).map(|i| 0.05 * i as f64).collect(); // 20 Hz for 120 s
    let mut cols = vec![
        times.clone(),
        vec![],
        vec![],
        vec![],
        vec![],
        vec![],
        vec![],
    ];
    for &t in &times {
        let [surge, sway, heave, roll, pitch, yaw] = truth.dof.at(t);
        for (k, v) in [
            roll.value.to_degrees(),
            pitch.value.to_degrees(),
            yaw.value.to_degrees(),
            surge.accel,
            sway.accel,
            heave.accel,
        ]
        .into_iter()
        .enumerate()
        {
            cols[k + 1].push(v);
        }
    }
    let names = [
        "time_s",
        "roll_deg",
        "pitch_deg",
        "yaw_deg",
        "surge_acc_m_s2",
        "sway_acc_m_s2",
        "heave_acc_m_s2",
    ];
    write_table(&path, &names, &cols).unwrap();
    let record = load_mru_csv(&path).unwrap();
    let replay = VesselMotion {
        p_centre_deck: truth.p_centre_deck,
        dof: Box::new(record.dof),
        jumps: vec![],
    };
    // The replayed accelerations are the recorded ones (away from the natural ends), within 1 %.
    let mut worst: f64 = 0.0;
    for i in 0..100 {
        let t = 10.0 + i as f64;
        let (a, b) = (replay.dof.at(t), truth.dof.at(t));
        for d in 0..3 {
            worst = worst.max((a[d].accel - b[d].accel).abs() / (b[d].accel.abs() + 0.1));
        }
    }
    assert!(worst < 0.01, "worst relative acceleration error {worst}");
    // The displacement is the truth's up to a straight line (unknown initial velocity and position), removed from both.
    let detrend = |x: &[f64]| {
        let n = x.len() as f64;
        let (mt, mx) = (times.iter().sum::<f64>() / n, x.iter().sum::<f64>() / n);
        let stt: f64 = times.iter().map(|t| (t - mt).powi(2)).sum();
        let b = times
            .iter()
            .zip(x)
            .map(|(t, v)| (t - mt) * (v - mx))
            .sum::<f64>()
            / stt;
        times
            .iter()
            .zip(x)
            .map(|(t, v)| v - mx - b * (t - mt))
            .collect::<Vec<f64>>()
    };
    for d in 0..3 {
        let truth_x: Vec<f64> = times.iter().map(|&t| truth.dof.at(t)[d].value).collect();
        let replay_x: Vec<f64> = times.iter().map(|&t| replay.dof.at(t)[d].value).collect();
        let (a, b) = (detrend(&truth_x), detrend(&replay_x));
        let err = a
            .iter()
            .zip(&b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        assert!(err < 0.02, "DOF {d}: displacement error {err} m");
    }
    // Neither a displacement nor an acceleration for heave: the error names the column pair.
    std::fs::write(&path, "time_s,roll_deg,pitch_deg,yaw_deg,surge_m,sway_m\n0,0,0,0,0,0\n1,0,0,0,0,0\n2,0,0,0,0,0\n3,0,0,0,0,0\n").unwrap();
    let e = load_mru_csv(&path).unwrap_err().to_string();
    assert!(e.contains("heave_m") && e.contains("heave_acc_m_s2"), "{e}");
}

fn csv_error(text: &str) -> String {
    parse_table(Path::new("rec.csv"), text, &MRU_COLUMNS[..3], &[], 2)
        .unwrap_err()
        .to_string()
}

#[test]
fn csv_errors_name_file_line_and_column() {
    let e = csv_error("time_s,roll_deg\n0,1\n1,2\n");
    assert!(
        e.contains("rec.csv")
            && e.contains("line 1")
            && e.contains("pitch_deg")
            && e.contains("missing"),
        "{e}"
    );
    let e = csv_error("# comment\ntime_s,roll_deg,pitch_deg\n0,1,2\n1,x,2\n");
    assert!(
        e.contains("line 4") && e.contains("roll_deg") && e.contains("\"x\""),
        "{e}"
    );
    let e = csv_error("time_s,roll_deg,pitch_deg\n0,1,2\n1,NaN,2\n");
    assert!(
        e.contains("line 3") && e.contains("roll_deg") && e.contains("finite"),
        "{e}"
    );
    let e = csv_error("time_s,roll_deg,pitch_deg\n0,1,2\n1,1,2\n1,1,2\n");
    assert!(
        e.contains("line 4") && e.contains("time_s") && e.contains("increasing"),
        "{e}"
    );
    let e = csv_error("time_s,roll_deg,pitch_deg\n0,1,2\n1,1\n");
    assert!(e.contains("line 3"), "{e}");
    let e = csv_error("time_s,roll_deg,pitch_deg\n0,1,2\n");
    assert!(e.contains("at least 2"), "{e}");
}

#[test]
fn jonswap_matches_hand_values_and_integrates_to_hs_squared_over_16() {
    // γ = 1 is Pierson–Moskowitz: at the peak S = (5/16)·Hs²/ωp·e^(−5/4).
    let (hs, tp) = (4.0, 10.0);
    let wp = TAU / tp;
    assert_relative_eq!(
        jonswap(wp, hs, tp, 1.0),
        5.0 / 16.0 * hs * hs / wp * (-1.25f64).exp(),
        max_relative = 1e-12
    );
    // γ = 3.3: the peak is enhanced by γ and scaled by A_γ = 1 − 0.287 ln γ.
    let a_g = 1.0 - 0.287 * 3.3f64.ln();
    assert_relative_eq!(
        jonswap(wp, hs, tp, 3.3),
        a_g * 3.3 * jonswap(wp, hs, tp, 1.0),
        max_relative = 1e-12
    );
    for gamma in [1.0, 2.0, 3.3, 5.0] {
        let n = 200_000;
        let (lo, hi) = (0.05, 10.0);
        let dw = (hi - lo) / n as f64;
        let m0: f64 = (0..n)
            .map(|i| jonswap(lo + (i as f64 + 0.5) * dw, hs, tp, gamma) * dw)
            .sum();
        // A_γ is DNV's approximate normalisation: within 1.5 % for γ ≤ 5.
        assert_relative_eq!(m0, hs * hs / 16.0, max_relative = 0.015);
    }
}

fn wide_table() -> ResponseTable {
    // Unit heave response over a wide band; roll 2°/m lagging 90°.
    let omega: Vec<f64> = (0..=60).map(|i| 0.1 + 0.05 * i as f64).collect();
    let unit = |a: f64, ph: f64| {
        omega
            .iter()
            .map(|_| (a * ph.cos(), a * ph.sin()))
            .collect::<Vec<_>>()
    };
    ResponseTable {
        h: [
            unit(0.0, 0.0),
            unit(0.0, 0.0),
            unit(1.0, 0.0),
            unit(2f64.to_radians(), -std::f64::consts::FRAC_PI_2),
            unit(0.0, 0.0),
            unit(0.0, 0.0),
        ],
        omega,
    }
}

#[test]
fn sea_state_realisation_has_the_spectrum_variance_and_is_seeded() {
    let table = wide_table();
    let sea = SeaState {
        hs_m: 3.0,
        tp_s: 9.0,
        gamma: 3.3,
        components: 300,
        seed: 7,
    };
    let eta = sea.elevation(&table);
    // Sample variance over three hours at 0.25 s: m0 = Hs²/16 within sampling error (and band truncation).
    let n = 43_200;
    let samples: Vec<f64> = (0..n).map(|i| eta.at(0.25 * i as f64).value).collect();
    let mean = samples.iter().sum::<f64>() / n as f64;
    let var = samples.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
    assert_relative_eq!(var, 3.0 * 3.0 / 16.0, max_relative = 0.05);
    assert_relative_eq!(eta.mean_square(), 3.0 * 3.0 / 16.0, max_relative = 0.03);
    // Through the table: heave is the wave (|H| = 1, no lag), roll is 2°/m lagging a quarter period.
    let motion = sea.vessel_motion(&table);
    for t in [0.0, 13.7, 600.0] {
        assert_relative_eq!(motion.dof(2).at(t).value, eta.at(t).value, epsilon = 1e-12);
    }
    // Roll lags the wave by 90°: its value is the wave's rate scaled by 2°/m / ω per component; over the band its
    // mean square is (2°)² times the wave's.
    let roll_ms: f64 = (0..n)
        .map(|i| motion.dof(3).at(0.25 * i as f64).value.powi(2))
        .sum::<f64>()
        / n as f64;
    assert_relative_eq!(
        roll_ms,
        2f64.to_radians().powi(2) * var,
        max_relative = 0.05
    );
    // The shared-phase evaluation equals the per-DOF sums, and a vessel driven by it passes the finite-difference
    // check.
    use helistab_models::deck_motion::Dof6;
    for t in [0.3, 77.7, 512.0] {
        let all = motion.at(t);
        for (d, c) in all.iter().enumerate() {
            let h = motion.dof(d).at(t);
            assert!(
                (c.value - h.value).abs() < 1e-12
                    && (c.rate - h.rate).abs() < 1e-12
                    && (c.accel - h.accel).abs() < 1e-12
            );
        }
    }
    let vessel = VesselMotion {
        p_centre_deck: Vector3::new(110.0, 0.0, -28.0),
        dof: Box::new(motion.clone()),
        jumps: vec![],
    };
    check_against_finite_differences(&vessel, &[3.0, 50.5, 333.3], 1e-6);
    // Identical seeds give identical output; another seed another realisation.
    let again = sea.elevation(&table);
    assert_eq!(eta, again);
    let other = SeaState { seed: 8, ..sea }.elevation(&table);
    assert_ne!(eta.at(100.0).value, other.at(100.0).value);
}

#[test]
fn response_table_loads_and_interpolates_the_complex_rao() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("rao.csv");
    let mut names = vec!["omega_rad_s".to_string()];
    for d in ["surge", "sway", "heave", "roll", "pitch", "yaw"] {
        names.push(format!("{d}_amp"));
        names.push(format!("{d}_phase_deg"));
    }
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    // Roll: 1°/m at phase 170° then 1°/m at −170°: interpolating the complex value goes through 180°, not 0°.
    let mut cols = vec![vec![0.5, 1.0]];
    for d in 0..6 {
        cols.push(vec![1.0, 1.0]);
        cols.push(if d == 3 {
            vec![170.0, -170.0]
        } else {
            vec![0.0, 0.0]
        });
    }
    write_table(&path, &refs, &cols).unwrap();
    let table = ResponseTable::load(&path).unwrap();
    let (amp, phase) = table.at(3, 0.75);
    assert_relative_eq!(phase.abs(), std::f64::consts::PI, epsilon = 1e-12);
    assert_relative_eq!(
        amp,
        1f64.to_radians() * 10f64.to_radians().cos(),
        max_relative = 1e-12
    );
    assert_eq!(table.at(2, 2.0), (0.0, 0.0), "zero outside the band");
}

#[test]
fn froya_matches_hand_values_its_inertial_range_and_its_realisation() {
    // Hand value, U0 = 10 m/s, z = 10 m, f = 0.01 Hz: f̃ = 1.72, S = 320/(1 + 1.72^0.468)^(5/1.404) = 16.76.
    let m = Froya { u0: 10.0 };
    assert_relative_eq!(m.spectrum(0.01, 10.0), 16.76, max_relative = 2e-3);
    // Inertial subrange: S ∝ f^(−5/3) at high frequency.
    let ratio = m.spectrum(2000.0, 10.0) / m.spectrum(1000.0, 10.0);
    assert_relative_eq!(ratio, 2f64.powf(-5.0 / 3.0), max_relative = 0.01);
    // The mean profile and its inverse.
    let c = 0.0573 * (1.0f64 + 0.148 * 10.0).sqrt();
    assert_relative_eq!(
        m.mean_at(40.0),
        10.0 * (1.0 + c * 4f64.ln()),
        max_relative = 1e-12
    );
    let back = Froya::with_mean_at(m.mean_at(40.0), 40.0);
    assert_relative_eq!(back.u0, 10.0, max_relative = 1e-10);
    // A realisation's σ² equals the spectrum integrated over the realised band.
    let z = 40.0;
    let w = TurbulentWind::froya(15.0, z, Box::new(Zero), 0.0, 600.0, 256, 1.0, 3);
    let model = Froya::with_mean_at(15.0, z);
    let n = 20_000;
    let (lo, hi) = ((1.0f64 / 600.0).ln(), 2f64.ln());
    let integral: f64 = (0..n)
        .map(|i| {
            let lf = lo + (i as f64 + 0.5) * (hi - lo) / n as f64;
            let f = lf.exp();
            model.spectrum(f, z) * f * (hi - lo) / n as f64
        })
        .sum();
    assert_relative_eq!(w.sigma_u * w.sigma_u, integral, max_relative = 0.05);
    // Seeds.
    let same = TurbulentWind::froya(15.0, z, Box::new(Zero), 0.0, 600.0, 256, 1.0, 3);
    assert_eq!(w.v_air_world(123.4), same.v_air_world(123.4));
    let other = TurbulentWind::froya(15.0, z, Box::new(Zero), 0.0, 600.0, 256, 1.0, 4);
    assert_ne!(w.v_air_world(123.4), other.v_air_world(123.4));
    // The normalised gust has unit variance.
    let g: Vec<f64> = (0..6000)
        .map(|i| w.gust_normalised(0.5 * i as f64))
        .collect();
    let var = g.iter().map(|x| x * x).sum::<f64>() / g.len() as f64;
    assert_relative_eq!(var, 1.0, max_relative = 0.3);
}

#[test]
fn lift_fluctuation_has_its_spread_and_gust_correlation() {
    let f = LiftFluctuation::new(0.1, 0.0, 1.0, 30.0, 5);
    let n = 100_000;
    let x: Vec<f64> = (0..n)
        .map(|i| f.factor(0.1 * i as f64, 0.0) - 1.0)
        .collect();
    let sd = (x.iter().map(|v| v * v).sum::<f64>() / n as f64).sqrt();
    assert_relative_eq!(sd, 0.1, max_relative = 0.05);
    // Fully correlated: the factor follows the gust exactly.
    let g = LiftFluctuation::new(0.1, 1.0, 1.0, 30.0, 5);
    assert_relative_eq!(g.factor(3.0, 1.5), 1.15, epsilon = 1e-12);
    assert_eq!(LiftFluctuation::new(0.1, 0.0, 1.0, 30.0, 5), f, "seeded");
}

#[test]
fn wind_csv_unwraps_the_direction_and_rejects_negative_speeds() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("wind.csv");
    std::fs::write(
        &path,
        "time_s,speed_m_s,from_deg\n0,10,358\n1,10,359\n2,10,1\n3,10,2\n",
    )
    .unwrap();
    let w = load_wind_csv(&path).unwrap();
    // Halfway between 359° and 1° the wind is from 0°: air moving aft (+x).
    let v = w.v_air_world(1.5);
    assert!(v.x > 9.99 && v.y.abs() < 0.05, "{v}");
    std::fs::write(
        &path,
        "time_s,speed_m_s,from_deg\n0,10,0\n1,-1,0\n2,10,0\n3,10,0\n",
    )
    .unwrap();
    let e = load_wind_csv(&path).unwrap_err().to_string();
    assert!(
        e.contains("wind.csv") && e.contains("line 3") && e.contains("speed_m_s"),
        "{e}"
    );
}

/// A wind record must keep to one direction format: a signed value (−3°) then a 0–360° one (359°) is refused at
/// the second, named by line and column; each format alone replays the same wind.
#[test]
fn wind_csv_refuses_mixed_direction_formats_and_replays_both_alike() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("wind.csv");
    std::fs::write(
        &path,
        "time_s,speed_m_s,from_deg\n0,10,-3\n1,10,2\n2,10,359\n3,10,1\n",
    )
    .unwrap();
    let e = load_wind_csv(&path).unwrap_err().to_string();
    assert!(e.contains("line 4") && e.contains("from_deg"), "{e}");
    std::fs::write(
        &path,
        "time_s,speed_m_s,from_deg\n0,10,-3\n1,10,2\n2,10,-1\n3,10,1\n",
    )
    .unwrap();
    let signed = load_wind_csv(&path).unwrap();
    std::fs::write(
        &path,
        "time_s,speed_m_s,from_deg\n0,10,357\n1,10,2\n2,10,359\n3,10,1\n",
    )
    .unwrap();
    let wrapped = load_wind_csv(&path).unwrap();
    for k in 0..=30 {
        let t = 0.1 * k as f64;
        let (a, b) = (signed.v_air_world(t), wrapped.v_air_world(t));
        assert!((a - b).norm() < 1e-9, "t {t}: {a} {b}");
    }
}

/// A sea state's six motions sampled once (the run's form) are its direct sums to 1e-6 of each DOF's own RMS, in
/// value, rate and acceleration, over a 20-min realisation; and a turbulent wind's tabulated speed is its direct one.
#[test]
fn tabulated_sea_state_and_gusts_are_their_direct_sums() {
    use helistab_models::deck_motion::Dof6;
    let table = wide_table();
    let sea = SeaState {
        hs_m: 6.0,
        tp_s: 11.0,
        gamma: 3.3,
        components: 200,
        seed: 5,
    };
    let direct = sea.vessel_motion(&table);
    let sampled = sea.vessel_motion(&table).tabulated(0.0, 1200.0);
    let times: Vec<f64> = (0..120_000).map(|k| k as f64 * 0.01 + 0.003).collect();
    for d in [2, 3] {
        let (mut rms, mut err) = ([0.0f64; 3], [0.0f64; 3]);
        for &t in &times {
            let (a, b) = (direct.at(t)[d], sampled.at(t)[d]);
            for (k, (x, y)) in [(a.value, b.value), (a.rate, b.rate), (a.accel, b.accel)]
                .into_iter()
                .enumerate()
            {
                rms[k] += x * x / times.len() as f64;
                err[k] = err[k].max((x - y).abs());
            }
        }
        for k in 0..3 {
            assert!(
                err[k] < 1e-6 * rms[k].sqrt(),
                "DOF {d}: {err:?} against RMS² {rms:?}"
            );
        }
    }
    let wind = |tabulate: bool| {
        let w = TurbulentWind::froya(20.0, 40.0, Box::new(Constant(0.5)), 0.0, 600.0, 200, 1.0, 3);
        if tabulate {
            w.tabulated(1200.0)
        } else {
            w
        }
    };
    let (direct, sampled) = (wind(false), wind(true));
    let worst = times
        .iter()
        .map(|&t| (direct.speed(t) - sampled.speed(t)).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-6 * direct.sigma_u, "{worst} m/s");
    // Past the table the direct sum answers.
    assert_eq!(direct.speed(1300.0), sampled.speed(1300.0));
}
