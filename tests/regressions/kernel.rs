//! Regression tests: kernel. The ellipse lists are copies of `../shared/cases/kernel/` in
//! tests/data/pairs/cases/ (the input of `ptzcov arrangement`); their cost is measured by
//! benches/arrangement.rs (`arrangement_outlier/*`), never here.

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

// Inputs the fuzz targets reported (../fuzz-artifacts: kernel_pair timeouts, an arrangement
// timeout and crash), decoded with PTZCOV_FUZZ_PRINT=1: the pairs in tests/data/pairs/fuzz/,
// the arrangements in tests/data/pairs/fuzz/arrangements.rs. Their cost is measured by
// benches/kernel.rs (`kernel/fuzz_pair/*`) and benches/arrangement.rs (`arrangement_fuzz/*`).

#[path = "../data/pairs/fixtures.rs"]
mod pairs;

#[path = "../data/pairs/fuzz/arrangements.rs"]
mod arrangements;

/// Vertices, edges and faces of the arrangement of `ellipses` (with the square [−2, 2]² as Ω
/// when `square`), the same by the certified and the exact-only kernel; every sub-arc's end
/// parameter is not less than its start.
fn arrangement_counts(ellipses: &[Ellipse], square: bool) -> (usize, usize, usize) {
    let input: Vec<_> = ellipses.iter().copied().zip(0..).collect();
    let omega = Region::new(vec![[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0]]).unwrap();
    let edges = omega.edges();
    let region = square.then_some(&edges[..]);
    let size = |k: &Kernel| {
        let a = Arrangement::build(k, &input, region);
        a.check(k).expect("the arrangement's invariants");
        for e in a.edges() {
            assert!(e.end() >= e.start(), "sub-arc reversed: {e:?}");
        }
        (a.vertices().len(), a.edges().len(), a.face_count())
    };
    let certified = size(&Kernel::new());
    assert_eq!(certified, size(&Kernel::exact_only()));
    certified
}

/// The pair `tests/data/pairs/fuzz/<name>.txt` gets its recorded relation and multiplicities
/// from both kernels in both orders, and its arrangement has one vertex per common point.
fn fuzz_pair_is_decided(name: &str) {
    let f = pairs::named(&format!("fuzz/{name}"));
    for k in [Kernel::new(), Kernel::exact_only()] {
        for (a, b) in [(&f.a, &f.b), (&f.b, &f.a)] {
            let x = k.intersect_ellipses(a, b);
            // Every recorded relation is a crossing: the same in either order.
            assert_eq!(format!("{:?}", x.relation), f.relation, "{name}");
            let m: Vec<u8> = x.points.iter().map(|p| p.multiplicity).collect();
            assert_eq!(m, f.multiplicities, "{name}");
        }
    }
    let n = f.multiplicities.len();
    assert_eq!(arrangement_counts(&[f.a, f.b], false), (n, 2 * n, n + 2));
}

#[test]
fn fuzz_axis_6e279_beside_a_unit_ellipse_crosses_four_times() {
    fuzz_pair_is_decided("axis_6e279_beside_a_unit_ellipse");
}

#[test]
fn fuzz_needle_1e217_long_with_a_2e_289_entry_crosses_four_times() {
    fuzz_pair_is_decided("needle_1e217_long_2e_289_entry");
}

#[test]
fn fuzz_subnormal_entries_width_5e_309_cross_twice() {
    fuzz_pair_is_decided("subnormal_entries_width_5e_309");
}

#[test]
fn fuzz_width_5e_304_with_a_subnormal_entry_crosses_four_times() {
    fuzz_pair_is_decided("width_5e_304_subnormal_entry");
}

#[test]
fn fuzz_axis_5e303_and_centre_7e_304_cross_twice() {
    fuzz_pair_is_decided("axis_5e303_and_centre_7e_304");
}

#[test]
fn fuzz_unit_ellipse_with_a_2e_289_entry_crosses_four_times() {
    fuzz_pair_is_decided("unit_ellipse_with_a_2e_289_entry");
}

#[test]
fn fuzz_axis_2e260_across_an_ellipse_crosses_four_times() {
    fuzz_pair_is_decided("axis_2e260_across_an_ellipse");
}

#[test]
fn fuzz_axis_2e305_with_a_subnormal_entry_crosses_twice() {
    fuzz_pair_is_decided("axis_2e305_with_a_subnormal_entry");
}

#[test]
fn fuzz_axis_6e170_with_a_7e_304_entry_crosses_four_times() {
    fuzz_pair_is_decided("axis_6e170_with_a_7e_304_entry");
}

#[test]
fn fuzz_needle_of_width_4e_305_crosses_four_times() {
    fuzz_pair_is_decided("width_4e_305_across_an_ellipse");
}

#[test]
fn fuzz_moderate_pair_is_filtered_and_crosses_four_times() {
    fuzz_pair_is_decided("moderate_entries_filtered");
    let f = pairs::named("fuzz/moderate_entries_filtered");
    assert!(Kernel::new().intersect_ellipses(&f.a, &f.b).filtered);
}

#[test]
fn fuzz_six_concentric_copies_of_two_ellipses_merge_into_two_curves() {
    // The arrangement timeout: two copies of one ellipse and four of another about one centre
    // (1.6 s under the fuzzer then). Identical curves merge: two ellipses crossing four times,
    // in two clusters closer than f64 resolves (sub-arcs with start = end = π in f64).
    let es = arrangements::concentric_copies();
    let input: Vec<_> = es.iter().copied().zip(0..).collect();
    assert_eq!(
        Arrangement::build(&Kernel::new(), &input, None)
            .curves()
            .len(),
        2
    );
    assert_eq!(arrangement_counts(&es, false), (4, 8, 6));
    assert_eq!(arrangement_counts(&es, true), (10, 16, 8));
}

#[test]
fn fuzz_centre_6_7e_322_keeps_sub_arc_parameters_in_order() {
    // The arrangement crash: copies of a radius-4 circle at x = 6.7·10⁻³²² and at x = −4, with
    // the square as Ω. The fuzz check then required end > start; two vertices closer than f64
    // resolves gave equal (rounded) angles. The order is exact; end ≥ start is the contract.
    let es = arrangements::centre_6_7e_322();
    assert_eq!(arrangement_counts(&es, false), (2, 4, 4));
    assert_eq!(arrangement_counts(&es, true), (10, 16, 8));
}
