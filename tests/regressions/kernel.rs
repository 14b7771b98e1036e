//! Regression tests: kernel. The ellipse lists are copies of `../shared/cases/kernel/` in
//! tests/data/pairs/cases/ (the input of `ptzcov arrangement`); their cost is measured by
//! benches/kernel.rs (`kernel/outlier/*`), never here.

use ptzcov::arrangement::Arrangement;
use ptzcov::coverage::{Region, RegionError};
use ptzcov::kernel::{ConicKernel, Curve, CurveError, Ellipse, EllipseRelation, Kernel, orient2d};
use std::cmp::Ordering;
use std::path::{Path, PathBuf};

fn case(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/pairs/cases")
        .join(name)
}

fn ellipses(name: &str) -> Vec<Ellipse> {
    ptzcov::io::read_ellipses(&case(name)).expect("a valid ellipse list")
}

/// Vertices, edges and faces of the arrangement of a list, by the certified kernel, after
/// checking that the exact-only kernel builds the same.
fn counts(name: &str) -> (usize, usize, usize) {
    let input: Vec<_> = ellipses(name).into_iter().zip(0..).collect();
    let size = |k: &Kernel| {
        let a = Arrangement::build(k, &input, None);
        (a.vertices().len(), a.edges().len(), a.face_count())
    };
    let certified = size(&Kernel::new());
    assert_eq!(certified, size(&Kernel::exact_only()), "{name}");
    certified
}

/// The number of common points over all pairs of a list (each pair's relation decided alone).
fn pair_points(name: &str) -> usize {
    let es = ellipses(name);
    let k = Kernel::new();
    (0..es.len())
        .flat_map(|i| (i + 1..es.len()).map(move |j| (i, j)))
        .map(|(i, j)| k.intersect_ellipses(&es[i], &es[j]).points.len())
        .sum()
}

#[test]
fn max_axes_ellipses_cross_four_times() {
    // Semi-axes f64::MAX and 1, crossed: four crossings 2⁻¹⁰²⁴ apart in the parameter.
    assert_eq!(pair_points("slow_maxaxes.txt"), 4);
    assert_eq!(counts("slow_maxaxes.txt"), (4, 8, 6));
}

#[test]
fn needles_1e_300_cross_four_times() {
    assert_eq!(pair_points("slow_needles_1e-300.txt"), 4);
    assert_eq!(counts("slow_needles_1e-300.txt"), (4, 8, 6));
}

#[test]
fn rotated_needles_1e_200_cross_four_times() {
    assert_eq!(pair_points("slow_needles_rot.txt"), 4);
    assert_eq!(counts("slow_needles_rot.txt"), (4, 8, 6));
}

/// Centres 10⁻³²³ apart: points of different pairs differ by about that much, and none coincide,
/// so the vertices are exactly the pairs' common points (each of degree 4).
fn keeps_every_point_distinct(name: &str, expect: (usize, usize, usize)) {
    assert_eq!(pair_points(name), expect.0, "{name}");
    assert_eq!(counts(name), expect, "{name}");
}

#[test]
fn three_ellipses_with_subnormal_centre_offsets_keep_every_point_distinct() {
    keeps_every_point_distinct("slow_subnormal_centres_3.txt", (12, 24, 14));
}

#[test]
fn six_ellipses_with_subnormal_centre_offsets_keep_every_point_distinct() {
    keeps_every_point_distinct("slow_subnormal_centres_6.txt", (54, 108, 56));
}

#[test]
fn two_tiny_far_circles_meet_nothing() {
    // Radius 10⁻⁶, one unit apart: the candidate grid is sized by the number of curves, not by
    // the extent (it was 4096² cells, 266 MB).
    let boxes: Vec<_> = ellipses("perf_grid_two_tiny_far.txt")
        .iter()
        .map(Ellipse::bbox)
        .collect();
    assert!(ptzcov::arrangement::candidates::overlapping_pairs(&boxes).is_empty());
    assert_eq!(counts("perf_grid_two_tiny_far.txt"), (0, 2, 3));
}

#[test]
fn tiny_ellipses_1e_300_are_accepted() {
    // a = b = 10⁻³⁰⁰: det M = 10⁻⁶⁰⁰ underflows, but its sign is decided exactly.
    let es = ellipses("rejected_tiny_1e-300.txt");
    assert_eq!(es.len(), 2);
    let x = Kernel::new().intersect_ellipses(&es[0], &es[1]);
    assert_eq!(
        x.relation,
        EllipseRelation::Crossing {
            crossings: 2,
            tangencies: 0
        }
    );
    assert!(x.filtered, "scaled by a power of two, the filter decides");
    assert_eq!(counts("rejected_tiny_1e-300.txt"), (2, 4, 4));
    // Any finite positive axes, however small or large, give an ellipse.
    for (a, b) in [(5e-324, 5e-324), (f64::MAX, 5e-324), (1e-300, 1e300)] {
        assert!(Ellipse::from_axes([0.0, 0.0], a, b, 0.7).is_ok(), "{a} {b}");
    }
    let flat = Ellipse::new([0.0, 0.0], [[1e-300, 1e-300], [1e-300, 1e-300]]);
    assert_eq!(flat, Err(CurveError::NotPositivelyOriented));
}

/// The relation the first line of a relation case states: `…; truth R`.
fn stated_truth(name: &str) -> String {
    let text = std::fs::read_to_string(case(name)).expect("case file");
    let first = text.lines().next().expect("a comment line");
    first
        .rsplit("truth ")
        .next()
        .expect("a stated truth")
        .trim()
        .to_string()
}

/// A pair far from the origin gets the relation its file states, by both paths.
fn gets_its_stated_relation(name: &str) {
    let es = ellipses(name);
    for k in [Kernel::new(), Kernel::exact_only()] {
        let r = k.intersect_ellipses(&es[0], &es[1]).relation;
        assert_eq!(format!("{r:?}"), stated_truth(name), "{name}");
    }
    assert_eq!(counts(name), (0, 2, 3), "{name}");
}

#[test]
fn nested_pair_at_2p20_with_a_1e_11_gap_is_second_inside_first() {
    gets_its_stated_relation("relation_inside_2p20.txt");
}

#[test]
fn nested_pair_at_2p40_with_a_3e_5_gap_is_second_inside_first() {
    gets_its_stated_relation("relation_inside_2p40.txt");
}

#[test]
fn disjoint_pair_at_2p20_with_a_1e_11_gap_is_disjoint() {
    gets_its_stated_relation("relation_outside_2p20.txt");
}

#[test]
fn disjoint_pair_at_2p40_with_a_2e_5_gap_is_disjoint() {
    gets_its_stated_relation("relation_outside_2p40.txt");
}

#[test]
fn point_side_of_a_nan_point_is_an_error_not_a_panic() {
    let c = Curve::Ellipse(Ellipse::from_axes([0.0, 0.0], 1.0, 1.0, 0.0).expect("circle"));
    for k in [Kernel::new(), Kernel::exact_only()] {
        assert_eq!(
            k.point_side([f64::NAN, 0.0], &c),
            Err(CurveError::NonFinite)
        );
        assert_eq!(
            k.point_side([0.0, f64::INFINITY], &c),
            Err(CurveError::NonFinite)
        );
    }
}

/// The square [0, s]² of `../shared/cases/region_1e308_false_outside.json` (s = 10³⁰⁸) and
/// `region_1e-308_false_collinear.json` (s = 10⁻³⁰⁸).
fn square(s: f64) -> Vec<[f64; 2]> {
    vec![[0.0, 0.0], [s, 0.0], [s, s], [0.0, s]]
}

#[test]
fn region_1e308_is_rejected_for_its_area_not_called_outside() {
    // The 10³⁰⁸ square's area overflows f64: Region::new says so. Its point (2.1, 0.9) is inside
    // whatever the scale: at 10³⁰⁸ robust's orient2d overflowed and called it outside.
    match Region::new(square(1e308)) {
        Err(e @ RegionError::AreaOutOfRange { log10: 616 }) => {
            assert!(e.to_string().contains("area, about 1e616"), "{e}")
        }
        other => panic!("{other:?}"),
    }
    let (a, b, c) = ([1e308, 0.0], [1e308, 1e308], [2.1, 0.9]);
    assert_eq!(orient2d(a, b, c), Some(Ordering::Greater));
    // A sliver 2·10³⁰⁸ long and 2·10⁻³⁰⁰ wide has a finite area; a point on its right edge is
    // in it, one beyond is not, though the edge vectors overflow.
    let sliver = Region::new(vec![
        [-1e308, -1e-300],
        [1e308, -1e-300],
        [1e308, 1e-300],
        [-1e308, 1e-300],
    ])
    .expect("finite area");
    assert!(
        (sliver.area() - 4e8).abs() <= 1e-6 * 4e8,
        "{}",
        sliver.area()
    );
    assert!(sliver.contains([1e308, 0.0]) && sliver.contains([-1e308, 1e-300]));
    assert!(!sliver.contains([1e308, 2e-300]) && !sliver.contains([f64::MAX, 0.0]));
}

#[test]
fn region_1e_308_square_is_not_collinear() {
    // A square of side 10⁻³⁰⁸ turns left at every corner (robust's orient2d underflowed to 0
    // and called it collinear); its area 10⁻⁶¹⁶ is below the smallest f64, which is the error.
    let v = square(1e-308);
    for i in 0..4 {
        let (p, q, r) = (v[(i + 3) % 4], v[i], v[(i + 1) % 4]);
        assert_eq!(orient2d(p, q, r), Some(Ordering::Greater));
    }
    match Region::new(v) {
        Err(e @ RegionError::AreaOutOfRange { log10: -616 }) => {
            assert!(e.to_string().contains("area, about 1e-616"), "{e}")
        }
        other => panic!("{other:?}"),
    }
    // Scaled to 10⁻¹⁵⁰ the area 10⁻³⁰⁰ is an f64, and the square is valid.
    let small = Region::new(square(1e-150)).expect("valid");
    assert!((small.area() - 1e-300).abs() <= 1e-315);
    assert!(small.contains([0.5e-150, 0.5e-150]) && !small.contains([2e-150, 0.0]));
}
