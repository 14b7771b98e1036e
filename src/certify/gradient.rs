//! Enclosures of ∂H/∂X_i (right and left derivatives) for a constant density: the closed-form
//! flux of [`crate::coverage::gradient()`] on every sub-arc, evaluated in interval arithmetic on
//! the enclosed end points, with the boundary Jacobians of eqs. (23)–(27) enclosed at the given
//! state (rigorous tan, sin, cos) and the qualities' derivatives enclosed
//! (proofs/enclosures.md §6).

use super::areas::{Areas, EdgeEnds};
use super::elementary::{sin_cos, tan};
use super::interval::Arith;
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

/// The flux coefficients of each derivative k in `[x, y, z, θ, h, δ]` order: with the boundary
/// velocity ∂q(φ)/∂X_k = o_k + A_k·u(φ) of [`crate::coverage::BoundaryVelocity::of`] (the
/// real-number formulas at the exact state) and J = JMR of the agent's ellipse matrix `m`,
/// [w_k, K_k] = [o_kᵀJ, A_kᵀJ] of `Flux::of` in [`crate::coverage::gradient`], returned as
/// (w_k0, w_k1, K_k00, K_k01 + K_k10, K_k11), the factors of (∫cos, ∫sin, ∫cos², ∫cos·sin,
/// ∫sin²). The velocities have the form o_k = dm_k·ω, A_k = [da_k·ω | db_k·ω⊥] for z, h, δ
/// (ω = (cos θ, sin θ), ω⊥ = (−sin θ, cos θ)), o_θ = z·t̄·ω⊥, A_θ = [g_a·ω⊥ | −g_b·ω] and unit
/// offsets for x and y, so ωᵀJ and ω⊥ᵀJ are formed once (an exact regrouping).
fn flux_coefficients<A: Arith>(s: &AgentState, r: f64, m: &[[f64; 2]; 2]) -> [[A; 5]; 6] {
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
    let w = [cos.clone(), sin.clone()];
    let wp = [sin.neg(), cos];
    let z = A::exact(s.z);
    let root = one.add(&half_sum.square()).sqrt();
    let ga = z.mul(&half_diff).sub(&A::exact(r));
    let gb = z.mul(&tan_d).mul(&root).sub(&A::exact(r));
    let jmr = [[m[1][1], -m[1][0]], [-m[0][1], m[0][0]]].map(|r| r.map(A::exact));
    // ωᵀJ and ω⊥ᵀJ.
    let times_j = |v: &[A; 2]| [0, 1].map(|j| v[0].mul(&jmr[0][j]).add(&v[1].mul(&jmr[1][j])));
    let (wj, pj) = (times_j(&w), times_j(&wp));
    let zero = A::exact(0.0);
    let unit = |k: usize| {
        let o = zero.clone();
        [
            jmr[k][0].clone(),
            jmr[k][1].clone(),
            o.clone(),
            o.clone(),
            o,
        ]
    };
    // o = dm·ω, A = [da·ω | db·ω⊥]: w = dm·ωᵀJ, K = [da·ωᵀJ; db·ω⊥ᵀJ] (rows).
    let along = |dm: A, da: A, db: A| {
        [
            dm.mul(&wj[0]),
            dm.mul(&wj[1]),
            da.mul(&wj[0]),
            da.mul(&wj[1]).add(&db.mul(&pj[0])),
            db.mul(&pj[1]),
        ]
    };
    let off = z.mul(&half_sum);
    let theta = [
        off.mul(&pj[0]),
        off.mul(&pj[1]),
        ga.mul(&pj[0]),
        ga.mul(&pj[1]).sub(&gb.mul(&wj[0])),
        gb.mul(&wj[1]).neg(),
    ];
    // d/d(z, h, δ) of z·g(h, δ): g, z·∂_h g, z·∂_δ g for g = half_sum (dm), half_diff (da),
    // tan δ·root (db).
    let db_h = z.mul(&tan_d).mul(&half_sum).mul(&ssec).div(&root);
    let db_d = z.mul(
        &one.add(&tan_d.square())
            .mul(&root)
            .add(&tan_d.mul(&half_sum).mul(&dsec).div(&root)),
    );
    [
        unit(0),
        unit(1),
        along(half_sum.clone(), half_diff.clone(), tan_d.mul(&root)),
        theta,
        along(z.mul(&ssec), z.mul(&dsec), db_h),
        along(z.mul(&dsec), z.mul(&ssec), db_d),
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
    let m_out = arr
        .inside(ed)
        .iter()
        .flat_map(|&k| arr.curves[k as usize].owners.iter())
        .fold(A::exact(0.0), |m, &j| m.max(&q[j]));
    pos(&q[i].sub(&m_out))
}

/// The enclosures of the gradient of every agent of `swarm` (constant density `rho`) from its
/// partition's end-point enclosures `ends`, area enclosures `areas` and quality enclosures `q`. `None` for an agent
/// whose derivative needs more than closed forms: identical footprints (the flux is split
/// where it changes sign) and a region appearing at r = minor
/// semi-axis (an integral along a segment).
pub fn gradients<A: Arith>(
    p: &Partition,
    swarm: &Swarm,
    ends: &[EdgeEnds<A>],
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
            let coefficients = flux_coefficients::<A>(&agent.state, agent.limits.r, &e.matrix());
            // The flux is linear in the arc integrals I = (∫cos, ∫sin, ∫cos², ∫cos·sin, ∫sin²):
            // Σ_e g_e·(F_k·I_e) = F_k·(Σ_e g_e·I_e), so the gain-weighted integrals are summed
            // over the sub-arcs first and met with each derivative's coefficients once.
            let mut sum: [A; 5] = std::array::from_fn(|_| zero.clone());
            for &ed in &arr.curves[c].edges {
                if arr.edges[ed].placement != Placement::Inside {
                    continue;
                }
                let gain = sub_arc_gain(p, q, i, ed);
                if gain.hi() <= 0.0 {
                    continue;
                }
                let EdgeEnds::Arc { phi, u } = &ends[ed] else {
                    unreachable!("an ellipse's sub-arc")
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
                for (t, x) in sum.iter_mut().zip(&integrals) {
                    *t = t.add(&gain.mul(x));
                }
            }
            for (k, c) in coefficients.iter().enumerate() {
                let flux = c
                    .iter()
                    .zip(&sum)
                    .fold(zero.clone(), |f, (a, x)| f.add(&a.mul(x)));
                let v = rho.mul(&flux);
                right[k] = right[k].add(&v);
                left[k] = left[k].add(&v);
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
