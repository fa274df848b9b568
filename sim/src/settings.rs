//! Every numerical knob of the scene in one documented struct (after rapier's `IntegrationParameters`).
//!
//! The defaults are not rapier's: each was measured on this scene with rapier3d-f64 0.36.1, and each has a test in
//! `sim/tests/rapier_facts.rs` that fails if the problem it avoids comes back.

/// Solver settings of the scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverSettings {
    /// Step, s. With `num_solver_iterations` it sets the substep dt/iterations; ≤ 1/960 s gives ≤ 0.01° onsets.
    pub dt: f64,
    /// Solver iterations = substeps per step (rapier 0.36). More iterations: smaller substeps, more cost.
    pub num_solver_iterations: usize,
    /// rapier's `contact_recycling` (default there: true). When on, a contact pair's normal and lever arms are
    /// frozen while the helicopter co-rotates with the deck, so wheel loads read wrong by up to 0.5·m·g at 10°
    /// of roll. Off here.
    pub contact_recycling: bool,
    /// rapier's `friction_in_bias_pass` (default there: false). When off, a self-balancing set of friction forces
    /// (|F_t| = μ·N at every wheel on a level deck) is locked in and the nose slips early. On here.
    pub friction_in_bias_pass: bool,
    /// Coulomb friction (a cone, per contact point, tangent impulses written). rapier's default `Simplified`
    /// model leaves the per-point tangent impulses at 0, so friction cannot be measured. On here.
    pub coulomb_friction: bool,
    /// Steps at the start with μ = 0 (default 1). rapier's solver starts the first step with no warm-start
    /// impulses; solving the three normal contacts one after the other then leaves a self-balancing set of friction
    /// forces (0.63·N at the nose, 0.49·N at the mains on a level deck, measured with `friction_in_bias_pass` on)
    /// that warm starting keeps for the rest of the run, so the nose is one small load away from slipping. One
    /// frictionless step lets the normal impulses converge first; friction then stays below 3e-4·N. On a deck
    /// already moving at t = 0 the helicopter may slide during that step by a_h·dt²/2 (≈ 4e-5 m at 5 m/s² and
    /// 240 Hz); slip is measured from the end of the settling steps.
    pub frictionless_settle_steps: u32,
    /// Let the helicopter sleep (rapier's default: true). A sleeping body reads stale impulses. Off here.
    pub can_sleep: bool,
    /// Oleo struts as reduced-coordinate multibody joints (exact: the strut can only slide along its axis) rather
    /// than impulse joints (constraints the iterative solver meets only approximately; with a wheel body 1 % of the
    /// fuselage's mass they let the fuselage rock). On here; not used with tyres, whose explicit forces make a
    /// multibody link's rocking grow (measured on the S-76-like type on a still deck: ROS off by 0.9 within 8 s;
    /// impulse joints: 4e-5).
    pub oleo_multibody: bool,
    /// Simulate in the deck's own frame (a fixed deck, gravity and the fictitious loads of the moving frame on
    /// each body, [`crate::deck_frame`]) rather than on a kinematically driven deck in the world. Off here, for a
    /// still or tilting deck; a scenario on a moving deck takes it on by default, where the kinematic deck is not
    /// converged at any affordable step (`docs/convergence.md`, fast decks).
    pub deck_frame: bool,
    /// The contacts' softness, rapier's `natural_frequency` (Hz) and `damping_ratio` of its soft constraint, for
    /// every contact of the scene (all of them are with the deck). `None`: rapier's own, 60 Hz, ζ = 10 against a
    /// fixed body (the deck frame's deck) and 30 Hz, ζ = 10 against a moving one (the kinematic deck). The body's
    /// rocking on rigid wheels is this spring's, not the undercarriage's (`docs/convergence.md`, recorded inputs).
    pub contact_softness: Option<ContactSoftness>,
}

/// One soft-contact spring as rapier parameterises it: relative to the bodies' masses, so a frequency, not a
/// stiffness.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactSoftness {
    /// Natural frequency, Hz.
    pub natural_frequency_hz: f64,
    /// Damping ratio (1 = critical).
    pub damping_ratio: f64,
}

impl Default for SolverSettings {
    fn default() -> Self {
        SolverSettings {
            dt: 1.0 / 240.0,
            num_solver_iterations: 4,
            contact_recycling: false,
            friction_in_bias_pass: true,
            coulomb_friction: true,
            can_sleep: false,
            frictionless_settle_steps: 1,
            oleo_multibody: true,
            deck_frame: false,
            contact_softness: None,
        }
    }
}

impl SolverSettings {
    /// Human-readable list of the settings that differ from the validated defaults (for a run's warnings).
    pub fn departures_from_default(&self) -> Vec<String> {
        let d = SolverSettings::default();
        let mut out = Vec::new();
        if self.contact_recycling != d.contact_recycling {
            out.push("contact_recycling = true freezes contact normals while the deck rotates (wheel loads wrong)".into());
        }
        if self.friction_in_bias_pass != d.friction_in_bias_pass {
            out.push(
                "friction_in_bias_pass = false locks in spurious friction forces (early slip)"
                    .into(),
            );
        }
        if self.coulomb_friction != d.coulomb_friction {
            out.push(
                "coulomb_friction = false: per-wheel friction forces are not measured (read as 0)"
                    .into(),
            );
        }
        if self.frictionless_settle_steps == 0 {
            out.push("frictionless_settle_steps = 0 locks in spurious friction from the first step (early slip)".into());
        }
        if let Some(c) = self.contact_softness {
            out.push(format!(
                "contact softness {} Hz, damping ratio {} instead of rapier's: the wheels' sink and the body's rocking on them change",
                c.natural_frequency_hz, c.damping_ratio
            ));
        }
        if self.can_sleep != d.can_sleep {
            out.push("can_sleep = true: a sleeping helicopter reads stale contact impulses".into());
        }
        // Validated (docs/convergence.md): on the kinematic deck a substep of 1/960 s (its velocity jumps at every
        // step); in the deck frame (a smooth field) steps of 1/240 s, or 1/120 s with one iteration (with more, the
        // step-averaged wheel force of the step in which the wheel lifts dates the unload 2.5 ms late).
        let substep = self.dt / self.num_solver_iterations.max(1) as f64;
        if self.deck_frame {
            let one = self.num_solver_iterations <= 1;
            if self.dt > 1.0 / 120.0 + 1e-12 || (!one && self.dt > 1.0 / 240.0 + 1e-12) {
                out.push(format!(
                    "deck frame: step 1/{:.0} s × {} iterations is outside the validated 1/240 s, or 1/120 s × 1",
                    1.0 / self.dt,
                    self.num_solver_iterations
                ));
            }
        } else if substep > 1.0 / 960.0 + 1e-12 {
            out.push(format!(
                "substep dt/iterations = 1/{:.0} s is coarser than the validated 1/960 s",
                1.0 / substep
            ));
        }
        out
    }
}
