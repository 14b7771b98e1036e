//! Arrangement construction for n seeded random ellipses, each overlapping about three others
//! (n = 300 is the size of the CGAL comparison, about 870 intersection points).
//! `cargo bench --bench arrangement`.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use ptzcov::arrangement::Arrangement;
use ptzcov::kernel::Kernel;
use ptzcov::workload::random_ellipses;
use std::hint::black_box;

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
}

criterion_group!(benches, arrangement);
criterion_main!(benches);
