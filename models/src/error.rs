//! Model loading errors: each names the file, the element or field, and the offending value.

use std::path::PathBuf;
use thiserror::Error;

#[derive(Debug, Error)]
pub enum ModelError {
    #[error("{}: cannot read: {source}", file.display())]
    Io {
        file: PathBuf,
        source: std::io::Error,
    },
    #[error("{}: malformed URDF: {message}", file.display())]
    Parse { file: PathBuf, message: String },
    /// A TOML file that does not parse or holds an unknown key; the message names the line and the key.
    #[error("{}: {message}", file.display())]
    Toml { file: PathBuf, message: String },
    #[error("{}: line {line}, column `{column}`: {message}", file.display())]
    Csv {
        file: PathBuf,
        line: u64,
        column: String,
        message: String,
    },
    #[error("{}: {element}: {message}", file.display())]
    Invalid {
        file: PathBuf,
        element: String,
        message: String,
    },
}

impl ModelError {
    pub(crate) fn invalid(
        file: &std::path::Path,
        element: impl Into<String>,
        message: impl Into<String>,
    ) -> Self {
        ModelError::Invalid {
            file: file.to_path_buf(),
            element: element.into(),
            message: message.into(),
        }
    }
}
