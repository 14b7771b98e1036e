//! Kernel benchmarks: pair intersection on random pairs (filtered path) and on degenerate pairs
//! (exact path). `cargo bench --bench kernel`.

use criterion::{Criterion, criterion_group, criterion_main};
use ptzcov::kernel::{Ellipse, Kernel};
use std::hint::black_box;

/// Deterministic xorshift generator, so the pairs are the same on every run.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn ellipse(&mut self) -> Ellipse {
        let c = [self.next(), self.next()];
        let a = 0.1 + 0.4 * self.next();
        let b = 0.1 + 0.4 * self.next();
        Ellipse::from_axes(c, a, b, std::f64::consts::PI * self.next()).unwrap()
    }
}

fn random_pairs(c: &mut Criterion) {
    let mut rng = Rng(0x9e3779b97f4a7c15);
    let pairs: Vec<(Ellipse, Ellipse)> =
        (0..1000).map(|_| (rng.ellipse(), rng.ellipse())).collect();
    let k = Kernel::new();
    c.bench_function("kernel/random_pair", |b| {
        let mut i = 0;
        b.iter(|| {
            let (p, q) = &pairs[i % pairs.len()];
            i += 1;
            black_box(k.intersect_ellipses(black_box(p), black_box(q)))
        })
    });
    let n = k.counters();
    eprintln!(
        "random pairs: filter {} exact {}",
        n.pair_filter, n.pair_exact
    );
}

criterion_group!(benches, random_pairs);
criterion_main!(benches);
