//! [`Ball`]: binary64 midpoint–radius arithmetic, the fast [`Arith`] of the certified step.
//! A value is a midpoint v and a radius r with |X − v| ≤ r; each operation computes v in round
//! to nearest and bounds the new radius from the operands' radii and the rounding of v (the
//! exact TwoSum error for sums, half an ulp of v otherwise, the smallest subnormal below the
//! normal range), every term of the bound rounded upward
//! (proofs/enclosures.md §1).

use super::interval::Arith;

/// A binary64 ball `v ± r`.
///
/// ```
/// use ptzcov::certify::{Arith, Ball};
/// let x = Ball::exact(1.0).div(&Ball::exact(3.0)).scale(3.0);
/// assert!(x.lo() <= 1.0 && 1.0 <= x.hi() && x.width() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ball {
    v: f64,
    r: f64,
}

const ENTIRE: Ball = Ball {
    v: 0.0,
    r: f64::INFINITY,
};

/// The next float above `x`. For +0 and the positive finite floats (bit patterns below +∞'s)
/// the order of the floats is that of their bit patterns, so it is the next bit pattern; the
/// rest (negatives, −0, +∞, NaN) take `next_up`.
#[inline]
pub(crate) fn up(x: f64) -> f64 {
    let bits = x.to_bits();
    if bits < f64::INFINITY.to_bits() {
        f64::from_bits(bits + 1)
    } else {
        x.next_up()
    }
}

#[inline]
fn down(x: f64) -> f64 {
    x.next_down()
}

/// An upper bound of the rounding error of a round-to-nearest result `v`: half the gap to the
/// next float away from 0 (exact: a power of two), or the smallest subnormal in the subnormal
/// range (where half of it would round to 0).
#[inline]
fn ulp(v: f64) -> f64 {
    let a = v.abs();
    if a >= 1e-290 {
        // |v| ∈ [2^e, 2^(e+1)) (or not finite): the gap is 2^(e−52), and 2^e is v's bit
        // pattern with the sign and fraction cleared; times 2⁻⁵³ exactly (e ≥ −964 keeps it
        // normal). An infinite v gives +∞.
        f64::from_bits(a.to_bits() & EXPONENT) * HALF_EPSILON
    } else {
        // Below the normal range the error is at most 2⁻¹⁰⁷⁵; RADIUS_FLOOR bounds it and keeps
        // subnormals out of the radius arithmetic.
        RADIUS_FLOOR
    }
}

/// The exponent field of a binary64.
const EXPONENT: u64 = 0x7ff0_0000_0000_0000;
/// 2⁻⁵³.
const HALF_EPSILON: f64 = f64::EPSILON / 2.0;

/// a + b and an upper bound of its rounding error: Knuth's TwoSum error, exact unless the sum
/// overflows (then the ball is unbounded anyway).
#[inline]
fn sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (
        s,
        if e.is_finite() {
            e.abs()
        } else {
            f64::INFINITY
        },
    )
}

/// `a + b` rounded up (for non-negative radii).
#[inline]
fn add_up(a: f64, b: f64) -> f64 {
    up(a + b)
}

/// `a · b` rounded up (a, b ≥ 0).
#[inline]
fn mul_up(a: f64, b: f64) -> f64 {
    up(a * b)
}

/// Radii are kept at or above this (when not 0): subnormal radii (and products of two tiny
/// radii) would make every later operation take the processor's slow path, and a radius of
/// 10⁻¹⁵⁰ loses nothing at the scales the model is evaluated at (features of 10⁻¹³⁵ and below
/// get loose, still sound, balls).
const RADIUS_FLOOR: f64 = 1e-150;

impl Ball {
    #[inline]
    fn of(v: f64, r: f64) -> Ball {
        if v.is_finite() && r.is_finite() {
            Ball {
                v,
                r: if r > 0.0 { r.max(RADIUS_FLOOR) } else { r },
            }
        } else {
            ENTIRE
        }
    }

    /// self + (b ± r_b): TwoSum gives the exact error e of v = fl(a + b), so two exact
    /// operands give the radius |e| itself.
    #[inline]
    fn plus(&self, b: f64, rb: f64) -> Ball {
        let (v, e) = sum(self.v, b);
        if self.r == 0.0 && rb == 0.0 {
            Ball::of(v, e)
        } else {
            Ball::of(v, add_up(add_up(self.r, rb), e))
        }
    }

    /// Whether this is exactly 0.
    #[inline]
    fn is_zero(&self) -> bool {
        self.v == 0.0 && self.r == 0.0
    }
}

impl Arith for Ball {
    #[inline]
    fn exact(v: f64) -> Self {
        Ball { v, r: 0.0 }
    }
    fn between(lo: f64, hi: f64) -> Self {
        if lo == hi {
            return Ball::exact(lo);
        }
        let v = lo + 0.5 * (hi - lo);
        // hi − v and v − lo rounded up bound the exact distances.
        Ball::of(v, up(hi - v).max(up(v - lo)))
    }
    fn lo(&self) -> f64 {
        if self.r == 0.0 {
            self.v
        } else {
            down(self.v - self.r)
        }
    }
    fn hi(&self) -> f64 {
        if self.r == 0.0 {
            self.v
        } else {
            up(self.v + self.r)
        }
    }
    #[inline]
    fn add(&self, o: &Self) -> Self {
        self.plus(o.v, o.r)
    }
    #[inline]
    fn sub(&self, o: &Self) -> Self {
        self.plus(-o.v, o.r)
    }
    #[inline]
    fn mul(&self, o: &Self) -> Self {
        if self.is_zero() || o.is_zero() {
            return Ball::exact(0.0);
        }
        // XY − v = (X − a)(Y − b) + a(Y − b) + b(X − a) + (ab − v); the terms with an exact
        // factor (a radius 0) are 0.
        let v = self.v * o.v;
        let spread = match (self.r == 0.0, o.r == 0.0) {
            (true, true) => 0.0,
            (true, false) => mul_up(self.v.abs(), o.r),
            (false, true) => mul_up(o.v.abs(), self.r),
            (false, false) => add_up(
                mul_up(self.r, o.r),
                add_up(mul_up(self.v.abs(), o.r), mul_up(o.v.abs(), self.r)),
            ),
        };
        let r = if spread == 0.0 {
            ulp(v)
        } else {
            add_up(spread, ulp(v))
        };
        Ball::of(v, r)
    }
    #[inline]
    fn div(&self, o: &Self) -> Self {
        let den = down(o.v.abs() - o.r);
        // NaN counts as not positive.
        if den.is_nan() || den <= 0.0 {
            return ENTIRE;
        }
        // X/Y − a/b = ((X − a)b − a(Y − b))/(Yb), |Y| ≥ |b| − r_b: at most
        // (r_a + |a/b|·r_b)/(|b| − r_b); then the rounding of v = fl(a/b).
        let v = self.v / o.v;
        let ratio = add_up(v.abs(), ulp(v));
        let num = add_up(self.r, mul_up(ratio, o.r));
        Ball::of(v, add_up(up(num / den), ulp(v)))
    }
    fn sqrt(&self) -> Self {
        let hi = self.hi();
        if hi < 0.0 {
            return ENTIRE;
        }
        let lo = self.lo().max(0.0);
        // √ is monotone and correctly rounded.
        Ball::between(down(lo.sqrt()).max(0.0), up(hi.sqrt()))
    }
    fn hull(&self, o: &Self) -> Self {
        Ball::between(self.lo().min(o.lo()), self.hi().max(o.hi()))
    }
    fn widen(&self, r: f64) -> Self {
        Ball::of(self.v, add_up(self.r, r))
    }
    fn pi() -> Self {
        // f64 π < π < next_up(f64 π).
        Ball::between(std::f64::consts::PI, up(std::f64::consts::PI))
    }
    fn precision() -> f64 {
        f64::EPSILON / 2.0
    }
    /// n·self, exact for a normal n = ±2^k when v = 0 or n·v is normal: a product by a power of
    /// two is exact unless it leaves the normal range; an overflow gives the whole line and a
    /// radius below the normal range is raised to `RADIUS_FLOOR` (`Ball::of`).
    #[inline]
    fn scale(&self, n: f64) -> Self {
        let power_of_two = n.is_normal() && n.to_bits() << 12 == 0;
        let v = self.v * n;
        if power_of_two && (self.v == 0.0 || v.abs() >= f64::MIN_POSITIVE) {
            // r·|n| is exact where normal; below the normal range (even 0) it is below the
            // floor, which bounds it.
            let r = if self.r == 0.0 {
                0.0
            } else {
                (self.r * n.abs()).max(RADIUS_FLOOR)
            };
            Ball::of(v, r)
        } else {
            self.mul(&Ball::exact(n))
        }
    }
    /// X² with |X − a| ≤ r: X² − a² = (X − a)² + 2a(X − a), so r² + 2|a|·r bounds it (the
    /// product's bound with both operands the same), plus the rounding of a²; a ball reaching
    /// below 0 is cut to [0, hi].
    #[inline]
    fn square(&self) -> Self {
        let v = self.v * self.v;
        let r = if self.r == 0.0 {
            ulp(v)
        } else {
            add_up(
                add_up(mul_up(self.r, self.r), mul_up(2.0 * self.v.abs(), self.r)),
                ulp(v),
            )
        };
        let b = Ball::of(v, r);
        if b.r > b.v {
            Ball::between(0.0, b.hi())
        } else {
            b
        }
    }
    #[inline]
    fn neg(&self) -> Self {
        Ball {
            v: -self.v,
            r: self.r,
        }
    }
    #[inline]
    fn positive(&self) -> bool {
        self.v > self.r
    }
    #[inline]
    fn negative(&self) -> bool {
        -self.v > self.r
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::certify::interval::tests::contains;
    use rug::Rational;

    #[test]
    fn up_on_the_bit_pattern_is_next_up() {
        let mut rng = crate::workload::Rng::new(3);
        let special = [
            0.0,
            -0.0,
            f64::from_bits(1),
            f64::MIN_POSITIVE,
            f64::MAX,
            -f64::MAX,
            f64::INFINITY,
            f64::NEG_INFINITY,
            -1.0,
            1.0,
        ];
        let random = (0..2000).map(|k| rng.range(-1.0, 1.0) * 2f64.powi(k % 2000 - 1000));
        for x in special.into_iter().chain(random) {
            assert_eq!(up(x).to_bits(), x.next_up().to_bits(), "{x:e}");
        }
        assert!(up(f64::NAN).is_nan());
    }

    #[test]
    fn operations_contain_the_exact_results() {
        let mut rng = crate::workload::Rng::new(9);
        let vals: Vec<f64> = (0..80)
            .map(|k| rng.range(-1.0, 1.0) * 2f64.powi((k % 40 - 20) * 25))
            .chain([0.0, 1.0, -3.0, 1e-310, 0.1, 2.0, -4.0, 0.5, 2f64.powi(1000)])
            .collect();
        // Operands with radii: the exact value taken at an end.
        for &a in &vals {
            for &b in &vals {
                let (sa, sb) = (a.abs() * 1e-10, b.abs() * 3e-12);
                for (ra, rb) in [(0.0, 0.0), (sa, 0.0), (0.0, sb), (sa, sb)] {
                    let (x, y) = (Ball::of(a, ra), Ball::of(b, rb));
                    let xa = Rational::from_f64(a).unwrap() + Rational::from_f64(ra).unwrap();
                    let yb = Rational::from_f64(b).unwrap() - Rational::from_f64(rb).unwrap();
                    let checks = [
                        (x.scale(b), &xa * Rational::from_f64(b).unwrap()),
                        (x.scale(0.25), &xa * Rational::from_f64(0.25).unwrap()),
                        (
                            x.scale(2f64.powi(-1000)),
                            &xa * Rational::from_f64(2f64.powi(-1000)).unwrap(),
                        ),
                        (x.square(), Rational::from(&xa * &xa)),
                        (y.square(), Rational::from(&yb * &yb)),
                        (x.add(&y), Rational::from(&xa + &yb)),
                        (x.sub(&y), Rational::from(&xa - &yb)),
                        (x.mul(&y), Rational::from(&xa * &yb)),
                    ];
                    for (got, want) in checks {
                        if got.r.is_finite() && got.hi().is_finite() && got.lo().is_finite() {
                            assert!(contains(&got, &want), "{a} {b}: {got:?}");
                        }
                    }
                    if yb != 0 {
                        let q = x.div(&y);
                        if q.hi().is_finite() && q.lo().is_finite() {
                            assert!(contains(&q, &Rational::from(&xa / &yb)), "{a}/{b}");
                        }
                    }
                }
            }
        }
    }
}
