//! A rigid body on three tyres: the tyre law's parameters and the small-oscillation modes of the helicopter
//! standing on them (the closed form the simulated rocking is checked against).
//!
//! Each tyre is a spring–damper normal to the deck and an isotropic one in the deck plane, acting at the wheel's
//! contact point. Its deflection is that of the wheel centre relative to the tyre's footprint (a braked tyre
//! does not roll: its hub moves, its footprint does not). Linearised about the helicopter standing still on a
//! level deck with the static wheel loads F_i (the preloads), with q = (u, θ) the CoG's displacement and the
//! body's small rotation, body frame:
//!
//! - the centre of wheel i moves by d_i = u + θ × c_i = B(c_i)·q, c_i the centre relative to the CoG,
//!   B(r) = [I, −[r]×];
//! - its tyre pushes with −K_i·d_i − C_i·ḋ_i (K_i = diag(k_lat, k_lat, k_v)) at the contact point p_i, whose
//!   generalised force is B(p_i)ᵀ·f;
//! - the preload F_i·z turns with the body about the CoG: its moment changes by (θ × p_i) × F_i·z, the
//!   inverted pendulum's negative stiffness (−m·g·h in roll and pitch for a CoG h above the deck).
//!
//! So M·q̈ + C·q̇ + K·q = 0 with K = Σ B(p_i)ᵀK_iB(c_i) − Σ [F_i z]×[p_i]× in the rotation block; its
//! eigenvalues λ = −ζω ± iω√(1 − ζ²) give each mode's frequency and damping ratio.
//!
//! **Oleo struts.** A wheel on a strut is a mass m_w that slides along the body's z axis by s_i, against the
//! strut's spring–damper (k_o, c_o), and the tyre is under it: the wheel centre and the contact point move by
//! B(·)·q + z·s_i, so each strut adds a coordinate and the tyre's terms take J = [B(·), z·e_iᵀ] for B. The
//! kinetic energy of the whole is that of the rigid type (mass m, inertia I about the CoG: the wheels included)
//! plus, for each wheel, m_w·(B(c_i)q̇)·z·ṡ_i + ½·m_w·ṡ_i², since its velocity is B(c_i)q̇ + z·ṡ_i. Gravity and
//! the strut's static force add nothing at first order (the whole CoG stays the reference point; the preloads are
//! along z).

use nalgebra::{DMatrix, Matrix3, SMatrix, Vector3};

/// One tyre: stiffness and damping normal to the deck and in its plane.
///
/// | field | unit |
/// |---|---|
/// | `vertical_stiffness`, `lateral_stiffness` | N/m (> 0) |
/// | `vertical_damping`, `lateral_damping` | N·s/m (≥ 0) |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tyre {
    pub vertical_stiffness: f64,
    pub vertical_damping: f64,
    pub lateral_stiffness: f64,
    pub lateral_damping: f64,
}

impl Tyre {
    fn stiffness(&self) -> Matrix3<f64> {
        Matrix3::from_diagonal(&Vector3::new(
            self.lateral_stiffness,
            self.lateral_stiffness,
            self.vertical_stiffness,
        ))
    }
    fn damping(&self) -> Matrix3<f64> {
        Matrix3::from_diagonal(&Vector3::new(
            self.lateral_damping,
            self.lateral_damping,
            self.vertical_damping,
        ))
    }
}

/// One wheel as the modal model sees it, body frame, relative to the CoG.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TyreMount {
    pub tyre: Tyre,
    /// Wheel centre − CoG, m.
    pub r_centre: Vector3<f64>,
    /// Contact point − CoG, m.
    pub r_contact: Vector3<f64>,
    /// Static normal load, N.
    pub preload_n: f64,
    /// The oleo strut the wheel slides on, along the body's z axis; `None`: the wheel is fixed to the body.
    pub strut: Option<Strut>,
}

/// An oleo strut: a linear spring–damper along the body's z axis between the body and its wheel.
///
/// | field | unit |
/// |---|---|
/// | `stiffness` | N/m (> 0) |
/// | `damping` | N·s/m (≥ 0) |
/// | `wheel_mass` | kg (> 0): what slides on it (wheel, tyre, lower strut) |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Strut {
    pub stiffness: f64,
    pub damping: f64,
    pub wheel_mass: f64,
}

/// One mode of the helicopter on its tyres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RockingMode {
    /// Damped frequency, Hz.
    pub frequency_hz: f64,
    /// Fraction of critical damping.
    pub damping_ratio: f64,
    /// Undamped natural frequency |λ|, rad/s.
    pub omega_n: f64,
}

fn b(r: &Vector3<f64>) -> SMatrix<f64, 3, 6> {
    let mut m = SMatrix::<f64, 3, 6>::zeros();
    m.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&Matrix3::identity());
    m.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(-r.cross_matrix()));
    m
}

/// Mass, damping and stiffness matrices of the linearised helicopter on its tyres, q = (u, θ, s…): the body's six
/// coordinates, then one per strut, in the order of `mounts`.
pub fn matrices(
    mass: f64,
    inertia_cog_body: &Matrix3<f64>,
    mounts: &[TyreMount],
) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let struts: Vec<usize> = (0..mounts.len())
        .filter(|&i| mounts[i].strut.is_some())
        .collect();
    let n = 6 + struts.len();
    let mut m = DMatrix::zeros(n, n);
    m.view_mut((0, 0), (3, 3))
        .copy_from(&(Matrix3::identity() * mass));
    m.view_mut((3, 3), (3, 3)).copy_from(inertia_cog_body);
    let (mut c, mut k) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
    let z = Vector3::z();
    for (i, w) in mounts.iter().enumerate() {
        // J(r): how a point of the wheel at r (from the CoG) moves with q.
        let slot = struts.iter().position(|&j| j == i).map(|j| 6 + j);
        let jac = |r: &Vector3<f64>| {
            let mut jm = DMatrix::zeros(3, n);
            jm.view_mut((0, 0), (3, 6)).copy_from(&b(r));
            if let Some(col) = slot {
                jm.view_mut((0, col), (3, 1)).copy_from(&z);
            }
            jm
        };
        let (jp, jc) = (jac(&w.r_contact), jac(&w.r_centre));
        k += jp.transpose() * w.tyre.stiffness() * &jc;
        c += jp.transpose() * w.tyre.damping() * &jc;
        let f0 = Vector3::new(0.0, 0.0, w.preload_n);
        let mut rotation = k.view_mut((3, 3), (3, 3));
        rotation -= f0.cross_matrix() * w.r_contact.cross_matrix();
        if let (Some(col), Some(strut)) = (slot, w.strut) {
            k[(col, col)] += strut.stiffness;
            c[(col, col)] += strut.damping;
            // The wheel's own motion along the strut: m_w·ṡ² and its coupling with the body's at its centre.
            let coupling = b(&w.r_centre).transpose() * z * strut.wheel_mass;
            for r in 0..6 {
                m[(r, col)] += coupling[r];
                m[(col, r)] += coupling[r];
            }
            m[(col, col)] += strut.wheel_mass;
        }
    }
    (m, c, k)
}

/// The modes, lowest frequency first (six for the body, one more per strut). Modes that are not oscillatory
/// (overdamped, or unstable: a CoG too high for the tyres) are left out.
pub fn rocking_modes(
    mass: f64,
    inertia_cog_body: &Matrix3<f64>,
    mounts: &[TyreMount],
) -> Vec<RockingMode> {
    let (m, c, k) = matrices(mass, inertia_cog_body, mounts);
    let n = m.nrows();
    let Some(m_inv) = m.try_inverse() else {
        return Vec::new();
    };
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n))
        .copy_from(&DMatrix::identity(n, n));
    a.view_mut((n, 0), (n, n)).copy_from(&(-&m_inv * k));
    a.view_mut((n, n), (n, n)).copy_from(&(-m_inv * c));
    let mut modes: Vec<RockingMode> = a
        .complex_eigenvalues()
        .iter()
        // One of each conjugate pair; a growing mode (re > 0 beyond rounding) is not a rocking mode.
        .filter(|l| l.im > 1e-9 * l.norm() && l.re < 1e-9 * l.norm())
        .map(|l| {
            let omega_n = l.norm();
            RockingMode {
                frequency_hz: l.im / std::f64::consts::TAU,
                damping_ratio: (-l.re / omega_n).max(0.0),
                omega_n,
            }
        })
        .collect();
    modes.sort_by(|x, y| x.frequency_hz.total_cmp(&y.frequency_hz));
    modes
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn tyre(kv: f64, kl: f64) -> Tyre {
        Tyre {
            vertical_stiffness: kv,
            vertical_damping: 0.0,
            lateral_stiffness: kl,
            lateral_damping: 0.0,
        }
    }

    /// A wheel of radius 0 at (x, y) in the CoG's plane, unloaded.
    fn flat(tyre: Tyre, x: f64, y: f64, strut: Option<Strut>) -> TyreMount {
        TyreMount {
            tyre,
            r_centre: Vector3::new(x, y, 0.0),
            r_contact: Vector3::new(x, y, 0.0),
            preload_n: 0.0,
            strut,
        }
    }

    /// Four-tyre-like symmetric body with its CoG in the contact plane: heave √(Σk_v/m), sway √(Σk_l/m), roll
    /// √(k_v·Σy²/I_xx), by hand.
    #[test]
    fn uncoupled_modes_match_the_hand_formulas() {
        let (m, kv, kl) = (1000.0, 1.0e5, 4.0e4);
        let inertia = Matrix3::from_diagonal(&Vector3::new(800.0, 1500.0, 2000.0));
        // Contact plane through the CoG (wheel radius 0): no roll–sway coupling, no pendulum term.
        let at = |x: f64, y: f64| flat(tyre(kv, kl), x, y, None);
        let mounts = [at(1.0, 1.0), at(1.0, -1.0), at(-1.0, 1.0), at(-1.0, -1.0)];
        let f: Vec<f64> = rocking_modes(m, &inertia, &mounts)
            .iter()
            .map(|x| x.omega_n)
            .collect();
        let heave = (4.0 * kv / m).sqrt();
        let sway = (4.0 * kl / m).sqrt();
        let roll = (kv * 4.0 / 800.0).sqrt();
        let pitch = (kv * 4.0 / 1500.0).sqrt();
        let yaw = (kl * 4.0 * 2.0 / 2000.0).sqrt();
        let mut want = vec![heave, sway, sway, roll, pitch, yaw];
        want.sort_by(f64::total_cmp);
        for (got, w) in f.iter().zip(&want) {
            assert_relative_eq!(*got, *w, max_relative = 1e-9);
        }
        assert_eq!(f.len(), 6);
    }

    /// One wheel under the CoG at depth h, no lateral spring: the rocking stiffness is −m·g·h, so a body whose
    /// only restoring moment is that of two vertical tyres ±y rocks at √((k_v·2y² − m·g·h)/I).
    #[test]
    fn the_pendulum_term_softens_roll() {
        let (m, kv, g, h, y, ixx) = (1000.0, 1.0e5, 9.81, 0.5, 1.0, 800.0);
        let at = |y: f64| TyreMount {
            tyre: tyre(kv, 0.0),
            r_centre: Vector3::new(0.0, y, -h),
            r_contact: Vector3::new(0.0, y, -h),
            preload_n: 0.5 * m * g,
            strut: None,
        };
        let (_, _, k) = matrices(
            m,
            &Matrix3::from_diagonal(&Vector3::new(ixx, 1.0, 1.0)),
            &[at(y), at(-y)],
        );
        assert_relative_eq!(
            k[(3, 3)],
            kv * 2.0 * y * y - m * g * h,
            max_relative = 1e-12
        );
    }

    /// Four wheels on struts, symmetric about a CoG in the contact plane: the heave is the two-mass chain of the
    /// sprung body M − 4·m_w on 4·k_o over the wheels 4·m_w on 4·k_v, whose two frequencies solve, by hand,
    /// (4k_o − M_b·ω²)(4k_o + 4k_v − M_w·ω²) = (4k_o)².
    #[test]
    fn struts_give_the_two_mass_heave() {
        let (m, kv, kl, ko, mw) = (1000.0, 4.0e5, 1.0e5, 1.0e5, 10.0);
        let inertia = Matrix3::from_diagonal(&Vector3::new(800.0, 1500.0, 2000.0));
        let strut = Strut {
            stiffness: ko,
            damping: 0.0,
            wheel_mass: mw,
        };
        let at = |x: f64, y: f64| flat(tyre(kv, kl), x, y, Some(strut));
        let mounts = [at(1.0, 1.0), at(1.0, -1.0), at(-1.0, 1.0), at(-1.0, -1.0)];
        let modes = rocking_modes(m, &inertia, &mounts);
        assert_eq!(modes.len(), 10, "six of the body, one per strut: {modes:?}");
        let (mb, mw4, k1, k2) = (m - 4.0 * mw, 4.0 * mw, 4.0 * ko, 4.0 * kv);
        // mb·mw4·ω⁴ − (k1·mw4 + (k1 + k2)·mb)·ω² + k1·k2 = 0.
        let (a, bq, cq) = (mb * mw4, -(k1 * mw4 + (k1 + k2) * mb), k1 * k2);
        let disc = (bq * bq - 4.0 * a * cq).sqrt();
        for w2 in [(-bq - disc) / (2.0 * a), (-bq + disc) / (2.0 * a)] {
            let w = w2.sqrt();
            assert!(
                modes.iter().any(|x| (x.omega_n - w).abs() < 1e-9 * w),
                "no mode at {w} rad/s: {modes:?}"
            );
        }
    }

    /// A single-degree-of-freedom heave with damping: ζ = c / (2√(k·m)).
    #[test]
    fn damping_ratio_of_heave() {
        let (m, kv, cv) = (1000.0, 1.0e5, 2000.0);
        let t = Tyre {
            vertical_stiffness: kv,
            vertical_damping: cv,
            lateral_stiffness: 1e9,
            lateral_damping: 0.0,
        };
        let mounts = [(1.0, 1.0), (1.0, -1.0), (-2.0, 0.0)].map(|(x, y)| flat(t, x, y, None));
        let inertia = Matrix3::from_diagonal(&Vector3::new(5000.0, 5000.0, 5000.0));
        let heave = rocking_modes(m, &inertia, &mounts)
            .into_iter()
            .find(|x| (x.omega_n - (3.0 * kv / m).sqrt()).abs() < 1e-6)
            .expect("a heave mode");
        assert_relative_eq!(
            heave.damping_ratio,
            3.0 * cv / (2.0 * (3.0 * kv * m).sqrt()),
            max_relative = 1e-9
        );
    }
}
