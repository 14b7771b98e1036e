//! Certified enclosures (src/certify, proofs/enclosures.md): they contain the independent
//! 256-bit reference and the f64 results, on random and degenerate configurations.

mod common;

use ptzcov::certify::{Arith, Big, Enclosures, enclose, reference};
use ptzcov::coverage::{Partition, Swarm};
use ptzcov::kernel::Kernel;

type R = Big<256>;

fn inside(b: [f64; 2], x: &R, what: &str) {
    assert!(
        b[0] <= x.lo() && x.hi() <= b[1],
        "{what}: enclosure {b:?} does not contain the reference [{}, {}]",
        x.lo(),
        x.hi()
    );
}

fn holds(b: [f64; 2], x: f64, what: &str) {
    assert!(b[0] <= x && x <= b[1], "{what}: {b:?} does not contain the f64 value {x}");
}

/// Every enclosure of `s` contains the 256-bit reference (itself ≤ 1e-60 wide) and the f64
/// value; returns the enclosures and the relative width of H's.
fn check(s: &Swarm) -> (Enclosures, f64) {
    let p = Partition::new(s, &Kernel::new());
    let e = enclose(&p, s);
    let (a, h) = reference::<R>(&p, s, 300);
    let h = h.expect("uniform density");
    assert!(h.width() <= 1e-60 * h.hi().abs().max(1e-300), "reference width {}", h.width());
    let hb = e.h.expect("certified");
    inside(hb, &h, "H");
    holds(hb, p.objective(), "H");
    for (i, (b, x)) in e.cell_area.iter().zip(&a.cells).enumerate() {
        inside(*b, x, &format!("|W_{i}|"));
        holds(*b, p.cell_area[i], &format!("|W_{i}|"));
    }
    for (k, (b, x)) in e.common_area.iter().zip(&a.commons).enumerate() {
        inside(*b, x, &format!("common {k}"));
        holds(*b, p.common_area[k], &format!("common {k}"));
    }
    inside(e.neutral_area, &a.neutral, "|O|");
    holds(e.neutral_area, p.neutral_area, "|O|");
    let rel = (hb[1] - hb[0]) / hb[1].abs().max(f64::MIN_POSITIVE);
    (e, rel)
}

#[test]
fn enclosures_contain_the_reference_on_random_swarms() {
    let mut worst: f64 = 0.0;
    for seed in 0..12 {
        let (_, rel) = check(&common::random_swarm(seed, 2 + (seed as usize % 9)));
        worst = worst.max(rel);
    }
    eprintln!("worst relative width of H: {worst:e}");
    assert!(worst <= 1e-12, "relative width of H {worst}");
}
