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
