//! `helistab ros --cases FILE`: evaluate many load states with the analytic model ([`crate::ros_case`]).
//!
//! Cases are read one at a time and each result is written as soon as it is evaluated, so memory does not depend
//! on the number of cases: a JSON array in, a JSON array out (one result a line), or with `--jsonl` one case a
//! line in and one result a line out. A bad case gives a result with an `"error"` string and the others still
//! evaluate; input that is not JSON (or, without `--jsonl`, not an array) stops the command with exit 2, naming
//! the line and column, and the array written so far is left unclosed so that no reader takes it for whole.

use crate::error::HarnessError;
use crate::io::{position_in_file, split_array, SplitError};
use crate::ros_case::{evaluate_case, without_position};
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
        path,
        out: &mut out,
        count: 0,
        failed: None,
        broken: None,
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
            if written.failed.is_some() || written.broken.is_some() {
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
    if let Some(e) = written.broken.take() {
        return Err(e);
    }
    parsed?;
    if !jsonl {
        written.write(b"\n]\n");
    }
    if let Some(e) = written.failed.take() {
        return Err(write_error(e));
    }
    out.flush().map_err(write_error)
}

/// Cases read and not yet evaluated: their JSON text, and where it is in its file.
type Batch = Vec<(String, Origin)>;

/// Where a case's text is in its file.
#[derive(Clone, Copy)]
enum Origin {
    /// A line of a JSON Lines file.
    Line(usize),
    /// An element of an array, starting at this line and column.
    Element(usize, usize),
}

/// Cases per batch: enough to keep every core busy, few enough that memory stays small (≈ 2 kB a case).
const BATCH: usize = 4096;

/// The reading side: cases gathered into batches and sent to be evaluated.
struct Cases {
    batch: Batch,
    send: std::sync::mpsc::SyncSender<Batch>,
    /// The writing side has stopped (its output failed, or the array broke).
    closed: bool,
}

impl Cases {
    /// Takes the next case, given as its JSON text and where it is in its file; false once the
    /// results can no longer be written (nothing more need be read).
    fn case(&mut self, text: String, origin: Origin) -> bool {
        self.batch.push((text, origin));
        self.batch.len() < BATCH || self.send_batch()
    }

    fn send_batch(&mut self) -> bool {
        let batch = std::mem::replace(&mut self.batch, Vec::with_capacity(BATCH));
        self.closed = self.closed || (!batch.is_empty() && self.send.send(batch).is_err());
        !self.closed
    }
}

/// The writing side: results written in order.
struct Written<'w> {
    path: &'w Path,
    out: &'w mut dyn Write,
    /// Cases evaluated so far.
    count: usize,
    /// The first write error: nothing is written after it.
    failed: Option<std::io::Error>,
    /// An array element that is not JSON: the array is broken there, and nothing is written after it.
    broken: Option<HarnessError>,
}

impl Written<'_> {
    fn write(&mut self, bytes: &[u8]) {
        if self.failed.is_none() {
            self.failed = self.out.write_all(bytes).err();
        }
    }

    /// Evaluates `batch` in parallel and writes its results, each after `separator` but the first of all, up to
    /// the first array element that is not JSON.
    fn evaluate(&mut self, batch: &Batch, separator: &str) {
        use rayon::prelude::*;
        let first = self.count;
        let texts: Vec<Result<Vec<u8>, String>> = batch
            .par_iter()
            .enumerate()
            .map(|(k, (case, origin))| {
                let index = first + k;
                let mut result = evaluate_case(index, case);
                match (origin, result.error.as_mut()) {
                    // A JSON Lines case is a line: where it failed is that line, and the column in it.
                    (Origin::Line(line), Some(e)) => {
                        *e = match result.position {
                            Some((1, column)) => format!("line {line}, column {column}: {e}"),
                            _ => format!("line {line}: {e}"),
                        };
                    }
                    // An array element that is not JSON breaks the array (the case may have failed on its
                    // contents before its parser reached the fault, so its syntax is read on its own).
                    (Origin::Element(line, column), Some(_)) => {
                        if let Err(e) = serde_json::from_str::<serde::de::IgnoredAny>(case) {
                            let (l, c) = position_in_file((*line, *column), (e.line(), e.column()));
                            return Err(format!(
                                "line {l}, column {c}: not a JSON array of cases: {}",
                                without_position(e)
                            ));
                        }
                    }
                    _ => {}
                }
                let mut text = Vec::with_capacity(1280);
                if index > 0 {
                    text.extend_from_slice(separator.as_bytes());
                }
                serde_json::to_writer(&mut text, &result).expect("a result serialises");
                if separator.is_empty() {
                    text.push(b'\n');
                }
                Ok(text)
            })
            .collect();
        for text in texts {
            match text {
                Ok(text) => {
                    self.write(&text);
                    self.count += 1;
                }
                Err(message) => {
                    self.broken = Some(HarnessError::Scenario {
                        file: self.path.to_path_buf(),
                        message,
                    });
                    return;
                }
            }
        }
    }
}

/// A JSON array of cases, element by element, each handed on before the next is read.
fn array(path: &Path, input: &mut impl BufRead, cases: &mut Cases) -> Result<(), HarnessError> {
    split_array(input, &mut |e| {
        cases.case(e.text, Origin::Element(e.line, e.column))
    })
    .map_err(|e| match e {
        SplitError::Syntax {
            line,
            column,
            message,
        } => HarnessError::Scenario {
            file: path.to_path_buf(),
            message: format!("line {line}, column {column}: not a JSON array of cases: {message}"),
        },
        SplitError::Io(e) => read_error(path, e),
    })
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
        if !line.trim().is_empty() && !cases.case(std::mem::take(&mut line), Origin::Line(number)) {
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
