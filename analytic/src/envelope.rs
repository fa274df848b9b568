//! The operating envelope (section 4): per failure mode, the critical motion severity MMS* = a_h/a_z (Eq. 2) at
//! which the mode's ROS reaches 0 under given wind loads, its least value over the orientations θ_h, and the least
//! wind speed at which a mode fails under deck motion of a given MMS.
//!
//! Quasi-static, the paper's point-mass model: m·f at the CoG with f = (a_h·sin θ_h, a_h·cos θ_h, −a_z) (body
//! frame, [`specific_force`]), plus the aerodynamic point forces and moments the caller supplies through
//! [`WindLoads`] (this crate knows nothing of the force models).
//!
//! - Tipping (Eq. 1, 9) is linear in MMS: closed form, [`critical_mms_tip`].
//! - Sliding is not linear, but its safe set in MMS is one interval (see [`critical_mms`]): [0, MMS_unload), where
//!   MMS_unload is the least tipping limit (beyond it a wheel has unloaded and sliding is undefined), brackets the
//!   zero, refined by [`bracketed_root`]. The least over θ_h caps each orientation's search at the least so far:
//!   one evaluation at the cap says whether there is a smaller zero — a cut, not a coarsening.
//! - **Two readings of a motion severity** ([`DeckModel`]): the paper's, a deck accelerating with its normal
//!   specific force a_z held and the wind loads of a level deck; or a deck at the effective inclination atan(MMS) in
//!   the direction θ_h (|f| held, a_z = |f|·cos β) with the wind loads of a helicopter tilted with it, which is what
//!   a quasi-static tilt is and what the simulation sees. In the second the loads change with MMS, so a tipping limit
//!   is the fixed point of the closed form, and a sliding one is bracketed on the ROS as before.
//! - Nothing is assumed monotonic in the wind speed: MPOG lift relieves the weight (Eq. 14) while drag grows with
//!   U², so the wind limits are found by bracketing the least ROS over θ_h as a function of U ([`wind_limit`]).

use crate::geometry::{Geometry, TipAxis};
use crate::limits::specific_force;
use crate::loads::{LoadState, PointForce};
use crate::sliding_exact::ros_slide_exact;
use crate::sliding_pivot::ros_slide_pivot;
use crate::sliding_translation::ros_slide_translation;
use crate::tipping::ros_direct;
use nalgebra::{UnitQuaternion, Vector3};
use std::borrow::Cow;
use std::sync::atomic::{AtomicU64, Ordering};

/// The modes of the envelope.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LimitMode {
    Tip(TipAxis),
    /// The exact sliding limit analysis (least friction utilisation).
    SlideExact,
    /// The least of the paper's pivot and translation sliding modes.
    SlidePaper,
}

impl LimitMode {
    pub const ALL: [LimitMode; 5] = [
        LimitMode::Tip(TipAxis::NS),
        LimitMode::Tip(TipAxis::NP),
        LimitMode::Tip(TipAxis::PS),
        LimitMode::SlideExact,
        LimitMode::SlidePaper,
    ];

    pub fn name(self) -> &'static str {
        match self {
            LimitMode::Tip(TipAxis::NS) => "tip_NS",
            LimitMode::Tip(TipAxis::NP) => "tip_NP",
            LimitMode::Tip(TipAxis::PS) => "tip_PS",
            LimitMode::SlideExact => "slide_exact",
            LimitMode::SlidePaper => "slide_paper",
        }
    }

    pub fn index(self) -> usize {
        match self {
            LimitMode::Tip(a) => a.index(),
            LimitMode::SlideExact => 3,
            LimitMode::SlidePaper => 4,
        }
    }
}

/// External loads (body frame) other than m·f: point forces and pure moments.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ExternalLoads {
    pub forces: Vec<PointForce>,
    pub moments_body: Vec<Vector3<f64>>,
}

/// The aerodynamic loads on a helicopter at rest, for a horizontal wind of speed `speed` (m/s) from the relative
/// direction `rwd` (rad, from the nose, > 0 from starboard, in the level frame).
pub trait WindLoads: Sync {
    /// With the helicopter turned by `q_body_level` from level (the air's velocity in the body frame is
    /// `q_body_level` times the level one).
    fn loads_tilted(
        &self,
        rwd: f64,
        speed: f64,
        q_body_level: &UnitQuaternion<f64>,
    ) -> ExternalLoads;

    /// On a level deck.
    fn loads(&self, rwd: f64, speed: f64) -> ExternalLoads {
        self.loads_tilted(rwd, speed, &UnitQuaternion::identity())
    }
}

/// No wind loads at all (still air, rotors stationary).
pub struct NoLoads;

impl WindLoads for NoLoads {
    fn loads_tilted(&self, _rwd: f64, _speed: f64, _q: &UnitQuaternion<f64>) -> ExternalLoads {
        ExternalLoads::default()
    }
}

/// What a motion severity MMS in orientation θ_h means for the specific force and the wind loads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DeckModel {
    /// A deck at the effective inclination β = atan(MMS) towards θ_h: the specific force keeps its magnitude
    /// (the setting's `a_z`, g at rest) and its deck-normal part is a_z·cos β; the helicopter, tilted with the deck
    /// about the horizontal axis across θ_h, meets the horizontal wind at that attitude. A quasi-static tilt.
    #[default]
    Tilted,
    /// The paper's form (Eq. 2): the deck-normal specific force held at `a_z` whatever the MMS, and the loads of a
    /// level deck. Optimistic on a tilted deck: its weight's normal part is smaller, and the wind meets the
    /// helicopter at other angles.
    Accelerating,
}

/// The rotation from level to a helicopter on a deck whose specific force points along `f_body` (body frame): the
/// least rotation taking the level "down" onto f̂ (about the horizontal axis across the tilt's direction).
pub fn q_body_level(f_body: &Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::rotation_between(&Vector3::new(0.0, 0.0, -1.0), f_body)
        .unwrap_or_else(UnitQuaternion::identity)
}

/// The external loads of an evaluation: fixed, or the wind's at the deck attitude each (MMS, θ_h) implies.
pub enum Loads<'a> {
    Fixed(ExternalLoads),
    Wind {
        wind: &'a dyn WindLoads,
        rwd: f64,
        speed: f64,
    },
}

impl<'a> Loads<'a> {
    /// The wind's loads as `s.deck` reads them: computed once for a level deck, per evaluation on a tilted one.
    pub fn of_wind(s: &Setting, wind: &'a dyn WindLoads, rwd: f64, speed: f64) -> Self {
        match s.deck {
            DeckModel::Accelerating => Loads::Fixed(wind.loads(rwd, speed)),
            DeckModel::Tilted => Loads::Wind { wind, rwd, speed },
        }
    }

    fn is_fixed(&self) -> bool {
        matches!(self, Loads::Fixed(_))
    }

    /// The loads with the specific force `f_body`.
    fn at(&self, f_body: &Vector3<f64>) -> Cow<'_, ExternalLoads> {
        match self {
            Loads::Fixed(e) => Cow::Borrowed(e),
            Loads::Wind { wind, rwd, speed } => {
                Cow::Owned(wind.loads_tilted(*rwd, *speed, &q_body_level(f_body)))
            }
        }
    }
}

/// What every evaluation shares.
#[derive(Debug, Clone, Copy)]
pub struct Setting<'g> {
    pub geometry: &'g Geometry,
    pub mass: f64,
    /// Deck-normal specific force, m/s² (> 0): held at every MMS in the paper's [`DeckModel::Accelerating`], the
    /// magnitude of the specific force (a_z at MMS 0) on a [`DeckModel::Tilted`] deck.
    pub a_z: f64,
    pub deck: DeckModel,
    /// The ROS a limit is taken at: 0, the mode's failure, or a margin in [0, 1) as a safety factor on ROS.
    pub ros_margin: f64,
    pub mu: f64,
    /// The sliding searches end here when no wheel unloads before (MMS, –).
    pub mms_max: f64,
    /// Counts the ROS evaluations, when given.
    pub evaluations: Option<&'g AtomicU64>,
}

impl Setting<'_> {
    /// The deck-normal specific force at motion severity `mms`, m/s².
    pub fn a_z_at(&self, mms: f64) -> f64 {
        match self.deck {
            DeckModel::Accelerating => self.a_z,
            DeckModel::Tilted => self.a_z / mms.hypot(1.0),
        }
    }
}

/// The ROS of `mode` with specific force `f_specific_body` and external loads `ext` (`None`: undefined, e.g.
/// sliding once a wheel has unloaded).
pub fn mode_ros(
    s: &Setting,
    mode: LimitMode,
    ext: &ExternalLoads,
    f_specific_body: Vector3<f64>,
) -> Option<f64> {
    if let Some(n) = s.evaluations {
        n.fetch_add(1, Ordering::Relaxed);
    }
    let load = LoadState {
        mass: s.mass,
        f_specific_body,
        forces: &ext.forces,
        moments_body: &ext.moments_body,
    };
    match mode {
        LimitMode::Tip(axis) => ros_direct(s.geometry, &load, axis).ok(),
        LimitMode::SlideExact => ros_slide_exact(s.geometry, &load, s.mu).ok().map(|e| e.ros),
        LimitMode::SlidePaper => {
            let p = ros_slide_pivot(s.geometry, &load, s.mu).ok()?;
            let t = ros_slide_translation(s.geometry, &load, s.mu).ok()?;
            Some(p.min().min(t))
        }
    }
}

/// The ROS of `mode` at motion severity `mms` in orientation `theta_h` (rad) with the `loads` there.
pub fn ros_at(s: &Setting, mode: LimitMode, loads: &Loads, mms: f64, theta_h: f64) -> Option<f64> {
    let f = specific_force(mms, theta_h, s.a_z_at(mms));
    mode_ros(s, mode, &loads.at(&f), f)
}

/// The MMS at which the first wheel unloads in orientation `theta_h` (the least tipping limit), `None` if none does.
fn unload_mms(s: &Setting, loads: &Loads, theta_h: f64) -> Option<f64> {
    TipAxis::ALL
        .iter()
        .filter_map(|&a| critical_mms_tip_at(s, a, loads, theta_h, 0.0))
        .reduce(f64::min)
}

/// Eq. (9) solved for the MMS at which ROS = `margin`, with the loads and a_z of motion severity `at`.
fn tip_closed_form(
    s: &Setting,
    axis: TipAxis,
    loads: &Loads,
    theta_h: f64,
    at: f64,
    margin: f64,
) -> Option<f64> {
    if let Some(n) = s.evaluations {
        n.fetch_add(1, Ordering::Relaxed);
    }
    let a_z = s.a_z_at(at);
    let ext = loads.at(&specific_force(at, theta_h, a_z));
    crate::limits::critical_mms_tip_at_ros(
        s.geometry,
        axis,
        theta_h,
        a_z,
        s.mass,
        &ext.forces,
        &ext.moments_body,
        margin,
    )
    .ok()
    .flatten()
}

/// The MMS at which the tipping ROS about `axis` falls to `margin`. With loads and a_z fixed, Eq. (9)'s closed
/// form MMS*; on a tilted deck the fixed point m = MMS*(loads and a_z at m), found by secant steps on MMS*(m) − m
/// (the loads change slowly with the tilt, so three or four steps reach 1e-11), with the ROS's first crossing as
/// the fallback should they not converge.
fn critical_mms_tip_at(
    s: &Setting,
    axis: TipAxis,
    loads: &Loads,
    theta_h: f64,
    margin: f64,
) -> Option<f64> {
    let m0 = tip_closed_form(s, axis, loads, theta_h, 0.0, margin)?;
    if loads.is_fixed() && s.deck == DeckModel::Accelerating {
        return Some(m0);
    }
    let h = |m: f64| {
        let at = m.clamp(0.0, s.mms_max);
        Some(tip_closed_form(s, axis, loads, theta_h, at, margin)? - m)
    };
    let (mut a, mut ha) = (0.0, m0);
    let mut b = m0;
    for _ in 0..50 {
        let hb = h(b)?;
        if hb.abs() <= 1e-11 * b.max(1.0) {
            return Some((b + hb).max(0.0));
        }
        let next = if hb != ha {
            b - hb * (b - a) / (hb - ha)
        } else {
            b + hb
        };
        (a, ha, b) = (b, hb, next);
    }
    crate::limits::first_zero(
        |x| Some(ros_at(s, LimitMode::Tip(axis), loads, x, theta_h)? - margin),
        0.0,
        s.mms_max,
        256,
    )
}

/// Critical MMS of `mode` in orientation `theta_h` with the `loads` there, searched in [0, `cap`] for the
/// sliding modes (`f64::INFINITY`: no cap). `None` where motion in that orientation does not drive the mode (for
/// sliding: no zero before a wheel unloads, or below `mms_max`/`cap`); `Some(0.0)` where the loads alone have
/// already failed it. Tipping: Eq. (9) solved for MMS.
///
/// Sliding needs no scan: the loads are affine in MMS (Eq. 2 with the reactions of Eq. 16 linear in the specific
/// force), so the exact utilisation u* = max over rigid motions w of P(w)/D(w) is a maximum of linear-fractional
/// functions of MMS — quasi-convex — and each of the paper's modes is linear-fractional (pivots) or a norm over a
/// constant (translation). The safe set {ROS > 0} is therefore one interval containing 0: the ROS at the top of
/// the search says whether there is a zero below it, and [0, top] brackets it.
///
/// On a [`DeckModel::Tilted`] deck the loads move with MMS too (the attitude, a_z·cos β): the same bracketing is
/// used, the safe set taken to be one interval still (the loads change slowly with the tilt;
/// `tests/it/limits.rs` checks it against a dense scan on the S-76 at MPOG).
pub fn critical_mms(
    s: &Setting,
    mode: LimitMode,
    loads: &Loads,
    theta_h: f64,
    cap: f64,
) -> Option<f64> {
    match mode {
        LimitMode::Tip(axis) => critical_mms_tip_at(s, axis, loads, theta_h, s.ros_margin),
        LimitMode::SlideExact | LimitMode::SlidePaper => {
            let f = |m: f64| Some(ros_at(s, mode, loads, m, theta_h)? - s.ros_margin);
            // Safe at the cap, with every wheel loaded (the ROS is defined): no zero below it, and the wheels'
            // unloading need not be found.
            if cap < s.mms_max && f(cap).is_some_and(|r| r > 0.0) {
                return None;
            }
            let mut hi = s.mms_max.min(cap);
            if let Some(u) = unload_mms(s, loads, theta_h) {
                // Just short of the unloading: sliding is undefined from there on.
                hi = hi.min(u * (1.0 - 1e-12));
            }
            if !(hi > 0.0) {
                return f(0.0).filter(|&r| r <= 0.0).map(|_| 0.0);
            }
            let f_hi = f(hi);
            if f_hi.is_some_and(|r| r > 0.0) {
                return None;
            }
            let r0 = f(0.0)?;
            if r0 <= 0.0 {
                return Some(0.0);
            }
            Some(bracketed_root(f, 0.0, r0, hi, f_hi.unwrap_or(-r0)))
        }
    }
}

/// A zero of `f` in the bracket [a, b] with f(a) > 0 ≥ f(b): false position with the Illinois modification
/// (superlinear on smooth functions, never leaves the bracket). Returns a point with f ≤ 0, within 1e-12 of a
/// point with f > 0 or with f ≥ −1e-12. `None` from `f` (undefined) counts as the failed side.
pub fn bracketed_root(
    mut f: impl FnMut(f64) -> Option<f64>,
    mut a: f64,
    mut fa: f64,
    mut b: f64,
    mut fb: f64,
) -> f64 {
    let mut side = 0;
    for _ in 0..200 {
        if b - a <= 1e-12 * b.abs().max(1e-3) || fb >= -1e-13 {
            break;
        }
        let mid = 0.5 * (a + b);
        let x = a - fa * (b - a) / (fb - fa);
        let x = if x > a && x < b { x } else { mid };
        match f(x) {
            Some(fx) if fx > 0.0 => {
                a = x;
                fa = fx;
                if side == 1 {
                    fb *= 0.5;
                }
                side = 1;
            }
            Some(fx) => {
                b = x;
                fb = fx;
                if side == -1 {
                    fa *= 0.5;
                }
                side = -1;
            }
            None => {
                b = x;
                fb = -fa;
                side = 0;
            }
        }
    }
    b
}

/// A mode's least critical MMS over a set of orientations, and the orientation (rad) where it occurs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Least {
    pub mms: f64,
    pub theta_h: f64,
}

/// The least critical MMS of `mode` over `thetas` (rad). For sliding, each orientation's search is capped at
/// the least found so far (a zero above it cannot be the least).
pub fn least_critical_mms(
    s: &Setting,
    mode: LimitMode,
    loads: &Loads,
    thetas: &[f64],
) -> Option<Least> {
    let mut best: Option<Least> = None;
    for &th in thetas {
        let cap = best.map_or(f64::INFINITY, |b| b.mms);
        if let Some(m) = critical_mms(s, mode, loads, th, cap) {
            if best.is_none_or(|b| m < b.mms) {
                best = Some(Least {
                    mms: m,
                    theta_h: th,
                });
            }
        }
    }
    best
}

/// The least ROS of `mode` over `thetas` at motion severity `mms` (`None` if undefined in every orientation).
pub fn least_ros(
    s: &Setting,
    mode: LimitMode,
    loads: &Loads,
    mms: f64,
    thetas: &[f64],
) -> Option<f64> {
    thetas
        .iter()
        .filter_map(|&th| ros_at(s, mode, loads, mms, th))
        .reduce(f64::min)
}

/// The least wind speed in [speeds[0], speeds.last()] at which `mode` fails (least ROS over `thetas` ≤ 0) under
/// deck motion of severity `mms` from relative direction `rwd` (rad), `None` if the mode holds up to the top speed.
/// No monotonicity in the wind speed is assumed: the first grid speed at which the mode fails brackets the root
/// with the speed before it, and [`bracketed_root`] refines it on the least ROS. `least` (optional) is the mode's
/// least critical MMS over `thetas` at each grid speed (the envelope): the mode fails at a grid speed iff that is
/// ≤ `mms` (the safe set in MMS is one interval, see [`critical_mms`]), which saves evaluating the grid; the
/// bracket is still checked on the ROS, and scanned when the check fails.
#[allow(clippy::too_many_arguments)] // the mode, the wind, the motion and the two grids
pub fn wind_limit(
    s: &Setting,
    mode: LimitMode,
    wind: &dyn WindLoads,
    rwd: f64,
    mms: f64,
    thetas: &[f64],
    speeds: &[f64],
    least: Option<&[Option<f64>]>,
) -> Option<f64> {
    let g = |u: f64| least_ros(s, mode, &Loads::of_wind(s, wind, rwd, u), mms, thetas);
    if let Some(least) = least.filter(|l| l.len() == speeds.len()) {
        let fails = |k: usize| least[k].is_some_and(|c| c <= mms);
        match (0..speeds.len()).find(|&k| fails(k)) {
            None => return None,
            Some(0) => return Some(speeds[0]),
            Some(k) => {
                let (a, b) = (speeds[k - 1], speeds[k]);
                if let (Some(ga), Some(gb)) = (g(a), g(b)) {
                    if ga > 0.0 && gb <= 0.0 {
                        return Some(bracketed_root(g, a, ga, b, gb));
                    }
                }
            }
        }
    }
    let (&first, rest) = speeds.split_first()?;
    let mut u0 = first;
    let mut g0 = g(first)?;
    if g0 <= 0.0 {
        return Some(first);
    }
    for &u1 in rest {
        let g1 = g(u1)?;
        if g1 <= 0.0 {
            return Some(bracketed_root(g, u0, g0, u1, g1));
        }
        u0 = u1;
        g0 = g1;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Geometry;

    const G: f64 = 9.80665;

    fn reference() -> Geometry {
        Geometry::tricycle(5.0, 1.22, 4.0, 0.0, 1.6).unwrap()
    }

    fn setting(g: &Geometry, mu: f64) -> Setting<'_> {
        Setting {
            geometry: g,
            mass: 5000.0,
            a_z: G,
            deck: DeckModel::Accelerating,
            ros_margin: 0.0,
            mu,
            mms_max: 5.0,
            evaluations: None,
        }
    }

    /// Still-air tipping about N–S at θ_h = 0 (straight to starboard): MMS* = (LY·CGX − FR·CGY)/(FR·CGZ)
    /// = 4.88/8 = 0.61 on the reference type; its least over θ_h is d_G/CGZ, reached perpendicular to the axis.
    #[test]
    fn still_air_tipping_about_ns_has_its_closed_forms() {
        let g = reference();
        let s = setting(&g, 0.65);
        let ext = Loads::Fixed(ExternalLoads::default());
        let m0 = critical_mms(&s, LimitMode::Tip(TipAxis::NS), &ext, 0.0, f64::INFINITY).unwrap();
        let (fr, ly, cgx, cgy, cgz) = (5.0, 1.22, 4.0, 0.0, 1.6);
        assert!(
            (m0 - (ly * cgx - fr * cgy) / (fr * cgz)).abs() < 1e-12,
            "{m0}"
        );
        assert!((m0 - 0.61).abs() < 1e-12);
        // d_G: the CoG's distance from the line N–S (through (0,0) and (FR, LY)).
        let d_g = (ly * cgx - fr * cgy).abs() / fr.hypot(ly);
        let thetas: Vec<f64> = (0..3600).map(|k| (k as f64 * 0.1).to_radians()).collect();
        let least = least_critical_mms(&s, LimitMode::Tip(TipAxis::NS), &ext, &thetas).unwrap();
        assert!((least.mms - d_g / cgz).abs() < 1e-5, "{least:?}");
        // Perpendicular to N–S, towards the lifting wheel's far side: â_h = −n, n = (−LY, FR)/L (pointing at P):
        // θ_h with (sin θ, cos θ) = (LY, −FR)/L … i.e. the direction away from P, to starboard and aft.
        let dir = Vector3::new(least.theta_h.sin(), least.theta_h.cos(), 0.0);
        let axis = Vector3::new(fr, ly, 0.0).normalize();
        assert!(
            dir.dot(&axis).abs() < 2e-3,
            "θ_h = {} not perpendicular",
            least.theta_h
        );
        // At the critical MMS the ROS is 0, just below it positive.
        let r = ros_at(&s, LimitMode::Tip(TipAxis::NS), &ext, m0, 0.0).unwrap();
        assert!(r.abs() < 1e-12, "{r}");
        assert!(
            ros_at(
                &s,
                LimitMode::Tip(TipAxis::NS),
                &ext,
                m0 * (1.0 - 1e-6),
                0.0
            )
            .unwrap()
                > 0.0
        );
    }

    /// With a very low CoG (no tipping first) and deck motion alone, every wheel carries μ·F_R and translation
    /// governs: MMS* = μ, for both sliding modes, in every orientation.
    #[test]
    fn translation_sliding_under_motion_alone_is_mu() {
        let g = Geometry::tricycle(5.0, 1.22, 4.0, 0.0, 0.2).unwrap();
        let mu = 0.3;
        let s = setting(&g, mu);
        let ext = Loads::Fixed(ExternalLoads::default());
        for k in 0..12 {
            let th = (k as f64 * 30.0).to_radians();
            for mode in [LimitMode::SlideExact, LimitMode::SlidePaper] {
                let m = critical_mms(&s, mode, &ext, th, f64::INFINITY).unwrap();
                assert!((m - mu).abs() < 1e-9, "{} θ {k}: {m}", mode.name());
                let r = ros_at(&s, mode, &ext, m, th).unwrap();
                assert!(r.abs() < 1e-9 && r <= 0.0, "{r}");
                assert!(ros_at(&s, mode, &ext, m - 1e-6, th).unwrap() > 0.0);
            }
        }
    }

    /// A drag-like side force at CoG height; the wind limit at MMS = 0 is where the tipping ROS reaches 0, and the
    /// reported speed is a root: ROS ≈ 0 there and positive just below.
    struct SideWind;
    impl WindLoads for SideWind {
        fn loads_tilted(&self, rwd: f64, u: f64, _q: &UnitQuaternion<f64>) -> ExternalLoads {
            let q = 0.5 * 1.225 * u * u * 30.0;
            ExternalLoads {
                forces: vec![PointForce {
                    force_body: Vector3::new(q * rwd.cos(), -q * rwd.sin(), 0.0),
                    p_body: Vector3::new(4.0, 0.0, 1.8),
                }],
                moments_body: vec![],
            }
        }
    }

    #[test]
    fn wind_limits_are_roots_and_mirror_symmetric() {
        let g = reference();
        let s = setting(&g, 0.65);
        let thetas: Vec<f64> = (0..72).map(|k| (k as f64 * 5.0).to_radians()).collect();
        let speeds: Vec<f64> = (0..=60).map(|k| k as f64).collect();
        for mode in LimitMode::ALL {
            for (rwd_deg, mms) in [(90.0_f64, 0.0), (60.0, 0.1), (120.0, 0.05)] {
                let rwd = rwd_deg.to_radians();
                let u = wind_limit(&s, mode, &SideWind, rwd, mms, &thetas, &speeds, None);
                // The envelope's bracket gives the same root.
                let least: Vec<Option<f64>> = speeds
                    .iter()
                    .map(|&v| {
                        least_critical_mms(&s, mode, &Loads::Fixed(SideWind.loads(rwd, v)), &thetas)
                            .map(|l| l.mms)
                    })
                    .collect();
                let ue = wind_limit(
                    &s,
                    mode,
                    &SideWind,
                    rwd,
                    mms,
                    &thetas,
                    &speeds,
                    Some(&least),
                );
                match (u, ue) {
                    (Some(a), Some(b)) => assert!((a - b).abs() < 1e-6, "{}: {a} {b}", mode.name()),
                    (None, None) => {}
                    other => panic!("{} at {rwd_deg}: {other:?}", mode.name()),
                }
                // Mirror: the wind from port on the mirrored mode gives the same speed.
                let mirror = match mode {
                    LimitMode::Tip(TipAxis::NS) => LimitMode::Tip(TipAxis::NP),
                    LimitMode::Tip(TipAxis::NP) => LimitMode::Tip(TipAxis::NS),
                    m => m,
                };
                let um = wind_limit(&s, mirror, &SideWind, -rwd, mms, &thetas, &speeds, None);
                match (u, um) {
                    (Some(a), Some(b)) => assert!((a - b).abs() < 1e-6, "{}: {a} {b}", mode.name()),
                    (None, None) => {}
                    other => panic!("{} at {rwd_deg}: {other:?}", mode.name()),
                }
                if let Some(u) = u.filter(|&u| u > 0.0) {
                    let r = least_ros(
                        &s,
                        mode,
                        &Loads::Fixed(SideWind.loads(rwd, u)),
                        mms,
                        &thetas,
                    )
                    .unwrap();
                    assert!(r <= 0.0 && r > -1e-9, "{}: {r}", mode.name());
                    let below = least_ros(
                        &s,
                        mode,
                        &Loads::Fixed(SideWind.loads(rwd, u - 1e-6)),
                        mms,
                        &thetas,
                    );
                    assert!(below.unwrap() > 0.0);
                }
            }
        }
        // A beam wind from starboard pushes to port: the helicopter tips about N–P (S lifts).
        let u = wind_limit(
            &s,
            LimitMode::Tip(TipAxis::NP),
            &SideWind,
            90f64.to_radians(),
            0.0,
            &thetas,
            &speeds,
            None,
        );
        assert!(u.is_some());
    }

    /// A lift fixed to the body along its z through the CoG, 0.3·m·g. Tipping about N–S at θ_h = 0, worked by hand:
    /// the lift takes L off the weight's normal part, so MMS·a_z·m·CGZ = (m·a_z − L)·(LY·CGX − FR·CGY)/FR, i.e.
    /// MMS* = (1 − L/(m·a_z))·0.61. The paper's deck holds a_z = g: MMS* = 0.7 × 0.61. On a deck tilted β,
    /// a_z = g·cos β, so tan β = (1 − 0.3/cos β)·0.61, solved here by bisection on that equation.
    struct BodyLift;
    impl WindLoads for BodyLift {
        fn loads_tilted(&self, _rwd: f64, _u: f64, _q: &UnitQuaternion<f64>) -> ExternalLoads {
            ExternalLoads {
                forces: vec![PointForce {
                    force_body: Vector3::new(0.0, 0.0, 0.3 * 5000.0 * G),
                    p_body: Vector3::new(4.0, 0.0, 2.6),
                }],
                moments_body: vec![],
            }
        }
    }

    #[test]
    fn a_tilted_deck_carries_the_lift_against_g_cos_beta() {
        let g = reference();
        let paper = setting(&g, 0.65);
        let tilted = Setting {
            deck: DeckModel::Tilted,
            ..paper
        };
        let axis = LimitMode::Tip(TipAxis::NS);
        let m_paper = critical_mms(
            &paper,
            axis,
            &Loads::of_wind(&paper, &BodyLift, 0.0, 0.0),
            0.0,
            f64::INFINITY,
        )
        .unwrap();
        assert!((m_paper - 0.7 * 0.61).abs() < 1e-12, "{m_paper}");
        let m_tilted = critical_mms(
            &tilted,
            axis,
            &Loads::of_wind(&tilted, &BodyLift, 0.0, 0.0),
            0.0,
            f64::INFINITY,
        )
        .unwrap();
        let (mut lo, mut hi) = (0.0f64, 0.61f64.atan());
        for _ in 0..200 {
            let b = 0.5 * (lo + hi);
            if b.tan() < (1.0 - 0.3 / b.cos()) * 0.61 {
                lo = b;
            } else {
                hi = b;
            }
        }
        assert!(
            (m_tilted - lo.tan()).abs() < 1e-10,
            "{m_tilted} against {}",
            lo.tan()
        );
        assert!(m_tilted < m_paper);
        // With no loads but the weight the two decks agree: the tipping limit is a ratio, whatever a_z.
        let none = Loads::Fixed(ExternalLoads::default());
        let a = critical_mms(&paper, axis, &none, 0.7, f64::INFINITY).unwrap();
        let b = critical_mms(&tilted, axis, &none, 0.7, f64::INFINITY).unwrap();
        assert!((a - b).abs() < 1e-12, "{a} {b}");
    }

    /// The tilt's rotation takes the level "down" onto the specific force and leaves the horizontal axis across the
    /// tilt's direction where it is.
    #[test]
    fn the_tilt_turns_about_the_horizontal_axis_across_its_direction() {
        for (beta_deg, th_deg) in [(10.0f64, 0.0f64), (25.0, 90.0), (5.0, 233.0)] {
            let (b, th) = (beta_deg.to_radians(), th_deg.to_radians());
            let f = specific_force(b.tan(), th, G * b.cos());
            let q = q_body_level(&f);
            assert!((q * Vector3::new(0.0, 0.0, -1.0) - f.normalize()).norm() < 1e-12);
            let across = Vector3::new(th.cos(), -th.sin(), 0.0);
            assert!((q * across - across).norm() < 1e-12, "{beta_deg} {th_deg}");
            assert!((f.norm() - G).abs() < 1e-12);
        }
    }
}
