//! Checks of `references::rocking_critical_pulse_s`, the critical duration of a rectangular pulse of horizontal
//! deck acceleration that overturns a helicopter whose axis wheels are rolling spheres: against an independent
//! time integration of the equation of motion, against its limits, and against Housner's small-angle formula.
//!
//! Body frame: origin N, x aft, y starboard, z up. Reference type: m = 5000 kg, CoG (4.0, 0, 1.6) m, principal
//! inertia about the CoG (8000, 35000, 32000) kg·m², contacts N (0, 0), P (5.0, −1.22), S (5.0, +1.22) m, wheel
//! radius 0.05 m.

use helistab_analytic::references::{rocking_critical_pulse_s, RockingBody, RockingError};
use helistab_analytic::{Geometry, TipAxis, STANDARD_GRAVITY};
use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

const G: f64 = STANDARD_GRAVITY;
const M: f64 = 5000.0;
const R_WHEEL: f64 = 0.05;

fn p_cog() -> Vector3<f64> {
    Vector3::new(4.0, 0.0, 1.6)
}

fn contacts() -> [Vector3<f64>; 3] {
    [
        Vector3::zeros(),
        Vector3::new(5.0, -1.22, 0.0),
        Vector3::new(5.0, 1.22, 0.0),
    ]
}

fn inertia() -> Matrix3<f64> {
    Matrix3::from_diagonal(&Vector3::new(8000.0, 35000.0, 32000.0))
}

fn body(axis: TipAxis) -> RockingBody {
    let geometry = Geometry::tricycle(5.0, 1.22, 4.0, 0.0, 1.6).unwrap();
    RockingBody::about(&geometry, &inertia(), M, axis, R_WHEEL)
}

/// The rigid motion of the 3-D body written from the contact points alone (not from `Geometry`): tipping about the
/// line A–B turns the body by θ about the line through the sphere centres (away from the lifting wheel C), and the
/// spheres roll by r·θ towards the tip.
struct Rocking3d {
    /// Unit in-plane normal of A–B, towards C.
    n: Vector3<f64>,
    /// Unit rotation axis of the tip (the CoG moves over the axis for θ > 0).
    w: Unit<Vector3<f64>>,
    /// A sphere centre at θ = 0 and the CoG relative to it.
    c0: Vector3<f64>,
    rho: Vector3<f64>,
    i_e: f64,
}

impl Rocking3d {
    fn new(a: Vector3<f64>, b: Vector3<f64>, c: Vector3<f64>) -> Self {
        let along = (b - a).normalize();
        let mut n = Vector3::z().cross(&along);
        if n.dot(&(c - a)) < 0.0 {
            n = -n;
        }
        // Turning about n × z moves a point above the axis towards −n, over the axis.
        let w = Unit::new_normalize(n.cross(&Vector3::z()));
        let c0 = a + Vector3::z() * R_WHEEL;
        let i_e = w.dot(&(inertia() * w.into_inner()));
        Rocking3d {
            n,
            w,
            c0,
            rho: p_cog() - c0,
            i_e,
        }
    }

    /// (p_G, dp_G/dθ, d²p_G/dθ²) in the deck frame.
    fn cog(&self, th: f64) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let q = Rotation3::from_axis_angle(&self.w, th) * self.rho;
        let w = self.w.into_inner();
        let p = self.c0 - self.n * (R_WHEEL * th) + q;
        let dp = -self.n * R_WHEEL + w.cross(&q);
        let ddp = w.cross(&w.cross(&q));
        (p, dp, ddp)
    }

    /// θ̈ from Lagrange's equation d/dt(I·θ̇) − ½·I'·θ̇² + V' = 0, V = m·(g·z + a·n·p) (the inertial load −m·a·n).
    fn accel(&self, th: f64, om: f64, a: f64) -> f64 {
        let (_, dp, ddp) = self.cog(th);
        let i = self.i_e + M * dp.norm_squared();
        let di = 2.0 * M * dp.dot(&ddp);
        let dv = M * (Vector3::z() * G + self.n * a).dot(&dp);
        -(0.5 * di * om * om + dv) / i
    }

    /// The angle where the CoG is over the sphere-centre line (z_G is largest), by bisection on dz_G/dθ.
    fn crest(&self) -> f64 {
        let (mut lo, mut hi) = (0.0, 1.5);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if self.cog(mid).1.z > 0.0 {
                lo = mid
            } else {
                hi = mid
            }
        }
        0.5 * (lo + hi)
    }

    /// RK4 through the pulse of `a` for `t_pulse` s, then under gravity alone: true if θ passes the crest.
    fn overturns(&self, a: f64, t_pulse: f64) -> bool {
        let crest = self.crest();
        let step = |th: f64, om: f64, a: f64, dt: f64| {
            let k1 = (om, self.accel(th, om, a));
            let k2 = (
                om + 0.5 * dt * k1.1,
                self.accel(th + 0.5 * dt * k1.0, om + 0.5 * dt * k1.1, a),
            );
            let k3 = (
                om + 0.5 * dt * k2.1,
                self.accel(th + 0.5 * dt * k2.0, om + 0.5 * dt * k2.1, a),
            );
            let k4 = (
                om + dt * k3.1,
                self.accel(th + dt * k3.0, om + dt * k3.1, a),
            );
            (
                th + dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0),
                om + dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1),
            )
        };
        let n = (t_pulse / 2e-4).ceil() as usize;
        let dt = t_pulse / n as f64;
        let (mut th, mut om) = (0.0, 0.0);
        for _ in 0..n {
            (th, om) = step(th, om, a, dt);
        }
        for _ in 0..1_000_000 {
            if th > crest {
                return true;
            }
            if th < 0.0 {
                return false;
            }
            (th, om) = step(th, om, 0.0, 2e-4);
        }
        panic!("neither overturned nor back on the deck after 200 s (θ = {th}, θ̇ = {om})");
    }
}

fn rocking_3d(axis: TipAxis) -> Rocking3d {
    let [n, p, s] = contacts();
    match axis {
        TipAxis::NP => Rocking3d::new(n, p, s),
        TipAxis::PS => Rocking3d::new(p, s, n),
        TipAxis::NS => Rocking3d::new(n, s, p),
    }
}

/// Housner's small-angle rocking block (r = 0): θ̈ = p²·(θ − α + a/g) in the pulse, p²·(θ − α) after, with
/// α = atan(d/h), p² = m·g·R/I_O, R = |(d, h)|, I_O = I_e + m·R². From rest θ = (a/g − α)·(cosh pt − 1); the body
/// clears the separatrix θ̇ = p·(α − θ) iff e^{pT} ≥ a/(a − g·α), so T_H = ln(a/(a − g·α))/p.
fn housner_pulse_s(b: &RockingBody, a: f64) -> f64 {
    let alpha = (b.d / b.h).atan();
    let r = b.d.hypot(b.h);
    let p = (b.mass * G * r / (b.inertia_axis_cog + b.mass * r * r)).sqrt();
    (a / (a - G * alpha)).ln() / p
}

#[test]
fn the_critical_pulse_separates_overturning_from_return_in_a_time_integration() {
    for axis in [TipAxis::NP, TipAxis::PS] {
        let b = body(axis);
        let sim = rocking_3d(axis);
        // The two constructions agree on the body.
        assert!((sim.crest() - b.tip_over_angle()).abs() < 1e-9);
        assert!((sim.i_e - b.inertia_axis_cog).abs() < 1e-9);
        let a_s = b.static_tip_accel(G);
        for k in [1.3, 2.0, 4.0] {
            let a = k * a_s;
            let t_c = rocking_critical_pulse_s(&b, a, G).unwrap();
            assert!(
                sim.overturns(a, 1.005 * t_c),
                "{axis:?} {k}·a_s: T = 1.005·{t_c}"
            );
            assert!(
                !sim.overturns(a, 0.995 * t_c),
                "{axis:?} {k}·a_s: T = 0.995·{t_c}"
            );
            let t_h = housner_pulse_s(&b, a);
            println!(
                "{axis:?}: a_s = {a_s:.4} m/s², θ_c = {:.4}°, {k}·a_s: T_c = {t_c:.5} s, Housner {t_h:.5} s \
                 ({:+.1} %)",
                b.tip_over_angle().to_degrees(),
                100.0 * (t_h / t_c - 1.0)
            );
        }
    }
}

#[test]
fn the_tip_over_angle_is_over_the_sphere_centres() {
    let b = body(TipAxis::NP);
    let deg = b.tip_over_angle().to_degrees();
    assert!((31.4..31.5).contains(&deg), "{deg}");
    // Over the contact points instead: atan(d/h), 2.6 % smaller for r = 0.05 m (1.3 % for r = 0.025 m).
    let contact = (b.d / b.h).atan().to_degrees();
    let short = 1.0 - contact / deg;
    assert!((0.025..0.027).contains(&short), "{short}");
    let half = RockingBody {
        wheel_radius: 0.025,
        ..b
    };
    let short_half = 1.0 - contact / half.tip_over_angle().to_degrees();
    assert!((0.012..0.014).contains(&short_half), "{short_half}");
}

#[test]
fn the_critical_pulse_diverges_at_the_threshold_vanishes_for_large_a_and_decreases() {
    for axis in [TipAxis::NP, TipAxis::PS] {
        let b = body(axis);
        let a_s = b.static_tip_accel(G);
        assert!(matches!(
            rocking_critical_pulse_s(&b, a_s, G),
            Err(RockingError::NeverTips { .. })
        ));
        assert!(matches!(
            rocking_critical_pulse_s(&b, 0.5 * a_s, G),
            Err(RockingError::NeverTips { .. })
        ));
        assert!(matches!(
            rocking_critical_pulse_s(&b, f64::NAN, G),
            Err(RockingError::Invalid { .. })
        ));
        // a → a_s⁺: T_c grows like ln(1/(a − a_s)), without bound.
        let near: Vec<f64> = (2..=13)
            .map(|k| rocking_critical_pulse_s(&b, a_s * (1.0 + 10f64.powi(-k)), G).unwrap())
            .collect();
        for w in near.windows(2) {
            assert!(w[1] > w[0] + 0.1, "{near:?}");
        }
        let t_13 = rocking_critical_pulse_s(&b, 1.3 * a_s, G).unwrap();
        assert!(near[near.len() - 1] > 5.0 * t_13, "{near:?} vs {t_13}");
        // a → ∞: a·T_c → √(2·(I(0)/m)·g·(|ρ_c| − h'))/h, and T_c = 0 at a = +∞.
        let hp = b.h - R_WHEEL;
        let i0 = b.inertia_axis_cog / M + b.d * b.d + b.h * b.h;
        let limit = (2.0 * i0 * G * (b.d.hypot(hp) - hp)).sqrt() / b.h;
        for k in [1e4, 1e6, 1e9] {
            let a = k * a_s;
            let t = rocking_critical_pulse_s(&b, a, G).unwrap();
            assert!(
                ((a * t) / limit - 1.0).abs() < 10.0 / k.sqrt(),
                "{k}: {}",
                a * t / limit
            );
        }
        assert_eq!(rocking_critical_pulse_s(&b, f64::INFINITY, G), Ok(0.0));
        // Monotone decreasing in a.
        let mut last = f64::INFINITY;
        for i in 0..400 {
            let a = a_s * (1.0 + 1e-6 * 1.06f64.powi(i));
            let t = rocking_critical_pulse_s(&b, a, G).unwrap();
            assert!(t < last, "{a}: {t} ≥ {last}");
            last = t;
        }
    }
}

/// A slender block on point wheels (r = 0, α → 0) is Housner's case: the exact reference approaches his formula.
#[test]
fn a_slender_block_on_point_wheels_approaches_housner() {
    let err = |alpha: f64| {
        let h = 2.0;
        let d = h * alpha.tan();
        let b = RockingBody {
            mass: 1000.0,
            inertia_axis_cog: 1000.0 * (d * d + h * h) / 3.0,
            d,
            h,
            wheel_radius: 0.0,
        };
        let a = 2.0 * b.static_tip_accel(G);
        (housner_pulse_s(&b, a) / rocking_critical_pulse_s(&b, a, G).unwrap() - 1.0).abs()
    };
    let (e1, e2) = (err(0.02), err(0.002));
    assert!(e1 < 0.01 && e2 < 0.1 * e1, "{e1} {e2}");
    // For the helicopter Housner is well short.
    let b = body(TipAxis::NP);
    for k in [1.3, 2.0, 4.0] {
        let a = k * b.static_tip_accel(G);
        let ratio = housner_pulse_s(&b, a) / rocking_critical_pulse_s(&b, a, G).unwrap();
        assert!(ratio < 0.9, "{k}: {ratio}");
    }
}
