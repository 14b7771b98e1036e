//! The gradient of H (the paper's theorem, eqs. 18–22, corrected where the finite differences
//! say so; see proofs/gradient.md): for each agent and state, the boundary integral of the
//! normal velocity of its guaranteed ellipse weighted by the quality it adds there, plus the
//! quality derivative times the mass of its cell. At exact ties of quality H is only
//! directionally differentiable; both one-sided derivatives are returned.

use super::camera::BoundaryVelocity;
use super::density::Density;
use super::frame::FrameDensity;
use super::integrals::ArcSpan;
use super::local::{Probe, regions_meet};
use super::partition::Partition;
use super::quadrature::{self, ArcPath, Factor, Path};
use super::swarm::Swarm;
use crate::arrangement::Placement;
use crate::kernel::{ConicKernel, Curve, Ellipse, Kernel, Side};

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

/// V_k × q' as a trigonometric polynomial of degree 2 in φ, for all six states:
/// V × q' = wᵀu + uᵀKu with w = (oᵀJMR)ᵀ and K = AᵀJMR (J the cross-product form, R the
/// quarter turn), for q = c + M·u(φ) and V_k = o_k + A_k·u(φ).
#[derive(Debug, Clone, Copy)]
pub(super) struct Flux {
    w: [[f64; 2]; 6],
    k: [[[f64; 2]; 2]; 6],
}

impl Flux {
    pub(super) fn of(e: &Ellipse, v: &BoundaryVelocity) -> Self {
        let m = e.matrix();
        // JMR: J = [[0, 1], [−1, 0]], R = [[0, −1], [1, 0]]  ⇒  (JMR)_{ij} as below.
        let jmr = [[m[1][1], -m[1][0]], [-m[0][1], m[0][0]]];
        let w = std::array::from_fn(|k| {
            let o = v.offset[k];
            [
                o[0] * jmr[0][0] + o[1] * jmr[1][0],
                o[0] * jmr[0][1] + o[1] * jmr[1][1],
            ]
        });
        // K = Aᵀ (JMR).
        let k = std::array::from_fn(|k| {
            let a = v.matrix[k];
            std::array::from_fn(|i| {
                std::array::from_fn(|j| a[0][i] * jmr[0][j] + a[1][i] * jmr[1][j])
            })
        });
        Flux { w, k }
    }

    /// (V_k × q')(φ) for every state.
    fn at(&self, phi: f64) -> [f64; 6] {
        let (s, c) = phi.sin_cos();
        std::array::from_fn(|k| {
            let (w, kk) = (self.w[k], self.k[k]);
            w[0] * c
                + w[1] * s
                + kk[0][0] * c * c
                + (kk[0][1] + kk[1][0]) * c * s
                + kk[1][1] * s * s
        })
    }

    /// Coefficients (A₀, A₁, B₁, A₂, B₂) of A₀ + A₁cos φ + B₁sin φ + A₂cos 2φ + B₂sin 2φ.
    fn fourier(&self, k: usize) -> [f64; 5] {
        let (w, kk) = (self.w[k], self.k[k]);
        [
            0.5 * (kk[0][0] + kk[1][1]),
            w[0],
            w[1],
            0.5 * (kk[0][0] - kk[1][1]),
            0.5 * (kk[0][1] + kk[1][0]),
        ]
    }
}

/// ∫ (V_k × q') dφ over φ₁ → φ₂ for all six states, in closed form. (V × q') dφ is V·n ds for
/// the outward normal n.
pub fn arc_flux(e: &Ellipse, v: &BoundaryVelocity, arc: &ArcSpan) -> [f64; 6] {
    let fl = Flux::of(e, v);
    let ([c1, s1], [c2, s2]) = (arc.start_cs, arc.end_cs);
    let int_c = s2 - s1;
    let int_s = c1 - c2;
    // sin 2φ = 2 sin φ cos φ.
    let (d, d2) = (arc.end - arc.start, 2.0 * (s2 * c2 - s1 * c1));
    let int_cc = 0.5 * d + 0.25 * d2;
    let int_ss = 0.5 * d - 0.25 * d2;
    let int_cs = 0.5 * (s2 * s2 - s1 * s1);
    std::array::from_fn(|k| {
        let (w, kk) = (fl.w[k], fl.k[k]);
        w[0] * int_c
            + w[1] * int_s
            + kk[0][0] * int_cc
            + (kk[0][1] + kk[1][0]) * int_cs
            + kk[1][1] * int_ss
    })
}

/// ∫ φ(q)·(V_k × q') dφ over φ₁ → φ₂ for all six states: one vector quadrature of the scaled
/// density (proofs/quadrature.md), times its scale.
fn arc_flux_weighted(e: &Ellipse, fl: &Flux, phi1: f64, phi2: f64, d: &dyn Density) -> [f64; 6] {
    let path = ArcPath {
        center: e.center(),
        matrix: e.matrix(),
    };
    let f = |phi: f64| {
        let rho = d.scaled_value(path.point(phi));
        fl.at(phi).map(|g| rho * g)
    };
    let v = quadrature::integrate(&path, phi1, phi2, d.bumps(), Factor::Value, &f);
    v.map(|x| d.scale() * x)
}

/// The flux over φ₁ → φ₂: closed form for a constant density `rho`, else by quadrature.
pub(super) fn flux_over(
    e: &Ellipse,
    v: &BoundaryVelocity,
    fl: &Flux,
    arc: &ArcSpan,
    d: &dyn Density,
    rho: Option<f64>,
) -> [f64; 6] {
    match rho {
        Some(r) => arc_flux(e, v, arc).map(|x| r * x),
        None => arc_flux_weighted(e, fl, arc.start, arc.end, d),
    }
}

/// Per curve of the arrangement, the highest quality among its owners (0 when none).
fn curve_tops(p: &Partition) -> Vec<f64> {
    (p.arrangement.curves.iter())
        .map(|c| c.owners.iter().map(|&i| p.quality[i]).fold(0.0, f64::max))
        .collect()
}

/// The density as the flux integrals read it: its constant value (`None`: not constant) and
/// the density seen in the partition's local frame (its ellipses are local, the density the
/// user's).
pub(super) fn densities<'a>(p: &Partition, swarm: &'a Swarm) -> (Option<f64>, FrameDensity<'a>) {
    (swarm.density.constant(), p.frame.density(&*swarm.density))
}

/// The gradient of H for every agent of `swarm`, from its partition.
///
/// For agent i and each sub-arc of ∂C_i^gs inside Ω, the region swept when the arc moves
/// outward gains i: it adds Δ = max(f_i, m) − m where m is the best quality already there (0 in
/// the neutral region). Summed: ∂H/∂X_k = Σ_arcs Δ·∫ V_k·n φ ds + ∂f_i/∂X_k·∫_{W_i} φ, plus at
/// ties the common regions where i is among the best, on the side where f_i grows. An agent
/// whose guaranteed region is a segment (r equal to its minor semi-axis) gains the region that
/// appears on the side where the minor axis grows ([`appearing_region`]).
pub fn gradient(p: &Partition, swarm: &Swarm) -> Vec<AgentGradient> {
    let arr = &p.arrangement;
    let (density, local_density) = densities(p, swarm);
    let d: &dyn Density = &local_density;
    let tops = curve_tops(p);
    // Non-increasing tops: a containment list's first curve has its highest quality.
    let by_quality = tops.windows(2).all(|w| w[0] >= w[1]);
    (0..swarm.agents.len())
        .map(|i| {
            let mut right = [0.0; 6];
            let mut left = [0.0; 6];
            let (Some(c), Some(e)) = (p.curve_of_agent[i], p.ellipse_of_agent(i)) else {
                if let Some(grow) = appearing_region(p, swarm, i) {
                    (right, left) = grow;
                }
                return AgentGradient {
                    value: steepest(&right, &left),
                    right,
                    left,
                };
            };
            let vel = swarm.boundary_velocity(i);
            let fl = Flux::of(&e, &vel);
            let owners = &arr.curves[c].owners;
            let fi = p.quality[i];
            for &ed in &arr.curves[c].edges {
                let edge = &arr.edges[ed];
                if edge.placement != Placement::Inside {
                    continue;
                }
                // Outward, the swept region is covered by `inside` ∪ {i}; inward (only for
                // identical footprints) it stays covered by the other owners.
                let inside = arr.inside(ed);
                let m_out = match inside.first() {
                    Some(&c) if by_quality => tops[c as usize],
                    _ => inside.iter().fold(0.0, |m, &c| tops[c as usize].max(m)),
                };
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
                if d_out == d_in {
                    let flux = flux_over(&e, &vel, &fl, &edge.span(), d, density);
                    for k in 0..6 {
                        right[k] += d_out * flux[k];
                        left[k] += d_out * flux[k];
                    }
                } else {
                    let (pos, neg) = split_flux(&e, &vel, &fl, edge.start, edge.end, d, density);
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
            AgentGradient {
                value: steepest(&right, &left),
                right,
                left,
            }
        })
        .collect()
}

/// Component-wise steepest ascent between the two one-sided derivatives.
pub(super) fn steepest(right: &[f64; 6], left: &[f64; 6]) -> [f64; 6] {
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

/// The zeros in [lo, hi] of g = A₀ + A₁cos φ + B₁sin φ + A₂cos 2φ + B₂sin 2φ where it changes
/// sign, isolated with certified bounds: with r₁ = |(A₁, B₁)|, r₂ = |(A₂, B₂)|, |g'| ≤ r₁ + 2r₂
/// and |g''| ≤ r₁ + 4r₂, so an interval of half-width ρ about φ has no zero if
/// |g(φ)| > (r₁ + 2r₂)ρ and at most one (g monotone) if |g'(φ)| > (r₁ + 4r₂)ρ.
fn sign_changes(c: [f64; 5], lo: f64, hi: f64, out: &mut Vec<f64>) {
    let [a0, a1, b1, a2, b2] = c;
    let g = |t: f64| {
        let ((s, co), (s2, c2)) = (t.sin_cos(), (2.0 * t).sin_cos());
        a0 + a1 * co + b1 * s + a2 * c2 + b2 * s2
    };
    let dg = |t: f64| {
        let ((s, co), (s2, c2)) = (t.sin_cos(), (2.0 * t).sin_cos());
        -a1 * s + b1 * co - 2.0 * a2 * s2 + 2.0 * b2 * c2
    };
    let (r1, r2) = (a1.hypot(b1), a2.hypot(b2));
    if a0.abs() > r1 + r2 {
        return; // |g| ≥ |A₀| − r₁ − r₂ > 0: no zero at all (this includes g constant ≠ 0).
    }
    if r1 == 0.0 && r2 == 0.0 {
        return; // g ≡ 0: no sign to change.
    }
    let mut stack = vec![(lo, hi, 0u32)];
    while let Some((a, b, depth)) = stack.pop() {
        let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
        if g(mid).abs() > (r1 + 2.0 * r2) * half {
            continue;
        }
        let (ga, gb) = (g(a), g(b));
        let monotone = dg(mid).abs() > (r1 + 4.0 * r2) * half;
        if monotone || depth == 60 || !(mid > a && mid < b) {
            // One zero at most (or an interval too small to matter): where the sign changes,
            // an end point included (a zero there is shared with the neighbouring interval).
            if ga == 0.0 || gb == 0.0 {
                out.extend([a, b].into_iter().filter(|&t| g(t) == 0.0));
            } else if ga * gb < 0.0 {
                let (mut x, mut y, mut gx) = (a, b, ga);
                while 0.5 * (x + y) > x && 0.5 * (x + y) < y {
                    let m = 0.5 * (x + y);
                    let gm = g(m);
                    if gm == 0.0 {
                        (x, y) = (m, m);
                    } else if (gm < 0.0) == (gx < 0.0) {
                        (x, gx) = (m, gm);
                    } else {
                        y = m;
                    }
                }
                out.push(0.5 * (x + y));
            }
            continue;
        }
        stack.push((a, mid, depth + 1));
        stack.push((mid, b, depth + 1));
    }
}

/// The positive and negative parts of the flux over φ₁ → φ₂, per state: the arc is cut where
/// some V_k × q' changes sign ([`sign_changes`]), and each piece's flux goes to the part of its
/// sign, state by state.
fn split_flux(
    e: &Ellipse,
    v: &BoundaryVelocity,
    fl: &Flux,
    phi1: f64,
    phi2: f64,
    d: &dyn Density,
    rho: Option<f64>,
) -> ([f64; 6], [f64; 6]) {
    let mut cuts = vec![phi1, phi2];
    for k in 0..6 {
        sign_changes(fl.fourier(k), phi1, phi2, &mut cuts);
    }
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    let mut pos = [0.0; 6];
    let mut neg = [0.0; 6];
    for w in cuts.windows(2) {
        let part = flux_over(e, v, fl, &ArcSpan::new(w[0], w[1]), d, rho);
        let sign = fl.at(0.5 * (w[0] + w[1]));
        for k in 0..6 {
            if sign[k] >= 0.0 {
                pos[k] += part[k]
            } else {
                neg[k] += part[k]
            }
        }
    }
    (pos, neg)
}

/// For an agent whose guaranteed region is empty because r equals its minor semi-axis
/// (eq. 9 with b − r = 0 or a − r = 0 exactly, the other axis positive), the one-sided
/// derivatives (right, left) of H: the region appears as the segment of length 2A along the
/// major axis, thickening at the rate B'_k = ∂(minor − r)/∂X_k, so
/// D⁺_k H = max(B'_k, 0)·I and D⁻_k H = min(B'_k, 0)·I with
/// I = A ∫_{−1}^{1} 2√(1 − v²)·Δ(q(v)) φ(q(v)) dv (proofs/gradient.md §7). `None` for any other
/// agent with an empty region (H does not depend on it to first order).
pub fn appearing_region(p: &Partition, swarm: &Swarm, i: usize) -> Option<([f64; 6], [f64; 6])> {
    let seg = AppearingSegment::of(swarm, i)?;
    let vel = swarm.boundary_velocity(i);
    // The rate of the vanishing semi-axis: its direction's component of the Jacobian's column.
    let rates: [f64; 6] = std::array::from_fn(|k| {
        let col = seg.minor_column;
        let m = vel.matrix[k];
        m[0][col] * seg.minor[0] + m[1][col] * seg.minor[1]
    });
    let weight = seg.weight(p, swarm, i);
    let right = rates.map(|r| r.max(0.0) * weight);
    let left = rates.map(|r| r.min(0.0) * weight);
    Some((right, left))
}

/// The segment a guaranteed region degenerates to when r equals its minor semi-axis exactly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AppearingSegment {
    /// Centre q_c.
    pub center: [f64; 2],
    /// Unit direction of the major axis.
    pub major: [f64; 2],
    /// Unit direction of the vanishing axis.
    pub minor: [f64; 2],
    /// The major guaranteed semi-axis A > 0.
    pub half_length: f64,
    /// Which column of R(θ)·diag(a − r, b − r) vanishes (0: a − r, 1: b − r).
    minor_column: usize,
}

impl AppearingSegment {
    /// The segment of agent `i`, if its guaranteed region is exactly at the threshold.
    pub fn of(swarm: &Swarm, i: usize) -> Option<Self> {
        let f = swarm.footprint(i);
        let [ga, gb] = swarm.guaranteed_axes(i)?;
        let (sin, cos) = f.theta.sin_cos();
        let (w, wp) = ([cos, sin], [-sin, cos]);
        let (half_length, major, minor, minor_column) = if gb == 0.0 && ga > 0.0 {
            (ga, w, wp, 1)
        } else if ga == 0.0 && gb > 0.0 {
            (gb, wp, w, 0)
        } else {
            return None;
        };
        Some(AppearingSegment {
            center: f.center,
            major,
            minor,
            half_length,
            minor_column,
        })
    }

    /// q(v) = q_c + A·v·major.
    pub fn point(&self, v: f64) -> [f64; 2] {
        std::array::from_fn(|j| self.center[j] + self.half_length * v * self.major[j])
    }

    /// The v ∈ (−1, 1) where the line q(v) crosses the boundary of `e` (f64 roots of a
    /// quadratic: integration limits only; membership is decided exactly by the kernel).
    fn crossings(&self, e: &Ellipse, out: &mut Vec<f64>) {
        let (c, m) = (e.center(), e.matrix());
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        let inv = |p: [f64; 2]| {
            [
                (m[1][1] * p[0] - m[0][1] * p[1]) / det,
                (-m[1][0] * p[0] + m[0][0] * p[1]) / det,
            ]
        };
        let al = inv([self.center[0] - c[0], self.center[1] - c[1]]);
        let be = inv(self.major.map(|x| self.half_length * x));
        let (qa, qb, qc) = (
            be[0] * be[0] + be[1] * be[1],
            al[0] * be[0] + al[1] * be[1],
            al[0] * al[0] + al[1] * al[1] - 1.0,
        );
        let disc = qb * qb - qa * qc;
        if disc > 0.0 && qa > 0.0 {
            let r = disc.sqrt();
            // Stable roots of qa v² + 2qb v + qc.
            let t = -(qb + qb.signum() * r);
            for v in [t / qa, if t != 0.0 { qc / t } else { 0.0 }] {
                if v > -1.0 && v < 1.0 {
                    out.push(v);
                }
            }
        }
    }

    /// The v ∈ (−1, 1) where the line crosses an edge of Ω.
    fn region_crossings(&self, swarm: &Swarm, out: &mut Vec<f64>) {
        let vs = swarm.region.vertices();
        let d = self.major.map(|x| self.half_length * x);
        for k in 0..vs.len() {
            let (a, b) = (vs[k], vs[(k + 1) % vs.len()]);
            let e = [b[0] - a[0], b[1] - a[1]];
            let den = d[0] * e[1] - d[1] * e[0];
            if den != 0.0 {
                let r = [a[0] - self.center[0], a[1] - self.center[1]];
                let v = (r[0] * e[1] - r[1] * e[0]) / den;
                if v > -1.0 && v < 1.0 {
                    out.push(v);
                }
            }
        }
    }

    /// I = A ∫_{−1}^{1} 2√(1 − v²)·Δ(q(v)) φ(q(v)) dv, with Δ = max(f_i − m, 0) (m the best
    /// quality of the other agents covering q(v), 0 outside every region) inside Ω and 0
    /// outside. The line is cut where it crosses other regions' boundaries and ∂Ω; each piece's
    /// Δ is decided at its midpoint by the kernel's exact side tests.
    fn weight(&self, p: &Partition, swarm: &Swarm, i: usize) -> f64 {
        let kernel = Kernel::new();
        let ellipses = swarm.guaranteed_ellipses();
        let others: Vec<(Ellipse, f64)> = (0..ellipses.len())
            .filter(|&j| j != i)
            .filter_map(|j| ellipses[j].map(|e| (e, p.quality[j])))
            .collect();
        let mut cuts = vec![-1.0, 1.0];
        for (e, _) in &others {
            self.crossings(e, &mut cuts);
        }
        self.region_crossings(swarm, &mut cuts);
        cuts.sort_by(f64::total_cmp);
        cuts.dedup();
        let fi = p.quality[i];
        let d = &*swarm.density;
        let mut total = 0.0;
        for w in cuts.windows(2) {
            let q = self.point(0.5 * (w[0] + w[1]));
            if !swarm.region.contains(q) {
                continue;
            }
            let m = others
                .iter()
                .filter(|(e, _)| {
                    matches!(
                        kernel.point_side(q, &Curve::Ellipse(*e)),
                        Ok(Side::Inside | Side::On)
                    )
                })
                .fold(0.0, |m: f64, &(_, f)| m.max(f));
            let gain = (fi - m).max(0.0);
            if gain > 0.0 {
                total += gain * self.mass(w[0], w[1], d);
            }
        }
        self.half_length * total
    }

    /// ∫_{v₁}^{v₂} 2√(1 − v²) φ(q(v)) dv: in closed form for a constant φ
    /// (F(v) = v√(1 − v²) + asin v), else with v = −cos t by quadrature of 2 sin²t·φ.
    fn mass(&self, v1: f64, v2: f64, d: &dyn Density) -> f64 {
        if let Some(rho) = d.constant() {
            let f = |v: f64| v * (1.0 - v * v).max(0.0).sqrt() + v.clamp(-1.0, 1.0).asin();
            return rho * (f(v2) - f(v1));
        }
        let path = ThresholdPath(*self);
        let g = |t: f64| {
            let s = t.sin();
            [2.0 * s * s * d.scaled_value(path.point(t))]
        };
        let (t1, t2) = ((-v1).acos(), (-v2).acos());
        let [v] = quadrature::integrate(&path, t1, t2, d.bumps(), Factor::Value, &g);
        d.scale() * v
    }
}

/// t ↦ q(−cos t) along an [`AppearingSegment`].
struct ThresholdPath(AppearingSegment);

impl Path for ThresholdPath {
    fn point(&self, t: f64) -> [f64; 2] {
        self.0.point(-t.cos())
    }

    /// |cos t − cos m| ≤ |sin m|·h + h²/2.
    fn deviation(&self, mid: f64, half: f64) -> [f64; 2] {
        let r = self.0.half_length * (mid.sin().abs() * half + 0.5 * half * half);
        self.0.major.map(|x| x.abs() * r)
    }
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
                for &j in &arr.curves[c as usize].owners {
                    out[i].push(j);
                    out[j].push(i);
                }
            }
        }
    }
    hidden_neighbors(p, &mut out);
    for o in out.iter_mut() {
        o.sort_unstable();
        o.dedup();
    }
    out
}

/// The neighbours of the hidden agents ([`Partition::hidden`]), not in the arrangement: every
/// other region it has a common point with or is nested with (the kernel's relation is not
/// `Disjoint`), as the full arrangement's contacts and containment sets would say.
fn hidden_neighbors(p: &Partition, out: &mut [Vec<usize>]) {
    if p.hidden.is_empty() {
        return;
    }
    let kernel = Kernel::new();
    let arr = &p.arrangement;
    let kept = (arr.curves.iter()).filter_map(|c| match c.curve {
        Curve::Ellipse(e) => Some((e, &c.owners[..])),
        Curve::Segment(_) => None,
    });
    let kept: Vec<(Probe, &[usize])> = kept.map(|(e, o)| (Probe::new(e), o)).collect();
    let hidden: Vec<(Probe, &[usize])> = (p.hidden.iter())
        .map(|(i, e)| (Probe::new(*e), std::slice::from_ref(i)))
        .collect();
    for (k, (h, _)) in p.hidden.iter().enumerate() {
        let probe = &hidden[k].0;
        // Each pair once: the kept regions, and the hidden ones after this one.
        for (e, owners) in kept.iter().chain(&hidden[k + 1..]) {
            if !owners.contains(h) && regions_meet(&kernel, probe, e) {
                for &j in *owners {
                    out[*h].push(j);
                    out[j].push(*h);
                }
            }
        }
    }
}
