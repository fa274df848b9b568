//! Sliding ROS: the paper's pivot and translation modes, and the exact utilisation with its certificate.

use helistab_analytic::normal_reactions;
use helistab_analytic::ros_slide_translation;
use helistab_analytic::InPlaneLoad;
use helistab_analytic::{ros_slide_exact, ros_slide_exact_from, ros_slide_exact_near, Centre};
use helistab_analytic::{ros_slide_pivot, YawSense};
use helistab_analytic::{Geometry, LoadState, PointForce, Wheel, STANDARD_GRAVITY as G};
use nalgebra::{Vector2, Vector3};
use proptest::prelude::*;

fn reference() -> Geometry {
    Geometry::tricycle(5.0, 1.22, 4.0, 0.0, 1.6).unwrap()
}

const MASS: f64 = 5000.0;

/// Deck rolled starboard-down by φ, no other load: specific force g·(0, sin φ, −cos φ).
fn rolled(phi: f64) -> Vector3<f64> {
    G * Vector3::new(0.0, phi.sin(), -phi.cos())
}

#[test]
fn deck_roll_slides_in_pure_translation_at_atan_mu() {
    // Deck motion alone: the normal-load centroid lies on the line of action of m·a_h (it is shifted from the CoG
    // along a_h by CGZ·a_h/a_z), so a uniform, parallel friction field balances force and moment: pure
    // translation, u* = MMS/μ, ROS = 1 − tan φ/μ; it slides at tan φ = μ (16.699° for μ = 0.30).
    let geometry = reference();
    let mu = 0.30;
    for phi_deg in [2.0, 8.0, 15.0, 16.0] {
        let phi = f64::to_radians(phi_deg);
        let load = LoadState::motion_only(MASS, rolled(phi));
        let exact = ros_slide_exact(&geometry, &load, mu).unwrap();
        let expected = 1.0 - phi.tan() / mu;
        // 1e-12: closed form, round-off only.
        assert!(
            (exact.ros - expected).abs() < 1e-12,
            "{phi_deg}°: {} vs {expected}",
            exact.ros
        );
        assert_eq!(exact.centre, Centre::Translation, "{phi_deg}°");
        assert!((ros_slide_translation(&geometry, &load, mu).unwrap() - expected).abs() < 1e-12);
    }
    let phi_slide = mu.atan();
    assert!((phi_slide.to_degrees() - 16.699).abs() < 5e-4);
    let at = ros_slide_exact(
        &geometry,
        &LoadState::motion_only(MASS, rolled(phi_slide)),
        mu,
    )
    .unwrap();
    assert!(at.ros.abs() < 1e-12);
}

#[test]
fn pure_yaw_moment_turns_about_the_weber_point() {
    // A pure yaw moment on a level deck: no in-plane force, so the critical motion is a rotation about the point
    // c minimising Σ μ·F_Ri·|p_i − c| (the weighted Fermat–Weber point). By symmetry c = (x0, 0); stationarity in x
    // gives F_RN = 2·F_RP·(FR − x0)/√((FR − x0)² + LY²), i.e. FR − x0 = LY/√((2F_RP/F_RN)² − 1).
    let geometry = reference();
    let mu = 0.5;
    let m_z = 20_000.0;
    let moments = [Vector3::new(0.0, 0.0, m_z)];
    let load = LoadState {
        mass: MASS,
        f_specific_body: Vector3::new(0.0, 0.0, -G),
        forces: &[],
        moments_body: &moments,
    };
    let r = normal_reactions(&geometry, &load).unwrap();
    let (rn, rp) = (r.get(Wheel::N), r.get(Wheel::P));
    let d = 1.22 / ((2.0 * rp / rn).powi(2) - 1.0).sqrt();
    let x0 = 5.0 - d;
    let d_min = mu * (rn * x0 + 2.0 * rp * (d * d + 1.22 * 1.22).sqrt());
    let exact = ros_slide_exact(&geometry, &load, mu).unwrap();
    // 1e-10: Newton converges to round-off on this smooth minimum.
    assert!(
        (exact.u_star - m_z / d_min).abs() < 1e-10 * exact.u_star,
        "{} vs {}",
        exact.u_star,
        m_z / d_min
    );
    match exact.centre {
        Centre::Interior(c) => assert!((c - Vector2::new(x0, 0.0)).norm() < 1e-6, "centre {c}"),
        other => panic!("expected an interior centre, got {other:?}"),
    }
    // The paper's pivot modes are particular centres: never below the exact utilisation.
    let pivots = ros_slide_pivot(&geometry, &load, mu).unwrap();
    assert!(pivots.min() > exact.ros);
    // A + moment makes the + modes the critical ones.
    for w in Wheel::ALL {
        assert!(pivots.get(w, YawSense::Plus) < 1.0 && pivots.get(w, YawSense::Minus) > 1.0);
    }
}

#[test]
fn unloaded_wheel_and_bad_mu_are_errors() {
    let geometry = reference();
    let tipped = LoadState::motion_only(MASS, rolled(40f64.to_radians()));
    assert!(ros_slide_exact(&geometry, &tipped, 0.5).is_err());
    assert!(ros_slide_pivot(&geometry, &LoadState::motion_only(MASS, rolled(0.1)), 0.0).is_err());
}

#[derive(Debug, Clone)]
struct Case {
    geometry: Geometry,
    mass: f64,
    f_specific_body: Vector3<f64>,
    forces: Vec<PointForce>,
    moments: Vec<Vector3<f64>>,
    mu: f64,
}

impl Case {
    fn load(&self) -> LoadState<'_> {
        LoadState {
            mass: self.mass,
            f_specific_body: self.f_specific_body,
            forces: &self.forces,
            moments_body: &self.moments,
        }
    }
}

prop_compose! {
    fn case()(
        fr in 2.0..8.0f64, ly in 0.8..2.5f64, cgx_frac in 0.3..0.9f64, cgy_frac in -0.5..0.5f64, cgz in 0.5..3.0f64,
        mass in 500.0..20000.0f64,
        a_h in (-3.0..3.0f64, -3.0..3.0f64), a_z in 5.0..15.0f64,
        raw_forces in prop::collection::vec((-1.0..1.0f64, -1.0..1.0f64, -0.3..0.3f64, -2.0..10.0f64, -3.0..3.0f64, 0.0..5.0f64), 0..=3),
        yaw in -1.0..1.0f64,
        mu in 0.1..1.0f64,
    ) -> Case {
        let cgx = cgx_frac * fr;
        let geometry = Geometry::tricycle(fr, ly, cgx, cgy_frac * ly * cgx / fr, cgz).unwrap();
        let w = mass * G;
        let forces = raw_forces.into_iter().map(|(fx, fy, fz, x, y, z)| PointForce {
            force_body: Vector3::new(fx, fy, fz) * 0.2 * w,
            p_body: Vector3::new(x, y, z),
        }).collect();
        Case { geometry, mass, f_specific_body: Vector3::new(a_h.0, a_h.1, -a_z), forces, moments: vec![Vector3::new(0.0, 0.0, yaw * w)], mu }
    }
}

proptest! {
    // Cases with a wheel (nearly) unloaded are rejected: sliding is undefined there.
    #![proptest_config(ProptestConfig { cases: 4000, max_global_rejects: 1_000_000, ..ProptestConfig::default() })]

    /// Certificate: the returned friction balances the loads (residual ~ round-off of the load scale), nobody is
    /// above u*, and the duality gap is round-off. Every rigid motion gives a lower bound (weak duality): a grid
    /// of instantaneous centres and translations, computed here independently, never exceeds u*.
    #[test]
    fn exact_is_certified_and_never_above_the_paper(case in case()) {
        let load = case.load();
        let r = normal_reactions(&case.geometry, &load).unwrap();
        prop_assume!(r.f_r.iter().all(|&x| x > 1e-3 * case.mass * G));
        let exact = ros_slide_exact(&case.geometry, &load, case.mu).unwrap();
        let scale = case.mu * r.total();
        // 1e-9 of μ·ΣF_R: Newton stops at round-off; the residual is what an unconverged answer would show.
        prop_assert!(exact.equilibrium_residual <= 1e-9 * scale, "residual {} of {scale}", exact.equilibrium_residual);
        prop_assert!(exact.duality_gap.abs() <= 1e-9 * exact.u_star.max(1.0), "gap {}", exact.duality_gap);

        // All six equilibrium equations with the returned reactions and friction, summed here from r × F.
        let mut f_sum = case.mass * case.f_specific_body;
        let mut m_sum = case.geometry.p_cog_body().cross(&(case.mass * case.f_specific_body));
        for f in &case.forces {
            f_sum += f.force_body;
            m_sum += f.p_body.cross(&f.force_body);
        }
        for m in &case.moments {
            m_sum += m;
        }
        for w in Wheel::ALL {
            let fr = exact.friction_body[w.index()];
            let deck_force = Vector3::new(fr.x, fr.y, r.get(w));
            f_sum += deck_force;
            m_sum += case.geometry.p_wheel_body(w).cross(&deck_force);
        }
        let load_scale = case.mass * G * 10.0;
        // 1e-9 of m·g·10 m: the friction's own residual bound above plus round-off of the sums.
        prop_assert!(f_sum.norm() <= 1e-9 * load_scale && m_sum.norm() <= 1e-9 * load_scale * 10.0,
            "six equations: force {f_sum:?}, moment {m_sum:?}");

        // The paper's modes are particular dual points: ROS_paper ≥ ROS_exact (1e-12 relative to max(1, |ROS|):
        // round-off; at a pivot optimum the two are the same number computed two ways).
        let pivots = ros_slide_pivot(&case.geometry, &load, case.mu).unwrap();
        let trans = ros_slide_translation(&case.geometry, &load, case.mu).unwrap();
        let eps = 1e-12 * exact.ros.abs().max(1.0);
        prop_assert!(pivots.min() >= exact.ros - eps && trans >= exact.ros - eps,
            "paper {} / {trans} below exact {}", pivots.min(), exact.ros);

        // Weak duality on a grid of centres, written from the definition.
        let ip = InPlaneLoad::from_load(&case.geometry, &load);
        let p = Wheel::ALL.map(|w| { let q = case.geometry.p_wheel_body(w); Vector2::new(q.x, q.y) });
        let c = r.f_r.map(|x| case.mu * x);
        let mut best: f64 = ip.f_h_body.norm() / c.iter().sum::<f64>();
        for i in -20..=20 {
            for j in -20..=20 {
                let centre = Vector2::new(i as f64 * 0.6, j as f64 * 0.3);
                let m = ip.m_z_n - (centre.x * ip.f_h_body.y - centre.y * ip.f_h_body.x);
                let d: f64 = (0..3).map(|k| c[k] * (p[k] - centre).norm()).sum();
                best = best.max(m.abs() / d);
            }
        }
        prop_assert!(best <= exact.u_star * (1.0 + 1e-9), "a centre gives {best} > u* {}", exact.u_star);
    }

    /// A guessed centre changes the cost, not the answer: from the cold answer's own centre moved by up to 2 m, or
    /// from anywhere on the deck, the warm start gives the same ROS to 1e-12 (relative to max(1, |ROS|)) and the
    /// same certificate.
    #[test]
    fn a_guessed_centre_gives_the_cold_answer(case in case(), dx in -2.0..2.0f64, dy in -2.0..2.0f64, far in any::<bool>()) {
        let load = case.load();
        let r = normal_reactions(&case.geometry, &load).unwrap();
        prop_assume!(r.f_r.iter().all(|&x| x > 1e-3 * case.mass * G));
        let ip = InPlaneLoad::from_load(&case.geometry, &load);
        let cold = ros_slide_exact_from(&case.geometry, &ip, &r, case.mu).unwrap();
        let from = match cold.centre {
            Centre::Interior(c) if !far => c,
            _ => Vector2::zeros(),
        } + Vector2::new(dx, dy) * if far { 5.0 } else { 1.0 };
        let warm = ros_slide_exact_near(&case.geometry, &ip, &r, case.mu, Some(from)).unwrap();
        prop_assert!((warm.ros - cold.ros).abs() <= 1e-12 * cold.ros.abs().max(1.0),
            "warm {} against cold {} from {from:?}", warm.ros, cold.ros);
        prop_assert!(warm.equilibrium_residual <= 1e-9 * case.mu * r.total(), "residual {}", warm.equilibrium_residual);
        prop_assert_eq!(warm.centre.kind(), cold.centre.kind());
    }
}

/// The paper's modes can call a state safe that slides: search a deterministic family of cases (a side force at
/// the nose and a yaw moment) for one where every pivot and translation ROS is > 0 but the exact ROS < 0.
#[test]
fn paper_modes_can_miss_a_slide() {
    let geometry = reference();
    let mu = 0.4;
    let w = MASS * G;
    let mut found = None;
    'search: for i in 0..60 {
        for j in 0..60 {
            let fy = -0.3 * w + 0.6 * w * i as f64 / 59.0;
            let mz = -1.5 * w + 3.0 * w * j as f64 / 59.0;
            let forces = [PointForce {
                force_body: Vector3::new(0.0, fy, 0.0),
                p_body: Vector3::new(0.0, 0.0, 0.0),
            }];
            let moments = [Vector3::new(0.0, 0.0, mz)];
            let load = LoadState {
                mass: MASS,
                f_specific_body: Vector3::new(0.0, 0.0, -G),
                forces: &forces,
                moments_body: &moments,
            };
            let (Ok(pivots), Ok(trans), Ok(exact)) = (
                ros_slide_pivot(&geometry, &load, mu),
                ros_slide_translation(&geometry, &load, mu),
                ros_slide_exact(&geometry, &load, mu),
            ) else {
                continue;
            };
            if pivots.min() > 0.0 && trans > 0.0 && exact.ros < 0.0 {
                found = Some((fy, mz, pivots.min(), exact));
                break 'search;
            }
        }
    }
    let (fy, mz, paper, exact) =
        found.expect("a state the paper's modes call safe but that slides");
    eprintln!(
        "F_y = {fy:.0} N at N, M_z = {mz:.0} N·m: paper min ROS {paper:.4}, exact {:.4} about {:?}",
        exact.ros, exact.centre
    );
    assert!(exact.equilibrium_residual < 1e-6 * MASS * G);
}
