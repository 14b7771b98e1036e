//! The partition and H against closed forms, against two independent polygon-clipping oracles,
//! on degenerate configurations, and as properties of random configurations in the paper's region.
//! proofs/partition.md names these tests.

use geo_booleanop::boolean::BooleanOp;
use geo_types_06 as g6;
use proptest::prelude::*;
use ptzcov::coverage::baseline::polygon_partition;
use ptzcov::coverage::{Label, Partition, Region, Swarm, Uniform};
use ptzcov::kernel::{Ellipse, Kernel};

mod common;
use common::random_swarm;
use std::f64::consts::PI;

fn square(side: f64) -> Region {
    Region::new(vec![[0.0, 0.0], [side, 0.0], [side, side], [0.0, side]]).unwrap()
}

fn circle(c: [f64; 2], r: f64) -> Option<Ellipse> {
    Some(Ellipse::new(c, [[r, 0.0], [0.0, r]]).unwrap())
}

fn part(region: &Region, ellipses: &[Option<Ellipse>], quality: &[f64]) -> Partition {
    Partition::build(region, ellipses, quality.to_vec(), &Uniform, &Kernel::new())
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + a.abs().max(b.abs()))
}

/// Σ|W_i| + Σ|W_c^l| + |O| = |Ω|, loops consistently oriented and summing to the label areas.
fn assert_consistent(p: &Partition) {
    let total = p.covered_area() + p.neutral_area;
    assert!(
        close(total, p.region_area, 1e-12),
        "area identity: {total} vs {}",
        p.region_area
    );
    let k = Kernel::new();
    let loops = p.loops(&k);
    let mut per_label = std::collections::BTreeMap::new();
    for l in &loops {
        assert_eq!(
            l.outer,
            l.area > 0.0,
            "loop orientation vs its area {}",
            l.area
        );
        *per_label.entry(l.label).or_insert(0.0) += l.area;
        // Closed: each half-edge ends where the next begins.
        for w in 0..l.half_edges.len() {
            let (h, n) = (l.half_edges[w], l.half_edges[(w + 1) % l.half_edges.len()]);
            let e = &p.arrangement.edges[h.edge];
            let end = if h.forward { e.to } else { e.from };
            let f = &p.arrangement.edges[n.edge];
            let start = if n.forward { f.from } else { f.to };
            assert_eq!(end, start, "loop not closed");
        }
    }
    for (label, area) in per_label {
        let expect = match label {
            Label::Cell(i) => p.cell_area[i],
            Label::Common(c) => p.common_area[c],
            Label::Neutral => p.neutral_area,
            Label::Outside => unreachable!(),
        };
        assert!(
            close(area, expect, 1e-12),
            "{label:?}: loops {area} vs {expect}"
        );
    }
}

#[test]
fn one_ellipse_inside_omega() {
    let e = Ellipse::from_axes([2.0, 2.0], 1.5, 0.75, 0.3).unwrap();
    let p = part(&square(4.0), &[Some(e)], &[0.8]);
    assert!(close(p.cell_area[0], PI * e.det(), 1e-14));
    assert!(close(p.cell_area[0], PI * 1.5 * 0.75, 1e-14));
    assert!(close(p.objective(), 0.8 * PI * 1.5 * 0.75, 1e-14));
    assert_consistent(&p);
}

#[test]
fn identical_circles_equal_and_unequal_quality() {
    let c = circle([2.0, 2.0], 1.0);
    let eq = part(&square(4.0), &[c, c], &[0.5, 0.5]);
    assert_eq!(eq.common.len(), 1);
    assert_eq!(eq.common[0].agents, vec![0, 1]);
    assert!(close(eq.common_area[0], PI, 1e-14));
    assert_eq!(eq.cell_area, vec![0.0, 0.0]);
    assert!(close(eq.objective(), 0.5 * PI, 1e-14));
    assert_consistent(&eq);
    let ne = part(&square(4.0), &[c, c], &[0.4, 0.6]);
    assert!(ne.common.is_empty());
    assert!(close(ne.cell_area[1], PI, 1e-14) && ne.cell_area[0] == 0.0);
    assert_eq!(ne.cell_pieces(&ne.loops(&Kernel::new())), vec![0, 1]);
    assert_consistent(&ne);
}

#[test]
fn circle_cut_by_an_edge() {
    // Centre at distance d = 0.5 inside the edge y = 0, radius 1: the part below y = 0 is the
    // circular segment r² acos(d/r) − d√(r² − d²).
    let (d, r) = (0.5, 1.0);
    let p = part(&square(4.0), &[circle([2.0, d], r)], &[1.0]);
    let cut = r * r * (d / r).acos() - d * (r * r - d * d).sqrt();
    assert!(close(p.cell_area[0], PI * r * r - cut, 1e-14));
    assert_consistent(&p);
}

#[test]
fn two_circles_lens() {
    let (r1, r2, d) = (1.0f64, 0.75f64, 1.25f64);
    let lens = r1 * r1 * ((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1)).acos()
        + r2 * r2 * ((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2)).acos()
        - 0.5 * ((-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2)).sqrt();
    let es = [circle([1.5, 2.0], r1), circle([1.5 + d, 2.0], r2)];
    let p = part(&square(4.0), &es, &[0.9, 0.3]);
    assert!(close(p.cell_area[0], PI * r1 * r1, 1e-14));
    assert!(close(p.cell_area[1], PI * r2 * r2 - lens, 1e-13));
    let q = part(&square(4.0), &es, &[0.3, 0.3]);
    assert!(close(q.common_area[0], lens, 1e-13));
    assert_consistent(&p);
    assert_consistent(&q);
}

// --- The second oracle: geo-booleanop (Martinez–Rueda), an independent clipping code. ---

fn mp_area(m: &g6::MultiPolygon<f64>) -> f64 {
    let ring = |l: &g6::LineString<f64>| {
        let p = &l.0;
        (0..p.len())
            .map(|k| p[k].x * p[(k + 1) % p.len()].y - p[(k + 1) % p.len()].x * p[k].y)
            .sum::<f64>()
            .abs()
            / 2.0
    };
    m.0.iter()
        .map(|p| ring(p.exterior()) - p.interiors().iter().map(ring).sum::<f64>())
        .sum()
}

fn martinez_h(region: &Region, ellipses: &[Option<Ellipse>], quality: &[f64], n: usize) -> f64 {
    let poly = |pts: Vec<[f64; 2]>| {
        g6::Polygon::new(
            g6::LineString(
                pts.into_iter()
                    .map(|p| g6::Coordinate { x: p[0], y: p[1] })
                    .collect(),
            ),
            vec![],
        )
    };
    let omega = g6::MultiPolygon(vec![poly(region.vertices().to_vec())]);
    let mut order: Vec<usize> = (0..ellipses.len())
        .filter(|&i| ellipses[i].is_some())
        .collect();
    order.sort_by(|&a, &b| quality[b].total_cmp(&quality[a]));
    // Clip by Ω last: Martinez–Rueda is fragile on the collinear overlaps that clipped pieces share.
    let mut covered = g6::MultiPolygon(vec![]);
    let mut h = 0.0;
    for i in order {
        let e = ellipses[i].unwrap();
        let pts = (0..n)
            .map(|k| e.point(2.0 * PI * k as f64 / n as f64))
            .collect();
        let c = g6::MultiPolygon(vec![poly(pts)]);
        h += quality[i] * mp_area(&c.difference(&covered).intersection(&omega));
        covered = covered.union(&c);
    }
    h
}

#[test]
fn polygon_oracles_converge_as_n_squared() {
    for seed in 1..=4u64 {
        let swarm = random_swarm(seed, 6);
        let exact = Partition::new(&swarm, &Kernel::new());
        let h = exact.objective();
        let quality: Vec<f64> = (0..6).map(|i| swarm.quality(i)).collect();
        let ellipses = swarm.guaranteed_ellipses();
        // Inscribed N-gons lose at most (2π³/3)·a²/N² of each ellipse's area (a its larger semi-axis).
        let bound: f64 = ellipses
            .iter()
            .flatten()
            .map(|e| {
                let m = e.matrix();
                (2.0 * PI.powi(3) / 3.0) * m.iter().flatten().map(|v| v * v).sum::<f64>()
            })
            .sum();
        for n in [64usize, 256, 1024] {
            let geo = polygon_partition(&swarm, n).h;
            let mart = martinez_h(&swarm.region, &ellipses, &quality, n);
            let tol = bound / (n * n) as f64;
            assert!(
                (geo - h).abs() <= tol,
                "seed {seed}, N = {n}: geo {geo} vs exact {h} (tol {tol})"
            );
            assert!(
                (mart - h).abs() <= tol,
                "seed {seed}, N = {n}: martinez {mart} vs exact {h}"
            );
        }
        assert_consistent(&exact);
    }
}

#[test]
fn nested_hole_and_dominated_cell() {
    let big = Some(Ellipse::from_axes([2.0, 2.0], 1.5, 1.0, 0.2).unwrap());
    let small = circle([2.0, 2.0], 0.5);
    // The better small region punches a hole in the big cell.
    let p = part(&square(4.0), &[big, small], &[0.3, 0.9]);
    let loops = p.loops(&Kernel::new());
    assert_eq!(p.cell_pieces(&loops), vec![1, 1]);
    assert!(
        loops.iter().any(|l| l.label == Label::Cell(0) && !l.outer),
        "a hole in W_0"
    );
    assert!(close(p.cell_area[0], PI * (1.5 - 0.25), 1e-13));
    // The worse small region is fully dominated: an empty cell.
    let q = part(&square(4.0), &[big, small], &[0.9, 0.3]);
    assert_eq!(q.cell_area[1], 0.0);
    assert_eq!(q.cell_pieces(&q.loops(&Kernel::new())), vec![1, 0]);
    assert_consistent(&p);
    assert_consistent(&q);
}

#[test]
fn cell_split_into_pieces() {
    // A long thin ellipse cut in two by a better circle wider than it.
    let long = Some(Ellipse::from_axes([2.0, 2.0], 1.8, 0.4, 0.0).unwrap());
    let cut = circle([2.0, 2.0], 0.6);
    let p = part(&square(4.0), &[long, cut], &[0.2, 0.7]);
    assert_eq!(p.cell_pieces(&p.loops(&Kernel::new())), vec![2, 1]);
    // Three pieces: two cutting circles.
    let cuts = [long, circle([1.4, 2.0], 0.5), circle([2.6, 2.0], 0.5)];
    let q = part(&square(4.0), &cuts, &[0.2, 0.7, 0.7]);
    assert_eq!(q.cell_pieces(&q.loops(&Kernel::new()))[0], 3);
    assert_consistent(&p);
    assert_consistent(&q);
}

#[test]
fn tangent_configurations() {
    let k = Kernel::new();
    // Internally tangent: the big cell is a crescent pinched at the contact point.
    let big = circle([2.0, 2.0], 1.0);
    let inner = circle([2.5, 2.0], 0.5);
    let p = part(&square(4.0), &[big, inner], &[0.2, 0.8]);
    assert!(close(p.cell_area[0], PI * 0.75, 1e-13));
    assert_eq!(p.cell_pieces(&p.loops(&k)), vec![1, 1]);
    assert_consistent(&p);
    // Externally tangent circles: the neutral region touches itself at the contact.
    let q = part(
        &square(4.0),
        &[circle([1.0, 2.0], 1.0), circle([3.0, 2.0], 1.0)],
        &[0.5, 0.6],
    );
    assert!(close(q.cell_area[0], PI, 1e-14) && close(q.cell_area[1], PI, 1e-14));
    assert_eq!(q.cell_pieces(&q.loops(&k)), vec![1, 1]);
    assert_consistent(&q);
    // Two better circles externally tangent inside a worse one: the worse cell touches itself.
    let r = part(
        &square(4.0),
        &[
            circle([2.0, 2.0], 1.5),
            circle([1.5, 2.0], 0.5),
            circle([2.5, 2.0], 0.5),
        ],
        &[0.1, 0.9, 0.8],
    );
    assert!(close(r.cell_area[0], PI * (2.25 - 0.5), 1e-13));
    assert_eq!(r.cell_pieces(&r.loops(&k)), vec![1, 1, 1]);
    assert_consistent(&r);
}

#[test]
fn pieces_touching_at_a_point_are_two_pieces() {
    // Two better circles tangent to each other cut a worse band into a left piece, a right
    // piece, and two cusps top and bottom that meet only at the tangency point.
    let band = Some(Ellipse::from_axes([2.0, 2.0], 1.8, 0.45, 0.0).unwrap());
    let (l, r) = (circle([1.5, 2.0], 0.5), circle([2.5, 2.0], 0.5));
    let p = part(&square(4.0), &[band, l, r], &[0.1, 0.9, 0.8]);
    // Pieces of W_0: far left, far right, and the two cusps between the circles, above and below
    // the contact point: they touch only there, so they are separate pieces.
    assert_eq!(p.cell_pieces(&p.loops(&Kernel::new()))[0], 4);
    assert_consistent(&p);
}

#[test]
fn through_a_vertex_and_tangent_to_an_edge() {
    // Centre (3, 4), radius 5: through the vertex (0, 0) of [0, 8]² and tangent to x = 8.
    let c = circle([3.0, 4.0], 5.0);
    let omega = square(8.0);
    let p = part(&omega, &[c], &[1.0]);
    let mart = martinez_h(&omega, &[c], &[1.0], 4096);
    assert!((p.cell_area[0] - mart).abs() < 25.0 * 2.0 * PI.powi(3) / 3.0 / 4096f64.powi(2) * 2.0);
    assert_consistent(&p);
    assert!(
        p.counters.exact(ptzcov::kernel::Predicate::Segment) > 0,
        "the vertex and the tangency need the exact path"
    );
}

#[test]
fn containing_and_outside_omega() {
    let p = part(
        &square(2.0),
        &[circle([1.0, 1.0], 5.0), circle([10.0, 10.0], 1.0)],
        &[0.5, 0.9],
    );
    assert!(close(p.cell_area[0], 4.0, 1e-14));
    assert_eq!(p.cell_area[1], 0.0);
    assert!(p.neutral_area.abs() < 1e-14);
    assert_eq!(p.cell_pieces(&p.loops(&Kernel::new())), vec![1, 0]);
    assert_consistent(&p);
}

#[test]
fn three_through_one_point() {
    // c = X − M·e₁ puts X on each ellipse exactly.
    let x = [2.0, 2.0];
    let ms = [
        [[1.0, 0.25], [0.5, 0.75]],
        [[0.5, -0.5], [0.75, 1.0]],
        [[-0.25, -1.0], [1.5, 0.125]],
    ];
    let es: Vec<Option<Ellipse>> = ms
        .iter()
        .map(|m| Some(Ellipse::new([x[0] - m[0][0], x[1] - m[1][0]], *m).unwrap()))
        .collect();
    let omega = square(5.0);
    let q = [0.3, 0.6, 0.45];
    let p = part(&omega, &es, &q);
    assert_eq!(
        p.arrangement
            .vertices
            .iter()
            .filter(|v| (v.point[0] - 2.0).hypot(v.point[1] - 2.0) < 1e-12)
            .count(),
        1
    );
    let mart = martinez_h(&omega, &es, &q, 1024);
    assert!((p.objective() - mart).abs() < 1e-4);
    assert_consistent(&p);
}

fn permuted(s: &Swarm, perm: &[usize]) -> Swarm {
    let mut t = s.clone();
    t.agents = perm.iter().map(|&i| s.agents[i]).collect();
    t
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn random_configurations_are_consistent(seed in 0u64..1_000_000, n in 1usize..9) {
        let swarm = random_swarm(seed, n);
        let p = Partition::new(&swarm, &Kernel::new());
        assert_consistent(&p);
        // Relabelling the agents changes nothing but the labels.
        let perm: Vec<usize> = (0..n).rev().collect();
        let q = Partition::new(&permuted(&swarm, &perm), &Kernel::new());
        prop_assert!(close(p.objective(), q.objective(), 1e-12));
        for (k, &i) in perm.iter().enumerate() {
            prop_assert!(close(p.cell_area[i], q.cell_area[k], 1e-12));
        }
    }
}

#[test]
fn gaussian_mixture_integrals_match_closed_forms() {
    use ptzcov::coverage::{GaussianBump, GaussianMixture};
    let k = Kernel::new();
    // An isotropic bump over a disc centred at its mean: base·πR² + w·2πσ²(1 − e^{−R²/2σ²}).
    let (w, s, r, base) = (2.0, 0.4, 0.9, 0.5);
    let d = GaussianMixture {
        base,
        bumps: vec![GaussianBump {
            weight: w,
            mean: [2.0, 2.0],
            sigma: [s, s],
        }],
    };
    let p = Partition::build(&square(4.0), &[circle([2.0, 2.0], r)], vec![1.0], &d, &k);
    let expect = base * PI * r * r + w * 2.0 * PI * s * s * (1.0 - (-r * r / (2.0 * s * s)).exp());
    assert!(
        close(p.cell_mass[0], expect, 1e-11),
        "{} vs {expect}",
        p.cell_mass[0]
    );
    // Anisotropic bumps over a square Ω covered entirely: products of erf differences.
    let bumps = vec![
        GaussianBump {
            weight: 1.5,
            mean: [0.7, 1.2],
            sigma: [0.3, 0.5],
        },
        GaussianBump {
            weight: 0.8,
            mean: [1.6, 0.4],
            sigma: [0.6, 0.2],
        },
    ];
    let d = GaussianMixture {
        base: 0.1,
        bumps: bumps.clone(),
    };
    let p = Partition::build(&square(2.0), &[circle([1.0, 1.0], 5.0)], vec![1.0], &d, &k);
    let c = (PI / 2.0).sqrt();
    let axis = |m: f64, s: f64| {
        s * c * (series_erf((2.0 - m) / (s * 2f64.sqrt())) - series_erf(-m / (s * 2f64.sqrt())))
    };
    let expect = 0.1 * 4.0
        + bumps
            .iter()
            .map(|b| b.weight * axis(b.mean[0], b.sigma[0]) * axis(b.mean[1], b.sigma[1]))
            .sum::<f64>();
    assert!(
        close(p.cell_mass[0], expect, 1e-11),
        "{} vs {expect}",
        p.cell_mass[0]
    );
    assert!(close(p.objective(), expect, 1e-11));
}

/// erf by its Maclaurin series (converges fast for |x| ≤ 4), independent of the crate's libm.
fn series_erf(x: f64) -> f64 {
    if x.abs() > 5.0 {
        return x.signum();
    }
    let (mut term, mut sum, mut n) = (x, x, 0.0);
    while term.abs() > 1e-17 * sum.abs().max(1e-300) {
        n += 1.0;
        term *= -x * x / n;
        sum += term / (2.0 * n + 1.0);
        if n > 200.0 {
            break;
        }
    }
    2.0 / PI.sqrt() * sum
}
