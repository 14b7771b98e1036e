//! `orient2d`: the orientation of three points, exact for every finite input.
//!
//! `robust::orient2d` (Shewchuk's adaptive predicate) is exact only while no intermediate
//! overflows or underflows: at 10³⁰⁸ its products overflow and at 10⁻³⁰⁰ they underflow, and its
//! sign is then wrong. It is used where that cannot happen (every coordinate a multiple of
//! 2⁻⁵¹¹ and at most 2⁵⁰⁹ in magnitude, proofs/intersection.md, "Orientation"); elsewhere a
//! floating-point filter whose error bound includes underflow decides when it can, and exact
//! rational arithmetic (every `f64` is a dyadic rational) decides the rest.

use rug::Rational;
use std::cmp::Ordering;

/// Unit roundoff 2⁻⁵³.
const U: f64 = 1.0 / 9_007_199_254_740_992.0;
/// 2⁻¹⁰⁷⁰: covers the absolute errors of underflowing products (each ≤ 2⁻¹⁰⁷⁵) and of computing
/// the bound itself.
const TINY: f64 = f64::from_bits(16);

/// The sign of (b − a) × (c − a): `Greater` when a, b, c turn counter-clockwise, `Less` when
/// clockwise, `Equal` when collinear; `None` if a coordinate is not finite.
///
/// Where Shewchuk's predicate is exact it decides; elsewhere the filter computes D = fl(fl(fl(aₓ − cₓ)·fl(b_y − c_y)) − fl(fl(a_y − c_y)·fl(bₓ − cₓ))),
/// the same determinant expanded about c. With L and R the two rounded products, every rounding
/// is a factor (1 + δ), |δ| ≤ u = 2⁻⁵³, and each product may also err by η ≤ 2⁻¹⁰⁷⁵ through
/// underflow (sums and differences never underflow), so the exact value T satisfies
/// |D − T| ≤ (4u + 6u²)(|L| + |R|) + 2η(1 + u). The certified bound is
/// E = fl(5u·fl(|L| + |R|)) + 2⁻¹⁰⁷⁰ ≥ that; if |D| > E (both finite), sign(D) = sign(T).
/// Otherwise (overflow, or |D| ≤ E) the determinant is evaluated in rationals.
///
/// ```
/// use ptzcov::kernel::orient2d;
/// use std::cmp::Ordering;
/// assert_eq!(orient2d([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]), Some(Ordering::Greater));
/// // Products overflow here and underflow below; the answer is still exact.
/// assert_eq!(orient2d([-1e308, -1e308], [1e308, -1e308], [0.0, 1e308]), Some(Ordering::Greater));
/// assert_eq!(orient2d([0.0, 0.0], [1e-300, 0.0], [0.0, 1e-300]), Some(Ordering::Greater));
/// assert_eq!(orient2d([0.0, 0.0], [1.0, 1.0], [3.0, 3.0]), Some(Ordering::Equal));
/// assert_eq!(orient2d([f64::NAN, 0.0], [1.0, 1.0], [3.0, 3.0]), None);
/// ```
pub fn orient2d(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> Option<Ordering> {
    if !a.iter().chain(&b).chain(&c).all(|v| v.is_finite()) {
        return None;
    }
    if a.iter().chain(&b).chain(&c).all(|&v| in_robust_range(v)) {
        let p = |v: [f64; 2]| robust::Coord { x: v[0], y: v[1] };
        return robust::orient2d(p(a), p(b), p(c)).partial_cmp(&0.0);
    }
    filtered(a, b, c)
}

/// The filter (see [`orient2d`]), then the exact sign.
fn filtered(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> Option<Ordering> {
    let left = (a[0] - c[0]) * (b[1] - c[1]);
    let right = (a[1] - c[1]) * (b[0] - c[0]);
    let det = left - right;
    let bound = 5.0 * U * (left.abs() + right.abs()) + TINY;
    if det.is_finite() && bound.is_finite() && det.abs() > bound {
        return det.partial_cmp(&0.0);
    }
    Some(orient2d_exact(a, b, c))
}

/// Whether `v` is 0 or has magnitude in [2⁻⁴⁵⁹, 2⁵⁰⁹]: then its ulp is at least 2⁻⁵¹¹, so it is
/// a multiple of 2⁻⁵¹¹. With all six coordinates so, every intermediate of Shewchuk's predicate
/// is a multiple of 2⁻¹⁰²² (never subnormal) below 2¹⁰²³ (never overflowing), the condition
/// under which it is exact.
fn in_robust_range(v: f64) -> bool {
    const LO: f64 = f64::from_bits((1023 - 459) << 52);
    const HI: f64 = f64::from_bits((1023 + 509) << 52);
    v == 0.0 || (LO..=HI).contains(&v.abs())
}

/// The sign of det m = m₁₁m₂₂ − m₁₂m₂₁, exact for every finite entry (`None` otherwise). The
/// filter: with P = fl(m₁₁m₂₂), Q = fl(m₁₂m₂₁), |fl(P − Q) − det m| ≤ (2u + 2u²)(|P| + |Q|) + 2η,
/// covered by fl(3u·fl(|P| + |Q|)) + 2⁻¹⁰⁷⁰; else [`orient2d`] of the columns.
pub(crate) fn det_sign(m: [[f64; 2]; 2]) -> Option<Ordering> {
    let (p, q) = (m[0][0] * m[1][1], m[0][1] * m[1][0]);
    let det = p - q;
    let bound = 3.0 * U * (p.abs() + q.abs()) + TINY;
    if det.is_finite() && bound.is_finite() && det.abs() > bound {
        return det.partial_cmp(&0.0);
    }
    orient2d([0.0, 0.0], [m[0][0], m[1][0]], [m[0][1], m[1][1]])
}

/// The same sign in exact rational arithmetic.
fn orient2d_exact(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> Ordering {
    let q = |v: f64| Rational::from_f64(v).expect("checked finite");
    let [ax, ay, bx, by, cx, cy] = [a[0], a[1], b[0], b[1], c[0], c[1]].map(q);
    let left = Rational::from(&ax - &cx) * Rational::from(&by - &cy);
    let right = Rational::from(&ay - &cy) * Rational::from(&bx - &cx);
    left.cmp(&right)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The filter and the exact evaluation agree on near-degenerate triples at every scale,
    /// underflowing and overflowing ones included.
    #[test]
    fn filter_agrees_with_exact_at_every_scale() {
        crate::workload::at_scales(7, (-1074..=1023).step_by(7), 20, |rng, s| {
            let mut p = || [rng.range(-1.0, 1.0) * s, rng.range(-1.0, 1.0) * s];
            let (a, b) = (p(), p());
            // A point on the line ab (rounded), so the sign is decided by the roundings.
            let t = rng.range(-2.0, 2.0);
            let c = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
            if c.iter().all(|v| v.is_finite()) {
                assert_eq!(
                    orient2d(a, b, c),
                    Some(orient2d_exact(a, b, c)),
                    "{a:?} {b:?} {c:?}"
                );
                assert_eq!(
                    filtered(a, b, c),
                    Some(orient2d_exact(a, b, c)),
                    "{a:?} {b:?} {c:?}"
                );
            }
        });
    }
}
