//! The certified kernel against its exact oracle (`Kernel::exact_only`), on random inputs and on
//! constructed degenerate families. proofs/intersection.md names these tests.

use proptest::prelude::*;
use ptzcov::kernel::{
    Curve, Ellipse, EllipseIntersection, EllipseRelation, IntersectionPoint, Kernel, Segment, Side,
};
use std::cmp::Ordering;

fn ellipse(c: [f64; 2], m: [[f64; 2]; 2]) -> Ellipse {
    Ellipse::new(c, m).expect("valid test ellipse")
}

/// The filter's answer and the exact answer describe the same points with the same
/// multiplicities, and the same relation.
fn assert_same(k: &Kernel, f: &EllipseIntersection, e: &EllipseIntersection) {
    assert_eq!(f.relation, e.relation, "relation");
    assert_eq!(f.points.len(), e.points.len(), "number of points");
    for (p, q) in f.points.iter().zip(&e.points) {
        assert_same_point(k, p, q);
    }
}

fn assert_same_point(k: &Kernel, p: &IntersectionPoint, q: &IntersectionPoint) {
    assert_eq!(p.multiplicity, q.multiplicity, "multiplicity");
    assert_eq!(
        k.compare(&p.on_first, &q.on_first),
        Ordering::Equal,
        "parameter on first"
    );
    assert_eq!(
        k.compare(&p.on_second, &q.on_second),
        Ordering::Equal,
        "parameter on second"
    );
    let d = (p.point[0] - q.point[0]).hypot(p.point[1] - q.point[1]);
    assert!(
        d <= p.point_error + q.point_error,
        "coordinates {:?} vs {:?}",
        p.point,
        q.point
    );
    for x in [p, q] {
        let (lo, hi) = x.on_first.enclosure();
        assert!(lo <= x.on_first.key() && x.on_first.key() <= hi);
    }
}

/// Transversal and tangent points alike lie on both curves: the exact value of each implicit form
/// at the reported point is within what the error bound allows.
fn assert_on_curves(a: &Ellipse, b: &Ellipse, x: &EllipseIntersection) {
    for p in &x.points {
        for e in [a, b] {
            // |M⁻¹(p − c)| = 1 on the curve, and M⁻¹ stretches distances by at most 1/σ_min.
            let (c, m) = (e.center(), e.matrix());
            let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
            let d = [p.point[0] - c[0], p.point[1] - c[1]];
            let u = [
                (m[1][1] * d[0] - m[0][1] * d[1]) / det,
                (-m[1][0] * d[0] + m[0][0] * d[1]) / det,
            ];
            let r = u[0].hypot(u[1]);
            let sigma_min = {
                let s = m.iter().flatten().map(|v| v * v).sum::<f64>();
                (det.abs() / s.sqrt()).max(1e-300)
            };
            assert!(
                (r - 1.0).abs() <= (p.point_error / sigma_min) * 1.01 + 1e-12,
                "point off curve: r = {r}"
            );
        }
    }
}

fn arb_ellipse() -> impl Strategy<Value = Ellipse> {
    (
        -1.0f64..1.0,
        -1.0f64..1.0,
        0.05f64..1.0,
        0.05f64..1.0,
        0.0f64..std::f64::consts::PI,
    )
        .prop_map(|(x, y, a, b, t)| Ellipse::from_axes([x, y], a, b, t).expect("valid"))
}

fn swap_axes(e: &Ellipse) -> Ellipse {
    let (c, m) = (e.center(), e.matrix());
    ellipse([c[1], c[0]], [[m[1][1], m[1][0]], [m[0][1], m[0][0]]])
}

fn rotate90(e: &Ellipse) -> Ellipse {
    let (c, m) = (e.center(), e.matrix());
    ellipse([-c[1], c[0]], [[-m[1][0], -m[1][1]], [m[0][0], m[0][1]]])
}

fn translate(e: &Ellipse, d: [f64; 2]) -> Ellipse {
    let c = e.center();
    ellipse([c[0] + d[0], c[1] + d[1]], e.matrix())
}

/// Snap to a 2^-20 grid so translations by multiples of 2^-4 are exact.
fn dyadic(e: &Ellipse) -> Ellipse {
    let g = |v: f64| (v * 1048576.0).round() / 1048576.0;
    let (c, m) = (e.center(), e.matrix());
    Ellipse::new(c.map(g), m.map(|r| r.map(g))).unwrap_or(*e)
}

fn shape(x: &EllipseIntersection) -> (EllipseRelation, Vec<u8>) {
    (
        x.relation,
        x.points.iter().map(|p| p.multiplicity).collect(),
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 3000, ..ProptestConfig::default() })]

    #[test]
    fn random_pairs_match_exact_oracle(a in arb_ellipse(), b in arb_ellipse()) {
        let (k, ex) = (Kernel::new(), Kernel::exact_only());
        let f = k.intersect_ellipses(&a, &b);
        let e = ex.intersect_ellipses(&a, &b);
        assert_same(&k, &f, &e);
        assert_on_curves(&a, &b, &f);
        assert_on_curves(&a, &b, &e);
    }

    #[test]
    fn intersection_is_symmetric(a in arb_ellipse(), b in arb_ellipse()) {
        let k = Kernel::new();
        let ab = k.intersect_ellipses(&a, &b);
        let ba = k.intersect_ellipses(&b, &a);
        prop_assert_eq!(ab.points.len(), ba.points.len());
        let swapped = match ab.relation {
            EllipseRelation::FirstInsideSecond => EllipseRelation::SecondInsideFirst,
            EllipseRelation::SecondInsideFirst => EllipseRelation::FirstInsideSecond,
            EllipseRelation::InternallyTangent { first_inside } => EllipseRelation::InternallyTangent { first_inside: !first_inside },
            r => r,
        };
        prop_assert_eq!(swapped, ba.relation);
        for p in &ab.points {
            let twin: Vec<_> = ba.points.iter().filter(|q| k.compare(&p.on_first, &q.on_second) == Ordering::Equal).collect();
            prop_assert_eq!(twin.len(), 1);
            prop_assert_eq!(k.compare(&p.on_second, &twin[0].on_first), Ordering::Equal);
            prop_assert_eq!(p.multiplicity, twin[0].multiplicity);
        }
    }

    #[test]
    fn invariant_under_exact_transformations(a in arb_ellipse(), b in arb_ellipse(), dx in -16i32..16, dy in -16i32..16) {
        let k = Kernel::new();
        let (a, b) = (dyadic(&a), dyadic(&b));
        let base = shape(&k.intersect_ellipses(&a, &b));
        let d = [dx as f64 / 16.0, dy as f64 / 16.0];
        prop_assert_eq!(&base, &shape(&k.intersect_ellipses(&translate(&a, d), &translate(&b, d))));
        prop_assert_eq!(&base, &shape(&k.intersect_ellipses(&swap_axes(&a), &swap_axes(&b))));
        prop_assert_eq!(&base, &shape(&k.intersect_ellipses(&rotate90(&a), &rotate90(&b))));
    }

    #[test]
    fn random_segments_match_exact_oracle(a in arb_ellipse(), p in (-1.5f64..1.5, -1.5f64..1.5), q in (-1.5f64..1.5, -1.5f64..1.5)) {
        prop_assume!(p != q);
        let s = Segment::new([p.0, p.1], [q.0, q.1]).unwrap();
        let (k, ex) = (Kernel::new(), Kernel::exact_only());
        let f = k.intersect_segment(&a, &s);
        let e = ex.intersect_segment(&a, &s);
        prop_assert_eq!(f.points.len(), e.points.len());
        for (x, y) in f.points.iter().zip(&e.points) {
            assert_same_point(&k, x, y);
        }
    }

    #[test]
    fn point_side_matches_exact(a in arb_ellipse(), x in -2.0f64..2.0, y in -2.0f64..2.0) {
        let (k, ex) = (Kernel::new(), Kernel::exact_only());
        let c = Curve::Ellipse(a);
        prop_assert_eq!(k.point_side([x, y], &c), ex.point_side([x, y], &c));
    }

    #[test]
    fn parameters_sort_consistently(a in arb_ellipse(), b in arb_ellipse(), c in arb_ellipse()) {
        // All points on `a` from two pairs, sorted by the filter-first comparator, are in the
        // order the exact comparator gives, and equal only when exactly equal.
        let (k, ex) = (Kernel::new(), Kernel::exact_only());
        let mut params: Vec<_> = k.intersect_ellipses(&a, &b).points.into_iter().map(|p| p.on_first).collect();
        params.extend(k.intersect_ellipses(&a, &c).points.into_iter().map(|p| p.on_first));
        for x in &params {
            for y in &params {
                prop_assert_eq!(k.compare(x, y), ex.compare(x, y));
            }
        }
    }
}

#[test]
fn random_pairs_rarely_need_the_exact_path() {
    // A seeded sample: the fraction of exact fallbacks is a property of the filter, not a timing.
    let mut rng = ptzcov::workload::Rng::new(0x2545F4914F6CDD1D);
    let mut next = move || rng.next_f64();
    let k = Kernel::new();
    for _ in 0..10_000 {
        let mut e = || {
            Ellipse::from_axes(
                [next(), next()],
                0.1 + 0.4 * next(),
                0.1 + 0.4 * next(),
                3.0 * next(),
            )
            .unwrap()
        };
        let (a, b) = (e(), e());
        k.intersect_ellipses(&a, &b);
    }
    let c = k.counters();
    assert!(
        c.pair_exact * 100 < c.pair_filter + c.pair_exact,
        "exact fallback on {} of 10000",
        c.pair_exact
    );
}

fn check(a: &Ellipse, b: &Ellipse, relation: EllipseRelation, mults: &[u8]) {
    let (k, ex) = (Kernel::new(), Kernel::exact_only());
    let f = k.intersect_ellipses(a, b);
    let e = ex.intersect_ellipses(a, b);
    assert_same(&k, &f, &e);
    assert_eq!(f.relation, relation);
    assert_eq!(
        f.points.iter().map(|p| p.multiplicity).collect::<Vec<_>>(),
        mults
    );
    // And with the roles swapped.
    let g = k.intersect_ellipses(b, a);
    assert_eq!(g.points.len(), mults.len());
}

fn circle(c: [f64; 2], r: f64) -> Ellipse {
    ellipse(c, [[r, 0.0], [0.0, r]])
}

#[test]
fn external_tangency() {
    check(
        &circle([0.0, 0.0], 1.0),
        &circle([2.0, 0.0], 1.0),
        EllipseRelation::ExternallyTangent,
        &[2],
    );
    let e = ellipse([0.0, 0.0], [[2.0, 0.0], [0.0, 1.0]]);
    check(
        &e,
        &circle([3.0, 0.0], 1.0),
        EllipseRelation::ExternallyTangent,
        &[2],
    );
    // A rotated ellipse (exact 90° matrix) touching a circle from outside.
    let r = ellipse([0.0, 0.0], [[0.0, -1.0], [2.0, 0.0]]);
    check(
        &r,
        &circle([0.0, 2.5], 0.5),
        EllipseRelation::ExternallyTangent,
        &[2],
    );
}

#[test]
fn internal_tangency() {
    let e = ellipse([0.0, 0.0], [[2.0, 0.0], [0.0, 1.0]]);
    // The unit circle touches x²/4 + y² = 1 from inside at (0, ±1).
    check(
        &circle([0.0, 0.0], 1.0),
        &e,
        EllipseRelation::InternallyTangent { first_inside: true },
        &[2, 2],
    );
    check(
        &e,
        &circle([0.5, 0.0], 2.5),
        EllipseRelation::InternallyTangent { first_inside: true },
        &[2],
    );
    check(
        &circle([1.0, 0.0], 1.0),
        &circle([0.0, 0.0], 2.0),
        EllipseRelation::InternallyTangent { first_inside: true },
        &[2],
    );
}

#[test]
fn osculating_circles_have_contact_of_order_four() {
    // x²/4 + y² = 1: curvature radius b²/a = 1/2 at the vertex (2, 0), a²/b = 4 at (0, 1).
    let e = ellipse([0.0, 0.0], [[2.0, 0.0], [0.0, 1.0]]);
    check(
        &circle([1.5, 0.0], 0.5),
        &e,
        EllipseRelation::InternallyTangent { first_inside: true },
        &[4],
    );
    check(
        &circle([0.0, -3.0], 4.0),
        &e,
        EllipseRelation::InternallyTangent {
            first_inside: false,
        },
        &[4],
    );
    // Shifted off the vertex, the circle of the same radius crosses (order 3 contact or more
    // points): the exact path still agrees with itself.
    let f = Kernel::new().intersect_ellipses(&circle([1.5, 1.0 / 1024.0], 0.5), &e);
    assert!(matches!(f.relation, EllipseRelation::Crossing { .. }));
}

#[test]
fn identical_ellipses_are_reported_as_such() {
    let e = ellipse([0.25, -0.5], [[2.0, 0.5], [0.25, 1.0]]);
    // The same curve with its parameter turned by 90°: M·R(90°) = (m₂, −m₁).
    let m = e.matrix();
    let f = ellipse(e.center(), [[m[0][1], -m[0][0]], [m[1][1], -m[1][0]]]);
    check(&e, &e, EllipseRelation::Identical, &[]);
    check(&e, &f, EllipseRelation::Identical, &[]);
}

#[test]
fn concentric_and_nested() {
    let big = ellipse([0.0, 0.0], [[2.0, 0.0], [0.0, 1.0]]);
    let small = ellipse([0.0, 0.0], [[1.0, 0.0], [0.0, 0.5]]);
    check(&small, &big, EllipseRelation::FirstInsideSecond, &[]);
    check(&big, &small, EllipseRelation::SecondInsideFirst, &[]);
    check(
        &circle([5.0, 0.0], 1.0),
        &big,
        EllipseRelation::Disjoint,
        &[],
    );
    // Concentric and crossing: an ellipse and its 90° rotation cross at 4 points.
    let rot = ellipse([0.0, 0.0], [[0.0, -1.0], [2.0, 0.0]]);
    check(
        &big,
        &rot,
        EllipseRelation::Crossing {
            crossings: 4,
            tangencies: 0,
        },
        &[1, 1, 1, 1],
    );
}

#[test]
fn three_ellipses_through_one_point_give_one_point() {
    // c = X − M·e₁ puts X on each ellipse exactly, at t = 0.
    let x = [0.125, -0.25];
    let ms = [
        [[1.0, 0.25], [0.5, 0.75]],
        [[0.5, -0.5], [0.75, 1.0]],
        [[-0.25, -1.0], [1.5, 0.125]],
    ];
    let es: Vec<Ellipse> = ms
        .iter()
        .map(|m| ellipse([x[0] - m[0][0], x[1] - m[1][0]], *m))
        .collect();
    let k = Kernel::new();
    let at_x = |a: &Ellipse, b: &Ellipse| {
        let r = k.intersect_ellipses(a, b);
        let near: Vec<_> = r
            .points
            .into_iter()
            .filter(|p| (p.point[0] - x[0]).hypot(p.point[1] - x[1]) < 1e-9)
            .collect();
        assert_eq!(near.len(), 1);
        near.into_iter().next().unwrap()
    };
    let p01 = at_x(&es[0], &es[1]);
    let p02 = at_x(&es[0], &es[2]);
    let p12 = at_x(&es[1], &es[2]);
    assert_eq!(k.compare(&p01.on_first, &p02.on_first), Ordering::Equal);
    assert_eq!(k.compare(&p01.on_second, &p12.on_first), Ordering::Equal);
    assert_eq!(k.compare(&p02.on_second, &p12.on_second), Ordering::Equal);
    // Pythagorean circles through the origin.
    let cs = [
        circle([3.0, 4.0], 5.0),
        circle([-5.0, 12.0], 13.0),
        circle([8.0, -15.0], 17.0),
    ];
    let origin = |a: &Ellipse, b: &Ellipse| {
        k.intersect_ellipses(a, b)
            .points
            .into_iter()
            .find(|p| p.point[0].hypot(p.point[1]) < 1e-9)
            .unwrap()
    };
    let (q01, q02) = (origin(&cs[0], &cs[1]), origin(&cs[0], &cs[2]));
    assert_eq!(k.compare(&q01.on_first, &q02.on_first), Ordering::Equal);
    assert!(
        k.counters().compare_exact > 0,
        "equality needs the exact path"
    );
}

#[test]
fn near_tangent_pairs_hand_over_to_the_exact_path() {
    // Gaps 2^-30 ≈ 1e-9 down to 2^-50 ≈ 1e-15, all exactly representable around 2.
    for e in 30..=50 {
        let g = 2f64.powi(-e);
        for d in [2.0 + g, 2.0 - g] {
            assert_ne!(d, 2.0);
            let (a, b) = (circle([0.0, 0.0], 1.0), circle([d, 0.0], 1.0));
            let (k, ex) = (Kernel::new(), Kernel::exact_only());
            let f = k.intersect_ellipses(&a, &b);
            assert_same(&k, &f, &ex.intersect_ellipses(&a, &b));
            let expect = if d > 2.0 {
                EllipseRelation::Disjoint
            } else {
                EllipseRelation::Crossing {
                    crossings: 2,
                    tangencies: 0,
                }
            };
            assert_eq!(f.relation, expect, "gap 2^-{e}");
        }
        // Near-internal tangency of ellipses.
        let g = 2f64.powi(-e);
        let big = ellipse([0.0, 0.0], [[2.0, 0.0], [0.0, 1.0]]);
        let (k, ex) = (Kernel::new(), Kernel::exact_only());
        for r in [1.0 - g, 1.0 + g] {
            let c = circle([0.0, 0.0], r);
            assert_same(
                &k,
                &k.intersect_ellipses(&c, &big),
                &ex.intersect_ellipses(&c, &big),
            );
        }
    }
}

#[test]
fn segment_tangency_and_end_points() {
    let e = ellipse([0.0, 0.0], [[2.0, 0.0], [0.0, 1.0]]);
    let k = Kernel::new();
    // Tangent to the edge at an interior point of the segment.
    let t = k.intersect_segment(&e, &Segment::new([-3.0, 1.0], [3.0, 1.0]).unwrap());
    assert_eq!(t.points.len(), 1);
    assert_eq!(t.points[0].multiplicity, 2);
    assert_eq!(t.points[0].point, [0.0, 1.0]);
    assert_eq!(t.tangencies().count(), 1);
    assert_eq!(t.through_end_points().count(), 0);
    // Through an end point of the segment (a vertex of Ω on the ellipse).
    let v = k.intersect_segment(&e, &Segment::new([2.0, 0.0], [3.0, 1.0]).unwrap());
    assert_eq!(v.points.len(), 1);
    assert_eq!(v.points[0].on_second.enclosure(), (0.0, 0.0));
    assert_eq!(v.through_end_points().count(), 1);
    assert_eq!(v.tangencies().count(), 0);
    // Crossing twice, the second crossing beyond the end point.
    let c = k.intersect_segment(&e, &Segment::new([0.0, 0.0], [0.0, 0.5]).unwrap());
    assert!(c.points.is_empty());
    let c = k.intersect_segment(&e, &Segment::new([0.0, -2.0], [0.0, 0.5]).unwrap());
    assert_eq!(c.points.len(), 1);
    assert_eq!(c.points[0].point, [0.0, -1.0]);
}

#[test]
fn sides_of_arcs() {
    let k = Kernel::new();
    let a = circle([0.0, 0.0], 1.0);
    let b = circle([1.0, 0.0], 1.0);
    let x = k.intersect_ellipses(&a, &b);
    let (p, q) = (&x.points[0].on_first, &x.points[1].on_first);
    // Between the two crossings (through φ = 0) the arc of a lies inside b; the wrapping arc
    // (through φ = π) outside.
    let inner = k.sample_between(p, q);
    assert_eq!(
        k.side(&Curve::Ellipse(a), &inner, &Curve::Ellipse(b)),
        Side::Inside
    );
    let outer = k.sample_wrapping(p, q);
    assert_eq!(
        k.side(&Curve::Ellipse(a), &outer, &Curve::Ellipse(b)),
        Side::Outside
    );
}
