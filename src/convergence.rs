//! Whether a run's simulation is converged, said in `summary.json` `sim.warnings[]` and on screen when it is not,
//! with what setting would be (the figures are in `docs/convergence.md`, fast decks).
//!
//! Three ways the simulation departs from the quasi-static model on an accelerating deck, each detected where it is
//! cheapest:
//! - **Substeps on the kinematic deck.** rapier moves a kinematic body at constant velocity within a step, so the
//!   deck's velocity jumps at every step boundary and the whole jump lands in the first substep; the friction kick
//!   makes the wheels micro-slip (residuals of 3e-2 to 8e-2 at 240 Hz × 4 on the 4–8 s rolls). Known from the
//!   settings.
//! - **Half a step of lag on the kinematic deck.** The step's contact forces belong to the deck's acceleration at
//!   the step's start, and are compared with the model at its midpoint: a bias of half the model's change over a
//!   step. Measured during the run (`Comparison::half_step_change`).
//! - **Chatter:** a stick–slip cycle of an unloading wheel whose friction has saturated, seen as a step-to-step
//!   alternation of ROS_sim − ROS_analytic (`ModeAgreement::chatter`). It halves with the step; the deck frame has
//!   none.

use crate::comparison::Comparison;
use crate::modes::Mode;
use helistab_analytic::Fidelity;
use helistab_sim::SolverSettings;

/// Largest half-step change of the model's tipping ROS on the kinematic deck: at 3e-4 the residual of the fast
/// decks stayed within 8e-4 (19 of 20 grid points), at 5e-4 it reached 1.1e-3 (8 s rolls at 960 Hz).
pub const HALF_STEP_CHANGE_MAX: f64 = 3e-4;

/// Largest chatter, in ROS: 5 % of the 1e-3 residual budget (0.9 N on the reference type's port wheel). Runs
/// without alternation read ≤ 1e-5 (0.18 N); every alternation found read ≥ 1.8e-4 (3.3 N).
pub const CHATTER_MAX: f64 = 5e-5;

/// Why the run is not converged, if it is not, each with the setting that would be.
pub fn warnings(solver: &SolverSettings, deck_accelerates: bool, c: &Comparison) -> Vec<String> {
    let mut out = Vec::new();
    out.extend(residual_warning(c));
    let hz = 1.0 / solver.dt;
    let kinematic = !solver.deck_frame;
    if kinematic && deck_accelerates && solver.num_solver_iterations > 1 {
        out.push(format!(
            "not converged: on the kinematic deck each step's jump of the deck velocity lands in its first substep, \
             and with {} iterations on this accelerating deck the wheels micro-slip; use deck_frame = true at \
             240 Hz × 4 (the default on a moving deck), or iterations = 1 at step_hz ≥ {:.0}",
            solver.num_solver_iterations,
            suggested_hz(hz, c.half_step_change).max(1920.0)
        ));
    }
    // Aerodynamic loads are applied at the step's midpoint: only the deck's own acceleration lags.
    if kinematic && deck_accelerates && c.half_step_change > HALF_STEP_CHANGE_MAX {
        out.push(format!(
            "not converged: the kinematic deck's contact forces lag the model by half a step, and the rigid-body ROS \
             changes by up to {:.1e} in half a step here (more than {HALF_STEP_CHANGE_MAX:.0e}); use \
             step_hz ≥ {:.0}, or deck_frame = true",
            c.half_step_change,
            suggested_hz(hz, c.half_step_change)
        ));
    }
    let worst = c
        .modes
        .iter()
        .filter(|m| m.model == Fidelity::RigidBody && matches!(m.mode, Mode::Tip(_)))
        .filter_map(|m| Some((m.chatter?, m.mode)))
        .max_by(|a, b| a.0.total_cmp(&b.0));
    if let Some((chatter, mode)) = worst.filter(|w| w.0 > CHATTER_MAX) {
        let remedy = if kinematic {
            "use deck_frame = true at 240 Hz × 4: halving the step only halves it"
        } else {
            "use more iterations"
        };
        out.push(format!(
            "not converged: the wheel forces alternate from step to step (chatter {chatter:.1e} in ROS {}, more \
             than {CHATTER_MAX:.0e}), a stick–slip of an unloading wheel; {remedy}",
            mode.name()
        ));
    }
    out
}

/// The step rate that brings the half-step change to [`HALF_STEP_CHANGE_MAX`] (it is proportional to the step).
fn suggested_hz(hz: f64, half_step_change: f64) -> f64 {
    (hz * half_step_change / HALF_STEP_CHANGE_MAX)
        .max(hz)
        .ceil()
}

/// Why the modes whose ROS departs from the rigid-body model beyond its tolerance do, from the residual's split at
/// the quasi-static band (`Comparison::residual_split`): a run never fails every tolerance with no word of why,
/// and a scenario that expects the disagreement gets the same account of it.
fn residual_warning(c: &Comparison) -> Option<String> {
    let split = &c.residual_split;
    let failed: Vec<_> = c
        .modes
        .iter()
        .filter(|m| {
            m.model == Fidelity::RigidBody
                && m.reason == Some(crate::comparison::ROS_BEYOND_TOLERANCE)
        })
        .filter_map(|m| Some((m.mode, split.modes.iter().find(|(k, _)| *k == m.mode)?.1)))
        .collect();
    if failed.is_empty() {
        return None;
    }
    let names = |dynamic: bool| {
        failed
            .iter()
            .filter(|(_, s)| (s.dynamic_max > s.quasi_static_max) == dynamic)
            .map(|(m, s)| {
                format!(
                    "{} ({:.1e} above, {:.1e} below)",
                    m.name(),
                    s.dynamic_max,
                    s.quasi_static_max
                )
            })
            .collect::<Vec<_>>()
    };
    let band = split.band_hz;
    let (dynamic, quasi_static) = (names(true), names(false));
    let mut parts = Vec::new();
    if !dynamic.is_empty() {
        let (deck, air) = (
            split.deck_mms.dynamic_rms,
            split.aero_over_weight.dynamic_rms,
        );
        let driver = if air > deck {
            format!("the wind's load fluctuations above {band:.2} Hz (RMS {air:.1e} of the weight, the deck's MMS {deck:.1e})")
        } else {
            format!("the deck motion above {band:.2} Hz (MMS RMS {deck:.1e}, the wind's loads {air:.1e} of the weight)")
        };
        parts.push(format!(
            "the ROS residual of {} is mostly the helicopter's own dynamic response on its undercarriage above the \
             quasi-static band ({band:.2} Hz), which the quasi-static model cannot represent, driven by {driver}",
            dynamic.join(", ")
        ));
    }
    if !quasi_static.is_empty() {
        parts.push(format!(
            "the ROS residual of {} is mostly below the quasi-static band ({band:.2} Hz), a departure the model \
             should represent (on tyres and oleos: the lean their deflections give the rigid model's geometry)",
            quasi_static.join(", ")
        ));
    }
    Some(parts.join("; "))
}
