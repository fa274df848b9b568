//! Oleo struts: the split of the mass properties, the start in equilibrium, the static loads, the multibody
//! strut against the impulse-joint one, and the wheel contacts' stiffness.

use approx::assert_relative_eq;
use helistab_analytic::normal_reactions;
use helistab_analytic::{LoadState, STANDARD_GRAVITY};
use helistab_models::{AngleProfile, HelicopterModel, Placement, SingleAxisRotation};
use helistab_sim::{split_mass, static_deflections, UNSPRUNG_FRACTION};
use helistab_sim::{Scene, SolverSettings, StepReadout};
use nalgebra::{Matrix3, Unit, Vector3};
use std::path::Path;

fn s76() -> HelicopterModel {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/helicopters");
    let mut m =
        helistab_models::HelicopterModel::load(&dir.join("s76.urdf"), Some(&dir.join("s76.toml")))
            .unwrap();
    assert!(m.oleos.is_some());
    // The struts on rigid wheels: the tyres' own tests are sim/tests/tyres.rs.
    m.tyres = None;
    m
}

fn still_run(model: &HelicopterModel, settings: SolverSettings, seconds: f64) -> Vec<StepReadout> {
    let deck = SingleAxisRotation {
        axis_deck: Unit::new_unchecked(Vector3::x()),
        pivot_deck: Vector3::zeros(),
        profile: AngleProfile::Still,
    };
    use helistab_models::DeckMotion;
    let g = Vector3::new(0.0, 0.0, -STANDARD_GRAVITY);
    let mut scene = Scene::new(
        model,
        &helistab_models::Helideck::circle(22.0, nalgebra::Vector2::new(4.0, 0.0)),
        &Placement::default(),
        &deck.state(0.0),
        0.65,
        &settings,
        g,
    );
    let steps = (seconds / settings.dt).round() as u64;
    (1..=steps)
        .map(|k| scene.step(&deck.state(k as f64 * settings.dt), &[], Vector3::zeros()))
        .collect()
}

fn statics(model: &HelicopterModel) -> [f64; 3] {
    let load = LoadState::motion_only(model.mass, Vector3::new(0.0, 0.0, -STANDARD_GRAVITY));
    normal_reactions(model.geometry(), &load).unwrap().f_r
}

#[test]
fn split_mass_reassembles_the_types_mass_cog_and_inertia() {
    let m = s76();
    let s = split_mass(&m);
    let centres: Vec<Vector3<f64>> = m.wheels.iter().map(|w| w.p_centre_body()).collect();
    let total = s.fuselage_mass + 3.0 * s.wheel_mass;
    assert_relative_eq!(total, m.mass, max_relative = 1e-12);
    assert_relative_eq!(
        s.wheel_mass,
        UNSPRUNG_FRACTION * m.mass,
        max_relative = 1e-12
    );
    let cog = (s.fuselage_cog_body * s.fuselage_mass
        + centres
            .iter()
            .fold(Vector3::zeros(), |a, c| a + c * s.wheel_mass))
        / total;
    assert_relative_eq!(cog, m.p_cog_body, epsilon = 1e-12);
    // Independent reassembly: Σ (I_own + m·(|r|²·1 − r·rᵀ)) about the type's CoG.
    let parallel = |mass: f64, r: Vector3<f64>| {
        (Matrix3::identity() * r.norm_squared() - r * r.transpose()) * mass
    };
    let mut inertia =
        s.fuselage_inertia_cog_body + parallel(s.fuselage_mass, s.fuselage_cog_body - m.p_cog_body);
    for (c, iw) in centres.iter().zip(s.wheel_inertia) {
        inertia += Matrix3::identity() * iw + parallel(s.wheel_mass, c - m.p_cog_body);
    }
    assert_relative_eq!(inertia, m.inertia_cog_body, epsilon = 1e-8);
    assert!(s.fuselage_inertia_cog_body.symmetric_eigenvalues().min() > 0.0);
}

#[test]
fn struts_start_at_their_static_deflection_and_settle_on_the_statics() {
    let m = s76();
    let d = static_deflections(&m, m.oleos.as_ref().unwrap(), STANDARD_GRAVITY);
    // The files' design: ≈ 0.1 m under each wheel's share of the weight less the wheel's own.
    for x in d {
        assert!((0.08..0.12).contains(&x), "{x}");
    }
    let r = still_run(&m, SolverSettings::default(), 12.0);
    let expected = statics(&m);
    // The first steps ring (the contacts take up their compliance); after 12 s the loads are the statics within
    // 1e-4 relative (sim issue), and the wheels sit on the deck within 0.5 mm.
    let last = r.last().unwrap();
    for (i, (wheel, expected)) in last.wheels.iter().zip(expected).enumerate() {
        let rel = (wheel.normal - expected).abs() / expected;
        assert!(
            rel < 1e-4,
            "wheel {i}: {} vs {expected} (rel {rel:.1e})",
            wheel.normal,
        );
        assert!(wheel.gap.abs() < 5e-4, "wheel {i} gap {}", wheel.gap);
    }
    // The contacts are as stiff as the rigid-wheel scene's, not ≈ 1 cm soft (rapier's softness is mass-relative;
    // the scene raises the frequency for the light wheel bodies).
    assert!(r
        .iter()
        .skip(240)
        .all(|s| s.wheels.iter().all(|w| w.gap > -1e-3)));
}

#[test]
fn impulse_joint_struts_let_the_fuselage_rock_and_multibody_struts_do_not() {
    let m = s76();
    let spread = |settings: SolverSettings| {
        let r = still_run(&m, settings, 3.0);
        // P and S carry equal loads on a level deck; an asymmetric solver error shows as their difference.
        r.iter()
            .skip(240)
            .map(|s| (s.wheels[1].normal - s.wheels[2].normal).abs())
            .fold(0.0, f64::max)
            / (m.mass * STANDARD_GRAVITY)
    };
    let multibody = spread(SolverSettings::default());
    let impulse = spread(SolverSettings {
        oleo_multibody: false,
        ..SolverSettings::default()
    });
    eprintln!("|P - S| max: multibody {multibody:.2e}·m·g, impulse joints {impulse:.2e}·m·g");
    assert!(
        multibody < 1e-3,
        "multibody struts: |P − S| up to {multibody:.1e}·m·g"
    );
    assert!(
        impulse > 10.0 * multibody,
        "impulse joints: {impulse:.1e}·m·g vs multibody {multibody:.1e}"
    );
}

/// A lift at the start (MPOG's, a fifth of the weight, at the CoG) with the struts preloaded by what the wheels
/// then carry: the helicopter stands still at the URDF's geometry. Without the preload the struts would carry the
/// level, still type's loads, and the lift would lift the body and set it ringing.
#[test]
fn struts_preloaded_with_the_start_loads_stand_still() {
    use helistab_models::DeckMotion;
    let m = s76();
    let settings = SolverSettings::default();
    let deck = SingleAxisRotation {
        axis_deck: Unit::new_unchecked(Vector3::x()),
        pivot_deck: Vector3::zeros(),
        profile: AngleProfile::Still,
    };
    let g = Vector3::new(0.0, 0.0, -STANDARD_GRAVITY);
    let lift = 0.2 * m.mass * STANDARD_GRAVITY;
    let lifted = LoadState {
        mass: m.mass,
        f_specific_body: Vector3::new(0.0, 0.0, -STANDARD_GRAVITY),
        forces: &[helistab_analytic::PointForce {
            force_body: Vector3::new(0.0, 0.0, lift),
            p_body: m.p_cog_body,
        }],
        moments_body: &[],
    };
    let normal = normal_reactions(m.geometry(), &lifted).unwrap().f_r;
    let rise = |preload: bool| {
        let mut scene = Scene::new(
            &m,
            &helistab_models::Helideck::circle(22.0, nalgebra::Vector2::new(4.0, 0.0)),
            &Placement::default(),
            &deck.state(0.0),
            0.65,
            &settings,
            g,
        );
        if preload {
            scene.preload(normal, nalgebra::Vector2::zeros(), 0.0, STANDARD_GRAVITY);
        }
        let z0 = scene.p_cog_world().z;
        // At the type's CoG, where the statics put it (the scene's own CoG is the sprung fuselage's).
        let (iso_world_body, _) = scene.body_state();
        let force = [helistab_sim::PointForceWorld {
            force_world: Vector3::new(0.0, 0.0, lift),
            p_world: (iso_world_body * nalgebra::Point3::from(m.p_cog_body)).coords,
        }];
        let steps = (2.0 / settings.dt) as u64;
        (1..=steps)
            .map(|k| {
                scene.step(
                    &deck.state(k as f64 * settings.dt),
                    &force,
                    Vector3::zeros(),
                );
                (scene.p_cog_world().z - z0).abs()
            })
            .fold(0.0, f64::max)
    };
    let (held, free) = (rise(true), rise(false));
    // Measured: 0.16 mm preloaded, 27 mm without (the lift over the struts' stiffness, and its overshoot).
    assert!(
        free > 1e-3,
        "the unpreloaded struts must move: {free:.2e} m"
    );
    assert!(
        held < 0.02 * free,
        "preloaded, the body moves {held:.2e} m (unpreloaded {free:.2e} m)"
    );
}
