//! A JSON array read from a stream, element by element: each element's text and where it starts, in constant
//! memory and at the speed of a byte scan.
//!
//! The scan only finds where each element ends (the `,` or `]` outside strings and brackets); it does not check an
//! element's own syntax, which the element's parser does. Between elements it checks everything: the `[`, the
//! commas, the `]` and nothing but whitespace after it.

use std::io::BufRead;

/// Where the array's structure broke: a line and a (byte) column, both from 1, as serde_json counts them.
#[derive(Debug)]
pub(crate) enum SplitError {
    Syntax {
        line: usize,
        column: usize,
        message: &'static str,
    },
    Io(std::io::Error),
}

/// One element: its text, and the line and column of its first byte.
pub(crate) struct Element {
    pub text: String,
    pub line: usize,
    pub column: usize,
}

/// The bytes the scan of an element stops at: those that open or close a string or brackets, escape, end an
/// element, or break a line (for the positions).
const SPECIAL: [bool; 256] = {
    let mut table = [false; 256];
    let mut k = 0;
    let special = *b"\"\\[]{},\n";
    while k < special.len() {
        table[special[k] as usize] = true;
        k += 1;
    }
    table
};

/// Where the scan is between elements.
#[derive(Clone, Copy, PartialEq)]
enum Between {
    /// Before the `[`.
    Start,
    /// After the `[`: an element or the `]`.
    Open,
    /// After a `,`: an element.
    Comma,
    /// After the `]`.
    Closed,
}

/// The scan inside an element: its bracket depth, and whether it is in a string (and just after a backslash
/// that ended the last buffer).
#[derive(Clone, Copy, Default)]
struct Inside {
    depth: usize,
    string: bool,
    escaped: bool,
}

/// Where a position given within an element's text (line and column from 1, as serde_json gives them) is in the
/// file, for an element starting at `start` (its line and column there).
pub(crate) fn position_in_file(start: (usize, usize), within: (usize, usize)) -> (usize, usize) {
    let ((line, column), (l, c)) = (start, within);
    // Only the element's first line is shifted: its later lines start at the file's lines' starts.
    match l {
        1 => (line, column + c - 1),
        l => (line + l - 1, c),
    }
}

/// Lines so far and where the current one starts (byte offsets from the input's start).
struct Position {
    line: usize,
    line_start: usize,
}

impl Position {
    /// The line and column (from 1) of the byte at `offset`.
    fn of(&self, offset: usize) -> (usize, usize) {
        (self.line, offset + 1 - self.line_start)
    }

    fn newline_at(&mut self, offset: usize) {
        self.line += 1;
        self.line_start = offset + 1;
    }
}

/// Reads the array from `input`, handing each element to `element` as soon as it ends; `element` returns false
/// to stop the reading (nothing more is wanted).
pub(crate) fn split_array(
    input: &mut impl BufRead,
    element: &mut dyn FnMut(Element) -> bool,
) -> Result<(), SplitError> {
    let mut at = Position {
        line: 1,
        line_start: 0,
    };
    let mut between = Between::Start;
    // In an element: how the scan stands, and where the element started (line, column).
    let mut inside: Option<(Inside, (usize, usize))> = None;
    let mut text = Vec::new();
    // The offset of the buffer's first byte.
    let mut base = 0;
    loop {
        let buf = input.fill_buf().map_err(SplitError::Io)?;
        if buf.is_empty() {
            break;
        }
        let mut i = 0;
        while i < buf.len() {
            if let Some((mut scan, started)) = inside {
                let from = i;
                let end = scan_element(buf, &mut i, &mut scan, &mut at, base);
                text.extend_from_slice(&buf[from..i]);
                let Some(terminator) = end else {
                    inside = Some((scan, started));
                    continue;
                };
                inside = None;
                i += 1;
                let mut bytes = std::mem::take(&mut text);
                // JSON's whitespace only (not `trim_ascii_end`'s, which takes a form feed too).
                while let Some(b' ' | b'\t' | b'\r' | b'\n') = bytes.last() {
                    bytes.pop();
                }
                let Ok(text) = String::from_utf8(bytes) else {
                    let (line, column) = started;
                    return Err(SplitError::Syntax {
                        line,
                        column,
                        message: "an element that is not UTF-8 text",
                    });
                };
                let (line, column) = started;
                if !element(Element { text, line, column }) {
                    input.consume(i);
                    return Ok(());
                }
                between = if terminator == b',' {
                    Between::Comma
                } else {
                    Between::Closed
                };
                continue;
            }
            let b = buf[i];
            let syntax = |message| {
                let (line, column) = at.of(base + i);
                SplitError::Syntax {
                    line,
                    column,
                    message,
                }
            };
            match (between, b) {
                (_, b'\n') => at.newline_at(base + i),
                (_, b' ' | b'\t' | b'\r') => {}
                (Between::Start, b'[') => between = Between::Open,
                (Between::Start, _) => return Err(syntax("expected `[`")),
                (Between::Open, b']') => between = Between::Closed,
                (Between::Comma, b']') => return Err(syntax("trailing comma")),
                (Between::Open | Between::Comma, b',') => return Err(syntax("expected value")),
                // The element's first byte: the scan of its inside starts there.
                (Between::Open | Between::Comma, _) => {
                    inside = Some((Inside::default(), at.of(base + i)));
                    continue;
                }
                (Between::Closed, _) => return Err(syntax("trailing characters")),
            }
            i += 1;
        }
        let used = buf.len();
        input.consume(used);
        base += used;
    }
    match (between, inside) {
        (Between::Closed, None) => Ok(()),
        _ => Err(SplitError::Syntax {
            line: at.line,
            column: base - at.line_start,
            message: "EOF while parsing a list",
        }),
    }
}

/// Scans an element's bytes from `buf[*i]` on, leaving `*i` at the `,` or `]` that ends it (returned) or at the
/// buffer's end.
fn scan_element(
    buf: &[u8],
    i: &mut usize,
    scan: &mut Inside,
    at: &mut Position,
    base: usize,
) -> Option<u8> {
    if std::mem::take(&mut scan.escaped) {
        *i += 1;
    }
    while *i < buf.len() {
        let b = buf[*i];
        if !SPECIAL[b as usize] {
            *i += 1;
            continue;
        }
        match b {
            b'\n' => at.newline_at(base + *i),
            b'\\' if scan.string => {
                // The escaped byte is skipped, whatever it is; past the buffer's end, in the next one.
                *i += 1;
                if *i == buf.len() {
                    scan.escaped = true;
                    return None;
                }
            }
            b'"' => scan.string = !scan.string,
            _ if scan.string => {}
            b'[' | b'{' => scan.depth += 1,
            b',' | b']' if scan.depth == 0 => return Some(b),
            // A stray closer at depth 0 stays in the element, whose parser then names it.
            b']' | b'}' => scan.depth = scan.depth.saturating_sub(1),
            _ => {}
        }
        *i += 1;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each element's text, line and column; or the error's line, column and message.
    type Split = Result<Vec<(String, usize, usize)>, (usize, usize, &'static str)>;

    /// The split of `input` read through buffers of 1 to 8 bytes (so that elements, escapes and lines cross the
    /// reader's refills), which must all agree.
    fn split(input: &str) -> Split {
        let first = split_with(input, 1);
        for capacity in 2..=8 {
            assert_eq!(
                split_with(input, capacity),
                first,
                "{capacity}-byte buffers"
            );
        }
        first
    }

    fn split_with(input: &str, capacity: usize) -> Split {
        let mut out = Vec::new();
        let mut reader = std::io::BufReader::with_capacity(capacity, input.as_bytes());
        split_array(&mut reader, &mut |e| {
            out.push((e.text, e.line, e.column));
            true
        })
        .map_err(|e| match e {
            SplitError::Syntax {
                line,
                column,
                message,
            } => (line, column, message),
            SplitError::Io(e) => panic!("{e}"),
        })?;
        Ok(out)
    }

    #[test]
    fn elements_end_at_commas_outside_strings_and_brackets() {
        let input = "\u{20}[\n {\"a\": [1, {\"b\": \"x,]}\\\"\"}]} ,\n\"s,\\\\\", 2 ,[3,[4]]\n ]\n";
        let got = split(input).unwrap();
        let texts: Vec<&str> = got.iter().map(|(t, _, _)| t.as_str()).collect();
        assert_eq!(
            texts,
            [
                "{\"a\": [1, {\"b\": \"x,]}\\\"\"}]}",
                "\"s,\\\\\"",
                "2",
                "[3,[4]]"
            ]
        );
        // Each element where it starts, as serde_json would name its first byte.
        let starts: Vec<(usize, usize)> = got.iter().map(|(_, l, c)| (*l, *c)).collect();
        assert_eq!(starts, [(2, 2), (3, 1), (3, 9), (3, 12)]);
        // The texts are the elements serde_json reads from the whole.
        let whole: Vec<serde_json::Value> = serde_json::from_str(input).unwrap();
        for (text, value) in texts.iter().zip(&whole) {
            assert_eq!(
                &serde_json::from_str::<serde_json::Value>(text).unwrap(),
                value
            );
        }
        assert_eq!(split("[]").unwrap().len(), 0);
        assert_eq!(split(" [ \n ] \n").unwrap().len(), 0);
    }

    #[test]
    fn a_position_in_an_element_is_found_in_the_file() {
        // An element starting at line 3, column 5; a fault in it, found by serde_json in the element's own text.
        let input = "[\n1,\n    {\"a\": 1,\n \"b\": oops}]";
        let element = &split(input).unwrap()[1];
        assert_eq!((element.1, element.2), (3, 5));
        let e = serde_json::from_str::<serde::de::IgnoredAny>(&element.0).unwrap_err();
        let (line, column) = position_in_file((element.1, element.2), (e.line(), e.column()));
        // serde_json on the whole array puts the fault at the same place.
        let whole = serde_json::from_str::<serde::de::IgnoredAny>(input).unwrap_err();
        assert_eq!((line, column), (whole.line(), whole.column()));
        assert_eq!(position_in_file((3, 5), (1, 2)), (3, 6));
    }

    #[test]
    fn a_broken_structure_is_named_where_it_breaks() {
        assert_eq!(split("{}"), Err((1, 1, "expected `[`")));
        assert_eq!(split("[1,\n2,]"), Err((2, 3, "trailing comma")));
        assert_eq!(split("[1,,2]"), Err((1, 4, "expected value")));
        assert_eq!(split("[,"), Err((1, 2, "expected value")));
        assert_eq!(split("[1] x"), Err((1, 5, "trailing characters")));
        assert_eq!(
            split("[1, {\"a\": 2"),
            Err((1, 11, "EOF while parsing a list"))
        );
        assert_eq!(split(""), Err((1, 0, "EOF while parsing a list")));
        // Broken elements are the element parser's to name: the scan hands them on whole.
        // A form feed is not JSON's whitespace: it stays in the element, whose parser refuses it.
        assert_eq!(split("[1\u{c}]").unwrap()[0].0, "1\u{c}");
        let broken = split("[1 2, {]}]").unwrap();
        assert_eq!((broken[0].0.as_str(), broken[1].0.as_str()), ("1 2", "{]}"));
    }

    fn json() -> impl proptest::strategy::Strategy<Value = serde_json::Value> {
        use proptest::prelude::*;
        use serde_json::Value;
        let leaf = prop_oneof![
            Just(Value::Null),
            any::<bool>().prop_map(Value::Bool),
            (-1e6..1e6f64).prop_map(|x| serde_json::json!(x)),
            // Strings full of what the scan must not stop at.
            "[a-z,\\[\\]{}\"\\\\\n\t é]{0,12}".prop_map(Value::String),
        ];
        leaf.prop_recursive(3, 24, 4, |inner| {
            prop_oneof![
                prop::collection::vec(inner.clone(), 0..4).prop_map(Value::Array),
                prop::collection::btree_map("[a-z,\\]\"]{1,4}", inner, 0..4)
                    .prop_map(|m| Value::Object(m.into_iter().collect())),
            ]
        })
    }

    proptest::proptest! {
        /// Any array, compact or pretty-printed: its elements are the ones serde_json reads from the whole, each
        /// starting where the scan says.
        #[test]
        fn the_elements_are_serde_jsons(
            values in proptest::collection::vec(json(), 0..6),
            pretty in proptest::bool::ANY,
        ) {
            let input = if pretty {
                serde_json::to_string_pretty(&values).unwrap()
            } else {
                serde_json::to_string(&values).unwrap()
            };
            let got = split(&input).unwrap();
            proptest::prop_assert_eq!(got.len(), values.len());
            let lines: Vec<&str> = input.split('\n').collect();
            for ((text, line, column), value) in got.iter().zip(&values) {
                proptest::prop_assert_eq!(&serde_json::from_str::<serde_json::Value>(text).unwrap(), value);
                proptest::prop_assert!(lines[line - 1][column - 1..].starts_with(text.lines().next().unwrap()));
            }
        }
    }
}
