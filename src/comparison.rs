//! Comparing the simulation with the analytic model, mode by mode (see [`crate::modes`]).
//!
//! For every mode: the analytic ROS's first zero crossing in each inertia model, and the simulation's onset — the
//! first zero crossing of the ROS computed from the measured wheel forces. For a tipping mode that is exactly the
//! unload of its lifting wheel (F_RC = 0 ⇔ ROS = 0, Eq. 16); for a sliding mode it is the moment the measured
//! friction reaches the available friction, which comes before any slip can be seen (the 1 mm `slip` event lags it
//! by the time the helicopter needs to slide 1 mm). Analytic crossings are bracketed on the step samples and
//! refined by bisection on the analytic model itself (a smooth function of time); sim crossings are interpolated
//! from the last two positive samples (the measured ROS is clipped at 0 with its wheel force). Crossings and onsets
//! inside a settling window (`settle_s` after the start and after every jump of the deck velocity) are the contacts
//! ringing, not failures: they are reported, not compared.
//!
//! A sliding mode's sim onset is the earlier of that crossing and the first `slip` event (a contact point displaced
//! 1 mm along the deck). Once a wheel slides its friction stays at μ·N, so under loads other than deck tilt the
//! measured friction can balance the loads to the last instant and the friction-derived ROS need not reach zero
//! before the helicopter slides; the displacement then is the evidence. The slip event lags the true onset by the
//! time the helicopter needs to slide 1 mm: under a load excess growing at rate j (m/s³ of acceleration per
//! second) that is (6·1 mm / j)^(1/3), a few tenths of a second for slow ramps, which scenarios state in their
//! onset-time tolerance. A slip after a tipping onset (on either side) is the tipping's consequence, not compared.
//!
//! Only the first failure is compared: crossings later than `settle_s` after the first crossing of any mode (on
//! either side) belong to a helicopter that is already rolling over or sliding, which is no longer quasi-static;
//! they are reported, not compared. ROS is compared up to the first onset on either side (a simulated onset or the
//! compared model's first zero crossing), leaving out a settling window
//! (`settle_s`) after the start and after every jump of the deck velocity, where the contacts ring.
//!
//! The simulation is compared with the rigid-body model always, and with the paper's point-mass model too when the
//! scenario gives tolerances for it (`[agreement.point_mass]`): each comparison has its own first failure and
//! windows, and the simulation's crossings are the same in both.

use crate::band_split::{BandSplit, Split};
use crate::modes::Mode;
use crate::quasi_static::QuasiStatic;
use crate::runner::{Run, Sample};
use crate::scenario::{Agreement, Tolerances};
use helistab_analytic::Fidelity;
use helistab_models::{DeckAttitude, DeckMotion};
use helistab_sim::{extrapolated_crossing, OnsetEvent};

/// First time a mode's ROS crosses zero in one analytic model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZeroCrossing {
    pub mode: Mode,
    pub fidelity: Fidelity,
    pub t: f64,
    pub attitude: DeckAttitude,
}

/// A simulated onset event (unload, lift-off, slip) with the deck attitude at its time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Onset {
    pub event: OnsetEvent,
    pub attitude: DeckAttitude,
}

/// Agreement of one mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeAgreement {
    pub mode: Mode,
    /// The analytic model the simulation is compared with.
    pub model: Fidelity,
    /// max |ROS_sim − ROS_analytic(model)| between the settling windows and the first onset; None where it is not
    /// defined: no sample was compared, or the simulated helicopter was off its wheels when comparing began (thrown
    /// within the first settling window, where a difference compares a tumbling body with statics).
    pub ros_max_abs_diff: Option<f64>,
    /// Step-to-step alternation of ROS_sim − ROS_analytic(model) over the same samples, while ROS_sim > 0: the RMS
    /// of ¼(e[k+1] − 2e[k] + e[k−1]), which reads a for an alternation of ±a and removes a smooth departure; none
    /// without three consecutive samples.
    pub chatter: Option<f64>,
    /// The compared analytic crossing, s.
    pub analytic_t: Option<f64>,
    /// The compared sim crossing (ROS from measured forces), s.
    pub sim_t: Option<f64>,
    /// Sim − analytic crossing time, s.
    pub onset_dt: Option<f64>,
    /// Deck inclination at the sim crossing − at the analytic crossing, rad.
    pub onset_dangle: Option<f64>,
    pub pass: bool,
    pub reason: Option<&'static str>,
    /// The scenario expects this mode to disagree (its finding); `pass` then means it did.
    pub expected_disagreement: bool,
}

/// The reason of a mode whose ROS_sim departs from its analytic model beyond `ros_max_abs`.
pub const ROS_BEYOND_TOLERANCE: &str = "ROS_sim departs from the analytic ROS beyond ros_max_abs";

#[derive(Debug, Clone)]
pub struct Comparison {
    /// Half the largest change of the rigid-body model's tipping ROS from one step to the next over the compared
    /// samples: on the kinematic deck the step's contact forces belong to its start, half a step before the model
    /// they are compared with, and this is what that costs.
    pub half_step_change: f64,
    pub zero_crossings: Vec<ZeroCrossing>,
    /// Zero crossings of the sim-derived ROS, per mode (first only).
    pub sim_crossings: Vec<ZeroCrossing>,
    pub onsets: Vec<Onset>,
    pub modes: Vec<ModeAgreement>,
    /// ROS_sim − ROS_rigid split at the quasi-static band's edge, and the inputs' content above it.
    pub residual_split: ResidualSplit,
}

/// The residual of each mode against the rigid-body model over the compared samples, split at `band_hz`: below
/// it what the quasi-static model should represent, above it the helicopter's own dynamic response on its
/// undercarriage, which it cannot. Beside it the inputs' content above the band: the deck's motion severity (MMS)
/// and the aerodynamic force over the weight.
#[derive(Debug, Clone)]
pub struct ResidualSplit {
    pub band_hz: f64,
    /// Per mode (`Mode::ALL` order), when it was compared.
    pub modes: Vec<(Mode, Split)>,
    pub deck_mms: Split,
    pub aero_over_weight: Split,
}

/// The quasi-static band's edge of a type, Hz: half its lowest rocking mode on its tyres and oleos (the dynamic
/// amplification 1/(1 − (f/f₁)²) is 1.33 there), or 0.5 Hz on rigid wheels, whose rocking on rapier's contacts is
/// far above any deck or gust content.
pub fn quasi_static_band_hz(model: &helistab_models::HelicopterModel, g: f64) -> f64 {
    const RIGID_BAND_HZ: f64 = 0.5;
    let Some(mounts) = helistab_sim::tyre_mounts(model, g) else {
        return RIGID_BAND_HZ;
    };
    helistab_analytic::rocking_modes(model.mass, &model.inertia_cog_body, &mounts)
        .first()
        .map_or(RIGID_BAND_HZ, |m| 0.5 * m.frequency_hz)
}

impl Comparison {
    pub fn pass(&self) -> bool {
        self.modes.iter().all(|m| m.pass)
    }
}

/// The deck's inclination: the angle between its normal and the world vertical, rad.
pub fn inclination(attitude: &DeckAttitude) -> f64 {
    let z = attitude.to_rotation() * nalgebra::Vector3::z();
    z.z.clamp(-1.0, 1.0).acos()
}

/// The friction-derived sliding ROS at which the simulation is taken to slide: friction at its cone reads 0 only to
/// within rapier's projection onto the cone — measured on `reference/tilt_ramp_slide` at the onset: −1.3e-4 on the
/// kinematic deck (the friction impulses slightly outside the cone), +4e-8 in the deck frame (on it), where a
/// threshold of 0 was never crossed. 1e-5 of ROS is 0.3 ms on that ramp.
pub const SLIDE_SATURATION: f64 = 1e-5;

/// The comparison of a whole run whose samples are all at hand.
pub fn compare<'a>(
    run: &Run,
    samples: impl IntoIterator<Item = &'a Sample>,
    analytic: &QuasiStatic,
    motion: &dyn DeckMotion,
    tol: &Agreement,
) -> Comparison {
    let mut comparator = Comparator::new(analytic, motion, tol);
    for s in samples {
        // The onsets detected up to this sample's step, as the run hands them on.
        let known = run.onsets.partition_point(|e| e.step <= s.sim.step);
        comparator.push(s, &run.onsets[..known]);
    }
    comparator.finish(run)
}

/// The comparison built while the run goes on: fed every sample in order with the onsets detected so far, it keeps
/// only each mode's crossing bracket and the running maxima of |ROS_sim − ROS_analytic|, so that a run of any
/// length is compared in constant memory, with the same result as a pass over all its samples.
///
/// The maxima count the samples that end before the first onset on either side (`s.sim.t < t_first_onset`), which
/// is known only once it has happened. Every onset and crossing found at a sample is dated no earlier than the
/// sample before's midpoint (an unload and a sim crossing are extrapolated from the last two samples above 0 and
/// clamped to them, an analytic crossing is bisected between the last positive sample and this one), so a sample
/// that ended before the latest midpoint is decided for good: it is held back until then, no longer.
pub struct Comparator<'a> {
    analytic: &'a QuasiStatic<'a>,
    motion: &'a dyn DeckMotion,
    tol: &'a Agreement,
    /// Start times of the settling windows: the run's start and every jump of the deck velocity.
    transients: Vec<f64>,
    /// Per fidelity and mode: the last positive sample's midpoint, then the refined first crossing.
    analytic_brackets: [[Bracket<f64>; 5]; 2],
    /// Per mode: the last two positive (t_mid, ROS_sim), then the first crossing.
    sim_brackets: [Bracket<LastTwo>; 5],
    /// Onsets seen so far (a prefix of the run's list).
    onsets_seen: usize,
    /// The earliest settled onset so far, or capsize (settled or not: nothing quasi-static is left after it), s.
    t_first_settled_onset: f64,
    /// Samples not yet decided.
    pending: std::collections::VecDeque<Pending>,
    /// Per fidelity and mode: max |ROS_sim − ROS_analytic| over the decided samples before the first onset; None
    /// until one is compared.
    ros_max_abs_diff: [[Option<f64>; 5]; 2],
    /// Per fidelity: whether the simulated helicopter stood on all its wheels (every tipping ROS_sim > 0) at the
    /// first compared sample; None before it. One thrown off its wheels in a settling window is compared with
    /// nothing quasi-static.
    started_standing: [Option<bool>; 2],
    /// Per fidelity and mode: the chatter's sum of squares and count, and the last two compared e.
    chatter: [[Chatter; 5]; 2],
    /// The rigid-body ROS of the last compared sample, and the largest change from one to the next.
    last_rigid: Option<[Option<f64>; 5]>,
    max_step_change: f64,
    band_hz: f64,
    /// Per mode, ROS_sim − ROS_rigid; the deck's MMS; the aerodynamic force over the weight.
    residual_bands: [BandSplit; 5],
    mms_band: BandSplit,
    aero_band: BandSplit,
}

/// What a sample leaves for the decision whether it is compared (it ended before the first onset).
#[derive(Debug, Clone, Copy)]
struct Pending {
    t_end: f64,
    /// Outside every settling window.
    settled: bool,
    /// ROS_sim − ROS_analytic per fidelity and mode.
    diff: [[Option<f64>; 5]; 2],
    ros_sim: [Option<f64>; 5],
    ros_rigid: [Option<f64>; 5],
}

/// The step-to-step alternation of one mode's e = ROS_sim − ROS_analytic.
#[derive(Debug, Clone, Copy, Default)]
struct Chatter {
    sum_sq: f64,
    n: usize,
    last: [Option<f64>; 2],
}

impl Chatter {
    /// The next compared e (`None`: undefined, or the mode's ROS_sim at 0, which breaks the run of samples).
    fn push(&mut self, e: Option<f64>) {
        if let ([Some(a), Some(b)], Some(c)) = (self.last, e) {
            let d2 = 0.25 * (c - 2.0 * b + a);
            self.sum_sq += d2 * d2;
            self.n += 1;
        }
        self.last = [self.last[1], e];
    }

    fn rms(&self) -> Option<f64> {
        (self.n > 0).then(|| (self.sum_sq / self.n as f64).sqrt())
    }
}

/// The last two positive samples of a mode's ROS_sim, (t_mid, ROS).
type LastTwo = [Option<(f64, f64)>; 2];

/// A first crossing being looked for: what it needs of the samples so far, until it is found.
#[derive(Debug, Clone, Copy)]
enum Bracket<T> {
    Open(T),
    Found(f64),
}

impl<T> Bracket<T> {
    fn found(&self) -> Option<f64> {
        match self {
            Bracket::Found(t) => Some(*t),
            Bracket::Open(_) => None,
        }
    }
}

impl<'a> Comparator<'a> {
    pub fn new(
        analytic: &'a QuasiStatic<'a>,
        motion: &'a dyn DeckMotion,
        tol: &'a Agreement,
    ) -> Self {
        let mut transients = motion.velocity_jumps();
        transients.push(0.0);
        let g = analytic.g_world.norm();
        let band_hz = quasi_static_band_hz(analytic.model, g);
        let dt = analytic.dt;
        Comparator {
            band_hz,
            residual_bands: std::array::from_fn(|_| BandSplit::new(band_hz, dt)),
            mms_band: BandSplit::new(band_hz, dt),
            aero_band: BandSplit::new(band_hz, dt),
            analytic,
            motion,
            tol,
            transients,
            analytic_brackets: [[Bracket::Open(f64::NAN); 5]; 2],
            sim_brackets: [Bracket::Open([None, None]); 5],
            onsets_seen: 0,
            t_first_settled_onset: f64::INFINITY,
            pending: std::collections::VecDeque::new(),
            ros_max_abs_diff: [[None; 5]; 2],
            started_standing: [None; 2],
            chatter: [[Chatter::default(); 5]; 2],
            last_rigid: None,
            max_step_change: 0.0,
        }
    }

    /// Outside every settling window.
    fn settled(&self, t: f64) -> bool {
        let settle_s = self.tol.settle_s;
        self.transients
            .iter()
            .all(|&tj| !(t >= tj && t < tj + settle_s))
    }

    /// Takes the next sample, and `onsets`, every onset detected up to its step.
    pub fn push(&mut self, s: &Sample, onsets: &[OnsetEvent]) {
        let t = s.sim.t_mid;
        let settled = self.settled(t);
        self.mms_band.push(Some(s.analytic.severity.mms));
        let aero: nalgebra::Vector3<f64> = s.aero_world.iter().map(|f| f.force_world).sum();
        let weight = self.analytic.model.mass * self.analytic.g_world.norm();
        self.aero_band.push(Some(aero.norm() / weight));
        for e in &onsets[self.onsets_seen.min(onsets.len())..] {
            if self.settled(e.t) || e.kind == helistab_sim::OnsetKind::Capsize {
                self.t_first_settled_onset = self.t_first_settled_onset.min(e.t);
            }
        }
        self.onsets_seen = onsets.len();
        for fidelity in Fidelity::ALL {
            for mode in Mode::ALL {
                let ros = s.analytic.ros[fidelity as usize]
                    .get(mode)
                    .filter(|_| settled);
                let bracket = &mut self.analytic_brackets[fidelity as usize][mode.index()];
                if let Bracket::Open(prev) = *bracket {
                    *bracket = match ros {
                        // No positive sample before it: not a crossing (see `step_crossing`).
                        Some(v) if v <= 0.0 && prev.is_nan() => Bracket::Open(prev),
                        Some(v) if v <= 0.0 => {
                            Bracket::Found(bisect_crossing(self.analytic, mode, fidelity, prev, t))
                        }
                        Some(_) => Bracket::Open(t),
                        None => Bracket::Open(f64::NAN),
                    };
                }
            }
        }
        for mode in Mode::ALL {
            // Friction on its cone reads a sliding ROS of 0 only to within the solver's projection, from either side.
            let floor = if matches!(mode, Mode::Tip(_)) {
                0.0
            } else {
                SLIDE_SATURATION
            };
            let ros = s.ros_sim.get(mode).filter(|_| settled).map(|r| r - floor);
            let bracket = &mut self.sim_brackets[mode.index()];
            if let Bracket::Open(last) = *bracket {
                *bracket = match step_crossing(last, t, ros) {
                    Ok(last) => Bracket::Open(last),
                    Err(t_cross) => Bracket::Found(t_cross),
                };
            }
        }
        let diff = Fidelity::ALL.map(|fidelity| {
            Mode::ALL.map(|mode| {
                Some(s.ros_sim.get(mode)? - s.analytic.ros[fidelity as usize].get(mode)?)
            })
        });
        self.pending.push_back(Pending {
            t_end: s.sim.t,
            settled,
            diff,
            ros_sim: s.ros_sim.values,
            ros_rigid: s.analytic.ros[Fidelity::RigidBody as usize].values,
        });
        // Nothing found later is dated before this midpoint.
        self.decide_pending(t);
    }

    /// The first onset on either side known so far for analytic model `fidelity`: a settled simulated onset, a sim
    /// crossing, or the model's own first crossing.
    fn t_first_onset(&self, fidelity: Fidelity) -> f64 {
        let sim = self.sim_brackets.iter().filter_map(Bracket::found);
        let model = self.analytic_brackets[fidelity as usize]
            .iter()
            .filter_map(Bracket::found);
        sim.chain(model).fold(self.t_first_settled_onset, f64::min)
    }

    /// Folds into the maxima the held samples that ended before `horizon`, or all of them at the end.
    fn decide_pending(&mut self, horizon: f64) {
        let t_first = Fidelity::ALL.map(|f| self.t_first_onset(f));
        while let Some(&p) = self.pending.front() {
            if p.t_end >= horizon {
                break;
            }
            self.pending.pop_front();
            for fidelity in Fidelity::ALL {
                let f = fidelity as usize;
                let compared = p.settled && p.t_end < t_first[f];
                if compared && self.started_standing[f].is_none() {
                    self.started_standing[f] = Some(Mode::ALL.into_iter().all(|mode| {
                        !matches!(mode, Mode::Tip(_))
                            || p.ros_sim[mode.index()].is_some_and(|r| r > 0.0)
                    }));
                }
                for mode in Mode::ALL {
                    let m = mode.index();
                    let e = p.diff[f][m].filter(|_| compared);
                    if let Some(e) = e {
                        let max = &mut self.ros_max_abs_diff[f][m];
                        *max = Some(max.unwrap_or(0.0).max(e.abs()));
                    }
                    let positive = p.ros_sim[m].is_some_and(|r| r > 0.0);
                    self.chatter[f][m].push(e.filter(|_| positive));
                    if fidelity == Fidelity::RigidBody {
                        self.residual_bands[m].push(e.filter(|_| positive));
                    }
                }
            }
            // The model's step-to-step change, tipping modes, over the samples compared with the rigid body.
            let compared = p.settled && p.t_end < t_first[Fidelity::RigidBody as usize];
            if let (true, Some(last)) = (compared, self.last_rigid) {
                for mode in Mode::ALL.into_iter().filter(|m| matches!(m, Mode::Tip(_))) {
                    if let (Some(a), Some(b)) = (last[mode.index()], p.ros_rigid[mode.index()]) {
                        self.max_step_change = self.max_step_change.max((b - a).abs());
                    }
                }
            }
            self.last_rigid = compared.then_some(p.ros_rigid);
        }
    }

    /// The comparison, once every sample of `run` has been pushed.
    pub fn finish(mut self, run: &Run) -> Comparison {
        self.decide_pending(f64::INFINITY);
        let motion = self.motion;
        let crossing = |mode, fidelity, t| ZeroCrossing {
            mode,
            fidelity,
            t,
            attitude: motion.state(t).attitude(),
        };
        let mut zero_crossings = Vec::new();
        for fidelity in Fidelity::ALL {
            for mode in Mode::ALL {
                if let Some(t) = self.analytic_brackets[fidelity as usize][mode.index()].found() {
                    zero_crossings.push(crossing(mode, fidelity, t));
                }
            }
        }
        let mut sim_crossings: Vec<ZeroCrossing> = Mode::ALL
            .into_iter()
            .filter_map(|mode| {
                let t = self.sim_brackets[mode.index()].found()?;
                Some(crossing(mode, Fidelity::RigidBody, t))
            })
            .collect();
        let is_tip = |m: Mode| matches!(m, Mode::Tip(_));
        // Sliding modes: the first settled slip event, when it comes before the friction-derived crossing — and
        // before any tipping onset on either side: a helicopter already tipping slides as a consequence, not a
        // failure mode.
        let t_first_tip = zero_crossings
            .iter()
            .filter(|z| z.fidelity == Fidelity::RigidBody)
            .chain(sim_crossings.iter())
            .filter(|z| is_tip(z.mode))
            .map(|z| z.t)
            .fold(f64::INFINITY, f64::min);
        if let Some(slip) = run.onsets.iter().find(|e| {
            e.kind == helistab_sim::OnsetKind::Slip && self.settled(e.t) && e.t < t_first_tip
        }) {
            for mode in [Mode::SlidePivot, Mode::SlideExact] {
                match sim_crossings.iter_mut().find(|z| z.mode == mode) {
                    Some(z) if z.t <= slip.t => {}
                    Some(z) => *z = crossing(mode, Fidelity::RigidBody, slip.t),
                    None => sim_crossings.push(crossing(mode, Fidelity::RigidBody, slip.t)),
                }
            }
        }
        let onsets: Vec<Onset> = run
            .onsets
            .iter()
            .map(|e| Onset {
                event: *e,
                attitude: motion.state(e.t).attitude(),
            })
            .collect();
        let modes = self
            .tol
            .compared
            .iter()
            .flat_map(|t| {
                let f = t.model as usize;
                let standing = self.started_standing[f] == Some(true);
                agreement(
                    run,
                    motion,
                    &zero_crossings,
                    &sim_crossings,
                    &self.ros_max_abs_diff[f].map(|d| d.filter(|_| standing)),
                    &self.chatter[f].map(|c| c.rms()),
                    t,
                    self.tol.settle_s,
                )
            })
            .collect();
        let residual_split = ResidualSplit {
            band_hz: self.band_hz,
            modes: Mode::ALL
                .into_iter()
                .map(|m| (m, self.residual_bands[m.index()].result()))
                .filter(|(_, s)| s.samples > 0)
                .collect(),
            deck_mms: self.mms_band.result(),
            aero_over_weight: self.aero_band.result(),
        };
        Comparison {
            residual_split,
            half_step_change: 0.5 * self.max_step_change,
            zero_crossings,
            sim_crossings,
            onsets,
            modes,
        }
    }
}

/// Every mode's agreement of the simulation with analytic model `model` under tolerances `tol`, given the maxima
/// of |ROS_sim − ROS_analytic| before the first onset on either side: crossings are compared up to `settle_s` after
/// the first failure on either side.
fn agreement(
    run: &Run,
    motion: &dyn DeckMotion,
    zero_crossings: &[ZeroCrossing],
    sim_crossings: &[ZeroCrossing],
    ros_max_abs_diff: &[Option<f64>; 5],
    chatter: &[Option<f64>; 5],
    tol: &Tolerances,
    settle_s: f64,
) -> Vec<ModeAgreement> {
    let model = tol.model;
    // The first failure on either side; what comes later than settle_s after it is not compared.
    let t_first = zero_crossings
        .iter()
        .filter(|z| z.fidelity == model)
        .chain(sim_crossings.iter())
        .map(|z| z.t)
        .fold(f64::INFINITY, f64::min);
    let t_cut = t_first + settle_s;
    let mut modes = Vec::new();
    for mode in Mode::ALL {
        let ros_max_abs_diff = ros_max_abs_diff[mode.index()];
        let analytic_t = zero_crossings
            .iter()
            .find(|z| z.mode == mode && z.fidelity == model && z.t <= t_cut)
            .map(|z| z.t);
        let sim_t = sim_crossings
            .iter()
            .find(|z| z.mode == mode && z.t <= t_cut)
            .map(|z| z.t);
        let (onset_dt, onset_dangle) = match (sim_t, analytic_t) {
            (Some(ts), Some(ta)) => (
                Some(ts - ta),
                Some(
                    inclination(&motion.state(ts).attitude())
                        - inclination(&motion.state(ta).attitude()),
                ),
            ),
            _ => (None, None),
        };
        let reason = if ros_max_abs_diff.is_some_and(|d| d > tol.ros_max_abs) {
            Some(ROS_BEYOND_TOLERANCE)
        } else if sim_t.is_some() != analytic_t.is_some() {
            Some("one of sim and analytic reaches the onset and the other does not")
        } else if onset_dangle.is_some_and(|d| d.abs() > tol.onset_angle) {
            Some("onset deck angles differ beyond onset_angle_deg")
        } else if onset_dt.is_some_and(|d| d.abs() > tol.onset_time_s) {
            Some("onset times differ beyond onset_time_s")
        } else {
            None
        };
        let expected = tol.expect_disagreement.contains(&mode);
        let (pass, reason) = match (expected, reason) {
            // Nothing is asserted of a run that did not reach its end: it does not pass.
            _ if run.failure.is_some() => (
                false,
                Some(
                    "the run stopped early (see `failure`): only the steps before it were compared",
                ),
            ),
            (false, r) => (r.is_none(), r),
            (true, Some(r)) => (true, Some(r)),
            (true, None) => (
                false,
                Some(
                    "agrees, but the scenario expects this mode to disagree (expect_disagreement)",
                ),
            ),
        };
        modes.push(ModeAgreement {
            mode,
            model,
            ros_max_abs_diff,
            chatter: chatter[mode.index()],
            analytic_t,
            sim_t,
            onset_dt,
            onset_dangle,
            pass,
            reason,
            expected_disagreement: expected,
        });
    }
    modes
}

/// One sample of a sampled ROS (at the step midpoints) looked at for its first crossing from > 0 to ≤ 0, given the
/// last two positive samples: `Err(t)` when it crosses (extrapolated from those two, as the unload detector does:
/// the measured ROS is clipped at 0 with its wheel force), else the last two positive samples now. An undefined
/// sample breaks the bracket: going from defined to undefined is not a crossing.
fn step_crossing(
    last: [Option<(f64, f64)>; 2],
    t: f64,
    ros: Option<f64>,
) -> Result<[Option<(f64, f64)>; 2], f64> {
    match ros {
        // A crossing needs a positive sample before it: a ROS already ≤ 0 when it becomes defined (after a settling
        // window, say) is not dated to that instant.
        Some(v) if v <= 0.0 => match last {
            [Some(a), Some(b)] => Err(extrapolated_crossing(a, b, t)),
            [None, Some((t1, _))] => Err(0.5 * (t1 + t)),
            _ => Ok(last),
        },
        Some(v) => Ok([last[1], Some((t, v))]),
        None => Ok([None, None]),
    }
}

/// The analytic ROS's zero crossing between a positive sample at `lo` and one ≤ 0 at `hi`, by bisection on the
/// model itself (a smooth function of time) to 1e-9 s.
fn bisect_crossing(
    analytic: &QuasiStatic,
    mode: Mode,
    fidelity: Fidelity,
    lo: f64,
    hi: f64,
) -> f64 {
    let ros = |t: f64| analytic.at(t).ros[fidelity as usize].get(mode);
    let (mut lo, mut hi) = (lo, hi);
    while hi - lo > 1e-9 {
        let mid = 0.5 * (lo + hi);
        if ros(mid).is_some_and(|v| v > 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}
