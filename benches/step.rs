//! The full control step (arrangement, partition, H and gradient) for the case studies and for
//! seeded random swarms of 100, 1000 and 10000 agents; and the paper's polygon-clipping H on
//! the case studies with 120 and 1000 vertices per ellipse; the certified step (plus the
//! enclosures of H, the areas and the gradient) on the case studies and 100 and 1000 agents. `cargo bench --bench step`.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use ptzcov::benchmark::{certified_step, step};
use ptzcov::coverage::baseline::polygon_partition;
use ptzcov::workload::random_swarm;
use std::hint::black_box;

fn case(name: &str) -> ptzcov::coverage::Swarm {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("data")
        .join(name);
    ptzcov::io::load_scenario(&path)
        .expect("shipped scenario")
        .swarm
}

fn steps(c: &mut Criterion) {
    let mut g = c.benchmark_group("step");
    for (name, s) in [
        ("case_I", case("case_study_I.json")),
        ("case_II", case("case_study_II.json")),
    ] {
        g.bench_function(name, |b| b.iter(|| black_box(step(&s))));
    }
    for n in [100usize, 1000, 10000] {
        let s = random_swarm(n, 1);
        g.sample_size(if n >= 1000 { 10 } else { 30 });
        g.bench_with_input(BenchmarkId::from_parameter(n), &s, |b, s| {
            b.iter(|| black_box(step(s)))
        });
    }
    g.finish();
    let mut g = c.benchmark_group("certified_step");
    for (name, s) in [
        ("case_I", case("case_study_I.json")),
        ("case_II", case("case_study_II.json")),
    ] {
        g.bench_function(name, |b| b.iter(|| black_box(certified_step(&s))));
    }
    for n in [100usize, 1000] {
        let s = random_swarm(n, 1);
        g.sample_size(if n >= 1000 { 10 } else { 30 });
        g.bench_with_input(BenchmarkId::from_parameter(n), &s, |b, s| {
            b.iter(|| black_box(certified_step(s)))
        });
    }
    g.finish();
    let mut g = c.benchmark_group("polygon_baseline");
    g.sample_size(10);
    for (name, s) in [
        ("case_I", case("case_study_I.json")),
        ("case_II", case("case_study_II.json")),
    ] {
        for vertices in [120usize, 1000] {
            g.bench_function(format!("{name}/{vertices}"), |b| {
                b.iter(|| black_box(polygon_partition(&s, vertices)))
            });
        }
    }
    g.finish();
}

criterion_group!(benches, steps);
criterion_main!(benches);
