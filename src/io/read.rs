//! Reading a TOML input file, with errors that name the file, the line and the key.

use crate::error::HarnessError;
use serde::de::DeserializeOwned;
use std::path::Path;

/// Reads and parses a TOML input file; returns the parsed value and the file's text (where keys' lines are looked
/// up for later value errors).
pub(crate) fn read_toml<T: DeserializeOwned>(file: &Path) -> Result<(T, String), HarnessError> {
    let text = read_text(file)?;
    let raw = toml::from_str(&text).map_err(|e| HarnessError::Scenario {
        file: file.to_path_buf(),
        message: helistab_models::toml_lines::describe(&text, &e),
    })?;
    Ok((raw, text))
}

/// An input file's text: UTF-8, a leading byte-order mark dropped (as the TOML, CSV and URDF readers do); bytes that
/// are not UTF-8 are an error naming their line and column.
pub(crate) fn read_text(file: &Path) -> Result<String, HarnessError> {
    let bytes = std::fs::read(file).map_err(|source| HarnessError::Read {
        file: file.to_path_buf(),
        source,
    })?;
    text_of(file, bytes)
}

/// [`read_text`] of bytes read from elsewhere (standard input), reported as `file`.
fn text_of(file: &Path, mut bytes: Vec<u8>) -> Result<String, HarnessError> {
    if bytes.starts_with(b"\xEF\xBB\xBF") {
        bytes.drain(..3);
    }
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let bytes = e.as_bytes();
        let before = String::from_utf8_lossy(&bytes[..at]);
        let (line, column) = helistab_models::toml_lines::line_column(&before, before.len());
        HarnessError::Scenario {
            file: file.to_path_buf(),
            message: format!(
                "line {line}, column {column}: not UTF-8 text (byte 0x{:02x})",
                bytes[at]
            ),
        }
    })
}
