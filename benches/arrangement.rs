//! Arrangement construction for n seeded random ellipses, each overlapping about three others
//! (n = 300 is the size of the CGAL comparison, about 870 intersection points); and the cost
//! outliers of `../shared/cases/kernel/` (tests/data/pairs/cases/: extreme axes, needles,
//! subnormal offsets, tiny far-apart circles), whose counts tests/regressions/kernel.rs checks.
//! `cargo bench --bench arrangement`.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use ptzcov::arrangement::Arrangement;
use ptzcov::kernel::Kernel;
use ptzcov::workload::random_ellipses;
use std::hint::black_box;

const OUTLIERS: [&str; 7] = [
    "slow_maxaxes",
    "slow_needles_1e-300",
    "slow_needles_rot",
    "slow_subnormal_centres_3",
    "slow_subnormal_centres_6",
    "perf_grid_two_tiny_far",
    "rejected_tiny_1e-300",
];

fn arrangement(c: &mut Criterion) {
    let mut g = c.benchmark_group("arrangement");
    for n in [10usize, 100, 300, 1000, 10000] {
        let input: Vec<_> = random_ellipses(n, 1)
            .into_iter()
            .enumerate()
            .map(|(i, e)| (e, i))
            .collect();
        g.sample_size(if n >= 1000 { 10 } else { 30 });
        g.bench_with_input(BenchmarkId::from_parameter(n), &input, |b, input| {
            b.iter(|| black_box(Arrangement::build(&Kernel::new(), input, None)))
        });
    }
    g.finish();
    let mut g = c.benchmark_group("arrangement_outlier");
    g.sample_size(10);
    for name in OUTLIERS {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/data/pairs/cases")
            .join(format!("{name}.txt"));
        let input: Vec<_> = ptzcov::io::read_ellipses(&path)
            .expect("a valid ellipse list")
            .into_iter()
            .zip(0..)
            .collect();
        g.bench_with_input(BenchmarkId::from_parameter(name), &input, |b, input| {
            b.iter(|| black_box(Arrangement::build(&Kernel::new(), input, None)))
        });
    }
    g.finish();
}

criterion_group!(benches, arrangement);
criterion_main!(benches);
