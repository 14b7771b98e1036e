//! The analytic gradient of H against finite differences of the exact H, on thousands of random
//! configurations in the paper's region, near tangency, at exact ties of quality, with a
//! non-uniform density; the distributed per-agent computation against the centralized one; and
//! the places where the paper's printed formulas disagree with the finite differences.
//! proofs/gradient.md names these tests.

// Agent and state indices are the point of these loops.
#![allow(clippy::needless_range_loop)]

mod common;

use common::{
    Rng, along, common_region_swarm, near_tangent_swarm, paper_limits, paper_region, random_swarm,
};
use ptzcov::arrangement::Placement;
use ptzcov::coverage::check::{check_gradient, richardson};
use ptzcov::coverage::gradient::arc_flux;
use ptzcov::coverage::integrals::ArcSpan;
use ptzcov::coverage::local::{local_view, local_views};
use ptzcov::coverage::{
    Agent, AgentState, BoundaryVelocity, CameraMode, GaussianBump, GaussianMixture, Label,
    Partition, Swarm, gradient, paper_gradient,
};
use ptzcov::kernel::{Curve, Kernel};
use std::sync::Arc;

const REL: f64 = 1e-6;
const ABS: f64 = 1e-9;

fn assert_matches(analytic: f64, numeric: f64, what: &str) {
    let abs = (analytic - numeric).abs();
    let rel = abs / analytic.abs().max(numeric.abs()).max(f64::MIN_POSITIVE);
    assert!(
        rel <= REL || abs <= ABS,
        "{what}: analytic {analytic:e} vs numeric {numeric:e} (rel {rel:.1e})"
    );
}

/// Features of a partition that the random configurations must exercise.
#[derive(Default, Debug)]
struct Seen {
    split: usize,
    empty: usize,
    on_boundary: usize,
    outside: usize,
}

fn note(p: &Partition, seen: &mut Seen) {
    let loops = p.loops(&Kernel::new());
    let pieces = p.cell_pieces(&loops);
    seen.split += pieces.iter().filter(|&&n| n >= 2).count();
    seen.empty += (0..pieces.len())
        .filter(|&i| pieces[i] == 0 && p.curve_of_agent()[i].is_some())
        .count();
    seen.on_boundary += p
        .arrangement()
        .edges()
        .iter()
        .zip(p.sides())
        .filter(|(e, s)| e.placement() == Placement::Boundary && matches!(s[0], Label::Cell(_)))
        .count();
    seen.outside += p
        .arrangement()
        .edges()
        .iter()
        .filter(|e| e.placement() == Placement::Outside)
        .count();
}

#[test]
fn gradient_matches_finite_differences_on_random_configurations() {
    let mut seen = Seen::default();
    let cases = 1500;
    for seed in 0..cases {
        let mut rng = Rng::new(seed + 7);
        let n = 1 + (rng.next_f64() * 8.0) as usize;
        let s = random_swarm(seed, n);
        let p = Partition::new(&s, &Kernel::new());
        note(&p, &mut seen);
        let g = gradient(&p, &s);
        // One agent per configuration, all six states (all agents on every tenth).
        let agents: Vec<usize> = if seed % 10 == 0 {
            (0..n).collect()
        } else {
            vec![(rng.next_f64() * n as f64) as usize]
        };
        for i in agents {
            for k in 0..6 {
                let f = along(&s, i, k);
                let num = richardson(&f, 1e-3, 0);
                assert_matches(
                    g[i].value[k],
                    num.value,
                    &format!("seed {seed}, agent {i}, state {k}"),
                );
            }
        }
    }
    assert!(
        seen.split >= 10 && seen.empty >= 10 && seen.on_boundary >= 100 && seen.outside >= 100,
        "{seen:?}"
    );
}

#[test]
fn gradient_near_tangency() {
    for (seed, gap) in [1e-2, -1e-2, 1e-3, -1e-3, 1e-4, -1e-4].iter().enumerate() {
        let s = near_tangent_swarm(seed as u64, *gap, 2);
        let p = Partition::new(&s, &Kernel::new());
        let g = gradient(&p, &s);
        for i in 0..2 {
            for k in 0..6 {
                let num = richardson(&along(&s, i, k), 1e-3 * gap.abs().min(1e-3) * 1e3, 0);
                assert_matches(
                    g[i].value[k],
                    num.value,
                    &format!("gap {gap}, agent {i}, state {k}"),
                );
            }
        }
    }
}

/// Two agents with the same quality limits and states (up to position) tie exactly.
fn tied_swarm() -> Swarm {
    let limits = paper_limits(0.05);
    let a = AgentState {
        x: 1.2,
        y: 1.0,
        z: 0.9,
        theta: 0.3,
        h: 0.2,
        delta: 0.4,
    };
    let b = AgentState {
        x: 1.55,
        y: 1.2,
        theta: -1.1,
        ..a
    };
    let c = AgentState {
        x: 2.0,
        y: 0.9,
        z: 1.1,
        theta: 2.0,
        h: -0.1,
        delta: 0.35,
    };
    let agents = [a, b, c].map(|state| Agent { state, limits }).to_vec();
    Swarm::new(paper_region(), agents, CameraMode::Ptz)
}

#[test]
fn one_sided_derivatives_at_ties() {
    let s = tied_swarm();
    let p = Partition::new(&s, &Kernel::new());
    assert!(
        !p.common().is_empty() && p.common_area()[0] > 0.01,
        "the two agents tie over a common region"
    );
    let g = gradient(&p, &s);
    for i in 0..2 {
        assert!(!g[i].differentiable());
        for k in 0..6 {
            let f = along(&s, i, k);
            let fwd = richardson(&f, 1e-3, 1);
            let bwd = richardson(&f, 1e-3, -1);
            assert_matches(
                g[i].right[k],
                fwd.value,
                &format!("right, agent {i}, state {k}"),
            );
            assert_matches(
                g[i].left[k],
                bwd.value,
                &format!("left, agent {i}, state {k}"),
            );
            // Only the quality-carrying states have a kink.
            assert_eq!(
                g[i].right[k] != g[i].left[k],
                [2, 4, 5].contains(&k),
                "state {k}"
            );
        }
    }
    // The agent outside the tie is differentiable and matches central differences.
    assert!(g[2].differentiable());
    // And check_gradient reports both sides and passes.
    assert!(check_gradient(&s, REL, ABS).iter().all(|c| c.ok));
}

#[test]
fn gradient_with_a_gaussian_mixture_density() {
    let mut s = random_swarm(42, 5);
    s.density = Arc::new(GaussianMixture {
        base: 0.2,
        bumps: vec![
            GaussianBump {
                weight: 1.5,
                mean: [1.0, 1.0],
                sigma: [0.4, 0.3],
            },
            GaussianBump {
                weight: 0.8,
                mean: [2.2, 1.5],
                sigma: [0.3, 0.5],
            },
        ],
    });
    let checks = check_gradient(&s, REL, ABS);
    assert!(
        checks.iter().all(|c| c.ok),
        "{:?}",
        checks.iter().find(|c| !c.ok)
    );
}

#[test]
fn gradient_for_downward_cameras() {
    let mut s = random_swarm(9, 6);
    s.camera = CameraMode::Downward;
    for a in s.agents.iter_mut() {
        a.state.h = 0.0;
    }
    assert!(
        check_gradient(&s, REL, ABS)
            .iter()
            .filter(|c| ["x", "y", "z"].contains(&c.state))
            .all(|c| c.ok)
    );
}

#[test]
fn distributed_equals_centralized() {
    let k = Kernel::new();
    for seed in 0..60 {
        let s = random_swarm(1000 + seed, 3 + (seed as usize % 7));
        let p = Partition::new(&s, &k);
        let central = gradient(&p, &s);
        let views = local_views(&s, &k);
        let share_sum: f64 = (0..s.agents.len())
            .map(|i| local_view(&s, i, &k).share)
            .sum();
        assert!((share_sum - p.objective()).abs() <= 1e-12 * p.objective().max(1.0));
        for i in 0..s.agents.len() {
            let local = local_view(&s, i, &k);
            assert_eq!(
                local, views[i],
                "one agent's view and all views at once agree"
            );
            assert!((local.cell_area - p.cell_area()[i]).abs() <= 1e-12);
            for c in 0..6 {
                let (a, b) = (local.gradient.value[c], central[i].value[c]);
                assert!(
                    (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1.0),
                    "seed {seed} agent {i} state {c}"
                );
            }
        }
    }
}

/// The paper's theorem weighs the arcs of ∂W_i bordering O by f_i and those bordering another
/// cell W_j by f_i − f_j, and drops everything else: an arc of ∂C_i bordering a common region
/// of two other agents is missing, though it moves with agent i.
#[test]
fn paper_formula_misses_arcs_bordering_common_regions() {
    let s = common_region_swarm();
    let p = Partition::new(&s, &Kernel::new());
    assert_eq!(p.common().len(), 1, "j and k tie");
    let num = richardson(&along(&s, 0, 0), 1e-3, 0).value;
    assert_matches(gradient(&p, &s)[0].value[0], num, "ptzcov's ∂H/∂x");
    // The printed law (tests/law.rs: exactly these arcs' flux is what it drops).
    let paper = paper_gradient(&p, &s)[0].value[0];
    assert!(
        (paper - num).abs() > 1e-3 * num.abs().max(1e-3),
        "the paper's formula would match: {paper} vs {num}"
    );
}

/// NOTES.md: the guaranteed semi-axes are a − r and b − r, so ∂(a − r)/∂z = a/z. Using
/// (a − r)/z, as scaling the guaranteed ellipse would suggest, disagrees with the differences.
#[test]
fn guaranteed_axes_derivative_is_a_over_z() {
    let limits = paper_limits(0.1);
    let state = AgentState {
        x: 1.3,
        y: 1.1,
        z: 1.0,
        theta: 0.4,
        h: 0.3,
        delta: 0.4,
    };
    let s = Swarm::new(
        paper_region(),
        vec![Agent { state, limits }],
        CameraMode::Ptz,
    );
    let p = Partition::new(&s, &Kernel::new());
    let arr = &p.arrangement();
    let Curve::Ellipse(e) = arr.curves()[0].curve() else {
        unreachable!()
    };
    let right = BoundaryVelocity::of(&state, limits.r);
    let mut wrong = right;
    let f = s.agents[0].footprint();
    let shrink = [(f.a - limits.r) / f.a, (f.b - limits.r) / f.b];
    for row in 0..2 {
        for col in 0..2 {
            wrong.matrix[2][row][col] *= shrink[col];
        }
    }
    let tau = 2.0 * std::f64::consts::PI;
    let fz = s.quality_gradient(0)[0];
    let with = |v: &BoundaryVelocity| {
        p.quality()[0] * arc_flux(&e, v, &ArcSpan::new(0.0, tau))[2] + fz * p.cell_area()[0]
    };
    let num = richardson(&along(&s, 0, 2), 1e-3, 0).value;
    assert_matches(with(&right), num, "a/z");
    assert!((with(&wrong) - num).abs() > 1e-3, "(a − r)/z would match");
}

/// Regression: an agent with an empty guaranteed region before others shifted the mapping from
/// agents to arrangement curves, giving later agents a zero gradient (found by seed 689).
#[test]
fn empty_region_does_not_shift_later_agents() {
    let mut s = random_swarm(5, 4);
    s.agents[0].limits.r = 10.0; // r ≥ min(a, b): empty
    assert!(s.agents[0].guaranteed_ellipse().is_none());
    let p = Partition::new(&s, &Kernel::new());
    let g = gradient(&p, &s);
    assert_eq!(g[0].value, [0.0; 6]);
    for i in 1..4 {
        let num = richardson(&along(&s, i, 2), 1e-3, 0).value;
        assert_matches(g[i].value[2], num, &format!("agent {i}"));
        assert!(num.abs() > 1e-6);
    }
}

/// A one-sided derivative (side ±1) by differences at h₀·2⁻ᵐ, twice Richardson-extrapolated
/// (error O(h³)), the value whose successor agrees with it best.
fn one_sided(f: &dyn Fn(f64) -> f64, h0: f64, side: f64) -> f64 {
    let f0 = f(0.0);
    let d: Vec<f64> = (0..9)
        .map(|m| {
            let h = h0 / f64::powi(2.0, m);
            side * (f(side * h) - f0) / h
        })
        .collect();
    let r1: Vec<f64> = d.windows(2).map(|w| 2.0 * w[1] - w[0]).collect();
    let r2: Vec<f64> = r1.windows(2).map(|w| (4.0 * w[1] - w[0]) / 3.0).collect();
    let k = (0..r2.len() - 1)
        .min_by(|&a, &b| {
            (r2[a + 1] - r2[a])
                .abs()
                .total_cmp(&(r2[b + 1] - r2[b]).abs())
        })
        .expect("several steps");
    r2[k + 1]
}

/// Which degenerate situation a configuration is built around.
#[derive(Debug, Clone, Copy)]
enum Degenerate {
    /// Agent i is an exact copy of another agent (identical footprints, tied qualities).
    Duplicate,
    /// Agent i's r equals its minor semi-axis: its region is a segment about to appear.
    Threshold,
    /// A narrow Gaussian bump (σ from 10⁻³ across) sits on agent i's guaranteed boundary.
    Narrow,
}

/// A random configuration of 2–6 agents around `kind`, and the agent it concerns.
fn degenerate_swarm(seed: u64, kind: Degenerate) -> (Swarm, usize) {
    let mut rng = Rng::new(seed);
    let n = 2 + (rng.next_f64() * 5.0) as usize;
    let mut s = random_swarm(seed ^ 0x5eed, n);
    let i = (rng.next_f64() * n as f64) as usize % n;
    match kind {
        Degenerate::Duplicate => {
            let j = (i + 1 + (rng.next_f64() * (n - 1) as f64) as usize) % n;
            s.agents[i] = s.agents[j];
        }
        Degenerate::Threshold => {
            // A tilt that makes the footprint elongated, so the segment is not vanishingly
            // short (a − b → 0 leaves differences nothing to resolve).
            let tilt = rng.range(0.3, 0.6);
            s.agents[i].state.h = if rng.next_f64() < 0.5 { tilt } else { -tilt };
            let f = s.agents[i].footprint();
            s.agents[i].limits.r = f.a.min(f.b);
        }
        Degenerate::Narrow => {
            let e = s.agents[i].guaranteed_ellipse().expect("a region");
            let narrow = rng.range(1e-3, 1e-2);
            let wide = rng.range(1e-3, 1.0);
            let sigma = if rng.next_f64() < 0.5 {
                [narrow, wide]
            } else {
                [wide, narrow]
            };
            s.density = Arc::new(GaussianMixture {
                base: 0.2,
                bumps: vec![GaussianBump {
                    weight: 1.5,
                    mean: e.point(rng.range(0.0, 2.0 * std::f64::consts::PI)),
                    sigma,
                }],
            });
        }
    }
    (s, i)
}

/// The degenerate situations are sampled, not only pinned (tests/regressions/numerics.rs has the
/// reproducers): 40 random configurations each of duplicated agents and of r at the threshold
/// (both one-sided derivatives of the agent concerned against forward and backward
/// differences), and of narrow bumps on an agent's boundary (its gradient against central
/// differences).
#[test]
fn gradient_matches_differences_in_degenerate_configurations() {
    for kind in [
        Degenerate::Duplicate,
        Degenerate::Threshold,
        Degenerate::Narrow,
    ] {
        let mut kinks = 0;
        for seed in 0..40 {
            let (s, i) = degenerate_swarm(seed + 31, kind);
            let g = gradient(&Partition::new(&s, &Kernel::new()), &s)[i];
            kinks += !g.differentiable() as usize;
            for k in 0..6 {
                let f = along(&s, i, k);
                let what = |side| format!("{kind:?} seed {seed}, agent {i}, state {k}, {side}");
                if let Degenerate::Narrow = kind {
                    let num = richardson(&f, 1e-4, 0);
                    assert_matches(g.value[k], num.value, &what("central"));
                } else {
                    assert_matches(g.right[k], one_sided(&f, 1e-3, 1.0), &what("right"));
                    assert_matches(g.left[k], one_sided(&f, 1e-3, -1.0), &what("left"));
                }
            }
        }
        // Most duplicates and thresholds do have kinks (not a duplicate pair or a threshold
        // segment outside Ω or under a better agent's region).
        if !matches!(kind, Degenerate::Narrow) {
            assert!(kinks >= 20, "{kind:?}: {kinks} kinks");
        }
    }
}
