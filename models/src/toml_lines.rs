//! Where a key stands in a TOML text, so that every error about an input file names its line and its key.
//!
//! The toml parser's own span is not always the offending key's: for a field unknown to an internally tagged table
//! (`kind = "…"`) it covers the whole table, and a value check made after parsing has no span at all. Both are
//! located here in the document's spanned tree (`toml::de::DeTable`), by key.

use std::ops::Range;
use toml::de::{DeTable, DeValue};

/// One key of the document: its dotted path (`deck_motion.yaw_drift.rate_deg_s`, an array's element as
/// `harmonics[2]`), where the key is written, and where its value is.
struct Entry {
    path: String,
    key: Range<usize>,
    value: Range<usize>,
}

fn walk(table: &DeTable<'_>, prefix: &str, out: &mut Vec<Entry>) {
    for (k, v) in table.iter() {
        let path = if prefix.is_empty() {
            k.get_ref().to_string()
        } else {
            format!("{prefix}.{}", k.get_ref())
        };
        out.push(Entry {
            path: path.clone(),
            key: k.span(),
            value: v.span(),
        });
        walk_value(v.get_ref(), &path, out);
    }
}

fn walk_value(v: &DeValue<'_>, path: &str, out: &mut Vec<Entry>) {
    match v {
        DeValue::Table(t) => walk(t, path, out),
        DeValue::Array(items) => {
            for (i, item) in items.iter().enumerate() {
                let element = format!("{path}[{i}]");
                out.push(Entry {
                    path: element.clone(),
                    key: item.span(),
                    value: item.span(),
                });
                walk_value(item.get_ref(), &element, out);
            }
        }
        _ => {}
    }
}

/// Every key of `text`, or none when it does not parse.
fn entries(text: &str) -> Vec<Entry> {
    let mut out = Vec::new();
    if let Ok(root) = DeTable::parse(text) {
        walk(root.get_ref(), "", &mut out);
    }
    out
}

/// The 1-based line and column of byte `at` of `text`.
pub fn line_column(text: &str, at: usize) -> (usize, usize) {
    let before = &text[..floor_char_boundary(text, at)];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, before[line_start..].chars().count() + 1)
}

fn floor_char_boundary(text: &str, at: usize) -> usize {
    let mut i = at.min(text.len());
    while !text.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// The line on which key `dotted` is written (`a.b[2].c`), if it is in the file (a key left to its default is
/// not).
pub fn key_line(text: &str, dotted: &str) -> Option<usize> {
    entries(text)
        .into_iter()
        .find(|e| e.path == dotted)
        .map(|e| line_column(text, e.key.start).0)
}

/// `line L: key `K`` where `key` is written in `text`, `key `K`` where it is not (left to its default): how a
/// value check names the key it rejects.
pub fn located(text: &str, key: &str) -> String {
    match key_line(text, key) {
        Some(line) => format!("line {line}: key `{key}`"),
        None => format!("key `{key}`"),
    }
}

/// `line L, column C: key `K`: message` for a toml parse or deserialisation error, one line; the key is the
/// dotted path of the offending key. A missing field names the table that lacks it (and the line of the table's
/// first key or header), a syntax error its line and column.
pub fn describe(text: &str, e: &toml::de::Error) -> String {
    describe_at(text, e.message(), e.span())
}

/// [`describe`] of a message and the span the parser gave it.
fn describe_at(text: &str, message: &str, span: Option<Range<usize>>) -> String {
    let message = message.trim().replace('\n', " ");
    let Some(span) = span else { return message };
    let all = entries(text);
    let at = |r: &Range<usize>| line_column(text, r.start);
    if message.starts_with("missing field") {
        // The span covers the table that lacks the key; for the top level it is empty (0..0).
        let table = all
            .iter()
            .filter(|_| !span.is_empty())
            .filter(|e| e.value.start <= span.start && span.end <= e.value.end)
            .min_by_key(|e| (e.value.len(), std::cmp::Reverse(e.path.len())));
        return match table {
            Some(t) => format!("line {}: table [{}]: {message}", at(&t.key).0, t.path),
            None => format!("top level: {message}"),
        };
    }
    if let Some(name) = message
        .strip_prefix("unknown field `")
        .and_then(|m| m.split('`').next())
    {
        // The offending key itself, which the span may only point towards (an internally tagged table's
        // header): the first key of that name in the innermost entry at the span's start, or that entry.
        // Of several keys of that name, the one whose neighbours are all fields the message expects.
        let within = innermost(&all, span.start).map(|e| e.path.as_str());
        let expected: Vec<&str> = message.split('`').skip(3).step_by(2).collect();
        let parent = |p: &str| p.rsplit_once('.').map_or("", |(a, _)| a).to_string();
        let fits = |e: &Entry| {
            let p = parent(&e.path);
            all.iter()
                .filter(|o| o.path != e.path && parent(&o.path) == p && !o.path.ends_with(']'))
                .all(|o| {
                    let k = o.path.rsplit('.').next().unwrap_or("");
                    k == "kind" || expected.contains(&k)
                })
        };
        let candidates: Vec<&Entry> = all
            .iter()
            .filter(|e| e.path.rsplit('.').next() == Some(name))
            .filter(|e| {
                within.is_none_or(|w| {
                    e.path == w || e.path.strip_prefix(w).is_some_and(|r| r.starts_with('.'))
                })
            })
            .collect();
        let key = candidates
            .iter()
            .find(|e| fits(e))
            .or(candidates.first())
            .copied();
        if let Some(k) = key {
            let (line, column) = at(&k.key);
            return format!("line {line}, column {column}: key `{}`: {message}", k.path);
        }
    }
    let (line, column) = line_column(text, span.start);
    match innermost(&all, span.start) {
        Some(k) => format!("line {line}, column {column}: key `{}`: {message}", k.path),
        None => format!("line {line}, column {column}: {message}"),
    }
}

/// The innermost key whose key or value holds byte `at`.
fn innermost(all: &[Entry], at: usize) -> Option<&Entry> {
    // An array's element and the array share a span when it is the first: the element is the inner one.
    all.iter()
        .filter(|e| e.key.contains(&at) || e.value.contains(&at))
        .min_by_key(|e| (e.value.len(), std::cmp::Reverse(e.path.len())))
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "mu = 0.6\n\n[deck_motion]\nkind = \"harmonic\"\nperiod_s = 8.0\nyaw_drift = { start_s = 1.0, rate_deg_s = 2.0 }\n\n[[rotors.control_schedule]]\nt_s = 0.0\n\n[[rotors.control_schedule]]\nt_s = 5.0\n";

    #[test]
    fn keys_are_found_by_their_dotted_path() {
        assert_eq!(key_line(TEXT, "mu"), Some(1));
        assert_eq!(key_line(TEXT, "deck_motion.period_s"), Some(5));
        assert_eq!(key_line(TEXT, "deck_motion.yaw_drift.rate_deg_s"), Some(6));
        assert_eq!(key_line(TEXT, "rotors.control_schedule[1].t_s"), Some(12));
        assert_eq!(key_line(TEXT, "deck_motion.hold_s"), None);
    }

    fn error_of<T: serde::de::DeserializeOwned + std::fmt::Debug>(text: &str) -> String {
        describe(text, &toml::from_str::<T>(text).unwrap_err())
    }

    #[derive(Debug, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Drift {
        start_s: f64,
        rate_deg_s: f64,
    }

    #[derive(Debug, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Doc {
        drag: std::collections::BTreeMap<String, f64>,
        rotor: std::collections::BTreeMap<String, f64>,
    }

    #[test]
    fn a_missing_top_level_key_is_not_blamed_on_the_first_table() {
        let e = error_of::<Doc>("[drag]\na = 1.0\n");
        assert_eq!(e, "top level: missing field `rotor`");
    }

    #[derive(Debug, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Hover {
        hover: Vec<Drift>,
    }

    #[test]
    fn the_first_element_of_an_array_of_tables_is_named_with_its_index() {
        let e = error_of::<Hover>(
            "[[hover]]\nstart_s = 1.0\n[[hover]]\nstart_s = 2.0\nrate_deg_s = 1.0\n",
        );
        assert!(
            e.contains("table [hover[0]]") && e.contains("missing field `rate_deg_s`"),
            "{e}"
        );
    }

    /// Of two keys of the same name, the unknown one is the one whose neighbours are the expected fields, even
    /// when the parser's span covers both (as it does for a `kind`-tagged table).
    #[test]
    fn an_unknown_key_is_told_from_a_valid_key_of_the_same_name() {
        let text =
            "[wind]\ndrift = { start_s = 5.0, rate_deg_s = 0.1 }\nspeed = 3.0\nstart_s = 5.0\n";
        let d = describe_at(
            text,
            "unknown field `start_s`, expected one of `speed`, `drift`",
            Some(0..6),
        );
        assert!(d.starts_with("line 4, column 1: key `wind.start_s`"), "{d}");
    }

    #[test]
    fn columns_count_characters() {
        assert_eq!(line_column("a = \"°\" x", 9), (1, 9));
    }

    #[test]
    fn line_and_column_count_from_one() {
        assert_eq!(line_column("a = 1\nbb = 2\n", 6), (2, 1));
        assert_eq!(line_column("a = 1\nbb = 2\n", 9), (2, 4));
        // Past the end, and inside a multi-byte character.
        assert_eq!(line_column("é", 1), (1, 1));
        assert_eq!(line_column("a\n", 99), (2, 1));
    }
}
