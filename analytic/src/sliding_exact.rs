//! Exact sliding ROS: the least friction utilisation that holds the helicopter, and the instantaneous centre at
//! which it would start to slide.
//!
//! With the normal reactions fixed by statics, the helicopter does not slide iff some in-plane friction forces
//! f_i, |f_i| ≤ μ·F_Ri = c_i, balance the applied in-plane force F_h and yaw moment M_z:
//! Σ f_i = −F_h, Σ p_i × f_i = −M_z. The utilisation is
//!
//! u* = min over balancing distributions of max_i |f_i| / c_i,   ROS_SLIDE_exact = 1 − u*.
//!
//! ## Solved by its dual (limit analysis over rigid in-plane motions)
//! For a virtual rigid motion w = (v, ω) of the helicopter on the deck (v the velocity of N, ω the yaw rate),
//! wheel i moves at v_i = v + ω·z × p_i. The applied loads deliver the power P(w) = F_h·v + M_z·ω and friction can
//! absorb at most u·Σ c_i·|v_i|, so u* ≥ P(w)/D(w) with D(w) = Σ c_i |v_i|, and by convex duality
//!
//! u* = max_w P(w)/D(w) = 1 / min { D(w) : P(w) = 1 }.
//!
//! D is a sum of norms of affine maps of w, so the minimum over the plane P = 1 (two coordinates) is a small
//! convex problem: it is at a kink of D (v_j = 0: rotation about wheel j, the paper's pivot modes) or at a smooth
//! point, found by a damped Newton iteration. Its optimality conditions give the friction distribution,
//! f_i = −u*·c_i·v_i/|v_i| (at a pivot wheel, the subgradient multiplier), and the critical motion gives the
//! instantaneous centre: c = (z × v)/ω, a wheel, or translation (ω = 0).
//!
//! ## Certificate
//! Every answer carries its equilibrium residual and its duality gap: the returned friction is a feasible primal
//! point with utilisation `max_utilisation` ≥ u*, and the returned motion a dual point with value 1/D ≤ u*, so
//! `max_utilisation − 1/D` bounds the error of u*.

use crate::error::StateError;
use crate::geometry::cross2;
use crate::geometry::{Geometry, Wheel};
use crate::loads::LoadState;
use crate::reactions::Reactions;
use crate::sliding::{capacities, sliding_inputs, wheel_xy, InPlaneLoad};
use nalgebra::{Matrix2, Matrix2x3, Matrix3x2, Vector2, Vector3};

/// Where the critical rigid motion is centred.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Centre {
    /// Rotation about a wheel.
    Wheel(Wheel),
    /// Rotation about a point of the deck plane that is not a wheel (body frame, m).
    Interior(Vector2<f64>),
    /// Translation (no rotation); also reported when there is no in-plane load at all.
    Translation,
}

impl Centre {
    pub fn kind(&self) -> &'static str {
        match self {
            Centre::Wheel(_) => "wheel",
            Centre::Interior(_) => "interior",
            Centre::Translation => "translation",
        }
    }
}

/// The exact sliding ROS and its certificate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlideExact {
    /// 1 − u*.
    pub ros: f64,
    /// Least friction utilisation u*.
    pub u_star: f64,
    pub centre: Centre,
    /// Optimal friction force of the deck on each wheel (N, P, S), body frame x–y, N.
    pub friction_body: [Vector2<f64>; 3],
    /// max_i |f_i| / (μ·F_Ri) of the returned friction (= u* up to `duality_gap`).
    pub max_utilisation: f64,
    /// |Σ f + F_h| + |Σ p × f + M_z| / L, N (L the largest wheel distance from N).
    pub equilibrium_residual: f64,
    /// `max_utilisation` − 1/D(w) ≥ 0: bounds the error of `u_star`.
    pub duality_gap: f64,
}

/// Exact sliding ROS from the load state (reactions from statics).
pub fn ros_slide_exact(
    geometry: &Geometry,
    load: &LoadState,
    mu: f64,
) -> Result<SlideExact, StateError> {
    let (in_plane, reactions) = sliding_inputs(geometry, load)?;
    ros_slide_exact_from(geometry, &in_plane, &reactions, mu)
}

/// Exact sliding ROS from given in-plane loads and normal reactions.
pub fn ros_slide_exact_from(
    geometry: &Geometry,
    in_plane: &InPlaneLoad,
    reactions: &Reactions,
    mu: f64,
) -> Result<SlideExact, StateError> {
    ros_slide_exact_near(geometry, in_plane, reactions, mu, None)
}

/// As [`ros_slide_exact_from`], with a guess of the critical centre (body frame x–y from N, m; the last step's,
/// along a run): Newton starts from the rotation about it, and the answer is kept only if it is certified as
/// tightly as a cold start's (equilibrium within 1e-10 of μ·ΣF_R), else the cold start is run. The guess changes
/// the cost, not the answer (beyond round-off).
pub fn ros_slide_exact_near(
    geometry: &Geometry,
    in_plane: &InPlaneLoad,
    reactions: &Reactions,
    mu: f64,
    near_centre_body: Option<Vector2<f64>>,
) -> Result<SlideExact, StateError> {
    let c = capacities(reactions, mu)?;
    let p = Wheel::ALL.map(|w| wheel_xy(geometry, w));
    let length = p.iter().map(|q| q.norm()).fold(0.0, f64::max);
    let f = in_plane.f_h_body;
    // Dual variables w = (v_x, v_y, Ω = ω·L); P(w) = a·w.
    let a = Vector3::new(f.x, f.y, in_plane.m_z_n / length);
    let a_norm = a.norm();
    let c_total: f64 = c.iter().sum();
    if a_norm <= 1e-14 * c_total {
        return Ok(SlideExact {
            ros: 1.0,
            u_star: 0.0,
            centre: Centre::Translation,
            friction_body: [Vector2::zeros(); 3],
            max_utilisation: 0.0,
            equilibrium_residual: a_norm,
            duality_gap: 0.0,
        });
    }
    // v_i = A_i·w.
    let a_i: [Matrix2x3<f64>; 3] =
        p.map(|q| Matrix2x3::new(1.0, 0.0, -q.y / length, 0.0, 1.0, q.x / length));
    // The plane P(w) = 1: w = w0 + B·z.
    let e = a / a_norm;
    let helper = if e.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let b1 = e.cross(&helper).normalize();
    let b2 = e.cross(&b1);
    let basis = Matrix3x2::from_columns(&[b1, b2]);
    let w0 = a / (a_norm * a_norm);
    let b_i: [Vector2<f64>; 3] = a_i.map(|m| m * w0);
    let c_i: [Matrix2<f64>; 3] = a_i.map(|m| m * basis);
    let d_of =
        |z: &Vector2<f64>| -> f64 { (0..3).map(|i| c[i] * (b_i[i] + c_i[i] * z).norm()).sum() };

    // 0. From a guessed centre, the rotation about it scaled onto the plane P(w) = 1. D is convex (a sum of norms
    //    of affine maps of z), so a point where the friction it implies balances the loads is D's global minimum and
    //    no kink lies lower: the kinks need not be computed. A centre within 1e-6·L of a wheel may be a kink's,
    //    reached only to round-off: the cold start decides that one.
    let guess = near_centre_body
        .filter(|c| p.iter().all(|q| (c - q).norm() > 1e-9 * length))
        .and_then(|c| {
            let w = Vector3::new(c.y, -c.x, length);
            let power = a.dot(&w);
            (power.abs() > 1e-12 * a_norm * w.norm()).then(|| basis.transpose() * (w / power - w0))
        })
        .filter(|z| z.iter().all(|v| v.is_finite()));
    if let Some(z0) = guess {
        let z = newton_from(&d_of, &b_i, &c_i, &c, z0, d_of(&z0));
        let answer = finish(
            z, None, &d_of, &b_i, &c_i, &c, &p, &w0, &basis, length, in_plane,
        );
        let certified = answer.equilibrium_residual <= WARM_RESIDUAL * c_total;
        let off_the_wheels = match answer.centre {
            Centre::Interior(centre) => p.iter().all(|q| (centre - q).norm() > 1e-6 * length),
            _ => true,
        };
        if certified && off_the_wheels {
            return Ok(answer);
        }
    }

    // 1. The kinks (rotation about wheel k): where v_k = 0, with the subgradient multiplier q_k that would balance
    //    the other two wheels' terms there. A kink with |q_k| ≤ 1 is the minimum.
    let mut kinks: [Option<Kink>; 3] = [None; 3];
    for k in 0..3 {
        let Some(ck_inv) = c_i[k].try_inverse() else {
            continue;
        };
        let z_k = -(ck_inv * b_i[k]);
        let d_k = d_of(&z_k);
        if !(z_k.iter().all(|v| v.is_finite()) && d_k.is_finite()) {
            continue;
        }
        let mut g = Vector2::zeros();
        for i in (0..3).filter(|&i| i != k) {
            let r = b_i[i] + c_i[i] * z_k;
            g += c[i] * c_i[i].transpose() * (r / r.norm());
        }
        kinks[k] = Some((z_k, d_k, -(ck_inv.transpose() * g) / c[k]));
    }
    let optimal_kink = (0..3).find(|&k| kinks[k].is_some_and(|(_, _, q)| q.norm() <= 1.0 + 1e-12));

    // 2. Otherwise the minimum is a smooth point: damped Newton from the best of z = 0 and (just off) the kinks.
    //    If Newton ends no lower than a kink, the minimum is that kink (up to round-off in |q_k| − 1).
    let best_kink = (0..3)
        .filter_map(|k| kinks[k].map(|(_, d, _)| (k, d)))
        .min_by(|a, b| a.1.total_cmp(&b.1));
    let kink = match optimal_kink {
        Some(k) => Some(k),
        None => {
            let z_newton = newton(&d_of, &b_i, &c_i, &c, &kinks);
            let d_newton = d_of(&z_newton);
            match best_kink {
                Some((k, d)) if d <= d_newton => Some(k),
                _ => {
                    return Ok(finish(
                        z_newton, None, &d_of, &b_i, &c_i, &c, &p, &w0, &basis, length, in_plane,
                    ));
                }
            }
        }
    };
    let k = kink.expect("a kink was chosen");
    let (z_k, _, q_k) = kinks[k].expect("the chosen kink exists");
    Ok(finish(
        z_k,
        Some((k, q_k)),
        &d_of,
        &b_i,
        &c_i,
        &c,
        &p,
        &w0,
        &basis,
        length,
        in_plane,
    ))
}

/// A kink of the sliding distance function (rotation about wheel k): the point z_k, the value there, and the
/// subgradient multiplier q_k that balances the other two wheels (|q_k| ≤ 1: the kink is the minimum).
type Kink = (Vector2<f64>, f64, Vector2<f64>);

/// How well a warm-started answer must balance the loads to be kept, as a fraction of μ·ΣF_R: ten times tighter
/// than what the tests hold every answer to.
const WARM_RESIDUAL: f64 = 1e-10;

/// Damped Newton on D over the plane, from the best of z = 0 and points just off the kinks.
fn newton(
    d_of: &dyn Fn(&Vector2<f64>) -> f64,
    b_i: &[Vector2<f64>; 3],
    c_i: &[Matrix2<f64>; 3],
    c: &[f64; 3],
    kinks: &[Option<Kink>; 3],
) -> Vector2<f64> {
    let mut z = Vector2::zeros();
    let mut d = d_of(&z);
    // Leave the lowest non-optimal kink along its steepest descent ray: d = C_k⁻¹·q/|q| (the directional
    // derivative there is c_k·|C_k d|·(1 − |q|) < 0), to the ray's minimum. It seeds Newton next to the minimum.
    let lowest = (0..3)
        .filter_map(|k| kinks[k].map(|x| (k, x)))
        .min_by(|a, b| a.1 .1.total_cmp(&b.1 .1));
    if let Some((k, (zk, _, q))) = lowest {
        if let Some(inv) = c_i[k].try_inverse() {
            let trial = ray_minimum(d_of, &zk, &(inv * (q / q.norm())));
            let dt = d_of(&trial);
            if dt.is_finite() && dt < d {
                z = trial;
                d = dt;
            }
        }
    }
    newton_from(d_of, b_i, c_i, c, z, d)
}

/// Damped Newton on D over the plane from `z` (where D = `d`).
fn newton_from(
    d_of: &dyn Fn(&Vector2<f64>) -> f64,
    b_i: &[Vector2<f64>; 3],
    c_i: &[Matrix2<f64>; 3],
    c: &[f64; 3],
    mut z: Vector2<f64>,
    mut d: f64,
) -> Vector2<f64> {
    let grad_hess = |z: &Vector2<f64>| {
        let mut grad = Vector2::zeros();
        let mut hess = Matrix2::zeros();
        for i in 0..3 {
            let r = b_i[i] + c_i[i] * z;
            let n = r.norm().max(1e-300);
            let u = r / n;
            grad += c[i] * c_i[i].transpose() * u;
            let proj = Matrix2::identity() - u * u.transpose();
            hess += (c[i] / n) * c_i[i].transpose() * proj * c_i[i];
        }
        (grad, hess)
    };
    let (mut grad, mut hess) = grad_hess(&z);
    for _ in 0..100 {
        let reg = 1e-12 * hess.trace().abs().max(1e-300);
        let step = (hess + Matrix2::identity() * reg)
            .try_inverse()
            .map(|h| -(h * grad))
            .unwrap_or(-grad);
        let slope = grad.dot(&step);
        if !(slope < 0.0) {
            break;
        }
        // Armijo on D, or — once D no longer resolves the progress (δD ~ |δz|² hits round-off) — a smaller
        // gradient at no higher D.
        let mut alpha = 1.0;
        let mut accepted = false;
        for _ in 0..60 {
            let trial = z + step * alpha;
            let dt = d_of(&trial);
            // The gradient and Hessian only where the trial can be accepted (a rejected trial needs neither).
            let accept = if dt <= d + 1e-4 * alpha * slope {
                Some(grad_hess(&trial))
            } else if dt <= d * (1.0 + 4.0 * f64::EPSILON) {
                Some(grad_hess(&trial)).filter(|(g_t, _)| g_t.norm() < grad.norm())
            } else {
                None
            };
            if let Some((g_t, h_t)) = accept {
                z = trial;
                d = dt;
                grad = g_t;
                hess = h_t;
                accepted = true;
                break;
            }
            alpha *= 0.5;
        }
        if !accepted || (step * alpha).norm() <= 1e-16 * (1.0 + z.norm()) {
            break;
        }
    }
    z
}

/// The minimum of the convex D along z0 + s·dir, s ≥ 0: bracket by doubling, then golden section.
fn ray_minimum(
    d_of: &dyn Fn(&Vector2<f64>) -> f64,
    z0: &Vector2<f64>,
    dir: &Vector2<f64>,
) -> Vector2<f64> {
    let at = |s: f64| d_of(&(z0 + dir * s));
    // Bracket: grow the step by 4× from 1e-6 of the scale until D stops decreasing.
    let (mut lo, mut hi) = (0.0, 1e-6 * (1.0 + z0.norm()) / dir.norm().max(1e-300));
    let mut d_hi = at(hi);
    for _ in 0..60 {
        let next = hi * 4.0;
        let d_next = at(next);
        if !(d_next < d_hi) {
            hi = next;
            break;
        }
        lo = hi / 4.0;
        hi = next;
        d_hi = d_next;
    }
    // Golden section to ~1e-4 of the bracket, one new evaluation per iteration: a seed for Newton, which
    // converges quadratically from there.
    let phi = 0.5 * (5f64.sqrt() - 1.0);
    let mut a = hi - phi * (hi - lo);
    let mut b = lo + phi * (hi - lo);
    let (mut fa, mut fb) = (at(a), at(b));
    for _ in 0..20 {
        if fa < fb {
            hi = b;
            b = a;
            fb = fa;
            a = hi - phi * (hi - lo);
            fa = at(a);
        } else {
            lo = a;
            a = b;
            fa = fb;
            b = lo + phi * (hi - lo);
            fb = at(b);
        }
    }
    z0 + dir * (0.5 * (lo + hi))
}

/// The primal (friction) from the optimality conditions at z*, the centre and the certificate.
#[allow(clippy::too_many_arguments)]
fn finish(
    z_star: Vector2<f64>,
    kink: Option<(usize, Vector2<f64>)>,
    d_of: &dyn Fn(&Vector2<f64>) -> f64,
    b_i: &[Vector2<f64>; 3],
    c_i: &[Matrix2<f64>; 3],
    c: &[f64; 3],
    p: &[Vector2<f64>; 3],
    w0: &Vector3<f64>,
    basis: &Matrix3x2<f64>,
    length: f64,
    in_plane: &InPlaneLoad,
) -> SlideExact {
    let f = in_plane.f_h_body;
    let d_star = d_of(&z_star);
    let u_star = 1.0 / d_star;
    let mut friction_body = [Vector2::zeros(); 3];
    for i in 0..3 {
        let dir = match kink {
            Some((k, q)) if k == i => q,
            _ => {
                let r = b_i[i] + c_i[i] * z_star;
                r / r.norm()
            }
        };
        friction_body[i] = -(u_star * c[i]) * dir;
    }
    let sum_f: Vector2<f64> = friction_body.iter().sum();
    let sum_m: f64 = (0..3).map(|i| cross2(&p[i], &friction_body[i])).sum();
    let equilibrium_residual = (sum_f + f).norm() + (sum_m + in_plane.m_z_n).abs() / length;
    let max_utilisation = (0..3)
        .map(|i| friction_body[i].norm() / c[i])
        .fold(0.0, f64::max);

    let w = w0 + basis * z_star;
    let (v, omega) = (Vector2::new(w.x, w.y), w.z / length);
    let centre = match kink {
        Some((k, _)) => Centre::Wheel(Wheel::ALL[k]),
        None if (w.z).abs() <= 1e-9 * v.norm() => Centre::Translation,
        None => Centre::Interior(Vector2::new(-v.y, v.x) / omega),
    };
    SlideExact {
        ros: 1.0 - u_star,
        u_star,
        centre,
        friction_body,
        max_utilisation,
        equilibrium_residual,
        duality_gap: max_utilisation - u_star,
    }
}
