//! Rigorous elementary functions in any [`Arith`]: atan by argument halving and its alternating
//! series, sin and cos by reduction modulo π/2 and Taylor series with a Lagrange remainder, π by
//! Machin's formula. Every remainder is added to the interval as `widen`, so the containment
//! property carries over (proofs/enclosures.md §2).

use super::ball::up;
use super::big::Big;
use super::interval::{Arith, Iv};
use crate::kernel::{rational_to_f64_down, rational_to_f64_up};
use rug::Rational;
use std::collections::BTreeMap;
use std::sync::Mutex;

/// Σ_{n<N} (−1)ⁿ y^{2n+1}/(2n+1) for |y| ≤ ρ < 1, with N chosen so that the remainder bound
/// ρ^{2N+1}/(2N+1) (alternating series with decreasing terms) is below the arithmetic's
/// precision relative to ρ, and that bound added.
fn atan_series<A: Arith>(y: &A) -> A {
    let rho = y.mag();
    assert!(rho < 0.5, "atan series: |y| ≤ {rho}");
    if rho == 0.0 {
        return y.clone();
    }
    let target = A::precision() * rho / 16.0;
    // The remainder bound ρ^{2n+1}/(2n+1), each product and the quotient rounded up.
    let (mut n, mut pow) = (1usize, up(rho * rho) * rho);
    loop {
        let r = up(up(pow) / (2 * n + 1) as f64);
        // Below the normal range the bound is negligible (and would not shrink further).
        if r <= target || pow < f64::MIN_POSITIVE {
            break;
        }
        n += 1;
        pow = up(up(pow * rho) * rho);
    }
    let r = up(up(pow) / (2 * n + 1) as f64);
    let y2 = y.square();
    let mut acc = reciprocal_odd::<A>(n - 1);
    for k in (0..n - 1).rev() {
        acc = reciprocal_odd::<A>(k).add(&y2.mul(&acc));
    }
    y.mul(&acc).widen(r)
}

/// (−1)^k/(2k + 1), from a table of binary64 enclosures at binary64 precision.
fn reciprocal_odd<A: Arith>(k: usize) -> A {
    static TABLE: std::sync::OnceLock<Vec<(f64, f64)>> = std::sync::OnceLock::new();
    let c = if A::precision() >= 1e-17 && k < 64 {
        let (lo, hi) = TABLE.get_or_init(|| {
            (0..64)
                .map(|k| {
                    let c = Iv::exact(1.0).div(&Iv::exact((2 * k + 1) as f64));
                    (c.lo(), c.hi())
                })
                .collect()
        })[k];
        A::between(lo, hi)
    } else {
        A::exact(1.0).div(&A::exact((2 * k + 1) as f64))
    };
    if k % 2 == 0 { c } else { c.neg() }
}

/// atan x for any real interval x.
///
/// At binary64 precision, for |x| ≤ 1: atan x = atan c + atan((x − c)/(1 + xc)) with c = j/128
/// the nearest table point (|x − c| ≤ 1/256 and xc ≥ 0 for a narrow x, so the argument is
/// about 0.004 at most and the series four terms long), atan c from a table computed once at
/// 128 bits; a few ulps wide. Otherwise: halvings
/// y ↦ y/(1 + √(1 + y²)) (atan y = 2 atan of the result) until |y| < 0.1, then the series.
///
/// ```
/// use ptzcov::certify::{Arith, Iv, elementary::atan};
/// let quarter = atan(&Iv::exact(1.0)).scale(4.0);
/// assert!(quarter.lo() <= std::f64::consts::PI && std::f64::consts::PI <= quarter.hi() + 1e-15);
/// assert!(quarter.width() < 4e-15);
/// ```
pub fn atan<A: Arith>(x: &A) -> A {
    if A::precision() >= 1e-17 && x.mag() <= 1.0 {
        return atan_table(x);
    }
    let one = A::exact(1.0);
    let mut y = x.clone();
    let mut halvings = 0;
    while halvings < 3 || y.mag() >= 0.1 {
        if halvings > 80 {
            // Unbounded input: atan lies in [−π/2, π/2].
            let h = A::pi().scale(0.5);
            return h.neg().hull(&h);
        }
        y = y.div(&one.add(&one.add(&y.square()).sqrt()));
        halvings += 1;
    }
    atan_series(&y).scale(2f64.powi(halvings))
}

/// The table points c = j/128 of [`atan`] at binary64 precision, j = 0 … 128.
const ATAN_STEPS: f64 = 128.0;

/// [atan(j/128)] for j = 0 … 128 as binary64 bounds, from 128-bit enclosures.
fn table() -> &'static [(f64, f64)] {
    static TABLE: std::sync::OnceLock<Vec<(f64, f64)>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        (0..=ATAN_STEPS as usize)
            .map(|j| {
                let c = atan(&Big::<128>::exact(j as f64 / ATAN_STEPS));
                (c.lo(), c.hi())
            })
            .collect()
    })
}

fn atan_table<A: Arith>(x: &A) -> A {
    let mid = 0.5 * (x.lo() + x.hi());
    let j = (mid.abs() * ATAN_STEPS).round().min(ATAN_STEPS);
    let c = mid.signum() * j / ATAN_STEPS;
    let (lo, hi) = table()[j as usize];
    let base = if c < 0.0 {
        A::between(-hi, -lo)
    } else {
        A::between(lo, hi)
    };
    if j == 0.0 {
        return atan_series(x);
    }
    let cc = A::exact(c);
    let t = x.sub(&cc).div(&A::exact(1.0).add(&x.mul(&cc)));
    base.add(&atan_series(&t))
}

/// 1/j! for j < 64 as binary64 bounds, from [`Iv`] enclosures computed once (each from the
/// previous by one division).
fn inverse_factorial_table() -> &'static [(f64, f64)] {
    static TABLE: std::sync::OnceLock<Vec<(f64, f64)>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let mut t = Iv::exact(1.0);
        (0..64)
            .map(|j| {
                if j > 0 {
                    t = t.div(&Iv::exact(j as f64));
                }
                (t.lo(), t.hi())
            })
            .collect()
    })
}

/// sin r and cos r by their Taylor polynomials of degree m − 1, m chosen so that the Lagrange
/// remainder ρ^m/m! (ρ ≥ |r|; every derivative of sin and cos is bounded by 1) is below the
/// arithmetic's precision, that bound added. At binary64 precision the coefficients 1/j!
/// come from [`inverse_factorial_table`], otherwise from divisions in `A`.
fn taylor_sin_cos<A: Arith>(r: &A) -> (A, A) {
    let rho = r.mag();
    if !rho.is_finite() {
        let unit = A::between(-1.0, 1.0);
        return (unit.clone(), unit);
    }
    let target = A::precision() / 16.0;
    // Terms r^j/j! for j = 0 … m − 1; remainder ρ^m/m!.
    let mut m = 2usize;
    let mut bound = rho * rho / 2.0;
    while bound > target {
        m += 1;
        bound *= rho / m as f64;
    }
    // ρ^m/m! as ∏ ρ/j, each product and quotient of non-negative numbers rounded up.
    let rem = (1..=m).fold(1.0f64, |t, j| up(up(t * rho) / j as f64));
    let r2 = r.square();
    let divided: Option<Vec<A>> = (A::precision() < 1e-17 || m > 64).then(|| {
        let mut inv_fact = vec![A::exact(1.0)];
        for j in 1..m {
            let next = inv_fact[j - 1].div(&A::exact(j as f64));
            inv_fact.push(next);
        }
        inv_fact
    });
    let inverse_factorial = |j: usize| match &divided {
        Some(v) => v[j].clone(),
        None => {
            let (lo, hi) = inverse_factorial_table()[j];
            A::between(lo, hi)
        }
    };
    // cos r = Σ (−1)^i r^{2i}/(2i)!, sin r = r Σ (−1)^i r^{2i}/(2i+1)!: Horner in r² from the
    // highest even (odd) power below m.
    let horner = |first: usize| {
        let mut acc = A::exact(0.0);
        let mut j = first;
        while j + 2 < m {
            j += 2;
        }
        loop {
            let c = inverse_factorial(j);
            let c = if (j / 2) % 2 == 1 { c.neg() } else { c };
            acc = c.add(&r2.mul(&acc));
            if j < 2 {
                break;
            }
            j -= 2;
        }
        acc
    };
    (r.mul(&horner(1)).widen(rem), horner(0).widen(rem))
}

/// The table points c_j = j/32 of `reduced_sin_cos`, |j| ≤ `TABLE_HALF`: they cover
/// |r| ≤ π/4 + 1/32.
const TABLE_STEP: f64 = 32.0;
const TABLE_HALF: usize = 26;

/// A real v as head + [tail_lo, tail_hi]: the head an `f64`, the tail's bounds tiny, so a
/// product with v is exact in its head and the tail adds about 2⁻¹⁰⁶ relative (a ball around
/// a single `f64` could not be tighter than half an ulp).
type Split = (f64, f64, f64);

/// [sin c_j] and [cos c_j] for c_j = j/32, j = −26 … 26, each as a [`Split`] of a 128-bit
/// enclosure (`taylor_sin_cos` in [`Big`]`<128>`): head = its lower bound rounded down,
/// tail = [lo − head, hi − head] rounded outward.
fn sin_cos_table() -> &'static [[Split; 2]] {
    static TABLE: std::sync::OnceLock<Vec<[Split; 2]>> = std::sync::OnceLock::new();
    let split = |x: &Big<128>| -> Split {
        let head = x.lo();
        let h = Rational::from_f64(head).expect("finite");
        let (lo, hi) = (x.lo_exact().expect("finite"), x.hi_exact().expect("finite"));
        (
            head,
            rational_to_f64_down(&Rational::from(lo - &h)),
            rational_to_f64_up(&Rational::from(hi - &h)),
        )
    };
    TABLE.get_or_init(|| {
        (0..=2 * TABLE_HALF)
            .map(|k| {
                let c = (k as f64 - TABLE_HALF as f64) / TABLE_STEP;
                let (s, co) = taylor_sin_cos(&Big::<128>::exact(c));
                [split(&s), split(&co)]
            })
            .collect()
    })
}

/// v·x for v given as a [`Split`]: head·x + tail·x.
fn split_mul<A: Arith>(&(head, lo, hi): &Split, x: &A) -> A {
    A::exact(head).mul(x).add(&A::between(lo, hi).mul(x))
}

/// sin r and cos r at binary64 precision: r = c + t with c = j/32 the nearest table point
/// (any c is sound; the nearest keeps |t| ≤ 1/64 + width, so the series is short), then
/// sin r = sin c·cos t + cos c·sin t and cos r = cos c·cos t − sin c·sin t.
fn reduced_sin_cos<A: Arith>(r: &A) -> (A, A) {
    let mid = 0.5 * (r.lo() + r.hi());
    let j = (mid * TABLE_STEP).round();
    if !j.is_finite() || j == 0.0 || j.abs() > TABLE_HALF as f64 {
        return taylor_sin_cos(r);
    }
    let [sc, cc] = &sin_cos_table()[(j as i64 + TABLE_HALF as i64) as usize];
    let (st, ct) = taylor_sin_cos(&r.sub(&A::exact(j / TABLE_STEP)));
    (
        split_mul(sc, &ct).add(&split_mul(cc, &st)),
        split_mul(cc, &ct).sub(&split_mul(sc, &st)),
    )
}

/// sin x and cos x: x − k·π/2 = r with k the nearest integer to x/(π/2) (any k is sound; the
/// nearest keeps |r| ≤ π/4 + width), sin r and cos r by `reduced_sin_cos` at binary64
/// precision and by `taylor_sin_cos` otherwise, then the quadrant.
pub fn sin_cos<A: Arith>(x: &A) -> (A, A) {
    let half_pi = A::pi().scale(0.5);
    let mid = 0.5 * (x.lo() + x.hi());
    let k = (mid / std::f64::consts::FRAC_PI_2).round();
    if !k.is_finite() || k.abs() > 1e15 {
        let unit = A::between(-1.0, 1.0);
        return (unit.clone(), unit);
    }
    let r = x.sub(&half_pi.scale(k));
    let (sin_r, cos_r) = if A::precision() >= 1e-17 {
        reduced_sin_cos(&r)
    } else {
        taylor_sin_cos(&r)
    };
    let q = (k as i64).rem_euclid(4);
    let (s, c) = match q {
        0 => (sin_r, cos_r),
        1 => (cos_r, sin_r.neg()),
        2 => (sin_r.neg(), cos_r.neg()),
        _ => (cos_r.neg(), sin_r),
    };
    (s, c)
}

/// tan x = sin x / cos x (the whole line where cos x may vanish).
pub fn tan<A: Arith>(x: &A) -> A {
    let (s, c) = sin_cos(x);
    s.div(&c)
}

/// π by Machin's formula π = 16 atan(1/5) − 4 atan(1/239), each atan by its series; cached per
/// precision.
pub(crate) fn machin_pi<const BITS: u32>() -> Big<BITS> {
    static CACHE: Mutex<BTreeMap<u32, (Rational, Rational)>> = Mutex::new(BTreeMap::new());
    if let Some((lo, hi)) = CACHE.lock().expect("pi cache").get(&BITS) {
        return Big::from_rationals(lo.clone(), hi.clone());
    }
    let one = Big::<BITS>::exact(1.0);
    let a = atan_series(&one.div(&Big::exact(5.0)));
    let b = atan_series(&one.div(&Big::exact(239.0)));
    let pi = a.scale(16.0).sub(&b.scale(4.0));
    let (lo, hi) = (
        pi.lo_exact().expect("finite").clone(),
        pi.hi_exact().expect("finite").clone(),
    );
    CACHE.lock().expect("pi cache").insert(BITS, (lo, hi));
    pi
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::certify::Iv;

    #[test]
    fn machin_pi_agrees_with_the_binary64_enclosure() {
        let p = Big::<256>::pi();
        let f = Iv::pi();
        assert!(p.lo() >= f.lo() && p.hi() <= f.hi(), "{p:?}");
        assert!(p.width() < 1e-74);
    }

    #[test]
    fn atan_contains_known_values() {
        // atan(1) = π/4, atan(√3) = π/3, atan(2 − √3) = π/12.
        let pi = Big::<256>::pi();
        let one = Big::<256>::exact(1.0);
        let three = Big::<256>::exact(3.0);
        let cases = [
            (one.clone(), pi.div(&Big::exact(4.0))),
            (three.sqrt(), pi.div(&Big::exact(3.0))),
            (
                Big::exact(2.0).sub(&three.sqrt()),
                pi.div(&Big::exact(12.0)),
            ),
        ];
        for (x, want) in cases {
            let got = atan(&x);
            assert!(got.lo() <= want.hi() && want.lo() <= got.hi());
            assert!(got.width() < 1e-70, "{}", got.width());
            let f = atan(&Iv::between(x.lo(), x.hi()));
            assert!(f.lo() <= want.lo() && want.hi() <= f.hi());
            assert!(f.width() < 1e-14, "{}", f.width());
        }
    }

    #[test]
    fn table_reduced_sin_cos_contain_the_256_bit_values() {
        // Every table point's neighbourhood (c = j/32 ± 1/64) and the quadrant reductions.
        let mut rng = crate::workload::Rng::new(17);
        for k in 0..400 {
            let x = if k < 106 {
                (k as f64 - 53.0) / 32.0 + rng.range(-1.0, 1.0) / 64.0
            } else {
                rng.range(-8.0, 8.0)
            };
            let (s, c) = sin_cos(&crate::certify::Ball::exact(x));
            let (bs, bc) = sin_cos(&Big::<256>::exact(x));
            assert!(s.lo() <= bs.lo() && bs.hi() <= s.hi(), "sin {x}");
            assert!(c.lo() <= bc.lo() && bc.hi() <= c.hi(), "cos {x}");
            // The reduction carries π's enclosure times x/(π/2).
            let tol = 2e-15 * x.abs().max(1.0);
            assert!(s.width() < tol && c.width() < tol, "{x}: {s:?} {c:?}");
        }
    }

    #[test]
    fn sin_cos_contain_known_values_and_libm() {
        let pi = Big::<256>::pi();
        let (s, c) = sin_cos(&pi.div(&Big::exact(6.0)));
        assert!(s.lo() <= 0.5 && 0.5 <= s.hi() && s.width() < 1e-70);
        let c2 = c.square();
        assert!(c2.lo() <= 0.75 && 0.75 <= c2.hi());
        for x in [-7.0, -1.3, 0.0, 0.2, 0.785, 1.6, 3.1, 12.5, 1000.0] {
            let (s, c) = sin_cos(&Iv::exact(x));
            let (bs, bc) = sin_cos(&Big::<256>::exact(x));
            assert!(s.lo() <= bs.lo() && bs.hi() <= s.hi(), "{x}");
            assert!(c.lo() <= bc.lo() && bc.hi() <= c.hi(), "{x}");
            // The reduction multiplies π's enclosure by x/(π/2).
            let tol = 1e-14 * x.abs().max(1.0);
            assert!((s.lo() - x.sin()).abs() < tol && (c.lo() - x.cos()).abs() < tol);
            assert!(s.width() < tol && c.width() < tol, "{x}");
        }
    }
}
