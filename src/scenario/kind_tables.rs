//! Errors inside the tables whose `kind` chooses their keys, `[deck_motion]` and `[wind]`, located at the key.
//!
//! serde reads an internally tagged table through a buffer, and the toml parser's span for any error inside it is
//! then the table's header: an unknown key, a missing one, or a value of the wrong type in one of its inline tables
//! would be named by the table alone. When the parse fails there, the table is read again as the struct of its kind
//! from the document's spanned tree, and that error points at the offending key.

use super::deck_motion_file::DeckMotionFile;
use super::wind_file::WindFile;
use toml::de::{DeTable, DeValue, Error, ValueDeserializer};
use toml::Spanned;

/// Reads a table (without its `kind`) as the struct of kind `kind`; `None` for a kind the table does not have.
pub(crate) type KindReader = fn(&str, ValueDeserializer<'_>) -> Option<Result<(), Error>>;

const TABLES: [(&str, KindReader); 2] = [
    ("deck_motion", DeckMotionFile::read_kind),
    ("wind", WindFile::read_kind),
];

/// The error of `parse_error` again, located at its key when it lies in a kind-chosen table; `None` when it
/// does not (the parser's own span is then the key's already).
pub(crate) fn located(text: &str, parse_error: &Error) -> Option<Error> {
    let at = parse_error.span()?.start;
    let doc = DeTable::parse(text).ok()?;
    for (name, read) in TABLES {
        let Some((key, value)) = doc.get_ref().iter().find(|(k, _)| k.get_ref() == name) else {
            continue;
        };
        let DeValue::Table(table) = value.get_ref() else {
            continue;
        };
        // The span is the table's header (`[deck_motion]`, from the line's start) or inside its keys.
        let line_start = text[..key.span().start].rfind('\n').map_or(0, |i| i + 1);
        if !(line_start..=value.span().end.max(key.span().end)).contains(&at) {
            continue;
        }
        let kind = table.iter().find_map(|(k, v)| match v.get_ref() {
            DeValue::String(s) if k.get_ref() == "kind" => Some(s.to_string()),
            _ => None,
        })?;
        let mut rest = DeTable::new();
        for (k, v) in table.iter().filter(|(k, _)| k.get_ref() != "kind") {
            rest.insert(k.clone(), v.clone());
        }
        let de = ValueDeserializer::from(Spanned::new(value.span(), DeValue::Table(rest)));
        return read(&kind, de)?.err();
    }
    None
}
