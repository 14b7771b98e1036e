//! The partition and H against closed forms, against two independent polygon-clipping oracles,
//! on degenerate configurations, and as properties of random configurations in the paper's region.
//! proofs/partition.md names these tests.

use geo_booleanop::boolean::BooleanOp;
use geo_types_06 as g6;
use proptest::prelude::*;
use ptzcov::coverage::baseline::polygon_partition;
use ptzcov::coverage::{Label, Partition, Region, Swarm, Uniform, gradient};
use ptzcov::kernel::{Ellipse, Kernel};

mod common;
use common::ellipse_clip::ellipse_polygon_area_f64;
use common::{Rng, near_tangent_swarm, random_swarm};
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

/// The library's invariants (`Partition::check`: the arrangement's incidences and Euler's
/// formula, labels around every vertex, areas adding up, loops closed, with turning number ±1
/// agreeing with their orientation and area), and the area identity to 10⁻¹² relative.
fn assert_consistent(p: &Partition) {
    let total = p.covered_area() + p.neutral_area();
    assert!(
        close(total, p.region_area(), 1e-12),
        "area identity: {total} vs {}",
        p.region_area()
    );
    if let Err(e) = p.check(&Kernel::new()) {
        panic!("{e}");
    }
    if let Err(e) = p.check(&Kernel::exact_only()) {
        panic!("exact kernel: {e}");
    }
}

#[test]
fn one_ellipse_inside_omega() {
    let e = Ellipse::from_axes([2.0, 2.0], 1.5, 0.75, 0.3).unwrap();
    let p = part(&square(4.0), &[Some(e)], &[0.8]);
    assert!(close(p.cell_area()[0], PI * e.det(), 1e-14));
    assert!(close(p.cell_area()[0], PI * 1.5 * 0.75, 1e-14));
    assert!(close(p.objective(), 0.8 * PI * 1.5 * 0.75, 1e-14));
    assert_consistent(&p);
}

#[test]
fn identical_circles_equal_and_unequal_quality() {
    let c = circle([2.0, 2.0], 1.0);
    let eq = part(&square(4.0), &[c, c], &[0.5, 0.5]);
    assert_eq!(eq.common().len(), 1);
    assert_eq!(eq.common()[0].agents, vec![0, 1]);
    assert!(close(eq.common_area()[0], PI, 1e-14));
    assert_eq!(eq.cell_area(), vec![0.0, 0.0]);
    assert!(close(eq.objective(), 0.5 * PI, 1e-14));
    assert_consistent(&eq);
    let ne = part(&square(4.0), &[c, c], &[0.4, 0.6]);
    assert!(ne.common().is_empty());
    assert!(close(ne.cell_area()[1], PI, 1e-14) && ne.cell_area()[0] == 0.0);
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
    assert!(close(p.cell_area()[0], PI * r * r - cut, 1e-14));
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
    assert!(close(p.cell_area()[0], PI * r1 * r1, 1e-14));
    assert!(close(p.cell_area()[1], PI * r2 * r2 - lens, 1e-13));
    let q = part(&square(4.0), &es, &[0.3, 0.3]);
    assert!(close(q.common_area()[0], lens, 1e-13));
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
    assert!(close(p.cell_area()[0], PI * (1.5 - 0.25), 1e-13));
    // The worse small region is fully dominated: an empty cell.
    let q = part(&square(4.0), &[big, small], &[0.9, 0.3]);
    assert_eq!(q.cell_area()[1], 0.0);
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
    assert!(close(p.cell_area()[0], PI * 0.75, 1e-13));
    assert_eq!(p.cell_pieces(&p.loops(&k)), vec![1, 1]);
    assert_consistent(&p);
    // Externally tangent circles: the neutral region touches itself at the contact.
    let q = part(
        &square(4.0),
        &[circle([1.0, 2.0], 1.0), circle([3.0, 2.0], 1.0)],
        &[0.5, 0.6],
    );
    assert!(close(q.cell_area()[0], PI, 1e-14) && close(q.cell_area()[1], PI, 1e-14));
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
    assert!(close(r.cell_area()[0], PI * (2.25 - 0.5), 1e-13));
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
    assert!(
        (p.cell_area()[0] - mart).abs() < 25.0 * 2.0 * PI.powi(3) / 3.0 / 4096f64.powi(2) * 2.0
    );
    assert_consistent(&p);
    assert!(
        p.counters().exact(ptzcov::kernel::Predicate::Segment) > 0,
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
    assert!(close(p.cell_area()[0], 4.0, 1e-14));
    assert_eq!(p.cell_area()[1], 0.0);
    assert!(p.neutral_area().abs() < 1e-14);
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
        p.arrangement()
            .vertices()
            .iter()
            .filter(|v| (v.point()[0] - 2.0).hypot(v.point()[1] - 2.0) < 1e-12)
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
            prop_assert!(close(p.cell_area()[i], q.cell_area()[k], 1e-12));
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
        close(p.cell_mass()[0], expect, 1e-11),
        "{} vs {expect}",
        p.cell_mass()[0]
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
        close(p.cell_mass()[0], expect, 1e-11),
        "{} vs {expect}",
        p.cell_mass()[0]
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

#[test]
fn a_neutral_lake_inside_a_ring_is_an_outer_loop() {
    // Eight circles on a ring, each overlapping its neighbours, enclose a neutral lake: its
    // boundary and the ring's outer boundary are both made of arcs traversed clockwise, one an
    // outer loop (the lake), the other a hole (in the neutral region around the ring).
    let ring: Vec<Option<Ellipse>> = (0..8)
        .map(|k| {
            let a = k as f64 * PI / 4.0;
            circle([4.0 + 2.0 * a.cos(), 4.0 + 2.0 * a.sin()], 0.9)
        })
        .collect();
    let quality: Vec<f64> = (0..8).map(|k| 0.3 + 0.05 * k as f64).collect();
    let p = part(&square(8.0), &ring, &quality);
    for kernel in [Kernel::new(), Kernel::exact_only()] {
        let loops = p.loops(&kernel);
        let neutral: Vec<&ptzcov::coverage::Loop> =
            loops.iter().filter(|l| l.label == Label::Neutral).collect();
        assert_eq!(neutral.len(), 3, "∂Ω, the ring's outside, the lake");
        assert_eq!(neutral.iter().filter(|l| l.outer).count(), 2);
        let lake = neutral
            .iter()
            .find(|l| l.outer && l.half_edges.iter().all(|h| !h.forward))
            .expect("the lake: an outer loop of clockwise arcs");
        // Between the disks of radius 2 − 0.9 and of the neighbours' crossings (≈ 1.42).
        assert!(
            lake.area > PI * 1.1 * 1.1 && lake.area < PI * 1.42 * 1.42,
            "{}",
            lake.area
        );
    }
    assert_consistent(&p);
}

#[test]
fn vertices_at_horizontal_tangents_orient_exactly() {
    // The unit circles about (0, 0) and (1, 1) meet at (1, 0), the first one's rightmost point
    // and the second's lowest (tangent along +x), and at (0, 1), the first one's top (tangent
    // along −x): the loops' turning numbers pass exactly through the horizontal-tangent points.
    let omega = Region::new(vec![[-3.0, -3.0], [4.0, -3.0], [4.0, 4.0], [-3.0, 4.0]]).unwrap();
    let (a, b) = (circle([0.0, 0.0], 1.0), circle([1.0, 1.0], 1.0));
    for q in [[0.4, 0.6], [0.6, 0.4], [0.5, 0.5]] {
        let p = part(&omega, &[a, b], &q);
        assert_consistent(&p);
        // A third, better circle inside the lens-free part of b punches a hole touching nothing.
        let c = circle([1.5, 1.5], 0.25);
        let r = part(&omega, &[a, b, c], &[q[0], q[1], 0.9]);
        assert_consistent(&r);
        let loops = r.loops(&Kernel::exact_only());
        assert!(loops.iter().any(|l| l.label == Label::Cell(1) && !l.outer));
    }
}

/// A point on the grid of multiples of 2⁻²⁰: translating it by an offset on the same grid of
/// magnitude below 2²⁴ is exact.
fn snap(x: f64) -> f64 {
    (x * 1048576.0).round() / 1048576.0
}

/// Random configurations with the degenerate cases the generators allow: near-tangent pairs,
/// an exact duplicate (identical footprints), a tie (equal quality elsewhere), a nested region.
fn degenerate_swarm(seed: u64, n: usize, kind: u64) -> Swarm {
    let mut s = match kind % 5 {
        0 => near_tangent_swarm(seed, [1e-9, 0.0, -1e-9][(seed % 3) as usize], n),
        _ => random_swarm(seed, n + 2),
    };
    let a0 = s.agents[0];
    match kind % 5 {
        1 => s.agents[1] = a0,
        2 => {
            s.agents[1].state = ptzcov::coverage::AgentState {
                x: s.agents[1].state.x,
                y: s.agents[1].state.y,
                ..a0.state
            };
            s.agents[1].limits = a0.limits;
        }
        3 => {
            s.agents[1].state = a0.state;
            s.agents[1].state.z = 0.6 * a0.state.z;
            s.agents[1].limits = a0.limits;
        }
        _ => {}
    }
    s
}

/// `s` with Ω and the ground positions on the 2⁻²⁰ grid, translated by `by`.
fn snapped_translate(s: &Swarm, by: [f64; 2]) -> Swarm {
    let mut t = s.clone();
    let vs = s
        .region
        .vertices()
        .iter()
        .map(|v| [snap(v[0]) + by[0], snap(v[1]) + by[1]])
        .collect();
    t.region = Region::new(vs).unwrap();
    for a in t.agents.iter_mut() {
        a.state.x = snap(a.state.x) + by[0];
        a.state.y = snap(a.state.y) + by[1];
    }
    t
}

/// H, every area, piece count and gradient component of `a` and `b`, to 10⁻¹² relative
/// (areas relative to |Ω|, gradients to the largest component); `Err` names the first miss.
fn same_partition(a: &Swarm, b: &Swarm) -> Result<(), String> {
    let k = Kernel::new();
    let (p, q) = (Partition::new(a, &k), Partition::new(b, &k));
    let near = |x: f64, y: f64, scale: f64| (x - y).abs() <= 1e-12 * scale.max(f64::MIN_POSITIVE);
    let omega = p.region_area();
    let fails = [
        ("H", near(p.objective(), q.objective(), p.objective())),
        ("|Ω|", near(p.region_area(), q.region_area(), omega)),
        ("|O|", near(p.neutral_area(), q.neutral_area(), omega)),
        ("commons", p.common().len() == q.common().len()),
    ];
    if let Some((what, _)) = fails.iter().find(|f| !f.1) {
        return Err(format!("{what} differs"));
    }
    for (x, y) in p
        .cell_area()
        .iter()
        .zip(q.cell_area())
        .chain(p.common_area().iter().zip(q.common_area()))
    {
        if !near(*x, *y, omega) {
            return Err(format!("area {x} vs {y}"));
        }
    }
    if p.cell_pieces(&p.loops(&k)) != q.cell_pieces(&q.loops(&k)) {
        return Err("piece counts differ".into());
    }
    let (ga, gb) = (gradient(&p, a), gradient(&q, b));
    let all = |g: &[ptzcov::coverage::AgentGradient]| -> Vec<f64> {
        g.iter()
            .flat_map(|x| x.value.into_iter().chain(x.right).chain(x.left))
            .collect()
    };
    let (va, vb) = (all(&ga), all(&gb));
    let gmax = va.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    for (x, y) in va.iter().zip(&vb) {
        if !near(*x, *y, gmax) {
            return Err(format!("gradient {x} vs {y} (largest {gmax})"));
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 120, ..ProptestConfig::default() })]

    /// Translating a scenario by an offset that keeps its inputs exact (both on the 2⁻²⁰ grid,
    /// offsets up to 10⁷) changes nothing: the partition is computed in Ω's local frame, where
    /// both see the same numbers.
    #[test]
    fn translation_by_exact_offsets_changes_nothing(
        seed in 0u64..1_000_000, n in 1usize..7, kind in 0u64..5,
        tx in -1e7f64..1e7, ty in -1e7f64..1e7,
    ) {
        let s = degenerate_swarm(seed, n, kind);
        let base = snapped_translate(&s, [0.0, 0.0]);
        let moved = snapped_translate(&s, [snap(tx), snap(ty)]);
        prop_assert_eq!(same_partition(&base, &moved), Ok(()));
    }

    /// Translating by an arbitrary offset rounds the inputs, by δ ≤ ½ ulp each: areas may then
    /// change by what moving every curve by 4δ (two roundings, then the local difference) can
    /// change, at most the sum of their perimeters times 8δ; H by the best quality times that.
    #[test]
    fn translation_by_rounding_offsets_changes_areas_within_the_rounding(
        seed in 0u64..1_000_000, n in 1usize..7, kind in 0u64..5,
        tx in -1e7f64..1e7, ty in -1e7f64..1e7,
    ) {
        let s = degenerate_swarm(seed, n, kind);
        let mut t = s.clone();
        let by = [tx, ty];
        let mut delta = 0.0f64;
        let mut shift = |v: f64, k: usize| {
            let w = v + by[k];
            delta = delta.max(((w - by[k]) - v).abs()).max(f64::EPSILON * w.abs());
            w
        };
        let vs = s.region.vertices().iter().map(|v| [shift(v[0], 0), shift(v[1], 1)]).collect();
        t.region = Region::new(vs).unwrap();
        for a in t.agents.iter_mut() {
            a.state.x = shift(a.state.x, 0);
            a.state.y = shift(a.state.y, 1);
        }
        let k = Kernel::new();
        let (p, q) = (Partition::new(&s, &k), Partition::new(&t, &k));
        let perimeters: f64 = s.guaranteed_ellipses().iter().flatten()
            .map(|e| 2.0 * PI * e.matrix().iter().flatten().map(|v| v.abs()).sum::<f64>())
            .sum::<f64>()
            + s.region.edges().iter().map(|e| (e.end()[0] - e.start()[0]).hypot(e.end()[1] - e.start()[1])).sum::<f64>();
        let bound = 8.0 * delta * perimeters + 1e-12 * p.region_area();
        for (x, y) in p.cell_area().iter().zip(q.cell_area()) {
            prop_assert!((x - y).abs() <= bound, "{} vs {} (bound {})", x, y, bound);
        }
        prop_assert!((p.neutral_area() - q.neutral_area()).abs() <= bound);
        let fmax = p.quality().iter().fold(0.0f64, |m, f| m.max(*f));
        prop_assert!((p.objective() - q.objective()).abs() <= 2.0 * fmax * bound);
    }



    /// Ω and the ground positions scaled by up to 10⁶ (cameras unchanged, so the agents spread
    /// apart), some agents exactly on a vertex or an edge of Ω: no area is negative beyond
    /// rounding, and every agent whose region meets no other's has exactly |E ∩ Ω|, from the
    /// independent oracle, to 10⁻¹¹ of its ellipse's area.
    #[test]
    fn scaling_up_to_1e6_gives_exact_non_negative_areas(
        seed in 0u64..1_000_000, n in 1usize..7, log_scale in 0.0f64..6.0,
    ) {
        let scale = 10f64.powf(log_scale);
        let mut s = random_swarm(seed, n);
        let vs: Vec<[f64; 2]> = s.region.vertices().iter().map(|v| [v[0] * scale, v[1] * scale]).collect();
        s.region = Region::new(vs.clone()).unwrap();
        let mut rng = Rng::new(seed ^ 0x5ca1e);
        for a in s.agents.iter_mut() {
            let k = (rng.next_f64() * vs.len() as f64) as usize % vs.len();
            let (p, q) = (vs[k], vs[(k + 1) % vs.len()]);
            [a.state.x, a.state.y] = match (rng.next_f64() * 3.0) as u32 {
                0 => p,
                1 => [p[0] + 0.5 * (q[0] - p[0]), p[1] + 0.5 * (q[1] - p[1])],
                _ => [a.state.x * scale, a.state.y * scale],
            };
        }
        let kernel = Kernel::new();
        let part = Partition::new(&s, &kernel);
        let (frame, omega) = s.frame();
        let es = s.guaranteed_ellipses_in(&frame);
        let boxes: Vec<Option<[f64; 4]>> = es.iter().map(|e| e.map(|e| e.bbox())).collect();
        let meets = |a: &[f64; 4], b: &[f64; 4]| a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3];
        for (i, e) in es.iter().enumerate() {
            let Some(e) = e else { continue };
            let full = PI * e.det();
            prop_assert!(part.cell_area()[i] >= -1e-13 * full, "agent {}: {}", i, part.cell_area()[i]);
            let alone = (0..es.len()).all(|j| j == i || boxes[j].is_none_or(|b| !meets(&b, &e.bbox())));
            if alone {
                let exact = ellipse_polygon_area_f64(e.center(), e.matrix(), omega.vertices());
                prop_assert!(
                    (part.cell_area()[i] - exact).abs() <= 1e-11 * full,
                    "agent {} at scale {}: {} vs exact {}", i, scale, part.cell_area()[i], exact
                );
            }
        }
        prop_assert!(part.neutral_area() >= -1e-12 * part.region_area());
    }
}

/// A density keeps seeing the user's coordinates when the partition is computed in a local
/// frame: a swarm and a Gaussian mixture translated together (exactly, onto the 2⁻²⁰ grid), up
/// to UTM-sized and 10⁷ offsets, give the same masses, H and gradient to 1e-12 relative. The
/// mixture is evaluated through its own translate (`Density::translated`): at the user point
/// p + o, rounded at the offset's size, H differed by 1.7e-11 at (5e5, 4.2e6).
#[test]
fn densities_see_user_coordinates_in_a_translated_frame() {
    use ptzcov::coverage::{GaussianBump, GaussianMixture};
    use std::sync::Arc;
    let s = random_swarm(11, 5);
    let mixture = |by: [f64; 2]| {
        Arc::new(GaussianMixture {
            base: 0.2,
            bumps: vec![
                GaussianBump {
                    weight: 2.0,
                    mean: [1.5 + by[0], 1.0 + by[1]],
                    sigma: [0.4, 0.3],
                },
                GaussianBump {
                    weight: 1.0,
                    mean: [0.75 + by[0], 1.75 + by[1]],
                    sigma: [0.25, 0.5],
                },
            ],
        })
    };
    let k = Kernel::new();
    let mut base = snapped_translate(&s, [0.0, 0.0]);
    base.density = mixture([0.0, 0.0]);
    let p = Partition::new(&base, &k);
    let g = gradient(&p, &base);
    for by in [[4096.0, -1024.0], [5.0e5, 4.2e6], [-1.0e7, 1.0e7]] {
        let mut t = snapped_translate(&s, by);
        t.density = mixture(by);
        let q = Partition::new(&t, &k);
        assert_ne!(q.frame().origin(), [0.0, 0.0]);
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-300);
        let r = rel(q.objective(), p.objective());
        assert!(r < 1e-12, "{by:?}: {r}");
        for (a, b) in q.cell_mass().iter().zip(p.cell_mass()) {
            assert!((a - b).abs() < 1e-12 * p.objective(), "{by:?}: {a} vs {b}");
        }
        let gmax = g
            .iter()
            .flat_map(|x| x.value)
            .fold(0.0f64, |m, x| m.max(x.abs()));
        for (a, b) in gradient(&q, &t).iter().zip(&g) {
            for i in 0..6 {
                assert!(
                    (a.value[i] - b.value[i]).abs() < 1e-12 * gmax,
                    "{by:?}: {a:?} vs {b:?}"
                );
            }
        }
    }
}
