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

/// A binary64 interval `[lo, hi]` with outward rounding: each bound is computed in round to
/// nearest, then moved one ulp outward (proofs/enclosures.md §1; the same argument as the
/// kernel's filter, proofs/intersection.md, "Outward rounding").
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
        Iv::of(down(self.lo + o.lo), up(self.hi + o.hi))
    }
    fn sub(&self, o: &Self) -> Self {
        Iv::of(down(self.lo - o.hi), up(self.hi - o.lo))
    }
    fn mul(&self, o: &Self) -> Self {
        // The exact product's extremes are among the four end-point products; each is rounded
        // both ways. An exact zero factor gives an exact zero (no 0·∞ here: bounds are finite
        // or the product is taken as unbounded).
        let p = [
            self.lo * o.lo,
            self.lo * o.hi,
            self.hi * o.lo,
            self.hi * o.hi,
        ];
        if p.iter().any(|x| x.is_nan()) {
            return ENTIRE;
        }
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for x in p {
            lo = lo.min(x);
            hi = hi.max(x);
        }
        Iv::of(down(lo), up(hi))
    }
    fn div(&self, o: &Self) -> Self {
        if o.lo <= 0.0 && o.hi >= 0.0 {
            return ENTIRE;
        }
        let q = [
            self.lo / o.lo,
            self.lo / o.hi,
            self.hi / o.lo,
            self.hi / o.hi,
        ];
        if q.iter().any(|x| x.is_nan()) {
            return ENTIRE;
        }
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for x in q {
            lo = lo.min(x);
            hi = hi.max(x);
        }
        Iv::of(down(lo), up(hi))
    }
    fn sqrt(&self) -> Self {
        if self.hi < 0.0 {
            return ENTIRE;
        }
        // IEEE 754 square root is correctly rounded.
        Iv::of(down(self.lo.max(0.0).sqrt()).max(0.0), up(self.hi.sqrt()))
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
mod tests {
    use super::*;
    use rug::Rational;

    fn contains(iv: &Iv, x: &Rational) -> bool {
        Rational::from_f64(iv.lo()).unwrap() <= *x && *x <= Rational::from_f64(iv.hi()).unwrap()
    }

    #[test]
    fn operations_contain_the_exact_results() {
        let vals = [0.1, -3.7, 1e-300, 7e300, 1.0 / 3.0, -2.5e-310, 12345.678];
        for &a in &vals {
            for &b in &vals {
                let (ra, rb) = (
                    Rational::from_f64(a).unwrap(),
                    Rational::from_f64(b).unwrap(),
                );
                let (ia, ib) = (Iv::exact(a), Iv::exact(b));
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
