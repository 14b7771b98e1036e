//! Kernel: pair intersection on random pairs (the filtered path) and on degenerate pairs (the
//! exact path). `cargo bench --bench kernel`.

use criterion::{Criterion, criterion_group, criterion_main};
use ptzcov::benchmark::random_pairs;
use ptzcov::kernel::{Ellipse, Kernel};
use std::hint::black_box;

fn circle(c: [f64; 2], r: f64) -> Ellipse {
    Ellipse::new(c, [[r, 0.0], [0.0, r]]).expect("valid")
}

/// Pairs whose answers need exact arithmetic: tangencies, osculation, identical curves, a gap of
/// 2⁻⁵⁰ and three ellipses through one point.
fn degenerate_pairs() -> Vec<(Ellipse, Ellipse)> {
    let e = Ellipse::new([0.0, 0.0], [[2.0, 0.0], [0.0, 1.0]]).expect("valid");
    let turned = Ellipse::new([0.0, 0.0], [[0.0, -2.0], [1.0, 0.0]]).expect("valid");
    let m = [[1.0, 0.25], [0.5, 0.75]];
    let through = Ellipse::new([0.125 - m[0][0], -0.25 - m[1][0]], m).expect("valid");
    let m2 = [[0.5, -0.5], [0.75, 1.0]];
    let through2 = Ellipse::new([0.125 - m2[0][0], -0.25 - m2[1][0]], m2).expect("valid");
    vec![
        (circle([0.0, 0.0], 1.0), circle([2.0, 0.0], 1.0)),
        (circle([0.0, 0.0], 1.0), e),
        (circle([1.5, 0.0], 0.5), e),
        (e, turned),
        (
            circle([0.0, 0.0], 1.0),
            circle([2.0 - 2f64.powi(-50), 0.0], 1.0),
        ),
        (through, through2),
    ]
}

/// Intersects `pairs` in turn, and reports how often the filter decided.
fn bench_pairs(c: &mut Criterion, name: &str, pairs: &[(Ellipse, Ellipse)]) {
    let k = Kernel::new();
    c.bench_function(name, |b| {
        let mut i = 0;
        b.iter(|| {
            let (p, q) = &pairs[i % pairs.len()];
            i += 1;
            black_box(k.intersect_ellipses(black_box(p), black_box(q)))
        })
    });
    let n = k.counters();
    eprintln!("{name}: filter {} exact {}", n.pair_filter, n.pair_exact);
}

fn pairs(c: &mut Criterion) {
    bench_pairs(c, "kernel/random_pair", &random_pairs(1000, 7));
    bench_pairs(c, "kernel/degenerate_pair", &degenerate_pairs());
}

criterion_group!(benches, pairs);
criterion_main!(benches);
