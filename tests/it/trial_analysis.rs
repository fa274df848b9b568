//! Trial analysis against a synthetic trial with known truth: the s76 type on a deck in six-DOF motion, 5 min with
//! rotors stationary then 5 min at MPOG in a 10 m/s head wind with a 4° updraft and a ±20 % lift fluctuation. The
//! "measured" wheel loads are the exact quasi-static reactions (the rigid-body analytic model) plus noise (σ 50 N,
//! 0.1 % of a 50 kN load cell) and a bias (+50 N on P); the "modelled" a_z carries MRU noise (σ 0.01 m/s²). The
//! analysis must recover the mass within 0.5 %, the mean lift within 2 %, the updraft within 1°, and ROS_exp (1 s
//! moving average) within 0.01 of the true ROS (Eq. 1 on the true loads, a different formula from Eq. 16's).

use helistab::trial::analysis::{
    correlation, fit_mass, inferred_lift, lateral_force_equivalent, lift_stats, moving_average,
    ros_exp, updraft_for_lift, TrialSample,
};
use helistab::trial::resample::{linear_at, overlap};
use helistab_analytic::normal_reactions;
use helistab_analytic::ros_all;
use helistab_analytic::{Fidelity, Geometry, LoadState, PointForce};
use helistab_models::forces::lift_fluctuation::LiftFluctuation;
use helistab_models::forces::relative_wind::RelativeWind;
use helistab_models::signal::{Harmonic, Harmonics, Signal, Zero};
use helistab_models::GaussianNoise;
use helistab_models::RotorState;
use helistab_models::{DeckMotion, HelicopterModel, Placement, SixDof, VesselMotion};
use nalgebra::Vector3;
use std::path::Path;

const G: f64 = 9.80665;

fn s76() -> HelicopterModel {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/helicopters");
    helistab_models::HelicopterModel::load(&dir.join("s76.urdf"), Some(&dir.join("s76.toml")))
        .unwrap()
}

fn h(a: f64, period: f64, phase: f64) -> Box<dyn Signal> {
    Box::new(Harmonics(vec![Harmonic::with_period(a, period, phase)]))
}

#[test]
fn synthetic_trial_recovers_mass_lift_updraft_and_ros() {
    let model = s76();
    let aero = model.aero.unwrap();
    let g = model.geometry();
    let rad = 1f64.to_radians();
    let deck = VesselMotion {
        p_centre_deck: Vector3::new(100.0, 0.0, -25.0),
        dof: Box::new(SixDof {
            surge: Box::new(Zero),
            sway: h(0.5, 12.0, 0.3),
            heave: h(1.5, 9.0, 0.0),
            roll: h(4.0 * rad, 10.0, 1.0),
            pitch: h(2.0 * rad, 11.0, 2.0),
            yaw: Box::new(Zero),
        }),
        jumps: vec![],
    };
    let iso_deck_body = Placement::default().iso_deck_body();
    let theta_u = 4.0 * rad;
    let fluctuation = LiftFluctuation::new(0.1, 0.0, 1.0, 30.0, 3);
    let mut noise = GaussianNoise::new(7, 3);
    let (mut samples, mut truth_ros) = (Vec::new(), Vec::new());
    let mut true_lift_normal = Vec::new();
    for k in 0..6000 {
        let t = 0.1 * k as f64;
        let mpog = t >= 300.0;
        let kin = deck.state(t).kinematics_at(
            &iso_deck_body,
            &model.p_cog_body,
            Vector3::new(0.0, 0.0, -G),
        );
        let f = kin.f_specific_body();
        // 10 m/s head wind with the updraft, in the body frame (the helicopter faces the bow, deck motion small).
        let wind = RelativeWind::from_body(Vector3::new(10.0, 0.0, 10.0 * theta_u.tan()));
        let rotors = RotorState {
            mpog,
            lift_factor: fluctuation.factor(t, 0.0),
            ..RotorState::default()
        };
        let loads = aero.loads(&wind, 1.225, &rotors);
        if mpog {
            true_lift_normal.push(loads.forces[1].force_body.z);
        }
        let moments = [
            kin.fidelity_moment_body(Fidelity::RigidBody, &model.inertia_cog_body),
            loads.moments_body[0],
        ];
        let load = LoadState {
            mass: model.mass,
            f_specific_body: f,
            forces: &loads.forces,
            moments_body: &moments,
        };
        let r = normal_reactions(g, &load).unwrap().f_r;
        let tip = ros_all(g, &load).unwrap();
        truth_ros.push(tip.ros);
        let sigma = 50.0;
        let measured = [
            r[0] + sigma * noise.normal(),
            r[1] + 50.0 + sigma * noise.normal(),
            r[2] + sigma * noise.normal(),
        ];
        samples.push(TrialSample {
            t,
            loads: measured,
            a_z: -f.z + 0.01 * noise.normal(),
            mpog,
        });
    }
    // Mass, from the rotors-stationary half.
    let fit = fit_mass(samples.iter().filter(|s| !s.mpog)).unwrap();
    let rel = (fit.mass_kg - model.mass) / model.mass;
    assert!(
        rel.abs() < 0.005,
        "mass {:.1} kg vs {} ({:+.3} %)",
        fit.mass_kg,
        model.mass,
        100.0 * rel
    );
    assert!((fit.mass_kg - model.mass).abs() < 4.0 * fit.iid_std_error_kg + 0.002 * model.mass);
    // Lift, from the MPOG half.
    let lift = inferred_lift(samples.iter().filter(|s| s.mpog), fit.mass_kg);
    let stats = lift_stats(&lift).unwrap();
    let true_mean = true_lift_normal.iter().sum::<f64>() / true_lift_normal.len() as f64;
    let rel = (stats.mean_n - true_mean) / true_mean;
    assert!(
        rel.abs() < 0.02,
        "lift {:.0} N vs {true_mean:.0} N ({:+.2} %)",
        stats.mean_n,
        100.0 * rel
    );
    // The ±20 % fluctuation (σ 10 %) is seen through the load noise.
    assert!(
        (0.15..0.3).contains(&stats.fluctuation_2sigma),
        "±{:.3}",
        stats.fluctuation_2sigma
    );
    // Updraft, from the mean lift.
    let found = updraft_for_lift(&aero, 10.0, 0.0, stats.mean_n).expect("an updraft angle matches");
    assert!(
        (found - theta_u).abs() < 1.0 * rad,
        "θ_u {:.2}° vs 4°",
        found.to_degrees()
    );
    // ROS_exp with the fitted mass, read through a 1 s moving average, against the truth read the same way.
    let mut worst: f64 = 0.0;
    for axis in 0..3 {
        let exp: Vec<f64> = samples
            .iter()
            .map(|s| ros_exp(g, s.loads, fit.mass_kg, s.a_z)[axis].unwrap())
            .collect();
        let truth: Vec<f64> = truth_ros.iter().map(|r| r[axis]).collect();
        let (exp, truth) = (moving_average(&exp, 11), moving_average(&truth, 11));
        worst = exp
            .iter()
            .zip(&truth)
            .map(|(a, b)| (a - b).abs())
            .fold(worst, f64::max);
    }
    assert!(worst < 0.01, "max |ROS_exp − ROS| = {worst}");
    eprintln!(
        "mass {:.1} ± {:.1} kg; lift {:.0} N (true {true_mean:.0}), ±{:.3}; θ_u {:.2}°; max |ΔROS| {worst:.4}",
        fit.mass_kg,
        fit.iid_std_error_kg,
        stats.mean_n,
        stats.fluctuation_2sigma,
        found.to_degrees()
    );
}

#[test]
fn channels_align_on_their_overlap_and_interpolate_linearly() {
    let a = [0.0, 1.0, 2.0, 3.0];
    let b = [0.5, 1.5, 2.5, 3.5, 4.5];
    assert_eq!(overlap(&[&a, &b]), Some((0.5, 3.0)));
    assert_eq!(overlap(&[&[0.0, 1.0], &[2.0, 3.0]]), None, "no common span");
    assert_eq!(
        linear_at(&a, &[0.0, 10.0, 20.0, 30.0], &[0.5, 2.25, 3.0]),
        vec![5.0, 22.5, 30.0]
    );
}

/// FLAT (section 7.1.5) from reactions solved by the analytic statics equals the closed form of its derivation,
/// F_lat = m·f_y − M_x,other / CGZ (M_x of every load but the wheels' and the CoG's, about the body x axis through N),
/// with an off-centre CoG, a lateral deck acceleration and a side force high on the fuselage; and a side force the
/// model lacks appears in FLAT_exp − FLAT_mod as F·h / CGZ.
#[test]
fn lateral_force_equivalent_matches_the_moment_balance() {
    let g = Geometry::tricycle(5.0, 1.2, 4.2, 0.08, 1.6).unwrap();
    let (mass, f) = (5000.0, Vector3::new(0.4, 1.3, -9.5));
    let side = PointForce {
        force_body: Vector3::new(120.0, 700.0, -300.0),
        p_body: Vector3::new(2.5, 0.2, 3.8),
    };
    let torque = Vector3::new(-900.0, 150.0, 2000.0);
    let forces = [side];
    let moments = [torque];
    let load = LoadState {
        mass,
        f_specific_body: f,
        forces: &forces,
        moments_body: &moments,
    };
    let r = normal_reactions(&g, &load).unwrap();
    let flat = lateral_force_equivalent(&g, r.f_r, mass, load.a_z());
    let m_x_other = side.p_body.cross(&side.force_body).x + torque.x;
    let closed = mass * f.y - m_x_other / g.cgz();
    assert!(
        (flat - closed).abs() < 1e-9 * closed.abs(),
        "{flat} vs {closed}"
    );
    // Without the side force (the model), the residual is the side force's moment over CGZ.
    let bare = LoadState {
        mass,
        f_specific_body: f,
        forces: &[],
        moments_body: &moments,
    };
    let r_mod = normal_reactions(&g, &bare).unwrap();
    let residual = flat - lateral_force_equivalent(&g, r_mod.f_r, mass, bare.a_z());
    let expected = -side.p_body.cross(&side.force_body).x / g.cgz();
    assert!(
        (residual - expected).abs() < 1e-9 * expected.abs(),
        "{residual} vs {expected}"
    );
}

#[test]
fn correlation_is_pearsons() {
    let a = [1.0, 2.0, 3.0, 4.0];
    assert!((correlation(&a, &[2.0, 4.0, 6.0, 8.0]).unwrap() - 1.0).abs() < 1e-12);
    assert!((correlation(&a, &[8.0, 6.0, 4.0, 2.0]).unwrap() + 1.0).abs() < 1e-12);
    // By hand: a − 2.5 = (−1.5, −0.5, 0.5, 1.5), b − 1 = (1, −1, −1, 1): Σ = 0.
    assert!(correlation(&a, &[2.0, 0.0, 0.0, 2.0]).unwrap().abs() < 1e-12);
    assert_eq!(correlation(&a, &[1.0; 4]), None);
}
