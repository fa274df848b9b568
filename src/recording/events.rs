//! A run's events: the simulated onsets (text log warnings, and a marker at the wheel in the 3D view), where the run
//! stopped early (an error), and the analytic zero crossings (info), in one log in time order.

use super::steps::timelines;
use super::stream::{f32x3, nanos, RecResult, Recording};
use crate::comparison::Comparison;
use crate::scenario::Scenario;
use rerun::archetypes::{Points3D, TextLog};
use rerun::components::TextLogLevel;
use rerun::TimeColumn;

/// Rows of one entity: (time ns, step), and what each row holds.
#[derive(Debug)]
struct Rows<T> {
    times: Vec<(i64, i64)>,
    items: Vec<T>,
}

impl<T> Default for Rows<T> {
    fn default() -> Self {
        Rows {
            times: Vec::new(),
            items: Vec::new(),
        }
    }
}

impl<T> Rows<T> {
    fn push(&mut self, t: f64, step: i64, item: T) {
        self.times.push((nanos(t), step));
        self.items.push(item);
    }

    /// The rows in time order (`time`, then `step`); rows at the same time keep their order.
    fn sorted_by_time(self) -> Self {
        let mut rows: Vec<_> = self.times.into_iter().zip(self.items).collect();
        rows.sort_by_key(|row| row.0);
        let (times, items) = rows.into_iter().unzip();
        Rows { times, items }
    }

    fn columns(&self) -> [TimeColumn; 2] {
        timelines(self.times.iter().copied())
    }
}

/// How a run ended, as the recording needs it for its events: the comparison (onsets and zero crossings), and why
/// the run stopped early, if it did.
#[derive(Debug, Clone, Copy)]
pub struct RunEnd<'a> {
    pub comparison: &'a Comparison,
    pub failure: Option<&'a str>,
    pub outcome: &'a crate::outcome::Outcome,
}

/// A run's events as the recording shows them: text log entries, and a marker in the 3D view at the wheel of each
/// simulated onset (deck frame).
#[derive(Debug, Default)]
pub(super) struct Events {
    /// The simulated onsets in step order, each at its step's end time (an unload's own time is interpolated
    /// back into its step, so it could come before an onset of the step before and the rows would be out of
    /// order on `time`): the wheel's position on the deck and a label.
    markers: Rows<([f32; 3], String)>,
    /// One log, in time order, so that a simulated onset and the analytic crossing it is compared with read side by
    /// side: the onsets (warnings), where the run stopped early (an error), the analytic zero crossings (info).
    log: Rows<(String, TextLogLevel)>,
}

impl Events {
    /// The events of the run whose last step logged ended at `last` (time s, step).
    pub(super) fn of(scenario: &Scenario, last: Option<(f64, u64)>, end: RunEnd) -> Self {
        let cmp = end.comparison;
        let mut events = Events::default();
        let mut onsets: Vec<_> = cmp.onsets.iter().collect();
        onsets.sort_by_key(|o| o.event.step);
        for o in onsets {
            let (kind, wheel) = (o.event.kind.name(), o.event.wheel.name());
            // At the end of the detecting step (see `markers`).
            let t_step = o.event.step as f64 * scenario.solver.dt;
            events.markers.push(
                t_step,
                o.event.step as i64,
                (f32x3(&o.event.p_contact_deck), format!("{kind} {wheel}")),
            );
            events.log.push(
                o.event.t,
                o.event.step as i64,
                (
                    format!(
                        "sim {kind} of wheel {wheel} at t = {:.4} s, roll {:.3}°, pitch {:.3}°",
                        o.event.t,
                        o.attitude.roll.to_degrees(),
                        o.attitude.pitch.to_degrees()
                    ),
                    TextLogLevel::from(TextLogLevel::WARN),
                ),
            );
        }
        if let (Some(f), Some((t, step))) = (end.failure, last) {
            events.log.push(
                t,
                step as i64,
                (f.to_string(), TextLogLevel::from(TextLogLevel::ERROR)),
            );
        }
        let o = end.outcome;
        if let (Some(line), Some(t)) = (o.describe(), o.t_s) {
            events.log.push(
                t,
                (t / scenario.solver.dt).round() as i64,
                (
                    format!("outcome: {line}"),
                    TextLogLevel::from(TextLogLevel::WARN),
                ),
            );
        }
        if let Some(t) = o.body_contact_t_s {
            events.log.push(
                t,
                (t / scenario.solver.dt).round() as i64,
                (
                    format!("the airframe touches the deck at t = {t:.4} s"),
                    TextLogLevel::from(TextLogLevel::WARN),
                ),
            );
        }
        for z in &cmp.zero_crossings {
            events.log.push(
                z.t,
                (z.t / scenario.solver.dt).ceil() as i64,
                (
                    format!(
                        "analytic ROS {} ({}) crosses 0 at t = {:.4} s, roll {:.3}°, pitch {:.3}°",
                        z.mode.name(),
                        z.fidelity.name(),
                        z.t,
                        z.attitude.roll.to_degrees(),
                        z.attitude.pitch.to_degrees()
                    ),
                    TextLogLevel::from(TextLogLevel::INFO),
                ),
            );
        }
        events.log = events.log.sorted_by_time();
        events
    }
}

/// The events, sent as columns like the rest.
///
/// The markers are one entity, `world/deck/onsets`, whose row at each onset holds every onset so far (one chunk,
/// and the markers stay on the deck as they accumulate); the text log is one entity, `events`.
pub(super) fn log_events(rec: &Recording, events: &Events) -> RecResult {
    let rows = &events.markers;
    if !rows.items.is_empty() {
        let n = rows.items.len();
        let so_far = || (1..=n).flat_map(|k| rows.items[..k].iter());
        rec.send_columns(
            "world/deck/onsets",
            rows.columns(),
            Points3D::new(so_far().map(|i| i.0))
                .with_labels(so_far().map(|i| i.1.clone()))
                .columns(1..=n)?,
        )?;
    }
    let rows = &events.log;
    if !rows.items.is_empty() {
        rec.send_columns(
            "events",
            rows.columns(),
            TextLog::update_fields()
                .with_many_text(rows.items.iter().map(|i| i.0.clone()))
                .with_many_level(rows.items.iter().map(|i| i.1.clone()))
                .columns_of_unit_batches()?,
        )?;
    }
    Ok(())
}
