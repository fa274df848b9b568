//! `helistab ros --cases FILE`: evaluate many load states with the analytic model ([`crate::ros_case`]).
//!
//! Cases are read one at a time and each result is written as soon as it is evaluated, so memory does not depend
//! on the number of cases: a JSON array in, a JSON array out (one result a line), or with `--jsonl` one case a
//! line in and one result a line out. A bad case gives a result with an `"error"` string and the others still
//! evaluate; input that is not JSON (or, without `--jsonl`, not an array) stops the command with exit 2, naming
//! the line and column, and the array written so far is left unclosed so that no reader takes it for whole.

use crate::error::HarnessError;
use crate::ros_case::evaluate_case;
use serde::de::{DeserializeSeed, Deserializer, SeqAccess, Visitor};
use serde_json::value::RawValue;
use std::io::{BufRead, BufReader, Read, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// Cases file (JSON array; JSON Lines with --jsonl); `-` reads stdin.
    #[arg(long)]
    cases: PathBuf,
    /// The cases are JSON Lines (one case a line), and so are the results.
    #[arg(long)]
    jsonl: bool,
}

pub fn execute(args: Args) -> Result<ExitCode, HarnessError> {
    let input: Box<dyn Read + Send> = if args.cases == Path::new("-") {
        Box::new(std::io::stdin())
    } else {
        let file = std::fs::File::open(&args.cases).map_err(|source| HarnessError::Read {
            file: args.cases.clone(),
            source,
        })?;
        Box::new(file)
    };
    let out = std::io::BufWriter::with_capacity(1 << 16, std::io::stdout().lock());
    evaluate_stream(&args.cases, input, out, args.jsonl)?;
    Ok(ExitCode::SUCCESS)
}

/// Evaluates the cases read from `input` (named `path` in errors) and writes the results to `out` as they come.
///
/// A thread reads and splits the cases into batches while the batch before is evaluated on every core and
/// written: the reading, which cannot be shared out, overlaps the evaluation.
pub fn evaluate_stream(
    path: &Path,
    input: impl Read + Send,
    mut out: impl Write,
    jsonl: bool,
) -> Result<(), HarnessError> {
    let separator = if jsonl { "" } else { ",\n" };
    let mut written = Written {
        out: &mut out,
        count: 0,
        failed: None,
    };
    if !jsonl {
        written.write(b"[\n");
    }
    let parsed: Result<(), HarnessError> = std::thread::scope(|scope| {
        // Two batches in flight at most: memory stays a few batches' worth whatever the number of cases.
        let (send, batches) = std::sync::mpsc::sync_channel::<Batch>(2);
        let reader = scope.spawn(move || {
            let mut input = BufReader::with_capacity(1 << 16, input);
            skip_bom(&mut input).map_err(|e| read_error(path, e))?;
            let mut cases = Cases {
                batch: Vec::with_capacity(BATCH),
                send,
                closed: false,
            };
            let parsed = if jsonl {
                lines(path, &mut input, &mut cases)
            } else {
                array(path, &mut input, &mut cases)
            };
            // What was read before an error is still evaluated.
            cases.send_batch();
            parsed
        });
        for batch in batches {
            written.evaluate(&batch, separator);
            if written.failed.is_some() {
                // Dropping the receiver stops the reader at its next batch.
                break;
            }
        }
        reader.join().expect("the reading thread does not panic")
    });
    if let Some(e) = written.failed.take() {
        return Err(write_error(e));
    }
    // Cases read before a syntax error are evaluated and written; the array is then left unclosed.
    parsed?;
    if !jsonl {
        written.write(b"\n]\n");
    }
    if let Some(e) = written.failed.take() {
        return Err(write_error(e));
    }
    out.flush().map_err(write_error)
}

/// Cases read and not yet evaluated: their JSON text, and their line in a JSON Lines file.
type Batch = Vec<(String, Option<usize>)>;

/// Cases per batch: enough to keep every core busy, few enough that memory stays small (≈ 2 kB a case).
const BATCH: usize = 4096;

/// The reading side: cases gathered into batches and sent to be evaluated.
struct Cases {
    batch: Batch,
    send: std::sync::mpsc::SyncSender<Batch>,
    /// The writing side has stopped (its output failed).
    closed: bool,
}

impl Cases {
    /// Takes the next case, given as its JSON text (from line `line` of a JSON Lines file); false once the
    /// results can no longer be written (nothing more need be read).
    fn case(&mut self, text: String, line: Option<usize>) -> bool {
        self.batch.push((text, line));
        self.batch.len() < BATCH || self.send_batch()
    }

    fn send_batch(&mut self) -> bool {
        let batch = std::mem::replace(&mut self.batch, Vec::with_capacity(BATCH));
        self.closed = self.closed || (!batch.is_empty() && self.send.send(batch).is_err());
        !self.closed
    }

    fn send_failed(&self) -> bool {
        self.closed
    }
}

/// The writing side: results written in order.
struct Written<'w> {
    out: &'w mut dyn Write,
    /// Cases evaluated so far.
    count: usize,
    /// The first write error: nothing is written after it.
    failed: Option<std::io::Error>,
}

impl Written<'_> {
    fn write(&mut self, bytes: &[u8]) {
        if self.failed.is_none() {
            self.failed = self.out.write_all(bytes).err();
        }
    }

    /// Evaluates `batch` in parallel and writes its results, each after `separator` but the first of all.
    fn evaluate(&mut self, batch: &Batch, separator: &str) {
        use rayon::prelude::*;
        let first = self.count;
        let texts: Vec<Vec<u8>> = batch
            .par_iter()
            .enumerate()
            .map(|(k, (case, line))| {
                let index = first + k;
                let mut result = evaluate_case(index, case);
                // A JSON Lines case is a line: where it failed is that line, and the column in it.
                if let (Some(line), Some(e)) = (line, result.error.as_mut()) {
                    *e = match result.position {
                        Some((1, column)) => format!("line {line}, column {column}: {e}"),
                        _ => format!("line {line}: {e}"),
                    };
                }
                let mut text = Vec::with_capacity(1280);
                if index > 0 {
                    text.extend_from_slice(separator.as_bytes());
                }
                serde_json::to_writer(&mut text, &result).expect("a result serialises");
                if separator.is_empty() {
                    text.push(b'\n');
                }
                text
            })
            .collect();
        self.count += batch.len();
        for text in texts {
            self.write(&text);
        }
    }
}

/// A JSON array of cases, read element by element.
fn array(path: &Path, input: &mut impl BufRead, cases: &mut Cases) -> Result<(), HarnessError> {
    let not_an_array = |e: serde_json::Error| HarnessError::Scenario {
        file: path.to_path_buf(),
        message: format!(
            "line {}, column {}: not a JSON array of cases: {e}",
            e.line(),
            e.column()
        ),
    };
    let mut de = serde_json::Deserializer::from_reader(input);
    match (&mut de).deserialize_seq(CaseSeq(cases)) {
        Err(_) if cases.send_failed() => return Ok(()),
        parsed => parsed.map_err(not_an_array)?,
    }
    de.end().map_err(not_an_array)
}

/// Visits the array's elements, each handed on before the next is read.
struct CaseSeq<'c>(&'c mut Cases);

impl<'de> Visitor<'de> for CaseSeq<'_> {
    type Value = ();

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("a JSON array of cases")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        while let Some(case) = seq.next_element::<Box<RawValue>>()? {
            if !self.0.case(String::from(Box::<str>::from(case)), None) {
                // The output is gone (a closed pipe): nothing more is read.
                return Err(serde::de::Error::custom("the results could not be written"));
            }
        }
        Ok(())
    }
}

impl<'de> DeserializeSeed<'de> for CaseSeq<'_> {
    type Value = ();

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_seq(self)
    }
}

/// JSON Lines: a case a line (blank lines skipped). A line that is not JSON is that case's error.
fn lines(path: &Path, input: &mut impl BufRead, cases: &mut Cases) -> Result<(), HarnessError> {
    let mut line = String::new();
    for number in 1.. {
        line.clear();
        let read = input.read_line(&mut line).map_err(|e| match e.kind() {
            std::io::ErrorKind::InvalidData => HarnessError::Scenario {
                file: path.to_path_buf(),
                message: format!("line {number}: not UTF-8 text"),
            },
            _ => read_error(path, e),
        })?;
        if read == 0 {
            break;
        }
        // A line that is not JSON is that case's error (evaluate_case says where in the line).
        let end = line.trim_end_matches(['\n', '\r']).len();
        line.truncate(end);
        if !line.trim().is_empty() && !cases.case(std::mem::take(&mut line), Some(number)) {
            break;
        }
    }
    Ok(())
}

/// Drops a UTF-8 byte-order mark (as every other input reader does, `crate::io::text_of`).
fn skip_bom(input: &mut impl BufRead) -> std::io::Result<()> {
    if input.fill_buf()?.starts_with(b"\xEF\xBB\xBF") {
        input.consume(3);
    }
    Ok(())
}

fn read_error(path: &Path, source: std::io::Error) -> HarnessError {
    HarnessError::Read {
        file: path.to_path_buf(),
        source,
    }
}

fn write_error(e: std::io::Error) -> HarnessError {
    HarnessError::Write {
        file: PathBuf::from("<stdout>"),
        message: e.to_string(),
    }
}
