//! The gradient of H (the paper's theorem, eqs. 18–22, corrected where the finite differences
//! say so; see proofs/gradient.md): for each agent and state, the boundary integral of the
//! normal velocity of its guaranteed ellipse weighted by the quality it adds there, plus the
//! quality derivative times the mass of its cell. At exact ties of quality H is only
//! directionally differentiable; both one-sided derivatives are returned.

use super::camera::BoundaryVelocity;
use super::density::Density;
use super::integrals::{ArcSpan, adaptive_gl};
use super::partition::Partition;
use super::swarm::Swarm;
use crate::arrangement::Placement;
use crate::kernel::{Curve, Ellipse};

/// ∂H/∂X_i for one agent, in the order `[x, y, z, θ, h, δ]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AgentGradient {
    /// The derivative used by the control law: equal to both one-sided derivatives where H is
    /// differentiable; at a kink, the one-sided derivative of steepest ascent (0 if neither
    /// direction ascends).
    pub value: [f64; 6],
    /// Right derivative: lim (H(X + ε e_k) − H(X))/ε, ε ↓ 0.
    pub right: [f64; 6],
    /// Left derivative: lim (H(X) − H(X − ε e_k))/ε, ε ↓ 0.
    pub left: [f64; 6],
}

impl AgentGradient {
    /// Whether H is differentiable in every state of this agent (the two sides agree).
    pub fn differentiable(&self) -> bool {
        self.right == self.left
    }
}

/// ∫ (V_k × q') dφ over φ₁ → φ₂ for all six states, in closed form: with q = c + M·u(φ) and
/// V_k = o_k + A_k·u(φ), V × q' = wᵀu + uᵀKu where w = (oᵀJMR)ᵀ and K = AᵀJMR (J the
/// cross-product form, R the quarter turn). (V × q') dφ is V·n ds for the outward normal n.
pub fn arc_flux(e: &Ellipse, v: &BoundaryVelocity, arc: &ArcSpan) -> [f64; 6] {
    let m = e.matrix();
    // JMR: J = [[0, 1], [−1, 0]], R = [[0, −1], [1, 0]]  ⇒  (JMR)_{ij} as below.
    let jmr = [[m[1][1], -m[1][0]], [-m[0][1], m[0][0]]];
    let ([c1, s1], [c2, s2]) = (arc.start_cs, arc.end_cs);
    let int_c = s2 - s1;
    let int_s = c1 - c2;
    // sin 2φ = 2 sin φ cos φ.
    let (d, d2) = (arc.end - arc.start, 2.0 * (s2 * c2 - s1 * c1));
    let int_cc = 0.5 * d + 0.25 * d2;
    let int_ss = 0.5 * d - 0.25 * d2;
    let int_cs = 0.5 * (s2 * s2 - s1 * s1);
    std::array::from_fn(|k| {
        let (o, a) = (v.offset[k], v.matrix[k]);
        let w = [
            o[0] * jmr[0][0] + o[1] * jmr[1][0],
            o[0] * jmr[0][1] + o[1] * jmr[1][1],
        ];
        // K = Aᵀ (JMR).
        let kk = |i: usize, j: usize| a[0][i] * jmr[0][j] + a[1][i] * jmr[1][j];
        w[0] * int_c
            + w[1] * int_s
            + kk(0, 0) * int_cc
            + (kk(0, 1) + kk(1, 0)) * int_cs
            + kk(1, 1) * int_ss
    })
}

/// The integrand V_k × q' at φ, for quadrature with a density.
fn flux_density(e: &Ellipse, v: &BoundaryVelocity, phi: f64, k: usize) -> f64 {
    let m = e.matrix();
    let (s, c) = phi.sin_cos();
    let dq = [-m[0][0] * s + m[0][1] * c, -m[1][0] * s + m[1][1] * c];
    let (o, a) = (v.offset[k], v.matrix[k]);
    let vel = [
        o[0] + a[0][0] * c + a[0][1] * s,
        o[1] + a[1][0] * c + a[1][1] * s,
    ];
    vel[0] * dq[1] - vel[1] * dq[0]
}

/// ∫ φ(q)·(V_k × q') dφ over φ₁ → φ₂ for all six states, by adaptive quadrature.
fn arc_flux_weighted(
    e: &Ellipse,
    v: &BoundaryVelocity,
    phi1: f64,
    phi2: f64,
    d: &dyn Density,
) -> [f64; 6] {
    let mut out = [0.0; 6];
    for (k, o) in out.iter_mut().enumerate() {
        let f = |phi: f64| d.value(e.point(phi)) * flux_density(e, v, phi, k);
        *o = adaptive_gl(
            &f,
            phi1,
            phi2,
            super::integrals::DENSITY_TOL * (phi2 - phi1).max(1e-300),
        );
    }
    out
}

/// The highest quality among the owners of `curves` (0 when empty).
fn top_quality(p: &Partition, curves: impl Iterator<Item = usize>) -> f64 {
    curves
        .flat_map(|c| p.arrangement.curves[c].owners.iter())
        .map(|&i| p.quality[i])
        .fold(0.0, f64::max)
}

/// The gradient of H for every agent of `swarm`, from its partition.
///
/// For agent i and each sub-arc of ∂C_i^gs inside Ω, the region swept when the arc moves
/// outward gains i: it adds Δ = max(f_i, m) − m where m is the best quality already there (0 in
/// the neutral region). Summed: ∂H/∂X_k = Σ_arcs Δ·∫ V_k·n φ ds + ∂f_i/∂X_k·∫_{W_i} φ, plus at
/// ties the common regions where i is among the best, on the side where f_i grows.
pub fn gradient(p: &Partition, swarm: &Swarm) -> Vec<AgentGradient> {
    let arr = &p.arrangement;
    let density = swarm.density.constant();
    // The partition's ellipses are in its local frame; the density is the user's.
    let local_density = p.frame.density(&*swarm.density);
    (0..swarm.agents.len())
        .map(|i| {
            let agent = &swarm.agents[i];
            let mut right = [0.0; 6];
            let mut left = [0.0; 6];
            if let Some(c) = p.curve_of_agent[i] {
                let Curve::Ellipse(e) = arr.curves[c].curve else {
                    unreachable!("agents own ellipses")
                };
                let vel = BoundaryVelocity::of(&agent.state, agent.limits.r);
                let owners = &arr.curves[c].owners;
                let fi = p.quality[i];
                for &ed in &arr.curves[c].edges {
                    let edge = &arr.edges[ed];
                    if edge.placement != Placement::Inside {
                        continue;
                    }
                    // Outward, the swept region is covered by `inside` ∪ {i}; inward (only for
                    // identical footprints) it stays covered by the other owners.
                    let m_out = top_quality(p, arr.inside(ed).iter().copied());
                    let others = owners
                        .iter()
                        .filter(|&&j| j != i)
                        .map(|&j| p.quality[j])
                        .fold(m_out, f64::max);
                    let d_out = (fi - m_out).max(0.0);
                    let d_in = (fi - others).max(0.0);
                    if d_out == 0.0 && d_in == 0.0 {
                        continue;
                    }
                    let flux = match density {
                        Some(rho) => arc_flux(&e, &vel, &edge.span()).map(|x| rho * x),
                        None => arc_flux_weighted(&e, &vel, edge.start, edge.end, &local_density),
                    };
                    if d_out == d_in {
                        for k in 0..6 {
                            right[k] += d_out * flux[k];
                            left[k] += d_out * flux[k];
                        }
                    } else {
                        let (pos, neg) =
                            split_flux(&e, &vel, edge.start, edge.end, &local_density, density);
                        for k in 0..6 {
                            right[k] += d_out * pos[k] + d_in * neg[k];
                            left[k] += d_in * pos[k] + d_out * neg[k];
                        }
                    }
                }
                // Area terms: ∂f_i/∂X_k times the mass of W_i, and of the common regions where i
                // ties at the top (gained when f_i grows, lost to the others when it shrinks).
                let df = swarm.quality_gradient(i);
                let tied: f64 = p
                    .common
                    .iter()
                    .zip(&p.common_mass)
                    .filter(|(c, _)| c.agents.contains(&i))
                    .map(|(_, m)| m)
                    .sum();
                for (k, g) in [(2usize, df[0]), (4, df[1]), (5, df[2])] {
                    right[k] += g * p.cell_mass[i] + g.max(0.0) * tied;
                    left[k] += g * p.cell_mass[i] + g.min(0.0) * tied;
                }
            }
            AgentGradient {
                value: steepest(&right, &left),
                right,
                left,
            }
        })
        .collect()
}

/// Component-wise steepest ascent between the two one-sided derivatives.
fn steepest(right: &[f64; 6], left: &[f64; 6]) -> [f64; 6] {
    std::array::from_fn(|k| {
        let (r, l) = (right[k], left[k]);
        if r == l || (r > 0.0 && r >= -l) {
            r
        } else if l < 0.0 {
            l
        } else {
            0.0
        }
    })
}

/// The positive and negative parts of the flux over φ₁ → φ₂, per state: the integrand's sign
/// changes are bracketed on a fine grid and refined by bisection.
fn split_flux(
    e: &Ellipse,
    v: &BoundaryVelocity,
    phi1: f64,
    phi2: f64,
    d: &dyn Density,
    rho: Option<f64>,
) -> ([f64; 6], [f64; 6]) {
    let mut pos = [0.0; 6];
    let mut neg = [0.0; 6];
    for k in 0..6 {
        let g = |phi: f64| flux_density(e, v, phi, k);
        let mut cuts = vec![phi1];
        let steps = 64;
        for s in 0..steps {
            let (a, b) = (
                phi1 + (phi2 - phi1) * s as f64 / steps as f64,
                phi1 + (phi2 - phi1) * (s + 1) as f64 / steps as f64,
            );
            if g(a) * g(b) < 0.0 {
                let (mut lo, mut hi) = (a, b);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if g(lo) * g(mid) <= 0.0 {
                        hi = mid
                    } else {
                        lo = mid
                    }
                }
                cuts.push(0.5 * (lo + hi));
            }
        }
        cuts.push(phi2);
        for w in cuts.windows(2) {
            let part = match rho {
                Some(r) => r * arc_flux(e, v, &ArcSpan::new(w[0], w[1]))[k],
                None => arc_flux_weighted(e, v, w[0], w[1], d)[k],
            };
            if g(0.5 * (w[0] + w[1])) >= 0.0 {
                pos[k] += part
            } else {
                neg[k] += part
            }
        }
    }
    (pos, neg)
}

/// The neighbours N_i (`eq:neighbors`, the remark after eq. 17): agents whose guaranteed regions meet agent i's.
pub fn neighbors(p: &Partition) -> Vec<Vec<usize>> {
    let arr = &p.arrangement;
    let n = p.quality.len();
    let mut out = vec![Vec::new(); n];
    for v in &arr.vertices {
        for c in &v.contacts {
            for &i in &arr.curves[c.a].owners {
                for &j in &arr.curves[c.b].owners {
                    out[i].push(j);
                    out[j].push(i);
                }
            }
        }
    }
    // Identical footprints, and one region inside another without contact.
    for curve in &arr.curves {
        for &i in &curve.owners {
            out[i].extend(curve.owners.iter().filter(|&&j| j != i));
        }
    }
    for (k, e) in arr.edges.iter().enumerate() {
        for &c in arr.inside(k) {
            for &i in &arr.curves[e.curve].owners {
                for &j in &arr.curves[c].owners {
                    out[i].push(j);
                    out[j].push(i);
                }
            }
        }
    }
    for o in out.iter_mut() {
        o.sort_unstable();
        o.dedup();
    }
    out
}
