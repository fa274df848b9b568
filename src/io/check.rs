//! Value checks for the keys of an input file: each failure names the file, the line, the dotted key and the value.

use crate::error::HarnessError;
use nalgebra::Vector3;
use std::path::Path;

pub(crate) struct Check<'a> {
    pub file: &'a Path,
    /// The file's text, where the keys' lines are looked up.
    pub text: &'a str,
}

impl Check<'_> {
    pub fn bad(&self, key: &str, message: String) -> HarnessError {
        HarnessError::ScenarioValue {
            file: self.file.to_path_buf(),
            line: helistab_models::toml_lines::key_line(self.text, key),
            key: key.to_string(),
            message,
        }
    }

    pub fn finite(&self, key: &str, v: f64) -> Result<f64, HarnessError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.bad(key, format!("must be finite (got {v})")))
        }
    }

    pub fn positive(&self, key: &str, v: f64) -> Result<f64, HarnessError> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(self.bad(key, format!("must be a finite number > 0 (got {v})")))
        }
    }

    pub fn non_negative(&self, key: &str, v: f64) -> Result<f64, HarnessError> {
        if v.is_finite() && v >= 0.0 {
            Ok(v)
        } else {
            Err(self.bad(key, format!("must be a finite number ≥ 0 (got {v})")))
        }
    }

    pub fn in_range(&self, key: &str, v: f64, lo: f64, hi: f64) -> Result<f64, HarnessError> {
        if v.is_finite() && (lo..=hi).contains(&v) {
            Ok(v)
        } else {
            Err(self.bad(key, format!("must be in [{lo}, {hi}] (got {v})")))
        }
    }

    /// A point of the deck or the vessel: finite and within 10 km of the deck's reference point (farther, the
    /// deck's accelerations ω²·r overflow the scene).
    pub fn deck_point(&self, key: &str, p: [f64; 3]) -> Result<Vector3<f64>, HarnessError> {
        let v = self.point(key, p)?;
        if v.norm() > 1e4 {
            return Err(self.bad(
                key,
                format!("must be within 10 km of the deck (got {p:?} m)"),
            ));
        }
        Ok(v)
    }

    pub fn point(&self, key: &str, p: [f64; 3]) -> Result<Vector3<f64>, HarnessError> {
        Ok(Vector3::new(
            self.finite(key, p[0])?,
            self.finite(key, p[1])?,
            self.finite(key, p[2])?,
        ))
    }

    /// A file named relative to the scenario.
    pub fn relative(&self, path: &Path) -> std::path::PathBuf {
        self.file.parent().unwrap_or(Path::new(".")).join(path)
    }

    /// The input file `key` names, relative to this one: refused, naming the key, when the path is empty or a
    /// folder (reading it would fail with an error that names the path but not the key).
    pub fn input_file(&self, key: &str, path: &Path) -> Result<std::path::PathBuf, HarnessError> {
        if path.as_os_str().is_empty() {
            return Err(self.bad(key, "is empty: it names a file".into()));
        }
        let full = self.relative(path);
        if full.is_dir() {
            return Err(self.bad(
                key,
                format!("names a folder, not a file ({})", full.display()),
            ));
        }
        Ok(full)
    }
}
