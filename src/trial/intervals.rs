//! The record's intervals by rotor state (`[[interval]] start_s, end_s, state`), on the loads' clock. A sample is
//! analysed only inside a `stationary` or `mpog` interval: run-ups, control exercises and lift-off are declared
//! `exclude`, and a sample outside every interval is left out too — never counted as rotors-stationary.

use super::trial_file::{IntervalFile, IntervalState};
use crate::error::HarnessError;
use crate::io::Check;

/// The checked intervals, in the file's order.
pub struct Intervals(Vec<IntervalFile>);

impl Intervals {
    /// The declared intervals: each finite with its end after its start, none overlapping another.
    pub(crate) fn checked(
        intervals: Vec<IntervalFile>,
        check: &Check,
    ) -> Result<Self, HarnessError> {
        if intervals.is_empty() {
            return Err(check.bad(
                "interval",
                "no [[interval]]: declare the record's intervals by rotor state (start_s, end_s, state = \
                 \"stationary\" | \"mpog\" | \"exclude\"); samples outside every interval are not analysed"
                    .into(),
            ));
        }
        for (k, i) in intervals.iter().enumerate() {
            check.finite(&format!("interval[{k}].start_s"), i.start_s)?;
            check.finite(&format!("interval[{k}].end_s"), i.end_s)?;
            if !(i.end_s > i.start_s) {
                return Err(check.bad(
                    &format!("interval[{k}].end_s"),
                    format!("must exceed start_s = {} s (got {})", i.start_s, i.end_s),
                ));
            }
            if let Some((j, o)) = intervals[..k]
                .iter()
                .enumerate()
                .find(|(_, o)| i.start_s < o.end_s && o.start_s < i.end_s)
            {
                return Err(check.bad(
                    &format!("interval[{k}].start_s"),
                    format!(
                        "{}–{} s overlaps interval[{j}], {}–{} s: a sample has one rotor state",
                        i.start_s, i.end_s, o.start_s, o.end_s
                    ),
                ));
            }
        }
        Ok(Intervals(intervals))
    }

    /// The state at `t` (intervals are [start, end)); `None` outside every interval.
    pub fn at(&self, t: f64) -> Option<IntervalState> {
        self.0
            .iter()
            .find(|i| t >= i.start_s && t < i.end_s)
            .map(|i| i.state)
    }

    /// Whether any interval is of `state`.
    pub fn has(&self, state: IntervalState) -> bool {
        self.0.iter().any(|i| i.state == state)
    }
}
