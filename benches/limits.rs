//! `helistab limits` on the default grid (72 RWD × 41 speeds × 72 θ_h × 5 modes, 4 wind-limit levels) of
//! `scenarios/limits/s76_mpog.toml`, the still-air polar alone, and per mode the critical-MMS evaluations per second
//! (the least over θ_h at every RWD and speed of a coarser grid, one thread). Prints the figures; asserts nothing.

use criterion::{criterion_group, criterion_main, Criterion};
use helistab::limits::{compute, file, Parts};
use helistab_analytic::envelope::{least_critical_mms, LimitMode, Loads};
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

fn bench(c: &mut Criterion) {
    let spec =
        file::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/limits/s76_mpog.toml"))
            .expect("the shipped example loads");
    let full = compute(&spec, Parts::ALL);
    println!(
        "default grid: {} evaluations in {:.3} s ({:.2e} /s)",
        full.evaluations,
        full.wall_s,
        full.evaluations as f64 / full.wall_s
    );
    let polar = Parts {
        polar: true,
        envelope: false,
        wind_limits: false,
    };
    let p = compute(&spec, polar);
    println!(
        "still-air polar: {} evaluations in {:.6} s",
        p.evaluations, p.wall_s
    );
    let wind = spec.wind_loads();
    for mode in LimitMode::ALL {
        let n = AtomicU64::new(0);
        let s = spec.setting(Some(&n));
        let t = Instant::now();
        for &rwd in spec.rwd.iter().step_by(4) {
            for &u in spec.wind.iter().step_by(4) {
                let ext = Loads::of_wind(&s, &wind, rwd, u);
                std::hint::black_box(least_critical_mms(&s, mode, &ext, &spec.theta_h));
            }
        }
        let dt = t.elapsed().as_secs_f64();
        let k = n.load(Ordering::Relaxed);
        println!(
            "{:12} {k:>9} evaluations in {dt:.3} s: {:.2e} /s (one thread)",
            mode.name(),
            k as f64 / dt
        );
    }
    let mut g = c.benchmark_group("limits");
    g.sample_size(10);
    g.bench_function("default_grid_s76_mpog", |b| {
        b.iter(|| compute(&spec, Parts::ALL))
    });
    g.bench_function("still_air_polar", |b| b.iter(|| compute(&spec, polar)));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
