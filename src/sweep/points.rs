//! A sweep's points as scenarios: the base scenario's document with the point's values written at their keys
//! (the rest of the document, its comments and its lines, kept), then parsed and validated as any scenario.

use super::design::{seed_of, Design, Stream};
use super::file::Sweep;
use crate::error::HarnessError;
use crate::scenario::{self, Scenario};
use std::fmt::Write as _;
use std::path::Path;
use toml_edit::{DocumentMut, Item, Table};

/// One point of a sweep.
#[derive(Debug, Clone)]
pub struct Point {
    pub index: usize,
    /// The swept keys and the point's values, in the sweep file's order.
    pub parameters: Vec<(String, toml::Value)>,
    /// The point's scenario document.
    pub text: String,
}

impl Point {
    /// The point's scenario, validated (errors name the sweep file, the point and the parameter).
    pub fn scenario(&self, sweep: &Sweep) -> Result<Scenario, HarnessError> {
        scenario::parse(&sweep.base_file, self.text.clone()).map_err(|e| self.error(sweep, e))
    }

    /// An error of this point's scenario, placed in the sweep file: at the parameter the scenario's error names,
    /// when it is a swept key.
    pub fn error(&self, sweep: &Sweep, source: HarnessError) -> HarnessError {
        let key = match &source {
            HarnessError::ScenarioValue { key, .. } => Some(key.clone()),
            HarnessError::Scenario { message, .. } => Some(message.clone()),
            _ => None,
        };
        let line = key.and_then(|k| {
            sweep
                .parameters
                .iter()
                .find(|p| p.keys().any(|pk| k.contains(&format!("`{pk}`")) || k == pk))
                .and_then(|p| p.line)
        });
        let mut values = String::new();
        for (i, (k, v)) in self.parameters.iter().enumerate() {
            let _ = write!(values, "{}{k} = {v}", if i > 0 { ", " } else { "" });
        }
        HarnessError::SweepPoint {
            file: sweep.file.clone(),
            line,
            index: self.index,
            values,
            source: Box::new(source),
        }
    }
}

/// The keys of the base scenario's own random processes, each reseeded per point in a sampled design: every
/// realisation gets its own turbulence, sea-state phases and lift fluctuation. A grid keeps the base's seeds, so
/// that its points differ by their parameters alone (common random numbers).
fn seed_keys(doc: &DocumentMut) -> Vec<&'static str> {
    let kind = |table: &str| {
        doc.get(table)
            .and_then(|t| t.get("kind"))
            .and_then(Item::as_str)
            .map(str::to_string)
    };
    let mut keys = Vec::new();
    if kind("deck_motion").as_deref() == Some("sea_state") {
        keys.push("deck_motion.seed");
    }
    if kind("wind").as_deref() == Some("turbulent") {
        keys.push("wind.seed");
    }
    if doc
        .get("rotors")
        .and_then(|r| r.get("lift_fluctuation"))
        .is_some()
    {
        keys.push("rotors.lift_fluctuation.seed");
    }
    keys
}

/// Builds point `index` (its document only; [`Point::scenario`] validates it).
pub fn build(sweep: &Sweep, design: &Design, index: usize) -> Result<Point, HarnessError> {
    let mut doc: DocumentMut =
        sweep
            .base_text
            .parse()
            .map_err(|e: toml_edit::TomlError| HarnessError::Scenario {
                file: sweep.base_file.clone(),
                message: e.to_string().trim().replace('\n', " "),
            })?;
    let parameters = design.values(sweep, index);
    let mut point = Point {
        index,
        parameters,
        text: String::new(),
    };
    // A key the base document cannot take (a value where a table is needed), placed in the sweep file.
    let unsettable = |point: &Point, message: String| {
        point.error(
            sweep,
            HarnessError::Scenario {
                file: sweep.base_file.clone(),
                message,
            },
        )
    };
    if sweep.design.is_sampled() {
        for (k, key) in seed_keys(&doc).into_iter().enumerate() {
            if !sweep
                .parameters
                .iter()
                .flat_map(|p| p.keys())
                .any(|k| k == key)
            {
                // TOML integers are signed 64-bit.
                let seed = (seed_of(sweep.seed, index, Stream::ScenarioSeed, k) >> 1) as i64;
                set(&mut doc, key, toml_edit::Value::from(seed))
                    .map_err(|m| unsettable(&point, m))?;
            }
        }
    }
    for (key, v) in &point.parameters {
        let value: toml_edit::Value = v.to_string().parse().expect("a TOML value reads back");
        set(&mut doc, key, value).map_err(|m| unsettable(&point, m))?;
    }
    point.text = doc.to_string();
    Ok(point)
}

/// Every point of the sweep, each validated as a scenario (and its helicopter loaded) before any is run.
pub fn build_all(sweep: &Sweep) -> Result<Vec<Point>, HarnessError> {
    let design = Design::new(sweep);
    let mut points = Vec::with_capacity(sweep.point_count());
    let mut helicopters_checked = std::collections::HashSet::new();
    for index in 0..sweep.point_count() {
        let point = build(sweep, &design, index)?;
        let scenario = point.scenario(sweep)?;
        // A helicopter file (and its parameters) is read once; the fuselage roll is checked for every point.
        let files = (
            scenario.helicopter_urdf.clone(),
            scenario.helicopter_params.clone(),
            scenario.fuselage_roll.to_bits(),
            scenario.oleos,
            scenario.tyres,
        );
        if helicopters_checked.insert(files) {
            scenario.helicopter().map_err(|e| point.error(sweep, e))?;
        }
        points.push(point);
    }
    Ok(points)
}

/// The scenario of `file` with `overrides` written at their dotted keys, as a sweep writes its points' values (the
/// file's comments and line numbers kept, so an error still names its line). Each value is TOML (`"0.6"`,
/// `"[0.0, 0.0, -10.0]"`, `"'roll'"`).
pub fn scenario_with(
    file: &Path,
    overrides: &[(String, String)],
) -> Result<Scenario, HarnessError> {
    let text = crate::io::read_text(file)?;
    if overrides.is_empty() {
        return scenario::parse(file, text);
    }
    let bad = |message: String| HarnessError::Scenario {
        file: file.to_path_buf(),
        message,
    };
    let mut doc: DocumentMut = text
        .parse()
        .map_err(|e: toml_edit::TomlError| bad(e.to_string().trim().replace('\n', " ")))?;
    for (key, v) in overrides {
        let value: toml_edit::Value = v
            .parse()
            .map_err(|_| bad(format!("override `{key}`: `{v}` is not a TOML value")))?;
        set(&mut doc, key, value).map_err(|m| bad(format!("override {m}")))?;
    }
    scenario::parse(file, doc.to_string())
}

/// Writes `value` at the dotted `key`, creating the tables on its way; a key of the scenario schema that the base
/// leaves to its default is added, and a key outside the schema is refused when the point is parsed.
fn set(doc: &mut DocumentMut, key: &str, value: toml_edit::Value) -> Result<(), String> {
    let parts: Vec<&str> = key.split('.').collect();
    let (last, path) = parts.split_last().expect("a dotted key has a part");
    let mut item = doc.as_item_mut();
    for (depth, part) in path.iter().enumerate() {
        let here = parts[..=depth].join(".");
        let table = item.as_table_like_mut().ok_or_else(|| {
            format!(
                "cannot set `{key}`: `{}` is not a table",
                parts[..depth].join(".")
            )
        })?;
        if table.get(part).is_none() {
            table.insert(part, Item::Table(Table::new()));
        }
        item = table.get_mut(part).expect("inserted above");
        if item.as_table_like().is_none() {
            return Err(format!(
                "cannot set `{key}`: `{here}` is a value, not a table"
            ));
        }
    }
    let table = item.as_table_like_mut().expect("checked on the way");
    // `name[k]`: the k-th element of an array the base writes out.
    if let Some((name, k)) = last
        .strip_suffix(']')
        .and_then(|l| l.split_once('['))
        .and_then(|(n, k)| Some((n, k.parse::<usize>().ok()?)))
    {
        let array = table
            .get_mut(name)
            .and_then(Item::as_array_mut)
            .ok_or_else(|| {
                format!("cannot set `{key}`: the base scenario must write the array `{name}` to sweep one of its elements")
            })?;
        let len = array.len();
        let element = array
            .get_mut(k)
            .ok_or_else(|| format!("cannot set `{key}`: `{name}` has {len} elements"))?;
        let decor = element.decor().clone();
        *element = value;
        *element.decor_mut() = decor;
        return Ok(());
    }
    match table.get_mut(last) {
        Some(existing) if existing.is_value() => {
            // Keep the key's place and its comment.
            let decor = existing.as_value().map(|v| v.decor().clone());
            let mut value = value;
            if let Some(d) = decor {
                *value.decor_mut() = d;
            }
            *existing = Item::Value(value);
        }
        Some(_) => {
            return Err(format!(
                "cannot set `{key}`: it is a table in the base scenario"
            ))
        }
        None => {
            table.insert(last, Item::Value(value));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_set_key_keeps_its_line_and_comment_and_new_tables_are_added() {
        let mut doc: DocumentMut = "a = 1 # why\n\n[b]\nc = 2.0\n".parse().unwrap();
        set(&mut doc, "a", 5.into()).unwrap();
        set(&mut doc, "b.c", 4.5.into()).unwrap();
        set(&mut doc, "d.e", true.into()).unwrap();
        let text = doc.to_string();
        assert_eq!(text.lines().next(), Some("a = 5 # why"));
        assert!(text.contains("[b]\nc = 4.5\n"), "{text}");
        let back: toml::Table = toml::from_str(&text).unwrap();
        assert_eq!(back["d"]["e"].as_bool(), Some(true));
        assert!(set(&mut doc, "a.x", 1.into()).is_err());
        assert!(set(&mut doc, "b", 1.into()).is_err());
        let mut doc: DocumentMut = "v = [1.0, 2.0, 3.0]\n".parse().unwrap();
        set(&mut doc, "v[2]", 5.5.into()).unwrap();
        assert_eq!(doc.to_string(), "v = [1.0, 2.0, 5.5]\n");
        assert!(set(&mut doc, "v[3]", 1.into()).is_err());
        assert!(set(&mut doc, "w[0]", 1.into()).is_err());
    }
}
