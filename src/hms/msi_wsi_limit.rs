//! The MSI/WSI limit a display tests against: the generic line of the standard, or a type's own curve from
//! `helistab limits` (docs/limits.md), read from its `limits.json` or computed from its limits file.

use crate::error::HarnessError;
use serde::Serialize;
use std::path::Path;

/// The generic limit's MSI at no wind, the standard's default for a vessel of R factor 1 (docs/hms.md).
pub const GENERIC_MSI_MAX: f64 = 91.0;

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum MsiWsiLimit {
    /// MSI > 100, or past MSI/msi_max + WSI/100 = 1.
    Generic { msi_max: f64 },
    /// A type's curve: exceeded where MSI is above the curve at its WSI (linear between the curve's points), and
    /// past the curve's last WSI, where it gives no limit.
    Type {
        source: String,
        sector_half_width_deg: f64,
        /// (WSI %, MSI_crit), WSI increasing.
        points: Vec<(f64, f64)>,
    },
}

impl MsiWsiLimit {
    pub fn exceeded(&self, msi: f64, wsi: f64) -> bool {
        self.msi_at(wsi).is_none_or(|limit| msi > limit)
    }

    /// The largest MSI the limit allows at `wsi` (negative past the generic line's WSI of 100); None where a
    /// type's curve gives no limit (past its last WSI).
    pub fn msi_at(&self, wsi: f64) -> Option<f64> {
        match self {
            // MSI/msi_max + WSI/100 = 1, and MSI ≤ 100.
            MsiWsiLimit::Generic { msi_max } => Some((msi_max * (1.0 - wsi / 100.0)).min(100.0)),
            MsiWsiLimit::Type { points, .. } => curve_at(points, wsi),
        }
    }

    /// How far (MSI, WSI) lies inside the limit, in MSI points at its WSI (< 0: outside); None past a type's
    /// curve, where there is no limit to be inside of.
    pub fn margin_msi(&self, msi: f64, wsi: f64) -> Option<f64> {
        self.msi_at(wsi).map(|limit| limit - msi)
    }

    /// A type's curve for the relative wind sector ±`sector_deg`: from a `limits.json`, or computed from a limits
    /// file. `bad(key, message)` makes the caller's error for its `file` or `sector_deg` key.
    pub fn of_type(
        path: &Path,
        sector_deg: f64,
        bad: &dyn Fn(&str, String) -> HarnessError,
    ) -> Result<MsiWsiLimit, HarnessError> {
        let shown = path.display();
        let points: Vec<(f64, f64)> = if path.extension().is_some_and(|e| e == "json") {
            let text = crate::io::read_text(path)?;
            let j: serde_json::Value = serde_json::from_str(&text)
                .map_err(|e| bad("file", format!("{shown} is not a limits.json: {e}")))?;
            let sectors = j["msi_wsi_limit"]["sectors"].as_array().ok_or_else(|| {
                let why = "has no msi_wsi_limit (its limits file has no [msi_wsi])";
                bad("file", format!("{shown} {why}"))
            })?;
            let sector = sectors
                .iter()
                .find(|s| s["half_width_deg"].as_f64() == Some(sector_deg))
                .ok_or_else(|| bad("sector_deg", format!("{shown} has no ±{sector_deg}° curve")))?;
            sector["points"]
                .as_array()
                .into_iter()
                .flatten()
                .filter_map(|p| Some((p["wsi_pct"].as_f64()?, p["msi"].as_f64()?)))
                .collect()
        } else {
            let mut spec = crate::limits::file::load(path)?;
            let Some(m) = spec.msi_wsi.as_mut() else {
                return Err(bad("file", format!("{shown} has no [msi_wsi] table")));
            };
            m.sectors_deg = vec![sector_deg];
            let parts = crate::limits::Parts {
                polar: false,
                envelope: true,
                wind_limits: false,
            };
            // The curve alone: the envelope's own grid reduced to one speed.
            spec.wind = vec![0.0];
            crate::limits::compute(&spec, parts).msi_wsi[0]
                .points
                .iter()
                .filter_map(|p| Some((p.wsi_pct, p.msi?)))
                .collect()
        };
        if points.len() < 2 {
            let why = format!("{shown}'s ±{sector_deg}° curve has fewer than two points");
            return Err(bad("file", why));
        }
        Ok(MsiWsiLimit::Type {
            source: path.display().to_string(),
            sector_half_width_deg: sector_deg,
            points,
        })
    }
}

/// The curve's MSI at `wsi` (linear between points), None outside its range.
fn curve_at(points: &[(f64, f64)], wsi: f64) -> Option<f64> {
    let i = points.partition_point(|p| p.0 < wsi);
    match (i.checked_sub(1).map(|k| points[k]), points.get(i)) {
        (_, Some(&(w, m))) if w == wsi => Some(m),
        (Some((w0, m0)), Some(&(w1, m1))) => Some(m0 + (m1 - m0) * (wsi - w0) / (w1 - w0)),
        (None, Some(&(w, m))) if wsi >= 0.0 && w > 0.0 => Some(m).filter(|_| wsi <= w),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A type's curve is exceeded above it, interpolated between points, and past its last WSI.
    #[test]
    fn a_type_curve_is_exceeded_above_it_and_past_its_end() {
        let l = MsiWsiLimit::Type {
            source: "t".into(),
            sector_half_width_deg: 30.0,
            points: vec![(0.0, 200.0), (50.0, 150.0), (100.0, 50.0)],
        };
        assert!(!l.exceeded(199.0, 0.0) && l.exceeded(201.0, 0.0));
        // At WSI 75 the curve is 100.
        assert!(!l.exceeded(99.9, 75.0) && l.exceeded(100.1, 75.0));
        assert!(l.exceeded(0.0, 100.1));
        assert_eq!(l.margin_msi(90.0, 75.0), Some(10.0));
        assert_eq!(l.margin_msi(0.0, 100.1), None);
    }

    /// The generic line MSI/91 + WSI/100 = 1 (CAP 437 Rev 9, 6.3) and the cap MSI ≤ 100, on either side.
    #[test]
    fn the_generic_limit_is_the_standards_line() {
        let g = MsiWsiLimit::Generic { msi_max: 91.0 };
        assert!(!g.exceeded(45.5, 50.0) && g.exceeded(45.5, 50.1));
        assert!(!g.exceeded(91.0, 0.0) && g.exceeded(91.1, 0.0));
        assert!(g.exceeded(0.0, 100.5));
        let wide = MsiWsiLimit::Generic { msi_max: 120.0 };
        assert!(!wide.exceeded(100.0, 0.0) && wide.exceeded(100.1, 0.0));
        assert_eq!(g.margin_msi(40.5, 50.0), Some(5.0));
        assert_eq!(
            MsiWsiLimit::Generic { msi_max: 120.0 }.msi_at(0.0),
            Some(100.0)
        );
    }
}
