//! The state constraints of eqs. (7)–(11): z and δ in their ranges, |h| < h_max (kept to
//! |h| ≤ (1 − 10⁻⁹)·h_max), q in the convex region Ω; θ is free. Two ways of keeping them: the
//! saturation of a finished step (fixed and monotone modes: clamp z, h, δ and project q onto Ω),
//! and the tangent cone of the projected flow (flow mode: a velocity that would leave the set
//! through an active constraint loses its outward part). proofs/flow.md says why the second keeps
//! the constraints.

use crate::coverage::{Agent, Region, Swarm};
use crate::kernel::orient2d;

/// The relative margin that keeps |h| strictly below h_max.
const H_MARGIN: f64 = 1e-9;

/// The closest point of convex Ω to `p` (p itself if inside), nudged so it is inside exactly.
pub fn project_to_region(region: &Region, p: [f64; 2]) -> [f64; 2] {
    if region.contains(p) {
        return p;
    }
    let v = region.vertices();
    let mut best = v[0];
    let mut best_d = f64::INFINITY;
    for i in 0..v.len() {
        let (a, b) = (v[i], v[(i + 1) % v.len()]);
        let ab = [b[0] - a[0], b[1] - a[1]];
        let t = (((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / (ab[0] * ab[0] + ab[1] * ab[1]))
            .clamp(0.0, 1.0);
        let q = [a[0] + t * ab[0], a[1] + t * ab[1]];
        let d = (q[0] - p[0]).hypot(q[1] - p[1]);
        if d < best_d {
            (best, best_d) = (q, d);
        }
    }
    // Rounding may leave the foot a hair outside: pull it toward the centroid until inside.
    let n = v.len() as f64;
    let centre = [
        v.iter().map(|x| x[0]).sum::<f64>() / n,
        v.iter().map(|x| x[1]).sum::<f64>() / n,
    ];
    let mut w = 1e-12;
    let mut q = best;
    while !region.contains(q) {
        q = [
            best[0] + w * (centre[0] - best[0]),
            best[1] + w * (centre[1] - best[1]),
        ];
        w *= 2.0;
    }
    q
}

/// The range `[low, high]` that state component `k` (2 = z, 4 = h, 5 = δ) is kept in.
pub(crate) fn range(a: &Agent, k: usize) -> [f64; 2] {
    let l = &a.limits;
    match k {
        2 => [l.z_min, l.z_max],
        4 => {
            let h = l.h_max * (1.0 - H_MARGIN);
            [-h, h]
        }
        5 => [l.delta_min, l.delta_max],
        _ => [f64::NEG_INFINITY, f64::INFINITY],
    }
}

/// The state components with a range: z, h and δ.
pub(crate) const BOXED: [usize; 3] = [2, 4, 5];

/// The state `x` of one agent with the constraints kept: z, h and δ clamped to their ranges, q
/// projected onto Ω.
pub(crate) fn saturate(region: &Region, a: &Agent, mut x: [f64; 6]) -> [f64; 6] {
    let q = project_to_region(region, [x[0], x[1]]);
    (x[0], x[1]) = (q[0], q[1]);
    for k in BOXED {
        let [lo, hi] = range(a, k);
        x[k] = x[k].clamp(lo, hi);
    }
    x
}

/// One agent's state after moving with velocity `v` for `alpha`, saturated ([`saturate`]).
pub(crate) fn advance_agent(region: &Region, a: &Agent, v: &[f64; 6], alpha: f64) -> [f64; 6] {
    let s = a.state.to_array();
    saturate(region, a, std::array::from_fn(|k| s[k] + alpha * v[k]))
}

/// The velocity the constraints let through: each input `u` as it is where a step of `dt` keeps
/// the state within its limits (q in Ω, z and δ in range, |h| inside its margin), else the
/// constrained displacement of that step over `dt` (0 for a state pressed against its limit).
/// It does not depend on whether `dt·u` changes the state in floating point, so a tiny step
/// never looks like convergence.
pub fn effective_velocity(swarm: &Swarm, u: &[[f64; 6]], dt: f64) -> Vec<[f64; 6]> {
    swarm
        .agents
        .iter()
        .zip(u)
        .map(|(a, v)| {
            let s = a.state.to_array();
            let moved = advance_agent(&swarm.region, a, v, dt);
            let free: [f64; 6] = std::array::from_fn(|k| s[k] + dt * v[k]);
            let q_free = moved[0] == free[0] && moved[1] == free[1];
            std::array::from_fn(|k| {
                let unconstrained = if k < 2 { q_free } else { moved[k] == free[k] };
                if unconstrained {
                    v[k]
                } else {
                    (moved[k] - s[k]) / dt
                }
            })
        })
        .collect()
}

/// A constraint of one agent that the flow can press against.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Limit {
    /// Component `k` (2 = z, 4 = h, 5 = δ) at the low end of its range.
    Low(usize),
    /// Component `k` at the high end of its range.
    High(usize),
    /// q on edge `e` of Ω (from vertex e to vertex e + 1).
    Edge(usize),
}

/// An active constraint: agent and limit.
pub type Active = (usize, Limit);

/// The geometry of the constraint set: Ω's vertices and the outward unit normals of its edges.
#[derive(Debug, Clone)]
pub(crate) struct Constraints {
    vertices: Vec<[f64; 2]>,
    normals: Vec<[f64; 2]>,
}

impl Constraints {
    pub(crate) fn new(region: &Region) -> Self {
        let v = region.vertices().to_vec();
        let normals = (0..v.len())
            .map(|i| {
                let (a, b) = (v[i], v[(i + 1) % v.len()]);
                let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                let len = dx.hypot(dy);
                // Counter-clockwise: Ω lies to the left, the outward normal to the right.
                [dy / len, -dx / len]
            })
            .collect();
        Constraints {
            vertices: v,
            normals,
        }
    }

    /// Whether q lies strictly outside the line of edge `e` (exactly, by `orient2d`).
    pub(crate) fn beyond_edge(&self, e: usize, q: [f64; 2]) -> bool {
        let n = self.vertices.len();
        orient2d(self.vertices[e], self.vertices[(e + 1) % n], q).is_none_or(|o| o.is_lt())
    }

    /// Whether q lies exactly on the line of edge `e`.
    pub(crate) fn on_edge(&self, e: usize, q: [f64; 2]) -> bool {
        let n = self.vertices.len();
        orient2d(self.vertices[e], self.vertices[(e + 1) % n], q).is_some_and(|o| o.is_eq())
    }

    /// The number of edges of Ω.
    pub(crate) fn edge_count(&self) -> usize {
        self.normals.len()
    }

    /// The constraints of agent `a` (agent number `i`) that state `x` violates: a component past
    /// its range, q past an edge's line.
    pub(crate) fn violated(&self, i: usize, a: &Agent, x: &[f64]) -> Vec<Active> {
        let mut out = Vec::new();
        for k in BOXED {
            let [lo, hi] = range(a, k);
            if x[k] < lo {
                out.push((i, Limit::Low(k)));
            } else if x[k] > hi {
                out.push((i, Limit::High(k)));
            }
        }
        for e in 0..self.normals.len() {
            if self.beyond_edge(e, [x[0], x[1]]) {
                out.push((i, Limit::Edge(e)));
            }
        }
        out
    }

    /// The outward direction of `limit` in the agent's six components.
    fn outward(&self, limit: Limit) -> [f64; 6] {
        let mut d = [0.0; 6];
        match limit {
            Limit::Low(k) => d[k] = -1.0,
            Limit::High(k) => d[k] = 1.0,
            Limit::Edge(e) => (d[0], d[1]) = (self.normals[e][0], self.normals[e][1]),
        }
        d
    }

    /// Projects one agent's velocity `v` onto the tangent cone of its active limits `active`
    /// (the set {d : n·d ≤ 0 for every active outward normal n}), and says for each limit
    /// whether it binds (the projection removed motion through it). The limits act on disjoint
    /// components except the edges, which share q; at most two edges meet (a vertex of Ω).
    pub(crate) fn tangent(&self, v: [f64; 6], active: &[Limit]) -> ([f64; 6], Vec<bool>) {
        let mut d = v;
        let mut binding = vec![false; active.len()];
        let mut edges = Vec::new();
        for (j, &l) in active.iter().enumerate() {
            match l {
                Limit::Low(k) if d[k] < 0.0 => (d[k], binding[j]) = (0.0, true),
                Limit::High(k) if d[k] > 0.0 => (d[k], binding[j]) = (0.0, true),
                Limit::Edge(_) => edges.push(j),
                _ => {}
            }
        }
        if edges.is_empty() {
            return (d, binding);
        }
        // The projection of q's velocity onto the cone: the nearest feasible candidate among
        // v itself, its projection onto each active edge's line, and 0.
        let p = [v[0], v[1]];
        let normal = |j: usize| {
            let o = self.outward(active[j]);
            [o[0], o[1]]
        };
        let dot = |a: [f64; 2], b: [f64; 2]| a[0] * b[0] + a[1] * b[1];
        let feasible = |c: [f64; 2]| edges.iter().all(|&j| dot(normal(j), c) <= 0.0);
        let mut best: ([f64; 2], Vec<usize>) = ([0.0, 0.0], edges.clone());
        let mut best_d = dot(p, p);
        if feasible(p) {
            best = (p, Vec::new());
            best_d = 0.0;
        }
        for &j in &edges {
            let n = normal(j);
            let c = [p[0] - dot(p, n) * n[0], p[1] - dot(p, n) * n[1]];
            let gap = [p[0] - c[0], p[1] - c[1]];
            if dot(p, n) > 0.0 && feasible(c) && dot(gap, gap) < best_d {
                best_d = dot(gap, gap);
                best = (c, vec![j]);
            }
        }
        (d[0], d[1]) = (best.0[0], best.0[1]);
        for j in best.1 {
            binding[j] = true;
        }
        (d, binding)
    }
}
