//! Real algebraic numbers given by an isolating interval of a square-free integer polynomial:
//! root isolation (Sturm), refinement by quadratic interval refinement (a secant guess checked by
//! signs, so the interval shrinks by up to 2⁵² per step instead of 2 per bisection), and exact
//! comparison. The procedure is in proofs/intersection.md ("The exact path").

use super::exact::{self, ZPoly, degree, divrem, gcd, root_bound, sign_variations, sturm_sequence};
use rug::ops::Pow;
use rug::{Integer, Rational};
use std::cmp::Ordering;
use std::sync::Arc;

/// The most bits one refinement step may gain (a bound on the size of one step's arithmetic).
const MAX_STEP: u32 = 1 << 14;

/// A real algebraic number: the unique root of the square-free `poly` in the closed interval
/// `[lo, hi]`. Either `lo == hi` (the root is that rational) or `poly` has opposite non-zero signs
/// at `lo` and `hi`.
#[derive(Debug, Clone)]
pub(crate) struct RealAlg {
    poly: Arc<ZPoly>,
    lo: Rational,
    hi: Rational,
    /// d^deg·poly at `lo` and `hi` (see [`ZPoly::value_at`]); zero for a rational value.
    lo_value: Integer,
    hi_value: Integer,
    /// log₂ of the number of pieces the next refinement step cuts the interval into.
    step: u32,
}

impl RealAlg {
    /// The rational number `x`.
    pub fn rational(x: Rational) -> Self {
        let poly = Arc::new(ZPoly::primitive(&[Rational::from(-&x), Rational::from(1)]));
        RealAlg {
            poly,
            lo: x.clone(),
            hi: x,
            lo_value: Integer::new(),
            hi_value: Integer::new(),
            step: 1,
        }
    }

    /// The root of square-free `poly` in `[lo, hi]`, where the caller knows there is exactly one.
    pub fn from_isolating(poly: Arc<ZPoly>, lo: Rational, hi: Rational) -> Self {
        let (lo_value, hi_value) = (poly.value_at(&lo), poly.value_at(&hi));
        if lo_value.cmp0() == Ordering::Equal {
            return RealAlg::rational(lo);
        }
        if hi_value.cmp0() == Ordering::Equal {
            return RealAlg::rational(hi);
        }
        RealAlg {
            poly,
            lo,
            hi,
            lo_value,
            hi_value,
            step: 1,
        }
    }

    /// The lower end of the isolating interval.
    pub fn lo(&self) -> &Rational {
        &self.lo
    }

    /// The upper end of the isolating interval.
    pub fn hi(&self) -> &Rational {
        &self.hi
    }

    /// Whether the value is the rational `lo == hi`.
    pub fn is_rational(&self) -> bool {
        self.lo == self.hi
    }

    fn lo_sign(&self) -> Ordering {
        self.lo_value.cmp0()
    }

    /// One step of quadratic interval refinement (Abbott): cut `[lo, hi]` into 2^step pieces,
    /// guess the piece holding the root by the secant through the end values, and check it by
    /// signs. A right guess doubles `step` (near a simple root the secant's error is quadratic
    /// in the width, so the bits gained double each step), a wrong one halves it, down to
    /// bisection; either way the interval shrinks to a part where the sign changes.
    fn refine_step(&mut self) {
        if self.is_rational() {
            return;
        }
        let k = self.step.max(1);
        let pieces = Integer::from(1) << k;
        // The secant's zero lies at the fraction |f(lo)| / (|f(lo)| + |f(hi)|) of the interval,
        // with f(x) = value(x) / denom(x)^deg.
        let deg = self.poly.degree() as u32;
        let a = Integer::from(self.lo_value.abs_ref()) * Integer::from(self.hi.denom().pow(deg));
        let b = Integer::from(self.hi_value.abs_ref()) * Integer::from(self.lo.denom().pow(deg));
        let total = Integer::from(&a + &b);
        let guess = Integer::from(&a * &pieces) / total;
        let last = Integer::from(&pieces - 1u32);
        let j = guess.min(last.clone());
        let width = Rational::from(&self.hi - &self.lo);
        let at = |i: &Integer| Rational::from(&width * i) / &pieces + &self.lo;
        // The two ends of the guessed piece (lo and hi themselves when it is the first or last).
        let left = (j > 0).then(|| at(&j));
        let right = (j < last).then(|| at(&Integer::from(&j + 1u32)));
        let lo_sign = self.lo_sign();
        let mut hit = true;
        if let Some(x) = left {
            let v = self.poly.value_at(&x);
            if v.cmp0() == Ordering::Equal {
                *self = RealAlg::rational(x);
                return;
            }
            if v.cmp0() == lo_sign {
                self.lo = x;
                self.lo_value = v;
            } else {
                (self.hi, self.hi_value, hit) = (x, v, false);
            }
        }
        if let Some(x) = right.filter(|_| hit) {
            let v = self.poly.value_at(&x);
            if v.cmp0() == Ordering::Equal {
                *self = RealAlg::rational(x);
                return;
            }
            if v.cmp0() == lo_sign {
                (self.lo, self.lo_value, hit) = (x, v, false);
            } else {
                self.hi = x;
                self.hi_value = v;
            }
        }
        // A bisection (k = 1) always halves the interval: count it as a hit.
        self.step = if hit || k == 1 {
            (2 * k).min(MAX_STEP)
        } else {
            (k / 2).max(1)
        };
    }

    /// Shrinks the interval to width at most `w`.
    pub fn refine_to(&mut self, w: &Rational) {
        while !self.is_rational() && Rational::from(&self.hi - &self.lo) > *w {
            self.refine_step();
        }
    }

    /// Shrinks the interval to width at most max(1, |value|)·2^−bits.
    pub fn refine_bits(&mut self, bits: u32) {
        let w = relative_width(&self.midpoint(), bits);
        self.refine_to(&w);
    }

    /// Replaces the interval by the part on the root's side of `x`, or by `x` itself when it is
    /// the root; `x` must lie in `[lo, hi]`.
    fn restrict_at(&mut self, x: Rational) {
        let v = self.poly.value_at(&x);
        match v.cmp0() {
            Ordering::Equal => *self = RealAlg::rational(x),
            s if s == self.lo_sign() => {
                self.lo = x;
                self.lo_value = v;
            }
            _ => {
                self.hi = x;
                self.hi_value = v;
            }
        }
    }

    /// Whether the root lies in the closed interval `[a, b]`, a subinterval of `[lo, hi]`.
    fn root_in(&self, a: &Rational, b: &Rational) -> bool {
        if self.is_rational() {
            return *a <= self.lo && self.lo <= *b;
        }
        let (sa, sb) = (self.poly.sign_at(a), self.poly.sign_at(b));
        sa == 0 || sb == 0 || sa != sb
    }

    fn shrink_to(&mut self, a: &Rational, b: &Rational) {
        if !self.is_rational() && *a > self.lo {
            self.restrict_at(a.clone());
        }
        if !self.is_rational() && *b < self.hi {
            self.restrict_at(b.clone());
        }
    }

    /// Exact comparison of two real algebraic numbers.
    pub fn cmp(&self, other: &RealAlg) -> Ordering {
        let (mut x, mut y) = (self.clone(), other.clone());
        let mut common: Option<ZPoly> = None;
        loop {
            if x.hi < y.lo {
                return Ordering::Less;
            }
            if y.hi < x.lo {
                return Ordering::Greater;
            }
            if x.is_rational() && y.is_rational() {
                return x.lo.cmp(&y.lo);
            }
            // Both roots in the overlap J and a common factor vanishing in J: equal.
            let a = (&x.lo).max(&y.lo).clone();
            let b = (&x.hi).min(&y.hi).clone();
            let (xin, yin) = (x.root_in(&a, &b), y.root_in(&a, &b));
            if xin && yin {
                let g = common.get_or_insert_with(|| {
                    let g = gcd(&x.poly.to_rational(), &y.poly.to_rational());
                    ZPoly::primitive(&g)
                });
                if g.degree() > 0 {
                    let (sa, sb) = (g.sign_at(&a), g.sign_at(&b));
                    if sa == 0 || sb == 0 || sa != sb {
                        return Ordering::Equal;
                    }
                }
                x.shrink_to(&a, &b);
                y.shrink_to(&a, &b);
            }
            // A root outside the closed overlap has positive distance from it, and distinct
            // roots positive distance from each other: refining separates the intervals.
            x.refine_step();
            y.refine_step();
        }
    }

    /// A rational approximation: the midpoint.
    pub fn midpoint(&self) -> Rational {
        Rational::from(&self.lo + &self.hi) / 2u32
    }
}

/// The real roots of square-free non-constant `p`, increasing, each as a [`RealAlg`].
pub(crate) fn isolate_real_roots(p: &[Rational]) -> Vec<RealAlg> {
    let mut out = Vec::new();
    let mut rest = exact::trim(p.to_vec());
    // Rational roots met at bisection points are deflated away, so the Sturm invariant
    // (no root at an interval end) holds for what remains.
    'restart: loop {
        match degree(&rest) {
            None | Some(0) => break,
            Some(1) => {
                out.push(RealAlg::rational(-Rational::from(&rest[0] / &rest[1])));
                break;
            }
            _ => {}
        }
        let shared = Arc::new(ZPoly::primitive(&rest));
        let seq = sturm_sequence(&rest);
        let bound = root_bound(&rest);
        let lo = Rational::from(-&bound);
        let mut stack = vec![(
            lo.clone(),
            bound.clone(),
            sign_variations(&seq, &lo),
            sign_variations(&seq, &bound),
        )];
        let mut found = Vec::new();
        while let Some((a, b, va, vb)) = stack.pop() {
            match va - vb {
                0 => continue,
                1 => {
                    found.push(RealAlg::from_isolating(shared.clone(), a, b));
                    continue;
                }
                _ => {}
            }
            let m = Rational::from(&a + &b) / 2u32;
            if shared.sign_at(&m) == 0 {
                out.push(RealAlg::rational(m.clone()));
                rest = divrem(&rest, &[Rational::from(-&m), Rational::from(1)]).0;
                continue 'restart;
            }
            let vm = sign_variations(&seq, &m);
            stack.push((m.clone(), b, vm, vb));
            stack.push((a, m, va, vm));
        }
        out.extend(found);
        break;
    }
    out.sort_by(|x, y| x.cmp(y));
    out
}

/// A refinement width relative to magnitude: max(1, |x|)·2^−bits.
pub(crate) fn relative_width(x: &Rational, bits: u32) -> Rational {
    let mag = Rational::from(x.abs_ref()).max(Rational::from(1));
    mag >> bits
}
