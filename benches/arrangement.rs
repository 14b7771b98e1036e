//! Arrangement construction for n seeded random ellipses, each overlapping about three others
//! (n = 300 is the size of the CGAL comparison, about 870 intersection points); and the cost
//! outliers of `../shared/cases/kernel/` (tests/data/pairs/cases/: extreme axes, needles,
//! subnormal offsets, tiny far-apart circles) and of the arrangement fuzz target
//! (tests/data/pairs/fuzz/arrangements.rs), whose counts tests/regressions/kernel.rs checks.
//! `cargo bench --bench arrangement`.

#[path = "../tests/data/pairs/fuzz/arrangements.rs"]
mod fuzz;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use ptzcov::arrangement::Arrangement;
use ptzcov::coverage::Region;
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
    // The arrangement fuzz target's reports, without and with the square Ω.
    let mut g = c.benchmark_group("arrangement_fuzz");
    g.sample_size(10);
    let square =
        Region::new(vec![[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0]]).expect("a square");
    let edges = square.edges();
    for (name, es) in [
        ("concentric_copies", fuzz::concentric_copies()),
        ("centre_6.7e-322", fuzz::centre_6_7e_322()),
    ] {
        let input: Vec<_> = es.into_iter().zip(0..).collect();
        for (omega, region) in [("", None), ("_square", Some(&edges[..]))] {
            let id = BenchmarkId::from_parameter(format!("{name}{omega}"));
            g.bench_with_input(id, &input, |b, input| {
                b.iter(|| black_box(Arrangement::build(&Kernel::new(), input, region)))
            });
        }
    }
    g.finish();
}

criterion_group!(benches, arrangement);
criterion_main!(benches);
