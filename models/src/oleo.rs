//! Oleo (shock-strut) parameters per wheel, from a type's parameters file (optional `[oleo.n]`, `[oleo.p]`,
//! `[oleo.s]`). The strut acts along the body z axis: a linear spring–damper with a travel limit.

use crate::error::ModelError;
use serde::Deserialize;
use std::path::Path;

/// One strut.
///
/// | field | unit |
/// |---|---|
/// | `stiffness` | N/m (> 0) |
/// | `damping` | N·s/m (≥ 0) |
/// | `travel` | m, compression from fully extended to the stop (> 0) |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oleo {
    pub stiffness: f64,
    pub damping: f64,
    pub travel: f64,
}

impl Oleo {
    /// Static compression under a load `f` (N), m.
    pub fn static_deflection(&self, f: f64) -> f64 {
        f / self.stiffness
    }
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct OleoFile {
    stiffness_n_per_m: f64,
    damping_n_s_per_m: f64,
    travel_m: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct OleosFile {
    n: OleoFile,
    p: OleoFile,
    s: OleoFile,
}

impl OleosFile {
    /// The three struts N, P, S, validated.
    pub(crate) fn build(&self, path: &Path, text: &str) -> Result<[Oleo; 3], ModelError> {
        let one = |key: &str, o: &OleoFile| -> Result<Oleo, ModelError> {
            let check = |field: &str, v: f64, zero_ok: bool| {
                if v.is_finite() && (v > 0.0 || (zero_ok && v == 0.0)) {
                    Ok(v)
                } else {
                    Err(ModelError::invalid(
                        path,
                        crate::toml_lines::located(text, &format!("oleo.{key}.{field}")),
                        format!("must be {} (got {v})", if zero_ok { "≥ 0" } else { "> 0" }),
                    ))
                }
            };
            Ok(Oleo {
                stiffness: check("stiffness_n_per_m", o.stiffness_n_per_m, false)?,
                damping: check("damping_n_s_per_m", o.damping_n_s_per_m, true)?,
                travel: check("travel_m", o.travel_m, false)?,
            })
        };
        Ok([one("n", &self.n)?, one("p", &self.p)?, one("s", &self.s)?])
    }
}
