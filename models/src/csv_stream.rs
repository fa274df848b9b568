//! A numeric CSV record read row by row, in constant memory in its length, and optionally as it is still being
//! written: an instrument's log, which can hold days of samples. The rules are [`crate::read_table`]'s (a header of
//! column names first, `#` comment lines, fields trimmed), except that a cell is read as a number only when asked,
//! and an empty or `NaN` cell is a missing value, for the caller to judge.
//!
//! csv-core tokenises, so a row that is still being written (no line end yet) is never read early: in follow mode
//! the stream says [`Next::Pending`] and the row is completed by the bytes that arrive later.

use crate::error::ModelError;
use csv_core::{ReadRecordResult, Reader, ReaderBuilder};
use std::io::Read;
use std::path::{Path, PathBuf};

/// What the stream holds next.
#[derive(Debug, PartialEq)]
pub enum Next {
    /// A data row: its 1-based file line, and the requested columns' values (NaN where a cell is empty or NaN).
    Row { line: u64, values: Vec<f64> },
    /// Follow mode: no complete row yet.
    Pending,
    /// The record's end (never in follow mode).
    End,
}

pub struct CsvStream<R> {
    path: PathBuf,
    src: R,
    core: Reader,
    buf: Vec<u8>,
    start: usize,
    end: usize,
    eof: bool,
    follow: bool,
    field: Vec<u8>,
    ends: Vec<usize>,
    nout: usize,
    nend: usize,
    /// Line ends consumed so far.
    lines: u64,
    /// Each requested column's field index.
    index: Vec<usize>,
    names: Vec<String>,
    header_line: u64,
}

impl CsvStream<std::fs::File> {
    /// Opens the record at `path` and reads its header; `required` columns must be there, `optional` ones are read
    /// when they are (see [`CsvStream::has`]). `follow`: wait for rows still being written rather than end.
    pub fn open(
        path: &Path,
        required: &[&str],
        optional: &[&str],
        follow: bool,
    ) -> Result<Self, ModelError> {
        let file = std::fs::File::open(path).map_err(|source| ModelError::Io {
            file: path.to_path_buf(),
            source,
        })?;
        CsvStream::new(path, file, required, optional, follow)
    }
}

impl<R: Read> CsvStream<R> {
    /// As [`CsvStream::open`], on any reader (`path` names it in errors). In follow mode the header itself may be
    /// pending; it is then read by the first [`CsvStream::next_row`] that finds it.
    pub fn new(
        path: &Path,
        src: R,
        required: &[&str],
        optional: &[&str],
        follow: bool,
    ) -> Result<Self, ModelError> {
        let mut s = CsvStream {
            path: path.to_path_buf(),
            src,
            core: ReaderBuilder::new().comment(Some(b'#')).build(),
            buf: vec![0; 1 << 16],
            start: 0,
            end: 0,
            eof: false,
            follow,
            field: vec![0; 1024],
            ends: vec![0; 64],
            nout: 0,
            nend: 0,
            lines: 0,
            index: Vec::new(),
            names: Vec::new(),
            header_line: 0,
        };
        let header = loop {
            match s.record()? {
                Some(line) => break line,
                None if s.eof && !s.follow => {
                    return Err(s.error(1, "(header)", "the record is empty: no header".into()))
                }
                None => std::thread::sleep(std::time::Duration::from_millis(50)),
            }
        };
        s.header_line = header;
        let headers: Vec<String> = (0..s.fields())
            .map(|i| String::from_utf8_lossy(s.field_bytes(i)).trim().to_string())
            .collect();
        for &name in required {
            match headers.iter().position(|h| h == name) {
                Some(i) => s.index.push(i),
                None => {
                    return Err(s.error(
                        header,
                        name,
                        format!("missing column (the header has: {})", headers.join(", ")),
                    ))
                }
            }
            s.names.push(name.to_string());
        }
        for &name in optional {
            if let Some(i) = headers.iter().position(|h| h == name) {
                s.index.push(i);
                s.names.push(name.to_string());
            }
        }
        Ok(s)
    }

    /// Whether the header has column `name` (required ones always do).
    pub fn has(&self, name: &str) -> bool {
        self.names.iter().any(|n| n == name)
    }

    /// The columns read, in the order of their values: the required ones, then the optional ones present.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    pub fn header_line(&self) -> u64 {
        self.header_line
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The next row. A cell that is neither a number, empty nor NaN cannot be read, and is an error at its line and
    /// column; so is a row without a requested column.
    pub fn next_row(&mut self) -> Result<Next, ModelError> {
        let Some(line) = self.record()? else {
            return Ok(if self.follow {
                Next::Pending
            } else {
                Next::End
            });
        };
        let mut values = Vec::with_capacity(self.index.len());
        for (k, &i) in self.index.iter().enumerate() {
            if i >= self.fields() {
                return Err(self.error(
                    line,
                    &self.names[k],
                    format!("the row has {} fields, the header more", self.fields()),
                ));
            }
            let cell = std::str::from_utf8(self.field_bytes(i))
                .unwrap_or("?")
                .trim();
            let v = if cell.is_empty() {
                f64::NAN
            } else {
                cell.parse::<f64>().map_err(|_| {
                    self.error(line, &self.names[k], format!("not a number: {cell:?}"))
                })?
            };
            values.push(v);
        }
        Ok(Next::Row { line, values })
    }

    fn fields(&self) -> usize {
        self.ends[0]
    }

    /// The bytes of field `i` of the record just read (`ends[0]` holds the count, `ends[1..]` the field ends).
    fn field_bytes(&self, i: usize) -> &[u8] {
        let from = if i == 0 { 0 } else { self.ends[i] };
        &self.field[from..self.ends[i + 1]]
    }

    /// Reads the next record into `field`/`ends`; its 1-based line, or None at the end (or, following, for now).
    /// A partial record's bytes stay in `field` (`nout`, `nend`) and csv-core's state until its line end comes.
    fn record(&mut self) -> Result<Option<u64>, ModelError> {
        loop {
            if self.start == self.end {
                self.fill()?;
                if self.eof && self.follow {
                    return Ok(None);
                }
            }
            let input = &self.buf[self.start..self.end];
            let (res, nin, o, e) = self.core.read_record(
                input,
                &mut self.field[self.nout..],
                &mut self.ends[1 + self.nend..],
            );
            self.lines += input[..nin].iter().filter(|&&b| b == b'\n').count() as u64;
            self.start += nin;
            self.nout += o;
            self.nend += e;
            match res {
                ReadRecordResult::InputEmpty => continue,
                ReadRecordResult::OutputFull => {
                    let n = self.field.len();
                    self.field.resize(2 * n, 0);
                }
                ReadRecordResult::OutputEndsFull => {
                    let n = self.ends.len();
                    self.ends.resize(2 * n, 0);
                }
                ReadRecordResult::Record => {
                    self.ends[0] = self.nend;
                    (self.nout, self.nend) = (0, 0);
                    // The record's line: the one its line end closes, or the last if the file ends without one.
                    let closed = self.start > 0 && self.buf[self.start - 1] == b'\n';
                    return Ok(Some(if closed { self.lines } else { self.lines + 1 }));
                }
                ReadRecordResult::End => return Ok(None),
            }
        }
    }

    fn fill(&mut self) -> Result<(), ModelError> {
        self.start = 0;
        self.end = 0;
        let n = self
            .src
            .read(&mut self.buf)
            .map_err(|source| ModelError::Io {
                file: self.path.clone(),
                source,
            })?;
        self.end = n;
        self.eof = n == 0;
        Ok(())
    }

    fn error(&self, line: u64, column: &str, message: String) -> ModelError {
        ModelError::Csv {
            file: self.path.clone(),
            line,
            column: column.to_string(),
            message,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Cursor;

    fn rows(text: &str, required: &[&str]) -> Vec<(u64, Vec<f64>)> {
        let mut s =
            CsvStream::new(Path::new("t.csv"), Cursor::new(text), required, &[], false).unwrap();
        let mut out = Vec::new();
        while let Next::Row { line, values } = s.next_row().unwrap() {
            out.push((line, values));
        }
        out
    }

    /// Rows and their file lines counted by hand, through comments, blank lines, CRLF, padding, columns not asked
    /// for, and a last row without a line end.
    #[test]
    fn rows_keep_their_file_lines() {
        let text = "# a logger's preamble\n\ntime_s, b ,a\r\n0,1.5,2\r\n# a note\n1, 3 ,4\n\n2,5,6";
        let r = rows(text, &["time_s", "a"]);
        assert_eq!(
            r,
            vec![
                (4, vec![0.0, 2.0]),
                (6, vec![1.0, 4.0]),
                (8, vec![2.0, 6.0])
            ]
        );
        let s = CsvStream::new(Path::new("t.csv"), Cursor::new(text), &["a"], &[], false).unwrap();
        assert_eq!(s.header_line(), 3);
    }

    /// Empty and NaN cells are missing values; text is an error at its line and column.
    #[test]
    fn missing_cells_are_nan_and_text_is_an_error() {
        let r = rows("t,x\n0,\n1,NaN\n", &["t", "x"]);
        assert!(r[0].1[1].is_nan() && r[1].1[1].is_nan());
        let mut s = CsvStream::new(
            Path::new("t.csv"),
            Cursor::new("t,x\n0,1\n1,abc\n"),
            &["t", "x"],
            &[],
            false,
        )
        .unwrap();
        s.next_row().unwrap();
        let e = s.next_row().unwrap_err().to_string();
        assert!(
            e.contains("line 3") && e.contains('x') && e.contains("abc"),
            "{e}"
        );
        let e = CsvStream::new(
            Path::new("t.csv"),
            Cursor::new("t,y\n"),
            &["t", "x"],
            &[],
            false,
        )
        .err()
        .unwrap()
        .to_string();
        assert!(e.contains("missing column") && e.contains("t, y"), "{e}");
    }

    /// A reader that hands out what has been "written" so far, like a file a logger is appending to.
    struct Growing(std::rc::Rc<std::cell::RefCell<(Vec<u8>, usize)>>);

    impl Read for Growing {
        fn read(&mut self, out: &mut [u8]) -> std::io::Result<usize> {
            let mut g = self.0.borrow_mut();
            let (data, at) = &mut *g;
            let n = (data.len() - *at).min(out.len());
            out[..n].copy_from_slice(&data[*at..*at + n]);
            *at += n;
            Ok(n)
        }
    }

    /// Following a record: a row whose line end has not been written yet is pending, and completed by what comes.
    #[test]
    fn a_row_being_written_is_pending_until_its_line_ends() {
        let shared = std::rc::Rc::new(std::cell::RefCell::new((b"t,x\n0,1\n1,2".to_vec(), 0)));
        let mut s = CsvStream::new(
            Path::new("t.csv"),
            Growing(shared.clone()),
            &["t", "x"],
            &[],
            true,
        )
        .unwrap();
        assert_eq!(
            s.next_row().unwrap(),
            Next::Row {
                line: 2,
                values: vec![0.0, 1.0]
            }
        );
        assert_eq!(s.next_row().unwrap(), Next::Pending);
        shared.borrow_mut().0.extend_from_slice(b"5\n2,3\n");
        assert_eq!(
            s.next_row().unwrap(),
            Next::Row {
                line: 3,
                values: vec![1.0, 25.0]
            }
        );
        assert_eq!(
            s.next_row().unwrap(),
            Next::Row {
                line: 4,
                values: vec![2.0, 3.0]
            }
        );
        assert_eq!(s.next_row().unwrap(), Next::Pending);
    }
}
