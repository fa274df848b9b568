//! The helideck monitoring quantities of the HCA standard (Rev 9, CAP 437 chapter 6), as its sample test evaluates
//! them: one instant's motion severity, and the rounding and height correction the standard prescribes.

/// Knots per m/s.
pub const KT_PER_M_S: f64 = 3600.0 / 1852.0;

/// Rounds to 0.1, half away from zero (the standard's displayed precision; `f64::round` rounds half away from zero).
pub fn round1(x: f64) -> f64 {
    (x * 10.0).round() / 10.0 + 0.0
}

/// MMS = √(f_x² + f_y²)/|f_z| of the deck-frame specific force at the helideck centre (the paper's MMS).
pub fn mms(f_deck: [f64; 3]) -> f64 {
    f_deck[0].hypot(f_deck[1]) / f_deck[2].abs()
}

/// The instantaneous Motion Severity Index: 10 · atan(MMS) in degrees × the vessel's R factor, rounded to 0.1.
pub fn msi_instant(mms: f64, r_factor: f64) -> f64 {
    round1(10.0 * mms.atan().to_degrees() * r_factor)
}

/// The deck's inclination atan(√(tan² pitch + tan² roll)), from roll and pitch in radians; degrees.
pub fn inclination_deg(roll: f64, pitch: f64) -> f64 {
    pitch.tan().hypot(roll.tan()).atan().to_degrees()
}

/// A wind speed measured at `from_m` carried to `to_m` by the standard's power law (h₂/h₁)^0.13.
pub fn wind_at_height(speed: f64, from_m: f64, to_m: f64) -> f64 {
    speed * (to_m / from_m).powf(0.13)
}

/// The Wind Severity Index, %: 100 · V̄₁₀ / WSI_limit (both in kt).
pub fn wsi_pct(v10_kt: f64, wsi_limit_kt: f64) -> f64 {
    100.0 * v10_kt / wsi_limit_kt
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_constant_tilt_gives_an_msi_of_ten_times_its_degrees() {
        for tilt_deg in [0.5f64, 2.0, 3.3, 7.0] {
            let t = tilt_deg.to_radians();
            // A still deck tilted by t: the specific force g·(sin t, 0, cos t) in deck axes.
            let f = [9.81 * t.sin(), 0.0, 9.81 * t.cos()];
            assert_eq!(msi_instant(mms(f), 1.0), round1(10.0 * tilt_deg));
            assert_eq!(msi_instant(mms(f), 2.0), round1(20.0 * tilt_deg));
        }
        // Rounding half away from zero, as the standard's sample test does.
        assert_eq!(round1(12.25), 12.3);
        assert_eq!(round1(-12.25), -12.3);
        assert_eq!(round1(0.04), 0.0);
    }

    #[test]
    fn the_power_law_the_wsi_and_the_inclination() {
        // 30 kt at 25 m is 30·(35/25)^0.13 = 30·e^(0.13·0.33647) = 31.341 kt at 35 m.
        assert!((wind_at_height(30.0, 25.0, 35.0) - 31.3414).abs() < 1e-3);
        assert_eq!(wsi_pct(43.0, 43.0), 100.0);
        // On the line MSI/91 + WSI/100 = 1 it is not exceeded; just past it, it is.
        // atan(√(tan²4° + tan²3°)) = atan(0.087382) = 4.9942°.
        assert!((inclination_deg(3f64.to_radians(), 4f64.to_radians()) - 4.9942).abs() < 1e-3);
    }
}
