//! The kernel's predicates on degenerate pairs: two circles touching from outside (one double
//! point), an ellipse and its osculating circle (one point of multiplicity 4), a pair that
//! would osculate but for the rounding of √2 (a simple tangency), and a near-tangent pair 2⁻⁵⁰
//! apart (two crossings), each decided by the certified kernel and, for comparison, by plain
//! `f64`.
//! The counters show which pairs needed the exact path.
//!
//! `cargo run --example degenerate_pair`

use ptzcov::kernel::{ConicKernel, Curve, Ellipse, FloatKernel, Kernel, Predicate, Side};

fn describe<K: ConicKernel>(k: &K, a: &Ellipse, b: &Ellipse) -> String {
    let x = k.intersect_ellipses(a, b);
    let m: Vec<u8> = x.points.iter().map(|p| p.multiplicity).collect();
    format!("{:?}, multiplicities {m:?}", x.relation)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let unit = Ellipse::from_axes([0.0, 0.0], 1.0, 1.0, 0.0)?;
    // x²/4 + y² = 1 and its osculating circle at the vertex (2, 0), radius b²/a = 1/2.
    let wide = Ellipse::from_axes([0.0, 0.0], 2.0, 1.0, 0.0)?;
    let osculating = Ellipse::from_axes([1.5, 0.0], 0.5, 0.5, 0.0)?;
    let pairs = [
        (
            "tangent from outside",
            unit,
            Ellipse::from_axes([2.0, 0.0], 1.0, 1.0, 0.0)?,
        ),
        ("osculating (contact of order 4)", wide, osculating),
        // Semi-axes 2 and fl(√2) about (−1, 0): the osculating ellipse of the unit circle at
        // (1, 0) if √2 were exact; rounded, it is a simple tangency.
        (
            "osculating but for rounding",
            unit,
            Ellipse::from_axes([-1.0, 0.0], 2.0, 2f64.sqrt(), 0.0)?,
        ),
        (
            "2⁻⁵⁰ from tangent",
            unit,
            Ellipse::from_axes([2.0 - 2f64.powi(-50), 0.0], 1.0, 1.0, 0.0)?,
        ),
    ];
    let (certified, float) = (Kernel::new(), FloatKernel::new());
    let truth: [&[u8]; 4] = [&[2], &[4], &[2], &[1, 1]];
    for ((name, a, b), want) in pairs.iter().zip(truth) {
        let got: Vec<u8> = certified
            .intersect_ellipses(a, b)
            .points
            .iter()
            .map(|p| p.multiplicity)
            .collect();
        assert_eq!(got, want, "{name}");
        println!("{name}:");
        println!("  certified: {}", describe(&certified, a, b));
        println!("  float:     {}", describe(&float, a, b));
    }
    // The touching point lies on both circles, exactly.
    let c = Curve::Ellipse(pairs[0].2);
    assert_eq!(certified.point_side([1.0, 0.0], &c)?, Side::On);
    let n = certified.counters();
    println!(
        "certified kernel: {} pairs by the filter, {} by the exact path",
        n.filter(Predicate::Pair),
        n.exact(Predicate::Pair)
    );
    Ok(())
}
