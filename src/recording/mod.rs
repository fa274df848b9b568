//! The Rerun recordings (`recording.rrd`, Rerun 0.36), written through rerun's own `RecordingStream`
//! ([`stream`]). A run's recording ([`RunRecorder`]) holds the deck and the helicopter in 3D, wheel reaction and
//! friction arrows, the aerodynamic forces at their points, the critical instantaneous centre of sliding, ROS plots
//! (analytic vs sim), wheel loads and MMS, onset events as text log entries, the scenario as static text; a trial's
//! ([`write_trial`]) its measured and modelled series; an HMS record's ([`HmsRecording`]) a display like an HMS's. The entities are listed in `docs/outputs.md`.
//!
//! Every recording carries its default layout ([`layout`]), its name and its properties (the scenario file, the
//! type, μ, the duration, and at the end pass/fail and the first onset per side). Timelines `time` (the step's end
//! time, seconds) and `step`. Everything temporal is sent in columns (`send_columns`),
//! one chunk per entity and batch of steps, and the recording id is fixed, so two runs of a scenario carry the same
//! content. Contact forces and ROS are step averages belonging to the step midpoint; they are plotted at the step's
//! `time`.

mod events;
mod hms;
mod layout;
mod markers;
mod run;
mod scene;
mod series;
mod steps;
mod stream;
mod trial;

pub use events::RunEnd;
pub use hms::HmsRecording;
pub use run::RunRecorder;
pub use steps::StepBatch;
pub(crate) use stream::proxy_uri;
pub use trial::write as write_trial;

/// Rate of the 3D scene in the recording, Hz.
pub const SCENE_HZ: f64 = 60.0;
/// Highest rate of the plots in the recording, Hz.
pub const PLOT_HZ: f64 = 240.0;
