//! The paper's calibration methods for a type's inputs: CGZ (and CGX, CGY, mass) from a weighing with a deliberate
//! roll (section 5.5, [`cgz`]), and the MPOG lift from collective pitch in hover (section 5.2, [`mpog_lift`]).
//! Pure computations on parsed files; the commands print their results as JSON.

pub mod cgz;
pub mod mpog_lift;

use crate::error::HarnessError;
use serde::de::DeserializeOwned;
use std::path::Path;

/// Reads and parses a TOML input file, errors naming the file, the line and the key.
pub(crate) fn read_toml<T: DeserializeOwned>(file: &Path) -> Result<(T, String), HarnessError> {
    let text = std::fs::read_to_string(file).map_err(|source| HarnessError::Read {
        file: file.to_path_buf(),
        source,
    })?;
    let raw = toml::from_str(&text).map_err(|e| HarnessError::Scenario {
        file: file.to_path_buf(),
        message: helistab_models::toml_lines::describe(&text, &e),
    })?;
    Ok((raw, text))
}
