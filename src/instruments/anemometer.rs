//! The anemometer's record, read row by row: speeds in m/s whatever the declared unit, the direction the wind comes
//! from as written (checked against its declared format), times on the reference clock. A row outside what the
//! instrument can read is a [`Fault`] at its line and column.

use super::columns::{channel, headers, is_default, Channel};
use super::declaration::{AnemometerFile, DirectionFormatFile, SpeedUnit};
use super::fault::{Fault, Streamed};
use crate::error::HarnessError;
use crate::io::Check;
use helistab_models::signal::{unwrap_degrees, DirectionFormat};
use helistab_models::{CsvStream, Next};
use std::path::Path;

/// The anemometer's channels, all required.
pub const WIND_CHANNELS: [Channel; 4] = [
    channel("time", "time_s"),
    channel("speed", "speed_m_s"),
    channel("from", "from_deg"),
    channel("w", "w_m_s"),
];

/// One anemometer row.
#[derive(Debug, Clone, Copy)]
pub struct WindSample {
    pub line: u64,
    pub t: f64,
    /// Horizontal speed, m/s; where it comes from, degrees as written (from the bow, > 0 from starboard, or from
    /// north for a true-wind sensor); vertical component, > 0 up, m/s.
    pub speed_m_s: f64,
    pub from_deg: f64,
    pub w_m_s: f64,
}

fn declared(d: Option<DirectionFormatFile>) -> Option<DirectionFormat> {
    d.map(|d| match d {
        DirectionFormatFile::Signed => DirectionFormat::Signed,
        DirectionFormatFile::ZeroTo360 => DirectionFormat::ZeroTo360,
    })
}

pub struct AnemometerStream {
    stream: CsvStream<std::fs::File>,
    /// The file's header of each channel.
    headers: Vec<String>,
    unit_m_s: f64,
    time_offset_s: f64,
    format: Option<DirectionFormat>,
    last_t: Option<f64>,
}

impl AnemometerStream {
    pub(crate) fn open(
        path: &Path,
        file: &AnemometerFile,
        check: &Check,
        follow: bool,
    ) -> Result<Self, HarnessError> {
        let headers = headers(
            &WIND_CHANNELS,
            file.columns.as_ref(),
            "anemometer.columns",
            check,
        )?;
        // helistab's own headers name their unit: knots under them would be read right and written wrong.
        let columns = file.columns.as_ref();
        if matches!(file.speed_unit, SpeedUnit::Knots)
            && (is_default(columns, "speed") || is_default(columns, "w"))
        {
            return Err(check.bad(
                "anemometer.speed_unit",
                "\"knots\" beside the columns speed_m_s and w_m_s, whose names say m/s: name the record's own \
                 columns, [anemometer.columns] speed = \"...\" and w = \"...\""
                    .into(),
            ));
        }
        let names: Vec<&str> = headers.iter().map(String::as_str).collect();
        Ok(AnemometerStream {
            stream: CsvStream::open(path, &names, &[], follow)?,
            headers,
            unit_m_s: file.speed_unit.m_s(),
            time_offset_s: file.time_offset_s,
            format: declared(file.direction_format),
            last_t: None,
        })
    }

    pub fn path(&self) -> &Path {
        self.stream.path()
    }

    /// The next row, converted, or the fault that keeps it out; None at the record's end.
    pub fn next_sample(&mut self) -> Result<Option<Streamed<WindSample>>, HarnessError> {
        let (line, v) = match self.stream.next_row()? {
            Next::Row { line, values } => (line, values),
            Next::Pending => return Ok(Some(Streamed::Pending)),
            Next::End => return Ok(None),
        };
        Ok(Some(match self.sample(line, &v) {
            Ok(s) => {
                self.last_t = Some(s.t);
                Streamed::Sample(s)
            }
            Err(f) => Streamed::Fault(f),
        }))
    }

    fn sample(&self, line: u64, v: &[f64]) -> Result<WindSample, Fault> {
        let fault = |k: usize, message: String| Fault {
            line,
            column: self.headers[k].clone(),
            message,
        };
        if let Some(k) = v.iter().position(|x| x.is_nan()) {
            return Err(fault(k, "must be finite (got NaN or an empty cell)".into()));
        }
        let (speed, w) = (v[1] * self.unit_m_s, v[3] * self.unit_m_s);
        for (k, x, range, what) in [
            (0, v[0], f64::MIN..=f64::MAX, "a time, s"),
            (1, speed, 0.0..=100.0, "a wind speed, m/s, in [0, 100]"),
            (2, v[2], -360.0..=360.0, "a direction, °, in [−360, 360]"),
            (3, w, -50.0..=50.0, "a vertical wind, m/s, in [−50, 50]"),
        ] {
            if !range.contains(&x) {
                return Err(fault(k, format!("must be {what} (got {x})")));
            }
        }
        if let Some(f) = self.format {
            if !f.holds(v[2]) {
                return Err(fault(
                    2,
                    format!(
                        "{}° is not in the declared direction_format = \"{}\"",
                        v[2],
                        f.name()
                    ),
                ));
            }
        }
        let t = super::fault::next_time(v[0], self.time_offset_s, self.last_t, line)?;
        Ok(WindSample {
            line,
            t,
            speed_m_s: speed,
            from_deg: v[2],
            w_m_s: w,
        })
    }
}

/// The anemometer's whole record on the reference clock, speeds in m/s.
pub struct Anemometer {
    pub t: Vec<f64>,
    pub speed_m_s: Vec<f64>,
    /// Where the wind comes from, degrees, unwrapped (from the bow, or from north for a true-wind sensor).
    pub from_deg: Vec<f64>,
    pub w_m_s: Vec<f64>,
    /// The direction format found: `signed`, `0_360`, or `either`.
    pub format: &'static str,
}

/// Reads the whole record; its first fault is an error. An undeclared direction format is told from all the
/// values (see `DirectionFormat::check`).
pub(crate) fn read_anemometer(
    path: &Path,
    file: &AnemometerFile,
    check: &Check,
) -> Result<Anemometer, HarnessError> {
    let mut stream = AnemometerStream::open(path, file, check, false)?;
    let rows = super::fault::collect(path, || stream.next_sample())?;
    if rows.len() < 4 {
        return Err(Fault {
            line: stream.stream.header_line(),
            column: stream.headers[0].clone(),
            message: format!("needs at least 4 data rows (got {})", rows.len()),
        }
        .into_error(path));
    }
    let from: Vec<f64> = rows.iter().map(|r| r.from_deg).collect();
    let format = match DirectionFormat::check(&from, declared(file.direction_format)) {
        Ok(f) => f.map_or("either", DirectionFormat::name),
        Err((i, why)) => {
            return Err(Fault {
                line: rows[i].line,
                column: stream.headers[2].clone(),
                message: format!("{why} (declare anemometer.direction_format)"),
            }
            .into_error(path))
        }
    };
    Ok(Anemometer {
        t: rows.iter().map(|r| r.t).collect(),
        speed_m_s: rows.iter().map(|r| r.speed_m_s).collect(),
        from_deg: unwrap_degrees(&from),
        w_m_s: rows.iter().map(|r| r.w_m_s).collect(),
        format,
    })
}
