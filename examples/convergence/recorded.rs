//! Recorded inputs (`scenarios/recorded/as332l2_mpog.toml`: a 2 Hz deck record and a wind record, rounded as a
//! logger writes them): what the record puts above the quasi-static band beside the smooth sea state and gusts it
//! was sampled from (`examples/recorded_deck/generator.toml`), and how far the wheels creep, and how large the
//! residual is on either side of the band, on rigid wheels against the step and the solver iterations, and on the
//! type's tyres; and the rocking mode rapier's rigid contacts give the body, against the same settings.

use helistab::{runner, scenario};
use std::path::Path;

/// The first minutes of each run: enough for the record's content and the creep to show, short enough to repeat.
const DURATION_S: f64 = 120.0;

/// What one run measured.
struct Measured {
    mms_above: f64,
    aero_above: f64,
    slide_mm: f64,
    residual_max: f64,
    /// The largest parts below and above the band over the tipping modes; none when the comparison window closed
    /// before a window of the split (an early slip).
    below_max: Option<f64>,
    above_max: Option<f64>,
    band_hz: f64,
    /// The first slip onset, s.
    first_slip_s: Option<f64>,
    failed: bool,
}

/// The undercarriage a row stands on: the type's tyres, and its oleos.
#[derive(Clone, Copy)]
struct Undercarriage {
    tyres: bool,
    oleos: bool,
}

impl Undercarriage {
    const RIGID: Undercarriage = Undercarriage {
        tyres: false,
        oleos: false,
    };
    const OLEOS: Undercarriage = Undercarriage {
        tyres: false,
        oleos: true,
    };
    const TYPE: Undercarriage = Undercarriage {
        tyres: true,
        oleos: true,
    };

    fn name(self) -> &'static str {
        match (self.tyres, self.oleos) {
            (false, false) => "rigid wheels and struts",
            (false, true) => "rigid wheels, oleos",
            (true, false) => "tyres, rigid struts",
            (true, true) => "tyres and oleos",
        }
    }
}

fn measure(file: &Path, step_hz: f64, iterations: i64, under: Undercarriage) -> Measured {
    let mut doc: toml_edit::DocumentMut = std::fs::read_to_string(file)
        .expect("the scenario reads")
        .parse()
        .expect("the scenario is TOML");
    doc["duration_s"] = toml_edit::value(DURATION_S);
    doc["solver"]["step_hz"] = toml_edit::value(step_hz);
    doc["solver"]["iterations"] = toml_edit::value(iterations);
    doc["undercarriage"]["tyres"] = toml_edit::value(under.tyres);
    doc["undercarriage"]["oleos"] = toml_edit::value(under.oleos);
    let sc = scenario::parse(file, doc.to_string()).expect("the scenario loads");
    let (run, cmp) = super::run_compared(&sc);
    let split = &cmp.residual_split;
    let tips = || {
        split
            .modes
            .iter()
            .filter(|(m, _)| m.name().starts_with("tip_"))
            .map(|(_, s)| s)
    };
    Measured {
        mms_above: split.deck_mms.dynamic_rms,
        aero_above: split.aero_over_weight.dynamic_rms,
        slide_mm: run.outcome.slide_distance_m * 1e3,
        residual_max: cmp
            .modes
            .iter()
            .filter(|m| {
                m.model == helistab_analytic::Fidelity::RigidBody
                    && m.mode.name().starts_with("tip_")
            })
            .filter_map(|m| m.ros_max_abs_diff)
            .fold(0.0, f64::max),
        below_max: tips()
            .filter(|s| s.samples > 0)
            .map(|s| s.quasi_static_max)
            .reduce(f64::max),
        above_max: tips()
            .filter(|s| s.samples > 0)
            .map(|s| s.dynamic_max)
            .reduce(f64::max),
        band_hz: split.band_hz,
        first_slip_s: run
            .onsets
            .iter()
            .find(|o| o.kind == helistab_sim::OnsetKind::Slip)
            .map(|o| o.t),
        failed: run.failure.is_some(),
    }
}

pub fn section(root: &Path) {
    let recorded = root.join("scenarios/recorded/as332l2_mpog.toml");
    let smooth = root.join("examples/recorded_deck/generator.toml");
    println!("## Recorded inputs: the AS332 L2 at MPOG on a 2 Hz deck record, its first {DURATION_S:.0} s\n");
    println!("### What the record puts above the quasi-static band (rigid wheels, oleos, 240 Hz × 4, band 0.5 Hz)\n");
    println!(
        "| inputs | MMS above the band, RMS | aerodynamic force / weight above the band, RMS |"
    );
    println!("|---|---|---|");
    for (name, file) in [
        ("the 2 Hz record, splined", &recorded),
        ("the smooth sea state and gusts it samples", &smooth),
    ] {
        let m = measure(file, 240.0, 4, Undercarriage::OLEOS);
        println!("| {name} | {:.2e} | {:.2e} |", m.mms_above, m.aero_above);
    }
    println!();
    println!("### Creep and residual against the step and the iterations\n");
    println!(
        "| undercarriage | step × iterations | contact path over the deck, mm | first slip, s | max \\|ROS_sim − ROS_rigid\\| (tipping), before it | below the band | above the band | band, Hz |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    let mut rows: Vec<(Undercarriage, f64, i64)> =
        [(120.0, 1), (240.0, 1), (240.0, 4), (480.0, 1), (480.0, 4)]
            .into_iter()
            .map(|(hz, it)| (Undercarriage::OLEOS, hz, it))
            .collect();
    rows.push((Undercarriage::RIGID, 240.0, 4));
    rows.push((Undercarriage::TYPE, 240.0, 4));
    for (under, hz, it) in rows {
        let m = measure(&recorded, hz, it, under);
        let wheels = under.name();
        if m.failed {
            println!("| {wheels} | {hz:.0} Hz × {it} | failed | | | | | |");
            continue;
        }
        let or_dash = |x: Option<f64>, f: &dyn Fn(f64) -> String| x.map_or("—".to_string(), f);
        println!(
            "| {wheels} | {hz:.0} Hz × {it} | {:.3} | {} | {:.2e} | {} | {} | {:.2} |",
            m.slide_mm,
            or_dash(m.first_slip_s, &|t| format!("{t:.2}")),
            m.residual_max,
            or_dash(m.below_max, &|x| format!("{x:.2e}")),
            or_dash(m.above_max, &|x| format!("{x:.2e}")),
            m.band_hz
        );
    }
    println!();
    rocking(root);
}

/// The pulse that sets the body rocking: its start, duration (s) and amplitude (m/s²), small enough that it neither
/// tips nor slides the body.
const PULSE_START_S: f64 = 1.0;
const PULSE_S: f64 = 0.05;
const PULSE_M_S2: f64 = 2.0;

/// rapier's softness of a contact with a fixed body (the deck frame's deck): natural frequency (Hz), damping ratio.
const RAPIER_STATIC_SOFTNESS: (f64, f64) = (60.0, 10.0);

/// The 1/e decay time (s) of a spring-damper of natural frequency `f_hz` and damping ratio `zeta` on its own mass,
/// which rapier's soft contact is designed to be on the contact's projected mass: the slow root when overdamped,
/// the envelope when it rings.
fn spring_decay_s(f_hz: f64, zeta: f64) -> f64 {
    let w = 2.0 * std::f64::consts::PI * f_hz;
    if zeta >= 1.0 {
        1.0 / (w * (zeta - (zeta * zeta - 1.0).sqrt()))
    } else {
        1.0 / (zeta * w)
    }
}

/// A row of the rocking table: step (Hz), iterations, and the contact settings that differ from the defaults.
struct Rocking {
    hz: f64,
    iterations: i64,
    /// rapier's contact softness, Hz and damping ratio.
    softness: Option<(f64, f64)>,
    friction_in_bias_pass: bool,
    contact_recycling: bool,
}

impl Rocking {
    const fn at(hz: f64, iterations: i64) -> Rocking {
        Rocking {
            hz,
            iterations,
            softness: None,
            friction_in_bias_pass: true,
            contact_recycling: false,
        }
    }
    const fn soft(hz: f64, iterations: i64, frequency_hz: f64, damping_ratio: f64) -> Rocking {
        Rocking {
            softness: Some((frequency_hz, damping_ratio)),
            ..Rocking::at(hz, iterations)
        }
    }

    fn contact(&self) -> String {
        let mut words = Vec::new();
        match self.softness {
            Some((f, z)) => words.push(format!("{f:.0} Hz, ζ {z}")),
            None => words.push("rapier's (60 Hz, ζ 10)".into()),
        }
        if !self.friction_in_bias_pass {
            words.push("no friction in the bias pass".into());
        }
        if self.contact_recycling {
            words.push("contact recycling".into());
        }
        words.join(", ")
    }
}

/// The rows: the step and the iterations at rapier's softness, then the softness and the other contact settings
/// at the default step.
const ROCKING_ROWS: [Rocking; 14] = [
    Rocking::at(240.0, 1),
    Rocking::at(240.0, 4),
    Rocking::at(480.0, 1),
    Rocking::at(480.0, 4),
    Rocking::at(960.0, 1),
    Rocking::at(960.0, 4),
    Rocking::soft(240.0, 4, 60.0, 1.0),
    Rocking::soft(240.0, 4, 60.0, 0.1),
    Rocking::soft(240.0, 4, 30.0, 0.1),
    Rocking::soft(240.0, 4, 15.0, 0.1),
    Rocking::soft(960.0, 4, 15.0, 0.1),
    Rocking::soft(240.0, 4, 120.0, 10.0),
    Rocking {
        friction_in_bias_pass: false,
        ..Rocking::at(240.0, 4)
    },
    Rocking {
        contact_recycling: true,
        ..Rocking::at(240.0, 4)
    },
];

/// The rocking mode of the reference type on rapier's rigid contacts: a 0.05 s, 2 m/s² sideways pulse of the deck,
/// then the body's free roll rate about the deck's x axis, its frequency from the zero crossings and its damping
/// ratio from the decrement of successive peaks of one sign, against the step, the iterations and the contact
/// settings.
pub fn rocking(root: &Path) {
    let file = root.join("scenarios/reference/pulse_tip.toml");
    println!("### The rocking mode on rigid contacts (the reference type, a 0.05 s sideways pulse of 2 m/s²)\n");
    println!(
        "| step × iterations | contact | free roll rate's decay to 1/e, ms | the contact spring's own, ms | sign changes above 1 % | peak roll rate, rad/s |"
    );
    println!("|---|---|---|---|---|---|");
    for row in &ROCKING_ROWS {
        let (hz, it) = (row.hz, row.iterations);
        let mut doc: toml_edit::DocumentMut = std::fs::read_to_string(&file)
            .expect("the scenario reads")
            .parse()
            .expect("the scenario is TOML");
        doc["duration_s"] = toml_edit::value(3.0);
        doc["deck_motion"]["amplitude_m_s2"] = toml_edit::value(PULSE_M_S2);
        doc["deck_motion"]["start_s"] = toml_edit::value(PULSE_START_S);
        doc["deck_motion"]["duration_s"] = toml_edit::value(PULSE_S);
        doc["deck_motion"]["direction_deg"] = toml_edit::value(0.0);
        doc["solver"]["step_hz"] = toml_edit::value(hz);
        doc["solver"]["iterations"] = toml_edit::value(it);
        if let Some((f, z)) = row.softness {
            doc["solver"]["contact_frequency_hz"] = toml_edit::value(f);
            doc["solver"]["contact_damping_ratio"] = toml_edit::value(z);
        }
        doc["solver"]["friction_in_bias_pass"] = toml_edit::value(row.friction_in_bias_pass);
        doc["solver"]["contact_recycling"] = toml_edit::value(row.contact_recycling);
        let contact = row.contact();
        let sc = scenario::parse(&file, doc.to_string()).expect("the scenario loads");
        let model = sc.helicopter().expect("the type loads");
        let (_, samples) = runner::run(&sc, &model);
        // The free response: from the pulse's end, the roll rate relative to the still deck.
        let free: Vec<(f64, f64)> = samples
            .iter()
            .filter(|s| s.sim.t > PULSE_START_S + PULSE_S)
            .map(|s| (s.sim.t, s.sim.w_body_world.x))
            .collect();
        // From the free response's largest |rate| on: the time it takes to fall to 1/e of it, and how often it
        // changes sign while above a hundredth of it (a mode that rings changes sign; a relaxation does not).
        let Some(&(t_peak, w_peak)) = free.iter().max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
        else {
            continue;
        };
        let after: Vec<(f64, f64)> = free.iter().copied().filter(|(t, _)| *t >= t_peak).collect();
        let decay_ms = after
            .iter()
            .find(|(_, w)| w.abs() < w_peak.abs() / std::f64::consts::E)
            .map(|(t, _)| (t - t_peak) * 1e3);
        let live: Vec<f64> = after
            .iter()
            .map(|(_, w)| *w)
            .take_while(|w| w.abs() > 0.01 * w_peak.abs() || w.signum() != w_peak.signum())
            .filter(|w| w.abs() > 0.01 * w_peak.abs())
            .collect();
        let sign_changes = live
            .windows(2)
            .filter(|w| w[0].signum() != w[1].signum())
            .count();
        let (f, z) = row.softness.unwrap_or(RAPIER_STATIC_SOFTNESS);
        let decay = decay_ms.map_or("—".to_string(), |d| format!("{d:.1}"));
        println!(
            "| {hz:.0} Hz × {it} | {contact} | {decay} | {:.1} | {sign_changes} | {:.2e} |",
            spring_decay_s(f, z) * 1e3,
            w_peak.abs()
        );
    }
    println!();
}
