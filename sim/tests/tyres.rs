//! The tyre law in the scene: the helicopter's rocking on its tyres against the linear modal model of a rigid body
//! on those springs (`helistab_analytic::rocking_modes`), and braked tyres that hold on a deck that keeps moving.

use helistab_analytic::{rocking_modes, tyre_matrices, TyreMount, STANDARD_GRAVITY};
use helistab_models::{
    AngleProfile, DeckMotion, HelicopterModel, Helideck, Placement, SingleAxisRotation,
};
use helistab_sim::{tyre_mounts, Scene, SolverSettings};
use nalgebra::{DVector, Unit, Vector2, Vector3};
use std::path::Path;

fn reference() -> HelicopterModel {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/helicopters");
    let m = HelicopterModel::load(
        &dir.join("reference.urdf"),
        Some(&dir.join("reference.toml")),
    )
    .unwrap();
    assert!(m.tyres.is_some() && m.oleos.is_none());
    m
}

fn mounts(m: &HelicopterModel) -> [TyreMount; 3] {
    tyre_mounts(m, STANDARD_GRAVITY).expect("the reference type has tyres")
}

fn still() -> SingleAxisRotation {
    SingleAxisRotation {
        axis_deck: Unit::new_unchecked(Vector3::x()),
        pivot_deck: Vector3::zeros(),
        profile: AngleProfile::Still,
    }
}

/// A roll moment held for one step sets the helicopter rocking; its roll and sway then follow the linear model
/// M·q̈ + C·q̇ + K·q = 0 from the same start, integrated here by RK4 at a thousandth of the step.
#[test]
fn rocking_follows_the_modal_model_of_a_body_on_its_tyres() {
    let m = reference();
    // Measured 3.0 % of the peak, at the end: the explicit step's tyre forces make the rocking decay ≈ 5 % faster.
    // The decay measured 5 % high.
    rocking_against_the_modal_model(&m, 3.0, 0.05, 0.1);
}

/// The same with the wheels on their oleo struts (the AS332 L2-like type: struts about a quarter of the tyres'
/// stiffness), against the modal model with a coordinate per strut. Measured: roll and sway within 4.4 % of their
/// peaks over 8 s, the rocking at 0.811 Hz against the model's 0.818 Hz, its decay 4 % below the model's.
#[test]
fn rocking_on_oleos_follows_the_modal_model_with_struts() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/helicopters");
    let m =
        HelicopterModel::load(&dir.join("as332l2.urdf"), Some(&dir.join("as332l2.toml"))).unwrap();
    assert!(m.tyres.is_some() && m.oleos.is_some());
    rocking_against_the_modal_model(&m, 8.0, 0.05, 0.1);
}

/// Rocks `m` by a roll moment held for one step, for `duration_s`, and holds its roll and the sway of its (sprung) CoG within
/// `tolerance` of their peaks of the linear model's, its rocking frequency within 1 % of the model's nearest mode,
/// and its decay within `decay_tolerance` of the model's by the same estimate.
fn rocking_against_the_modal_model(
    m: &HelicopterModel,
    duration_s: f64,
    tolerance: f64,
    decay_tolerance: f64,
) {
    let settings = SolverSettings::default();
    let deck = still();
    let g = Vector3::new(0.0, 0.0, -STANDARD_GRAVITY);
    let mut scene = Scene::new(
        m,
        &Helideck::circle(22.0, Vector2::new(4.0, 0.0)),
        &Placement::default(),
        &deck.state(0.0),
        0.6,
        &settings,
        g,
    );
    let dt = settings.dt;
    let torque_x = 4.0e4; // N·m for one step: a roll rate of ≈ 0.02 rad/s.
    let steps = (duration_s / dt) as usize;
    let mut sim_roll = Vec::with_capacity(steps);
    let p_cog0 = scene.p_cog_world();
    for k in 1..=steps {
        let tau = if k == 1 { torque_x } else { 0.0 };
        let r = scene.step(&deck.state(k as f64 * dt), &[], Vector3::new(tau, 0.0, 0.0));
        let theta = r.iso_deck_body().rotation.scaled_axis();
        let sway = scene.p_cog_world().y - p_cog0.y;
        sim_roll.push((theta.x, sway));
    }

    // The linear model from rest with the same moment over the first step. The scene's CoG is the sprung body's
    // (split from the wheels when they are on struts), so its sway is that point's: u + θ × r_f.
    let mounts = mounts(m);
    let (mm, cm, km) = tyre_matrices(m.mass, &m.inertia_cog_body, &mounts);
    let n = mm.nrows();
    let r_f = if m.oleos.is_some() {
        helistab_sim::split_mass(m).fuselage_cog_body - m.p_cog_body
    } else {
        Vector3::zeros()
    };
    let m_inv = mm.try_inverse().unwrap();
    let rhs = |q: &DVector<f64>, v: &DVector<f64>, f: &DVector<f64>| {
        (v.clone(), &m_inv * (f - &cm * v - &km * q))
    };
    let (mut q, mut v) = (DVector::zeros(n), DVector::zeros(n));
    let sub = 1000;
    let h = dt / sub as f64;
    let mut lin_roll = Vec::with_capacity(steps);
    for k in 1..=steps {
        let mut f = DVector::zeros(n);
        if k == 1 {
            f[3] = torque_x;
        }
        for _ in 0..sub {
            let (k1q, k1v) = rhs(&q, &v, &f);
            let (k2q, k2v) = rhs(&(&q + &k1q * (h / 2.0)), &(&v + &k1v * (h / 2.0)), &f);
            let (k3q, k3v) = rhs(&(&q + &k2q * (h / 2.0)), &(&v + &k2v * (h / 2.0)), &f);
            let (k4q, k4v) = rhs(&(&q + &k3q * h), &(&v + &k3v * h), &f);
            q += (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (h / 6.0);
            v += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0);
        }
        let theta = Vector3::new(q[3], q[4], q[5]);
        let sway = q[1] + theta.cross(&r_f).y;
        lin_roll.push((q[3], sway));
    }
    // The largest departure of the simulation from the linear model in one coordinate, and that coordinate's peak.
    let departure = |pick: fn(&(f64, f64)) -> f64| {
        let peak = lin_roll.iter().map(|x| pick(x).abs()).fold(0.0, f64::max);
        let worst = sim_roll
            .iter()
            .zip(&lin_roll)
            .map(|(s, l)| (pick(s) - pick(l)).abs())
            .fold(0.0, f64::max);
        (worst, peak)
    };
    let (worst_roll, peak_roll) = departure(|x| x.0);
    let (worst_sway, peak_sway) = departure(|x| x.1);
    eprintln!(
        "roll departs by {:.1} % of its peak, sway by {:.1} %",
        100.0 * worst_roll / peak_roll,
        100.0 * worst_sway / peak_sway
    );
    assert!(
        worst_roll < tolerance * peak_roll,
        "roll departs from the modal model by {worst_roll:.3e} rad, peak {peak_roll:.3e} rad"
    );
    assert!(
        worst_sway < tolerance * peak_sway,
        "sway departs by {worst_sway:.3e} m, peak {peak_sway:.3e} m"
    );

    // The roll's zero crossings give the period of the rocking mode the modal model predicts, and its decay
    // that mode's damping.
    let modes = rocking_modes(m.mass, &m.inertia_cog_body, &mounts);
    let crossings: Vec<f64> = sim_roll
        .windows(2)
        .enumerate()
        .filter(|(_, w)| w[0].0 > 0.0 && w[1].0 <= 0.0)
        .map(|(k, w)| (k as f64 + 1.0 + w[0].0 / (w[0].0 - w[1].0)) * dt)
        .collect();
    assert!(crossings.len() >= 3, "{crossings:?}");
    let period = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    let f_sim = 1.0 / period;
    let nearest = modes
        .iter()
        .min_by(|a, b| {
            (a.frequency_hz - f_sim)
                .abs()
                .total_cmp(&(b.frequency_hz - f_sim).abs())
        })
        .unwrap();
    // The decay of the roll's positive peaks, as a damping ratio, by the same estimate on both (a sway-dominant
    // mode rides on the roll and biases it alike), over the peaks above 5 % of the largest: the oleo scene comes to
    // rest 5.6e-6 rad off zero (1 % of its peak; the model at 1e-7), and peaks near that floor would read its
    // offset as slower decay.
    let decay = |roll: &[(f64, f64)]| {
        let peaks: Vec<f64> = roll
            .windows(3)
            .filter(|w| w[1].0 > w[0].0 && w[1].0 >= w[2].0 && w[1].0 > 0.0)
            .map(|w| w[1].0)
            .collect();
        let largest = peaks.iter().copied().fold(0.0, f64::max);
        let from = peaks.iter().position(|&p| p == largest).unwrap_or(0);
        let live: Vec<f64> = peaks[from..]
            .iter()
            .copied()
            .take_while(|&p| p >= 0.05 * largest)
            .collect();
        let n = (live.len() - 1) as f64;
        (live[0] / live[live.len() - 1]).ln() / (std::f64::consts::TAU * n)
    };
    let (zeta_sim, zeta_lin) = (decay(&sim_roll), decay(&lin_roll));
    eprintln!("rocking {f_sim:.4} Hz, decay ζ {zeta_sim:.4} (linear model {zeta_lin:.4}); modes {modes:?}");
    assert!(
        (f_sim - nearest.frequency_hz).abs() < 0.01 * nearest.frequency_hz,
        "rocking at {f_sim:.3} Hz, the nearest mode at {:.3} Hz (modes {modes:?})",
        nearest.frequency_hz
    );
    assert!(
        (zeta_sim - zeta_lin).abs() < decay_tolerance * zeta_lin,
        "rocking decays as ζ = {zeta_sim:.4}, the linear model as {zeta_lin:.4}"
    );
}

/// On a deck rolling ±3° at 0.1 Hz for ten minutes the in-plane demand swings and the tyres strain, but no
/// footprint moves: the brakes hold while the friction demand is below μ·N.
#[test]
fn braked_tyres_hold_on_a_deck_that_keeps_moving() {
    let m = reference();
    let mut settings = SolverSettings::default();
    settings.deck_frame = true;
    let deck = SingleAxisRotation {
        axis_deck: Unit::new_unchecked(Vector3::x()),
        pivot_deck: Vector3::new(0.0, 0.0, -20.0),
        profile: AngleProfile::Harmonic {
            amplitude: 3f64.to_radians(),
            period_s: 10.0,
        },
    };
    let g = Vector3::new(0.0, 0.0, -STANDARD_GRAVITY);
    let mut scene = Scene::new(
        &m,
        &Helideck::circle(22.0, Vector2::new(4.0, 0.0)),
        &Placement::default(),
        &deck.state(0.0),
        0.6,
        &settings,
        g,
    );
    let steps = (600.0 / settings.dt) as u64;
    let (mut slip, mut strain) = (0.0f64, 0.0f64);
    for k in 1..=steps {
        let r = scene.step(&deck.state(k as f64 * settings.dt), &[], Vector3::zeros());
        for w in &r.wheels {
            slip = slip.max(w.slip_deck.norm());
            strain = strain.max(w.friction_deck.norm() / w.normal);
        }
    }
    assert!(
        strain > 0.02,
        "the deck must load the tyres sideways: {strain}"
    );
    assert!(
        strain < 0.5 * 0.6,
        "and stay well inside the cone: {strain}"
    );
    assert_eq!(slip, 0.0, "a footprint moved by {slip:.3e} m");
}
