//! Hot paths of the analytic model (figures in `docs/performance.md`; run `cargo bench -p helistab-analytic`).
//! - all three tipping ROS from a load state (target ≥ 5·10⁷ per second per core);
//! - the exact sliding ROS (target ≥ 10⁶ per second);
//! - the critical-MMS limit over 361 relative wind directions × 200 wind speeds (target < 10 ms).

use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use helistab_analytic::limits::critical_mms_tip_any;
use helistab_analytic::ros_all;
use helistab_analytic::{ros_slide_exact, ros_slide_exact_from, ros_slide_exact_near, Centre};
use helistab_analytic::{Geometry, LoadState, PointForce};
use nalgebra::{Vector2, Vector3};

fn geometry() -> Geometry {
    Geometry::tricycle(5.0, 1.22, 4.0, 0.05, 1.6).unwrap()
}

fn loads() -> ([PointForce; 2], [Vector3<f64>; 1]) {
    (
        [
            PointForce {
                force_body: Vector3::new(0.0, 0.0, 9810.0),
                p_body: Vector3::new(4.0, 0.0, 3.5),
            },
            PointForce {
                force_body: Vector3::new(-300.0, 2500.0, 0.0),
                p_body: Vector3::new(5.0, 0.0, 1.8),
            },
        ],
        [Vector3::new(0.0, 0.0, 1200.0)],
    )
}

fn tipping(c: &mut Criterion) {
    let g = geometry();
    let (forces, moments) = loads();
    let mut group = c.benchmark_group("tipping");
    group.throughput(Throughput::Elements(1));
    group.bench_function("ros_all_three_axes", |b| {
        let mut ay = 0.0;
        b.iter(|| {
            ay += 1e-9;
            let load = LoadState {
                mass: 5000.0,
                f_specific_body: Vector3::new(0.3, 1.2 + ay, -9.81),
                forces: black_box(&forces),
                moments_body: black_box(&moments),
            };
            black_box(ros_all(black_box(&g), &load).unwrap())
        })
    });
    let evaluator = helistab_analytic::TipEvaluator::new(&g, 5000.0, &forces, &moments);
    group.bench_function("tip_evaluator_three_axes", |b| {
        let mut ay = 0.0;
        b.iter(|| {
            ay += 1e-9;
            black_box(evaluator.ros(&Vector3::new(0.3, 1.2 + ay, -9.81)).unwrap())
        })
    });
    // Throughput over a batch of independent states (a sweep over deck motion): evaluations overlap in the CPU.
    let states: Vec<Vector3<f64>> = (0..1024)
        .map(|i| Vector3::new(0.3 - 1e-4 * i as f64, 1.2 + 1e-3 * i as f64, -9.81))
        .collect();
    group.throughput(Throughput::Elements(states.len() as u64));
    group.bench_function("tip_evaluator_batch_1024", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for f in &states {
                acc += evaluator.ros(black_box(f)).map(|r| r.ros[0]).unwrap_or(0.0);
            }
            black_box(acc)
        })
    });
    group.finish();
}

fn sliding(c: &mut Criterion) {
    let g = geometry();
    let (forces, moments) = loads();
    let mut group = c.benchmark_group("sliding");
    group.throughput(Throughput::Elements(1));
    // Cycle through states whose critical centre is interior, at a wheel, and translation.
    let states = [
        Vector3::new(0.3, 1.2, -9.81),
        Vector3::new(-2.5, 0.4, -9.81),
        Vector3::new(0.0, 0.0, -9.81),
        Vector3::new(1.5, -2.0, -9.0),
    ];
    group.bench_function("ros_slide_exact", |b| {
        let mut k = 0usize;
        b.iter(|| {
            k = (k + 1) % states.len();
            let load = LoadState {
                mass: 5000.0,
                f_specific_body: states[k],
                forces: black_box(&forces),
                moments_body: black_box(&moments),
            };
            black_box(ros_slide_exact(black_box(&g), &load, 0.5).unwrap())
        })
    });
    // Along a run: the same in-plane loads turning slowly (a yawing side force with a yaw moment, an interior
    // centre), cold at every step against warm from the last step's centre.
    let g = geometry();
    let reactions = helistab_analytic::Reactions {
        f_r: [12e3, 19e3, 18e3],
    };
    let load_at = |k: usize| {
        let t = k as f64 * 1e-3;
        helistab_analytic::InPlaneLoad {
            f_h_body: Vector2::new(4e3 * t.cos(), 6e3 * t.sin()),
            m_z_n: 9e3 + 2e3 * (0.7 * t).sin(),
        }
    };
    group.bench_function("ros_slide_exact_along_a_run_cold", |b| {
        let mut k = 0usize;
        b.iter(|| {
            k += 1;
            black_box(ros_slide_exact_from(black_box(&g), &load_at(k), &reactions, 0.5).unwrap())
        })
    });
    group.bench_function("ros_slide_exact_along_a_run_warm", |b| {
        let mut k = 0usize;
        let mut near = None;
        b.iter(|| {
            k += 1;
            let r =
                ros_slide_exact_near(black_box(&g), &load_at(k), &reactions, 0.5, near).unwrap();
            near = match r.centre {
                Centre::Interior(c) => Some(c),
                _ => None,
            };
            black_box(r)
        })
    });
    group.finish();
}

/// A parametric wind: fuselage drag k_w(β)·U² with R_w(β) = (max+min)/2 − (max−min)/2·cos 2β (Eq. 13) along the
/// wind at the centre of pressure, and MPOG lift (L_U·U + R_0) at the hub (Eq. 14, below U_L). Numbers
/// illustrative.
fn wind_loads(beta: f64, u: f64) -> [PointForce; 2] {
    let (rw_max, rw_min, a_side, rho) = (1.0, 0.2, 30.0, 1.225);
    let rw = 0.5 * (rw_max + rw_min) - 0.5 * (rw_max - rw_min) * (2.0 * beta).cos();
    let drag = 0.5 * rho * a_side * rw * u * u;
    [
        PointForce {
            force_body: Vector3::new(beta.cos(), -beta.sin(), 0.0) * drag,
            p_body: Vector3::new(5.5, 0.0, 1.8),
        },
        PointForce {
            force_body: Vector3::new(0.0, 0.0, 480.0 * u + 4900.0),
            p_body: Vector3::new(4.0, 0.0, 3.5),
        },
    ]
}

fn limits(c: &mut Criterion) {
    let g = geometry();
    c.bench_function("critical_mms_grid_361x200", |b| {
        b.iter(|| {
            let mut worst = f64::INFINITY;
            for i in 0..361 {
                let beta = (i as f64).to_radians();
                for j in 0..200 {
                    let u = 0.1 * j as f64;
                    let forces = wind_loads(beta, u);
                    if let Some((m, _)) =
                        critical_mms_tip_any(&g, black_box(0.3), 9.81, 5000.0, &forces, &[])
                            .unwrap()
                    {
                        worst = worst.min(m);
                    }
                }
            }
            black_box(worst)
        })
    });
}

criterion_group!(benches, tipping, sliding, limits);
criterion_main!(benches);
