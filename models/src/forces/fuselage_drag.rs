//! Fuselage wind drag, Eq. (10)–(13).
//!
//! F_w(U, β) = k_w(β)·U² (Eq. 10), k_w = ½·ρ·A(β)·C_d(β) (Eq. 11), written through the drag ratio
//! R_w(β) = A(β)·C_d(β)/A_side (Eq. 12) and its fit R_w(β) = (max+min)/2 − (max−min)/2·cos 2β (Eq. 13), with
//! max = R_w(90°) (beam, ≈ C_d ≈ 1) and min = R_w(0°) (head-on, ≈ 0.2·0.2).
//!
//! Section 5.1 notes that the total aerodynamic force is not aligned with the wind and calls for separate
//! longitudinal and lateral fits, whose form it does not print. **Assumption (documented):** each component is the
//! first harmonic that is exact head-on and abeam,
//!   F_x = ½ρ·A_side·U²·R_x·cos β,   F_y = −½ρ·A_side·U²·R_y·sin β,
//! with R_x = R_w(0°) and R_y = R_w(90°) unless a type gives its own. At 0° and 90° it equals Eq. (10)–(13); in
//! between the force leans towards the beam, not along the wind. Both forms act at the centre of pressure.

use super::relative_wind::RelativeWind;
use nalgebra::Vector3;

/// Drag parameters of a type.
///
/// | field | meaning | unit |
/// |---|---|---|
/// | `a_side` | fuselage side area A_side | m² |
/// | `rw_90` | R_w(90°), beam | – |
/// | `rw_0` | R_w(0°), head-on | – |
/// | `r_x`, `r_y` | longitudinal and lateral component coefficients | – |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FuselageDrag {
    pub a_side: f64,
    pub rw_90: f64,
    pub rw_0: f64,
    pub r_x: f64,
    pub r_y: f64,
}

impl FuselageDrag {
    /// Component coefficients defaulting to the R_w fit's ends.
    pub fn new(a_side: f64, rw_0: f64, rw_90: f64) -> Self {
        FuselageDrag {
            a_side,
            rw_90,
            rw_0,
            r_x: rw_0,
            r_y: rw_90,
        }
    }

    /// R_w(β), Eq. (13).
    pub fn r_w(&self, beta: f64) -> f64 {
        0.5 * (self.rw_90 + self.rw_0) - 0.5 * (self.rw_90 - self.rw_0) * (2.0 * beta).cos()
    }

    /// k_w(β) = ½·ρ·A_side·R_w(β), Eq. (11)–(12), N·s²/m².
    pub fn k_w(&self, beta: f64, rho: f64) -> f64 {
        0.5 * rho * self.a_side * self.r_w(beta)
    }

    /// Eq. (10): magnitude k_w·U² along the air's horizontal motion, body frame, N.
    pub fn along_wind_body(&self, wind: &RelativeWind, rho: f64) -> Vector3<f64> {
        if wind.speed == 0.0 {
            return Vector3::zeros();
        }
        let dir = Vector3::new(wind.v_air_body.x, wind.v_air_body.y, 0.0) / wind.speed;
        dir * self.k_w(wind.beta, rho) * wind.speed * wind.speed
    }

    /// The component fits: (F_x, F_y, 0), body frame, N.
    pub fn components_body(&self, wind: &RelativeWind, rho: f64) -> Vector3<f64> {
        let q = 0.5 * rho * self.a_side * wind.speed * wind.speed;
        Vector3::new(
            q * self.r_x * wind.beta.cos(),
            -q * self.r_y * wind.beta.sin(),
            0.0,
        )
    }
}
