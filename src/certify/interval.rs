//! Interval arithmetic: the [`Arith`] interface the enclosure code is written against, and its
//! binary64 implementation [`Iv`] (round to nearest, then one step outward). The error model and
//! the soundness argument are in proofs/enclosures.md §1.

use std::fmt::Debug;

/// An interval arithmetic: every value is a closed interval `[lo, hi]` of reals, and every
/// operation returns an interval containing every result of the exact operation on members of
/// its operands (the *containment property*). `NaN` never appears: an operation whose bounds
/// cannot be computed returns the whole line.
pub trait Arith: Clone + Debug + Send + Sync {
    /// The exact value of an `f64` (finite).
    fn exact(v: f64) -> Self;
    /// The interval `[lo, hi]` (lo ≤ hi), read exactly.
    fn between(lo: f64, hi: f64) -> Self;
    /// A lower bound of the interval as an `f64` (rounded down).
    fn lo(&self) -> f64;
    /// An upper bound of the interval as an `f64` (rounded up).
    fn hi(&self) -> f64;
    /// `self + o`.
    fn add(&self, o: &Self) -> Self;
    /// `self − o`.
    fn sub(&self, o: &Self) -> Self;
    /// `self · o`.
    fn mul(&self, o: &Self) -> Self;
    /// `self / o`; the whole line when `o` contains 0.
    fn div(&self, o: &Self) -> Self;
    /// `√self` of the non-negative part (the whole line if `self` is entirely negative).
    fn sqrt(&self) -> Self;
    /// The smallest interval containing both.
    fn hull(&self, o: &Self) -> Self;
    /// `self` widened by `[−r, r]` (r ≥ 0): a remainder bound.
    fn widen(&self, r: f64) -> Self;
    /// An interval containing π.
    fn pi() -> Self;
    /// The relative precision of the arithmetic (2⁻⁵³ for binary64): series are summed until
    /// their remainder is below it.
    fn precision() -> f64;

    /// `−self`.
    fn neg(&self) -> Self {
        Self::exact(0.0).sub(self)
    }
    /// `self²` (non-negative even when the interval straddles 0).
    fn square(&self) -> Self {
        let m = self.mul(self);
        if self.lo() <= 0.0 && self.hi() >= 0.0 {
            m.hull(&Self::exact(0.0)).intersect_nonneg()
        } else {
            m
        }
    }
    /// The part of `self` at or above 0 (`self` must meet [0, ∞)).
    fn intersect_nonneg(&self) -> Self {
        if self.lo() >= 0.0 {
            self.clone()
        } else {
            Self::between(0.0, self.hi().max(0.0))
        }
    }
    /// `n · self` for a small integer `n` (exactly representable).
    fn scale(&self, n: f64) -> Self {
        self.mul(&Self::exact(n))
    }
    /// An upper bound of |x| over the interval.
    fn mag(&self) -> f64 {
        self.lo().abs().max(self.hi().abs())
    }
    /// Whether every member is > 0.
    fn positive(&self) -> bool {
        self.lo() > 0.0
    }
    /// Whether every member is < 0.
    fn negative(&self) -> bool {
        self.hi() < 0.0
    }
    /// max(self, o): the larger bound pairs, as an interval containing max(x, y) for all
    /// members x, y (one operand when it dominates, else the hull).
    fn max(&self, o: &Self) -> Self {
        if self.lo() >= o.hi() {
            self.clone()
        } else if o.lo() >= self.hi() {
            o.clone()
        } else {
            self.hull(o)
        }
    }
    /// The width hi − lo, rounded up.
    fn width(&self) -> f64 {
        (self.hi() - self.lo()).next_up()
    }
}

/// `[f(0), f(1)]`: a pair of components, with `f` inlined (`[0, 1].map(f)` leaves `f` a call).
#[inline(always)]
pub(crate) fn pair<T>(f: impl Fn(usize) -> T) -> [T; 2] {
    [f(0), f(1)]
}

/// A binary64 interval `[lo, hi]` with outward rounding: each bound is computed in round to
/// nearest, then moved one ulp outward on the side where the exact error term (TwoSum, or an
/// FMA for products, quotients and square roots) says the exact value lies, and not at all when
/// that term is 0; where an error term could underflow, one ulp outward on both sides
/// (proofs/enclosures.md §1, and proofs/intersection.md, "Outward rounding").
///
/// ```
/// use ptzcov::certify::{Arith, Iv};
/// let tenth = Iv::exact(1.0).div(&Iv::exact(10.0));
/// assert!(tenth.lo() < 0.1 && 0.1 < tenth.hi() || tenth.lo() <= 0.1 && 0.1 <= tenth.hi());
/// let third = Iv::exact(1.0).div(&Iv::exact(3.0)).scale(3.0);
/// assert!(third.lo() <= 1.0 && 1.0 <= third.hi());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Iv {
    lo: f64,
    hi: f64,
}

const ENTIRE: Iv = Iv {
    lo: f64::NEG_INFINITY,
    hi: f64::INFINITY,
};

fn down(x: f64) -> f64 {
    x.next_down()
}

fn up(x: f64) -> f64 {
    x.next_up()
}

/// Below this magnitude an error term computed by an FMA may itself underflow; the bounds are
/// then moved outward unconditionally.
const TINY: f64 = 1e-290;

/// The rounded value `r` of an exact result whose error `exact − r` has the sign of `err`
/// (an exactly computed error term), as the bounds `[lo, hi]`: r itself on the side the error
/// does not go. `err` must be exact in sign (proofs/enclosures.md §1).
fn directed(r: f64, err: f64) -> (f64, f64) {
    if err.is_nan() {
        (down(r), up(r))
    } else if err > 0.0 {
        (r, up(r))
    } else if err < 0.0 {
        (down(r), r)
    } else {
        (r, r)
    }
}

/// Lower and upper bounds of a + b: Knuth's TwoSum gives the exact error of the rounded sum.
fn sum_bounds(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    if !s.is_finite() {
        return (down(s), up(s));
    }
    let bb = s - a;
    directed(s, (a - (s - bb)) + (b - bb))
}

/// Bounds of a·b: a·b − p is exactly `fma(a, b, −p)` unless the product is tiny.
fn product_bounds(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    if !p.is_finite() || (p.abs() < TINY && p != 0.0) || (p == 0.0 && a != 0.0 && b != 0.0) {
        return (down(p), up(p));
    }
    directed(p, a.mul_add(b, -p))
}

/// Bounds of a/b (b ≠ 0): a − q·b is exactly `fma(−q, b, a)`, and a/b − q has its sign times
/// the sign of b.
fn quotient_bounds(a: f64, b: f64) -> (f64, f64) {
    let q = a / b;
    if !q.is_finite() || q.abs() < TINY || a.abs() < TINY {
        return (down(q), up(q));
    }
    let r = (-q).mul_add(b, a);
    directed(q, if b > 0.0 { r } else { -r })
}

impl Iv {
    /// A checked interval: NaN bounds (∞ − ∞, 0·∞) give the whole line.
    fn of(lo: f64, hi: f64) -> Iv {
        if lo.is_nan() || hi.is_nan() {
            ENTIRE
        } else {
            Iv { lo, hi }
        }
    }
}

impl Arith for Iv {
    fn exact(v: f64) -> Self {
        Iv { lo: v, hi: v }
    }
    fn between(lo: f64, hi: f64) -> Self {
        debug_assert!(lo <= hi, "[{lo}, {hi}]");
        Iv::of(lo, hi)
    }
    fn lo(&self) -> f64 {
        self.lo
    }
    fn hi(&self) -> f64 {
        self.hi
    }
    fn add(&self, o: &Self) -> Self {
        Iv::of(sum_bounds(self.lo, o.lo).0, sum_bounds(self.hi, o.hi).1)
    }
    fn sub(&self, o: &Self) -> Self {
        Iv::of(sum_bounds(self.lo, -o.hi).0, sum_bounds(self.hi, -o.lo).1)
    }
    fn mul(&self, o: &Self) -> Self {
        // The exact product's extremes are among the four end-point products, each bounded
        // both ways; 0·∞ (an unbounded factor) gives the whole line.
        let p = [
            (self.lo, o.lo),
            (self.lo, o.hi),
            (self.hi, o.lo),
            (self.hi, o.hi),
        ];
        if self.lo == self.hi && o.lo == o.hi {
            let (lo, hi) = product_bounds(self.lo, o.lo);
            return Iv::of(lo, hi);
        }
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for (a, b) in p {
            if (a * b).is_nan() {
                return ENTIRE;
            }
            let (l, h) = product_bounds(a, b);
            lo = lo.min(l);
            hi = hi.max(h);
        }
        Iv::of(lo, hi)
    }
    fn div(&self, o: &Self) -> Self {
        if o.lo <= 0.0 && o.hi >= 0.0 {
            return ENTIRE;
        }
        let q = [
            (self.lo, o.lo),
            (self.lo, o.hi),
            (self.hi, o.lo),
            (self.hi, o.hi),
        ];
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for (a, b) in q {
            if (a / b).is_nan() {
                return ENTIRE;
            }
            let (l, h) = quotient_bounds(a, b);
            lo = lo.min(l);
            hi = hi.max(h);
        }
        Iv::of(lo, hi)
    }
    fn sqrt(&self) -> Self {
        if self.hi < 0.0 {
            return ENTIRE;
        }
        // IEEE 754 square root is correctly rounded; x − r² = fma(−r, r, x) exactly.
        let root = |x: f64| {
            let r = x.sqrt();
            if !r.is_finite() || x < TINY {
                (down(r).max(0.0), up(r))
            } else {
                directed(r, (-r).mul_add(r, x))
            }
        };
        Iv::of(root(self.lo.max(0.0)).0, root(self.hi).1)
    }
    fn hull(&self, o: &Self) -> Self {
        Iv::of(self.lo.min(o.lo), self.hi.max(o.hi))
    }
    fn widen(&self, r: f64) -> Self {
        Iv::of(down(self.lo - r), up(self.hi + r))
    }
    fn pi() -> Self {
        // f64 π = 3.141592653589793115997963… < π = 3.141592653589793238462643… < next_up.
        Iv {
            lo: std::f64::consts::PI,
            hi: up(std::f64::consts::PI),
        }
    }
    fn precision() -> f64 {
        f64::EPSILON / 2.0
    }
    fn neg(&self) -> Self {
        Iv {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use rug::Rational;

    /// Whether `x` lies in the enclosure `e` (of either arithmetic), compared exactly.
    pub(crate) fn contains<A: Arith>(e: &A, x: &Rational) -> bool {
        Rational::from_f64(e.lo()).unwrap() <= *x && *x <= Rational::from_f64(e.hi()).unwrap()
    }

    #[test]
    fn operations_contain_the_exact_results() {
        let mut rng = crate::workload::Rng::new(5);
        let mut vals = vec![
            0.1,
            -3.7,
            1e-300,
            7e300,
            1.0 / 3.0,
            -2.5e-310,
            12345.678,
            0.0,
            3.0,
        ];
        // Random significands over a wide range of exponents, both signs.
        vals.extend((0..60).map(|k| {
            let e = (k % 30 - 15) * 20;
            (rng.range(-1.0, 1.0)) * 2f64.powi(e)
        }));
        for &a in &vals {
            for &b in &vals {
                let (ra, rb) = (
                    Rational::from_f64(a).unwrap(),
                    Rational::from_f64(b).unwrap(),
                );
                let (ia, ib) = (Iv::exact(a), Iv::exact(b));
                // An exact result stays a point (the error term is 0).
                if a == 3.0 && b == 0.1 {
                    assert!(ia.mul(&ib).width() > 0.0);
                }
                if (a, b) == (3.0, 3.0) {
                    assert_eq!(ia.mul(&ib), Iv::exact(9.0));
                    assert_eq!(ia.add(&ib).sqrt().mul(&Iv::exact(0.0)), Iv::exact(0.0));
                }
                assert!(contains(&ia.add(&ib), &Rational::from(&ra + &rb)));
                assert!(contains(&ia.sub(&ib), &Rational::from(&ra - &rb)));
                let m = ia.mul(&ib);
                if m.hi().is_finite() && m.lo().is_finite() {
                    assert!(contains(&m, &Rational::from(&ra * &rb)));
                }
                let q = ia.div(&ib);
                if q.hi().is_finite() && q.lo().is_finite() {
                    assert!(contains(&q, &Rational::from(&ra / &rb)), "{a}/{b}");
                }
            }
            if a >= 0.0 {
                let s = Iv::exact(a).sqrt();
                assert!(s.width() <= 2.0 * f64::EPSILON * a.sqrt() || a < 1e-290);
                let (lo, hi) = (
                    Rational::from_f64(s.lo()).unwrap(),
                    Rational::from_f64(s.hi()).unwrap(),
                );
                let ra = Rational::from_f64(a).unwrap();
                assert!(Rational::from(&lo * &lo) <= ra && ra <= Rational::from(&hi * &hi));
            }
        }
    }

    #[test]
    fn division_by_an_interval_containing_zero_is_unbounded() {
        let q = Iv::exact(1.0).div(&Iv::between(-1.0, 1.0));
        assert_eq!((q.lo(), q.hi()), (f64::NEG_INFINITY, f64::INFINITY));
    }
}
