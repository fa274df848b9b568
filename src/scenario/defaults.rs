//! Defaults shared by several input files' keys, for the keys of tables that also have required keys (a table whose
//! keys are all optional takes `#[serde(default)]` and its `impl Default` instead).

/// Air density ρ at sea level in the ISA, kg/m³.
pub(crate) fn air_density() -> f64 {
    1.225
}

/// Standard gravity, m/s².
pub(crate) fn gravity() -> f64 {
    helistab_analytic::STANDARD_GRAVITY
}

/// The seed of a realised random process.
pub(crate) fn seed() -> u64 {
    1
}

/// The helideck's D-value when neither the scenario nor the type gives one, m (CAP 437's largest common class).
pub(crate) const D_VALUE_M: f64 = 22.0;

/// Time an episode has to be decided after its onset, s (`docs/studies.md`, "onset to outcome": a pulse just short
/// of the overturning boundary recovers only several seconds after its onset).
pub(crate) const AFTER_ONSET_S: f64 = 8.0;

/// Bounds that keep a run within the machine (each a documented limit of `docs/scenario-format.md`): past them a
/// file is refused, not run until memory or patience runs out.
pub(crate) mod limits {
    /// Wave or turbulence components of a random process (each is evaluated at every step).
    pub const COMPONENTS: usize = 10_000;
    /// Solver iterations (= substeps) per step.
    pub const ITERATIONS: usize = 1_000;
    /// Steps per second.
    pub const STEP_HZ: f64 = 100_000.0;
    /// Steps of one run, duration × rate: memory does not grow with the run, its outputs do — 10 million steps
    /// (11.6 h at 240 Hz, 2.9 h at 960 Hz) write 8 GB of timeseries.csv (0.8 kB a row) and 3.6 GB of recording.
    pub const STEPS: f64 = 1e7;
    /// A deck angle (harmonic amplitude, tilt), degrees: beyond 90° the deck is upside down.
    pub const DECK_ANGLE_DEG: f64 = 90.0;
    /// A deck's rate of turn (tilt ramp, yaw drift), °/s: a ship's deck turns at a few degrees a second.
    pub const DECK_RATE_DEG_S: f64 = 90.0;
    /// A vessel's linear harmonic amplitude (surge, sway, heave), m: ships move by metres, not hundreds of them.
    pub const DECK_DISPLACEMENT_M: f64 = 100.0;
    /// Time after an onset to decide its outcome, s: ten minutes settles anything a helicopter does on a deck.
    pub const AFTER_ONSET_S: f64 = 600.0;
}
