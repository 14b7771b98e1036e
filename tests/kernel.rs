//! The certified kernel against its exact oracle (`Kernel::exact_only`), on random inputs and on
//! constructed degenerate families. proofs/intersection.md names these tests.

use proptest::prelude::*;
#[path = "data/pairs/fixtures.rs"]
mod pairs;

use ptzcov::kernel::{
    ConicKernel, Curve, Ellipse, EllipseIntersection, EllipseRelation, FloatKernel,
    IntersectionPoint, Kernel, Predicate, Segment, Side,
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
        prop_assert_eq!(swapped(ab.relation), ba.relation);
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
        prop_assert_eq!(k.point_side([x, y], &c).unwrap(), ex.point_side([x, y], &c).unwrap());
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
    let (exact, filter) = (c.exact(Predicate::Pair), c.filter(Predicate::Pair));
    assert!(
        exact * 100 < filter + exact,
        "exact fallback on {exact} of 10000"
    );
}

fn circle(c: [f64; 2], r: f64) -> Ellipse {
    ellipse(c, [[r, 0.0], [0.0, r]])
}

/// The relation and multiplicities of a pair, as the fixtures record them.
fn recorded(x: &EllipseIntersection) -> (String, Vec<u8>) {
    (
        format!("{:?}", x.relation),
        x.points.iter().map(|p| p.multiplicity).collect(),
    )
}

/// The relation with the roles of the two ellipses swapped.
fn swapped(r: EllipseRelation) -> EllipseRelation {
    match r {
        EllipseRelation::FirstInsideSecond => EllipseRelation::SecondInsideFirst,
        EllipseRelation::SecondInsideFirst => EllipseRelation::FirstInsideSecond,
        EllipseRelation::InternallyTangent { first_inside } => EllipseRelation::InternallyTangent {
            first_inside: !first_inside,
        },
        r => r,
    }
}

#[test]
fn degenerate_fixtures_are_decided_exactly() {
    // Tangencies (external, internal, at two points), osculation of order 4, identical curves
    // under different parametrisations, nesting, a 2⁻⁵⁰ overlap, common points on three curves,
    // tiny and huge scales: tests/data/pairs/*.txt, each with its true relation.
    let fixtures = pairs::all();
    assert!(fixtures.len() >= 20, "fixtures found: {}", fixtures.len());
    for f in &fixtures {
        let (k, ex) = (Kernel::new(), Kernel::exact_only());
        let got = k.intersect_ellipses(&f.a, &f.b);
        assert_same(&k, &got, &ex.intersect_ellipses(&f.a, &f.b));
        assert_eq!(
            recorded(&got),
            (f.relation.clone(), f.multiplicities.clone()),
            "{}",
            f.name
        );
        // The f64 check of the points needs a normal determinant (not 10⁻⁶⁰⁰).
        if f.a.det().is_normal() && f.b.det().is_normal() {
            assert_on_curves(&f.a, &f.b, &got);
        }
        let back = k.intersect_ellipses(&f.b, &f.a);
        assert_eq!(back.relation, swapped(got.relation), "{} swapped", f.name);
        assert_eq!(back.points.len(), got.points.len(), "{} swapped", f.name);
    }
}

#[test]
fn osculating_circle_shifted_off_the_vertex_crosses() {
    // The circle of curvature at (2, 0) moved by 2⁻¹⁰: contact of order 3 or more points.
    let f = pairs::named("osculating_inside");
    let c = f.a.center();
    let shifted = ellipse([c[0], c[1] + 1.0 / 1024.0], f.a.matrix());
    let x = Kernel::new().intersect_ellipses(&shifted, &f.b);
    assert!(
        matches!(x.relation, EllipseRelation::Crossing { .. }),
        "{:?}",
        x.relation
    );
}

/// The fixtures whose relation or multiplicities `k` gets wrong.
fn wrong_on_fixtures<K: ConicKernel>(k: &K) -> Vec<String> {
    pairs::all()
        .into_iter()
        .filter(|f| {
            recorded(&k.intersect_ellipses(&f.a, &f.b))
                != (f.relation.clone(), f.multiplicities.clone())
        })
        .map(|f| f.name)
        .collect()
}

/// Whether `k` finds the same point on `a` from its pairs with `b` and `c`, where the three
/// curves meet at `x`.
fn same_point_from_two_pairs<K: ConicKernel>(k: &K, x: [f64; 2], [a, b, c]: [Ellipse; 3]) -> bool {
    let near = |r: EllipseIntersection| {
        r.points
            .into_iter()
            .find(|p| (p.point[0] - x[0]).hypot(p.point[1] - x[1]) < 1e-9)
            .expect("the common point")
    };
    let (p, q) = (
        near(k.intersect_ellipses(&a, &b)),
        near(k.intersect_ellipses(&a, &c)),
    );
    k.compare(&p.on_first, &q.on_first) == Ordering::Equal
}

/// Triples of curves through one point: the ellipses of `through_one_point_01` and `_02` (at
/// t = 0 on each), and three Pythagorean circles through the origin.
fn triple_points() -> Vec<([f64; 2], [Ellipse; 3])> {
    let (f, g) = (
        pairs::named("through_one_point_01"),
        pairs::named("through_one_point_02"),
    );
    let circles = [
        circle([3.0, 4.0], 5.0),
        circle([-5.0, 12.0], 13.0),
        circle([8.0, -15.0], 17.0),
    ];
    vec![([0.125, -0.25], [f.a, f.b, g.b]), ([0.0, 0.0], circles)]
}

/// The near-tangent circle pairs (gaps 2⁻³⁰ … 2⁻⁵², overlapping and apart) whose relation `k`
/// gets wrong.
fn wrong_near_tangent<K: ConicKernel>(k: &K) -> usize {
    (30..=52)
        .flat_map(|e| [2.0 + 2f64.powi(-e), 2.0 - 2f64.powi(-e)])
        .filter(|&d| {
            let r = k.intersect_ellipses(&circle([0.0, 0.0], 1.0), &circle([d, 0.0], 1.0));
            r.relation
                != Kernel::new()
                    .intersect_ellipses(&circle([0.0, 0.0], 1.0), &circle([d, 0.0], 1.0))
                    .relation
        })
        .count()
}

#[test]
fn float_kernel_errs_on_degenerate_fixtures() {
    // What exactness buys, measured: the certified kernel is right on every fixture, sees one
    // point where three curves meet, and gets every near-tangent pair right; plain f64 on the
    // same polynomials fails at extreme scales (its quartic over- or underflows), sees two
    // points where there is one, and misjudges some near-tangent pairs.
    let certified = Kernel::new();
    assert_eq!(wrong_on_fixtures(&certified), Vec::<String>::new());
    for (x, t) in triple_points() {
        assert!(same_point_from_two_pairs(&certified, x, t));
    }
    assert_eq!(wrong_near_tangent(&certified), 0);
    let float = FloatKernel::new();
    let wrong = wrong_on_fixtures(&float);
    let same: Vec<bool> = triple_points()
        .into_iter()
        .map(|(x, t)| same_point_from_two_pairs(&float, x, t))
        .collect();
    let near = wrong_near_tangent(&float);
    eprintln!(
        "float kernel: wrong on {} of {} fixtures {wrong:?}; one point from two pairs: {same:?}; \
         wrong on {near} of 46 near-tangent pairs",
        wrong.len(),
        pairs::all().len()
    );
    for scale in ["max_axes", "needles_1e-300", "tiny_circles_1e-300"] {
        assert!(wrong.iter().any(|n| n == scale), "{wrong:?}");
    }
    assert!(near > 0, "plain f64 right on every near-tangent pair");
}

#[test]
fn float_kernel_gets_degenerate_arrangements_wrong() {
    // `ptzcov bench` reports this: the certified kernel builds every degenerate arrangement with
    // the fixtures' number of vertices; plain f64 gets some vertex or face counts wrong.
    use ptzcov::benchmark::kernels::{counts, degenerate_cases, wrong_cases};
    let cases = degenerate_cases().expect("the shipped fixtures");
    let reference: Vec<_> = cases
        .iter()
        .map(|c| counts(&Kernel::new(), &c.ellipses))
        .collect();
    assert_eq!(
        wrong_cases(&Kernel::new(), &cases, &reference),
        Vec::<String>::new()
    );
    let wrong = wrong_cases(&FloatKernel::new(), &cases, &reference);
    eprintln!(
        "float kernel: {} of {} wrong: {wrong:?}",
        wrong.len(),
        cases.len()
    );
    assert!(
        wrong.iter().any(|n| n == "tiny_circles_1e-300"),
        "{wrong:?}"
    );
}

#[test]
fn float_kernel_agrees_on_generic_pairs() {
    // Away from degeneracy plain f64 is right: the same relation and number of points on at
    // least 99 % of seeded random pairs, which is what makes it a fair baseline.
    let (k, f) = (Kernel::new(), FloatKernel::new());
    let pairs = ptzcov::benchmark::random_pairs(500, 3);
    let same = pairs
        .iter()
        .filter(|(a, b)| {
            let (x, y) = (k.intersect_ellipses(a, b), f.intersect_ellipses(a, b));
            x.relation == y.relation && x.points.len() == y.points.len()
        })
        .count();
    assert!(same * 100 >= pairs.len() * 99, "{same} of {}", pairs.len());
}

#[test]
fn one_kernel_serves_several_threads() {
    // `Kernel: Sync`: four threads share one kernel; every answer equals a private kernel's and
    // the shared counters add up.
    let pairs = ptzcov::benchmark::random_pairs(200, 11);
    let shared = Kernel::new();
    let alone: Vec<_> = pairs
        .iter()
        .map(|(a, b)| shape(&Kernel::new().intersect_ellipses(a, b)))
        .collect();
    std::thread::scope(|s| {
        for _ in 0..4 {
            s.spawn(|| {
                for ((a, b), expect) in pairs.iter().zip(&alone) {
                    assert_eq!(&shape(&shared.intersect_ellipses(a, b)), expect);
                }
            });
        }
    });
    let c = shared.counters();
    let calls = c.filter(Predicate::Pair) + c.exact(Predicate::Pair);
    assert_eq!(calls, 4 * pairs.len() as u64);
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
        k.counters().exact(Predicate::Compare) > 0,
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
