//! Each instrument's record read as the instrument wrote it, then put into helistab's conventions: loads in newtons
//! once tared and scaled; the MRU's vectors in deck axes (x aft, y starboard, z up) as the apparent gravity g − a,
//! whatever its axes, mounting and linear channel; the anemometer's speeds in m/s and its direction unwrapped. Times
//! are on the loads' clock (each channel's declared offset added). Every cell is bounded by what its instrument can
//! read: past it, an error at its file, line and column.

use super::trial_file::{
    AnemometerFile, DirectionFormatFile, LoadsFile, MruAxes, MruFile, MruLinear,
};
use crate::error::HarnessError;
use crate::io::Check;
use helistab_models::signal::{unwrap_degrees, DirectionFormat};
use helistab_models::DeckAttitude;
use helistab_models::{read_table, read_table_with_optional, Table};
use nalgebra::{UnitQuaternion, Vector3};
use std::path::Path;

/// The wheel loads, their clock the reference.
pub struct Loads {
    pub t: Vec<f64>,
    /// As the cells read, in the file's unit (N, P, S).
    pub raw: [Vec<f64>; 3],
    /// (reading − tare)·scale, N.
    pub newtons: [Vec<f64>; 3],
    pub tare: [f64; 3],
    pub scale: [f64; 3],
}

pub(crate) fn read_loads(
    path: &Path,
    file: &LoadsFile,
    check: &Check,
) -> Result<Loads, HarnessError> {
    let table = read_table(path, &["time_s", "load_N_n", "load_P_n", "load_S_n"], 4)?;
    let tare = file.tare_n.unwrap_or([0.0; 3]);
    let scale = file.scale.unwrap_or([1.0; 3]);
    for k in 0..3 {
        check.in_range(&format!("loads.tare_n[{k}]"), tare[k], -1e7, 1e7)?;
        check.in_range(&format!("loads.scale[{k}]"), scale[k], 1e-3, 1e3)?;
    }
    let raw = [1, 2, 3].map(|k| table.columns[k].clone());
    let newtons = [0, 1, 2].map(|k| raw[k].iter().map(|v| (v - tare[k]) * scale[k]).collect());
    // A wheel carries at most the weight of the heaviest type the URDF check admits (1e6 kg): past it a cell is a
    // fault. A little below zero is a tared cell's noise on an unloaded wheel.
    for (k, name) in ["load_N_n", "load_P_n", "load_S_n"].into_iter().enumerate() {
        let newtons: &Vec<f64> = &newtons[k];
        if let Some(i) = newtons.iter().position(|v| !(-1e4..=1e7).contains(v)) {
            return Err(helistab_models::ModelError::Csv {
                file: path.to_path_buf(),
                line: table.lines[i],
                column: name.to_string(),
                message: format!(
                    "must give a wheel load in [−1e4, 1e7] N once tared and scaled (got {}, which is {} N)",
                    raw[k][i], newtons[i]
                ),
            }
            .into());
        }
    }
    Ok(Loads {
        t: table.columns[0].clone(),
        raw,
        newtons,
        tare,
        scale,
    })
}

/// The MRU's record in deck axes on the loads' clock.
pub struct Mru {
    pub t: Vec<f64>,
    /// The apparent gravity g − a at the MRU, deck axes, m/s².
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

pub const MRU_COLUMNS: [&str; 7] = [
    "time_s", "f_x_m_s2", "f_y_m_s2", "f_z_m_s2", "p_deg_s", "q_deg_s", "r_deg_s",
];
pub const ATTITUDE_COLUMNS: [&str; 3] = ["roll_deg", "pitch_deg", "heading_deg"];

pub(crate) fn read_mru(
    path: &Path,
    file: &MruFile,
    gravity: f64,
    check: &Check,
) -> Result<Mru, HarnessError> {
    let table = read_table_with_optional(path, &MRU_COLUMNS, &ATTITUDE_COLUMNS, 4)?;
    for (k, (name, values)) in MRU_COLUMNS.iter().zip(&table.columns).enumerate().skip(1) {
        let (range, what) = if k <= 3 {
            (-50.0..=50.0, "a linear channel, m/s², in [−50, 50] (5 g)")
        } else {
            (-360.0..=360.0, "an angular rate, °/s, in [−360, 360]")
        };
        bounded(&table, values, path, name, range, what)?;
    }
    for (k, range, what) in [
        (0, -90.0..=90.0, "a roll angle, °, in [−90, 90]"),
        (1, -90.0..=90.0, "a pitch angle, °, in [−90, 90]"),
        (2, -360.0..=360.0, "a heading, °, in [−360, 360]"),
    ] {
        if let Some(values) = &table.optional[k] {
            bounded(&table, values, path, ATTITUDE_COLUMNS[k], range, what)?;
        }
    }
    if table.optional[0].is_some() != table.optional[1].is_some() {
        let (has, lacks) = if table.optional[0].is_some() {
            ("roll_deg", "pitch_deg")
        } else {
            ("pitch_deg", "roll_deg")
        };
        return Err(helistab_models::ModelError::Csv {
            file: path.to_path_buf(),
            line: table.header_line,
            column: lacks.into(),
            message: format!("missing beside {has}: the attitude's gravity needs both"),
        }
        .into());
    }
    let [roll, pitch, yaw] = file.misalignment_deg.unwrap_or([0.0; 3]);
    for (k, v) in [roll, pitch, yaw].into_iter().enumerate() {
        check.in_range(&format!("mru.misalignment_deg[{k}]"), v, -45.0, 45.0)?;
    }
    // The unit's axes turned into the deck's: q_deck_unit, the unit's attitude on the deck.
    let q_deck_unit = DeckAttitude {
        roll: roll.to_radians(),
        pitch: pitch.to_radians(),
        yaw: yaw.to_radians(),
    }
    .to_rotation();
    // Marine axes (x forward, y starboard, z down) to x aft, y starboard, z up: a half turn about y, which maps
    // vectors and angular velocities alike.
    let to_deck = |v: Vector3<f64>| {
        let v = match file.axes {
            MruAxes::XAftYStbdZUp => v,
            MruAxes::XFwdYStbdZDown => Vector3::new(-v.x, v.y, -v.z),
        };
        q_deck_unit * v
    };
    let n = table.columns[0].len();
    let row = |a: usize, j: usize| {
        Vector3::new(
            table.columns[a][j],
            table.columns[a + 1][j],
            table.columns[a + 2][j],
        )
    };
    // The deck's attitude in the level frame from the unit's (yaw from north when there is a heading channel).
    let angle = |k: usize, j: usize| {
        table.optional[k]
            .as_ref()
            .map_or(0.0, |c| c[j].to_radians())
    };
    let q_level_deck = |j: usize| -> UnitQuaternion<f64> {
        let q_level_unit = DeckAttitude {
            roll: angle(0, j),
            pitch: angle(1, j),
            yaw: angle(2, j),
        }
        .to_rotation();
        q_level_unit * q_deck_unit.inverse()
    };
    let heading_deg = table.optional[2].as_ref().map(|_| {
        let bow: Vec<f64> = (0..n)
            .map(|j| {
                DeckAttitude::from_rotation(&q_level_deck(j))
                    .yaw
                    .to_degrees()
            })
            .collect();
        unwrap_degrees(&bow)
    });
    let g_attitude_deck = (table.optional[0].is_some() && table.optional[1].is_some()).then(|| {
        (0..n)
            .map(|j| q_level_deck(j).inverse() * Vector3::new(0.0, 0.0, -gravity))
            .collect::<Vec<_>>()
    });
    let linear: Vec<Vector3<f64>> = (0..n).map(|j| to_deck(row(1, j))).collect();
    let f_deck = match file.linear {
        MruLinear::ApparentGravity => linear,
        MruLinear::Accelerometer => linear.into_iter().map(|v| -v).collect(),
        MruLinear::KinematicAcceleration => {
            let Some(g) = &g_attitude_deck else {
                return Err(check.bad(
                    "mru.linear",
                    format!(
                        "\"kinematic_acceleration\" has gravity taken out, and the record {} has no roll_deg and \
                         pitch_deg columns to put it back from",
                        path.display()
                    ),
                ));
            };
            linear.iter().zip(g).map(|(a, g)| g - a).collect()
        }
    };
    // a_z = −f_z must press the helicopter onto the deck, or ROS divides by nothing.
    if let Some(j) = f_deck.iter().position(|f| !(f.z <= -0.1)) {
        return Err(helistab_models::ModelError::Csv {
            file: path.to_path_buf(),
            line: table.lines[j],
            column: "f_z_m_s2".into(),
            message: format!(
                "read with the declared axes, linear channel and misalignment it gives a deck-normal apparent \
                 gravity of {:.4} m/s²; it must press the helicopter down (below −0.1 m/s² on the deck's z, up)",
                f_deck[j].z
            ),
        }
        .into());
    }
    let t: Vec<f64> = table.columns[0]
        .iter()
        .map(|t| t + file.time_offset_s)
        .collect();
    let w_deck: Vec<Vector3<f64>> = (0..n)
        .map(|j| to_deck(row(4, j)).map(f64::to_radians))
        .collect();
    let alpha_deck = (0..n)
        .map(|j| {
            let (a, b) = (j.saturating_sub(1), (j + 1).min(n - 1));
            (w_deck[b] - w_deck[a]) / (t[b] - t[a])
        })
        .collect();
    Ok(Mru {
        t,
        f_deck,
        w_deck,
        alpha_deck,
        g_attitude_deck,
        heading_deg,
        gravity_from_attitude: file.linear == MruLinear::KinematicAcceleration,
    })
}

/// The anemometer's record on the loads' clock, speeds in m/s.
pub struct Anemometer {
    pub t: Vec<f64>,
    pub speed_m_s: Vec<f64>,
    /// Where the wind comes from, degrees, unwrapped (from the bow, or from north for a true-wind sensor).
    pub from_deg: Vec<f64>,
    pub w_m_s: Vec<f64>,
    /// The direction format found: `signed`, `0_360`, or `either`.
    pub format: &'static str,
}

pub fn read_anemometer(path: &Path, file: &AnemometerFile) -> Result<Anemometer, HarnessError> {
    let mut wind = read_table(path, &["time_s", "speed_m_s", "from_deg", "w_m_s"], 4)?;
    let unit = file.speed_unit.m_s();
    for k in [1, 3] {
        wind.columns[k].iter_mut().for_each(|v| *v *= unit);
    }
    for (k, range, what) in [
        (1, 0.0..=100.0, "a wind speed, m/s, in [0, 100]"),
        (2, -360.0..=360.0, "a direction, °, in [−360, 360]"),
        (3, -50.0..=50.0, "a vertical wind, m/s, in [−50, 50]"),
    ] {
        let name = ["time_s", "speed_m_s", "from_deg", "w_m_s"][k];
        bounded(&wind, &wind.columns[k], path, name, range, what)?;
    }
    let format = direction_format(&wind, path, file.direction_format)?;
    Ok(Anemometer {
        t: wind.columns[0]
            .iter()
            .map(|t| t + file.time_offset_s)
            .collect(),
        from_deg: unwrap_degrees(&wind.columns[2]),
        speed_m_s: std::mem::take(&mut wind.columns[1]),
        w_m_s: std::mem::take(&mut wind.columns[3]),
        format,
    })
}

/// The first of `values` (a column of `table`, read from `path`, maybe converted) outside `range`, as an error at
/// its line and column `name`.
fn bounded(
    table: &Table,
    values: &[f64],
    path: &Path,
    name: &str,
    range: std::ops::RangeInclusive<f64>,
    what: &str,
) -> Result<(), HarnessError> {
    match values.iter().position(|v| !range.contains(v)) {
        None => Ok(()),
        Some(i) => Err(helistab_models::ModelError::Csv {
            file: path.to_path_buf(),
            line: table.lines[i],
            column: name.to_string(),
            message: format!("must be {what} (got {})", values[i]),
        }
        .into()),
    }
}

/// The anemometer's direction format: the declared one, every value checked against it, or the one its values
/// show; an error at the first value that breaks it.
fn direction_format(
    wind: &Table,
    path: &Path,
    declared: Option<DirectionFormatFile>,
) -> Result<&'static str, HarnessError> {
    let declared = declared.map(|d| match d {
        DirectionFormatFile::Signed => DirectionFormat::Signed,
        DirectionFormatFile::ZeroTo360 => DirectionFormat::ZeroTo360,
    });
    match DirectionFormat::check(&wind.columns[2], declared) {
        Ok(f) => Ok(f.map_or("either", DirectionFormat::name)),
        Err((i, why)) => Err(helistab_models::ModelError::Csv {
            file: path.to_path_buf(),
            line: wind.lines[i],
            column: "from_deg".into(),
            message: if declared.is_some() {
                why
            } else {
                format!("{why} (declare anemometer.direction_format)")
            },
        }
        .into()),
    }
}
