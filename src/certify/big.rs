//! [`Big`]: multi-precision interval arithmetic on exact rationals (`rug::Rational`, no MPFR),
//! each bound rounded outward to `BITS` significant bits after every operation. It refines the
//! comparisons the binary64 enclosures leave undecided and is the tests' ≥ 200-bit reference
//! (proofs/enclosures.md §1).

use super::elementary;
use super::interval::Arith;
use crate::kernel::{rational_to_f64_down as to_f64_down, rational_to_f64_up as to_f64_up};
use rug::ops::DivRounding;
use rug::{Integer, Rational};
use std::cmp::Ordering;

/// An interval with rational bounds of at most `BITS` significant bits (`lo ≤ hi`); `None`
/// bounds are −∞ / +∞.
///
/// ```
/// use ptzcov::certify::{Arith, Big};
/// let pi = Big::<256>::pi();
/// assert!(pi.width() < 1e-70 && pi.lo() <= std::f64::consts::PI.next_up());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Big<const BITS: u32> {
    lo: Option<Rational>,
    hi: Option<Rational>,
}

/// `x` rounded down (`up = false`) or up to `bits` significant bits: ⌊x·2^s⌋·2^−s (or ⌈·⌉)
/// with s chosen so the integer has about `bits` bits. Exact integer division, so the result
/// bounds `x` whatever s is.
pub(crate) fn round(x: Rational, bits: u32, up: bool) -> Rational {
    if x.cmp0() == Ordering::Equal {
        return x;
    }
    let (num, den) = x.into_numer_denom();
    let shift = bits as i64 - (num.significant_bits() as i64 - den.significant_bits() as i64);
    let (n, d) = if shift >= 0 {
        (num << shift as u32, den)
    } else {
        (num, den << (-shift) as u32)
    };
    let q = Rational::from(if up { n.div_ceil(d) } else { n.div_floor(d) });
    if shift >= 0 {
        q >> shift as u32
    } else {
        q << (-shift) as u32
    }
}

impl<const BITS: u32> Big<BITS> {
    /// The interval `[lo, hi]` of exact rationals, rounded outward to `BITS` bits.
    pub fn from_rationals(lo: Rational, hi: Rational) -> Self {
        debug_assert!(lo <= hi);
        Big {
            lo: Some(round(lo, BITS, false)),
            hi: Some(round(hi, BITS, true)),
        }
    }

    /// The exact lower bound (`None`: −∞).
    pub fn lo_exact(&self) -> Option<&Rational> {
        self.lo.as_ref()
    }

    /// The exact upper bound (`None`: +∞).
    pub fn hi_exact(&self) -> Option<&Rational> {
        self.hi.as_ref()
    }

    fn entire() -> Self {
        Big { lo: None, hi: None }
    }

    fn bounded(lo: Rational, hi: Rational) -> Self {
        Big::from_rationals(lo, hi)
    }

    fn both(&self) -> Option<(&Rational, &Rational)> {
        Some((self.lo.as_ref()?, self.hi.as_ref()?))
    }
}

impl<const BITS: u32> Arith for Big<BITS> {
    fn exact(v: f64) -> Self {
        let r = Rational::from_f64(v).expect("finite");
        Big {
            lo: Some(r.clone()),
            hi: Some(r),
        }
    }
    fn between(lo: f64, hi: f64) -> Self {
        Big {
            lo: Rational::from_f64(lo),
            hi: Rational::from_f64(hi),
        }
    }
    fn lo(&self) -> f64 {
        self.lo.as_ref().map_or(f64::NEG_INFINITY, to_f64_down)
    }
    fn hi(&self) -> f64 {
        self.hi.as_ref().map_or(f64::INFINITY, to_f64_up)
    }
    fn add(&self, o: &Self) -> Self {
        let lo = match (&self.lo, &o.lo) {
            (Some(a), Some(b)) => Some(round(Rational::from(a + b), BITS, false)),
            _ => None,
        };
        let hi = match (&self.hi, &o.hi) {
            (Some(a), Some(b)) => Some(round(Rational::from(a + b), BITS, true)),
            _ => None,
        };
        Big { lo, hi }
    }
    fn sub(&self, o: &Self) -> Self {
        self.add(&o.neg())
    }
    fn mul(&self, o: &Self) -> Self {
        let (Some((a, b)), Some((c, d))) = (self.both(), o.both()) else {
            return Big::entire();
        };
        let p = [
            Rational::from(a * c),
            Rational::from(a * d),
            Rational::from(b * c),
            Rational::from(b * d),
        ];
        let lo = p.iter().min().expect("four").clone();
        let hi = p.iter().max().expect("four").clone();
        Big::bounded(lo, hi)
    }
    fn div(&self, o: &Self) -> Self {
        let (Some((a, b)), Some((c, d))) = (self.both(), o.both()) else {
            return Big::entire();
        };
        if c.cmp0() != Ordering::Greater && d.cmp0() != Ordering::Less {
            return Big::entire();
        }
        let q = [
            Rational::from(a / c),
            Rational::from(a / d),
            Rational::from(b / c),
            Rational::from(b / d),
        ];
        let lo = q.iter().min().expect("four").clone();
        let hi = q.iter().max().expect("four").clone();
        Big::bounded(lo, hi)
    }
    fn sqrt(&self) -> Self {
        let Some(hi) = &self.hi else {
            return Big::entire();
        };
        if hi.cmp0() == Ordering::Less {
            return Big::entire();
        }
        let lo = self
            .lo
            .as_ref()
            .filter(|l| l.cmp0() == Ordering::Greater)
            .map_or(Rational::new(), |l| sqrt_rational(l, BITS + 8, false));
        Big::bounded(lo, sqrt_rational(hi, BITS + 8, true))
    }
    fn hull(&self, o: &Self) -> Self {
        let lo = match (&self.lo, &o.lo) {
            (Some(a), Some(b)) => Some(a.min(b).clone()),
            _ => None,
        };
        let hi = match (&self.hi, &o.hi) {
            (Some(a), Some(b)) => Some(a.max(b).clone()),
            _ => None,
        };
        Big { lo, hi }
    }
    fn widen(&self, r: f64) -> Self {
        self.add(&Big::between(-r, r))
    }
    fn pi() -> Self {
        elementary::machin_pi()
    }
    fn precision() -> f64 {
        2f64.powi(-(BITS as i32))
    }
    fn width(&self) -> f64 {
        match self.both() {
            Some((lo, hi)) => to_f64_up(&Rational::from(hi - lo)),
            None => f64::INFINITY,
        }
    }
    fn neg(&self) -> Self {
        Big {
            lo: self.hi.as_ref().map(|h| Rational::from(-h)),
            hi: self.lo.as_ref().map(|l| Rational::from(-l)),
        }
    }
}

/// √x (x > 0) rounded down or up, to about `bits` bits: with x = n/d, √x = √(n·d)/d, and the
/// integer square root of n·d·4^s bounds √(n·d)·2^s from below (plus one from above).
fn sqrt_rational(x: &Rational, bits: u32, up: bool) -> Rational {
    let (num, den) = (x.numer(), x.denom());
    let nd = Integer::from(num * den);
    let s = (bits as i64 - nd.significant_bits() as i64 / 2).max(0) as u32;
    let scaled = Integer::from(&nd << (2 * s));
    let r = Integer::from(scaled.sqrt_ref());
    let r = if up && Integer::from(&r * &r) != scaled {
        r + 1u32
    } else {
        r
    };
    Rational::from((r, Integer::from(den << s)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounding_bounds_the_value() {
        let x = Rational::from((1, 3));
        let lo = round(x.clone(), 64, false);
        let hi = round(x.clone(), 64, true);
        assert!(lo < x && x < hi);
        assert!(Rational::from(&hi - &lo) < (1, 1u64 << 62));
        let big = Rational::from((Integer::from(7) << 400u32, 3));
        let (l, h) = (round(big.clone(), 30, false), round(big.clone(), 30, true));
        assert!(l < big && big < h);
    }

    #[test]
    fn square_roots_bound_the_value() {
        for v in [2.0, 1e-300, 7.5e300, 0.25] {
            let s = Big::<256>::exact(v).sqrt();
            let (l, h) = s.both().unwrap();
            let x = Rational::from_f64(v).unwrap();
            assert!(
                Rational::from(l * l) <= x && x <= Rational::from(h * h),
                "{v}"
            );
            assert!(
                s.width() <= 1e-70 * v.sqrt().max(1e-200),
                "{v}: {}",
                s.width()
            );
        }
    }
}
