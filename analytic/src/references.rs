//! Closed-form reference solutions (in the manner of Drake's `benchmarks/`): each is a small function with its
//! derivation, called by the tests of every crate so that the simulation is checked against an answer that does
//! not come from the code under test.
//!
//! Every function here is written from the wheel contact points and the CoG of a [`Geometry`] and from the
//! physical parameters it is given; none calls the ROS code of this crate, whose results they check (the only
//! thing taken from the rest of the crate is the [`Geometry`] container and, for [`static_tilt_tip_angle`], its
//! axis distances).
//!
//! Frame and signs, as in the whole crate: the helicopter body frame, origin at the nose-wheel contact point N,
//! x aft, y to starboard, z up (normal to the deck); right-hand rule for rotations and moments. A deck roll φ > 0 is
//! starboard side down, i.e. a positive rotation about the deck's forward axis −x; a deck pitch θ > 0 is bow up, a
//! positive rotation about +y. The helicopter stands with its heading along the deck (body axes = deck axes).
//!
//! Where a reference is an implicit equation, its root is found by bisection on a bracket the caller gives, and a
//! bracket without a sign change is an error ([`BracketError`]), never a silently wrong number.

use crate::geometry::Geometry;
use crate::geometry::TipAxis;
use crate::geometry::Wheel;
use crate::kinematics::Fidelity;
use nalgebra::{Matrix3, Vector2, Vector3};

/// Static tilt at which the helicopter tips about `axis` on a still deck inclined by φ, with the downhill
/// direction `downhill_body` (a unit in-plane vector of the body frame), no other loads. Radians, or `None` if a
/// tilt in that direction never tips about that axis.
///
/// Derivation: the specific force is g·(sin φ·u, −cos φ), so MMS = tan φ and, with n the axis normal pointing at
/// the lifting wheel, ROS = 1 + CGZ·tan φ·(n·u)/d_G. ROS = 0 at tan φ = −d_G / (CGZ·(n·u)), for n·u < 0.
/// For a starboard-down roll (u = +y) about N–S on the symmetric tricycle: tan φ = (LY·CGX − FR·CGY)/(FR·CGZ).
pub fn static_tilt_tip_angle(
    geometry: &Geometry,
    axis: TipAxis,
    downhill_body: Vector2<f64>,
) -> Option<f64> {
    let ax = geometry.axis(axis);
    let n_u = ax.n_body.x * downhill_body.x + ax.n_body.y * downhill_body.y;
    if n_u >= 0.0 {
        return None;
    }
    Some((-ax.d_cog / (geometry.cgz() * n_u)).atan())
}

/// Starboard-down roll at which the helicopter tips about N–S on a still deck, radians
/// (the foundation scenario's reference: 31.383° for the reference body).
pub fn static_roll_tip_angle_ns(geometry: &Geometry) -> f64 {
    static_tilt_tip_angle(geometry, TipAxis::NS, Vector2::new(0.0, 1.0))
        .expect("a starboard-down roll always tips a standing helicopter about N–S")
}

// ---------------------------------------------------------------------------------------------------------------
// Root finding
// ---------------------------------------------------------------------------------------------------------------

/// Why a bracketed root of a reference's residual could not be found.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum BracketError {
    /// The residual has the same sign at both ends: the bracket holds no root, or an even number of them.
    #[error(
        "no sign change of the residual on [{lo}, {hi}] ({f_lo:e} at {lo}, {f_hi:e} at {hi}): the bracket holds \
         no root, or an even number of them"
    )]
    NoSignChange {
        lo: f64,
        hi: f64,
        f_lo: f64,
        f_hi: f64,
    },
    /// The residual is NaN or infinite somewhere in the bracket (a parameter is not finite).
    #[error("the residual is not finite ({value}) at {x}")]
    NotFinite { x: f64, value: f64 },
    /// The bracket is not a finite interval lo < hi.
    #[error("the bracket [{lo}, {hi}] is not a finite interval with lo < hi")]
    BadBracket { lo: f64, hi: f64 },
}

/// A root of `f` on `[lo, hi]` by bisection, to the resolution of f64 (the bracket is halved until its ends are
/// adjacent floats; at most 2100 halvings cover any finite bracket). Requires a sign change between the ends;
/// returns an end where `f` is exactly zero, or whichever of the two final ends has the smaller |f|.
pub(crate) fn bisect(f: impl Fn(f64) -> f64, (lo, hi): (f64, f64)) -> Result<f64, BracketError> {
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(BracketError::BadBracket { lo, hi });
    }
    let eval = |x: f64| {
        let value = f(x);
        if value.is_finite() {
            Ok(value)
        } else {
            Err(BracketError::NotFinite { x, value })
        }
    };
    let (mut lo, mut hi) = (lo, hi);
    let (mut f_lo, mut f_hi) = (eval(lo)?, eval(hi)?);
    if f_lo == 0.0 {
        return Ok(lo);
    }
    if f_hi == 0.0 {
        return Ok(hi);
    }
    if f_lo.signum() == f_hi.signum() {
        return Err(BracketError::NoSignChange { lo, hi, f_lo, f_hi });
    }
    for _ in 0..2100 {
        let mid = lo + 0.5 * (hi - lo);
        if !(mid > lo && mid < hi) {
            break;
        }
        let f_mid = eval(mid)?;
        if f_mid == 0.0 {
            return Ok(mid);
        }
        if f_mid.signum() == f_lo.signum() {
            (lo, f_lo) = (mid, f_mid);
        } else {
            (hi, f_hi) = (mid, f_mid);
        }
    }
    Ok(if f_lo.abs() <= f_hi.abs() { lo } else { hi })
}

// ---------------------------------------------------------------------------------------------------------------
// Shared pieces: the tipping axes from the contact points, the specific force of a deck roll
// ---------------------------------------------------------------------------------------------------------------

/// The unit direction e of the tipping axis through the contact points `a` and `b` (deck plane), oriented so that a
/// positive moment about it presses the lifting wheel at `c` onto the deck: e = z × n, n the in-plane unit normal of
/// A–B pointing at C. Written from the points alone (not from [`Geometry::axis`], which it checks).
///
/// With e so oriented, the normal reaction of the lifting wheel is proportional to e·M_A, the moment about the
/// axis of every applied load (its moment about any point A of the axis): the other two reactions act on the axis.
/// That reaction, and with it the ROS of Eq. (16) (= Eq. (1): ROS = F_RC·d_C/(m·a_z·d_G)), is zero where e·M_A = 0.
fn restoring_axis(a: Vector3<f64>, b: Vector3<f64>, c: Vector3<f64>) -> Vector3<f64> {
    let along = Vector3::new(b.x - a.x, b.y - a.y, 0.0).normalize();
    let mut n = Vector3::z().cross(&along);
    if n.dot(&(c - a)) < 0.0 {
        n = -n;
    }
    Vector3::z().cross(&n)
}

/// (φ, φ̇, φ̈) of φ = A·sin(2π·t/T), rad, rad/s, rad/s².
fn harmonic(amplitude: f64, period_s: f64, t: f64) -> (f64, f64, f64) {
    let w = std::f64::consts::TAU / period_s;
    let (s, c) = (w * t).sin_cos();
    (amplitude * s, amplitude * w * c, -amplitude * w * w * s)
}

/// The specific force f = g − a_G at the CoG (body frame, m/s²) of a helicopter riding rigidly on a deck that is
/// rolled by φ (> 0 starboard down) about an axis parallel to the body x axis through `p_pivot_body`, turning at
/// φ̇ and accelerating at φ̈.
///
/// In the body (= deck) frame the deck's angular velocity is ω = −φ̇·x̂ and its angular acceleration α = −φ̈·x̂;
/// gravity, (0, 0, −g) in the world, reads g·(0, sin φ, −cos φ). With r = p_G − p_pivot the pivot is fixed, so
/// a_G = α × r + ω × (ω × r) = (0, φ̈·r_z − φ̇²·r_y, −φ̈·r_y − φ̇²·r_z), and
///   f = (0, g·sin φ − φ̈·r_z + φ̇²·r_y, −g·cos φ + φ̈·r_y + φ̇²·r_z).
fn rolled_specific_force(
    g: f64,
    p_cog_body: &Vector3<f64>,
    p_pivot_body: &Vector3<f64>,
    (phi, dphi, ddphi): (f64, f64, f64),
) -> Vector3<f64> {
    let r = p_cog_body - p_pivot_body;
    Vector3::new(
        0.0,
        g * phi.sin() - ddphi * r.z + dphi * dphi * r.y,
        -g * phi.cos() + ddphi * r.y + dphi * dphi * r.z,
    )
}

// ---------------------------------------------------------------------------------------------------------------
// Dynamic roll: the N–S unload of a harmonic roll about a deep pivot
// ---------------------------------------------------------------------------------------------------------------

/// A harmonic deck roll φ(t) = A·sin(2π·t/T) (> 0 starboard down, already rolling at t = 0) about an axis parallel
/// to the helicopter's body x axis (the helicopter faces along the roll axis), through a fixed point.
///
/// | field | meaning | unit |
/// |---|---|---|
/// | `amplitude` | A | rad |
/// | `period_s` | T | s |
/// | `p_pivot_body` | a point of the roll axis, body frame at rest (e.g. (0, 0, −depth) for an axis `depth` below N) | m |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HarmonicRoll {
    pub amplitude: f64,
    pub period_s: f64,
    pub p_pivot_body: Vector3<f64>,
}

impl HarmonicRoll {
    /// (φ, φ̇, φ̈) at `t`: rad, rad/s, rad/s².
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        harmonic(self.amplitude, self.period_s, t)
    }
}

/// The moment about the N–S axis, N·m, of every load on a helicopter riding a [`HarmonicRoll`] at time `t`,
/// oriented so that > 0 presses the port wheel P onto the deck: the residual whose zero is the port wheel's unload
/// (ROS_NS = this / (m·a_z·d_G), Eq. 16 and Eq. 1).
///
/// **System.** The helicopter (mass m, inertia tensor `inertia_cog_body` about its CoG G in body axes) stands on a
/// deck that rolls about an axis parallel to its body x axis through `roll.p_pivot_body`; no wind, no rotors. It
/// rides rigidly with the deck (the quasi-static assumption), so its angular velocity and acceleration are the
/// deck's, ω = −φ̇·x̂ and α = −φ̈·x̂ (body frame).
///
/// **Derivation.** The loads other than the deck reactions are m·f at G, with f the specific force of
/// `rolled_specific_force` (gravity minus the CoG's acceleration about the pivot; for a pivot a depth D below N on
/// the centreline, h = D + CGZ and CGY = 0: f = (0, g·sin φ − h·φ̈, −g·cos φ + h·φ̇²)), and, for the rigid body,
/// d'Alembert's pure moment M_I = −(I_G·α + ω × I_G·ω). With I_G x̂ = (I_xx, I_yx, I_zx) (the first column of the
/// tensor),
///   −I_G·α = φ̈·(I_xx, I_yx, I_zx),   −ω × I_G·ω = −φ̇²·x̂ × (I_xx, I_yx, I_zx) = φ̇²·(0, I_zx, −I_yx).
/// With e = (S_x, S_y, 0)/|S| the N–S axis (see `restoring_axis`; (FR, LY, 0)/L on the symmetric tricycle) and
/// a_z = −f_z, the moment about N is r_G × m·f + k·M_I, k = 1 for [`Fidelity::RigidBody`] and 0 for
/// [`Fidelity::PointMass`], so
///   e·M = m·a_z·(e_y·CGX − e_x·CGY) − m·e_x·CGZ·f_y + k·[φ̈·(e_x·I_xx + e_y·I_yx) + φ̇²·e_y·I_zx].
/// On the symmetric tricycle with CGY = 0 and a principal x axis (I_yx = I_zx = 0) this is, times L,
///   m·LY·CGX·a_z − m·FR·CGZ·f_y + k·I_xx·FR·φ̈.
/// The point-mass form (k = 0) is the paper's Eq. (3)–(8), ROS = 1 − MMS·O_f·f_grav (θ_h = 0 here: a_h is lateral);
/// M_I enters the rigid body's ROS as one pure-moment term of Eq. (9).
///
/// **Which inertia.** I_G is the inertia about the CoG (body axes), not about the N–S axis nor about the roll axis
/// at deck level: m·f acts at G and already carries the motion of G about the pivot (the h·φ̈ term is the
/// parallel-axis part m·h²·φ̈ of the moment about the roll axis), so an inertia about any other point would count
/// that part twice. Nor is it e·I_G·e: α lies along x, not along the N–S axis, so the term is e·I_G·x̂·φ̈ (=
/// (FR/L)·I_xx·φ̈ for a principal x axis). This is what [`crate::kinematics::DeckKinematics::inertial_moment_body`]
/// applies and what the simulation's rigid body does.
pub fn harmonic_roll_moment_ns(
    geometry: &Geometry,
    mass: f64,
    inertia_cog_body: &Matrix3<f64>,
    roll: &HarmonicRoll,
    g: f64,
    fidelity: Fidelity,
    t: f64,
) -> f64 {
    let (phi, dphi, ddphi) = roll.at(t);
    let p_cog = geometry.p_cog_body();
    let f = rolled_specific_force(g, &p_cog, &roll.p_pivot_body, (phi, dphi, ddphi));
    let e = restoring_axis(
        geometry.p_wheel_body(Wheel::N),
        geometry.p_wheel_body(Wheel::S),
        geometry.p_wheel_body(Wheel::P),
    );
    let a_z = -f.z;
    let motion = mass * a_z * (e.y * p_cog.x - e.x * p_cog.y) - mass * e.x * p_cog.z * f.y;
    let k = match fidelity {
        Fidelity::PointMass => 0.0,
        Fidelity::RigidBody => 1.0,
    };
    let (i_xx, i_yx, i_zx) = (
        inertia_cog_body[(0, 0)],
        inertia_cog_body[(1, 0)],
        inertia_cog_body[(2, 0)],
    );
    let inertia = ddphi * (e.x * i_xx + e.y * i_yx) + dphi * dphi * e.y * i_zx;
    motion + k * inertia
}

/// The time, s, within `bracket` at which the port wheel unloads (ROS_NS = 0) on a [`HarmonicRoll`]: the root of
/// [`harmonic_roll_moment_ns`] (see there for the system and the derivation), by bisection to the resolution of
/// f64. The bracket must hold exactly one sign change of the moment (for the first starboard-down swing of the
/// dynamic_roll scenario, [0.5, 1.5] s); otherwise a [`BracketError`].
pub fn harmonic_roll_unload_time_ns(
    geometry: &Geometry,
    mass: f64,
    inertia_cog_body: &Matrix3<f64>,
    roll: &HarmonicRoll,
    g: f64,
    fidelity: Fidelity,
    bracket: (f64, f64),
) -> Result<f64, BracketError> {
    bisect(
        |t| harmonic_roll_moment_ns(geometry, mass, inertia_cog_body, roll, g, fidelity, t),
        bracket,
    )
}

// ---------------------------------------------------------------------------------------------------------------
// Ramps at a constant rate about an axis through N
// ---------------------------------------------------------------------------------------------------------------

/// The roll angle, rad, at which a deck rolling starboard-down at the constant rate `rate` (rad/s) about the body x
/// axis through N (at deck level) makes the helicopter slide in translation, friction coefficient `mu`. `None` if
/// it never does while pressed onto the deck (a_z > 0) within a quarter turn.
///
/// **System.** The helicopter rides rigidly on the deck (quasi-static), no wind, no rotors; the roll axis is the
/// body x axis through N (the default pivot of a tilt ramp). At constant rate α = 0.
///
/// **Derivation.** From `rolled_specific_force` with r = (·, CGY, CGZ) and φ̈ = 0, the specific force is
///   f = (0, g·sin φ + ω²·CGY, −g·cos φ + ω²·CGZ)   (the centripetal term −ω²·r points away from the axis),
/// so a_h = f_y (lateral, θ_h = 0 in Eq. 2) and a_z = g·cos φ − ω²·CGZ. The normal reactions sum to m·a_z, and
/// their centroid has x = CGX (moment balance about y: m·f_y at height CGZ has no moment about y), so it lies on
/// the line of action of the in-plane force m·a_h through the CoG. The deck's friction can then resist at most
/// μ·m·a_z, reached by a pure translation (any rotation sets the wheels' friction forces at angles and gives less
/// resultant): translation is the exact sliding mode, and the sliding ROS of Eq. (1), 1 − a_h/(μ·a_z) = 1 −
/// MMS/μ (MMS = a_h/a_z, section 4.1.1), vanishes at
///   g·sin φ + ω²·CGY = μ·(g·cos φ − ω²·CGZ).
/// With δ = atan μ, g·(sin φ − μ·cos φ) = g·√(1+μ²)·sin(φ − δ), so in closed form
///   φ = atan μ + asin(−ω²·(CGY + μ·CGZ) / (g·√(1+μ²))),
/// which is atan μ when ω → 0 (the still-deck slide, tan φ = μ). The rigid body adds no moment at constant rate
/// about a principal axis (ω × I_G·ω = 0); with products of inertia it would add ω²·(0, I_zx, −I_yx), a few N·m
/// at ramp rates, which this reference leaves out (the reference URDF has none). Tipping is not considered: the
/// caller checks that the slide comes first.
pub fn roll_ramp_translational_slide_angle(
    geometry: &Geometry,
    mu: f64,
    rate: f64,
    g: f64,
) -> Option<f64> {
    let (cgy, cgz) = (geometry.cgy(), geometry.cgz());
    let w2 = rate * rate;
    let s = -w2 * (cgy + mu * cgz) / (g * mu.hypot(1.0));
    if !(mu > 0.0 && s.abs() <= 1.0) {
        return None;
    }
    let phi = mu.atan() + s.asin();
    let a_z = g * phi.cos() - w2 * cgz;
    (phi > 0.0 && a_z > 0.0).then_some(phi)
}

/// The bow-up pitch angle, rad, at which a deck pitching at the constant rate `rate` (rad/s) about the body y axis
/// through N (at deck level) lifts the nose wheel (tips the helicopter about P–S). `None` if it never does while
/// pressed onto the deck (a_z > 0).
///
/// **System.** The helicopter rides rigidly on the deck (quasi-static), no wind, no rotors; the pitch axis is the
/// body y axis through N (the default pivot of a tilt ramp); θ > 0 bow up, a positive rotation about +y.
///
/// **Derivation.** Gravity reads g·(sin θ, 0, −cos θ) in the body frame (it pulls aft), and the CoG turns about the
/// axis at r = (CGX, ·, CGZ), so its centripetal acceleration is −ω²·(CGX, 0, CGZ) and
///   f = (g·sin θ + ω²·CGX, 0, −g·cos θ + ω²·CGZ).
/// With e the P–S axis oriented to press N down (`restoring_axis`) and r_PG = p_G − p_P, the moment of m·f about
/// the axis is m·e·(r_PG × f) = m·f·c, c = e × r_PG; for the symmetric tricycle c = (−CGZ, 0, CGX − FR) and
/// f·c = a_z·(FR − CGX) − f_x·CGZ (the nose lifts where f_x·CGZ = a_z·(FR − CGX): Eq. (1), (16)'s P–S analogue).
/// Writing (c_x, c_z) = −ρ·(cos θ₀, sin θ₀), f·c = g·ρ·sin(θ₀ − θ) + ω²·K with K = c_x·CGX + c_z·CGZ, so
///   θ = θ₀ + asin(ω²·K/(g·ρ)),   θ₀ = atan2(−c_z, −c_x)
/// (symmetric tricycle: θ₀ = atan((FR − CGX)/CGZ), the still-deck limit, and K = −FR·CGZ: the centripetal term
/// lifts the nose earlier).
pub fn pitch_ramp_nose_lift_angle(geometry: &Geometry, rate: f64, g: f64) -> Option<f64> {
    let p_p = geometry.p_wheel_body(Wheel::P);
    let e = restoring_axis(
        p_p,
        geometry.p_wheel_body(Wheel::S),
        geometry.p_wheel_body(Wheel::N),
    );
    let p_cog = geometry.p_cog_body();
    let c = e.cross(&(p_cog - p_p));
    let rho = c.x.hypot(c.z);
    let theta0 = (-c.z).atan2(-c.x);
    let w2 = rate * rate;
    let s = w2 * (c.x * p_cog.x + c.z * p_cog.z) / (g * rho);
    if !(s.abs() <= 1.0) {
        return None;
    }
    let theta = theta0 + s.asin();
    let a_z = g * theta.cos() - w2 * p_cog.z;
    (theta > 0.0 && a_z > 0.0).then_some(theta)
}

// ---------------------------------------------------------------------------------------------------------------
// Beam wind on a still deck: tip to port about N–P
// ---------------------------------------------------------------------------------------------------------------

/// The aerodynamic parameters of a beam-wind reference: a wind of speed U from starboard (relative direction
/// β = 90°: the air moves to port, along −y), the rotors turning at MPOG at full speed with the controls central.
/// Body frame throughout.
///
/// | field | meaning | paper | unit |
/// |---|---|---|---|
/// | `air_density` | ρ | Eq. 11 | kg/m³ |
/// | `a_side` | fuselage side area A_side | Eq. 12 | m² |
/// | `r_y` | lateral drag coefficient abeam, R_w(90°) of Eq. 13 unless the type gives its own | Eq. 12–13 | – |
/// | `p_cop_body` | centre of pressure (drag acts there) | §5.1 | m |
/// | `lift_l_u`, `lift_l_alpha` | L_U, L_α | Eq. 14 | N/(m/s), N/(m/s·rad) |
/// | `lift_r_0`, `lift_r_1` | R_0, R_1 | Eq. 14–15 | N |
/// | `p_hub_body` | main-rotor hub (lift acts there) | §5.2 | m |
/// | `n_mast_body` | unit mast axis (lift along it, torque about it) | §5.2–5.3 | – |
/// | `rotor_torque` | main-rotor torque Q at MPOG (≥ 0) | §5.3 | N·m |
/// | `counter_clockwise` | rotor turns counter-clockwise seen from above (torque on the fuselage about −n) | §5.3 | – |
/// | `p_tail_rotor_body` | tail-rotor hub (its force acts there) | §5.3–5.4 | m |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamWind {
    pub air_density: f64,
    pub a_side: f64,
    pub r_y: f64,
    pub p_cop_body: Vector3<f64>,
    pub lift_l_u: f64,
    pub lift_l_alpha: f64,
    pub lift_r_0: f64,
    pub lift_r_1: f64,
    pub p_hub_body: Vector3<f64>,
    pub n_mast_body: Vector3<f64>,
    pub rotor_torque: f64,
    pub counter_clockwise: bool,
    pub p_tail_rotor_body: Vector3<f64>,
}

impl BeamWind {
    /// Lateral drag at the centre of pressure, N: F_w = k_w·U², k_w = ½·ρ·A_side·R_w(90°) (Eq. 10–12), along the
    /// air's motion, −y.
    pub fn drag_body(&self, u: f64) -> Vector3<f64> {
        Vector3::new(
            0.0,
            -0.5 * self.air_density * self.a_side * self.r_y * u * u,
            0.0,
        )
    }

    /// The disc's angle of attack α_s, rad: asin(v̂_air·n) with v̂_air = (0, −1, 0), i.e. asin(−n_y) — zero for a
    /// mast tilted in the x–z plane (the beam wind then blows along the disc). The paper fixes α_s only head-on and
    /// tail-on (§5.2); this is the geometric angle the force models assume.
    pub fn alpha_s(&self) -> f64 {
        (-self.n_mast_body.y).clamp(-1.0, 1.0).asin()
    }

    /// MPOG lift magnitude R(U, α_s), N, Eq. (14) with U_L = (R_1 − R_0)/L_U (Eq. 15).
    pub fn lift(&self, u: f64) -> f64 {
        let alpha_s = self.alpha_s();
        let u_l = (self.lift_r_1 - self.lift_r_0) / self.lift_l_u;
        if u <= u_l {
            (self.lift_l_u + self.lift_l_alpha * alpha_s) * u + self.lift_r_0
        } else {
            self.lift_l_alpha * alpha_s * u + self.lift_r_1
        }
    }

    /// The rotor torque on the fuselage, N·m: Q about the mast, opposite to the rotor's rotation (§5.3).
    pub fn torque_body(&self) -> Vector3<f64> {
        let sign = if self.counter_clockwise { -1.0 } else { 1.0 };
        self.n_mast_body * (sign * self.rotor_torque)
    }

    /// The tail-rotor force, N: lateral, at the tail-rotor hub, balancing the torque's yaw about the body z axis
    /// with the pedals central (§5.3: "the main rotor torque is balanced by the tail rotor force"): F_y·l = −Q_z,
    /// l the tail hub's distance aft of the main-rotor hub.
    pub fn tail_rotor_force_body(&self) -> Vector3<f64> {
        let lever = self.p_tail_rotor_body.x - self.p_hub_body.x;
        Vector3::new(0.0, -self.torque_body().z / lever, 0.0)
    }
}

/// The moment about the N–P axis, N·m, of every load on the helicopter in a beam wind of speed `u` (m/s) from
/// starboard on a level still deck, oriented so that > 0 presses the starboard wheel S onto the deck: the residual
/// whose zero is the starboard wheel's unload, the tip to port (ROS_NP = this / (m·g·d_G), Eq. 16 and Eq. 1).
///
/// **System.** The helicopter (mass m) stands on a level, still deck (f = (0, 0, −g), no inertial loads); the wind
/// blows from starboard (β = 90°), the rotors turn at MPOG. Loads, body frame (see [`BeamWind`]):
/// - weight m·g·(0, 0, −1) at the CoG;
/// - lateral drag (0, −½·ρ·A_side·R_y·U², 0) at the centre of pressure (Eq. 10–13 at β = 90°);
/// - lift R(U, α_s)·n at the hub, along the mast n (Eq. 14–15);
/// - rotor torque ∓Q·n, a pure moment (§5.3);
/// - tail-rotor force (0, −Q_z/l, 0) at the tail-rotor hub (§5.3–5.4).
///
/// **Derivation.** With e the N–P axis from N along P, oriented to press S down (`restoring_axis`: (−FR, LY, 0)/L on
/// the symmetric tricycle) and N the origin, the moment about the axis is e·(Σ p_i × F_i + M_torque), the r × F
/// sum of Eq. (9)'s force and moment terms (with the paper's f_i mirrored for N–P) times m·a_z/f_grav, plus the
/// weight's restoring moment m·g·d_G. For the reference body (CoP (5.0, 0, 1.8), hub (4.0, 0, 3.5) with the mast
/// 5° forward, tail hub (13.0, 0, 2.5), CoG (4, 0, 1.6), counter-clockwise rotor) the drag and lift destabilise,
/// the weight restores.
pub fn beam_wind_moment_np(geometry: &Geometry, mass: f64, g: f64, wind: &BeamWind, u: f64) -> f64 {
    let e = restoring_axis(
        geometry.p_wheel_body(Wheel::N),
        geometry.p_wheel_body(Wheel::P),
        geometry.p_wheel_body(Wheel::S),
    );
    let loads = [
        (geometry.p_cog_body(), Vector3::new(0.0, 0.0, -mass * g)),
        (wind.p_cop_body, wind.drag_body(u)),
        (wind.p_hub_body, wind.n_mast_body * wind.lift(u)),
        (wind.p_tail_rotor_body, wind.tail_rotor_force_body()),
    ];
    let m_n: Vector3<f64> =
        loads.iter().map(|(p, f)| p.cross(f)).sum::<Vector3<f64>>() + wind.torque_body();
    e.dot(&m_n)
}

/// The beam wind speed, m/s, within `bracket`, at which the helicopter tips to port about N–P (the starboard wheel
/// unloads): the root of [`beam_wind_moment_np`] (see there for the system and the derivation), by bisection to
/// the resolution of f64. The bracket must hold exactly one sign change (for the beam_wind_ramp scenario,
/// [15, 60] m/s); otherwise a [`BracketError`].
pub fn beam_wind_tip_speed_np(
    geometry: &Geometry,
    mass: f64,
    g: f64,
    wind: &BeamWind,
    bracket: (f64, f64),
) -> Result<f64, BracketError> {
    bisect(|u| beam_wind_moment_np(geometry, mass, g, wind, u), bracket)
}

// ---------------------------------------------------------------------------------------------------------------
// Rocking over on rolling wheels: the critical duration of a rectangular pulse of deck acceleration
// ---------------------------------------------------------------------------------------------------------------

/// A rigid helicopter rocking about one tipping axis while the two wheels on the axis, spheres of radius r, roll
/// without slipping on a level deck (no sliding, no bounce): the 1-DOF system of [`rocking_critical_pulse_s`].
///
/// | field | meaning | unit |
/// |---|---|---|
/// | `mass` | m | kg |
/// | `inertia_axis_cog` | I_e = eᵀ·I_G·e, the inertia about the axis direction e through the CoG | kg·m² |
/// | `d` | in-plane distance of the CoG from the axis (the line through the two contact points), > 0 | m |
/// | `h` | CoG height above the deck, > r | m |
/// | `wheel_radius` | r, ≥ 0 (0: the wheels are points, a rocking block) | m |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RockingBody {
    pub mass: f64,
    pub inertia_axis_cog: f64,
    pub d: f64,
    pub h: f64,
    pub wheel_radius: f64,
}

/// Why [`rocking_critical_pulse_s`] has no critical duration.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum RockingError {
    /// a ≤ a_s = g·d/h: the deck pulse never lifts the third wheel, however long it lasts.
    #[error(
        "a = {accel} m/s² does not exceed the static tipping threshold a_s = g·d/h = {threshold} m/s²: the body \
         never tips"
    )]
    NeverTips { accel: f64, threshold: f64 },
    /// A parameter is NaN or out of range (m > 0, I_e ≥ 0, d > 0, h > r ≥ 0, g > 0, all finite; a not NaN).
    #[error("{quantity} = {value} is not physical (need m > 0, I_e ≥ 0, d > 0, h > r ≥ 0, g > 0, finite)")]
    Invalid { quantity: &'static str, value: f64 },
    /// The critical release angle's bracket (0, θ_c) held no sign change (it always does for valid input).
    #[error(transparent)]
    Bracket(#[from] BracketError),
}

impl RockingBody {
    /// The rocking body about `axis`: d = the axis's `d_cog`, h = CGZ, I_e = eᵀ·I_G·e with e the axis's unit
    /// direction `e_body` and `inertia_cog_body` the inertia tensor about the CoG in body axes (kg·m²).
    pub fn about(
        geometry: &Geometry,
        inertia_cog_body: &Matrix3<f64>,
        mass: f64,
        axis: TipAxis,
        wheel_radius: f64,
    ) -> Self {
        let ax = geometry.axis(axis);
        RockingBody {
            mass,
            inertia_axis_cog: ax.e_body.dot(&(inertia_cog_body * ax.e_body)),
            d: ax.d_cog,
            h: geometry.cgz(),
            wheel_radius,
        }
    }

    /// The static threshold a_s = g·d/h, m/s²: at θ = 0 the contact line is the instantaneous centre, so the
    /// third wheel lifts once the inertial load's moment m·a·h about it exceeds the weight's m·g·d.
    pub fn static_tip_accel(&self, g: f64) -> f64 {
        g * self.d / self.h
    }

    /// The static tip-over angle θ_c = atan(d/(h − r)), rad: the CoG over the line through the sphere centres
    /// (each contact point stays under its sphere's centre, so that is where the weight's moment changes sign).
    pub fn tip_over_angle(&self) -> f64 {
        self.d.atan2(self.h - self.wheel_radius)
    }

    /// The critical release angle θ₁*, rad: a pulse that ends with the body at θ(T) ≥ θ₁* overturns it. The root
    /// in (0, θ_c) of V_eff(0) − V_eff(θ) − m·g·(z(θ_c) − z(θ)) (see [`rocking_critical_pulse_s`]) by
    /// bisection; 0 for a = +∞.
    pub fn critical_release_angle(&self, a: f64, g: f64) -> Result<f64, RockingError> {
        self.check(a, g)?;
        if a == f64::INFINITY {
            return Ok(0.0);
        }
        let (d, hp) = (self.d, self.h - self.wheel_radius);
        let rho_c = d.hypot(hp);
        let residual = |th: f64| {
            let z_rel = d * th.sin() + hp * th.cos();
            th * self.energy_gain_per_theta(a, g, th) - g * (rho_c - z_rel)
        };
        Ok(bisect(residual, (0.0, self.tip_over_angle()))?)
    }

    fn check(&self, a: f64, g: f64) -> Result<(), RockingError> {
        let finite = [
            ("m", self.mass),
            ("I_e", self.inertia_axis_cog),
            ("d", self.d),
            ("h", self.h),
            ("r", self.wheel_radius),
            ("g", g),
        ];
        for (quantity, value) in finite {
            if !value.is_finite() {
                return Err(RockingError::Invalid { quantity, value });
            }
        }
        let invalid = |quantity, value| Err(RockingError::Invalid { quantity, value });
        if !(self.mass > 0.0) {
            return invalid("m", self.mass);
        }
        if !(self.inertia_axis_cog >= 0.0) {
            return invalid("I_e", self.inertia_axis_cog);
        }
        if !(self.d > 0.0) {
            return invalid("d", self.d);
        }
        if !(self.wheel_radius >= 0.0) {
            return invalid("r", self.wheel_radius);
        }
        if !(self.h > self.wheel_radius) {
            return invalid("h", self.h);
        }
        if !(g > 0.0) {
            return invalid("g", g);
        }
        if a.is_nan() {
            return invalid("a", a);
        }
        let threshold = self.static_tip_accel(g);
        if !(a > threshold) {
            return Err(RockingError::NeverTips {
                accel: a,
                threshold,
            });
        }
        Ok(())
    }

    /// I(θ)/m = I_e/m + |ρ⊥(θ)|², m², with ρ⊥ from the (rolled-on) contact line to the CoG.
    fn inertia_per_mass(&self, th: f64) -> f64 {
        let (d, r, hp) = (self.d, self.wheel_radius, self.h - self.wheel_radius);
        let (s, c) = th.sin_cos();
        let x = d * c - hp * s;
        let z = r + d * s + hp * c;
        self.inertia_axis_cog / self.mass + x * x + z * z
    }

    /// (V_eff(0) − V_eff(θ))/(m·θ), m/s², written without cancellation (every term ≥ 0 for a > a_s, θ > 0):
    ///   a·r·(θ − sin θ) + (a·h − g·d)·sin θ + (g·h' + a·d)·(1 − cos θ),   all over θ.
    fn energy_gain_per_theta(&self, a: f64, g: f64, th: f64) -> f64 {
        let (d, r, h) = (self.d, self.wheel_radius, self.h);
        let hp = h - r;
        let (sinc, th_minus_sin, one_minus_cos) = if th == 0.0 {
            (1.0, 0.0, 0.0)
        } else {
            let t2 = th * th;
            // θ − sin θ cancels for small θ: its series to θ⁹ is exact to f64 below 0.1 rad.
            let tms = if th.abs() < 0.1 {
                th * t2 / 6.0 * (1.0 - t2 / 20.0 * (1.0 - t2 / 42.0 * (1.0 - t2 / 72.0)))
            } else {
                th - th.sin()
            };
            let half = (0.5 * th).sin();
            (th.sin() / th, tms / th, 2.0 * half * half / th)
        };
        a * r * th_minus_sin + (a * h - g * d) * sinc + (g * hp + a * d) * one_minus_cos
    }
}

/// The critical duration T_c, s, of a rectangular pulse of horizontal deck acceleration of magnitude `a` (m/s²)
/// that overturns a [`RockingBody`] about its axis: a pulse lasting T ≥ T_c overturns it, a shorter one does not.
///
/// **System.** The deck is level, gravity g normal to it. From t = 0 to T the deck accelerates at a in the deck
/// plane, perpendicular to the axis, towards the lifting wheel, so that the inertial load −m·a (deck frame) pushes
/// the CoG towards the axis; afterwards it is unaccelerated. The two wheels on the axis are spheres of radius r
/// that roll without slipping and never leave the deck.
///
/// **Kinematics.** In the plane normal to the axis (x along the axis normal n towards the CoG, z up, origin at the
/// contact line at θ = 0, deck frame), tipping by θ turns the body about the sphere centres, which roll by −r·θ:
///   x_G = −r·θ + d·cos θ − h'·sin θ,   z_G = r + d·sin θ + h'·cos θ,   h' = h − r.
/// The contact points are instantaneous centres, so KE = ½·I(θ)·θ̇², I(θ) = I_e + m·|ρ⊥|², with ρ⊥ =
/// (d·cos θ − h'·sin θ, r + d·sin θ + h'·cos θ) from the contact line to the CoG. The weight's moment about the
/// contact changes sign at x_G = x_contact, i.e. at θ_c = atan(d/h') ([`RockingBody::tip_over_angle`]).
///
/// **Energy.** During the pulse the deck-frame field is conservative, V_eff = m·g·z_G + m·a·x_G, so
///   ½·I(θ)·θ̇² = ΔV(θ) = V_eff(0) − V_eff(θ) = m·[a·r·(θ − sin θ) + (a·h − g·d)·sin θ + (g·h' + a·d)·(1 − cos θ)],
/// positive and increasing on (0, θ_c] iff a > a_s = g·d/h. After the pulse V_g = m·g·z_G, which peaks at θ_c,
/// so the body overturns iff ΔV(θ₁) ≥ m·g·(z_G(θ_c) − z_G(θ₁)), θ₁ = θ(T). The difference of the two sides grows
/// with θ₁ (its derivative is m·a·z_rel > 0, z_rel = ρ⊥_z), so there is one critical θ₁* in (0, θ_c)
/// ([`RockingBody::critical_release_angle`]), and
///   T_c = ∫₀^θ₁* dθ/θ̇ = ∫₀^√θ₁* √(2·I(u²)/(ΔV(u²)/u²)) du   (θ = u², removing the 1/√θ singularity),
/// evaluated by adaptive Gauss–Legendre quadrature to ~1e-12 relative. ΔV/θ → m·(a·h − g·d) at θ = 0, so T_c
/// grows like ln(1/(a − a_s)) as a → a_s⁺, and T_c ≈ √(2·(I(0)/m)·g·(|ρ_c| − h'))/(a·h) → 0 as a → ∞ (0 at a = +∞).
///
/// Errors: [`RockingError::NeverTips`] for a ≤ a_s, [`RockingError::Invalid`] for an unphysical parameter.
/// Housner's (1963) small-angle rocking-block formula, T_H = ln(a/(a − a_s))/p, is 14–21 % short of this on the
/// reference type at 1.3–4 × a_s (θ_c ≈ 31–33° is not small), so it is not this reference.
pub fn rocking_critical_pulse_s(body: &RockingBody, a: f64, g: f64) -> Result<f64, RockingError> {
    let theta_1 = body.critical_release_angle(a, g)?;
    if theta_1 == 0.0 {
        return Ok(0.0);
    }
    let integrand = |u: f64| {
        let th = u * u;
        (2.0 * body.inertia_per_mass(th) / body.energy_gain_per_theta(a, g, th)).sqrt()
    };
    Ok(integrate_adaptive(&integrand, 0.0, theta_1.sqrt(), 1e-13))
}

/// The nodes and weights of n-point Gauss–Legendre quadrature on [−1, 1], by Newton's method on P_n.
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let nf = n as f64;
    (1..=n)
        .map(|i| {
            let mut x = (std::f64::consts::PI * (i as f64 - 0.25) / (nf + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                // P_n(x) and P_n'(x) by the three-term recurrence.
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let kf = k as f64;
                    (p0, p1) = (p1, ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf);
                }
                dp = nf * (x * p1 - p0) / (x * x - 1.0);
                let step = p1 / dp;
                x -= step;
                if step.abs() <= 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// ∫ f over [lo, hi] by adaptive 12-point Gauss–Legendre: a panel is accepted when it agrees with the sum of its
/// halves to its share of `rel_tol` times the whole integral, or to roundoff.
fn integrate_adaptive(f: &impl Fn(f64) -> f64, lo: f64, hi: f64, rel_tol: f64) -> f64 {
    let rule = gauss_legendre(12);
    let panel = |a: f64, b: f64| {
        let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
        h * rule.iter().map(|(x, w)| w * f(c + h * x)).sum::<f64>()
    };
    fn refine(
        panel: &impl Fn(f64, f64) -> f64,
        (a, b): (f64, f64),
        whole: f64,
        tol: f64,
        depth: u32,
    ) -> f64 {
        let m = 0.5 * (a + b);
        let (left, right) = (panel(a, m), panel(m, b));
        // The floor stops the refinement at roundoff, where a tall narrow peak (a → a_s⁺) would outrun `tol`.
        let floor = 32.0 * f64::EPSILON * (left.abs() + right.abs());
        if depth == 0 || (left + right - whole).abs() <= tol.max(floor) {
            return left + right;
        }
        refine(panel, (a, m), left, 0.5 * tol, depth - 1)
            + refine(panel, (m, b), right, 0.5 * tol, depth - 1)
    }
    let whole = panel(lo, hi);
    refine(&panel, (lo, hi), whole, rel_tol * whole.abs(), 60)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bisect_finds_a_root_to_the_last_float() {
        let r = bisect(|x| x * x - 2.0, (0.0, 2.0)).unwrap();
        assert!((r - std::f64::consts::SQRT_2).abs() <= f64::EPSILON * 2.0);
    }

    #[test]
    fn bisect_refuses_a_bracket_without_a_sign_change() {
        assert!(matches!(
            bisect(|x| x * x + 1.0, (-1.0, 1.0)),
            Err(BracketError::NoSignChange { .. })
        ));
        // Two roots: no sign change between the ends either.
        assert!(matches!(
            bisect(|x| x * x - 0.25, (-1.0, 1.0)),
            Err(BracketError::NoSignChange { .. })
        ));
        assert!(matches!(
            bisect(|x| x, (1.0, -1.0)),
            Err(BracketError::BadBracket { .. })
        ));
        assert!(matches!(
            bisect(|x| x, (f64::NAN, 1.0)),
            Err(BracketError::BadBracket { .. })
        ));
        assert!(matches!(
            bisect(|x| if x > 0.3 { f64::NAN } else { x - 0.5 }, (0.0, 1.0)),
            Err(BracketError::NotFinite { .. })
        ));
    }

    #[test]
    fn bisect_returns_an_exact_zero() {
        assert_eq!(bisect(|x| x - 1.0, (1.0, 3.0)), Ok(1.0));
        assert_eq!(bisect(|x| x - 2.0, (1.0, 3.0)), Ok(2.0));
    }
}
