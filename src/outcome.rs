//! What happens after an onset: the run goes on until the helicopter has tipped over, slid, or recovered, and
//! the outcome is classified from the simulation's own state (the quasi-static criterion says only when ROS
//! reaches 0; this says whether that mattered).
//!
//! An **episode** starts at a settled onset (an unload, lift-off, slip or capsize event outside the settling
//! windows) and ends in one of:
//! - `tipped_over`: the body turned relative to the deck, about a tipping axis whose lifting wheel is off the deck,
//!   past that axis's static tip-over angle — the CoG over the line through the two wheels' sphere centres, where
//!   gravity alone turns it further over (`references::RockingBody::tip_over_angle`);
//! - `slid` with `edge = off_deck | into_net`: a wheel's contact point left the deck (beyond the net, or onto it);
//! - `recovered`: every wheel back on the deck and the body within 1° of its initial pose relative to the deck,
//!   held for 0.5 s, and no wheel carried more than 0.1 m; or `slid` when one was (a slide that stopped);
//! - `undecided` (or `slid` if a wheel was carried more than 0.1 m): `after_onset_s` ran out.
//!
//! A recovered episode lets the run go on (a sea state brings the next onset); every other outcome ends it. The
//! run's outcome is the most severe episode's. The run may go past the scenario's duration to finish an episode
//! (at most `after_onset_s` after its onset).

use crate::modes::Mode;
use crate::runner::Sample;
use helistab_analytic::references::RockingBody;
use helistab_analytic::{Fidelity, TipAxis};
use helistab_models::{DeckRegion, HelicopterModel, Helideck};
use helistab_sim::{OnsetEvent, OnsetKind};
use nalgebra::{UnitQuaternion, Vector2, Vector3};
use serde::{Deserialize, Serialize};

/// Distance a wheel must be carried over the deck for a slide, m.
pub const SLIDE_M: f64 = 0.1;
/// How long a recovery must hold, s.
pub const RECOVERY_HOLD_S: f64 = 0.5;
/// The body's tilt relative to the deck under which it has recovered, degrees.
pub const RECOVERED_TILT_DEG: f64 = 1.0;
/// A wheel's speed over the deck under which it stands still, m/s (a recovered helicopter is not sliding).
pub const STILL_M_S: f64 = 0.01;
/// How long a run goes on after a decisive outcome, s (enough to show it in a recording).
pub const OUTCOME_MARGIN_S: f64 = 0.5;

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OutcomeKind {
    // In order of severity.
    Recovered,
    Undecided,
    Slid,
    TippedOver,
}

impl OutcomeKind {
    pub fn name(self) -> &'static str {
        match self {
            OutcomeKind::Recovered => "recovered",
            OutcomeKind::Undecided => "undecided",
            OutcomeKind::Slid => "slid",
            OutcomeKind::TippedOver => "tipped_over",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Edge {
    IntoNet,
    OffDeck,
}

impl Edge {
    pub fn name(self) -> &'static str {
        match self {
            Edge::IntoNet => "into_net",
            Edge::OffDeck => "off_deck",
        }
    }
}

/// The outcome of a run (`summary.json`'s `outcome`; schema in `docs/outputs.md`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Outcome {
    /// None when the run had no settled onset.
    pub kind: Option<OutcomeKind>,
    /// When the most severe episode was decided, s.
    pub t_s: Option<f64>,
    /// The first settled onset, s.
    pub onset_t_s: Option<f64>,
    /// Episodes (settled onsets followed to their outcome).
    pub episodes: usize,
    /// The axis it tipped over about (`NS`, `NP`, `PS`).
    pub axis: Option<String>,
    /// Where the slide took it, when it reached the deck's edge.
    pub edge: Option<Edge>,
    /// Largest distance any wheel slid over the deck (the path of the body's material point at its contact while the
    /// wheel is on the deck: rolling and hopping are not sliding), m.
    pub slide_distance_m: f64,
    /// Largest sliding speed of a wheel over the deck, m/s.
    pub peak_slide_speed_m_s: f64,
    /// Largest tilt of the body relative to the deck (from its initial pose), degrees.
    pub max_tilt_rel_deg: f64,
    /// The body's yaw relative to the deck at the end (from its initial heading), degrees.
    pub yaw_deg: f64,
    /// Largest height of a wheel's lowest point above the deck, m.
    pub max_wheel_lift_m: f64,
    /// The first contact of the airframe (not a wheel) with the deck, s.
    pub body_contact_t_s: Option<f64>,
    /// Per mode (`tip_NS` …): time with the rigid-body quasi-static ROS < 0, s.
    pub negative_ros_s: std::collections::BTreeMap<String, f64>,
    /// Per mode: ∫ −ROS dt over those spans, s.
    pub negative_ros_impulse: std::collections::BTreeMap<String, f64>,
}

impl Outcome {
    /// One line for people: `tipped_over about NP at 20.804 s (onset 3.299 s, 3 episodes): slide 0.024 m, tilt 73.9°,
    /// wheel lift 2.413 m`; None without an onset.
    pub fn describe(&self) -> Option<String> {
        let (kind, t0) = (self.kind?, self.onset_t_s?);
        let episodes = self.episodes;
        Some(format!(
            "{}{}{} at {:.3} s (onset {t0:.3} s, {episodes} episode{}): slide {:.3} m, tilt {:.1}°, wheel lift {:.3} m",
            kind.name(),
            self.axis.as_ref().map(|a| format!(" about {a}")).unwrap_or_default(),
            match self.edge {
                Some(Edge::OffDeck) => " off the deck",
                Some(Edge::IntoNet) => " into the net",
                None => "",
            },
            self.t_s.unwrap_or(t0),
            if episodes == 1 { "" } else { "s" },
            self.slide_distance_m,
            self.max_tilt_rel_deg,
            self.max_wheel_lift_m,
        ))
    }
}

/// Per tipping axis: its direction in the body frame, signed so that a positive turn lifts its lifting wheel, and
/// its tip-over angle.
struct AxisWatch {
    axis: TipAxis,
    e_body: Vector3<f64>,
    tip_over: f64,
}

/// The last step's time, body pose on the deck and which wheels were on it.
struct LastStep {
    t: f64,
    iso_deck_body: nalgebra::Isometry3<f64>,
    on: [bool; 3],
    /// Per wheel: its footprint's displacement since the start (tyres), deck frame.
    slip_deck: [Vector3<f64>; 3],
}

/// What the runner should do after a sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Verdict {
    Continue,
    /// Stop once this time is reached (a decisive outcome plus the margin, or the end of an episode's time).
    StopAt(f64),
}

/// The thresholds an episode is judged by (the scenario's `[onset]` and `[outcome]`, and its settling window).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EpisodeRules {
    /// A wheel is off the deck past this gap, m.
    pub liftoff_gap_m: f64,
    /// A wheel has unloaded at this normal force, N.
    pub unload_n: f64,
    /// Time an episode has to be decided, s.
    pub after_onset_s: f64,
    /// An onset within this time after the start or a jump of the deck's velocity is the contacts ringing, s.
    pub settle_s: f64,
}

/// Follows a run sample by sample.
pub struct OutcomeTracker<'a> {
    helideck: &'a Helideck,
    axes: Vec<AxisWatch>,
    q_deck_body0: UnitQuaternion<f64>,
    rules: EpisodeRules,
    transients: Vec<f64>,
    onsets_seen: usize,
    /// The open episode's onset time.
    episode: Option<f64>,
    /// Start of the current run of recovered samples.
    recovering_since: Option<f64>,
    worst: Option<(OutcomeKind, f64, Option<&'static str>, Option<Edge>)>,
    stop_at: Option<f64>,
    last: Option<LastStep>,
    /// Per wheel: the distance it slid over the deck, m.
    slid_path: [f64; 3],
    /// On tyres a wheel slides where its footprint does: the hub's motion over the deck is mostly the tyre's
    /// elastic deflection, which comes back.
    tyres: bool,
    /// Per mode (`Mode::index`): the time with the rigid-body ROS < 0, s, and ∫ −ROS dt over it, s.
    negative_ros: [(f64, f64); 5],
    out: Outcome,
}

impl<'a> OutcomeTracker<'a> {
    /// The helicopter `model` standing on `helideck` with its body turned by `q_deck_body0` relative to the deck;
    /// `transients`: the deck's velocity jumps (each starts a settling window, as the start does).
    pub fn new(
        model: &HelicopterModel,
        helideck: &'a Helideck,
        q_deck_body0: UnitQuaternion<f64>,
        rules: EpisodeRules,
        transients: Vec<f64>,
    ) -> Self {
        let geometry = model.geometry();
        let axes = TipAxis::ALL
            .iter()
            .map(|&axis| {
                let ax = geometry.axis(axis);
                let (a, b) = axis.pivots();
                let radius = 0.5 * (model.wheel(a).radius + model.wheel(b).radius);
                let body =
                    RockingBody::about(geometry, &model.inertia_cog_body, model.mass, axis, radius);
                AxisWatch {
                    axis,
                    // The geometry's e is restoring (a positive moment presses the lifting wheel down).
                    e_body: -ax.e_body,
                    tip_over: body.tip_over_angle(),
                }
            })
            .collect();
        OutcomeTracker {
            helideck,
            axes,
            q_deck_body0,
            rules,
            transients,
            onsets_seen: 0,
            episode: None,
            recovering_since: None,
            worst: None,
            stop_at: None,
            last: None,
            slid_path: [0.0; 3],
            tyres: model.tyres.is_some(),
            negative_ros: [(0.0, 0.0); 5],
            out: OutcomeTracker::empty(),
        }
    }

    /// The outcome of a run that never started.
    pub fn empty() -> Outcome {
        Outcome {
            kind: None,
            t_s: None,
            onset_t_s: None,
            episodes: 0,
            axis: None,
            edge: None,
            slide_distance_m: 0.0,
            peak_slide_speed_m_s: 0.0,
            max_tilt_rel_deg: 0.0,
            yaw_deg: 0.0,
            max_wheel_lift_m: 0.0,
            body_contact_t_s: None,
            negative_ros_s: per_mode([0.0; 5]),
            negative_ros_impulse: per_mode([0.0; 5]),
        }
    }

    fn settled(&self, t: f64) -> bool {
        self.transients
            .iter()
            .chain(std::iter::once(&0.0))
            .all(|&tj| !(t >= tj && t < tj + self.rules.settle_s))
    }

    /// Whether a settled onset has happened.
    pub fn had_onset(&self) -> bool {
        self.out.onset_t_s.is_some()
    }

    /// Whether the run must go on past its planned end at time `t`: an episode is open.
    pub fn wants_more(&self, t: f64) -> bool {
        self.stop_at.is_none()
            && self
                .episode
                .is_some_and(|t0| t < t0 + self.rules.after_onset_s)
    }

    /// Takes the next sample and the onsets detected up to its step; says whether the run should stop.
    pub fn push(&mut self, s: &Sample, onsets: &[OnsetEvent], dt: f64) -> Verdict {
        let r = &s.sim;
        let t = r.t;
        for mode in Mode::ALL {
            let ros = s.analytic.ros[Fidelity::RigidBody as usize].get(mode);
            if let Some(v) = ros.filter(|v| *v < 0.0) {
                self.negative_ros[mode.index()].0 += dt;
                self.negative_ros[mode.index()].1 -= v * dt;
            }
        }
        // The body relative to its initial pose on the deck.
        let iso_deck_body = r.iso_deck_body();
        let q_rel = self.q_deck_body0.inverse() * iso_deck_body.rotation;
        let z_rel = q_rel * Vector3::z();
        let tilt = z_rel.z.clamp(-1.0, 1.0).acos();
        let x_rel = q_rel * Vector3::x();
        let o = &mut self.out;
        o.max_tilt_rel_deg = o.max_tilt_rel_deg.max(tilt.to_degrees());
        o.yaw_deg = x_rel.y.atan2(x_rel.x).to_degrees();
        let contacts = r.wheels.map(|w| w.p_contact_deck);
        let on = r.wheels.map(|w| w.gap < self.rules.liftoff_gap_m);
        for w in &r.wheels {
            o.max_wheel_lift_m = o.max_wheel_lift_m.max(w.gap);
        }
        // Slip over the step, for a wheel on the deck at both ends of it (a wheel that hops lands elsewhere without
        // sliding): on a rigid wheel the motion over the deck of the body's material point at its contact (a rolling
        // sphere's contact point moves, its material point does not); on a tyre its footprint's.
        let mut fastest = 0.0f64;
        let slip_deck = r.wheels.map(|w| w.slip_deck);
        if let Some(last) = &self.last {
            for i in 0..3 {
                if on[i] && last.on[i] && t > last.t {
                    let mut d = if self.tyres {
                        slip_deck[i] - last.slip_deck[i]
                    } else {
                        let p_body = iso_deck_body.inverse() * nalgebra::Point3::from(contacts[i]);
                        contacts[i] - (last.iso_deck_body * p_body).coords
                    };
                    d.z = 0.0;
                    self.slid_path[i] += d.norm();
                    fastest = fastest.max(d.norm() / (t - last.t));
                }
            }
        }
        o.slide_distance_m = self
            .slid_path
            .iter()
            .copied()
            .fold(o.slide_distance_m, f64::max);
        o.peak_slide_speed_m_s = o.peak_slide_speed_m_s.max(fastest);
        self.last = Some(LastStep {
            t,
            iso_deck_body,
            on,
            slip_deck,
        });
        if r.body_contact_n > 0.0 && o.body_contact_t_s.is_none() {
            o.body_contact_t_s = Some(t);
        }
        for e in &onsets[self.onsets_seen.min(onsets.len())..] {
            let counts = e.kind == OnsetKind::Capsize || self.settled(e.t);
            if counts && self.episode.is_none() && self.stop_at.is_none() {
                self.episode = Some(e.t);
                self.recovering_since = None;
                self.out.episodes += 1;
                self.out.onset_t_s.get_or_insert(e.t);
            }
        }
        self.onsets_seen = onsets.len();
        if let Some(t_stop) = self.stop_at {
            return Verdict::StopAt(t_stop);
        }
        let Some(t0) = self.episode else {
            return Verdict::Continue;
        };
        // Tipped over: about an axis whose lifting wheel is off, past its tip-over angle.
        let rotvec = q_rel.scaled_axis();
        for a in &self.axes {
            let lifted = r.wheels[a.axis.lifting_wheel().index()].gap > self.rules.liftoff_gap_m;
            if lifted && rotvec.dot(&a.e_body) > a.tip_over {
                return self.decide(OutcomeKind::TippedOver, t, Some(a.axis.name()), None, true);
            }
        }
        // Off the deck, or into the net.
        let worst_region = contacts
            .iter()
            .map(|p| self.helideck.region(&Vector2::new(p.x, p.y)))
            .max()
            .unwrap_or(DeckRegion::Deck);
        let edge = match worst_region {
            DeckRegion::Deck => None,
            DeckRegion::Net => Some(Edge::IntoNet),
            DeckRegion::Outside => Some(Edge::OffDeck),
        };
        if edge.is_some() {
            return self.decide(OutcomeKind::Slid, t, None, edge, true);
        }
        let slid = self.out.slide_distance_m > SLIDE_M;
        // Back on the deck as the onset detector re-arms: loaded past twice the unload threshold, gap under half the
        // lift-off gap.
        let on_deck = r.wheels.iter().all(|w| {
            w.gap < 0.5 * self.rules.liftoff_gap_m
                && w.normal > 2.0 * self.rules.unload_n.max(0.0)
                && w.normal > 0.0
        });
        if on_deck && tilt < RECOVERED_TILT_DEG.to_radians() && fastest < STILL_M_S {
            let since = *self.recovering_since.get_or_insert(t);
            if t - since >= RECOVERY_HOLD_S {
                let kind = if slid {
                    OutcomeKind::Slid
                } else {
                    OutcomeKind::Recovered
                };
                return self.decide(kind, t, None, None, slid);
            }
        } else {
            self.recovering_since = None;
        }
        if t >= t0 + self.rules.after_onset_s {
            let kind = if slid {
                OutcomeKind::Slid
            } else {
                OutcomeKind::Undecided
            };
            return self.decide(kind, t, None, None, true);
        }
        Verdict::Continue
    }

    /// Ends the open episode with `kind`; a terminal one ends the run after the margin.
    fn decide(
        &mut self,
        kind: OutcomeKind,
        t: f64,
        axis: Option<&'static str>,
        edge: Option<Edge>,
        terminal: bool,
    ) -> Verdict {
        self.episode = None;
        self.recovering_since = None;
        if self.worst.is_none_or(|(k, _, _, e)| (kind, edge) > (k, e)) {
            self.worst = Some((kind, t, axis, edge));
        }
        if terminal {
            let stop = if kind == OutcomeKind::Undecided {
                t
            } else {
                t + OUTCOME_MARGIN_S
            };
            self.stop_at = Some(stop);
            return Verdict::StopAt(stop);
        }
        Verdict::Continue
    }

    /// The outcome; an episode still open when the run ended is `undecided` (or `slid`).
    pub fn finish(mut self, t_end: f64) -> Outcome {
        if self.episode.is_some() {
            let kind = if self.out.slide_distance_m > SLIDE_M {
                OutcomeKind::Slid
            } else {
                OutcomeKind::Undecided
            };
            self.decide(kind, t_end, None, None, true);
        }
        self.out.negative_ros_s = per_mode(self.negative_ros.map(|n| n.0));
        self.out.negative_ros_impulse = per_mode(self.negative_ros.map(|n| n.1));
        if let Some((kind, t, axis, edge)) = self.worst {
            self.out.kind = Some(kind);
            self.out.t_s = Some(t);
            self.out.axis = axis.map(String::from);
            self.out.edge = edge;
        }
        self.out
    }
}

/// Per-mode values by the mode's name (`summary.json`'s maps), from an array in `Mode::index` order.
fn per_mode(values: [f64; 5]) -> std::collections::BTreeMap<String, f64> {
    Mode::ALL
        .iter()
        .map(|m| (m.name().to_string(), values[m.index()]))
        .collect()
}
