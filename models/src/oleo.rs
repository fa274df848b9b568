//! The undercarriage's parameters per wheel, from a type's parameters file: the oleo (shock-strut) of each wheel
//! (optional `[oleo.n]`, `[oleo.p]`, `[oleo.s]`) and its tyre (optional `[tyre.n]`, `[tyre.p]`, `[tyre.s]`).
//! A strut acts along the body z axis: a linear spring–damper with a travel limit. A tyre is
//! [`helistab_analytic::Tyre`]: spring–dampers normal to the deck and in its plane.

use crate::error::ModelError;
use helistab_analytic::Tyre;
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
pub(crate) struct TyreFile {
    vertical_stiffness_n_per_m: f64,
    vertical_damping_n_s_per_m: f64,
    lateral_stiffness_n_per_m: f64,
    lateral_damping_n_s_per_m: f64,
}

/// A table per wheel: `[<table>.n]`, `[<table>.p]`, `[<table>.s]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct PerWheel<T> {
    n: T,
    p: T,
    s: T,
}

/// Checks one field `<table>.<wheel>.<field>`: finite and > 0 (or ≥ 0 when `zero_ok`), else an error at its line.
fn checked(path: &Path, text: &str, key: String, v: f64, zero_ok: bool) -> Result<f64, ModelError> {
    if v.is_finite() && (v > 0.0 || (zero_ok && v == 0.0)) {
        Ok(v)
    } else {
        Err(ModelError::invalid(
            path,
            crate::toml_lines::located(text, &key),
            format!("must be {} (got {v})", if zero_ok { "≥ 0" } else { "> 0" }),
        ))
    }
}

impl<T> PerWheel<T> {
    /// The three wheels N, P, S, each built by `one(wheel key, its table, field checker)`.
    fn build<U>(
        &self,
        mut one: impl FnMut(
            &T,
            &dyn Fn(&str, f64, bool) -> Result<f64, ModelError>,
        ) -> Result<U, ModelError>,
        table: &str,
        path: &Path,
        text: &str,
    ) -> Result<[U; 3], ModelError> {
        let mut each = |key: &str, t: &T| {
            let check = |field: &str, v: f64, zero_ok: bool| {
                checked(path, text, format!("{table}.{key}.{field}"), v, zero_ok)
            };
            one(t, &check)
        };
        Ok([
            each("n", &self.n)?,
            each("p", &self.p)?,
            each("s", &self.s)?,
        ])
    }
}

impl PerWheel<OleoFile> {
    /// The three struts N, P, S, validated.
    pub(crate) fn oleos(&self, path: &Path, text: &str) -> Result<[Oleo; 3], ModelError> {
        self.build(
            |o, check| {
                Ok(Oleo {
                    stiffness: check("stiffness_n_per_m", o.stiffness_n_per_m, false)?,
                    damping: check("damping_n_s_per_m", o.damping_n_s_per_m, true)?,
                    travel: check("travel_m", o.travel_m, false)?,
                })
            },
            "oleo",
            path,
            text,
        )
    }
}

impl PerWheel<TyreFile> {
    /// The three tyres N, P, S, validated.
    pub(crate) fn tyres(&self, path: &Path, text: &str) -> Result<[Tyre; 3], ModelError> {
        self.build(
            |t, check| {
                Ok(Tyre {
                    vertical_stiffness: check(
                        "vertical_stiffness_n_per_m",
                        t.vertical_stiffness_n_per_m,
                        false,
                    )?,
                    vertical_damping: check(
                        "vertical_damping_n_s_per_m",
                        t.vertical_damping_n_s_per_m,
                        true,
                    )?,
                    lateral_stiffness: check(
                        "lateral_stiffness_n_per_m",
                        t.lateral_stiffness_n_per_m,
                        false,
                    )?,
                    lateral_damping: check(
                        "lateral_damping_n_s_per_m",
                        t.lateral_damping_n_s_per_m,
                        true,
                    )?,
                })
            },
            "tyre",
            path,
            text,
        )
    }
}
