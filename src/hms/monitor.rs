//! The HMS's rolling quantities, updated from streamed motion and wind samples in constant memory (each window holds
//! its own span of samples, never the record).

use super::msi_wsi_limit::MsiWsiLimit;
use super::quantities::{inclination_deg, msi_instant, round1, wsi_pct};
use super::status::{Light, Persistent, ShrLimit};
use super::window::TrailingWindow;
use serde::Serialize;

/// The motion limits of the landing status (the red light).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MotionLimits {
    pub roll_deg: f64,
    pub pitch_deg: f64,
    pub inclination_deg: f64,
    pub shr_m_s: f64,
}

/// What the monitor is set to: the standard's generic figures by default.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HmsSettings {
    pub r_factor: f64,
    pub msi_max: f64,
    pub wsi_limit_kt: f64,
    pub limits: MotionLimits,
    /// The motion window (20 min), the wind's mean window (10 min) and short window (2 min), the gust's (3 s), s.
    pub motion_window_s: f64,
    pub wind_window_s: f64,
    pub wind_short_s: f64,
    pub gust_s: f64,
    /// The time an MSI/WSI exceedance must last to change the status (30 s, Rev 9c), s.
    pub exceedance_hold_s: f64,
    /// The longest gap between samples still counted as covered, s.
    pub max_gap_s: f64,
}

impl Default for HmsSettings {
    fn default() -> Self {
        HmsSettings {
            r_factor: 1.0,
            msi_max: super::msi_wsi_limit::GENERIC_MSI_MAX,
            wsi_limit_kt: 43.0,
            limits: MotionLimits {
                roll_deg: 3.0,
                pitch_deg: 3.0,
                inclination_deg: 3.5,
                shr_m_s: 1.3,
            },
            motion_window_s: 1200.0,
            wind_window_s: 600.0,
            wind_short_s: 120.0,
            gust_s: 3.0,
            exceedance_hold_s: 30.0,
            max_gap_s: 1.0,
        }
    }
}

impl HmsSettings {
    /// The same with every window no longer than `span_s` (a run shorter than the standard's windows is read over
    /// its whole length).
    pub fn within(mut self, span_s: f64) -> Self {
        for w in [
            &mut self.motion_window_s,
            &mut self.wind_window_s,
            &mut self.wind_short_s,
        ] {
            *w = w.min(span_s);
        }
        self
    }
}

/// One motion sample at the helideck centre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionSample {
    pub t: f64,
    /// The specific force g − a at the helideck centre in deck axes (z up: (0, 0, −g) at rest), m/s².
    pub f_deck: [f64; 3],
    /// Roll (> 0 starboard down) and pitch (> 0 bow up), rad.
    pub roll: f64,
    pub pitch: f64,
    /// Heave (> 0 up) of the helideck centre from its rest level, m, and its rate, m/s, when measured.
    pub heave_m: Option<f64>,
    pub heave_rate_m_s: Option<f64>,
}

/// The HMS display at one update. A quantity whose window is not yet valid is None (an empty cell, the status off).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HmsRow {
    pub t_s: f64,
    pub mms: Option<f64>,
    pub msi: Option<f64>,
    pub wsi_pct: Option<f64>,
    pub shr_m_s: Option<f64>,
    pub inclination_max_deg: Option<f64>,
    /// Starboard down and port down; bow up and bow down; each the largest over the motion window, degrees.
    pub roll_stbd_max_deg: Option<f64>,
    pub roll_port_max_deg: Option<f64>,
    pub pitch_up_max_deg: Option<f64>,
    pub pitch_down_max_deg: Option<f64>,
    /// The largest displacement from the mean level, and the peak-to-trough heave, over the motion window, m.
    pub heave_max_m: Option<f64>,
    pub heave_peak_trough_m: Option<f64>,
    pub wind_mean_2min_kt: Option<f64>,
    pub wind_mean_10min_kt: Option<f64>,
    pub gust_10min_kt: Option<f64>,
    /// Where the 2-min mean wind over the deck comes from, degrees from the bow (> 0 from starboard), when the
    /// wind's direction is monitored.
    pub wind_from_2min_deg: Option<f64>,
    pub landing_status: Light,
}

impl HmsRow {
    pub fn roll_max_deg(&self) -> Option<f64> {
        Some(self.roll_stbd_max_deg?.max(self.roll_port_max_deg?))
    }

    pub fn pitch_max_deg(&self) -> Option<f64> {
        Some(self.pitch_up_max_deg?.max(self.pitch_down_max_deg?))
    }
}

/// Coverage a motion window needs to be valid, and a wind window.
const MOTION_VALID: f64 = 0.99;
const WIND_VALID: f64 = 0.95;

pub struct HmsMonitor {
    s: HmsSettings,
    msi: TrailingWindow,
    incl: TrailingWindow,
    roll: TrailingWindow,
    pitch: TrailingWindow,
    heave: TrailingWindow,
    heave_rate: TrailingWindow,
    wind10: TrailingWindow,
    wind2: TrailingWindow,
    gust3: TrailingWindow,
    gust10: TrailingWindow,
    /// The 2-min mean wind's components towards the bow and towards starboard (of where it comes from), kt.
    from_fwd2: TrailingWindow,
    from_stbd2: TrailingWindow,
    shr_2min: TrailingWindow,
    shr_10min: TrailingWindow,
    last_mms: Option<f64>,
    exceeded: Persistent,
    shr_limit: ShrLimit,
    /// Whether a wind is being monitored (without one WSI is taken as 0, as on a still day).
    has_wind: bool,
    limit: MsiWsiLimit,
}

impl HmsMonitor {
    pub fn new(s: HmsSettings, has_wind: bool) -> Self {
        let w = |span: f64| TrailingWindow::new(span, s.max_gap_s);
        HmsMonitor {
            msi: w(s.motion_window_s),
            incl: w(s.motion_window_s),
            roll: w(s.motion_window_s),
            pitch: w(s.motion_window_s),
            heave: w(s.motion_window_s),
            heave_rate: w(s.motion_window_s),
            wind10: w(s.wind_window_s),
            wind2: w(s.wind_short_s),
            gust3: w(s.gust_s),
            gust10: w(s.wind_window_s),
            from_fwd2: w(s.wind_short_s),
            from_stbd2: w(s.wind_short_s),
            shr_2min: TrailingWindow::new(120.0f64.min(s.motion_window_s), f64::INFINITY),
            shr_10min: TrailingWindow::new(600.0f64.min(s.motion_window_s), f64::INFINITY),
            last_mms: None,
            exceeded: Persistent::new(s.exceedance_hold_s),
            shr_limit: ShrLimit::default(),
            has_wind,
            limit: MsiWsiLimit::Generic { msi_max: s.msi_max },
            s,
        }
    }

    /// The same, testing against `limit` instead of the generic line.
    pub fn with_limit(mut self, limit: MsiWsiLimit) -> Self {
        self.limit = limit;
        self
    }

    pub fn limit(&self) -> &MsiWsiLimit {
        &self.limit
    }

    pub fn settings(&self) -> &HmsSettings {
        &self.s
    }

    pub fn push_motion(&mut self, m: &MotionSample) {
        let mms = super::quantities::mms(m.f_deck);
        self.last_mms = Some(mms);
        self.msi.push(m.t, msi_instant(mms, self.s.r_factor));
        self.incl.push(m.t, inclination_deg(m.roll, m.pitch));
        self.roll.push(m.t, m.roll.to_degrees());
        self.pitch.push(m.t, m.pitch.to_degrees());
        if let (Some(h), Some(v)) = (m.heave_m, m.heave_rate_m_s) {
            self.heave.push(m.t, h);
            self.heave_rate.push(m.t, v);
        }
    }

    /// A wind sample at helideck height + 10 m, kt, and where it comes from, degrees from the bow (> 0 from
    /// starboard), when known.
    pub fn push_wind(&mut self, t: f64, speed_kt: f64, from_bow_deg: Option<f64>) {
        if let Some(d) = from_bow_deg {
            let d = d.to_radians();
            self.from_fwd2.push(t, speed_kt * d.cos());
            self.from_stbd2.push(t, speed_kt * d.sin());
        }
        self.wind10.push(t, speed_kt);
        self.wind2.push(t, speed_kt);
        self.gust3.push(t, speed_kt);
        if let Some(g) = self.gust3.mean() {
            self.gust10.push(t, g);
        }
    }

    /// The display at time `t` (the latest samples').
    pub fn update(&mut self, t: f64) -> HmsRow {
        let motion_ok = self.msi.coverage() >= MOTION_VALID;
        fn valid(w: &TrailingWindow, ok: bool) -> Option<&TrailingWindow> {
            ok.then_some(w).filter(|w| !w.is_empty())
        }
        let wind_ok = self.wind10.coverage() >= WIND_VALID;
        let short_ok = self.wind2.coverage() >= WIND_VALID;
        let heave_ok = self.heave_rate.coverage() >= MOTION_VALID;
        let shr = valid(&self.heave_rate, heave_ok)
            .and_then(|w| w.rms())
            .map(|rms| round1(2.0 * rms));
        if let Some(shr) = shr {
            self.shr_2min.push(t, shr);
            self.shr_10min.push(t, shr);
        }
        let heave_max = valid(&self.heave, heave_ok).and_then(|w| {
            let mean = w.mean()?;
            Some((w.max()? - mean).max(mean - w.min()?))
        });
        let msi = valid(&self.msi, motion_ok).and_then(TrailingWindow::max);
        let v10 = if self.has_wind {
            valid(&self.wind10, wind_ok).and_then(TrailingWindow::mean)
        } else {
            Some(0.0)
        };
        let wsi = v10.map(|v| wsi_pct(v, self.s.wsi_limit_kt));
        let row = HmsRow {
            t_s: t,
            mms: self.last_mms,
            msi,
            wsi_pct: wsi,
            shr_m_s: shr,
            inclination_max_deg: valid(&self.incl, motion_ok).and_then(TrailingWindow::max),
            roll_stbd_max_deg: valid(&self.roll, motion_ok)
                .and_then(TrailingWindow::max)
                .map(|v| v.max(0.0)),
            roll_port_max_deg: valid(&self.roll, motion_ok)
                .and_then(TrailingWindow::min)
                .map(|v| (-v).max(0.0)),
            pitch_up_max_deg: valid(&self.pitch, motion_ok)
                .and_then(TrailingWindow::max)
                .map(|v| v.max(0.0)),
            pitch_down_max_deg: valid(&self.pitch, motion_ok)
                .and_then(TrailingWindow::min)
                .map(|v| (-v).max(0.0)),
            heave_max_m: heave_max,
            heave_peak_trough_m: valid(&self.heave, heave_ok)
                .and_then(|w| Some(w.max()? - w.min()?)),
            wind_mean_2min_kt: valid(&self.wind2, short_ok).and_then(TrailingWindow::mean),
            wind_mean_10min_kt: valid(&self.wind10, wind_ok).and_then(TrailingWindow::mean),
            gust_10min_kt: valid(&self.gust10, wind_ok).and_then(TrailingWindow::max),
            wind_from_2min_deg: valid(&self.from_fwd2, short_ok)
                .and_then(TrailingWindow::mean)
                .zip(self.from_stbd2.mean())
                .map(|(f, s)| s.atan2(f).to_degrees()),
            landing_status: Light::Off,
        };
        let status = self.landing(&row);
        HmsRow {
            landing_status: status,
            ..row
        }
    }

    /// Red past a motion limit; else amber past the MSI/WSI limit (held 30 s); else blue; off without valid data.
    fn landing(&mut self, r: &HmsRow) -> Light {
        let (Some(msi), Some(wsi), Some(shr), Some(incl), Some(roll), Some(pitch)) = (
            r.msi,
            r.wsi_pct,
            r.shr_m_s,
            r.inclination_max_deg,
            r.roll_max_deg(),
            r.pitch_max_deg(),
        ) else {
            return Light::Off;
        };
        let l = &self.s.limits;
        let shr_2min = self.shr_2min.min().unwrap_or(shr);
        let shr_10min = round1(self.shr_10min.mean().unwrap_or(shr));
        let shr_over = self.shr_limit.update(shr, shr_2min, shr_10min, l.shr_m_s);
        let exceeded = self.exceeded.update(r.t_s, self.limit.exceeded(msi, wsi));
        if roll > l.roll_deg || pitch > l.pitch_deg || incl > l.inclination_deg || shr_over {
            Light::Red
        } else if exceeded {
            Light::Amber
        } else {
            Light::Blue
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A sinusoidal heave of amplitude A and period T: SHR = 2·(2πA/T)/√2, rounded; the largest displacement from the
    /// mean level A, peak to trough 2A; a still, level deck otherwise (MSI 0, blue once the window is full).
    #[test]
    fn a_sinusoidal_heave_gives_its_shr_and_heave() {
        let (a, period) = (1.5, 10.0);
        let settings = HmsSettings::default().within(600.0);
        let mut m = HmsMonitor::new(settings, false);
        let mut last = None;
        for k in 0..=(700 * 4) {
            let t = k as f64 * 0.25;
            let w = 2.0 * std::f64::consts::PI / period;
            m.push_motion(&MotionSample {
                t,
                f_deck: [0.0, 0.0, 9.81],
                roll: 0.0,
                pitch: 0.0,
                heave_m: Some(a * (w * t).sin()),
                heave_rate_m_s: Some(a * w * (w * t).cos()),
            });
            if k % 4 == 0 {
                let row = m.update(t);
                if t < 0.99 * 600.0 {
                    assert_eq!(row.landing_status, Light::Off, "at {t}");
                    assert_eq!(row.shr_m_s, None);
                }
                last = Some(row);
            }
        }
        let r = last.unwrap();
        let shr = 2.0 * (2.0 * std::f64::consts::PI * a / period) / 2f64.sqrt();
        assert_eq!(r.shr_m_s, Some(round1(shr)), "{shr}");
        assert!((r.heave_max_m.unwrap() - a).abs() < 1e-3);
        assert!((r.heave_peak_trough_m.unwrap() - 2.0 * a).abs() < 2e-3);
        assert_eq!(r.msi, Some(0.0));
        // SHR 1.3 ≥ its 1.3 limit: red.
        assert_eq!(r.landing_status, Light::Red);
    }

    /// A steady wind gives its own mean, gust and WSI; on the generic line's far side with the deck tilted the
    /// status turns amber only 30 s after the exceedance starts.
    #[test]
    fn a_steady_wind_and_a_tilt_past_the_line_turn_amber_after_30_s() {
        let settings = HmsSettings {
            limits: MotionLimits {
                roll_deg: 10.0,
                pitch_deg: 10.0,
                inclination_deg: 10.0,
                shr_m_s: 5.0,
            },
            ..HmsSettings::default()
        }
        .within(120.0);
        let mut m = HmsMonitor::new(settings, true);
        let tilt = 5f64.to_radians(); // MSI 50; with WSI 60 %, 50/91 + 0.6 > 1.
        let mut amber_at = None;
        for k in 0..=(300 * 2) {
            let t = k as f64 * 0.5;
            m.push_motion(&MotionSample {
                t,
                f_deck: [9.81 * tilt.sin(), 0.0, 9.81 * tilt.cos()],
                roll: tilt,
                pitch: 0.0,
                heave_m: Some(0.0),
                heave_rate_m_s: Some(0.0),
            });
            m.push_wind(t, 0.6 * 43.0, None);
            let r = m.update(t);
            if let (Some(_), Some(wsi_pct)) = (r.msi, r.wsi_pct) {
                assert_eq!(r.msi, Some(50.0));
                assert!((wsi_pct - 60.0).abs() < 1e-9);
                assert!((r.gust_10min_kt.unwrap() - 25.8).abs() < 1e-9);
            }
            if r.landing_status == Light::Amber && amber_at.is_none() {
                amber_at = Some(t);
            }
        }
        // Valid from 120 s (the 2-min windows full at 99 % and 95 %), amber 30 s later.
        let valid_from = 0.99 * 120.0;
        let amber = amber_at.expect("turns amber");
        assert!(
            amber >= valid_from + 30.0 && amber <= valid_from + 31.0,
            "amber at {amber}"
        );
    }
}
