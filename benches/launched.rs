//! Swarms launched from one spot (`ptzcov::workload::launched_swarm`, seed 1, PTZ cameras) of
//! 100, 1000 and 5000 agents: one control step, one `eval --json` report (with every agent's
//! local view), and the full arrangement of every crossing, left out for a size whose memory would
//! not fit (estimated first: `benchmark::launched::full_fits`). Small
//! sample counts. `cargo bench --bench launched`.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use ptzcov::benchmark::launched::{ArrangementBytes, eval, full_arrangement, full_fits};
use ptzcov::benchmark::step;
use ptzcov::coverage::CameraMode;
use ptzcov::workload::launched_swarm;
use std::hint::black_box;

fn launched(c: &mut Criterion) {
    let bytes = ArrangementBytes::measure();
    let all: Vec<_> = [100usize, 1000, 5000]
        .map(|n| (n, launched_swarm(n, 1, CameraMode::Ptz)))
        .into();
    let swarms: Vec<_> = all.iter().collect();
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
    for (n, s) in all.iter().filter(|(_, s)| full_fits(s, bytes)) {
        g.bench_with_input(BenchmarkId::from_parameter(n), s, |b, s| {
            b.iter(|| black_box(full_arrangement(s)))
        });
    }
    g.finish();
}

criterion_group!(benches, launched);
criterion_main!(benches);
