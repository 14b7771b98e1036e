//! Kernel: pair intersection on random pairs (the filtered path) and on degenerate pairs (the
//! exact path), by the certified kernel and by the plain floating-point one, whose answers on
//! the degenerate fixtures are then checked. `cargo bench --bench kernel`.

#[path = "../tests/data/pairs/fixtures.rs"]
mod pairs;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use ptzcov::benchmark::random_pairs;
use ptzcov::kernel::{ConicKernel, Ellipse, FloatKernel, Kernel, Predicate};
use std::hint::black_box;

/// The pairs of `kernel/degenerate_pair`: tangencies, osculation, identical curves, a gap of
/// 2⁻⁵⁰ and two ellipses through one point.
const DEGENERATE: [&str; 6] = [
    "external_tangent_circles",
    "internal_tangent_two_points",
    "osculating_inside",
    "identical_turned_axes",
    "near_tangent_gap_2m50",
    "through_one_point_01",
];

/// Intersects `pairs` in turn with `k`, and reports how often the filter decided.
fn bench_pairs<K: ConicKernel + Default>(
    c: &mut Criterion,
    name: &str,
    pairs: &[(Ellipse, Ellipse)],
) {
    let k = K::default();
    c.bench_function(name, |b| {
        let mut i = 0;
        b.iter(|| {
            let (p, q) = &pairs[i % pairs.len()];
            i += 1;
            black_box(k.intersect_ellipses(black_box(p), black_box(q)))
        })
    });
    let n = k.counters();
    eprintln!(
        "{name}: filter {} exact {}",
        n.filter(Predicate::Pair),
        n.exact(Predicate::Pair)
    );
}

/// What exactness buys: the fixtures whose relation or multiplicities each kernel gets wrong.
fn report_wrong<K: ConicKernel>(k: &K) {
    let all = pairs::all();
    let wrong: Vec<_> = all
        .iter()
        .filter(|f| {
            let x = k.intersect_ellipses(&f.a, &f.b);
            let mults: Vec<u8> = x.points.iter().map(|p| p.multiplicity).collect();
            format!("{:?}", x.relation) != f.relation || mults != f.multiplicities
        })
        .map(|f| f.name.as_str())
        .collect();
    eprintln!(
        "{} kernel wrong on {} of {} fixtures: {wrong:?}",
        k.name(),
        wrong.len(),
        all.len()
    );
}

fn kernels(c: &mut Criterion) {
    let random = random_pairs(1000, 7);
    let degenerate: Vec<_> = DEGENERATE
        .iter()
        .map(|n| pairs::named(n))
        .map(|f| (f.a, f.b))
        .collect();
    bench_pairs::<Kernel>(c, "kernel/random_pair", &random);
    bench_pairs::<Kernel>(c, "kernel/degenerate_pair", &degenerate);
    bench_pairs::<FloatKernel>(c, "kernel/float/random_pair", &random);
    bench_pairs::<FloatKernel>(c, "kernel/float/degenerate_pair", &degenerate);
    report_wrong(&Kernel::new());
    report_wrong(&FloatKernel::new());
    // The pairs the kernel_pair fuzz target reported (matrix entries from 10⁻³²³ to 10³⁰⁵):
    // each decision on its own, both orders.
    let mut g = c.benchmark_group("kernel/fuzz_pair");
    g.sample_size(10);
    for f in pairs::fuzz() {
        let k = Kernel::new();
        g.bench_with_input(BenchmarkId::from_parameter(&f.name), &f, |b, f| {
            b.iter(|| {
                black_box(k.intersect_ellipses(black_box(&f.a), black_box(&f.b)));
                black_box(k.intersect_ellipses(black_box(&f.b), black_box(&f.a)))
            })
        });
    }
    g.finish();
}

criterion_group!(benches, kernels);
criterion_main!(benches);
