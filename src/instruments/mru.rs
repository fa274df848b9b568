//! The motion reference unit's record, read row by row and put into helistab's conventions: its vectors in deck axes
//! (x aft, y starboard, z up) as the specific force g − a, whatever its axes, mounting and linear channel; its
//! attitude as the deck's in the level frame; heave positive up. Times are on the reference clock (the declared
//! offset added). A row outside what the instrument can read is a [`Fault`] at its line and column: `trial` stops at
//! it, `hms` marks the span it leaves uncovered.

use super::columns::{channel, headers, Channel};
use super::declaration::{HeaveSense, MruAxes, MruFile, MruLinear, RotationOrder};
use super::fault::{Fault, Streamed};
use crate::error::HarnessError;
use crate::io::Check;
use helistab_models::signal::unwrap_degrees;
use helistab_models::{CsvStream, DeckAttitude, Next};
use nalgebra::{UnitQuaternion, Vector3};
use std::path::Path;

/// The MRU's channels: the first 7 required, the attitude's and the heave's optional.
pub const MRU_CHANNELS: [Channel; 12] = [
    channel("time", "time_s"),
    channel("f_x", "f_x_m_s2"),
    channel("f_y", "f_y_m_s2"),
    channel("f_z", "f_z_m_s2"),
    channel("p", "p_deg_s"),
    channel("q", "q_deg_s"),
    channel("r", "r_deg_s"),
    channel("roll", "roll_deg"),
    channel("pitch", "pitch_deg"),
    channel("heading", "heading_deg"),
    channel("heave", "heave_m"),
    channel("heave_rate", "heave_rate_m_s"),
];
const REQUIRED: usize = 7;

/// One MRU row in helistab's conventions.
#[derive(Debug, Clone, Copy)]
pub struct MruSample {
    pub line: u64,
    pub t: f64,
    /// The specific force g − a at the MRU, deck axes, m/s².
    pub f_deck: Vector3<f64>,
    /// The deck's angular velocity, deck axes, rad/s.
    pub w_deck: Vector3<f64>,
    /// The deck's attitude in the level frame (yaw from north with a heading channel, else 0), with roll and pitch
    /// channels.
    pub q_level_deck: Option<UnitQuaternion<f64>>,
    /// The bow's true heading, degrees clockwise from north, as the row gives it (not unwrapped).
    pub heading_deg: Option<f64>,
    /// Heave of the MRU, up, m, and its rate, m/s, with those channels.
    pub heave_m: Option<f64>,
    pub heave_rate_m_s: Option<f64>,
}

/// The declared conventions, checked once.
struct Convention {
    axes: MruAxes,
    linear: MruLinear,
    order: RotationOrder,
    /// The unit's attitude on the deck (its misalignment).
    q_deck_unit: UnitQuaternion<f64>,
    gravity: f64,
    time_offset_s: f64,
    heave_sign: f64,
}

impl Convention {
    /// A vector in the unit's axes turned into the deck's.
    fn to_deck(&self, v: Vector3<f64>) -> Vector3<f64> {
        self.q_deck_unit * self.axes.to_deck(v)
    }
}

/// The bounds of what an MRU reads, per channel of [`MRU_CHANNELS`].
fn bounds(channel: &str) -> (std::ops::RangeInclusive<f64>, &'static str) {
    match channel {
        "f_x" | "f_y" | "f_z" => (-50.0..=50.0, "a linear channel, m/s², in [−50, 50] (5 g)"),
        "p" | "q" | "r" => (-360.0..=360.0, "an angular rate, °/s, in [−360, 360]"),
        "roll" => (-90.0..=90.0, "a roll angle, °, in [−90, 90]"),
        "pitch" => (-90.0..=90.0, "a pitch angle, °, in [−90, 90]"),
        "heading" => (-360.0..=360.0, "a heading, °, in [−360, 360]"),
        "heave" => (-50.0..=50.0, "a heave, m, in [−50, 50]"),
        "heave_rate" => (-20.0..=20.0, "a heave rate, m/s, in [−20, 20]"),
        _ => (f64::NEG_INFINITY..=f64::INFINITY, "a time, s"),
    }
}

/// The MRU's record, streamed.
pub struct MruStream {
    stream: CsvStream<std::fs::File>,
    /// The channel of each column read, in the order of the stream's names.
    channels: Vec<&'static str>,
    conv: Convention,
    /// Where each optional channel sits in a row's values.
    roll: Option<usize>,
    pitch: Option<usize>,
    heading: Option<usize>,
    heave: Option<usize>,
    heave_rate: Option<usize>,
    last_t: Option<f64>,
    last_values: Vec<f64>,
}

impl MruStream {
    /// Opens the record at `path` as `file` declares it; `follow` waits for rows still being written. An error when
    /// the header or the declaration cannot give a deck motion at all.
    pub(crate) fn open(
        path: &Path,
        file: &MruFile,
        gravity: f64,
        check: &Check,
        follow: bool,
    ) -> Result<Self, HarnessError> {
        let headers = headers(&MRU_CHANNELS, file.columns.as_ref(), "mru.columns", check)?;
        let names: Vec<&str> = headers.iter().map(String::as_str).collect();
        let stream = CsvStream::open(path, &names[..REQUIRED], &names[REQUIRED..], follow)?;
        let channels: Vec<&'static str> = stream
            .names()
            .iter()
            .map(|n| MRU_CHANNELS[headers.iter().position(|h| h == n).expect("read")].name)
            .collect();
        let at = |name: &str| channels.iter().position(|&c| c == name);
        let header = |name: &str| {
            headers[MRU_CHANNELS
                .iter()
                .position(|c| c.name == name)
                .expect("a channel")]
            .clone()
        };
        let (roll, pitch) = (at("roll"), at("pitch"));
        if roll.is_some() != pitch.is_some() {
            let (has, lacks) = if roll.is_some() {
                (header("roll"), header("pitch"))
            } else {
                (header("pitch"), header("roll"))
            };
            return Err(helistab_models::ModelError::Csv {
                file: path.to_path_buf(),
                line: stream.header_line(),
                column: lacks,
                message: format!("missing beside {has}: the attitude's gravity needs both"),
            }
            .into());
        }
        let [r, p, y] = file.misalignment_deg.unwrap_or([0.0; 3]);
        for (k, v) in [r, p, y].into_iter().enumerate() {
            check.in_range(&format!("mru.misalignment_deg[{k}]"), v, -45.0, 45.0)?;
        }
        if file.linear == MruLinear::KinematicAcceleration && roll.is_none() {
            return Err(check.bad(
                "mru.linear",
                format!(
                    "\"kinematic_acceleration\" has gravity taken out, and the record {} has no {} and {} \
                     columns to put it back from",
                    path.display(),
                    header("roll"),
                    header("pitch")
                ),
            ));
        }
        let conv = Convention {
            axes: file.axes,
            linear: file.linear,
            order: file.rotation_order,
            q_deck_unit: file.rotation_order.rotation(DeckAttitude {
                roll: r.to_radians(),
                pitch: p.to_radians(),
                yaw: y.to_radians(),
            }),
            gravity,
            time_offset_s: file.time_offset_s,
            heave_sign: match file.heave_positive {
                HeaveSense::Up => 1.0,
                HeaveSense::Down => -1.0,
            },
        };
        Ok(MruStream {
            roll,
            pitch,
            heading: at("heading"),
            heave: at("heave"),
            heave_rate: at("heave_rate"),
            stream,
            channels,
            conv,
            last_t: None,
            last_values: Vec::new(),
        })
    }

    pub fn has_attitude(&self) -> bool {
        self.roll.is_some()
    }

    pub fn has_heading(&self) -> bool {
        self.heading.is_some()
    }

    /// Whether the record has `channel` (a name of [`MRU_CHANNELS`]).
    pub fn has(&self, channel: &str) -> bool {
        self.channels.contains(&channel)
    }

    pub fn path(&self) -> &Path {
        self.stream.path()
    }

    pub fn header_line(&self) -> u64 {
        self.stream.header_line()
    }

    /// The columns read, in the order of [`Self::last_values`].
    pub fn names(&self) -> &[String] {
        self.stream.names()
    }

    /// The latest row's values as written.
    pub fn last_values(&self) -> &[f64] {
        &self.last_values
    }

    /// The next row, converted, or the fault that keeps it out; None at the record's end.
    pub fn next_sample(&mut self) -> Result<Option<Streamed<MruSample>>, HarnessError> {
        let (line, values) = match self.stream.next_row()? {
            Next::Row { line, values } => (line, values),
            Next::Pending => return Ok(Some(Streamed::Pending)),
            Next::End => return Ok(None),
        };
        Ok(Some(match self.sample(line, &values) {
            Ok(s) => {
                self.last_t = Some(s.t);
                self.last_values = values;
                Streamed::Sample(s)
            }
            Err(f) => Streamed::Fault(f),
        }))
    }

    fn sample(&self, line: u64, v: &[f64]) -> Result<MruSample, Fault> {
        let fault = |k: usize, message: String| Fault {
            line,
            column: self.stream.names()[k].clone(),
            message,
        };
        for (k, &x) in v.iter().enumerate() {
            let (range, what) = bounds(self.channels[k]);
            if x.is_nan() {
                return Err(fault(k, "must be finite (got NaN or an empty cell)".into()));
            }
            if !range.contains(&x) || !x.is_finite() {
                return Err(fault(k, format!("must be {what} (got {x})")));
            }
        }
        let t = super::fault::next_time(v[0], self.conv.time_offset_s, self.last_t, line)?;
        let c = &self.conv;
        let angle = |k: Option<usize>| k.map_or(0.0, |k| v[k].to_radians());
        let q_level_deck = self.roll.map(|_| {
            let q_level_unit = c.order.rotation(DeckAttitude {
                roll: angle(self.roll),
                pitch: angle(self.pitch),
                yaw: angle(self.heading),
            });
            q_level_unit * c.q_deck_unit.inverse()
        });
        let heading_deg = self.heading.map(|_| {
            let q = q_level_deck.expect("a heading channel comes with roll and pitch");
            DeckAttitude::from_rotation(&q).yaw.to_degrees()
        });
        let linear = c.to_deck(Vector3::new(v[1], v[2], v[3]));
        let f_deck = match c.linear {
            MruLinear::ApparentGravity => linear,
            MruLinear::Accelerometer => -linear,
            MruLinear::KinematicAcceleration => {
                let q = q_level_deck.expect("checked at open: the attitude is there");
                q.inverse() * Vector3::new(0.0, 0.0, -c.gravity) - linear
            }
        };
        // a_z = −f_z must press the helicopter onto the deck, or ROS divides by nothing.
        if !(f_deck.z <= -0.1) {
            return Err(fault(
                3,
                format!(
                    "read with the declared axes, linear channel and misalignment it gives a deck-normal apparent \
                     gravity of {:.4} m/s²; it must press the helicopter down (below −0.1 m/s² on the deck's z, up)",
                    f_deck.z
                ),
            ));
        }
        Ok(MruSample {
            line,
            t,
            f_deck,
            w_deck: c
                .to_deck(Vector3::new(v[4], v[5], v[6]))
                .map(f64::to_radians),
            q_level_deck,
            heading_deg,
            heave_m: self.heave.map(|k| c.heave_sign * v[k]),
            heave_rate_m_s: self.heave_rate.map(|k| c.heave_sign * v[k]),
        })
    }
}

/// The MRU's whole record in deck axes, for an analysis that interpolates it (a trial).
pub struct Mru {
    pub t: Vec<f64>,
    /// The specific force g − a at the MRU, deck axes, m/s².
    pub f_deck: Vec<Vector3<f64>>,
    /// The deck's angular velocity, deck axes, rad/s, and its angular acceleration (central differences of the
    /// rate samples), rad/s².
    pub w_deck: Vec<Vector3<f64>>,
    pub alpha_deck: Vec<Vector3<f64>>,
    /// Gravity in deck axes from the attitude channels, m/s², when the record has `roll_deg` and `pitch_deg`.
    pub g_attitude_deck: Option<Vec<Vector3<f64>>>,
    /// The bow's true heading, degrees clockwise from north, unwrapped, when the record has `heading_deg`.
    pub heading_deg: Option<Vec<f64>>,
    /// Whether `f_deck` took its gravity from the attitude (a kinematic-acceleration channel): then the two
    /// cannot check each other.
    pub gravity_from_attitude: bool,
}

/// Reads the whole record; its first fault is an error.
pub(crate) fn read_mru(
    path: &Path,
    file: &MruFile,
    gravity: f64,
    check: &Check,
) -> Result<Mru, HarnessError> {
    let mut stream = MruStream::open(path, file, gravity, check, false)?;
    let samples = super::fault::collect(path, || stream.next_sample())?;
    if samples.len() < 4 {
        return Err(helistab_models::ModelError::Csv {
            file: path.to_path_buf(),
            line: stream.header_line(),
            column: stream.names()[0].clone(),
            message: format!("needs at least 4 data rows (got {})", samples.len()),
        }
        .into());
    }
    let t: Vec<f64> = samples.iter().map(|s| s.t).collect();
    let w_deck: Vec<Vector3<f64>> = samples.iter().map(|s| s.w_deck).collect();
    let n = t.len();
    let alpha_deck = (0..n)
        .map(|j| {
            let (a, b) = (j.saturating_sub(1), (j + 1).min(n - 1));
            (w_deck[b] - w_deck[a]) / (t[b] - t[a])
        })
        .collect();
    let g_attitude_deck = stream.has_attitude().then(|| {
        samples
            .iter()
            .map(|s| {
                s.q_level_deck.expect("every row has it").inverse()
                    * Vector3::new(0.0, 0.0, -gravity)
            })
            .collect()
    });
    let heading_deg = stream.has_heading().then(|| {
        unwrap_degrees(
            &samples
                .iter()
                .map(|s| s.heading_deg.expect("every row has it"))
                .collect::<Vec<_>>(),
        )
    });
    Ok(Mru {
        t,
        f_deck: samples.iter().map(|s| s.f_deck).collect(),
        w_deck,
        alpha_deck,
        g_attitude_deck,
        heading_deg,
        gravity_from_attitude: file.linear == MruLinear::KinematicAcceleration,
    })
}
