//! Main-rotor lift at minimum pitch on ground (MPOG), Eq. (14)–(15):
//!
//!   R(U, α_s) = (L_U + L_α·α_s)·U + R_0   for 0 ≤ U ≤ U_L,
//!   R(U, α_s) = L_α·α_s·U + R_1           for U > U_L,      U_L = (R_1 − R_0)/L_U,
//!
//! continuous at U_L for every α_s. U is the wind speed in the deck plane; the lift acts at the hub along the mast.

/// Lift constants of a type (SI: α_s in rad).
///
/// | field | meaning | unit |
/// |---|---|---|
/// | `l_u` | L_U | N/(m/s) |
/// | `l_alpha` | L_α | N/(m/s·rad) |
/// | `r_0` | R_0, lift in still air | N |
/// | `r_1` | R_1 | N |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LiftMpog {
    pub l_u: f64,
    pub l_alpha: f64,
    pub r_0: f64,
    pub r_1: f64,
}

impl LiftMpog {
    /// Checks U_L > 0 (Eq. 15), the condition for the piecewise law to make sense.
    pub fn new(l_u: f64, l_alpha: f64, r_0: f64, r_1: f64) -> Result<Self, String> {
        let m = LiftMpog {
            l_u,
            l_alpha,
            r_0,
            r_1,
        };
        let u_l = m.u_l();
        if !(u_l.is_finite() && u_l > 0.0) {
            return Err(format!(
                "U_L = (R_1 − R_0)/L_U = ({r_1} − {r_0})/{l_u} = {u_l} m/s must be > 0 (Eq. 15)"
            ));
        }
        Ok(m)
    }

    /// U_L, Eq. (15), m/s.
    pub fn u_l(&self) -> f64 {
        (self.r_1 - self.r_0) / self.l_u
    }

    /// R(U, α_s), Eq. (14), N.
    pub fn lift(&self, u: f64, alpha_s: f64) -> f64 {
        if u <= self.u_l() {
            (self.l_u + self.l_alpha * alpha_s) * u + self.r_0
        } else {
            self.l_alpha * alpha_s * u + self.r_1
        }
    }
}
