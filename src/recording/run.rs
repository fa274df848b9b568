//! A run's recording: the scenario as static text, the 3D scene ([`super::scene`]), the plots (ROS of every mode
//! against both analytic models, wheel loads, MMS, the air at the helicopter) and the events ([`super::events`]).

use super::events::{log_events, Events, RunEnd};
use super::series::{send_rows, send_values, style_lines, style_series};
use super::steps::{step_timelines, StepBatch};
use super::stream::{write_error, RecResult, Recording};
use crate::error::HarnessError;
use crate::modes::Mode;
use crate::runner::Sample;
use crate::scenario::Scenario;
use helistab_analytic::Fidelity;
use helistab_models::HelicopterModel;
use rerun::archetypes::TextDocument;
use std::path::Path;

/// A run's recording logged while the run goes on: [`RunRecorder::open`] logs the static scene, every
/// [`RunRecorder::log_batch`] the temporal columns of a batch of steps, and [`RunRecorder::finish`] the events,
/// which it makes from the steps it logged and the [`RunEnd`], before closing the file.
pub struct RunRecorder<'a> {
    rec: Recording,
    scenario: &'a Scenario,
    /// Whether the steps carry aerodynamic loads (and the air at the helicopter).
    aero: bool,
    /// The last step logged: its end time, s, and its number (where a run that stopped early is marked).
    last: Option<(f64, u64)>,
    /// Each wheel's contact points on the deck (deck frame) since the first slip.
    slide_path: [Vec<[f32; 3]>; 3],
}

/// A wheel's slip past which the slide path is drawn, m (the onset detector's default slip).
const SLIP_PATH_FROM_M: f64 = 1e-3;

impl<'a> RunRecorder<'a> {
    pub fn open(
        path: &Path,
        scenario: &'a Scenario,
        model: &HelicopterModel,
    ) -> Result<Self, HarnessError> {
        let aero = scenario.environment.loads(model);
        let helideck = scenario.helideck(model)?;
        let rec = Recording::create(
            path,
            &format!("helistab-{}", scenario.name),
            &scenario.name,
            super::layout::run(aero),
        )?;
        if let Err(e) = log_statics(&rec, scenario, model, &helideck, aero) {
            let error = write_error(path, &e);
            let _ = rec.close(Ok(()));
            return Err(error);
        }
        Ok(RunRecorder {
            rec,
            scenario,
            aero,
            last: None,
            slide_path: Default::default(),
        })
    }

    /// Logs the steps `batch` (consecutive, in order, after those logged before).
    pub fn log_batch(&mut self, batch: StepBatch) -> Result<(), HarnessError> {
        log_steps(&self.rec, self.scenario, &batch, self.aero)
            .map_err(|e| write_error(self.rec.path(), &e))?;
        self.last = batch.last().or(self.last);
        // The slide path: each wheel's contact point on the deck at the scene's steps once any wheel has slipped.
        for s in batch.scene() {
            if s.sim
                .wheels
                .iter()
                .any(|w| w.slip_deck.norm() > SLIP_PATH_FROM_M)
            {
                for (path, w) in self.slide_path.iter_mut().zip(&s.sim.wheels) {
                    path.push(super::stream::f32x3(&w.p_contact_deck));
                }
            }
        }
        Ok(())
    }

    /// Logs the events of the run (whose steps have all been logged) and closes the file; what was logged is kept
    /// even when this fails.
    pub fn finish(self, end: RunEnd) -> Result<(), HarnessError> {
        let result = result_properties(&end);
        let comparison = end.comparison;
        let events = Events::of(self.scenario, self.last, end);
        let path = self
            .slide_path
            .iter()
            .filter(|p| p.len() > 1)
            .cloned()
            .collect::<Vec<_>>();
        let logged = log_events(&self.rec, &events)
            .and_then(|()| {
                if path.is_empty() {
                    return Ok(());
                }
                self.rec.log_static(
                    "world/deck/slide_path",
                    &rerun::archetypes::LineStrips3D::new(path)
                        .with_colors([rerun::Color::from_rgb(230, 40, 40)]),
                )
            })
            .and_then(|()| super::markers::log(&self.rec, self.scenario, comparison))
            .and_then(|()| self.rec.properties("result", &result));
        self.rec.close(logged)
    }

    /// Closes the file without events (the run's comparison never came): what was logged is kept.
    pub fn close(self) -> Result<(), HarnessError> {
        self.rec.close(Ok(()))
    }
}

/// The run's verdict as recording properties: pass/fail, why it stopped (if it did), and the first onset of the
/// simulation and of each analytic model ("mode at t s", or "none").
fn result_properties(end: &RunEnd) -> Vec<(&'static str, String)> {
    let c = end.comparison;
    let first = |list: &[crate::comparison::ZeroCrossing], fidelity: Option<Fidelity>| {
        list.iter()
            .filter(|z| fidelity.is_none_or(|f| z.fidelity == f))
            .min_by(|a, b| a.t.total_cmp(&b.t))
            .map_or_else(
                || "none".to_string(),
                |z| format!("{} at {:.3} s", z.mode.name(), z.t),
            )
    };
    vec![
        ("pass", (c.pass() && end.failure.is_none()).to_string()),
        ("stopped", end.failure.unwrap_or("no").to_string()),
        ("first_onset_sim", first(&c.sim_crossings, None)),
        (
            "first_onset_rigid_body",
            first(&c.zero_crossings, Some(Fidelity::RigidBody)),
        ),
        (
            "first_onset_point_mass",
            first(&c.zero_crossings, Some(Fidelity::PointMass)),
        ),
    ]
}

/// The scenario, the scene's static geometry and the plots' styles (a series' name and colour), logged once, before
/// the steps.
fn log_statics(
    rec: &Recording,
    scenario: &Scenario,
    model: &HelicopterModel,
    helideck: &helistab_models::Helideck,
    aero: bool,
) -> RecResult {
    rec.properties(
        "scenario",
        &[
            ("file", scenario.file.display().to_string()),
            ("helicopter", model.name.clone()),
            ("mu", format!("{}", scenario.mu)),
            ("duration_s", format!("{}", scenario.duration_s)),
        ],
    )?;
    rec.log_static(
        "scenario",
        &TextDocument::from_markdown(format!(
            "# {}\n\nfile `{}`, helicopter `{}`\n\n```toml\n{}\n```",
            scenario.name,
            scenario.file.display(),
            model.name,
            scenario.text
        )),
    )?;
    super::scene::log_static(rec, model, helideck, aero)?;
    for mode in Mode::ALL {
        style_lines(
            rec,
            &format!("plots/ros_{}", mode.name()),
            &ROS_SERIES.map(|s| s.0),
            Some(&ROS_SERIES.map(|s| s.1)),
        )?;
    }
    style_lines(rec, "plots/wheel_load", &["N", "P", "S"], None)?;
    style_series(rec, "plots/mms", "MMS", None)?;
    style_lines(rec, "plots/hms", &["MSI", "WSI %"], None)?;
    if aero {
        for (path, name, _) in AIR_SERIES {
            style_series(rec, path, name, None)?;
        }
    }
    Ok(())
}

/// The three series of each mode's ROS plot (the instances of its rows, in this order): name and colour.
pub(super) const ROS_SERIES: [(&str, [u8; 3]); 3] = [
    ("analytic_rigid_body", [40, 120, 230]),
    ("analytic_point_mass", [150, 150, 150]),
    ("sim", [230, 60, 40]),
];

/// A plot of the air at the helicopter: entity, series name, value.
type AirSeries = (
    &'static str,
    &'static str,
    fn(&crate::runner::AirSample) -> f64,
);

/// The plots of the air at the helicopter (with aerodynamic loads).
const AIR_SERIES: [AirSeries; 3] = [
    ("plots/wind_speed", "relative wind, m/s", |a| a.speed),
    ("plots/wind_beta", "relative wind from the nose, °", |a| {
        a.beta.to_degrees()
    }),
    ("plots/lift", "main-rotor lift, N", |a| a.lift),
];

fn log_steps(rec: &Recording, scenario: &Scenario, batch: &StepBatch, aero: bool) -> RecResult {
    // The plots at ≤ PLOT_HZ: every step of a 240 Hz run, every 4th of a 960 Hz one (timeseries.csv has them all).
    let plotted = batch.plotted();
    if plotted.is_empty() {
        return Ok(());
    }
    let times = || step_timelines(&plotted);
    super::scene::log_steps(rec, scenario, &batch.scene(), aero)?;

    // Plots. One entity per mode, its three series (ROS_SERIES) as the instances of each row (one chunk, not
    // three); undefined values (sliding after a wheel unloaded) are NaN, a gap in the line.
    for mode in Mode::ALL {
        let values = plotted.iter().flat_map(|s| ros_series(s, mode)).collect();
        send_rows(
            rec,
            &format!("plots/ros_{}", mode.name()),
            times(),
            values,
            3,
        )?;
    }
    let loads = plotted
        .iter()
        .flat_map(|s| s.sim.wheels.map(|w| w.normal))
        .collect();
    send_rows(rec, "plots/wheel_load", times(), loads, 3)?;
    send_values(
        rec,
        "plots/mms",
        times(),
        plotted.iter().map(|s| s.analytic.severity.mms).collect(),
    )?;

    // The deck's HMS display: MSI and WSI (%) as the instances of each row, NaN (a gap) while a window is not valid.
    let hms = plotted
        .iter()
        .flat_map(|s| {
            let h = s.hms;
            [
                h.and_then(|h| h.msi).unwrap_or(f64::NAN),
                h.and_then(|h| h.wsi_pct).unwrap_or(f64::NAN),
            ]
        })
        .collect();
    send_rows(rec, "plots/hms", times(), hms, 2)?;

    // The air at the helicopter: relative wind speed and direction, main-rotor lift (when there are force models).
    if aero {
        for (path, _, value) in AIR_SERIES {
            send_values(
                rec,
                path,
                times(),
                plotted
                    .iter()
                    .map(|s| s.air.as_ref().map_or(f64::NAN, value))
                    .collect(),
            )?;
        }
    }

    Ok(())
}

/// The three series of `mode`'s ROS plot at one step, in `ROS_SERIES` order (analytic rigid body, analytic point
/// mass, sim); NaN where undefined.
fn ros_series(s: &Sample, mode: Mode) -> [f64; 3] {
    let nan = |v: Option<f64>| v.unwrap_or(f64::NAN);
    [
        nan(s.analytic.ros[Fidelity::RigidBody as usize].get(mode)),
        nan(s.analytic.ros[Fidelity::PointMass as usize].get(mode)),
        nan(s.ros_sim.get(mode)),
    ]
}
