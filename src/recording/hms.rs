//! The Rerun recording of an HMS record (`recording.rrd`, Rerun 0.36), laid out like an HMS display: the MSI/WSI
//! chart with the generic limit line and the current point in its landing-status colour, the two status lights,
//! and the quantities over time, on the timeline `time` (the record's clock, s). Rows are sent in batches as the
//! updates come (every update when following), so memory stays constant in the record's length; with a viewer URL
//! the same stream also goes to a running viewer.

use super::series::{send_rows, style_lines};
use super::stream::{RecResult, Recording};
use crate::error::HarnessError;
use crate::hms::monitor::{HmsRow, HmsSettings};
use crate::hms::status::Light;
use rerun::archetypes::{LineStrips2D, Points2D, TextDocument};
use rerun::TimeColumn;
use std::path::Path;

/// Updates held before they are sent (10 min at 1 Hz).
const BATCH: usize = 600;

pub struct HmsRecording {
    rec: Recording,
    rows: Vec<(HmsRow, Light)>,
    batch: usize,
    logged: RecResult,
}

impl HmsRecording {
    /// Opens the recording at `path` for the HMS file `name` (its text shown beside the display); `connect`, a
    /// viewer's URL, streams it there too; `follow` sends every update as it comes.
    pub fn open(
        path: &Path,
        name: &str,
        hms_text: &str,
        settings: &HmsSettings,
        connect: Option<&str>,
        follow: bool,
    ) -> Result<Self, HarnessError> {
        let rec = Recording::create_with_viewer(
            path,
            &format!("helistab-hms-{name}"),
            &format!("HMS {name}"),
            super::layout::hms(),
            connect,
        )?;
        let logged = log_static(&rec, hms_text, settings);
        Ok(HmsRecording {
            rec,
            rows: Vec::new(),
            batch: if follow { 1 } else { BATCH },
            logged,
        })
    }

    pub fn push(&mut self, row: &HmsRow, on_deck: Light) {
        self.rows.push((*row, on_deck));
        if self.rows.len() >= self.batch {
            self.send();
        }
    }

    fn send(&mut self) {
        if self.logged.is_ok() && !self.rows.is_empty() {
            self.logged = send_batch(&self.rec, &self.rows);
        }
        self.rows.clear();
    }

    /// Sends what is left and closes the recording (renamed into place even if logging failed part way).
    pub fn close(mut self) -> Result<(), HarnessError> {
        self.send();
        let HmsRecording { rec, logged, .. } = self;
        rec.close(logged)
    }
}

fn log_static(rec: &Recording, hms_text: &str, s: &HmsSettings) -> RecResult {
    rec.log_static(
        "hms_file",
        &TextDocument::from_markdown(format!("```toml\n{hms_text}\n```")),
    )?;
    // The chart in (WSI %, MSI) with MSI up: the 2D view's y runs down, so MSI is drawn negated.
    let m = s.msi_max.min(100.0);
    let line = [
        [0.0, -m as f32],
        [(100.0 * (1.0 - m / s.msi_max)) as f32, -m as f32],
        [100.0, 0.0],
    ];
    rec.log_static(
        "chart/generic_limit",
        &LineStrips2D::new([line])
            .with_colors([[240u8, 240, 240]])
            .with_radii([0.4f32])
            .with_labels([format!("MSI/{} + WSI/100 = 1", s.msi_max)]),
    )?;
    rec.log_static(
        "chart/axes",
        &LineStrips2D::new([[[0.0f32, -120.0], [0.0, 0.0], [120.0, 0.0]]])
            .with_colors([[140u8, 140, 140]])
            .with_radii([0.25f32]),
    )?;
    let ticks: Vec<([f32; 2], String)> = [50.0f32, 100.0]
        .into_iter()
        .flat_map(|v| {
            [
                ([v, 0.0], format!("WSI {v} %")),
                ([0.0, -v], format!("MSI {v}")),
            ]
        })
        .collect();
    rec.log_static(
        "chart/ticks",
        &Points2D::new(ticks.iter().map(|t| t.0))
            .with_radii([0.8f32])
            .with_colors([[140u8, 140, 140]])
            .with_labels(ticks.iter().map(|t| t.1.clone())),
    )?;
    // A frame around the two lights (each of radius 5 at x = 0 and 12), so that the view frames them.
    rec.log_static(
        "lights/frame",
        &LineStrips2D::new([[
            [-7.0f32, -7.0],
            [19.0, -7.0],
            [19.0, 7.0],
            [-7.0, 7.0],
            [-7.0, -7.0],
        ]])
        .with_colors([[90u8, 90, 90]]),
    )?;
    style_lines(
        rec,
        "plots/msi_wsi",
        &["MSI", "WSI %"],
        Some(&[[200, 40, 40], [40, 90, 220]]),
    )?;
    style_lines(rec, "plots/shr", &["SHR, m/s"], None)?;
    style_lines(rec, "plots/inclination", &["inclination max, °"], None)?;
    style_lines(
        rec,
        "plots/wind",
        &["2-min mean, kt", "10-min mean, kt", "gust, kt"],
        None,
    )
}

fn send_batch(rec: &Recording, rows: &[(HmsRow, Light)]) -> RecResult {
    let times = || {
        [TimeColumn::new_duration_secs(
            "time",
            rows.iter().map(|(r, _)| r.t_s),
        )]
    };
    let nan = |v: Option<f64>| v.unwrap_or(f64::NAN);
    let values = |f: &dyn Fn(&HmsRow) -> Vec<Option<f64>>| -> Vec<f64> {
        rows.iter().flat_map(|(r, _)| f(r)).map(nan).collect()
    };
    send_rows(
        rec,
        "plots/msi_wsi",
        times(),
        values(&|r| vec![r.msi, r.wsi_pct]),
        2,
    )?;
    send_rows(rec, "plots/shr", times(), values(&|r| vec![r.shr_m_s]), 1)?;
    send_rows(
        rec,
        "plots/inclination",
        times(),
        values(&|r| vec![r.inclination_max_deg]),
        1,
    )?;
    send_rows(
        rec,
        "plots/wind",
        times(),
        values(&|r| vec![r.wind_mean_2min_kt, r.wind_mean_10min_kt, r.gust_10min_kt]),
        3,
    )?;
    // The chart's current point (none while MSI or WSI is invalid), in the landing status's colour.
    let points: Vec<Option<([f32; 2], [u8; 3])>> = rows
        .iter()
        .map(|(r, _)| Some(([r.wsi_pct? as f32, -r.msi? as f32], r.landing_status.rgb())))
        .collect();
    rec.send_columns(
        "chart/now",
        times(),
        Points2D::new(points.iter().flatten().map(|p| p.0))
            .with_colors(points.iter().flatten().map(|p| p.1))
            .with_radii(points.iter().flatten().map(|_| 1.5f32))
            .columns(points.iter().map(|p| usize::from(p.is_some())))?,
    )?;
    // The two lights, round, side by side, their state as the label.
    let n = rows.len();
    let lights = |k: usize, which: &'static str| {
        let light = move |(r, d): &(HmsRow, Light)| if k == 0 { r.landing_status } else { *d };
        Points2D::new(std::iter::repeat_n([k as f32 * 12.0, 0.0], n))
            .with_radii(std::iter::repeat_n(5.0f32, n))
            .with_colors(rows.iter().map(|x| light(x).rgb()))
            .with_labels(
                rows.iter()
                    .map(move |x| format!("{which}: {}", light(x).name())),
            )
            .columns_of_unit_batches()
    };
    rec.send_columns("lights/landing", times(), lights(0, "landing")?)?;
    rec.send_columns("lights/on_deck", times(), lights(1, "on deck")?)
}
