//! Limits: the critical load at which a mode's ROS reaches 0.
//!
//! - **Tipping is linear** in the destabilising loads. With everything else fixed, ROS = 1 + T_other − MMS·O_f·f_grav
//!   (Eq. 9), so the critical MMS for an orientation θ_h is closed-form: MMS* = (1 + T_other)/(O_f·f_grav), where
//!   O_f > 0 (for O_f ≤ 0 the motion does not drive that axis). And scaling every destabilising load by
//!   1/(1 − ROS) unloads the lifting wheel exactly ([`tipping_load_scale`]).
//! - **Sliding, and anything through lift and drag, is not linear** (friction capacity moves with the normal
//!   reactions, lift and drag are not linear in wind speed): [`first_zero`] scans for the first sign change and
//!   refines it by bisection with a secant step (a bracketed root finder that cannot leave its bracket).

use crate::error::StateError;
use crate::geometry::Geometry;
use crate::geometry::TipAxis;
use crate::loads::{LoadState, PointForce};
use crate::motion_severity::{f_grav, orientation_factor};
use crate::sliding_exact::ros_slide_exact;
use crate::tipping::ros_terms;
use nalgebra::Vector3;

/// The specific force with motion severity `mms` in orientation θ_h and deck-normal part `a_z`, body frame:
/// (a_h·sin θ_h, a_h·cos θ_h, −a_z) with a_h = MMS·a_z (Eq. 2).
pub fn specific_force(mms: f64, theta_h: f64, a_z: f64) -> Vector3<f64> {
    let a_h = mms * a_z;
    Vector3::new(a_h * theta_h.sin(), a_h * theta_h.cos(), -a_z)
}

/// Critical MMS for tipping about `axis` in orientation `theta_h`, with `a_z` and the other loads fixed.
/// `None` when deck motion in that orientation does not drive the axis (O_f ≤ 0) or the other loads alone
/// have already tipped it (1 + T_other ≤ 0 gives `Some(0.0)`).
pub fn critical_mms_tip(
    geometry: &Geometry,
    axis: TipAxis,
    theta_h: f64,
    a_z: f64,
    mass: f64,
    forces: &[PointForce],
    moments_body: &[Vector3<f64>],
) -> Result<Option<f64>, StateError> {
    critical_mms_tip_at_ros(
        geometry,
        axis,
        theta_h,
        a_z,
        mass,
        forces,
        moments_body,
        0.0,
    )
}

/// As [`critical_mms_tip`], the MMS at which the tipping ROS falls to `margin` (a safety margin on ROS, in
/// [0, 1)): ROS is 1 + T_other − MMS·O_f·f_grav, so MMS = (1 + T_other − margin)/(O_f·f_grav).
#[allow(clippy::too_many_arguments)] // the load state's parts, as `critical_mms_tip` takes them, and the margin
pub fn critical_mms_tip_at_ros(
    geometry: &Geometry,
    axis: TipAxis,
    theta_h: f64,
    a_z: f64,
    mass: f64,
    forces: &[PointForce],
    moments_body: &[Vector3<f64>],
    margin: f64,
) -> Result<Option<f64>, StateError> {
    let load = LoadState {
        mass,
        f_specific_body: Vector3::new(0.0, 0.0, -a_z),
        forces,
        moments_body,
    };
    let others = ros_terms(geometry, &load, axis, &mut [], &mut [])?;
    let reserve = 1.0 + others.forces_total + others.moments_total - margin;
    if reserve <= 0.0 {
        return Ok(Some(0.0));
    }
    // A motion along the axis does not drive it: n·u is 0 there, or a rounding of 0 (sin π = 1.2e-16), which would
    // read as a critical MMS of 5e15 instead of none.
    let factor = orientation_factor(geometry, axis, theta_h);
    if factor <= ALONG_AXIS {
        return Ok(None);
    }
    Ok(Some(reserve / (factor * f_grav(geometry, axis))))
}

/// |n·u| below which a motion direction is taken as along a tipping axis (1e-12 rad off it).
const ALONG_AXIS: f64 = 1e-12;

/// Critical MMS for tipping over all three axes: the smallest, and the axis it belongs to.
pub fn critical_mms_tip_any(
    geometry: &Geometry,
    theta_h: f64,
    a_z: f64,
    mass: f64,
    forces: &[PointForce],
    moments_body: &[Vector3<f64>],
) -> Result<Option<(f64, TipAxis)>, StateError> {
    let mut best: Option<(f64, TipAxis)> = None;
    for axis in TipAxis::ALL {
        if let Some(m) = critical_mms_tip(geometry, axis, theta_h, a_z, mass, forces, moments_body)?
        {
            if best.is_none_or(|(b, _)| m < b) {
                best = Some((m, axis));
            }
        }
    }
    Ok(best)
}

/// The factor by which every destabilising load must be scaled for the tipping ROS to reach 0: 1/(1 − ROS)
/// (ROS is 1 minus a sum linear in those loads). `None` when ROS ≥ 1 (no destabilising load to scale).
pub fn tipping_load_scale(ros: f64) -> Option<f64> {
    (ros < 1.0).then(|| 1.0 / (1.0 - ros))
}

/// Critical MMS for sliding (exact ROS) in orientation `theta_h`, searched in [0, `mms_max`]. A state in which a
/// wheel unloads first (tipping) ends the search: `None`.
#[allow(clippy::too_many_arguments)] // the load state's parts, as `critical_mms_tip` takes them
pub fn critical_mms_slide(
    geometry: &Geometry,
    theta_h: f64,
    a_z: f64,
    mass: f64,
    forces: &[PointForce],
    moments_body: &[Vector3<f64>],
    mu: f64,
    mms_max: f64,
) -> Option<f64> {
    let ros = |mms: f64| {
        let load = LoadState {
            mass,
            f_specific_body: specific_force(mms, theta_h, a_z),
            forces,
            moments_body,
        };
        ros_slide_exact(geometry, &load, mu).ok().map(|s| s.ros)
    };
    first_zero(ros, 0.0, mms_max, 64)
}

/// First zero crossing (from > 0 to ≤ 0) of `f` on [lo, hi]: scan at `scan` equal steps for the first sign change,
/// then bisection with secant steps to 1e-12 of the interval. `f` returns `None` where it is undefined, which ends
/// the scan (e.g. a wheel has unloaded). `None` if no crossing is found.
pub fn first_zero(
    mut f: impl FnMut(f64) -> Option<f64>,
    lo: f64,
    hi: f64,
    scan: usize,
) -> Option<f64> {
    let scan = scan.max(1);
    let mut x0 = lo;
    let mut f0 = f(lo)?;
    if f0 <= 0.0 {
        return Some(lo);
    }
    for k in 1..=scan {
        let x1 = lo + (hi - lo) * k as f64 / scan as f64;
        let f1 = f(x1)?;
        if f1 <= 0.0 {
            return Some(refine(&mut f, x0, f0, x1, f1));
        }
        x0 = x1;
        f0 = f1;
    }
    None
}

fn refine(
    f: &mut impl FnMut(f64) -> Option<f64>,
    mut a: f64,
    mut fa: f64,
    mut b: f64,
    mut fb: f64,
) -> f64 {
    let tol = 1e-12 * (b - a).abs().max(f64::MIN_POSITIVE);
    for i in 0..200 {
        if (b - a).abs() <= tol {
            break;
        }
        // Secant inside the bracket on even iterations, bisection on odd ones: never worse than bisection.
        let secant = a - fa * (b - a) / (fb - fa);
        let mid = 0.5 * (a + b);
        let x = if i % 2 == 0 && secant > a && secant < b {
            secant
        } else {
            mid
        };
        match f(x) {
            Some(fx) if fx > 0.0 => {
                a = x;
                fa = fx;
            }
            Some(fx) => {
                b = x;
                fb = fx;
            }
            None => {
                b = x;
                fb = -fa.abs();
            }
        }
    }
    b
}
