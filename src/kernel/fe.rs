//! `Fe`: a floating-point value with a certified bound on its distance to the exact value of the
//! expression it was computed from. This is the kernel's floating-point filter arithmetic; the
//! soundness argument is in proofs/intersection.md ("The filter arithmetic").
//!
//! Invariant: if `x: Fe` was computed from exact `f64` inputs by the operations below, the exact
//! real value X of the same expression satisfies |X − x.v| ≤ x.e.

use super::ring::Ring;

/// Unit roundoff of binary64 with round-to-nearest.
const U: f64 = 1.0 / 9_007_199_254_740_992.0; // 2^-53
/// Padding factor applied to every computed error bound: it absorbs the roundings made while
/// computing the bound itself (at most 8 per operation, each a factor ≥ 1 − U).
const PAD: f64 = 1.0 + 1.0 / 281_474_976_710_656.0; // 1 + 2^-48
/// Absolute guard covering underflow (subnormal results have absolute error ≤ 2^-1075).
const ETA: f64 = 1.0e-307;

/// `x` rounded up: a correctly rounded result is within half an ulp of the exact value, so one
/// step outward bounds it, underflow and overflow included (proofs/intersection.md, "Outward
/// rounding").
pub(crate) fn up(x: f64) -> f64 {
    x.next_up()
}

/// `x` rounded down (see [`up`]).
pub(crate) fn down(x: f64) -> f64 {
    x.next_down()
}

/// A value and a bound on its error; see the module documentation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Fe {
    /// The computed value.
    pub v: f64,
    /// Upper bound on |exact − v|.
    pub e: f64,
}

impl Fe {
    /// An exact input.
    pub fn exact(v: f64) -> Self {
        Fe { v, e: 0.0 }
    }

    /// A value known only to lie in `[v − e, v + e]`.
    pub fn with_error(v: f64, e: f64) -> Self {
        Fe { v, e }
    }

    /// The certified sign: `Some(1)`, `Some(-1)`, `Some(0)` for an exact zero, or `None` when the
    /// error bound does not decide it (or a value is not finite).
    pub fn sign(&self) -> Option<i8> {
        if !(self.v.is_finite() && self.e.is_finite()) {
            None
        } else if self.v > self.e {
            Some(1)
        } else if -self.v > self.e {
            Some(-1)
        } else if self.v == 0.0 && self.e == 0.0 {
            Some(0)
        } else {
            None
        }
    }

    /// A certified lower bound on |exact| (≤ 0 when zero is not excluded).
    pub fn mig(&self) -> f64 {
        self.v.abs() - self.e
    }

    /// Square root; requires the value to be certified positive.
    pub fn sqrt(&self) -> Option<Fe> {
        let lower = self.v - self.e;
        if !(lower > 0.0) {
            return None;
        }
        let r = self.v.sqrt();
        Some(Fe {
            v: r,
            e: (self.e / (lower.sqrt() + r) + U * r) * PAD + ETA,
        })
    }

    /// Division; requires the divisor to be certified non-zero.
    pub fn div(&self, d: &Fe) -> Option<Fe> {
        let den = d.v.abs() - d.e;
        if !(den > 0.0) {
            return None;
        }
        let q = self.v / d.v;
        Some(Fe {
            v: q,
            e: ((self.e + q.abs() * d.e) / den + U * q.abs()) * PAD + ETA,
        })
    }
}

impl Ring for Fe {
    fn from_f64(v: f64) -> Self {
        Fe::exact(v)
    }

    fn add(&self, o: &Self) -> Self {
        let s = self.v + o.v;
        Fe {
            v: s,
            e: (self.e + o.e + U * s.abs()) * PAD + ETA,
        }
    }

    fn sub(&self, o: &Self) -> Self {
        let s = self.v - o.v;
        Fe {
            v: s,
            e: (self.e + o.e + U * s.abs()) * PAD + ETA,
        }
    }

    fn mul(&self, o: &Self) -> Self {
        let p = self.v * o.v;
        let e = self.v.abs() * o.e + o.v.abs() * self.e + self.e * o.e + U * p.abs();
        Fe {
            v: p,
            e: e * PAD + ETA,
        }
    }

    fn double(&self) -> Self {
        Fe {
            v: 2.0 * self.v,
            e: 2.0 * self.e,
        }
    }
}

/// A value computed by +, −, × from exact inputs, carried with the same expression evaluated on
/// absolute values (every − read as +). If every non-zero input has magnitude in
/// [2⁻³⁰, 2³⁰] and no path from an input to the result has more than `depth` operations, then
/// |exact − v| ≤ γ_depth·ã_exact ≤ (depth + 1)·u·a (proofs/intersection.md, "The filter
/// arithmetic"). Cheaper than [`Fe`] by a factor of about three, for polynomial formulas.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Ab {
    v: f64,
    a: f64,
}

/// The input range in which [`Ab`] bounds hold (underflow cannot matter there).
#[inline]
pub(crate) fn ab_range(x: f64) -> bool {
    let m = x.abs();
    m == 0.0 || (9.313225746154785e-10..=1_073_741_824.0).contains(&m)
}

impl Ab {
    /// The value with its certified error bound for an expression of at most `depth` operations
    /// along any path.
    pub fn to_fe(self, depth: u32) -> Fe {
        Fe {
            v: self.v,
            e: (depth as f64 + 1.0) * U * self.a * PAD + ETA,
        }
    }
}

impl Ring for Ab {
    fn from_f64(v: f64) -> Self {
        Ab { v, a: v.abs() }
    }

    fn add(&self, o: &Self) -> Self {
        Ab {
            v: self.v + o.v,
            a: self.a + o.a,
        }
    }

    fn sub(&self, o: &Self) -> Self {
        Ab {
            v: self.v - o.v,
            a: self.a + o.a,
        }
    }

    fn mul(&self, o: &Self) -> Self {
        Ab {
            v: self.v * o.v,
            a: self.a * o.a,
        }
    }

    fn double(&self) -> Self {
        Ab {
            v: 2.0 * self.v,
            a: 2.0 * self.a,
        }
    }
}
