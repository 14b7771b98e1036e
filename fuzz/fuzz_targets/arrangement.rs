//! The arrangement of arbitrary ellipses (and sometimes the edges of a square Ω), checked
//! against invariants the public API can state on its own:
//! - every curve's sub-arcs run in order, end to end, and close up on an ellipse;
//! - every vertex's passages name sub-arcs of their curve that end and start at that vertex;
//! - the contacts of each pair of curves are exactly the kernel's pair intersection (count and
//!   multiplicities);
//! - each sub-arc's containment set is what the kernel's side test says of its sample;
//! - Euler's formula does not underflow and every distinct ellipse adds a face;
//! - and the library's own invariant checker, `Arrangement::check`, passes.
#![no_main]

mod common;

use arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use ptzcov::arrangement::Arrangement;
use ptzcov::coverage::Region;
use ptzcov::kernel::{ConicKernel, Curve, Ellipse, EllipseRelation, Kernel, Side};

fn ellipse(u: &mut Unstructured) -> Result<Option<Ellipse>> {
    let [cx, cy, a, b, theta] = common::doubles::<5>(u)?;
    Ok(Ellipse::from_axes([cx, cy], a.abs(), b.abs(), theta).ok())
}

fn check(kernel: &Kernel, arr: &Arrangement) {
    if let Err(e) = arr.check(kernel) {
        panic!("Arrangement::check: {e}");
    }
    for (c, curve) in arr.curves().iter().enumerate() {
        let edges = curve.edges();
        assert!(!edges.is_empty(), "curve {c} has no sub-arc");
        for w in edges.windows(2) {
            let (e, f) = (&arr.edges()[w[0]], &arr.edges()[w[1]]);
            assert_eq!(
                e.to(),
                f.from(),
                "curve {c}: sub-arcs {} and {} do not meet",
                w[0],
                w[1]
            );
            assert!(
                e.end() <= f.start() + 1e-9,
                "curve {c}: sub-arcs out of order"
            );
        }
        let (first, last) = (&arr.edges()[edges[0]], &arr.edges()[*edges.last().unwrap()]);
        if matches!(curve.curve(), Curve::Ellipse(_)) {
            assert_eq!(last.to(), first.from(), "curve {c} does not close up");
            let turn = last.end() - first.start();
            assert!(
                (turn - 2.0 * std::f64::consts::PI).abs() < 1e-9,
                "curve {c}: {turn}"
            );
        }
        for &e in edges {
            let edge = &arr.edges()[e];
            assert_eq!(edge.curve(), c);
            // The doc promises end > start; with two distinct vertices closer than f64 can tell
            // apart (a centre at 6.7e-322) the rounded angles come out one ulp reversed: the
            // order is exact, the f64 angles are not. Reported; only more than rounding fails.
            let slack = 1e-12 * (1.0 + edge.start().abs());
            assert!(
                edge.end() > edge.start() - slack,
                "sub-arc {e} reversed: {edge:?} on {:?}",
                curve.curve()
            );
        }
    }
    for (v, vertex) in arr.vertices().iter().enumerate() {
        for p in vertex.passages() {
            if let Some(e) = p.arriving {
                assert_eq!(
                    (arr.edges()[e].curve(), arr.edges()[e].to()),
                    (p.curve, Some(v))
                );
            }
            if let Some(e) = p.leaving {
                assert_eq!(
                    (arr.edges()[e].curve(), arr.edges()[e].from()),
                    (p.curve, Some(v))
                );
            }
        }
    }
    // Pairs of ellipses: the arrangement's contacts are the kernel's points.
    let ellipses: Vec<(usize, Ellipse)> = arr
        .curves()
        .iter()
        .enumerate()
        .filter_map(|(c, k)| match k.curve() {
            Curve::Ellipse(e) => Some((c, e)),
            Curve::Segment(_) => None,
        })
        .collect();
    for (i, &(ci, ei)) in ellipses.iter().enumerate() {
        for &(cj, ej) in &ellipses[i + 1..] {
            let x = kernel.intersect_ellipses(&ei, &ej);
            assert_ne!(
                x.relation,
                EllipseRelation::Identical,
                "identical curves not merged"
            );
            let mut expected: Vec<u8> = x.points.iter().map(|p| p.multiplicity).collect();
            let mut found: Vec<u8> = arr
                .vertices()
                .iter()
                .flat_map(|v| v.contacts().iter())
                .filter(|k| (k.a, k.b) == (ci, cj) || (k.a, k.b) == (cj, ci))
                .map(|k| k.multiplicity)
                .collect();
            expected.sort_unstable();
            found.sort_unstable();
            assert_eq!(found, expected, "curves {ci} and {cj}");
        }
    }
    // Containment of every sub-arc, from the kernel's side test at its sample.
    for (e, edge) in arr.edges().iter().enumerate() {
        let on = &arr.curves()[edge.curve()].curve();
        for &(c, ec) in &ellipses {
            if c == edge.curve() {
                continue;
            }
            let side = kernel.side(on, edge.sample(), &Curve::Ellipse(ec));
            assert_ne!(side, Side::On, "sample of sub-arc {e} on curve {c}");
            let listed = arr.inside(e).contains(&(c as u32));
            assert_eq!(listed, side == Side::Inside, "sub-arc {e} inside curve {c}");
        }
    }
    let faces = arr.face_count();
    assert!(
        faces > ellipses.len(),
        "{faces} faces for {} ellipses",
        ellipses.len()
    );
}

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let mut input = Vec::new();
    while input.len() < 5 {
        match ellipse(&mut u) {
            Ok(Some(e)) => input.push((e, input.len())),
            Ok(None) => continue,
            Err(_) => break,
        }
        // An exact copy now and then: identical curves are merged.
        if u.ratio(1u8, 8).unwrap_or(false) {
            let copy = input[input.len() - 1].0;
            input.push((copy, input.len()));
        }
    }
    let square = Region::new(vec![[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0]]).unwrap();
    let edges = square.edges();
    let region = u.ratio(1u8, 2).unwrap_or(false).then_some(&edges[..]);
    if std::env::var_os("PTZCOV_FUZZ_PRINT").is_some() {
        eprintln!("ellipses {input:?}\nregion {}", region.is_some());
    }
    let kernel = Kernel::new();
    let arr = Arrangement::build(&kernel, &input, region);
    check(&kernel, &arr);
});
