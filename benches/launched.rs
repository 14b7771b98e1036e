//! Swarms launched from one spot (`ptzcov::workload::launched_swarm`, seed 1, PTZ cameras) of
//! 100, 1000 and 5000 agents: one control step, one `eval --json` report (with every agent's
//! local view), and the full arrangement of every crossing (100 only: at 1000 today's path grew
//! past 19 GB before it was stopped). Small sample counts. `cargo bench --bench launched`.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use ptzcov::benchmark::launched::{eval, full_arrangement};
use ptzcov::benchmark::step;
use ptzcov::coverage::CameraMode;
use ptzcov::workload::launched_swarm;
use std::hint::black_box;

fn launched(c: &mut Criterion) {
    let swarms: Vec<_> = [100usize, 1000, 5000]
        .map(|n| (n, launched_swarm(n, 1, CameraMode::Ptz)))
        .into();
    let mut g = c.benchmark_group("launched_step");
    g.sample_size(10);
    for (n, s) in &swarms {
        g.bench_with_input(BenchmarkId::from_parameter(n), s, |b, s| {
            b.iter(|| black_box(step(s)))
        });
    }
    g.finish();
    let mut g = c.benchmark_group("launched_eval");
    g.sample_size(10);
    for (n, s) in &swarms {
        g.bench_with_input(BenchmarkId::from_parameter(n), s, |b, s| {
            b.iter(|| black_box(eval(s)))
        });
    }
    g.finish();
    let mut g = c.benchmark_group("launched_full_arrangement");
    g.sample_size(10);
    for (n, s) in swarms.iter().filter(|(n, _)| *n <= 100) {
        g.bench_with_input(BenchmarkId::from_parameter(n), s, |b, s| {
            b.iter(|| black_box(full_arrangement(s)))
        });
    }
    g.finish();
}

criterion_group!(benches, launched);
criterion_main!(benches);
