//! `helistab ros --cases` through its own reading, evaluation and writing (`cli::ros::evaluate_stream`): 20 000
//! cases as a JSON array and as JSON Lines, in memory, results to a sink. Criterion prints the cases per second.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use helistab::cli::ros::evaluate_stream;
use std::path::Path;

const CASES: usize = 20_000;

/// Case `k`: the documented example's helicopter under a deck tilt and a lift that vary from case to case.
fn case(k: usize) -> String {
    let x = k as f64 / CASES as f64;
    format!(
        r#"{{"id": "c{k}", "geometry": {{"FR": 5.0, "LY": 1.22, "CGX": 4.0, "CGY": 0.0, "CGZ": 1.6}},
 "mass": 5000.0, "mu": 0.65, "specific_force": [{}, {}, {}],
 "forces": [{{"label": "lift", "force": [0.0, 0.0, {}], "point": [4.0, 0.0, 3.5]}}],
 "moments": [[0.0, 0.0, 1200.0]]}}"#,
        2.0 * (7.0 * x).sin(),
        2.0 * (3.0 * x).cos(),
        -9.81 + (11.0 * x).sin(),
        9810.0 * x
    )
    .replace('\n', "")
}

fn bench(c: &mut Criterion) {
    let cases: Vec<String> = (0..CASES).map(case).collect();
    let array = format!("[{}]", cases.join(",\n"));
    let lines = cases.join("\n");
    let mut group = c.benchmark_group("ros_cases");
    group.sample_size(10);
    group.throughput(Throughput::Elements(CASES as u64));
    for (name, text, jsonl) in [("array", &array, false), ("jsonl", &lines, true)] {
        group.bench_function(name, |b| {
            b.iter(|| {
                evaluate_stream(Path::new("bench"), text.as_bytes(), std::io::sink(), jsonl)
                    .expect("the cases evaluate")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
