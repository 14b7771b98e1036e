//! The output-sensitive partition ([`PartitionMethod::Visible`]) against the full arrangement
//! ([`PartitionMethod::Full`], the oracle): H, cell/common/neutral areas and masses, cell pieces,
//! common regions, gradients (both one-sided derivatives), neighbours and the overlap/inside
//! flags agree on launched (dense) and sparse swarms, with ties, duplicates, nesting and
//! tangency (proofs/partition.md §"The output-sensitive partition").
//!
//! A few cases run by default; the heavy run is
//! `cargo test --release --test visible -- --ignored`.

mod common;

use common::{near_tangent_swarm, paper_limits, paper_region, random_swarm};
use ptzcov::coverage::{
    Agent, AgentGradient, AgentState, CameraMode, GaussianBump, GaussianMixture, Partition,
    PartitionMethod, Region, Swarm, Uniform, gradient, neighbors,
};
use ptzcov::kernel::{Ellipse, Kernel};
use ptzcov::workload::Rng;
use std::f64::consts::PI;
use std::sync::Arc;

/// `n` agents launched from one spot: ground positions within 0.15 of a point of Ω,
/// z ∈ [0.8, 1.6], δ ∈ [20°, 34°], r = 0.05, a small tilt. Each agent's upper limits of z and δ
/// are drawn too, so quality is not tied to footprint size and small swarms already hide some
/// regions under better ones.
fn launched(seed: u64, n: usize) -> Swarm {
    launched_at(seed, n, [1.4, 1.1])
}

/// [`launched`] from the point `at`.
fn launched_at(seed: u64, n: usize, at: [f64; 2]) -> Swarm {
    let mut rng = Rng::new(seed);
    let deg = PI / 180.0;
    let agents = (0..n)
        .map(|_| {
            let mut limits = paper_limits(0.05);
            limits.z_max = rng.range(1.7, 4.0);
            limits.delta_max = rng.range(35.0 * deg, 70.0 * deg);
            let (d, a) = (0.15 * rng.next_f64().sqrt(), rng.range(-PI, PI));
            let state = AgentState {
                x: at[0] + d * a.cos(),
                y: at[1] + d * a.sin(),
                z: rng.range(0.8, 1.6),
                theta: rng.range(-PI, PI),
                h: rng.range(-0.3, 0.3),
                delta: rng.range(20.0 * deg, 34.0 * deg),
            };
            Agent { state, limits }
        })
        .collect();
    Swarm::new(paper_region(), agents, CameraMode::Ptz)
}

/// `s` with some agents' (z, h, δ) copied from others (equal qualities, different regions) and
/// some agents duplicated outright (identical regions).
fn with_ties_and_duplicates(mut s: Swarm, seed: u64) -> Swarm {
    let mut rng = Rng::new(seed);
    let n = s.agents.len();
    for _ in 0..n / 3 + 1 {
        let (a, b) = (
            (rng.next_f64() * n as f64) as usize,
            (rng.next_f64() * n as f64) as usize,
        );
        let from = s.agents[a].state;
        let to = &mut s.agents[b].state;
        (to.z, to.h, to.delta) = (from.z, from.h, from.delta);
    }
    for _ in 0..n / 5 + 1 {
        let a = (rng.next_f64() * n as f64) as usize;
        s.agents.push(s.agents[a]);
    }
    s
}

fn mixture() -> Arc<GaussianMixture> {
    Arc::new(GaussianMixture {
        base: 0.2,
        bumps: vec![GaussianBump {
            weight: 1.5,
            mean: [1.3, 1.0],
            sigma: [0.4, 0.3],
        }],
    })
}

fn close(what: &str, a: f64, b: f64) {
    assert!(
        (a - b).abs() <= 1e-12 * (1.0 + a.abs().max(b.abs())),
        "{what}: visible {a} vs full {b}"
    );
}

/// Asserts the two methods agree on `s`; returns how many agents the visible path hid.
fn agree(s: &Swarm) -> usize {
    let k = Kernel::new();
    let v = Partition::with_method(s, &k, PartitionMethod::Visible);
    let f = Partition::with_method(s, &k, PartitionMethod::Full);
    assert_eq!(
        (v.method(), f.method()),
        (PartitionMethod::Visible, PartitionMethod::Full)
    );
    assert_eq!(f.hidden().count(), 0);
    v.check(&k).expect("the visible partition's invariants");
    close("H", v.objective(), f.objective());
    close("neutral area", v.neutral_area(), f.neutral_area());
    assert_eq!(v.common(), f.common(), "common regions");
    for (what, a, b) in [
        ("cell area", v.cell_area(), f.cell_area()),
        ("cell mass", v.cell_mass(), f.cell_mass()),
        ("common area", v.common_area(), f.common_area()),
        ("common mass", v.common_mass(), f.common_mass()),
    ] {
        assert_eq!(a.len(), b.len(), "{what}");
        for (x, y) in a.iter().zip(b) {
            close(what, *x, *y);
        }
    }
    let pieces = |p: &Partition| p.cell_pieces(&p.loops(&k));
    assert_eq!(pieces(&v), pieces(&f), "cell pieces");
    gradients_agree(&gradient(&v, s), &gradient(&f, s));
    assert_eq!(neighbors(&v), neighbors(&f), "neighbours");
    assert_eq!(v.regions_overlap(), f.regions_overlap(), "overlap");
    assert_eq!(v.regions_inside(), f.regions_inside(), "inside");
    for h in v.hidden() {
        assert!(v.curve_of_agent()[h].is_none() && f.curve_of_agent()[h].is_some());
        assert_eq!(f.cell_area()[h], 0.0, "a hidden agent has no cell");
    }
    v.hidden().count()
}

#[test]
fn visible_partition_equals_the_full_one_on_launched_swarms() {
    let hidden: usize = [(1, 12), (2, 25), (3, 40)]
        .iter()
        .map(|&(seed, n)| agree(&launched(seed, n)))
        .sum();
    // The rule must have something to do here, or the test shows nothing.
    assert!(hidden >= 10, "only {hidden} agents hidden");
}

#[test]
fn visible_partition_equals_the_full_one_on_sparse_swarms_and_a_density() {
    for seed in 0..4 {
        agree(&random_swarm(100 + seed, 8));
    }
    let mut s = launched(9, 15);
    s.density = mixture();
    agree(&s);
}

#[test]
fn visible_partition_equals_the_full_one_with_ties_and_duplicates() {
    let mut hidden = 0;
    for seed in 0..3 {
        hidden += agree(&with_ties_and_duplicates(launched(20 + seed, 12), seed));
        agree(&with_ties_and_duplicates(random_swarm(30 + seed, 6), seed));
    }
    assert!(hidden >= 3, "only {hidden} agents hidden");
}

#[test]
fn visible_partition_equals_the_full_one_when_nested_or_tangent() {
    for (seed, gap) in [(1, 0.0), (2, -0.05), (3, 1e-9)] {
        agree(&near_tangent_swarm(seed, gap, 3));
    }
    // One region inside a better one (nested, then internally tangent): hidden.
    for inset in [0.2, 0.01] {
        let limits = paper_limits(0.05);
        let big = AgentState {
            x: 1.4,
            y: 1.1,
            z: 0.7,
            theta: 0.0,
            h: 0.0,
            delta: 0.5,
        };
        let rb = big.z * big.delta.tan() - limits.r;
        let small = AgentState {
            z: 0.9,
            delta: 0.3,
            ..big
        };
        let rs = small.z * small.delta.tan() - limits.r;
        let small = AgentState {
            x: big.x + (rb - rs - inset),
            ..small
        };
        // A low ceiling makes the small agent's quality the worse.
        let low = ptzcov::coverage::AgentLimits {
            z_max: 1.0,
            ..limits
        };
        let agents = vec![
            Agent { state: big, limits },
            Agent {
                state: small,
                limits: low,
            },
        ];
        let s = Swarm::new(paper_region(), agents, CameraMode::Ptz);
        assert!(s.quality(0) > s.quality(1));
        assert_eq!(agree(&s), 1, "inset {inset}");
    }
}

/// A circle of centre `c` and radius `r` (exact for dyadic inputs).
fn circle(c: [f64; 2], r: f64) -> Option<Ellipse> {
    Some(Ellipse::new(c, [[r, 0.0], [0.0, r]]).unwrap())
}

/// The two methods on explicit regions in a 40 × 40 square about the origin (no swarm, so no
/// gradient): H, areas, common regions, pieces and invariants agree; returns the hidden agents.
fn agree_regions(ellipses: &[Option<Ellipse>], quality: &[f64]) -> Vec<usize> {
    let k = Kernel::new();
    let omega = Region::new(vec![
        [-20.0, -20.0],
        [20.0, -20.0],
        [20.0, 20.0],
        [-20.0, 20.0],
    ]);
    let build = |m| {
        let p = Partition::build_with(
            &omega.clone().unwrap(),
            ellipses,
            quality.to_vec(),
            &Uniform,
            &k,
            m,
        );
        p.check(&k).expect("invariants");
        p
    };
    let (v, f) = (
        build(PartitionMethod::Visible),
        build(PartitionMethod::Full),
    );
    close("H", v.objective(), f.objective());
    close("neutral area", v.neutral_area(), f.neutral_area());
    assert_eq!(v.common(), f.common(), "common regions");
    for (a, b) in [
        (v.cell_area(), f.cell_area()),
        (v.common_area(), f.common_area()),
    ] {
        for (x, y) in a.iter().zip(b) {
            close("area", *x, *y);
        }
    }
    let pieces = |p: &Partition| p.cell_pieces(&p.loops(&k));
    assert_eq!(pieces(&v), pieces(&f), "cell pieces");
    assert_eq!(v.regions_overlap(), f.regions_overlap(), "overlap");
    assert_eq!(v.regions_inside(), f.regions_inside(), "inside");
    v.hidden().collect()
}

#[test]
fn a_region_covered_only_by_a_member_without_arcs_is_hidden() {
    // The unit circle (best) loses its whole boundary to four worse circles about it; the
    // small circle at the centre is then covered by the unit circle alone, which carries no
    // arc any more: the examination must still find it as a cover.
    let mut ellipses = vec![circle([0.0, 0.0], 1.0)];
    for c in [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]] {
        ellipses.push(circle(c, 0.875));
    }
    ellipses.push(circle([0.0, 0.0], 0.0625));
    let quality = [4.0, 3.0, 2.9, 2.8, 2.7, 1.0];
    assert_eq!(agree_regions(&ellipses, &quality), vec![5]);
}

#[test]
fn regions_through_union_vertices_or_tangent_to_the_union_agree() {
    // Circles of radius 5 about (0, 0) and (6, 0) cross at (3, ±4), the union's two vertices.
    let (a, b) = (circle([0.0, 0.0], 5.0), circle([6.0, 0.0], 5.0));
    // Inside the union, through both vertices: the two arcs end on it.
    let through = circle([3.0, 0.0], 4.0);
    // Inside the first circle, touching the union's boundary at (−5, 0).
    let tangent = circle([-3.0, 0.0], 2.0);
    // Inside the first circle, touching it at (5, 0), inside the second.
    let buried = circle([3.0, 0.0], 2.0);
    // Inside the union, crossing neither arc's end: hidden.
    let inner = circle([3.0, 0.0], 3.0);
    let ellipses = [a, b, through, tangent, buried, inner];
    let hidden = agree_regions(&ellipses, &[6.0, 5.0, 4.0, 3.0, 2.0, 1.0]);
    assert!(
        hidden.contains(&4) && hidden.contains(&5),
        "hidden {hidden:?}"
    );
    // The same with the two big circles tied: their crossings bound a common region.
    let hidden = agree_regions(&ellipses, &[6.0, 6.0, 4.0, 3.0, 2.0, 1.0]);
    assert!(
        hidden.contains(&4) && hidden.contains(&5),
        "hidden {hidden:?}"
    );
}

#[test]
fn ties_whose_crossings_are_visible_agree() {
    // Two tied circles crossing (a common region), a worse one in their lens (hidden), and a
    // third tied one through the lens: its crossings with both are on the union's boundary.
    let ellipses = [
        circle([0.0, 0.0], 2.0),
        circle([2.0, 0.0], 2.0),
        circle([1.0, 0.0], 0.5),
        circle([1.0, 2.0], 1.5),
        circle([1.0, 0.25], 0.25),
    ];
    let hidden = agree_regions(&ellipses, &[3.0, 3.0, 1.0, 3.0, 0.5]);
    assert!(
        hidden.contains(&2) && hidden.contains(&4),
        "hidden {hidden:?}"
    );
}

/// The heavy run: `cargo test --release --test visible -- --ignored`.
#[test]
#[ignore]
fn visible_partition_equals_the_full_one_heavy() {
    for seed in 0..20 {
        agree(&launched(1000 + seed, 30 + 10 * seed as usize));
        agree(&with_ties_and_duplicates(launched(2000 + seed, 40), seed));
        agree(&random_swarm(3000 + seed, 20));
        let mut s = random_swarm(4000 + seed, 12);
        s.density = mixture();
        agree(&s);
    }
}

/// Both one-sided derivatives and the control law's value, agent by agent, to 1e-12.
fn gradients_agree(got: &[AgentGradient], want: &[AgentGradient]) {
    assert_eq!(got.len(), want.len(), "gradient lengths");
    for (i, (gv, gf)) in got.iter().zip(want).enumerate() {
        for (a, b) in [
            (gv.right, gf.right),
            (gv.left, gf.left),
            (gv.value, gf.value),
        ] {
            for c in 0..6 {
                close(&format!("gradient of agent {i}, state {c}"), a[c], b[c]);
            }
        }
    }
}

/// The visible step against the full partition and its gradient, where it does not
/// fall back; returns whether it ran.
fn step_agrees(s: &Swarm) -> bool {
    let k = Kernel::new();
    let Some(v) = ptzcov::coverage::visible::visible_step(s, &k) else {
        return false;
    };
    let f = Partition::with_method(s, &k, PartitionMethod::Full);
    close("H", v.objective, f.objective());
    close("neutral area", v.neutral_area, f.neutral_area());
    for (what, a, b) in [
        ("cell area", &v.cell_area, f.cell_area()),
        ("cell mass", &v.cell_mass, f.cell_mass()),
    ] {
        for (i, (x, y)) in a.iter().zip(b).enumerate() {
            close(&format!("{what} {i}"), *x, *y);
        }
    }
    gradients_agree(&v.gradient, &gradient(&f, s));
    true
}

#[test]
fn visible_step_equals_the_full_partition() {
    let mut ran = 0;
    for (seed, n) in [(1, 12), (2, 25), (3, 40), (4, 60)] {
        ran += usize::from(step_agrees(&launched(seed, n)));
    }
    // Launched near Ω's boundary: pieces cut by its edges, edge pieces inside regions.
    for (seed, at) in [(5, [0.3, 1.1]), (6, [1.4, 0.15]), (7, [2.5, 2.0])] {
        ran += usize::from(step_agrees(&launched_at(seed, 30, at)));
    }
    for seed in 0..4 {
        ran += usize::from(step_agrees(&random_swarm(100 + seed, 8)));
    }
    let mut s = launched(9, 15);
    s.density = mixture();
    ran += usize::from(step_agrees(&s));
    for (seed, gap) in [(1, 0.0), (2, -0.05), (3, 1e-9)] {
        step_agrees(&near_tangent_swarm(seed, gap, 3));
    }
    // Ties and duplicates fall back (None) or agree.
    for seed in 0..3 {
        step_agrees(&with_ties_and_duplicates(launched(20 + seed, 12), seed));
    }
    assert!(ran >= 10, "the visible step ran on {ran} swarms only");
}

/// `s` moved by `d`: Ω's vertices and every agent's ground position.
fn moved(s: &Swarm, d: [f64; 2]) -> Swarm {
    let mut m = s.clone();
    let vertices = (s.region.vertices().iter()).map(|v| [v[0] + d[0], v[1] + d[1]]);
    m.region = Region::new(vertices.collect()).expect("a moved convex region");
    for a in &mut m.agents {
        a.state.x += d[0];
        a.state.y += d[1];
    }
    m
}

/// The visible step works in Ω's local frame: a launched swarm at UTM-sized coordinates gives
/// the H, areas, masses and gradient of the same swarm near the origin (the same swarm exactly:
/// the near one is the far one moved back, and each of those subtractions is exact).
#[test]
fn visible_step_is_the_same_at_utm_offsets() {
    let d = [3_145_728.0, -4_718_592.0];
    let far = moved(&launched(11, 40), d);
    let near = moved(&far, [-d[0], -d[1]]);
    let k = Kernel::new();
    let step = |s: &Swarm| ptzcov::coverage::visible::visible_step(s, &k).expect("no fallback");
    let (a, b) = (step(&near), step(&far));
    close("H", b.objective, a.objective);
    close("neutral area", b.neutral_area, a.neutral_area);
    for (i, (x, y)) in b.cell_area.iter().zip(&a.cell_area).enumerate() {
        close(&format!("cell area {i}"), *x, *y);
    }
    gradients_agree(&b.gradient, &a.gradient);
}
