//! `helistab hms HMS.toml [--out DIR] [--follow]`: the HMS display computed from an MRU and an anemometer record,
//! streamed (constant memory in the records' length), maybe while they are still being written.
//!
//! Data flows: [`super::hms_file`] (the file as written, checked here) → [`super::feed`] (each record's samples at
//! the helideck centre, in time order, the faults into [`super::quality`]) → [`super::monitor`] (the windows and
//! lights) at every update → `hms.csv` and `recording.rrd` (streamed to temporary files), [`super::record_summary`]
//! and [`super::plots`], renamed into place when the records end or Ctrl-C stops a `--follow`.

use super::feed::{MotionFeed, WindFeed, WindFrame};
use super::hms_file::{HeadingReference, HmsFile};
use super::monitor::{HmsMonitor, HmsRow, HmsSettings, MotionLimits};
use super::msi_wsi_limit::MsiWsiLimit;
use super::plots::{write_plots, PlotPoints};
use super::quality::Quality;
use super::quantities::KT_PER_M_S;
use super::record_summary::{RecordSummary, Tally};
use super::status::{on_deck, Light};
use crate::cli::stdout::outln;
use crate::error::HarnessError;
use crate::instruments::declaration::WindReference;
use crate::instruments::{AnemometerStream, MruStream};
use crate::io::{write_atomic, AtomicFile, Check};
use crate::recording::HmsRecording;
use std::io::Write;
use std::path::{Path, PathBuf};

/// With no sample for this long, a record is stale and what it feeds is off, s.
pub const STALE_S: f64 = 2.0;

/// A speed over ground under this is taken as none (the standard's 2 kt), m/s.
const SOG_FLOOR_M_S: f64 = 2.0 / KT_PER_M_S;

/// How `hms` runs: where its outputs go, whether it follows records still being written, and the viewer it also
/// streams the recording to.
#[derive(Debug, Clone, Default)]
pub struct HmsOptions {
    pub out: Option<PathBuf>,
    pub follow: bool,
    pub connect: Option<String>,
}

pub fn run_hms(file: &Path, opts: HmsOptions) -> Result<RecordSummary, HarnessError> {
    let HmsOptions {
        out,
        follow,
        connect,
    } = opts;
    let (raw, text): (HmsFile, String) = crate::io::read_toml(file)?;
    let base = file.parent().unwrap_or(Path::new("."));
    let check = Check { file, text: &text };
    let h = &raw.hms;
    let settings = HmsSettings {
        r_factor: check.in_range("hms.r_factor", h.r_factor, 1.0, 2.0)?,
        msi_max: check.in_range("hms.msi_max", h.msi_max, 1.0, 1000.0)?,
        wsi_limit_kt: check.in_range("hms.wsi_limit_kt", h.wsi_limit_kt, 1.0, 200.0)?,
        limits: match &h.limits {
            None => HmsSettings::default().limits,
            Some(l) => MotionLimits {
                roll_deg: check.in_range("hms.limits.roll_deg", l.roll_deg, 0.0, 45.0)?,
                pitch_deg: check.in_range("hms.limits.pitch_deg", l.pitch_deg, 0.0, 45.0)?,
                inclination_deg: check.in_range(
                    "hms.limits.inclination_deg",
                    l.inclination_deg,
                    0.0,
                    45.0,
                )?,
                shr_m_s: check.in_range("hms.limits.shr_m_s", l.shr_m_s, 0.0, 20.0)?,
            },
        },
        ..HmsSettings::default()
    };
    let update_s = check.in_range("hms.update_s", h.update_s, 0.1, 60.0)?;
    let gravity = check.in_range("gravity_m_s2", raw.gravity_m_s2, 9.7, 9.9)?;
    check.finite("mru.time_offset_s", raw.mru.time_offset_s)?;
    check.finite("anemometer.time_offset_s", raw.anemometer.time_offset_s)?;
    let r_mru_deck = raw
        .mru
        .lever_arm()
        .deck("mru", Some(raw.mru.axes), &check)?;
    let r_anemometer_deck = raw
        .anemometer
        .lever_arm()
        .deck("anemometer", None, &check)?;
    if raw.anemometer.profile == crate::instruments::declaration::WindProfile::Uniform {
        return Err(check.bad(
            "anemometer.profile",
            "the WSI's wind is at helideck height + 10 m, carried there from the anemometer's height by the \
             Frøya profile: \"uniform\" does not apply"
                .into(),
        ));
    }
    let Some(z_anemometer) = raw.anemometer.height_m else {
        return Err(check.bad(
            "anemometer.height_m",
            "the WSI's wind is at helideck height + 10 m, carried from the anemometer's height above the sea: \
             declare anemometer.height_m"
                .into(),
        ));
    };
    let z_anemometer = check.in_range("anemometer.height_m", z_anemometer, 0.5, 500.0)?;
    let Some(z_deck) = h.helideck_height_m else {
        return Err(check.bad(
            "hms.helideck_height_m",
            "the WSI's wind is at helideck height + 10 m: declare the helideck's height above the sea".into(),
        ));
    };
    let z_deck = check.in_range("hms.helideck_height_m", z_deck, 0.0, 500.0)?;
    let height_factor = super::quantities::wind_at_height(1.0, z_anemometer, z_deck + 10.0);

    let mru_path = base.join(&raw.mru.file);
    let wind_path = base.join(&raw.anemometer.file);
    let mru = MruStream::open(&mru_path, &raw.mru, gravity, &check, follow)?;
    if !mru.has_attitude() {
        return Err(helistab_models::ModelError::Csv {
            file: mru_path.clone(),
            line: mru.header_line(),
            column: "roll_deg".into(),
            message:
                "missing column: the HMS's roll, pitch and inclination need roll_deg and pitch_deg"
                    .into(),
        }
        .into());
    }
    let ship = raw.ship.checked(&check, mru.has_heading())?;
    let (speed, course, declared_heading) = (
        ship.speed_m_s.unwrap_or(0.0),
        ship.course_deg,
        ship.heading_deg,
    );
    let true_wind = raw.anemometer.reference == WindReference::True;
    let sog = if speed < SOG_FLOOR_M_S { 0.0 } else { speed };
    let needs_heading = true_wind || sog > 0.0 || h.touchdown.is_some();
    if needs_heading && !mru.has_heading() && declared_heading.is_none() {
        return Err(check.bad(
            "ship.heading_deg",
            "the bow's heading is needed (a true-wind anemometer, a ship under way, or a touchdown heading) and \
             the MRU record has no heading_deg channel: declare [ship] heading_deg"
                .into(),
        ));
    }
    let c = course.unwrap_or(0.0).to_radians();
    let frame = WindFrame {
        true_wind,
        ship_velocity_ne: [sog * c.cos(), sog * c.sin()],
        declared_heading_deg: declared_heading,
        height_factor,
        r_anemometer_deck,
    };
    let touchdown = h
        .touchdown
        .as_ref()
        .map(|td| -> Result<_, HarnessError> {
            check.finite("hms.touchdown.t_s", td.t_s)?;
            let heading =
                check.in_range("hms.touchdown.heading_deg", td.heading_deg, -360.0, 360.0)?;
            let declination = check.in_range(
                "hms.magnetic_declination_deg",
                h.magnetic_declination_deg,
                -180.0,
                180.0,
            )?;
            if let Some(off) = td.lift_off_s {
                if !(off > td.t_s) {
                    return Err(check.bad(
                        "hms.touchdown.lift_off_s",
                        format!("must be after the touchdown at {} s (got {off})", td.t_s),
                    ));
                }
            }
            let true_heading = match td.reference {
                HeadingReference::True => heading,
                HeadingReference::Magnetic => heading + declination,
            };
            Ok((td.t_s, true_heading, td.lift_off_s.unwrap_or(f64::INFINITY)))
        })
        .transpose()?;
    let limit = match &h.type_limit {
        None => MsiWsiLimit::Generic {
            msi_max: settings.msi_max,
        },
        Some(t) => MsiWsiLimit::of_type(&base.join(&t.file), t.sector_deg, &|key, m| {
            check.bad(&format!("hms.type_limit.{key}"), m)
        })?,
    };
    let wind = AnemometerStream::open(&wind_path, &raw.anemometer, &check, follow)?;

    let name = file
        .file_stem()
        .map_or("hms".into(), |s| s.to_string_lossy().into_owned());
    let out_dir = out.unwrap_or_else(|| PathBuf::from("out").join(&name));
    let mut motion = MotionFeed::new(mru, r_mru_deck);
    let unavailable: Vec<String> = if motion.has_heave() {
        Vec::new()
    } else {
        vec!["SHR and heave (and so the landing status, which needs SHR): the MRU record has no heave_m and \
              heave_rate_m_s columns"
            .into()]
    };
    let mut wind = WindFeed::new(wind, frame);
    let mut monitor = HmsMonitor::new(settings, true).with_limit(limit.clone());
    let mut quality = Quality::default();
    let mut tally = Tally::new(&settings, &limit);
    let mut points = PlotPoints::default();
    let csv_file = AtomicFile::new(&out_dir.join("hms.csv"))?;
    let write_err = |e: std::io::Error| crate::io::write_error(csv_file.target(), e);
    let mut csv =
        std::io::BufWriter::new(std::fs::File::create(csv_file.tmp_path()).map_err(write_err)?);
    write_header(&mut csv).map_err(write_err)?;
    let mut recording = HmsRecording::open(
        &out_dir.join("recording.rrd"),
        &name,
        &text,
        &settings,
        connect.as_deref(),
        follow,
    )?;

    // The bow's heading at touchdown turns the helicopter's into its nose's direction off the bow.
    let mut nose_from_bow_deg: Option<f64> = None;
    let (mut next_motion, mut next_wind) = (None, None);
    let (mut motion_done, mut wind_done) = (false, false);
    let mut next_update: Option<f64> = None;
    // The latest sample each record gave the monitor: what staleness is judged by.
    let (mut pushed_motion_t, mut pushed_wind_t) = (None, None);
    crate::interrupt::install();
    loop {
        let (mut motion_pending, mut wind_pending) = (false, false);
        if next_motion.is_none() && !motion_done {
            match motion.next(&mut quality)? {
                None => motion_done = true,
                Some(Err(())) => motion_pending = true,
                Some(Ok(m)) => next_motion = Some(m),
            }
        }
        if next_wind.is_none() && !wind_done {
            let heading = motion.latest_heading_deg;
            match wind.next(&mut quality, &motion.latest_w_deck, heading)? {
                None => wind_done = true,
                Some(Err(())) => wind_pending = true,
                Some(Ok(w)) => next_wind = Some(w),
            }
        }
        let t_m = next_motion
            .as_ref()
            .map(|m: &super::monitor::MotionSample| m.t);
        let t_w = next_wind.as_ref().map(|w: &super::feed::WindAt| w.t);
        let first = t_m
            .unwrap_or(f64::INFINITY)
            .min(t_w.unwrap_or(f64::INFINITY));
        if next_update.is_none() && first.is_finite() {
            next_update = Some((first / update_s).ceil() * update_s);
        }
        let latest = [motion.last_t, wind.last_t]
            .into_iter()
            .flatten()
            .fold(f64::NEG_INFINITY, f64::max);
        if let Some(u) = next_update.filter(|&u| u <= latest) {
            // An update is due once neither record can still bring a sample before it; following, a record
            // silent for longer than the staleness does not hold the other back.
            let past = |t: Option<f64>, done: bool| {
                t.is_some_and(|t| t > u) || done || (t.is_none() && latest - u > STALE_S)
            };
            if past(t_m, motion_done) && past(t_w, wind_done) {
                let row = monitor.update(u);
                let (row, why) = blank_stale(row, pushed_motion_t, pushed_wind_t, &unavailable);
                if let (Some((t_td, heli, _)), None) = (touchdown, nose_from_bow_deg) {
                    if let Some(h) = motion
                        .latest_heading_deg
                        .or(declared_heading)
                        .filter(|_| u >= t_td)
                    {
                        nose_from_bow_deg = Some(wrap180(heli - h));
                    }
                }
                let deck_light = match (
                    touchdown,
                    nose_from_bow_deg,
                    row.wind_mean_2min_kt,
                    row.wind_from_2min_deg,
                ) {
                    (Some((t_td, _, t_off)), Some(nose), Some(v), Some(from))
                        if u >= t_td && u < t_off =>
                    {
                        on_deck(v, wrap180(from - nose))
                    }
                    _ => Light::Off,
                };
                write_row(&mut csv, &row, deck_light, &why).map_err(write_err)?;
                tally.add(&row, deck_light, update_s);
                points.push(&row);
                recording.push(&row, deck_light);
                if follow {
                    outln!("{}", status_line(&row, deck_light));
                }
                next_update = Some(u + update_s);
                continue;
            }
        }
        if crate::interrupt::requested() {
            break;
        }
        // Nothing later than the next update goes in before it.
        let due = next_update.unwrap_or(f64::INFINITY);
        match (t_m.filter(|&a| a <= due), t_w.filter(|&b| b <= due)) {
            (Some(a), b) if b.is_none_or(|b| a <= b) => {
                let m = next_motion.take().expect("there");
                pushed_motion_t = Some(a);
                monitor.push_motion(&m);
            }
            (_, Some(b)) => {
                let w = next_wind.take().expect("there");
                pushed_wind_t = Some(b);
                monitor.push_wind(w.t, w.speed_kt, Some(w.from_bow_deg));
            }
            _ if motion_done && wind_done && next_motion.is_none() && next_wind.is_none() => break,
            _ if motion_pending || wind_pending => {
                std::thread::sleep(std::time::Duration::from_millis(100))
            }
            // Both heads are past an update that is not due only when it is past the data read (`latest`).
            _ => break,
        }
    }
    csv.flush().map_err(write_err)?;
    drop(csv);
    if tally.updates == 0 {
        return Err(check.bad(
            "mru.file, anemometer.file",
            "the records give no update: they do not overlap in time, or hold no good sample"
                .into(),
        ));
    }
    csv_file.commit()?;
    let summary = RecordSummary::new(
        file,
        &settings,
        update_s,
        [z_anemometer, z_deck],
        height_factor,
        touchdown.map(|(t, heading, off)| (t, heading, off, nose_from_bow_deg)),
        tally,
        quality.spans,
        unavailable,
    );
    let json = serde_json::to_vec_pretty(&summary).expect("the summary serialises");
    write_atomic(&out_dir.join("hms_summary.json"), &json)?;
    write_plots(&out_dir.join("plots"), &points, &settings)?;
    recording.close()?;
    Ok(summary)
}

fn wrap180(d: f64) -> f64 {
    (d + 180.0).rem_euclid(360.0) - 180.0
}

/// The row with what a stale record feeds emptied (and so the landing status off), and why it is off.
fn blank_stale(
    mut r: HmsRow,
    motion_t: Option<f64>,
    wind_t: Option<f64>,
    unavailable: &[String],
) -> (HmsRow, String) {
    let mut why = Vec::new();
    let stale = |t: Option<f64>| t.is_none_or(|t| r.t_s - t > STALE_S);
    if stale(motion_t) {
        why.push(format!("no MRU sample for more than {STALE_S} s"));
        (r.mms, r.msi, r.shr_m_s, r.inclination_max_deg) = (None, None, None, None);
        (
            r.roll_stbd_max_deg,
            r.roll_port_max_deg,
            r.pitch_up_max_deg,
            r.pitch_down_max_deg,
        ) = (None, None, None, None);
        (r.heave_max_m, r.heave_peak_trough_m) = (None, None);
        r.landing_status = Light::Off;
    }
    if stale(wind_t) {
        why.push(format!("no anemometer sample for more than {STALE_S} s"));
        (
            r.wsi_pct,
            r.wind_mean_2min_kt,
            r.wind_mean_10min_kt,
            r.gust_10min_kt,
            r.wind_from_2min_deg,
        ) = (None, None, None, None, None);
        r.landing_status = Light::Off;
    }
    if r.landing_status == Light::Off && why.is_empty() {
        if r.msi.is_none() {
            why.push("the motion window is not yet 99 % covered".into());
        }
        if r.wsi_pct.is_none() {
            why.push("the wind window is not yet 95 % covered".into());
        }
        if r.shr_m_s.is_none() {
            why.push(
                unavailable
                    .first()
                    .cloned()
                    .unwrap_or_else(|| "the heave window is not yet 99 % covered".into()),
            );
        }
    }
    (r, why.join("; "))
}

const COLUMNS: &str = "t_s,mms,msi,wsi_pct,shr_m_s,inclination_max_deg,roll_max_deg,pitch_max_deg,\
roll_stbd_max_deg,roll_port_max_deg,pitch_up_max_deg,pitch_down_max_deg,heave_max_m,heave_peak_trough_m,\
wind_mean_2min_kt,wind_mean_10min_kt,gust_10min_kt,wind_from_2min_deg,landing_status,on_deck_status,off_reason";

fn write_header(out: &mut dyn Write) -> std::io::Result<()> {
    writeln!(out, "{COLUMNS}")
}

fn write_row(out: &mut dyn Write, r: &HmsRow, deck: Light, why: &str) -> std::io::Result<()> {
    write!(out, "{}", r.t_s)?;
    for v in [
        r.mms,
        r.msi,
        r.wsi_pct,
        r.shr_m_s,
        r.inclination_max_deg,
        r.roll_max_deg(),
        r.pitch_max_deg(),
        r.roll_stbd_max_deg,
        r.roll_port_max_deg,
        r.pitch_up_max_deg,
        r.pitch_down_max_deg,
        r.heave_max_m,
        r.heave_peak_trough_m,
        r.wind_mean_2min_kt,
        r.wind_mean_10min_kt,
        r.gust_10min_kt,
        r.wind_from_2min_deg,
    ] {
        match v {
            Some(v) => write!(out, ",{v}")?,
            None => write!(out, ",")?,
        }
    }
    // The reason is free text: quoted, its own quotes doubled.
    writeln!(
        out,
        ",{},{},\"{}\"",
        r.landing_status.name(),
        deck.name(),
        why.replace('"', "\"\"")
    )
}

fn status_line(r: &HmsRow, deck: Light) -> String {
    let f = |v: Option<f64>| v.map_or("—".to_string(), |v| format!("{v:.1}"));
    format!(
        "t {:>9.1} s  MSI {:>5}  WSI {:>5} %  SHR {:>4} m/s  landing {:<5}  on deck {}",
        r.t_s,
        f(r.msi),
        f(r.wsi_pct),
        f(r.shr_m_s),
        r.landing_status.name(),
        deck.name()
    )
}
