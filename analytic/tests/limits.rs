//! Limits: each critical value is checked by evaluating the ROS there (it must be 0), and against closed forms.

use helistab_analytic::limits::{
    critical_mms_slide, critical_mms_tip, critical_mms_tip_any, first_zero, specific_force,
    tipping_load_scale,
};
use helistab_analytic::ros_direct;
use helistab_analytic::TipAxis;
use helistab_analytic::{Geometry, LoadState, PointForce, STANDARD_GRAVITY as G};
use nalgebra::Vector3;

fn reference() -> Geometry {
    Geometry::tricycle(5.0, 1.22, 4.0, 0.0, 1.6).unwrap()
}
const MASS: f64 = 5000.0;

#[test]
fn critical_mms_for_a_pure_side_push_is_the_tilt_tangent() {
    // θ_h = 0: a_h to starboard. MMS* = 1/(O_f·f_grav) = LY·CGX/(FR·CGZ) = 0.61, the tangent of the tip tilt.
    let m = critical_mms_tip(&reference(), TipAxis::NS, 0.0, G, MASS, &[], &[])
        .unwrap()
        .unwrap();
    assert!((m - 0.61).abs() < 1e-14, "{m}"); // closed form, round-off only
                                              // A starboard push does not drive N–P.
    assert_eq!(
        critical_mms_tip(&reference(), TipAxis::NP, 0.0, G, MASS, &[], &[]).unwrap(),
        None
    );
}

#[test]
fn the_ros_is_zero_at_the_critical_mms_with_lift_and_wind() {
    let geometry = reference();
    let forces = [
        PointForce {
            force_body: Vector3::new(0.0, 0.0, 0.25 * MASS * G),
            p_body: Vector3::new(4.0, 0.0, 3.5),
        },
        PointForce {
            force_body: Vector3::new(-800.0, 3000.0, 0.0),
            p_body: Vector3::new(5.5, 0.1, 2.0),
        },
    ];
    let moments = [Vector3::new(0.0, 0.0, 1500.0)];
    for k in 0..72 {
        let theta_h = k as f64 * 5f64.to_radians();
        let Some((mms, axis)) =
            critical_mms_tip_any(&geometry, theta_h, G, MASS, &forces, &moments).unwrap()
        else {
            continue;
        };
        let load = LoadState {
            mass: MASS,
            f_specific_body: specific_force(mms, theta_h, G),
            forces: &forces,
            moments_body: &moments,
        };
        let ros = ros_direct(&geometry, &load, axis).unwrap();
        // 1e-12: the closed form is exact; only round-off separates it from the direct moment sum.
        assert!(
            ros.abs() < 1e-12,
            "θ_h = {k}·5°: ROS_{} = {ros} at MMS* = {mms}",
            axis.name()
        );
        for other in TipAxis::ALL {
            assert!(
                ros_direct(&geometry, &load, other).unwrap() >= -1e-12,
                "another axis tipped first"
            );
        }
    }
}

#[test]
fn scaling_the_destabilising_loads_by_one_over_one_minus_ros_tips_exactly() {
    let geometry = reference();
    let f_spec = Vector3::new(0.8, 1.9, -G);
    let forces = [PointForce {
        force_body: Vector3::new(200.0, 2500.0, 3000.0),
        p_body: Vector3::new(4.5, 0.3, 3.0),
    }];
    let moments = [Vector3::new(900.0, -400.0, 1200.0)];
    let load = LoadState {
        mass: MASS,
        f_specific_body: f_spec,
        forces: &forces,
        moments_body: &moments,
    };
    let ros = ros_direct(&geometry, &load, TipAxis::NS).unwrap();
    let s = tipping_load_scale(ros).unwrap();
    // The destabilising loads: the in-plane part of m·f, every force, every moment (a_z's part stays).
    let scaled_forces = [PointForce {
        force_body: forces[0].force_body * s,
        p_body: forces[0].p_body,
    }];
    let scaled_moments = [moments[0] * s];
    let scaled = LoadState {
        mass: MASS,
        f_specific_body: Vector3::new(f_spec.x * s, f_spec.y * s, f_spec.z),
        forces: &scaled_forces,
        moments_body: &scaled_moments,
    };
    let r = ros_direct(&geometry, &scaled, TipAxis::NS).unwrap();
    assert!(r.abs() < 1e-12, "ROS after scaling = {r}"); // linearity: round-off only
}

#[test]
fn critical_mms_for_sliding_is_mu_for_deck_motion_alone() {
    // Deck motion only slides in pure translation at MMS = μ (see sliding tests).
    for theta_deg in [0.0f64, 30.0, 90.0, 135.0] {
        let m = critical_mms_slide(
            &reference(),
            theta_deg.to_radians(),
            G,
            MASS,
            &[],
            &[],
            0.3,
            2.0,
        )
        .unwrap();
        // 1e-10: the root finder refines to 1e-12 of its bracket (2/64).
        assert!((m - 0.3).abs() < 1e-10, "θ_h = {theta_deg}°: {m}");
    }
}

#[test]
fn first_zero_finds_the_first_crossing() {
    let x = first_zero(|x: f64| Some(x.cos()), 0.0, 10.0, 40).unwrap();
    assert!((x - std::f64::consts::FRAC_PI_2).abs() < 1e-11);
    assert_eq!(first_zero(|x: f64| Some(1.0 + x), 0.0, 1.0, 10), None);
}

#[test]
fn critical_wind_speed_by_the_bracketed_root_finder() {
    // Lift and drag are not linear in wind speed U: a beam wind from starboard (drag 0.5·ρ·A·C_d·U² to port at the
    // centre of pressure) plus MPOG-like lift (L_U·U + R_0 at the hub) on a level deck. The critical U is found by
    // `first_zero` and checked by evaluating the ROS there, and against a bisection written here.
    let geometry = reference();
    let ros_at = |u: f64| {
        let forces = [
            PointForce {
                force_body: Vector3::new(0.0, -0.5 * 1.225 * 30.0 * 1.0 * u * u, 0.0),
                p_body: Vector3::new(5.5, 0.0, 1.8),
            },
            PointForce {
                force_body: Vector3::new(0.0, 0.0, 480.0 * u + 4900.0),
                p_body: Vector3::new(4.0, 0.0, 3.5),
            },
        ];
        let load = LoadState {
            mass: MASS,
            f_specific_body: Vector3::new(0.0, 0.0, -G),
            forces: &forces,
            moments_body: &[],
        };
        ros_direct(&geometry, &load, TipAxis::NP).ok()
    };
    let u_star = first_zero(ros_at, 0.0, 80.0, 80).expect("a beam wind tips it about N–P");
    assert!(
        ros_at(u_star).unwrap().abs() < 1e-9,
        "ROS at U* = {:?}",
        ros_at(u_star)
    );
    let (mut lo, mut hi) = (0.0, 80.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if ros_at(mid).unwrap() > 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    // 1e-9 m/s: both root finders converge to round-off of the bracket.
    assert!((u_star - lo).abs() < 1e-9, "{u_star} vs {lo}");
}

/// A motion along a tipping axis does not drive it, even where the direction's sine is a rounding of 0: P–S runs
/// along y, so a lateral push (θ_h = 0 or 180°, sin 180° = 1.2e-16) has no critical MMS for it (it read 5.1e15).
#[test]
fn a_motion_along_an_axis_has_no_critical_mms_for_it() {
    for theta_h in [0.0, std::f64::consts::PI, -std::f64::consts::PI] {
        assert_eq!(
            critical_mms_tip(&reference(), TipAxis::PS, theta_h, G, MASS, &[], &[]).unwrap(),
            None,
            "θ_h = {theta_h}"
        );
    }
    // Just off the axis it does, and grows without bound as the direction turns onto it.
    let m = critical_mms_tip(
        &reference(),
        TipAxis::PS,
        std::f64::consts::PI - 1e-3,
        G,
        MASS,
        &[],
        &[],
    )
    .unwrap()
    .unwrap();
    let head_on = critical_mms_tip(
        &reference(),
        TipAxis::PS,
        -std::f64::consts::FRAC_PI_2,
        G,
        MASS,
        &[],
        &[],
    )
    .unwrap();
    assert!(m > 100.0 && m.is_finite(), "{m} ({head_on:?} pushing aft)");
}
