//! The HMS quantities of a simulated deck, for `summary.json`'s `hms` block: the deck's own motion sampled at the
//! helideck centre at 4 Hz (exact, from the deck-motion source), and the scenario's wind over the deck there (the
//! air's horizontal velocity relative to that point). They are the deck's and the wind's, not the helicopter's: a run
//! that stops early (a helicopter tipped over) still reports them over its planned duration. A run shorter than the
//! standard's windows is read over its whole length, and the block says so.

use super::monitor::{HmsMonitor, HmsRow, HmsSettings, MotionSample};
use super::quantities::KT_PER_M_S;
use helistab_analytic::point_acceleration;
use helistab_models::wind::WindSource;
use helistab_models::DeckMotion;
use nalgebra::{Point3, Vector3};
use serde::{Deserialize, Serialize};

/// The rate at which a simulated deck is sampled, Hz (an HMS's MRU rate is a few hertz).
pub const SAMPLE_HZ: f64 = 4.0;

/// `summary.json`'s `hms`: the display at the run's end over the standard's windows or, in a shorter run, over the
/// whole run; the largest MSI and WSI any update showed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HmsSummary {
    /// `"standard"` (20-min motion, 10-min wind windows) or `"whole_run"`.
    pub windows: String,
    pub motion_window_s: f64,
    pub wind_window_s: f64,
    pub msi: Option<f64>,
    pub wsi_pct: Option<f64>,
    pub shr_m_s: Option<f64>,
    pub inclination_max_deg: Option<f64>,
    pub roll_max_deg: Option<f64>,
    pub pitch_max_deg: Option<f64>,
    pub heave_max_m: Option<f64>,
    pub wind_mean_10min_kt: Option<f64>,
    pub gust_10min_kt: Option<f64>,
    pub landing_status: String,
    pub msi_max: Option<f64>,
    pub wsi_max_pct: Option<f64>,
}

/// Samples a run's deck and wind as the run goes.
pub struct DeckHms<'a> {
    motion: &'a dyn DeckMotion,
    wind: Option<&'a dyn WindSource>,
    duration_s: f64,
    p_hdc_deck: Vector3<f64>,
    g_world: Vector3<f64>,
    monitor: HmsMonitor,
    next_t: f64,
    last: Option<HmsRow>,
    msi_max: Option<f64>,
    wsi_max: Option<f64>,
    whole_run: bool,
}

impl<'a> DeckHms<'a> {
    /// The deck `motion` with its helideck centre at `p_hdc_deck` (deck frame, on the surface), in the `wind` if
    /// there is one, over a run of `duration_s`.
    pub fn new(
        motion: &'a dyn DeckMotion,
        wind: Option<&'a dyn WindSource>,
        p_hdc_deck: Vector3<f64>,
        g_world: Vector3<f64>,
        duration_s: f64,
    ) -> Self {
        let standard = HmsSettings::default();
        let whole_run = duration_s < standard.motion_window_s;
        let has_wind = wind.is_some();
        DeckHms {
            motion,
            wind,
            duration_s,
            p_hdc_deck,
            g_world,
            monitor: HmsMonitor::new(standard.within(duration_s), has_wind),
            next_t: 0.0,
            last: None,
            msi_max: None,
            wsi_max: None,
            whole_run,
        }
    }

    /// Samples up to time `t` (s), and no further than the run's planned duration.
    pub fn push(&mut self, t: f64) {
        while self.next_t <= t.min(self.duration_s) + 1e-9 {
            let ts = self.next_t;
            let d = self.motion.state(ts);
            let q = d.iso_world_deck.rotation;
            let p_world = d.iso_world_deck * Point3::from(self.p_hdc_deck);
            let r = p_world.coords - d.iso_world_deck.translation.vector;
            let a_world =
                point_acceleration(&d.a_o_world, &d.w_deck_world, &d.alpha_deck_world, &r);
            let v_world = d.v_o_world + d.w_deck_world.cross(&r);
            let f_deck = q.inverse_transform_vector(&(self.g_world - a_world));
            let att = d.attitude();
            self.monitor.push_motion(&MotionSample {
                t: ts,
                f_deck: [f_deck.x, f_deck.y, f_deck.z],
                roll: att.roll,
                pitch: att.pitch,
                heave_m: Some(p_world.z - self.p_hdc_deck.z),
                heave_rate_m_s: Some(v_world.z),
            });
            if let Some(w) = self.wind {
                let mut over_deck = w.v_air_world(ts) - v_world;
                over_deck.z = 0.0;
                self.monitor
                    .push_wind(ts, over_deck.norm() * KT_PER_M_S, None);
            }
            let row = self.monitor.update(ts);
            self.msi_max = max_of(self.msi_max, row.msi);
            self.wsi_max = max_of(self.wsi_max, row.wsi_pct);
            self.last = Some(row);
            self.next_t += 1.0 / SAMPLE_HZ;
        }
    }

    /// The display at the latest update.
    pub fn last(&self) -> Option<HmsRow> {
        self.last
    }

    /// The block over the planned duration (sampled on past the run's end if it stopped early).
    pub fn finish(mut self) -> HmsSummary {
        self.push(self.duration_s);
        let s = self.monitor.settings();
        let r = self.last;
        HmsSummary {
            windows: if self.whole_run {
                "whole_run"
            } else {
                "standard"
            }
            .into(),
            motion_window_s: s.motion_window_s,
            wind_window_s: s.wind_window_s,
            msi: r.and_then(|r| r.msi),
            wsi_pct: r.and_then(|r| r.wsi_pct),
            shr_m_s: r.and_then(|r| r.shr_m_s),
            inclination_max_deg: r.and_then(|r| r.inclination_max_deg),
            roll_max_deg: r.and_then(|r| r.roll_max_deg()),
            pitch_max_deg: r.and_then(|r| r.pitch_max_deg()),
            heave_max_m: r.and_then(|r| r.heave_max_m),
            wind_mean_10min_kt: r.and_then(|r| r.wind_mean_10min_kt),
            gust_10min_kt: r.and_then(|r| r.gust_10min_kt),
            landing_status: r.map_or("off", |r| r.landing_status.name()).into(),
            msi_max: self.msi_max,
            wsi_max_pct: self.wsi_max,
        }
    }
}

fn max_of(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    match (a, b) {
        (Some(a), Some(b)) => Some(a.max(b)),
        (a, b) => a.or(b),
    }
}
