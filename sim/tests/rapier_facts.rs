//! The scene against statics, and the eight facts about rapier3d-f64 0.36.1 measured on this scene
//! (foundation issue). Each `fact_*` test fails if the problem its setting avoids comes back; where a test also
//! shows the rapier default misbehaving, that half documents why the setting exists.

use helistab_analytic::normal_reactions;
use helistab_analytic::references::static_roll_tip_angle_ns;
use helistab_analytic::Wheel;
use helistab_analytic::{LoadState, STANDARD_GRAVITY};
use helistab_models::{
    load_urdf, AngleProfile, DeckMotion, HelicopterModel, Placement, SingleAxisRotation,
};
use helistab_sim::{OnsetDetector, OnsetKind, PointForceWorld, Scene, SolverSettings, StepReadout};
use nalgebra::{Unit, Vector3};
use std::path::Path;

fn reference() -> HelicopterModel {
    load_urdf(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/helicopters/reference.urdf"),
    )
    .unwrap()
}

fn g_world() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, -STANDARD_GRAVITY)
}

/// Starboard-down roll about the deck's longitudinal axis through N.
fn roll(profile: AngleProfile) -> SingleAxisRotation {
    SingleAxisRotation {
        axis_deck: Unit::new_unchecked(-Vector3::x()),
        pivot_deck: Vector3::zeros(),
        profile,
    }
}

fn still() -> SingleAxisRotation {
    roll(AngleProfile::Ramp {
        hold_s: 1e9,
        rate: 1.0,
        max: 1.0,
    })
}

/// Runs `steps` steps; `forces(k)` gives the external forces of step k (1-based).
fn run(
    model: &HelicopterModel,
    motion: &dyn DeckMotion,
    mu: f64,
    settings: SolverSettings,
    steps: u64,
    forces: impl Fn(u64) -> Vec<PointForceWorld>,
) -> Vec<StepReadout> {
    let mut scene = Scene::new(
        model,
        &helistab_models::Helideck::circle(22.0, nalgebra::Vector2::new(4.0, 0.0)),
        &Placement::default(),
        &motion.state(0.0),
        mu,
        &settings,
        g_world(),
    );
    (1..=steps)
        .map(|k| {
            scene.step(
                &motion.state(k as f64 * settings.dt),
                &forces(k),
                Vector3::zeros(),
            )
        })
        .collect()
}

fn weight(model: &HelicopterModel) -> f64 {
    model.mass * STANDARD_GRAVITY
}

/// Static wheel loads of the level deck, N, P, S.
fn level_statics(model: &HelicopterModel) -> [f64; 3] {
    let load = LoadState::motion_only(model.mass, Vector3::new(0.0, 0.0, -STANDARD_GRAVITY));
    normal_reactions(model.geometry(), &load).unwrap().f_r
}

#[test]
fn level_deck_wheel_loads_match_statics() {
    let model = reference();
    let r = run(
        &model,
        &still(),
        0.65,
        SolverSettings::default(),
        480,
        |_| vec![],
    );
    let last = r.last().unwrap();
    let expected = level_statics(&model);
    for (i, (wheel, expected)) in last.wheels.iter().zip(expected).enumerate() {
        // 1e-4 relative (sim issue): the contact transient of the first step has died out after 2 s.
        let rel = (wheel.normal - expected).abs() / expected;
        assert!(
            rel < 1e-4,
            "wheel {i}: {} N vs statics {expected} N (rel {rel:.2e})",
            wheel.normal,
        );
    }
}

/// Fact 8: a contact impulse is the total over the step, so force = impulse / dt whatever dt and the substeps.
#[test]
fn fact8_contact_impulse_is_per_step() {
    let model = reference();
    for (hz, iters) in [(120.0, 8), (240.0, 4), (480.0, 2)] {
        let s = SolverSettings {
            dt: 1.0 / hz,
            num_solver_iterations: iters,
            ..SolverSettings::default()
        };
        let r = run(&model, &still(), 0.65, s, (2.0 * hz) as u64, |_| vec![]);
        let total: f64 = r.last().unwrap().wheels.iter().map(|w| w.normal).sum();
        // 1e-4: the settled contacts carry the weight; a per-substep impulse would read 1/iterations of it.
        assert!(
            (total / weight(&model) - 1.0).abs() < 1e-4,
            "{hz} Hz × {iters}: Σ normal = {total} N"
        );
    }
}

/// Fact 2: with rapier's default `friction_in_bias_pass = false` a self-balancing set of friction forces
/// (|F_t| ≈ μ·N at every wheel on a level deck) is locked in within a few steps. Measured here as well: with it on
/// but friction acting from the very first step (no warm impulses yet) another such set is locked in (0.63·N at
/// the nose). Ours (on, plus one frictionless settling step) keeps friction ≈ 0.
#[test]
fn fact2_no_locked_in_friction_on_a_level_deck() {
    let model = reference();
    let max_ratio = |s: SolverSettings| {
        let r = run(&model, &still(), 0.65, s, 240, |_| vec![]);
        r.last()
            .unwrap()
            .wheels
            .iter()
            .map(|w| w.friction_deck.norm() / w.normal)
            .fold(0.0, f64::max)
    };
    let ours = max_ratio(SolverSettings::default());
    // 1e-3·N: friction balances nothing on a level still deck (measured 2e-4·N).
    assert!(ours < 1e-3, "friction {ours:.2e}·N on a level deck");
    let rapier_default = max_ratio(SolverSettings {
        friction_in_bias_pass: false,
        ..SolverSettings::default()
    });
    assert!(
        rapier_default > 0.3,
        "the default was measured to lock in |F_t| ≈ 0.65·N; now {rapier_default:.3}·N"
    );
    let no_settle = max_ratio(SolverSettings {
        frictionless_settle_steps: 0,
        ..SolverSettings::default()
    });
    assert!(
        no_settle > 0.3,
        "friction from step 1 was measured to lock in 0.63·N; now {no_settle:.3}·N"
    );
}

/// Fact 4: per-point tangent impulses are written only with Coulomb friction. On a deck tilted 5° the measured
/// friction must balance the in-plane weight m·g·sin φ (and is a cone: it is not measured as 0).
#[test]
fn fact4_coulomb_friction_is_measured() {
    let model = reference();
    let phi = 5f64.to_radians();
    let tilted = roll(AngleProfile::Ramp {
        hold_s: 0.0,
        rate: phi / 1.0,
        max: phi,
    });
    let r = run(
        &model,
        &tilted,
        0.65,
        SolverSettings::default(),
        720,
        |_| vec![],
    );
    let last = r.last().unwrap();
    let fy: f64 = last.wheels.iter().map(|w| w.friction_deck.y).sum();
    // Deck frame y = starboard; the weight's in-plane part points downhill (+y), friction uphill (−y).
    let expected = -weight(&model) * phi.sin();
    // 1e-3 relative: 2 s after the 1 s tilt the helicopter is at rest on the deck.
    assert!(
        (fy / expected - 1.0).abs() < 1e-3,
        "Σ friction_y = {fy} N, expected {expected} N"
    );
    let simplified = SolverSettings {
        coulomb_friction: false,
        ..SolverSettings::default()
    };
    let r = run(&model, &tilted, 0.65, simplified, 720, |_| vec![]);
    let fy: f64 = r
        .last()
        .unwrap()
        .wheels
        .iter()
        .map(|w| w.friction_deck.y)
        .sum();
    assert!(
        fy.abs() < 1e-9 * weight(&model),
        "Simplified friction was measured to leave tangent impulses at 0"
    );
}

/// Fact 5: a sleeping body reads stale impulses; the helicopter never sleeps and keeps carrying its weight.
#[test]
fn fact5_helicopter_never_sleeps() {
    let model = reference();
    let r = run(
        &model,
        &still(),
        0.65,
        SolverSettings::default(),
        2400,
        |_| vec![],
    );
    for s in r.iter().skip(240).step_by(240) {
        let total: f64 = s.wheels.iter().map(|w| w.normal).sum();
        assert!(
            (total / weight(&model) - 1.0).abs() < 1e-4,
            "t = {} s: Σ normal = {total} N",
            s.t
        );
    }
}

/// Fact 7: external forces persist in rapier until reset; the scene resets them every step. A lift of 0.3·m·g in
/// step 1 only must not act in later steps.
#[test]
fn fact7_external_forces_are_reset_every_step() {
    let model = reference();
    let lift = PointForceWorld {
        force_world: Vector3::new(0.0, 0.0, 0.3 * weight(&model)),
        p_world: model.p_cog_body,
    };
    let r = run(
        &model,
        &still(),
        0.65,
        SolverSettings::default(),
        480,
        |k| if k == 240 { vec![lift] } else { vec![] },
    );
    let total: f64 = r.last().unwrap().wheels.iter().map(|w| w.normal).sum();
    // 1e-3: one step of lift is a small disturbance that has died out after 1 s.
    assert!(
        (total / weight(&model) - 1.0).abs() < 1e-3,
        "Σ normal = {total} N after a one-step lift"
    );
    let during: f64 = r[239].wheels.iter().map(|w| w.normal).sum();
    assert!(
        during < 0.8 * weight(&model),
        "the lift acted in its step: Σ normal = {during} N"
    );
}

/// Fact 6: the deck is moved with `set_next_kinematic_position`, so contacts see its velocity: on a deck rolling
/// ±10° with an 8 s period about an axis 10 m below the surface, the helicopter rides without slipping (μ = 0.65).
#[test]
fn fact6_kinematic_deck_carries_the_helicopter() {
    let model = reference();
    let deck = SingleAxisRotation {
        axis_deck: Unit::new_unchecked(-Vector3::x()),
        pivot_deck: Vector3::new(0.0, 0.0, -10.0),
        profile: AngleProfile::Harmonic {
            amplitude: 10f64.to_radians(),
            period_s: 8.0,
        },
    };
    let r = run(
        &model,
        &deck,
        0.65,
        SolverSettings::default(),
        1920,
        |_| vec![],
    );
    let max_slip = r
        .iter()
        .flat_map(|s| s.wheels.iter().map(|w| w.slip_deck.norm()))
        .fold(0.0, f64::max);
    // Below the slip-onset threshold of 1 mm. The 1.4e-4 m measured is not sliding but soft-contact compliance: the
    // differential penetration of the wheels (≈ 2e-4 m under load) turns the body relative to the deck.
    assert!(max_slip < 1e-3, "max slip {max_slip} m on a ±10° roll");
}

/// Facts 1 and 3: without contact recycling, and with substeps of 1/960 s, the tilt ramp unloads the port wheel
/// within 0.01° of the analytic tipping angle; with rapier's default recycling the loads are wrong at 10° of roll.
#[test]
fn fact1_fact3_tilt_ramp_unload_angle() {
    let model = reference();
    let rate = 0.5f64.to_radians();
    let ramp = roll(AngleProfile::Ramp {
        hold_s: 0.0,
        rate,
        max: 40f64.to_radians(),
    });
    let phi_tip = static_roll_tip_angle_ns(model.geometry());
    let settings = SolverSettings::default();
    let steps = ((phi_tip / rate + 1.0) / settings.dt) as u64;
    let r = run(&model, &ramp, 0.65, settings, steps, |_| vec![]);
    let mut det = OnsetDetector::default();
    let mut events = Vec::new();
    for s in &r {
        det.update(s, &mut events);
    }
    let unload = events
        .iter()
        .find(|e| e.kind == OnsetKind::Unload && e.wheel == Wheel::P)
        .expect("P unloads");
    let phi_sim = rate * unload.t;
    let err_deg = (phi_sim - phi_tip).to_degrees();
    // 0.01°: fact 3's measured accuracy at substeps ≤ 1/960 s.
    assert!(
        err_deg.abs() < 0.01,
        "unload at {:.4}° vs analytic {:.4}°",
        phi_sim.to_degrees(),
        phi_tip.to_degrees()
    );

    // Up to 10° of roll (t = 20 s) the loads follow statics with our settings and not with recycling.
    let k10 = (10f64.to_radians() / rate / settings.dt) as usize;
    let check = |rs: &[StepReadout]| {
        let mut worst = 0.0f64;
        for s in &rs[240..=k10] {
            let phi = rate * s.t_mid;
            let f = STANDARD_GRAVITY * Vector3::new(0.0, phi.sin(), -phi.cos());
            let exp = normal_reactions(model.geometry(), &LoadState::motion_only(model.mass, f))
                .unwrap()
                .f_r;
            worst = (0..3)
                .map(|i| (s.wheels[i].normal - exp[i]).abs())
                .fold(worst, f64::max);
        }
        worst / weight(&model)
    };
    let ours = check(&r);
    assert!(ours < 1e-3, "max wheel-load error at 10° = {ours:.2e}·m·g");
    let recycled = SolverSettings {
        contact_recycling: true,
        ..settings
    };
    let r = run(&model, &ramp, 0.65, recycled, k10 as u64 + 1, |_| vec![]);
    let theirs = check(&r);
    eprintln!("max wheel-load error to 10°: ours {ours:.2e}·m·g, with recycling {theirs:.2e}·m·g");
    assert!(
        theirs > 0.05,
        "recycling was measured to misread loads by up to 0.5·m·g at 10°; now {theirs:.2e}·m·g"
    );
}

/// A body just built reads its centre of mass as the origin until its first step, so a force's moment taken by
/// `add_force_at_point` before it is (p − 0) × F: the scene takes moments about its own CoG (`add_force_at`).
#[test]
fn a_new_body_reads_its_centre_of_mass_as_zero_until_it_steps() {
    use rapier3d_f64::prelude::*;
    let mut bodies = RigidBodySet::new();
    let h = bodies.insert(
        RigidBodyBuilder::dynamic()
            .translation(Vector::new(1.0, 2.0, 3.0))
            .additional_mass_properties(MassProperties::new(
                Vector::new(0.5, 0.0, 0.0),
                10.0,
                Vector::splat(1.0),
            )),
    );
    assert_eq!(bodies[h].center_of_mass(), Vector::ZERO);
    assert_eq!(bodies[h].local_center_of_mass(), Vector::ZERO);
}

/// The contacts' softness is the setting's: at rest on a level deck a wheel sinks about g_eff/ω² of the contact's
/// spring, so a quarter of the frequency sinks it about 16 times as far. And whatever its damping ratio, the body on
/// rigid wheels does not ring after a push: its roll rate relaxes without changing sign (docs/convergence.md,
/// recorded inputs), so a rigid-wheel body has no rocking mode of its own.
#[test]
fn fact_contact_softness_sets_the_sink_and_the_body_does_not_ring() {
    let model = reference();
    let settled = |softness: helistab_sim::ContactSoftness, push: bool| {
        let settings = SolverSettings {
            contact_softness: Some(softness),
            ..SolverSettings::default()
        };
        // A 0.05 s sideways push at the CoG at 1 s, 0.2·m·g: well short of tipping.
        let f = 0.2 * weight(&model);
        let cog = model.p_cog_body;
        run(&model, &still(), 0.65, settings, 720, move |k| {
            let t = k as f64 * settings.dt;
            if push && (1.0..1.05).contains(&t) {
                vec![PointForceWorld {
                    force_world: Vector3::new(0.0, f, 0.0),
                    p_world: cog,
                }]
            } else {
                vec![]
            }
        })
    };
    let soft = |f, z| helistab_sim::ContactSoftness {
        natural_frequency_hz: f,
        damping_ratio: z,
    };
    let sink =
        |r: &[StepReadout]| -r.last().unwrap().wheels.iter().map(|w| w.gap).sum::<f64>() / 3.0;
    let stiff = sink(&settled(soft(60.0, 10.0), false));
    let loose = sink(&settled(soft(15.0, 10.0), false));
    assert!(stiff > 0.0, "a loaded wheel sinks: {stiff:e} m");
    // g_eff/ω² gives exactly 16; measured 16.0. ±1 leaves room for the contacts' share of the body's mass, not for
    // a setting that is ignored (ratio 1).
    let ratio = loose / stiff;
    assert!(
        (15.0..17.0).contains(&ratio),
        "a quarter of the frequency sinks the wheels {ratio:.1}× as far (16 expected): {loose:e} m vs {stiff:e} m"
    );
    for z in [10.0, 1.0, 0.1] {
        let r = settled(soft(60.0, z), true);
        let free: Vec<f64> = r
            .iter()
            .filter(|s| s.t > 1.1)
            .map(|s| s.w_body_world.x)
            .collect();
        let peak = free.iter().fold(0.0f64, |m, w| m.max(w.abs()));
        assert!(peak > 0.0, "the push rolls the body");
        let live: Vec<f64> = free.into_iter().filter(|w| w.abs() > 0.05 * peak).collect();
        let sign_changes = live
            .windows(2)
            .filter(|w| w[0].signum() != w[1].signum())
            .count();
        assert_eq!(
            sign_changes, 0,
            "at ζ = {z} the free roll rate changes sign {sign_changes} times above 5 % of its peak {peak:e} rad/s"
        );
    }
}
