//! Numeric CSV tables (recorded MRU motion, wind records, vessel response tables) with errors that name the file,
//! the line and the column.
//!
//! Rules: the first line is a header of column names; `#` starts a comment line; every requested column must be in
//! the header (others are ignored); every cell of a requested column must be a finite number; the first requested
//! column (time or frequency) must be strictly increasing.

use crate::csv_stream::{CsvStream, Next};
use crate::error::ModelError;
use std::path::Path;

/// The requested columns of a table, in the order asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub columns: Vec<Vec<f64>>,
    /// The optional columns asked for, `None` where the header lacks them.
    pub optional: Vec<Option<Vec<f64>>>,
    /// The file line (1-based) of each data row, for errors about values found later.
    pub lines: Vec<u64>,
    /// The header's file line (1-based), for errors about its columns found later.
    pub header_line: u64,
}

/// Reads `columns` from the CSV file at `path`; the first of them must be strictly increasing. At least
/// `min_rows` data rows are needed.
pub fn read_table(path: &Path, columns: &[&str], min_rows: usize) -> Result<Table, ModelError> {
    read_table_with_optional(path, columns, &[], min_rows)
}

/// As [`read_table`], plus `optional` columns read when the header has them.
pub fn read_table_with_optional(
    path: &Path,
    columns: &[&str],
    optional: &[&str],
    min_rows: usize,
) -> Result<Table, ModelError> {
    let text = std::fs::read_to_string(path).map_err(|source| ModelError::Io {
        file: path.to_path_buf(),
        source,
    })?;
    parse_table(path, &text, columns, optional, min_rows)
}

/// As [`read_table`], from text already read (`path` names it in errors). Read through [`CsvStream`], so a whole
/// table and a streamed record agree on every value and line.
pub fn parse_table(
    path: &Path,
    text: &str,
    required: &[&str],
    optional: &[&str],
    min_rows: usize,
) -> Result<Table, ModelError> {
    let err = |line: u64, column: &str, message: String| ModelError::Csv {
        file: path.to_path_buf(),
        line,
        column: column.to_string(),
        message,
    };
    let mut stream = CsvStream::new(path, text.as_bytes(), required, optional, false)?;
    let names = stream.names().to_vec();
    let present: Vec<bool> = optional.iter().map(|o| stream.has(o)).collect();
    let mut out = vec![Vec::new(); names.len()];
    let mut lines = Vec::new();
    while let Next::Row { line, values } = stream.next_row()? {
        lines.push(line);
        for (k, v) in values.into_iter().enumerate() {
            if !v.is_finite() {
                let got = if v.is_nan() {
                    "NaN or an empty cell".to_string()
                } else {
                    v.to_string()
                };
                return Err(err(line, &names[k], format!("must be finite (got {got})")));
            }
            if k == 0 {
                if let Some(&prev) = out[0].last() {
                    if v <= prev {
                        return Err(err(
                            line,
                            &names[k],
                            format!("must be strictly increasing (got {v} after {prev})"),
                        ));
                    }
                }
            }
            out[k].push(v);
        }
    }
    if out[0].len() < min_rows {
        return Err(err(
            stream.header_line(),
            &names[0],
            format!("needs at least {min_rows} data rows (got {})", out[0].len()),
        ));
    }
    let mut extra = out.split_off(required.len()).into_iter();
    let optional = present
        .iter()
        .map(|&p| if p { extra.next() } else { None })
        .collect();
    Ok(Table {
        columns: out,
        optional,
        lines,
        header_line: stream.header_line(),
    })
}

/// Writes a table with a header (for round trips and generated data); values in Rust's shortest round-trip form.
pub fn write_table(path: &Path, names: &[&str], columns: &[Vec<f64>]) -> Result<(), ModelError> {
    let io = |source| ModelError::Io {
        file: path.to_path_buf(),
        source,
    };
    let mut w = csv::Writer::from_path(path).map_err(|e| match e.into_kind() {
        csv::ErrorKind::Io(source) => io(source),
        other => io(std::io::Error::other(format!("{other:?}"))),
    })?;
    let csv_err = |e: csv::Error| io(std::io::Error::other(e.to_string()));
    w.write_record(names).map_err(csv_err)?;
    let rows = columns.first().map_or(0, Vec::len);
    for r in 0..rows {
        w.write_record(columns.iter().map(|c| c[r].to_string()))
            .map_err(csv_err)?;
    }
    w.flush().map_err(io)
}
