//! Ellipse parameters to `f64` precision, for the closed-form integrals on arcs.
//!
//! A [`Param`]'s certified enclosure is as wide as the filter needed to order it (often 10⁻¹⁰,
//! and 10⁻⁴ at coordinates of 10⁵): good enough to decide, not to integrate.
//! [`ConicKernel::refine`](super::ConicKernel::refine) polishes it by Newton's method on the
//! implicit form of the other curve, evaluated relative to the ellipse's own centre (and, for a
//! line, with a compensated constant term) so that nothing cancels at large coordinates, and
//! never leaves the certified enclosure.
//! proofs/partition.md ("Arc end points") bounds the result.

use super::curve::{Curve, Ellipse};
use super::param::{Param, key_to_angle};

/// An ellipse parameter to `f64` precision: its key, angle φ ∈ (−π, π] and (cos φ, sin φ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RefinedParam {
    /// The key κ (proofs/intersection.md).
    pub key: f64,
    /// The angle φ.
    pub angle: f64,
    /// (cos φ, sin φ).
    pub cos_sin: [f64; 2],
}

impl RefinedParam {
    /// The parameter at key `key`.
    pub fn at_key(key: f64) -> Self {
        let (u, _) = unit_point(key);
        RefinedParam {
            key,
            angle: key_to_angle(key),
            cos_sin: u,
        }
    }
}

/// u(κ) = (cos φ, sin φ) and du/dκ, from the chart parameter w (w = t for |κ| ≤ 1, w = 1/t
/// beyond): u = (±(1 − w²), 2w)/(1 + w²), with dw/dκ = ±1.
fn unit_point(key: f64) -> ([f64; 2], [f64; 2]) {
    let (w, sign) = if key > 1.0 {
        (2.0 - key, -1.0)
    } else if key < -1.0 {
        (-2.0 - key, -1.0)
    } else {
        (key, 1.0)
    };
    let d = 1.0 + w * w;
    let u = [sign * (1.0 - w * w) / d, 2.0 * w / d];
    // d/dw of (±(1 − w²), 2w)/(1 + w²) is (∓4w, 2(1 − w²))/(1 + w²)², and dw/dκ = sign.
    let inv2 = 1.0 / (d * d);
    let du = [-4.0 * w * inv2, sign * 2.0 * (1.0 - w * w) * inv2];
    (u, du)
}

/// `a + b` as an unevaluated pair `(s, e)` with `s + e = a + b` exactly (Knuth's TwoSum).
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// `a·b` as `(p, e)` with `p + e = a·b` exactly.
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// d × e for d = `d_hi + d_lo`, e = `e_hi + e_lo` (exact sums of two doubles each), to a
/// relative error of a few units of roundoff plus 2u²·|d||e|.
fn cross_compensated(d: [(f64, f64); 2], e: [(f64, f64); 2]) -> f64 {
    let (p1, q1) = two_prod(d[0].0, e[1].0);
    let (p2, q2) = two_prod(d[1].0, e[0].0);
    let (s, r) = two_sum(p1, -p2);
    let rest =
        r + (q1 - q2) + (d[0].0 * e[1].1 + d[0].1 * e[1].0) - (d[1].0 * e[0].1 + d[1].1 * e[0].0);
    s + rest
}

/// The other curve's implicit form along the ellipse, F(κ) and dF/dκ.
enum Form {
    /// G_B = |N(p − c_B)|² − D² along p = c_A + M_A·u, with g = c_A − c_B and N = adj M_B.
    Ellipse {
        g: [f64; 2],
        m: [[f64; 2]; 2],
        n: [[f64; 2]; 2],
        d2: f64,
    },
    /// L = F × (p − P) along p = c_A + M_A·u, with k0 = F × (c_A − P) and r = Fᵀ J M_A.
    Line { k0: f64, r: [f64; 2] },
}

fn mat_vec(m: &[[f64; 2]; 2], v: [f64; 2]) -> [f64; 2] {
    [
        m[0][0] * v[0] + m[0][1] * v[1],
        m[1][0] * v[0] + m[1][1] * v[1],
    ]
}

impl Form {
    fn new(on: &Ellipse, other: &Curve) -> Self {
        let (c, m) = (on.center(), on.matrix());
        match other {
            Curve::Ellipse(b) => {
                let (cb, mb) = (b.center(), b.matrix());
                Form::Ellipse {
                    g: [c[0] - cb[0], c[1] - cb[1]],
                    m,
                    n: [[mb[1][1], -mb[0][1]], [-mb[1][0], mb[0][0]]],
                    d2: b.det() * b.det(),
                }
            }
            Curve::Segment(s) => {
                let (p, q) = (s.start(), s.end());
                let f = [two_sum(q[0], -p[0]), two_sum(q[1], -p[1])];
                let e = [two_sum(c[0], -p[0]), two_sum(c[1], -p[1])];
                let fx = [f[0].0 + f[0].1, f[1].0 + f[1].1];
                // F × (M·u) = (F_x m_y − F_y m_x)·u: the row r = (F_x m₂₁ − F_y m₁₁, F_x m₂₂ − F_y m₁₂).
                Form::Line {
                    k0: cross_compensated(f, e),
                    r: [
                        fx[0] * m[1][0] - fx[1] * m[0][0],
                        fx[0] * m[1][1] - fx[1] * m[0][1],
                    ],
                }
            }
        }
    }

    /// F(κ) and dF/dκ.
    fn eval(&self, key: f64) -> (f64, f64) {
        let (u, du) = unit_point(key);
        match self {
            Form::Ellipse { g, m, n, d2 } => {
                let mu = mat_vec(m, u);
                let y = mat_vec(n, [g[0] + mu[0], g[1] + mu[1]]);
                let dy = mat_vec(n, mat_vec(m, du));
                (
                    y[0] * y[0] + y[1] * y[1] - d2,
                    2.0 * (y[0] * dy[0] + y[1] * dy[1]),
                )
            }
            Form::Line { k0, r } => (k0 + r[0] * u[0] + r[1] * u[1], r[0] * du[0] + r[1] * du[1]),
        }
    }
}

/// Enclosures at most this wide (in key units) are taken as they are: they come from the exact
/// path, refined to 2⁻⁶⁰ relative.
const TIGHT: f64 = 8.0 * f64::EPSILON;

/// The key of the direction u = |u|·(cos φ, sin φ), u ≠ 0: κ = t = tan(φ/2) = u_y/(|u| + u_x)
/// on the right half; on the left |t| > 1 and κ = ±2 − 1/t with 1/t = u_y/(|u| − u_x), free of
/// cancellation on either half (κ(π) = 2).
fn key_of_direction(u: [f64; 2]) -> f64 {
    key_of_scaled(u, u[0].hypot(u[1]))
}

/// The key of a unit vector u = (cos φ, sin φ) (|u| = 1 taken as given: `key_of_direction`
/// without the norm).
pub(crate) fn key_of_unit(u: [f64; 2]) -> f64 {
    key_of_scaled(u, 1.0)
}

/// The key of u given its norm r.
fn key_of_scaled(u: [f64; 2], r: f64) -> f64 {
    if u[0] >= 0.0 {
        u[1] / (r + u[0])
    } else {
        let inv_t = u[1] / (r - u[0]);
        if u[1] >= 0.0 {
            2.0 - inv_t
        } else {
            -2.0 - inv_t
        }
    }
}

/// The parameter `p` of ellipse `on` at a simple common point with `other`, to `f64` precision:
/// safeguarded Newton iteration on `other`'s implicit form pulled back to `on`, kept inside `p`'s
/// certified enclosure. A tight enclosure (from the exact path, which also decides every
/// tangency, or a plain kernel's single key) is used as it is.
pub(super) fn refine(on: &Ellipse, other: &Curve, p: &Param) -> RefinedParam {
    let (lo, hi) = p.enclosure();
    if hi - lo <= TIGHT {
        return RefinedParam::at_key(p.key());
    }
    RefinedParam::at_key(newton(&Form::new(on, other), p.key(), lo, hi))
}

/// The parameter `p` of ellipse `on` at a common point already refined on another ellipse
/// `from` (the point c_from + M_from·u_from): the direction of M_on⁻¹(p − c_on), computed from
/// the small offset (c_from − c_on) + M_from·u_from, kept inside `p`'s certified enclosure.
///
/// Every curve through a vertex then integrates up to one and the same point, so boundary loops
/// close to rounding even where the curves cross at a shallow angle and each curve's own
/// refinement would slide along it (proofs/partition.md, "Arc end points").
pub(super) fn project(on: &Ellipse, from: &Ellipse, u_from: [f64; 2], p: &Param) -> RefinedParam {
    let (lo, hi) = p.enclosure();
    if hi - lo <= TIGHT {
        return RefinedParam::at_key(p.key());
    }
    let (c, m) = (on.center(), on.matrix());
    let mf = from.matrix();
    let cf = from.center();
    let d = [0, 1].map(|k| (cf[k] - c[k]) + (mf[k][0] * u_from[0] + mf[k][1] * u_from[1]));
    // adj(M)·d has the direction of M⁻¹·d (det M > 0).
    let u = [
        m[1][1] * d[0] - m[0][1] * d[1],
        -m[1][0] * d[0] + m[0][0] * d[1],
    ];
    let key = key_of_direction(u);
    if !key.is_finite() {
        return RefinedParam::at_key(p.key());
    }
    RefinedParam::at_key(key.clamp(lo, hi))
}

/// A root of `f` in `[lo, hi]` from `start`: Newton steps while they stay inside the bracket and
/// shrink, else bisection on the sign of F (the bracket holds one simple root).
fn newton(f: &Form, start: f64, lo: f64, hi: f64) -> f64 {
    let (mut a, mut b) = (lo, hi);
    let mut sign_a: Option<bool> = None;
    let mut x = start;
    let mut last_step = f64::INFINITY;
    for _ in 0..64 {
        let (v, dv) = f.eval(x);
        if v == 0.0 {
            return x;
        }
        let next = x - v / dv;
        let step = (next - x).abs();
        if next > a && next < b && step < 0.5 * last_step {
            if step <= 1e-13 {
                return next;
            }
            last_step = step;
            x = next;
            continue;
        }
        // Bisection: keep the half whose ends have opposite signs of F.
        let neg_a = *sign_a.get_or_insert_with(|| f.eval(a).0 < 0.0);
        if (v < 0.0) == neg_a {
            a = x;
        } else {
            b = x;
        }
        let mid = 0.5 * (a + b);
        if !(mid > a && mid < b) {
            return x;
        }
        last_step = 0.5 * (b - a);
        x = mid;
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::{ConicKernel, Kernel, Segment};

    #[test]
    fn unit_point_derivative_matches_differences() {
        for k in [-1.9, -1.2, -0.7, 0.0, 0.4, 1.0, 1.3, 1.95] {
            let (_, du) = unit_point(k);
            // κ ↦ φ is only C¹ at |κ| = 1, so central differences are first-order there.
            let h = 1e-7;
            let (a, _) = unit_point(k - h);
            let (b, _) = unit_point(k + h);
            for i in 0..2 {
                assert!(((b[i] - a[i]) / (2.0 * h) - du[i]).abs() < 1e-6, "{k} {i}");
            }
        }
    }

    #[test]
    fn key_of_direction_inverts_the_unit_point() {
        for k in [-1.99, -1.5, -1.0, -0.3, 0.0, 0.7, 1.0, 1.2, 1.999] {
            let (u, _) = unit_point(k);
            let back = key_of_direction([3.0 * u[0], 3.0 * u[1]]);
            assert!((back - k).abs() < 1e-15, "{k} {back}");
        }
    }

    #[test]
    fn a_line_far_from_the_origin_meets_a_circle_at_f64_precision() {
        // The circle of radius 0.25 about (L + 0.1, 0.1·L) crosses the line x = L at
        // cos φ = −0.4 (φ = ±acos(−0.4)), whatever L: the refined cosine must not depend on it.
        for l in [1.0, 1e5, 1e10] {
            let e = Ellipse::new([l + 0.1, 0.5 * l], [[0.25, 0.0], [0.0, 0.25]]).unwrap();
            let s = Segment::new([l, 0.0], [l, l]).unwrap();
            let k = Kernel::new();
            let x = k.intersect_segment(&e, &s);
            let cx = l + 0.1 - l; // the centre's exact offset from the line
            for p in &x.points {
                let r = k.refine(&e, &Curve::Segment(s), &p.on_first);
                assert!((0.25 * r.cos_sin[0] + cx).abs() < 4e-16, "{l}: {r:?}");
            }
        }
    }
}
