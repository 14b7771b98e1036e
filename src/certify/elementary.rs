//! Rigorous elementary functions in any [`Arith`]: atan by argument halving and its alternating
//! series, sin and cos by reduction modulo π/2 and Taylor series with a Lagrange remainder, π by
//! Machin's formula. Every remainder is added to the interval as `widen`, so the containment
//! property carries over (proofs/enclosures.md §2).

use super::ball::{midpoint_radius, up};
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

/// [atan(j/128)] for j = 0 … 128 as binary64 bounds, from 128-bit enclosures built by the
/// chain atan(j/128) = atan((j − 1)/128) + atan(128/(128² + j(j − 1))) (the addition formula
/// with both arguments ≥ 0; the step, at most 1/128, by its series).
fn table() -> &'static [(f64, f64)] {
    static TABLE: std::sync::OnceLock<Vec<(f64, f64)>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let steps = ATAN_STEPS as usize;
        let mut c = Big::<128>::exact(0.0);
        (0..=steps)
            .map(|j| {
                if j > 0 {
                    let d = (steps * steps + j * (j - 1)) as f64;
                    c = c.add(&atan_series(&Big::exact(ATAN_STEPS).div(&Big::exact(d))));
                }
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
        return short_atan(x);
    }
    let cc = A::exact(c);
    let t = x.sub(&cc).div(&A::exact(1.0).add(&x.mul(&cc)));
    base.add(&short_atan(&t))
}

/// A short odd or even series c₀ + s·(c₁ + s·c₂) (s = t²) with binary64 coefficients: each
/// coefficient as the lower bound of its [`Iv`] enclosure, and `err` ≥ Σ (hi − lo) + the
/// bound of the evaluation's rounding (see `short_atan`, `short_sin_cos`).
struct Series {
    c: [f64; 3],
    err: f64,
}

impl Series {
    /// `ratios` = (n, d) of the coefficients n/d; `rounding` the relative rounding bound.
    fn new(ratios: [(f64, f64); 3], rounding: f64) -> Series {
        let iv = ratios.map(|(n, d)| Iv::exact(n).div(&Iv::exact(d)));
        Series {
            c: iv.map(|c| c.lo()),
            err: iv.iter().fold(rounding, |e, c| up(e + up(c.hi() - c.lo()))),
        }
    }

    /// c₀ + s·(c₁ + s·c₂) in binary64 (round to nearest).
    fn eval(&self, s: f64) -> f64 {
        self.c[0] + s * (self.c[1] + s * self.c[2])
    }
}

/// The three series of the table paths, built once: atan's (−1/3, 1/5, −1/7), sin's (−1/6,
/// 1/120, −1/5040) and 1 − cos's after its leading 1/2 (−1/24, 1/720, 0).
struct Coefficients {
    atan: Series,
    sin: Series,
    one_minus_cos: Series,
}

fn coefficients() -> &'static Coefficients {
    static C: std::sync::OnceLock<Coefficients> = std::sync::OnceLock::new();
    C.get_or_init(|| Coefficients {
        atan: Series::new([(-1.0, 3.0), (1.0, 5.0), (-1.0, 7.0)], 2f64.powi(-51)),
        sin: Series::new([(-1.0, 6.0), (1.0, 120.0), (-1.0, 5040.0)], 2f64.powi(-52)),
        one_minus_cos: Series::new([(0.5, 1.0), (-1.0, 24.0), (1.0, 720.0)], 2f64.powi(-50)),
    })
}

/// (a², a³, a⁶) for a ≥ 0, every product rounded up (upper bounds).
fn powers_up(a: f64) -> (f64, f64, f64) {
    let a2 = up(a * a);
    let a3 = up(a2 * a);
    (a2, a3, up(a3 * a3))
}

/// x widened by e, or x itself when e = 0 (`widen` rounds outward even then).
fn widened<A: Arith>(x: A, e: f64) -> A {
    if e == 0.0 { x } else { x.widen(e) }
}

/// A binary64 point t₀ of an enclosure and w ≥ |T − t₀| for every member T (w = 0 for a
/// point; [`midpoint_radius`]); `None` when the bounds are not finite.
fn center<A: Arith>(t: &A) -> Option<(f64, f64)> {
    let (m, w) = midpoint_radius(t.lo(), t.hi());
    w.is_finite().then_some((m, w))
}

/// The smallest |t₀| > 0 the point series take: above it no intermediate of theirs leaves the
/// normal range, so every rounding is relative.
const TINY: f64 = 1e-30;

/// atan t at binary64 precision for |t| ≤ 1/128, evaluated at a binary64 point t₀ of t:
/// t₀ + t₀³·(−1/3 + t₀²(1/5 − t₀²/7)) in binary64, with the bound (proofs/enclosures.md §2)
/// of its rounding and of the coefficients' (`Series::err`·|t₀|³), the alternating series'
/// remainder |t₀|⁹/9, and w ≥ |T − t₀| (atan is 1-Lipschitz). Wider or tiny arguments take
/// [`atan_series`].
fn short_atan<A: Arith>(t: &A) -> A {
    let rho = t.mag();
    let Some((t0, w)) = center(t).filter(|&(t0, _)| t0 == 0.0 || t0.abs() >= TINY) else {
        return atan_series(t);
    };
    if !rho.is_finite() || rho > 1.0 / 128.0 {
        return atan_series(t);
    }
    let a = t0.abs();
    let t2 = t0 * t0;
    let p = t2 * t0 * coefficients().atan.eval(t2);
    let (_, a3, a6) = powers_up(a);
    let err = up(up(a3 * coefficients().atan.err) + up(up(a6 * a3) / 9.0));
    widened(A::exact(t0).add(&A::exact(p)), up(err + w))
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

/// A real v as head + [tail_lo, tail_hi]: the head an `f64`, the tail's bounds tiny, so
/// v = head + tail carries about 2⁻¹⁰⁶ relative where a ball around a single `f64` could not
/// be tighter than half an ulp; `tail_max` ≥ |v − head|.
#[derive(Clone, Copy)]
struct Split {
    head: f64,
    tail: (f64, f64),
    tail_max: f64,
}

/// [sin c_j] and [cos c_j] for c_j = j/32, j = −26 … 26, each as a [`Split`] of a 128-bit
/// enclosure (from `taylor_sin_cos` of 1/32 in [`Big`]`<128>`): head = its lower bound rounded down,
/// tail = [lo − head, hi − head] rounded outward.
fn sin_cos_table() -> &'static [[Split; 2]] {
    static TABLE: std::sync::OnceLock<Vec<[Split; 2]>> = std::sync::OnceLock::new();
    let split = |x: &Big<128>| -> Split {
        let head = x.lo();
        let h = Rational::from_f64(head).expect("finite");
        let (lo, hi) = (x.lo_exact().expect("finite"), x.hi_exact().expect("finite"));
        let tail = (
            rational_to_f64_down(&Rational::from(lo - &h)),
            rational_to_f64_up(&Rational::from(hi - &h)),
        );
        Split {
            head,
            tail,
            tail_max: tail.0.abs().max(tail.1.abs()),
        }
    };
    TABLE.get_or_init(|| {
        // (sin, cos) of j/32 for j = 0 … 26 by rotations by 1/32 (the addition formulas), the
        // negative points by sin(−c) = −sin c, cos(−c) = cos c.
        let (s1, c1) = taylor_sin_cos(&Big::<128>::exact(1.0 / TABLE_STEP));
        let mut up_to = vec![(Big::<128>::exact(0.0), Big::<128>::exact(1.0))];
        for j in 1..=TABLE_HALF {
            let (s, c) = &up_to[j - 1];
            let next = (s.mul(&c1).add(&c.mul(&s1)), c.mul(&c1).sub(&s.mul(&s1)));
            up_to.push(next);
        }
        (0..=2 * TABLE_HALF)
            .map(|k| {
                let (s, c) = if k < TABLE_HALF {
                    let (s, c) = &up_to[TABLE_HALF - k];
                    (s.neg(), c.clone())
                } else {
                    up_to[k - TABLE_HALF].clone()
                };
                [split(&s), split(&c)]
            })
            .collect()
    })
}

/// Enclosures of sin T and 1 − cos T over the members T of t, at binary64 precision, for
/// |t| ≤ ρ ≤ 1/32, evaluated at a binary64 point t₀ of t: t₀ + t₀³·(−1/6 + t₀²(1/120 −
/// t₀²/5040)) and t₀²·(1/2 + t₀²(−1/24 + t₀²/720)) in binary64, with the bounds
/// (proofs/enclosures.md §2) of their rounding and of the coefficients' (`Series::err` times
/// |t₀|³, |t₀|²), the Lagrange remainders |t₀|⁹/9! (sin's degree-8 term is 0) and |t₀|⁸/8!
/// (cos's degree-7 term is 0), and the spread over the members: w ≥ |T − t₀| times the
/// Lipschitz bounds 1 (sin) and ρ (1 − cos, whose derivative sin is at most ρ there). `None`
/// for a wider or tiny t.
fn short_sin_cos<A: Arith>(t: &A) -> Option<(A, A)> {
    let rho = t.mag();
    let (t0, w) = center(t).filter(|&(t0, _)| t0 == 0.0 || t0.abs() >= TINY)?;
    if !rho.is_finite() || rho > 1.0 / 32.0 {
        return None;
    }
    let c = coefficients();
    let a = t0.abs();
    let t2 = t0 * t0;
    let sin = t2 * t0 * c.sin.eval(t2);
    let one_minus_cos = t2 * c.one_minus_cos.eval(t2);
    let (a2, a3, a6) = powers_up(a);
    // 1/9! and 1/8! rounded to nearest, then up: upper bounds.
    let (inv9, inv8) = (up(1.0 / 362_880.0), up(1.0 / 40_320.0));
    let sin_err = up(up(a3 * c.sin.err) + up(up(a6 * a3) * inv9));
    let cos_err = up(up(a2 * c.one_minus_cos.err) + up(up(a6 * a2) * inv8));
    Some((
        widened(A::exact(t0).add(&A::exact(sin)), up(sin_err + w)),
        widened(A::exact(one_minus_cos), up(cos_err + up(rho * w))),
    ))
}

/// sin r and cos r at binary64 precision: r = c + t with c = j/32 the nearest table point
/// (any c is sound; the nearest keeps |t| ≤ 1/64 + width, so the series is short), then
/// sin r = sin c + (cos c·sin t − sin c·(1 − cos t)) and
/// cos r = cos c − (sin c·sin t + cos c·(1 − cos t)), with each table value v = head + tail:
/// the products are formed with the exact heads, the tails' products bounded by
/// tail_max·(ρ, ρ²) (|sin t| ≤ ρ, 1 − cos t ≤ ρ², ρ ≥ |t|), and the head added last, once.
fn reduced_sin_cos<A: Arith>(r: &A) -> (A, A) {
    let mid = 0.5 * (r.lo() + r.hi());
    let j = (mid * TABLE_STEP).round();
    if !j.is_finite() || j.abs() > TABLE_HALF as f64 {
        return taylor_sin_cos(r);
    }
    let t = if j == 0.0 {
        r.clone()
    } else {
        r.sub(&A::exact(j / TABLE_STEP))
    };
    let Some((st, cm)) = short_sin_cos(&t) else {
        return taylor_sin_cos(r);
    };
    if j == 0.0 {
        return (st, A::exact(1.0).sub(&cm));
    }
    let [sc, cc] = &sin_cos_table()[(j as i64 + TABLE_HALF as i64) as usize];
    let rho = t.mag();
    let (hs, hc) = (A::exact(sc.head), A::exact(cc.head));
    let with = |v: &Split, small: A, first: f64, second: f64| {
        let err = up(up(first * rho) + up(second * up(rho * rho)));
        let tail = A::between(v.tail.0, v.tail.1);
        A::exact(v.head).add(&tail.add(&small).widen(err))
    };
    (
        with(sc, hc.mul(&st).sub(&hs.mul(&cm)), cc.tail_max, sc.tail_max),
        with(
            cc,
            hs.mul(&st).add(&hc.mul(&cm)).neg(),
            sc.tail_max,
            cc.tail_max,
        ),
    )
}

/// sin x and cos x. At binary64 precision an x within the table's range (|x| ≤ 26/32 at the
/// midpoint) goes to `reduced_sin_cos` directly; otherwise x − k·π/2 = r with k the nearest
/// integer to x/(π/2) (any k is sound; the nearest keeps |r| ≤ π/4 + width), sin r and cos r
/// by `reduced_sin_cos` at binary64 precision and by `taylor_sin_cos` otherwise, then the
/// quadrant.
pub fn sin_cos<A: Arith>(x: &A) -> (A, A) {
    let binary64 = A::precision() >= 1e-17;
    let mid = 0.5 * (x.lo() + x.hi());
    if binary64 && mid.abs() <= TABLE_HALF as f64 / TABLE_STEP {
        return reduced_sin_cos(x);
    }
    let k = (mid / std::f64::consts::FRAC_PI_2).round();
    if !k.is_finite() || k.abs() > 1e15 {
        let unit = A::between(-1.0, 1.0);
        return (unit.clone(), unit);
    }
    let r = x.sub(&A::pi().scale(0.5).scale(k));
    let (sin_r, cos_r) = if binary64 {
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

    #[test]
    fn point_series_contain_the_256_bit_values_within_a_few_ulps() {
        // (12 ulps for sin and cos: at x = 1/64, t = −1/64 from c = 1/32, sin x is half of
        // sin c and the corrections' roundings count at its double scale.) Random points of the table range, of the table points' neighbourhoods, tiny and
        // negative ones, and intervals around them (the spread w of `center`), in both
        // binary64 arithmetics; atan on [−1, 1].
        use crate::certify::Ball;
        let mut rng = crate::workload::Rng::new(23);
        let ulp = |v: f64| v.abs().max(f64::MIN_POSITIVE).next_up() - v.abs();
        let tiny = [
            0.0,
            1e-300,
            -1e-31,
            1e-30,
            3e-20,
            -1e-9,
            1.0 / 32.0,
            1.0 / 64.0,
        ];
        for k in 0..1500 {
            let x = match k {
                k if k < tiny.len() => tiny[k],
                k if k < 600 => (k % 53) as f64 / 32.0 - 0.8125 + rng.range(-1.0, 1.0) / 64.0,
                _ => rng.range(-0.83, 0.83),
            };
            let y = rng.range(-1.0, 1.0);
            let (bs, bc) = sin_cos(&Big::<256>::exact(x));
            let ba = atan(&Big::<256>::exact(y));
            let within = |got: &dyn Fn() -> [f64; 2], want: &Big<256>, ulps: f64| {
                let [lo, hi] = got();
                assert!(lo <= want.lo() && want.hi() <= hi, "{x} {y}: [{lo}, {hi}]");
                // Below the point series' range (|x| < 10⁻³⁰) the general path's balls keep a
                // radius floor of 10⁻¹⁵⁰.
                let tol = ulps * ulp(want.lo()).max(1e-149);
                assert!(
                    hi - lo <= tol,
                    "{x} {y}: [{lo}, {hi}] {} ulps",
                    (hi - lo) / ulp(want.lo())
                );
            };
            let (s, c) = sin_cos(&Ball::exact(x));
            within(&|| [s.lo(), s.hi()], &bs, 12.0);
            within(&|| [c.lo(), c.hi()], &bc, 12.0);
            let (s, c) = sin_cos(&Iv::exact(x));
            within(&|| [s.lo(), s.hi()], &bs, 12.0);
            within(&|| [c.lo(), c.hi()], &bc, 12.0);
            let a = atan(&Ball::exact(y));
            within(&|| [a.lo(), a.hi()], &ba, 10.0);
            let a = atan(&Iv::exact(y));
            within(&|| [a.lo(), a.hi()], &ba, 10.0);
            // Intervals: every member's value is inside; the ends and the middle are checked.
            let w = x.abs().max(1e-3) * 1e-12;
            let (s, c) = sin_cos(&Ball::between(x - w, x + w));
            let a = atan(&Iv::between(y - w, y + w));
            for z in [x - w, x, x + w] {
                let (zs, zc) = sin_cos(&Big::<256>::exact(z));
                assert!(s.lo() <= zs.lo() && zs.hi() <= s.hi(), "sin [{x} ± {w}]");
                assert!(c.lo() <= zc.lo() && zc.hi() <= c.hi(), "cos [{x} ± {w}]");
            }
            for z in [y - w, y, y + w] {
                let za = atan(&Big::<256>::exact(z));
                assert!(a.lo() <= za.lo() && za.hi() <= a.hi(), "atan [{y} ± {w}]");
            }
        }
    }

    #[test]
    fn tables_enclose_the_256_bit_values_to_an_ulp() {
        // The chained 128-bit tables: every atan(j/128) within one ulp, every sin and cos of
        // j/32 as head + a tail narrower than 2⁻¹⁰⁰, containing the 256-bit values.
        for (j, &(lo, hi)) in table().iter().enumerate() {
            let want = atan(&Big::<256>::exact(j as f64 / ATAN_STEPS));
            assert!(
                lo <= want.lo() && want.hi() <= hi && hi <= lo.next_up(),
                "atan {j}"
            );
        }
        for (k, pair) in sin_cos_table().iter().enumerate() {
            let c = (k as f64 - TABLE_HALF as f64) / TABLE_STEP;
            if c == 0.0 {
                // sin 0 = 0 and cos 0 = 1, exactly (the 256-bit reference is a little wider).
                let exact = pair.map(|v| (v.head, v.tail));
                assert_eq!(exact, [(0.0, (0.0, 0.0)), (1.0, (0.0, 0.0))]);
                continue;
            }
            let (s, co) = sin_cos(&Big::<256>::exact(c));
            for (v, want) in pair.iter().zip([s, co]) {
                let head = Big::<256>::exact(v.head);
                let lo = head.add(&Big::exact(v.tail.0));
                let hi = head.add(&Big::exact(v.tail.1));
                assert!(lo.lo_exact() <= want.lo_exact(), "{c}");
                assert!(want.hi_exact() <= hi.hi_exact(), "{c}");
                assert!(v.tail.1 - v.tail.0 < 2f64.powi(-100), "{c}");
                assert!(v.tail.0.abs().max(v.tail.1.abs()) <= v.tail_max, "{c}");
            }
        }
    }
}
