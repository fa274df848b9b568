//! Convergence study of the simulation on the reference tilt ramp: the port-wheel unload angle against the step and
//! the solver iterations (substeps), compared with the analytic zero crossing. Writes a markdown table to stdout.
//!
//!   cargo run --release --example convergence > docs/convergence.md
//!
//! Also the dynamic roll (a deck that accelerates continuously), where the step itself matters, and both again in
//! the deck's own frame (`[solver] deck_frame`); then the dynamic roll over the quasi-static validity study's fast
//! decks (`convergence/fast_decks.rs`). The reading of the tables is `examples/convergence_reading.md`, appended as
//! it is: the part before its fast-deck heading after the first four tables, the rest after the fast-deck tables.
//! Last, the recorded inputs (`convergence/recorded.rs`, its reading `convergence/recorded_reading.md`), which
//! `convergence recorded` prints alone.

#[path = "convergence/fast_decks.rs"]
mod fast_decks;
#[path = "convergence/recorded.rs"]
mod recorded;

use helistab::{runner, scenario};
use std::path::Path;

/// The scenario run to its end and compared with its analytic models, as `helistab run` does.
fn run_compared(sc: &scenario::Scenario) -> (runner::Run, helistab::Comparison) {
    let model = sc.helicopter().expect("the type loads");
    let (run, samples) = runner::run(sc, &model);
    let analytic = helistab::QuasiStatic::new(&model, sc);
    let cmp = helistab::compare(
        &run,
        &samples,
        &analytic,
        sc.deck_motion.as_ref(),
        &sc.agreement,
    );
    (run, cmp)
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    // `convergence recorded`: the recorded-input section alone, to measure it without the rest.
    if std::env::args().nth(1).as_deref() == Some("recorded") {
        recorded::section(root);
        return;
    }
    println!("# Convergence of the rapier scene\n");
    println!(
        "Regenerate with `cargo run --release --example convergence > docs/convergence.md`.\n"
    );
    for (name, mode, what, deck_frame) in [
        (
            "tilt_ramp_tip",
            "tip_NS",
            "deck inclination at the sim onset − at the analytic crossing (°)",
            false,
        ),
        (
            "dynamic_roll",
            "tip_NS",
            "sim onset time − analytic crossing time (ms)",
            false,
        ),
        (
            "tilt_ramp_tip",
            "tip_NS",
            "deck inclination at the sim onset − at the analytic crossing (°)",
            true,
        ),
        (
            "dynamic_roll",
            "tip_NS",
            "sim onset time − analytic crossing time (ms)",
            true,
        ),
    ] {
        let frame = if deck_frame {
            "deck frame"
        } else {
            "kinematic deck"
        };
        println!("## {name}, {frame}: {what}\n");
        let hz_list = [120.0, 240.0, 480.0, 960.0];
        let iters = [1usize, 2, 4, 8];
        print!("| step \\ iterations |");
        for i in iters {
            print!(" {i} |");
        }
        println!("\n|---|{}", "---|".repeat(iters.len()));
        for hz in hz_list {
            print!("| 1/{hz:.0} s |");
            for it in iters {
                let file = root.join(format!("scenarios/reference/{name}.toml"));
                let mut sc = scenario::load(&file).expect("scenario loads");
                sc.solver.dt = 1.0 / hz;
                sc.solver.num_solver_iterations = it;
                sc.solver.deck_frame = deck_frame;
                let (run, cmp) = run_compared(&sc);
                let m = cmp
                    .modes
                    .iter()
                    .find(|m| m.mode.name() == mode)
                    .expect("mode");
                let cell = match (name, m.onset_dangle, m.onset_dt) {
                    ("tilt_ramp_tip", Some(d), _) => format!("{:+.4}", d.to_degrees()),
                    (_, _, Some(dt)) => format!("{:+.2}", dt * 1e3),
                    _ => "no onset".to_string(),
                };
                let cell = if run.failure.is_some() {
                    "failed".to_string()
                } else {
                    cell
                };
                print!(" {cell} |");
            }
            println!();
        }
        println!();
    }
    let reading = include_str!("convergence_reading.md");
    let split = reading
        .find(fast_decks::READING_HEADING)
        .expect("the reading has a fast-deck part");
    print!("{}", &reading[..split]);
    fast_decks::section(root);
    print!("{}", &reading[split..]);
    recorded::section(root);
    print!("{}", include_str!("convergence/recorded_reading.md"));
}
