//! Ctrl-C (SIGINT) and SIGTERM (a scheduler's or `kill`'s stop; the `ctrlc` crate's `termination` feature) stop a
//! run the way a failed step does: the run ends at the step it is on, and every output
//! (summary, time series, recording) is written with what was computed, instead of the process dying with a
//! temporary file and no summary.

use std::sync::atomic::{AtomicBool, Ordering};

static REQUESTED: AtomicBool = AtomicBool::new(false);

/// Makes SIGINT or SIGTERM request a stop (the first one; a second ends the process at once).
pub fn install() {
    // Setting the handler fails only when another was set before; that one then stays in charge.
    let _ = ctrlc::set_handler(|| {
        if REQUESTED.swap(true, Ordering::SeqCst) {
            std::process::exit(130);
        }
    });
}

/// Requests a stop as Ctrl-C would (an embedding host's own interrupt, e.g. Python's `KeyboardInterrupt`).
pub fn request() {
    REQUESTED.store(true, Ordering::SeqCst);
}

/// Forgets a request once the stopped work has ended, so the next can run.
pub fn clear() {
    REQUESTED.store(false, Ordering::SeqCst);
}

/// Whether a stop was requested.
pub fn requested() -> bool {
    REQUESTED.load(Ordering::Relaxed)
}
