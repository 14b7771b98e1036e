//! [`Ball`]: binary64 midpoint–radius arithmetic, the fast [`Arith`] of the certified step.
//! A value is a midpoint v and a radius r with |X − v| ≤ r; each operation computes v in round
//! to nearest and bounds the new radius from the operands' radii and the rounding of v (the
//! exact TwoSum error for sums, half an ulp of v otherwise, the radius floor below the normal
//! range): the radius terms are computed in round to nearest and their sum is multiplied once
//! by 1 + k·2⁻⁵³, k covering every rounding of the radius computation (proofs/enclosures.md §1).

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

/// A binary64 point v of [lo, hi] and r ≥ |x − v| for every x in it (r = 0 when lo = hi): the
/// midpoint, hi − v and v − lo each rounded to nearest, so one step up bounds the exact one.
pub(crate) fn midpoint_radius(lo: f64, hi: f64) -> (f64, f64) {
    if lo == hi {
        return (lo, 0.0);
    }
    let v = lo + 0.5 * (hi - lo);
    (v, up(hi - v).max(up(v - lo)))
}

#[inline]
fn down(x: f64) -> f64 {
    x.next_down()
}

/// An upper bound of the rounding error of a round-to-nearest result `v`, at least
/// `RADIUS_FLOOR`: half the gap to the next float away from 0 (exact: a power of two), raised to
/// the floor (which covers the subnormal range's 2⁻¹⁰⁷⁵).
#[inline]
fn ulp(v: f64) -> f64 {
    // |v| ∈ [2^e, 2^(e+1)) (or not finite): the gap is 2^(e−52), and 2^e is v's bit pattern with
    // the sign and fraction cleared; times 2⁻⁵³ it is exact while e ≥ −1021 (and far below the
    // floor otherwise). An infinite v gives +∞.
    (f64::from_bits(v.to_bits() & EXPONENT) * HALF_EPSILON).max(RADIUS_FLOOR)
}

/// The exponent field of a binary64.
const EXPONENT: u64 = 0x7ff0_0000_0000_0000;
/// 2⁻⁵³.
const HALF_EPSILON: f64 = f64::EPSILON / 2.0;

/// The factors that round a radius up once (proofs/enclosures.md §1): a bound T + ulp(v) of
/// non-negative terms computed in round to nearest through at most j roundings, times
/// 1 + k·2⁻⁵³ with k ≥ j + 4, is at least the exact bound (the slack covers underflow, as
/// ulp(v) ≥ `RADIUS_FLOOR`). Products (j = 4) and squares (j = 3): k = 8; quotients (j = 6):
/// k = 16; sums, which have no ulp term and two roundings: k = 4.
const GROW_SUM: f64 = 1.0 + 4.0 * HALF_EPSILON;
const GROW_MUL: f64 = 1.0 + 8.0 * HALF_EPSILON;
const GROW_DIV: f64 = 1.0 + 16.0 * HALF_EPSILON;

/// Radii are kept at or above this (when not 0): subnormal radii (and products of two tiny
/// radii) would make every later operation take the processor's slow path, and a radius of
/// 10⁻¹⁵⁰ loses nothing at the scales the model is evaluated at (features of 10⁻¹³⁵ and below
/// get loose, still sound, balls).
const RADIUS_FLOOR: f64 = 1e-150;

/// 2⁶⁰⁰.
const TWO_600: f64 = f64::from_bits((1023 + 600) << 52);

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

    /// `v ± r` for a radius that includes ulp(v) (so an infinite v has r = +∞): the whole line
    /// unless r is finite (NaN, from 0·∞, included).
    #[inline]
    fn rounded(v: f64, r: f64) -> Ball {
        if r < f64::INFINITY {
            Ball { v, r }
        } else {
            ENTIRE
        }
    }

    /// self + (b ± r_b): TwoSum gives the exact error e of v = fl(a + b) (NaN if the sum
    /// overflows), so two exact operands give a radius of |e| (times 1 + 2⁻⁵¹) and 0 for an
    /// exact sum; a non-zero radius below the floor is raised to it.
    #[inline]
    fn plus(&self, b: f64, rb: f64) -> Ball {
        let a = self.v;
        let v = a + b;
        let bb = v - a;
        let e = (a - (v - bb)) + (b - bb);
        let r = ((self.r + rb) + e.abs()) * GROW_SUM;
        if r < f64::INFINITY {
            Ball {
                v,
                // r·2⁶⁰⁰ is 0 for r = 0 and above the floor for any other r.
                r: r.max(RADIUS_FLOOR.min(r * TWO_600)),
            }
        } else {
            ENTIRE
        }
    }

    /// [0, hi]: the square of a ball reaching below 0, out of line (rare) so that `square`
    /// inlines.
    #[cold]
    #[inline(never)]
    fn nonnegative_part(&self) -> Ball {
        Ball::between(0.0, self.hi())
    }
}

impl Arith for Ball {
    #[inline]
    fn exact(v: f64) -> Self {
        Ball { v, r: 0.0 }
    }
    #[inline]
    fn between(lo: f64, hi: f64) -> Self {
        let (v, r) = midpoint_radius(lo, hi);
        if r == 0.0 {
            Ball::exact(v)
        } else {
            Ball::of(v, r)
        }
    }
    #[inline]
    fn lo(&self) -> f64 {
        if self.r == 0.0 {
            self.v
        } else {
            down(self.v - self.r)
        }
    }
    #[inline]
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
        // |a| + r_a is 0 exactly when a ± r_a is an exact 0 (a sum of non-negative floats,
        // never NaN: `f64::min`'s NaN handling is not needed).
        let (za, zb) = (self.v.abs() + self.r, o.v.abs() + o.r);
        if (if za < zb { za } else { zb }) == 0.0 {
            return Ball::exact(0.0);
        }
        // XY − v = (X − a)(Y − b) + a(Y − b) + b(X − a) + (ab − v); a term with an exact factor
        // (a radius 0) is computed as an exact 0.
        let v = self.v * o.v;
        let spread = (self.v.abs() * o.r + o.v.abs() * self.r) + self.r * o.r;
        Ball::rounded(v, (spread + ulp(v)) * GROW_MUL)
    }
    #[inline]
    fn div(&self, o: &Self) -> Self {
        // fl(|b| − r_b) > 0 exactly when |b| − r_b > 0; NaN counts as not positive.
        let den = o.v.abs() - o.r;
        if den.is_nan() || den <= 0.0 {
            return ENTIRE;
        }
        // X/Y − a/b = ((X − a)b − a(Y − b))/(Yb), |Y| ≥ |b| − r_b: at most
        // (r_a + |a/b|·r_b)/(|b| − r_b), |a/b| ≤ |v| + ulp(v); then the rounding of v = fl(a/b).
        let v = self.v / o.v;
        let h = ulp(v);
        let num = self.r + (v.abs() + h) * o.r;
        Ball::rounded(v, (num / den + h) * GROW_DIV)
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
    #[inline]
    fn hull(&self, o: &Self) -> Self {
        Ball::between(self.lo().min(o.lo()), self.hi().max(o.hi()))
    }
    fn widen(&self, r: f64) -> Self {
        Ball::of(self.v, up(self.r + r))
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
    /// X² with |X − a| ≤ r: X² − a² = (X − a)² + 2a(X − a), so r(r + 2|a|) bounds it, plus the
    /// rounding of a²; a ball reaching below 0 is cut to [0, hi].
    #[inline]
    fn square(&self) -> Self {
        let v = self.v * self.v;
        let spread = self.r * (self.r + 2.0 * self.v.abs());
        let b = Ball::rounded(v, (spread + ulp(v)) * GROW_MUL);
        if b.r > b.v { b.nonnegative_part() } else { b }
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

    /// Every invariant of a result: no NaN, a radius 0, ≥ the floor or the whole line, and the
    /// exact value `want` inside whenever the bounds are finite.
    fn sound(got: Ball, want: &Rational, what: &str) {
        assert!(!got.v.is_nan() && !got.r.is_nan(), "{what}: {got:?}");
        if !got.r.is_finite() {
            assert_eq!(got, ENTIRE, "{what}");
            return;
        }
        assert!(got.v.is_finite() && got.r >= 0.0, "{what}: {got:?}");
        assert!(got.r == 0.0 || got.r >= RADIUS_FLOOR, "{what}: {got:?}");
        if got.lo().is_finite() && got.hi().is_finite() {
            assert!(contains(&got, want), "{what}: {got:?} ∌ {want}");
        }
    }

    #[test]
    fn subnormal_huge_and_floor_operands_contain_the_exact_results() {
        let tiny = f64::from_bits(1);
        let vals = [
            0.0,
            tiny,
            -3.0 * tiny,
            f64::MIN_POSITIVE,
            -1.5 * f64::MIN_POSITIVE,
            2.5e-300,
            RADIUS_FLOOR,
            -7e-140,
            1.0 / 3.0,
            -1.0,
            12345.678,
            3e150,
            -1e300,
            f64::MAX / 3.0,
            f64::MAX,
        ];
        let radii = |a: f64| {
            [
                0.0,
                RADIUS_FLOOR,
                3.0 * RADIUS_FLOOR,
                a.abs() * 1e-12,
                a.abs() * 0.75,
                1.0,
                1e300,
            ]
        };
        let q = |x: f64| Rational::from_f64(x).unwrap();
        for &a in &vals {
            for &b in &vals {
                for ra in radii(a) {
                    for rb in radii(b) {
                        let (x, y) = (Ball::of(a, ra), Ball::of(b, rb));
                        // Members at both ends of both balls.
                        for (sx, sy) in [(1, 1), (1, -1), (-1, 1), (-1, -1)] {
                            let xa = q(a) + q(x.r) * sx;
                            let yb = q(b) + q(y.r) * sy;
                            let what = format!("{a:e}±{:e} {b:e}±{:e}", x.r, y.r);
                            sound(x.add(&y), &Rational::from(&xa + &yb), &format!("+ {what}"));
                            sound(x.sub(&y), &Rational::from(&xa - &yb), &format!("- {what}"));
                            sound(x.mul(&y), &Rational::from(&xa * &yb), &format!("· {what}"));
                            sound(x.square(), &Rational::from(&xa * &xa), &format!("² {what}"));
                            if yb != 0 {
                                let quot = Rational::from(&xa / &yb);
                                sound(x.div(&y), &quot, &format!("/ {what}"));
                            }
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn exact_operands_keep_the_rounding_error_only() {
        let vals = [1.0, -3.0, 0.1, 1.0 / 3.0, 2f64.powi(-1000), 1e-310, 7e300];
        let q = |x: f64| Rational::from_f64(x).unwrap();
        for &a in &vals {
            let (x, zero) = (Ball::exact(a), Ball::exact(0.0));
            // An exact 0 times anything (even the whole line) is an exact 0; 0 + a is exact.
            assert_eq!(x.mul(&zero), zero);
            assert_eq!(zero.mul(&x), zero);
            assert_eq!(ENTIRE.mul(&zero), zero);
            assert_eq!(x.add(&zero), x);
            assert_eq!(x.sub(&x), zero);
            for &b in &vals {
                let y = Ball::exact(b);
                // A sum's radius is its exact TwoSum error (0 for an exact sum) within 2⁻⁵⁰,
                // raised to the floor.
                let s = x.add(&y);
                let e = (q(a) + q(b) - q(s.v)).abs();
                if s.r.is_finite() {
                    assert!(q(s.r) >= e, "{a} + {b}");
                    let bound = e.to_f64().max(RADIUS_FLOOR) * (1.0 + 4.0 * f64::EPSILON);
                    assert!(s.r <= bound || e == 0 && s.r == 0.0, "{a} + {b}: {s:?}");
                }
                // A product's and a quotient's radius is half an ulp of v (within 2⁻⁴⁹), at
                // least the floor.
                for (got, what) in [(x.mul(&y), "·"), (x.div(&y), "/")] {
                    if got.r.is_finite() && got.v != 0.0 {
                        let half_ulp = (got.v.abs().next_up() - got.v.abs()) / 2.0;
                        let bound = half_ulp.max(RADIUS_FLOOR) * (1.0 + 8.0 * f64::EPSILON);
                        assert!(got.r <= bound, "{a} {what} {b}: {got:?}");
                    }
                }
            }
        }
        assert_eq!(Ball::exact(1.0).add(&Ball::exact(2.0)), Ball::exact(3.0));
        let third = Ball::exact(1.0).div(&Ball::exact(3.0));
        assert!(third.r > 0.0 && third.r < 1e-16);
    }
}
