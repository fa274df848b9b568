//! Progress of a sweep on stderr: a bar with its ETA on a terminal; in a log (a Slurm task's output, a pipe) a
//! plain line at every 5 % of the points.

use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

pub struct Progress {
    bar: Option<ProgressBar>,
    name: String,
    total: usize,
    done: AtomicUsize,
    started: Instant,
}

impl Progress {
    /// Progress over `total` points, `already` of them done before (a resumed sweep).
    pub fn new(name: &str, total: usize, already: usize) -> Progress {
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = ProgressBar::new(total as u64);
            bar.set_style(
                ProgressStyle::with_template(
                    "{prefix} {bar:30} {pos}/{len} points, {elapsed} elapsed, ETA {eta}",
                )
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            bar.set_prefix(name.to_string());
            bar.set_position(already as u64);
            bar.reset_eta();
            bar
        });
        Progress {
            bar,
            name: name.to_string(),
            total,
            done: AtomicUsize::new(already),
            started: Instant::now(),
        }
    }

    /// One more point done.
    pub fn inc(&self) {
        let done = self.done.fetch_add(1, Ordering::SeqCst) + 1;
        match &self.bar {
            Some(bar) => bar.inc(1),
            None => {
                let step = (self.total / 20).max(1);
                if done.is_multiple_of(step) || done == self.total {
                    eprintln!(
                        "{}: {done}/{} points ({:.0} %), {:.1} s elapsed",
                        self.name,
                        self.total,
                        100.0 * done as f64 / self.total.max(1) as f64,
                        self.started.elapsed().as_secs_f64()
                    );
                }
            }
        }
    }

    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}
