//! What kept a record's samples out of the display, as spans for `hms_summary.json`: rows the reader faulted
//! (missing cells, values the instrument cannot read, a clock that goes back), gaps, and stuck channels.
//!
//! A channel is stuck when it repeats a bit-identical value for longer than its own time: a live sensor's noise
//! changes its last digit, but a ship's heading on a steady course, or a wind speed rounded to a logger's
//! resolution, can legitimately hold for a while ([`stuck_after_s`]).

use serde::Serialize;

/// How long a channel may repeat a bit-identical value before it is taken as stuck, s.
pub fn stuck_after_s(channel: &str) -> f64 {
    match channel {
        "heading_deg" => 600.0,
        "speed_m_s" | "w_m_s" => 60.0,
        "from_deg" => 300.0,
        _ => 5.0,
    }
}

/// One span of samples kept out, for one reason.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct QualitySpan {
    /// `mru` or `anemometer`.
    pub source: &'static str,
    /// `fault`, `gap` or `stuck`.
    pub kind: &'static str,
    pub column: String,
    pub reason: String,
    pub from_s: f64,
    pub to_s: f64,
    /// The first row's file line, and how many rows the span holds (0 for a gap).
    pub first_line: u64,
    pub rows: u64,
}

/// The spans found so far. Consecutive rows kept out for the same reason extend one span.
#[derive(Debug, Default)]
pub struct Quality {
    pub spans: Vec<QualitySpan>,
}

impl Quality {
    #[allow(clippy::too_many_arguments)]
    pub fn note(
        &mut self,
        source: &'static str,
        kind: &'static str,
        column: &str,
        reason: &str,
        t: f64,
        line: u64,
    ) {
        if let Some(s) = self.spans.iter_mut().rev().find(|s| s.source == source) {
            if s.kind == kind && s.column == column && s.reason == reason && kind != "gap" {
                s.to_s = s.to_s.max(t);
                s.rows += 1;
                return;
            }
        }
        self.spans.push(QualitySpan {
            source,
            kind,
            column: column.to_string(),
            reason: reason.to_string(),
            from_s: t,
            to_s: t,
            first_line: line,
            rows: u64::from(kind != "gap"),
        });
    }

    pub fn gap(&mut self, source: &'static str, from_s: f64, to_s: f64, line: u64) {
        self.note(source, "gap", "time_s", "no sample", from_s, line);
        if let Some(s) = self.spans.last_mut() {
            s.to_s = to_s;
        }
    }
}

/// Per-channel watch for bit-identical repeats.
#[derive(Debug, Clone)]
pub struct StuckWatch {
    channels: Vec<(String, f64)>,
    /// (value's bits, since when) per channel.
    held: Vec<Option<(u64, f64)>>,
}

impl StuckWatch {
    pub fn new(channels: &[String]) -> Self {
        StuckWatch {
            channels: channels
                .iter()
                .map(|c| (c.clone(), stuck_after_s(c)))
                .collect(),
            held: vec![None; channels.len()],
        }
    }

    /// The row's `values` (one per channel) at `t`; the first channel stuck, with how long it has held.
    pub fn push(&mut self, t: f64, values: &[f64]) -> Option<(&str, f64)> {
        let mut stuck = None;
        for (k, &v) in values.iter().enumerate() {
            let bits = v.to_bits();
            let since = match self.held[k] {
                Some((b, since)) if b == bits => since,
                _ => {
                    self.held[k] = Some((bits, t));
                    t
                }
            };
            if stuck.is_none() && t - since > self.channels[k].1 {
                stuck = Some((self.channels[k].0.as_str(), t - since));
            }
        }
        stuck
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A channel repeating its value is stuck only past its own time; a change of the last digit restarts it.
    #[test]
    fn a_bit_identical_channel_is_stuck_only_past_its_time() {
        let mut w = StuckWatch::new(&["roll_deg".into(), "heading_deg".into()]);
        for k in 0..=10 {
            let t = k as f64 * 0.5;
            assert_eq!(w.push(t, &[1.25, 90.0]), None, "{t}");
        }
        assert_eq!(w.push(5.5, &[1.25, 90.0]), Some(("roll_deg", 5.5)));
        assert_eq!(w.push(6.0, &[1.251, 90.0]), None);
        // The heading holds for 600 s before it is stuck.
        assert_eq!(w.push(590.0, &[1.252, 90.0]), None);
        assert_eq!(w.push(600.5, &[1.253, 90.0]), Some(("heading_deg", 600.5)));
    }

    #[test]
    fn consecutive_faults_for_one_reason_make_one_span() {
        let mut q = Quality::default();
        q.note("mru", "fault", "roll_deg", "NaN", 1.0, 3);
        q.note("mru", "fault", "roll_deg", "NaN", 1.5, 4);
        q.note("anemometer", "fault", "speed_m_s", "NaN", 1.6, 9);
        q.note("mru", "fault", "roll_deg", "NaN", 2.0, 5);
        q.note("mru", "stuck", "pitch_deg", "stuck", 9.0, 20);
        assert_eq!(q.spans.len(), 3);
        assert_eq!(
            (q.spans[0].from_s, q.spans[0].to_s, q.spans[0].rows),
            (1.0, 2.0, 3)
        );
        assert_eq!(q.spans[0].first_line, 3);
    }
}
