//! The inscribed guaranteed region (proofs/guaranteed-region.md): the largest-area ellipse E′,
//! concentric and aligned with the footprint E = E(a, b), with E′ ⊕ D_r ⊆ E, so every point of
//! E′ is seen for every position in the uncertainty disk. With H the support value of E at the
//! direction where E′ ⊕ D_r touches ∂E,
//!
//! a′² = (1 − r/H)(a² − rH),  b′² = (1 − r/H)(b² − rH),
//!
//! conservative for every H between b and a, and largest in area at the one root in that range
//! of the cubic C(H) = 2rH³ − (a² + b²)H² − r(a² + b²)H + 2a²b². The `f64` axes are certified
//! by [`offset_inside`], an exact predicate.

use rug::Rational;

/// The inscribed region's semi-axes, the tangency's support value and ∂(a′, b′)/∂(a, b).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inscribed {
    /// (a′, b′), both positive, certified: E(a′, b′) ⊕ D_r ⊆ E(a, b) exactly.
    pub axes: [f64; 2],
    /// The support value H of E at the touching direction, between b and a.
    pub support: f64,
    /// Row-major ∂(a′, b′)/∂(a, b).
    pub jacobian: [[f64; 2]; 2],
}

/// The relative shrink applied to the computed axes before certification (the tangency is
/// exact, so the unshrunk `f64` axes may overshoot by rounding).
const SHRINK: f64 = 1.0 - 1.0 / (1u64 << 40) as f64;

/// The inscribed region of E(a, b) for the radius r; `None` when it is empty or a point
/// (r ≥ min(a, b)) or has an axis too thin to certify.
///
/// ```
/// use ptzcov::coverage::camera::inscribed::{inscribed, offset_inside};
/// let e = inscribed(2.0, 1.0, 0.3).unwrap();
/// let [a2, b2] = e.axes;
/// assert!(offset_inside(2.0, 1.0, a2, b2, 0.3));
/// assert!(!offset_inside(2.0, 1.0, a2 * (1.0 + 1e-9), b2 * (1.0 + 1e-9), 0.3));
/// // The paper's (a − r, b − r) is not guaranteed.
/// assert!(!offset_inside(2.0, 1.0, 1.7, 0.7, 0.3));
/// assert!(a2 < 1.7 && b2 <= 0.7);
/// ```
pub fn inscribed(a: f64, b: f64, r: f64) -> Option<Inscribed> {
    if !(r < a && r < b && r >= 0.0 && a.is_finite() && b.is_finite()) {
        return None;
    }
    if r == 0.0 {
        return Some(Inscribed {
            axes: [a, b],
            support: b,
            jacobian: [[1.0, 0.0], [0.0, 1.0]],
        });
    }
    let h = tangency(a, b, r);
    let scale = 1.0 - r / h;
    let (pa, pb) = (scale * (a * a - r * h), scale * (b * b - r * h));
    if !(pa > 0.0 && pb > 0.0) {
        return None;
    }
    let (a2, b2) = (pa.sqrt(), pb.sqrt());
    // H(a, b) is the simple root of C: dH/da = −C_a/C_H (proofs/guaranteed-region.md §4).
    let s = a * a + b * b;
    let c_h = 6.0 * r * h * h - 2.0 * s * h - r * s;
    let c_a = 2.0 * a * (2.0 * b * b - h * h - r * h);
    let c_b = 2.0 * b * (2.0 * a * a - h * h - r * h);
    let (dh_da, dh_db) = (-c_a / c_h, -c_b / c_h);
    let dpa_dh = r * (a * a - h * h) / (h * h);
    let dpb_dh = r * (b * b - h * h) / (h * h);
    let jacobian = [
        [
            (2.0 * a * scale + dpa_dh * dh_da) / (2.0 * a2),
            dpa_dh * dh_db / (2.0 * a2),
        ],
        [
            dpb_dh * dh_da / (2.0 * b2),
            (2.0 * b * scale + dpb_dh * dh_db) / (2.0 * b2),
        ],
    ];
    let mut shrink = SHRINK;
    for _ in 0..4 {
        let axes = [a2 * shrink, b2 * shrink];
        if offset_inside(a, b, axes[0], axes[1], r) {
            let jacobian = jacobian.map(|row| row.map(|v| v * shrink));
            return Some(Inscribed {
                axes,
                support: h,
                jacobian,
            });
        }
        shrink = 1.0 - 256.0 * (1.0 - shrink);
    }
    None
}

/// The support value H ∈ [min(a, b), max(a, b)] where C changes sign, by bisection (any H in
/// the range gives a conservative region; the root gives the largest).
fn tangency(a: f64, b: f64, r: f64) -> f64 {
    let s = a * a + b * b;
    let p = 2.0 * a * a * b * b;
    let c = |h: f64| ((2.0 * r * h - s) * h - r * s) * h + p;
    let (mut lo, mut hi) = (a.min(b), a.max(b));
    // C(lo) ≥ 0 ≥ C(hi) (proofs/guaranteed-region.md §3).
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if c(mid) > 0.0 { lo = mid } else { hi = mid }
    }
    // E′ needs b′² = (1 − r/H)(min² − rH) > 0: H < min²/r (the root satisfies it exactly).
    let min = a.min(b);
    (0.5 * (lo + hi)).min(min * min / r).max(min)
}

/// Whether E(a2, b2) ⊕ D_r ⊆ E(a, b) for concentric, aligned ellipses, decided exactly: with
/// t = cos² of the direction, Q(t) = b² + (a² − b²)t and L(t) = b2² + (a2² − b2²)t are the
/// squared support values, and √L + r ≤ √Q on [0, 1] iff ℓ = Q − L − r² ≥ 0 and
/// ℓ² − 4r²L ≥ 0 there: a linear and a quadratic sign question on an interval, answered in
/// rationals (every `f64` is a rational). All arguments must be finite and ≥ 0.
pub fn offset_inside(a: f64, b: f64, a2: f64, b2: f64, r: f64) -> bool {
    let q = |v: f64| Rational::from_f64(v).expect("finite");
    let (a, b, a2, b2, r) = (q(a), q(b), q(a2), q(b2), q(r));
    let sq = |v: &Rational| Rational::from(v * v);
    // ℓ(t) = l0 + l1 t, L(t) = m0 + m1 t.
    let m0 = sq(&b2);
    let m1 = sq(&a2) - &m0;
    let r2 = sq(&r);
    let l0 = sq(&b) - &m0 - &r2;
    let l1 = sq(&a) - sq(&b) - &m1;
    let l_at_1 = Rational::from(&l0 + &l1);
    if l0 < 0 || l_at_1 < 0 {
        return false;
    }
    // P(t) = ℓ² − 4r²L = p0 + p1 t + p2 t².
    let four_r2 = Rational::from(&r2 * 4u32);
    let p0 = sq(&l0) - Rational::from(&four_r2 * &m0);
    let p1 = Rational::from(&l0 * &l1) * 2u32 - Rational::from(&four_r2 * &m1);
    let p2 = sq(&l1);
    let at_1 = Rational::from(&p0 + &p1) + &p2;
    if p0 < 0 || at_1 < 0 {
        return false;
    }
    // Interior minimum at t = −p1/(2 p2) when p2 > 0 and 0 < t < 1: P = p0 − p1²/(4 p2).
    if p2 > 0 && p1 < 0 && Rational::from(-&p1) < Rational::from(&p2 * 2u32) {
        return Rational::from(&p0 * &p2) * 4u32 >= sq(&p1);
    }
    true
}
