//! A row an instrument's reader keeps out of the record, and what a stream holds next.

use crate::error::HarnessError;
use std::path::Path;

/// Why a row cannot be a sample: a missing cell, a value the instrument cannot read, a clock that goes back.
#[derive(Debug, Clone, PartialEq)]
pub struct Fault {
    pub line: u64,
    pub column: String,
    pub message: String,
}

impl Fault {
    /// The fault as an input error in `path`, for an analysis that needs every row.
    pub fn into_error(self, path: &Path) -> HarnessError {
        helistab_models::ModelError::Csv {
            file: path.to_path_buf(),
            line: self.line,
            column: self.column,
            message: self.message,
        }
        .into()
    }
}

/// A row's time `written` (its file's clock) on the reference clock (`offset_s` added), or the fault of a clock
/// that does not move on from the last good row's `prev` (reference clock).
pub(crate) fn next_time(
    written: f64,
    offset_s: f64,
    prev: Option<f64>,
    line: u64,
) -> Result<f64, Fault> {
    let t = written + offset_s;
    match prev {
        Some(prev) if t <= prev => Err(Fault {
            line,
            column: "time_s".into(),
            message: format!(
                "must be strictly increasing (got {written} after {})",
                prev - offset_s
            ),
        }),
        _ => Ok(t),
    }
}

/// A streamed record's next item.
#[derive(Debug, Clone)]
pub enum Streamed<T> {
    Sample(T),
    Fault(Fault),
    /// Following a record still being written: nothing new yet.
    Pending,
}

/// Every sample of a record read to its end; the first fault is an error.
pub(crate) fn collect<T>(
    path: &Path,
    mut next: impl FnMut() -> Result<Option<Streamed<T>>, HarnessError>,
) -> Result<Vec<T>, HarnessError> {
    let mut out = Vec::new();
    while let Some(item) = next()? {
        match item {
            Streamed::Sample(s) => out.push(s),
            Streamed::Fault(f) => return Err(f.into_error(path)),
            Streamed::Pending => unreachable!("a record read to its end is not followed"),
        }
    }
    Ok(out)
}
