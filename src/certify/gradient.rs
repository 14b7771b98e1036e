//! Enclosures of ∂H/∂X_i (right and left derivatives) for a constant density: the closed-form
//! flux of [`crate::coverage::gradient()`] on every sub-arc, evaluated in interval arithmetic on
//! the enclosed end points, with the boundary Jacobians of eqs. (23)–(27) enclosed at the given
//! state (rigorous tan, sin, cos) and the qualities' derivatives enclosed
//! (proofs/enclosures.md §6).

use super::areas::{Areas, EdgeEnds};
use super::elementary::{sin_cos, tan};
use super::interval::{Arith, pair};
use crate::arrangement::Placement;
use crate::coverage::gradient::AppearingSegment;
use crate::coverage::{AgentLimits, AgentState, Partition, Swarm};
use crate::kernel::Curve;

/// One agent's one-sided derivatives, in the order `[x, y, z, θ, h, δ]`.
#[derive(Debug, Clone)]
pub struct GradientEnclosure<A> {
    /// Right derivatives.
    pub right: [A; 6],
    /// Left derivatives.
    pub left: [A; 6],
}

/// The boundary flux ∫(∂q/∂X_k × q′)dφ of each derivative k in `[x, y, z, θ, h, δ]` order,
/// given the (gain-weighted) arc integrals `i` = (∫cos, ∫sin, ∫cos², ∫cos·sin, ∫sin²). With
/// the boundary velocity ∂q(φ)/∂X_k = o_k + A_k·u(φ) of [`crate::coverage::BoundaryVelocity::of`]
/// (the real-number formulas at the exact state) and J = JMR of the agent's ellipse matrix `m`,
/// the flux is w_k·(i₀, i₁) + K_k : (i₂, i₃, i₄) with [w_k, K_k] = [o_kᵀJ, A_kᵀJ] of `Flux::of` in
/// [`crate::coverage::gradient`]. The velocities have the form o_k = dm_k·ω,
/// A_k = [da_k·ω | db_k·ω⊥] for z, h, δ (ω = (cos θ, sin θ), ω⊥ = (−sin θ, cos θ)),
/// o_θ = z·t̄·ω⊥, A_θ = [g_a·ω⊥ | −g_b·ω] and unit offsets for x and y, so ωᵀJ and ω⊥ᵀJ and
/// their dot products with (i₀, i₁) are formed once, and K_k : (i₂, i₃, i₄) from K_k's entries
/// (exact regroupings).
fn fluxes<A: Arith>(s: &AgentState, r: f64, m: &[[f64; 2]; 2], i: &[A; 5]) -> [A; 6] {
    let (h, d) = (A::exact(s.h), A::exact(s.delta));
    let one = A::exact(1.0);
    // tan(h ± δ) = (tan h ± tan δ)/(1 ∓ tan h·tan δ), exact wherever cos h, cos δ and
    // cos(h ± δ) are not 0 (elsewhere a denominator's enclosure holds 0: the whole line).
    let tan_d = tan(&d);
    let tan_h = tan(&h);
    let p = tan_h.mul(&tan_d);
    let tp = tan_h.add(&tan_d).div(&one.sub(&p));
    let tm = tan_h.sub(&tan_d).div(&one.add(&p));
    let (sp, sm) = (one.add(&tp.square()), one.add(&tm.square()));
    let half_diff = tp.sub(&tm).scale(0.5);
    let half_sum = tp.add(&tm).scale(0.5);
    let dsec = sp.sub(&sm).scale(0.5);
    let ssec = sp.add(&sm).scale(0.5);
    let (sin, cos) = sin_cos(&A::exact(s.theta));
    let z = A::exact(s.z);
    let root = one.add(&half_sum.square()).sqrt();
    let ga = z.mul(&half_diff).sub(&A::exact(r));
    let tan_root = tan_d.mul(&root);
    let gb = z.mul(&tan_root).sub(&A::exact(r));
    let jmr = [[m[1][1], -m[1][0]], [-m[0][1], m[0][0]]].map(|r| r.map(A::exact));
    // ωᵀJ and ω⊥ᵀJ.
    let times_j = |v0: &A, v1: &A| pair(|j| v0.mul(&jmr[0][j]).add(&v1.mul(&jmr[1][j])));
    let (wj, pj) = (times_j(&cos, &sin), times_j(&sin.neg(), &cos));
    let dot = |v: &[A; 2]| v[0].mul(&i[0]).add(&v[1].mul(&i[1]));
    let (a_w, a_p) = (dot(&wj), dot(&pj));
    let unit = |k: usize| jmr[k][0].mul(&i[0]).add(&jmr[k][1].mul(&i[1]));
    // K : (i₂, i₃, i₄) for K = [a·v | b·v'] (rows a·v, b·v'): the coefficient of i₃,
    // a·v₁ + b·v'₀, is formed before its product (its parts can cancel).
    let k_terms = |a: &A, v: &[A; 2], b: &A, v2: &[A; 2]| {
        a.mul(&v[0])
            .mul(&i[2])
            .add(&a.mul(&v[1]).add(&b.mul(&v2[0])).mul(&i[3]))
            .add(&b.mul(&v2[1]).mul(&i[4]))
    };
    // o = dm·ω, A = [da·ω | db·ω⊥]: the flux is dm·(ωᵀJ·i₀₁) + K : i₂₃₄.
    let along = |dm: &A, da: &A, db: &A| dm.mul(&a_w).add(&k_terms(da, &wj, db, &pj));
    let theta = z
        .mul(&half_sum)
        .mul(&a_p)
        .add(&k_terms(&ga, &pj, &gb.neg(), &wj));
    // d/d(z, h, δ) of z·g(h, δ): g, z·∂_h g, z·∂_δ g for g = half_sum (dm), half_diff (da),
    // tan δ·root (db): ∂_h(tan δ·root) = tan δ·half_sum·ssec/root and
    // ∂_δ(tan δ·root) = (1 + tan² δ)·root + tan δ·half_sum·dsec/root.
    let lean = tan_d.mul(&half_sum).div(&root);
    let db_h = lean.mul(&ssec);
    let db_d = one.add(&tan_d.square()).mul(&root).add(&lean.mul(&dsec));
    [
        unit(0),
        unit(1),
        along(&half_sum, &half_diff, &tan_root),
        theta,
        z.mul(&along(&ssec, &dsec, &db_h)),
        z.mul(&along(&dsec, &ssec, &db_d)),
    ]
}

/// dp/dx of eq. (13), 4t(t² − 1)/w, enclosed (0 when x_max = x_min).
fn dp<A: Arith>(x: f64, x_min: f64, x_max: f64) -> A {
    if x_max == x_min {
        return A::exact(0.0);
    }
    let w = A::exact(x_max).sub(&A::exact(x_min));
    let t = A::exact(x).sub(&A::exact(x_min)).div(&w);
    t.scale(4.0).mul(&t.square().sub(&A::exact(1.0))).div(&w)
}

/// (∂f/∂z, ∂f/∂h, ∂f/∂δ) of the paper's quality, enclosed.
fn quality_gradient<A: Arith>(s: &AgentState, l: &AgentLimits) -> [A; 3] {
    let third = |v: A| v.div(&A::exact(3.0));
    [
        third(dp(s.z, l.z_min, l.z_max)),
        third(dp(s.h, 0.0, l.h_max)),
        third(dp(s.delta, l.delta_min, l.delta_max)),
    ]
}

/// max(x, 0).
fn pos<A: Arith>(x: &A) -> A {
    if x.lo() >= 0.0 {
        x.clone()
    } else if x.hi() <= 0.0 {
        A::exact(0.0)
    } else {
        A::between(0.0, x.hi())
    }
}

/// min(x, 0).
fn neg_part<A: Arith>(x: &A) -> A {
    pos(&x.neg()).neg()
}

/// max(q_i − m, 0) on sub-arc `ed` of agent i's curve, m the largest exact quality of the
/// owners of the curves strictly containing it (0 if none): how much i's quality gains across
/// it. The gradient reads a sub-arc only where this may be positive.
pub(crate) fn sub_arc_gain<A: Arith>(p: &Partition, q: &[A], i: usize, ed: usize) -> A {
    let arr = &p.arrangement;
    // m lies in [max(0, lo_j), max(0, hi_j)] over the owners j (each q_j in [lo_j, hi_j]).
    let (m_lo, m_hi) = arr
        .inside(ed)
        .iter()
        .flat_map(|&k| arr.curves[k as usize].owners.iter())
        .fold((0.0f64, 0.0f64), |(lo, hi), &j| {
            (lo.max(q[j].lo()), hi.max(q[j].hi()))
        });
    if q[i].hi() <= m_lo {
        // q_i ≤ m: no gain, exactly.
        return A::exact(0.0);
    }
    pos(&q[i].sub(&A::between(m_lo, m_hi)))
}

/// The enclosures of the gradient of every agent of `swarm` (constant density `rho`) from its
/// partition's end-point enclosures `ends`, area enclosures `areas` and quality enclosures `q`. `None` for an agent
/// whose derivative needs more than closed forms: identical footprints (the flux is split
/// where it changes sign) and a region appearing at r = minor
/// semi-axis (an integral along a segment).
pub fn gradients<A: Arith>(
    p: &Partition,
    swarm: &Swarm,
    ends: &[Option<EdgeEnds<A>>],
    areas: &Areas<A>,
    q: &[A],
    rho: f64,
) -> Vec<Option<GradientEnclosure<A>>> {
    let arr = &p.arrangement;
    let zero = A::exact(0.0);
    let rho = A::exact(rho);
    (0..swarm.agents.len())
        .map(|i| {
            let agent = &swarm.agents[i];
            let mut right: [A; 6] = std::array::from_fn(|_| zero.clone());
            let mut left = right.clone();
            let Some(c) = p.curve_of_agent[i] else {
                return AppearingSegment::of(swarm, i)
                    .is_none()
                    .then_some(GradientEnclosure { right, left });
            };
            let Curve::Ellipse(e) = arr.curves[c].curve else {
                unreachable!("agents own ellipses")
            };
            if arr.curves[c].owners.len() > 1 {
                return None;
            }
            // The flux is linear in the arc integrals I = (∫cos, ∫sin, ∫cos², ∫cos·sin, ∫sin²):
            // Σ_e g_e·(F_k·I_e) = F_k·(Σ_e g_e·I_e), so the gain-weighted integrals are summed
            // over the sub-arcs first and met with each derivative's coefficients once (not at
            // all when no sub-arc has a gain: the flux is 0).
            let mut sum: [A; 5] = std::array::from_fn(|_| zero.clone());
            let mut gained = false;
            for &ed in &arr.curves[c].edges {
                if arr.edges[ed].placement != Placement::Inside {
                    continue;
                }
                let gain = sub_arc_gain(p, q, i, ed);
                if gain.hi() <= 0.0 {
                    continue;
                }
                let Some(EdgeEnds::Arc { phi, u }) = &ends[ed] else {
                    unreachable!("a read sub-arc of an ellipse has its ends")
                };
                let ([c1, s1], [c2, s2]) = (&u[0], &u[1]);
                let d = phi[1].sub(&phi[0]);
                let d2 = s2.mul(c2).sub(&s1.mul(c1)).scale(2.0);
                let integrals = [
                    s2.sub(s1),
                    c1.sub(c2),
                    d.scale(0.5).add(&d2.scale(0.25)),
                    s2.square().sub(&s1.square()).scale(0.5),
                    d.scale(0.5).sub(&d2.scale(0.25)),
                ];
                gained = true;
                for (t, x) in sum.iter_mut().zip(&integrals) {
                    *t = t.add(&gain.mul(x));
                }
            }
            if gained {
                let flux = fluxes(&agent.state, agent.limits.r, &e.matrix(), &sum);
                for (k, f) in flux.iter().enumerate() {
                    let v = rho.mul(f);
                    right[k] = right[k].add(&v);
                    left[k] = left[k].add(&v);
                }
            }
            let df = quality_gradient::<A>(&agent.state, &agent.limits);
            let mass = |a: &A| a.mul(&rho);
            let cell = mass(&areas.cells[i]);
            let tied = p
                .common
                .iter()
                .enumerate()
                .filter(|(_, c)| c.agents.contains(&i))
                .fold(zero.clone(), |s, (k, _)| s.add(&mass(&areas.commons[k])));
            for (k, g) in [(2usize, &df[0]), (4, &df[1]), (5, &df[2])] {
                let base = g.mul(&cell);
                right[k] = right[k].add(&base).add(&pos(g).mul(&tied));
                left[k] = left[k].add(&base).add(&neg_part(g).mul(&tied));
            }
            Some(GradientEnclosure { right, left })
        })
        .collect()
}
