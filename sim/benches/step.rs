//! One step of the scene (the reference helicopter on a rolling deck, validated settings). Run
//! `cargo bench -p helistab-sim`; figures in `docs/performance.md`.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use helistab_analytic::STANDARD_GRAVITY;
use helistab_models::{
    load_urdf, AngleProfile, DeckMotion, HelicopterModel, Placement, SingleAxisRotation,
};
use helistab_sim::{Scene, SolverSettings};
use nalgebra::{Unit, Vector3};
use std::path::Path;

fn step(c: &mut Criterion) {
    let helicopters = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/helicopters");
    let rigid = load_urdf(&helicopters.join("reference.urdf")).unwrap();
    // The same type on its tyres: explicit forces in place of rapier's wheel contacts.
    let tyred = HelicopterModel::load(
        &helicopters.join("reference.urdf"),
        Some(&helicopters.join("reference.toml")),
    )
    .unwrap();
    let deck = SingleAxisRotation {
        axis_deck: Unit::new_unchecked(-Vector3::x()),
        pivot_deck: Vector3::new(0.0, 0.0, -10.0),
        profile: AngleProfile::Harmonic {
            amplitude: 10f64.to_radians(),
            period_s: 8.0,
        },
    };
    let mut group = c.benchmark_group("scene");
    group.throughput(Throughput::Elements(1));
    let frame = SolverSettings {
        deck_frame: true,
        ..SolverSettings::default()
    };
    for (name, model, settings) in [
        ("step_240hz_x4", &rigid, SolverSettings::default()),
        ("step_240hz_x4_deck_frame", &rigid, frame),
        (
            "step_240hz_x1_deck_frame",
            &rigid,
            SolverSettings {
                num_solver_iterations: 1,
                ..frame
            },
        ),
        ("step_240hz_x4_deck_frame_tyres", &tyred, frame),
        (
            "step_240hz_x1_deck_frame_tyres",
            &tyred,
            SolverSettings {
                num_solver_iterations: 1,
                ..frame
            },
        ),
        (
            "step_960hz_x1",
            &rigid,
            SolverSettings {
                dt: 1.0 / 960.0,
                num_solver_iterations: 1,
                ..SolverSettings::default()
            },
        ),
    ] {
        let g = Vector3::new(0.0, 0.0, -STANDARD_GRAVITY);
        let mut scene = Scene::new(
            model,
            &helistab_models::Helideck::circle(22.0, nalgebra::Vector2::new(4.0, 0.0)),
            &Placement::default(),
            &deck.state(0.0),
            0.65,
            &settings,
            g,
        );
        let mut k = 0u64;
        group.bench_function(name, |b| {
            b.iter(|| {
                k += 1;
                // Wrap the time so the deck keeps rolling within ±10° however many iterations criterion runs.
                let t = (k % 7680) as f64 * settings.dt;
                scene.step(&deck.state(t), &[], Vector3::zeros())
            })
        });
    }
    group.finish();
}

criterion_group!(benches, step);
criterion_main!(benches);
