//! `hms_summary.json`: the configuration as read, the time spent in each status, the first exceedance of each
//! limit, the maxima, and the spans of data kept out (with why).

use super::monitor::{HmsRow, HmsSettings};
use super::msi_wsi_limit::MsiWsiLimit;
use super::quality::QualitySpan;
use super::status::Light;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::Path;

/// Time in each light, s.
#[derive(Debug, Clone, Default, Serialize)]
pub struct LightTimes {
    pub off: f64,
    pub blue: f64,
    pub amber: f64,
    pub red: f64,
}

impl LightTimes {
    fn add(&mut self, l: Light, dt: f64) {
        *match l {
            Light::Off => &mut self.off,
            Light::Blue => &mut self.blue,
            Light::Amber => &mut self.amber,
            Light::Red => &mut self.red,
        } += dt;
    }
}

/// What the updates add up to, in constant memory.
#[derive(Debug, Clone, Serialize)]
pub struct Tally {
    pub updates: u64,
    pub first_update_s: Option<f64>,
    pub last_update_s: Option<f64>,
    pub landing_status_s: LightTimes,
    pub on_deck_status_s: LightTimes,
    /// The first update at which each limit's quantity was over it (before any persistence), s.
    pub first_exceedance_s: BTreeMap<&'static str, f64>,
    pub maxima: BTreeMap<&'static str, f64>,
    #[serde(skip)]
    settings: HmsSettings,
    #[serde(skip)]
    limit: MsiWsiLimit,
}

impl Tally {
    pub fn new(settings: &HmsSettings, limit: &MsiWsiLimit) -> Self {
        Tally {
            updates: 0,
            first_update_s: None,
            last_update_s: None,
            landing_status_s: LightTimes::default(),
            on_deck_status_s: LightTimes::default(),
            first_exceedance_s: BTreeMap::new(),
            maxima: BTreeMap::new(),
            settings: *settings,
            limit: limit.clone(),
        }
    }

    pub fn add(&mut self, r: &HmsRow, on_deck: Light, dt: f64) {
        self.updates += 1;
        self.first_update_s.get_or_insert(r.t_s);
        self.last_update_s = Some(r.t_s);
        self.landing_status_s.add(r.landing_status, dt);
        self.on_deck_status_s.add(on_deck, dt);
        let l = self.settings.limits;
        let over = [
            ("roll_deg", r.roll_max_deg().map(|v| v > l.roll_deg)),
            ("pitch_deg", r.pitch_max_deg().map(|v| v > l.pitch_deg)),
            (
                "inclination_deg",
                r.inclination_max_deg.map(|v| v > l.inclination_deg),
            ),
            ("shr_m_s", r.shr_m_s.map(|v| v >= l.shr_m_s)),
            (
                "msi_wsi",
                r.msi.zip(r.wsi_pct).map(|(m, w)| self.limit.exceeded(m, w)),
            ),
        ];
        for (k, o) in over {
            if o == Some(true) {
                self.first_exceedance_s.entry(k).or_insert(r.t_s);
            }
        }
        for (k, v) in [
            ("mms", r.mms),
            ("msi", r.msi),
            ("wsi_pct", r.wsi_pct),
            ("shr_m_s", r.shr_m_s),
            ("inclination_deg", r.inclination_max_deg),
            ("roll_deg", r.roll_max_deg()),
            ("pitch_deg", r.pitch_max_deg()),
            ("heave_m", r.heave_max_m),
            ("wind_mean_10min_kt", r.wind_mean_10min_kt),
            ("gust_10min_kt", r.gust_10min_kt),
        ] {
            if let Some(v) = v {
                let m = self.maxima.entry(k).or_insert(v);
                *m = m.max(v);
            }
        }
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct Touchdown {
    pub t_s: f64,
    /// The helicopter's true heading at touchdown, degrees.
    pub heading_true_deg: f64,
    pub lift_off_s: Option<f64>,
    /// Its nose off the bow, degrees (> 0 to starboard), fixed at touchdown: it turns with the vessel.
    pub nose_from_bow_deg: Option<f64>,
}

#[derive(Debug, Clone, Serialize)]
pub struct RecordSummary {
    pub hms_file: String,
    pub settings: HmsSettings,
    /// The MSI/WSI limit tested against: the generic line, or a type's curve.
    pub msi_wsi_limit: MsiWsiLimit,
    pub update_s: f64,
    pub anemometer_height_m: f64,
    pub helideck_height_m: f64,
    /// (h₂/h₁)^0.13 from the anemometer to helideck height + 10 m.
    pub height_factor: f64,
    pub touchdown: Option<Touchdown>,
    #[serde(flatten)]
    pub tally: Tally,
    /// Quantities the records cannot give, and why.
    pub unavailable: Vec<String>,
    /// Samples kept out of the display: faulted rows, gaps, stuck channels.
    pub data_quality: Vec<QualitySpan>,
}

impl RecordSummary {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        file: &Path,
        settings: &HmsSettings,
        update_s: f64,
        [anemometer_height_m, helideck_height_m]: [f64; 2],
        height_factor: f64,
        touchdown: Option<(f64, f64, f64, Option<f64>)>,
        tally: Tally,
        data_quality: Vec<QualitySpan>,
        unavailable: Vec<String>,
    ) -> Self {
        RecordSummary {
            hms_file: file.display().to_string(),
            settings: *settings,
            msi_wsi_limit: tally.limit.clone(),
            update_s,
            anemometer_height_m,
            helideck_height_m,
            height_factor,
            touchdown: touchdown.map(|(t_s, heading_true_deg, off, nose)| Touchdown {
                t_s,
                heading_true_deg,
                lift_off_s: off.is_finite().then_some(off),
                nose_from_bow_deg: nose,
            }),
            tally,
            unavailable,
            data_quality,
        }
    }
}
