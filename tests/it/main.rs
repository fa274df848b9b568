//! The root crate's integration tests, in one binary (each test binary links rapier and Rerun).

mod util;

mod bad_input;
mod calibration;
mod cli_bad_input;
mod cli_options;
mod convergence;
mod deck_edge;
mod docs_words;
mod foundation;
mod hms_command;
mod hms_run;
mod interrupt;
mod limits;
mod loading;
mod mutations;
mod pivot_slide;
mod recorded_deck;
mod recording_readback;
mod rocking_pulse;
mod ros_command;
mod scenarios;
mod sweep;
mod sweep_studies;
mod trial_analysis;
mod trial_command;
mod validate;
