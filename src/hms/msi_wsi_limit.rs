//! The MSI/WSI limit a display tests against: the generic line of the standard, or a type's own curve from
//! `helistab limits` (docs/limits.md), read from its `limits.json` or computed from its limits file.

use super::quantities::generic_limit_exceeded;
use serde::Serialize;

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
        match self {
            MsiWsiLimit::Generic { msi_max } => generic_limit_exceeded(msi, wsi, *msi_max),
            MsiWsiLimit::Type { points, .. } => match curve_at(points, wsi) {
                Some(limit) => msi > limit,
                None => true,
            },
        }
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
        let g = MsiWsiLimit::Generic { msi_max: 91.0 };
        assert!(!g.exceeded(45.0, 50.0) && g.exceeded(46.0, 50.0));
    }
}
