//! Certified enclosures of the arrangement's vertices, as parameters on each curve through
//! them: the kernel's key enclosure (which isolates one distinct root of the pair polynomial),
//! tightened to a few ulps by a sign test of the other curve's implicit form in interval
//! arithmetic, or by the exact path where the sign cannot change (a tangency).
//! proofs/enclosures.md §3.

use super::ball::Ball;
use super::interval::{Arith, pair};
use crate::kernel::{Curve, Ellipse, Param, Segment};
use std::sync::atomic::{AtomicU64, Ordering};

/// How each parameter enclosure was obtained (proofs/enclosures.md §3).
#[derive(Debug, Default)]
pub struct ParamCounters {
    /// The kernel's enclosure was already tight (exact path, or an exact point).
    pub tight: AtomicU64,
    /// Tightened by a sign change of the other curve's implicit form.
    pub sign: AtomicU64,
    /// The sign test failed (tangency, or too shallow a crossing): the exact root isolation.
    pub exact: AtomicU64,
    /// Derived from the point enclosed on the other ellipse through the vertex (`unit_on`).
    pub derived: AtomicU64,
}

impl ParamCounters {
    /// `(tight, sign, exact, derived)`.
    pub fn get(&self) -> [u64; 4] {
        [&self.tight, &self.sign, &self.exact, &self.derived].map(|c| c.load(Ordering::Relaxed))
    }
}

/// u = M⁻¹(X − c) on ellipse `on` (centre c, matrix M) at the point X = `from` + `x`, `x`
/// enclosed: an enclosure of (cos φ, sin φ) at X's parameter when X lies on `on`, as
/// adj(M)·((from − c) + x)/det M (proofs/enclosures.md §3).
pub(crate) fn unit_on<A: Arith>(on: &Ellipse, from: [f64; 2], x: &[A; 2]) -> [A; 2] {
    let g = sub_points::<A>(from, on.center());
    let d = pair(|k| g[k].add(&x[k]));
    let det = det::<A>(on);
    let v = mat_vec(&adjugate(&on.matrix()), &d);
    pair(|k| v[k].div(&det))
}

/// Enclosures this wide (absolute, in key or s units) or less are used as they are.
const TIGHT: f64 = 16.0 * f64::EPSILON;
/// The sign test's first half-width about the guess. Within 2ε of a root the form's value is
/// mostly at the ball's rounding level (70 % of first tries failed at 100 agents); at 8ε
/// nine in ten succeed, and the interval, 16ε, is what the retries reached before.
const FIRST_STEP: f64 = 8.0 * f64::EPSILON;

/// The sign of the implicit form of `other` at the point of `on` at key (ellipse) or s
/// (segment) `x`, an `f64` read exactly; `None` when the interval evaluation cannot tell.
fn sign_at(form: &Form<Ball>, x: f64) -> Option<bool> {
    let v = form.at(x);
    if v.positive() {
        Some(true)
    } else if v.negative() {
        Some(false)
    } else {
        None
    }
}

/// The chart of an ellipse key: w with κ = w (|κ| ≤ 1) or κ = ±2 − w … as (w, sign of the cosine
/// numerator). Both are exact in `f64`: 2 − κ for κ ∈ (1, 2] by Sterbenz's lemma.
pub(crate) fn chart(key: f64) -> (f64, f64) {
    if key > 1.0 {
        (2.0 - key, -1.0)
    } else if key < -1.0 {
        (-2.0 - key, -1.0)
    } else {
        (key, 1.0)
    }
}

/// The implicit form of `other` along `on`, with what does not depend on the parameter (the
/// offset of `on`'s centre or start from `other`'s, the directions, det M) enclosed once.
struct Form<'a, A> {
    on: &'a Curve,
    /// `on`'s centre (or start) minus `other`'s centre (or start).
    offset: [A; 2],
    /// A segment `on`'s direction Q − P (unused on an ellipse).
    along: [A; 2],
    target: Target<A>,
}

/// The curve whose implicit form is evaluated.
enum Target<A> {
    /// G_b(p)·w² = |N(X)|² − D²·w² (N = adj M, D = det M).
    Ellipse { adj: [[f64; 2]; 2], det: A },
    /// (Q − P) × (p − P).
    Segment { direction: [A; 2] },
}

impl<'a, A: Arith> Form<'a, A> {
    fn new(on: &'a Curve, other: &'a Curve) -> Self {
        let (from, along) = match on {
            Curve::Ellipse(a) => (a.center(), [A::exact(0.0), A::exact(0.0)]),
            Curve::Segment(s) => (s.start(), direction(s)),
        };
        let (to, target) = match other {
            Curve::Ellipse(b) => {
                let adj = adjugate(&b.matrix());
                (b.center(), Target::Ellipse { adj, det: det(b) })
            }
            Curve::Segment(t) => (
                t.start(),
                Target::Segment {
                    direction: direction(t),
                },
            ),
        };
        Form {
            on,
            offset: sub_points(from, to),
            along,
            target,
        }
    }

    /// A positive multiple of the implicit form of `other` at the point of `on` with
    /// parameter `x`: on an ellipse the homogeneous point X = c(1 + w²) + M(±(1 − w²), 2w) over
    /// 1 + w² > 0 (relative to `other`'s centre or start), on a segment p = P + s(Q − P).
    fn at(&self, x: f64) -> A {
        let g = &self.offset;
        match self.on {
            Curve::Ellipse(a) => {
                let (w, sign) = chart(x);
                let w = A::exact(w);
                let w2 = w.square();
                let one = A::exact(1.0);
                let den = one.add(&w2);
                let u = [one.sub(&w2).scale(sign), w.scale(2.0)];
                let mu = mat_vec(&a.matrix(), &u);
                let xh = pair(|k| g[k].mul(&den).add(&mu[k]));
                self.target.at(&xh, Some(&den))
            }
            Curve::Segment(_) => {
                let sx = A::exact(x);
                let p = pair(|k| g[k].add(&sx.mul(&self.along[k])));
                self.target.at(&p, None)
            }
        }
    }
}

impl<A: Arith> Target<A> {
    /// The form at the offset X = (p − c)·w (`w` = `None`: 1).
    fn at(&self, x: &[A; 2], w: Option<&A>) -> A {
        match self {
            Target::Ellipse { adj, det } => {
                let y = mat_vec(adj, x);
                let d = w.map_or_else(|| det.clone(), |w| det.mul(w));
                y[0].square().add(&y[1].square()).sub(&d.square())
            }
            Target::Segment { direction } => cross(direction, x),
        }
    }
}

/// adj M = det M · M⁻¹, exact (entries negated or moved).
fn adjugate(m: &[[f64; 2]; 2]) -> [[f64; 2]; 2] {
    [[m[1][1], -m[0][1]], [-m[1][0], m[0][0]]]
}

/// det M of an ellipse, enclosed.
pub(crate) fn det<A: Arith>(e: &Ellipse) -> A {
    let m = e.matrix();
    A::exact(m[0][0])
        .mul(&A::exact(m[1][1]))
        .sub(&A::exact(m[0][1]).mul(&A::exact(m[1][0])))
}

/// M·u with M exact.
pub(crate) fn mat_vec<A: Arith>(m: &[[f64; 2]; 2], u: &[A; 2]) -> [A; 2] {
    pair(|k| {
        A::exact(m[k][0])
            .mul(&u[0])
            .add(&A::exact(m[k][1]).mul(&u[1]))
    })
}

/// a × b.
pub(crate) fn cross<A: Arith>(a: &[A; 2], b: &[A; 2]) -> A {
    a[0].mul(&b[1]).sub(&a[1].mul(&b[0]))
}

/// p − q of two exact points, enclosed.
pub(crate) fn sub_points<A: Arith>(p: [f64; 2], q: [f64; 2]) -> [A; 2] {
    pair(|k| A::exact(p[k]).sub(&A::exact(q[k])))
}

/// Q − P of a segment, enclosed.
pub(crate) fn direction<A: Arith>(s: &Segment) -> [A; 2] {
    sub_points(s.end(), s.start())
}

/// A certified enclosure `[a, b]` of parameter `p` (a key on an ellipse, s on a segment) of the
/// curve `on`, a few ulps wide, near `guess` when the guess is good.
///
/// The kernel's enclosure `[lo, hi]` holds exactly one distinct common point of the curves
/// `(on, other)` of `p`'s pair polynomial. If the implicit form of `other` has strictly
/// opposite certified signs at a and b, lo ≤ a < b ≤ hi, a common point lies in [a, b] (the
/// form is continuous along `on`), so it is that one.
pub fn tighten(p: &Param, guess: f64, counters: &ParamCounters) -> (f64, f64) {
    let (lo, hi) = p.enclosure();
    if hi - lo <= TIGHT {
        counters.tight.fetch_add(1, Ordering::Relaxed);
        return (lo, hi);
    }
    let Some((on, other)) = p.source_curves() else {
        // Built from an exact value: rounded outward from a 2⁻⁶⁰-relative isolation.
        counters.tight.fetch_add(1, Ordering::Relaxed);
        return (lo, hi);
    };
    let g = if guess.is_finite() {
        guess.clamp(lo, hi)
    } else {
        p.key()
    };
    let form = Form::new(&on, &other);
    let sign = |x: f64| sign_at(&form, x);
    let mut step = FIRST_STEP;
    for _ in 0..16 {
        let (a, b) = ((g - step).max(lo), (g + step).min(hi));
        // b is tried only when a's sign is certified.
        if let Some(sa) = sign(a)
            && let Some(sb) = sign(b)
            && sa != sb
        {
            counters.sign.fetch_add(1, Ordering::Relaxed);
            return if b - a <= 16.0 * f64::EPSILON {
                (a, b)
            } else {
                bisect(a, b, sa, sign)
            };
        }
        if a == lo && b == hi {
            break;
        }
        step *= 4.0;
    }
    counters.exact.fetch_add(1, Ordering::Relaxed);
    let (a, b) = p.exact_key_enclosure(60);
    (a.max(lo), b.min(hi))
}

/// Shrinks `[a, b]`, whose ends have certified opposite signs (`sa` at a), by bisection while
/// the sign at the middle is certified: each half kept still has opposite signs at its ends.
fn bisect(mut a: f64, mut b: f64, sa: bool, sign: impl Fn(f64) -> Option<bool>) -> (f64, f64) {
    for _ in 0..40 {
        let m = 0.5 * (a + b);
        if !(m > a && m < b) {
            break;
        }
        match sign(m) {
            Some(s) if s == sa => a = m,
            Some(_) => b = m,
            None => break,
        }
    }
    (a, b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::{ConicKernel, Kernel};

    /// A common point's key on the first circle and its tightened enclosure.
    type Tightened = (f64, (f64, f64));

    /// The unit circle at the origin and the circle of radius `r` at (`x`, 0): each common
    /// point's key on the first with its tightened enclosure, and the sign-change count.
    fn tightened_against(x: f64, r: f64) -> (Vec<Tightened>, u64) {
        let k = Kernel::new();
        let a = Ellipse::from_axes([0.0, 0.0], 1.0, 1.0, 0.0).unwrap();
        let b = Ellipse::from_axes([x, 0.0], r, r, 0.0).unwrap();
        let c = ParamCounters::default();
        let x = k.intersect_ellipses(&a, &b);
        let keys = x.points.iter().map(|pt| {
            let key = pt.on_first.key();
            (key, tighten(&pt.on_first, key, &c))
        });
        (keys.collect(), c.get()[1])
    }

    #[test]
    fn crossing_circles_are_tightened_by_a_sign_change() {
        let (keys, signs) = tightened_against(1.0, 1.0);
        for (key, (lo, hi)) in keys {
            // φ = ±π/3: κ = tan(±π/6) = ±1/√3.
            let want = key.signum() / 3f64.sqrt();
            assert!(lo <= want + 1e-16 && want - 1e-16 <= hi, "{lo} {hi}");
            assert!(hi - lo <= 64.0 * f64::EPSILON, "{lo} {hi}");
        }
        assert_eq!(signs, 2);
    }

    #[test]
    fn unit_on_the_other_circle_contains_the_common_point() {
        // The unit circle at 0 and at (1, 0) meet at (1/2, ±√3/2): u = (−1/2, ±√3/2) on the second.
        let a = Ellipse::from_axes([0.0, 0.0], 1.0, 1.0, 0.0).unwrap();
        let b = Ellipse::from_axes([1.0, 0.0], 1.0, 1.0, 0.0).unwrap();
        let (keys, _) = tightened_against(1.0, 1.0);
        for (key, (lo, hi)) in keys {
            let ua = crate::certify::areas::unit_of_keys::<Ball>(lo, hi);
            let ub = unit_on(&b, a.center(), &mat_vec(&a.matrix(), &ua));
            assert!(ub[0].lo() <= -0.5 && -0.5 <= ub[0].hi(), "{ub:?}");
            let s = ub[1].square();
            assert!(
                s.lo() <= 0.75
                    && 0.75 <= s.hi()
                    && (ub[1].lo() + ub[1].hi()).signum() == key.signum()
            );
            assert!(ub.iter().all(|x| x.width() < 64.0 * f64::EPSILON), "{ub:?}");
        }
    }

    #[test]
    fn a_tangency_goes_to_the_exact_path() {
        let (keys, signs) = tightened_against(3.0, 2.0);
        assert!(!keys.is_empty());
        for (_, (lo, hi)) in keys {
            assert!(lo <= 0.0 && 0.0 <= hi && hi - lo <= 1e-15, "{lo} {hi}");
        }
        assert_eq!(signs, 0);
    }
}
