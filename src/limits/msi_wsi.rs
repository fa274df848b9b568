//! The type-specific MSI/WSI limit (docs/limits.md): for each relative wind sector about the nose, the critical
//! MSI as a function of the 10-min mean wind at helideck height + 10 m, MSI_crit(V) = 10·atan(MMS_crit) in
//! degrees, MMS_crit the least critical motion severity over θ_h, over the sector's relative wind directions and
//! over the modes, with the loads of the gust that 10-min mean brings; WSI = 100·V/43 kt. Quasi-static, on the
//! tilted deck of the envelope (or its paper's form, as the file says), at the ROS margin the file asks for.

use super::file::{wrap180, LimitsSpec, MsiWsiSpec};
use helistab_analytic::envelope::{least_critical_mms, LimitMode, Loads, Setting};
use helistab_models::Froya;
use rayon::prelude::*;

/// m/s in a knot.
pub const M_S_PER_KT: f64 = 1852.0 / 3600.0;
/// The generic WSI limit, kt: WSI = 100·V/43.
pub const WSI_LIMIT_KT: f64 = 43.0;

/// One point of a curve.
#[derive(Debug, Clone, PartialEq)]
pub struct CurvePoint {
    pub wind_kt: f64,
    pub wsi_pct: f64,
    /// The gust factor and the gust the loads come from, m/s.
    pub gust_factor: f64,
    pub gust_m_s: f64,
    /// The least critical MMS, its MSI (10·atan(MMS) in degrees), the mode, relative wind direction and θ_h that
    /// give it; None where no mode has a limit.
    pub mms: Option<f64>,
    pub msi: Option<f64>,
    pub mode: Option<&'static str>,
    pub rwd_deg: Option<f64>,
    pub theta_h_deg: Option<f64>,
}

/// A relative wind sector's curve: RWD within ±`half_width_deg` of the nose.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    pub half_width_deg: f64,
    pub points: Vec<CurvePoint>,
}

impl MsiWsiSpec {
    /// The gust factor at a 10-min mean of `v10` m/s.
    pub fn gust_factor_at(&self, v10: f64) -> f64 {
        self.gust_factor
            .unwrap_or_else(|| Froya::gust_factor(v10, self.helideck_height_m + 10.0, self.gust_s))
    }
}

/// The curves of `spec` (rayon over the wind speeds).
pub fn curves(spec: &LimitsSpec, m: &MsiWsiSpec, setting: &Setting) -> Vec<Curve> {
    let s = Setting {
        ros_margin: m.ros_margin,
        ..*setting
    };
    let wind = spec.wind_loads();
    m.sectors_deg
        .iter()
        .map(|&w| {
            let rwds: Vec<(f64, f64)> = spec
                .rwd
                .iter()
                .zip(&spec.rwd_deg)
                .filter(|(_, &d)| wrap180(d).abs() <= w + 1e-9)
                .map(|(&r, &d)| (r, wrap180(d)))
                .collect();
            let points = m
                .wind_kt
                .par_iter()
                .map(|&v_kt| {
                    let v10 = v_kt * M_S_PER_KT;
                    let g = m.gust_factor_at(v10);
                    let u = g * v10;
                    let mut best: Option<(f64, &'static str, f64, f64)> = None;
                    for &(rwd, rwd_deg) in &rwds {
                        let loads = Loads::of_wind(&s, &wind, rwd, u);
                        for mode in LimitMode::ALL {
                            if let Some(l) = least_critical_mms(&s, mode, &loads, &spec.theta_h) {
                                if best.is_none_or(|b| l.mms < b.0) {
                                    best = Some((l.mms, mode.name(), rwd_deg, l.theta_h));
                                }
                            }
                        }
                    }
                    CurvePoint {
                        wind_kt: v_kt,
                        wsi_pct: 100.0 * v_kt / WSI_LIMIT_KT,
                        gust_factor: g,
                        gust_m_s: u,
                        mms: best.map(|b| b.0),
                        msi: best.map(|b| 10.0 * b.0.atan().to_degrees()),
                        mode: best.map(|b| b.1),
                        rwd_deg: best.map(|b| b.2),
                        theta_h_deg: best.map(|b| b.3.to_degrees()),
                    }
                })
                .collect();
            Curve {
                half_width_deg: w,
                points,
            }
        })
        .collect()
}
