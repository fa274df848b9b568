//! Which of a record's columns holds which of helistab's channels: an instrument's `columns` table maps a channel
//! (unit-free: `speed`, `load_N`, `roll`) to the header its logger writes, so that a file is read as it was
//! logged and each unit is named once, where the declaration states it.

use crate::io::Check;
use std::collections::BTreeMap;

/// A channel of an instrument: its name in a `columns` table and the header read when the table does not name one.
pub struct Channel {
    pub name: &'static str,
    pub default_header: &'static str,
}

pub const fn channel(name: &'static str, default_header: &'static str) -> Channel {
    Channel {
        name,
        default_header,
    }
}

/// The headers to read for `channels`, from the declaration's `columns` (under `key`, e.g. `anemometer.columns`):
/// an error names a channel the instrument does not have, or two channels mapped to one header.
pub(crate) fn headers(
    channels: &[Channel],
    columns: Option<&BTreeMap<String, String>>,
    key: &str,
    check: &Check,
) -> Result<Vec<String>, crate::error::HarnessError> {
    let empty = BTreeMap::new();
    let columns = columns.unwrap_or(&empty);
    if let Some(unknown) = columns
        .keys()
        .find(|k| !channels.iter().any(|c| c.name == k.as_str()))
    {
        let names: Vec<&str> = channels.iter().map(|c| c.name).collect();
        return Err(check.bad(
            &format!("{key}.{unknown}"),
            format!(
                "is not a channel of this instrument; its channels are {}",
                names.join(", ")
            ),
        ));
    }
    let headers: Vec<String> = channels
        .iter()
        .map(|c| {
            columns
                .get(c.name)
                .cloned()
                .unwrap_or_else(|| c.default_header.to_string())
        })
        .collect();
    for (i, h) in headers.iter().enumerate() {
        if h.trim().is_empty() {
            return Err(check.bad(
                &format!("{key}.{}", channels[i].name),
                "must name a column".into(),
            ));
        }
        if let Some(j) = headers[..i].iter().position(|o| o == h) {
            return Err(check.bad(
                &format!("{key}.{}", channels[i].name),
                format!(
                    "names the column \"{h}\", which holds {} already",
                    channels[j].name
                ),
            ));
        }
    }
    Ok(headers)
}

/// Whether `columns` leaves `channel` at its default header.
pub fn is_default(columns: Option<&BTreeMap<String, String>>, channel: &str) -> bool {
    columns.is_none_or(|c| !c.contains_key(channel))
}
