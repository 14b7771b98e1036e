//! The exact conic kernel: the only place that does arithmetic on curves. The arrangement and the
//! partition ask it predicates (`compare`, `side`, `point_side`) and constructions
//! (`intersect_ellipses`, `intersect_segment`, `sample_between`), and never compute geometry
//! themselves.
//!
//! Every predicate is decided correctly for every finite input: a floating-point filter with a
//! certified error bound (`fe`) answers when it can, exact arithmetic (`exact`, `algebraic`)
//! when it must, through one dispatcher that counts the path taken ([`Counters`], by
//! [`Predicate`]). [`ConicKernel`] is the seam the combinatorics are written against; [`Kernel`]
//! is the certified implementation and [`FloatKernel`] the plain `f64` one. [`orient2d`] is the
//! exact orientation of three points. The mathematics is in proofs/intersection.md.
//!
//! Inputs are checked at the boundary: curves by their constructors, points by
//! [`Kernel::point_side`] (an error for NaN or infinity). Samples and parameters are the kernel's
//! own values; a method given one that breaks its documented contract (a non-finite key,
//! `sample_between` with a ≥ b) panics with a message saying so.
//!
//! ```
//! use ptzcov::kernel::{Ellipse, EllipseRelation, Kernel};
//! let k = Kernel::new();
//! let a = Ellipse::from_axes([0.0, 0.0], 2.0, 1.0, 0.0).unwrap();
//! let b = Ellipse::from_axes([0.0, 0.0], 2.0, 1.0, std::f64::consts::FRAC_PI_2).unwrap();
//! let x = k.intersect_ellipses(&a, &b);
//! assert_eq!(x.relation, EllipseRelation::Crossing { crossings: 4, tangencies: 0 });
//! ```

// `!(x > 0.0)` is deliberate throughout the kernel: a NaN must fail every certification test.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod algebraic;
#[cfg(test)]
mod audit;
mod counters;
pub mod curve;
mod exact;
mod fe;
mod float;
mod intersect;
mod orient;
mod orientation;
mod param;
mod polys;
mod quartic;
mod refine;
mod ring;
mod traits;

pub use counters::{Counters, Path, Predicate};
pub use curve::{Curve, CurveError, Ellipse, Segment};
pub use float::FloatKernel;
pub use intersect::{
    EllipseIntersection, EllipseRelation, IntersectionPoint, Sample, SegmentIntersection, Side,
};
pub use orient::orient2d;
pub use orientation::{Heading, HorizontalTangents};
pub use param::{Param, angle_to_key, key_to_angle};
pub use refine::RefinedParam;
pub use traits::ConicKernel;

use counters::AtomicCounters;
use param::ExactParam;
use rug::Rational;
use std::cmp::Ordering;

/// A sample point of a curve prepared for repeated side tests ([`Kernel::side_at`]).
#[derive(Debug, Clone)]
pub struct SamplePoint {
    on: Curve,
    at: Sample,
    fe: Option<intersect::FilterPoint>,
}

/// The certified kernel: predicates and constructions on ellipses and segments, each decided
/// exactly, with counters. `Sync`: one kernel can serve several threads.
#[derive(Debug, Default)]
pub struct Kernel {
    counters: AtomicCounters,
    /// Force every call down the exact path (for tests that compare the two paths).
    exact_only: bool,
}

const _: () = {
    const fn shareable<T: Send + Sync>() {}
    shareable::<Kernel>();
    shareable::<FloatKernel>();
};

/// A sample as the kernel reads it: an ellipse key of ±2 is t = ∞. Panics unless a key is
/// finite and, on an ellipse, in [−2, 2]: the contract of every method taking a [`Sample`]
/// (the kernel's own samples always satisfy it).
#[inline]
fn checked_sample(on: &Curve, at: &Sample) -> Sample {
    match (on, at) {
        (_, Sample::Key(k)) => assert!(k.is_finite(), "a sample key must be finite, got {k}"),
        _ => return at.clone(),
    }
    match (on, at) {
        (Curve::Ellipse(_), Sample::Key(k)) if k.abs() >= 2.0 => {
            assert!(k.abs() == 2.0, "an ellipse key lies in [-2, 2], got {k}");
            Sample::Infinity
        }
        _ => at.clone(),
    }
}

impl Kernel {
    /// A kernel with zeroed counters.
    pub fn new() -> Self {
        Kernel::default()
    }

    /// A kernel that never uses the floating-point filter: every answer comes from exact
    /// arithmetic. For validating the filter.
    pub fn exact_only() -> Self {
        Kernel {
            exact_only: true,
            ..Kernel::default()
        }
    }

    /// The counters so far.
    pub fn counters(&self) -> Counters {
        self.counters.snapshot()
    }

    /// Decides one call of `kind`: the filter's answer when it certifies one (never for an
    /// exact-only kernel), else the exact answer; counts the path taken.
    fn decide<T>(
        &self,
        kind: Predicate,
        filter: impl FnOnce() -> Option<T>,
        exact: impl FnOnce() -> T,
    ) -> T {
        let filtered = if self.exact_only { None } else { filter() };
        let (path, value) = match filtered {
            Some(v) => (Path::Filter, v),
            None => (Path::Exact, exact()),
        };
        self.counters.bump(kind, path);
        value
    }

    /// The relation and common points of two ellipses, in increasing order along `a`.
    pub fn intersect_ellipses(&self, a: &Ellipse, b: &Ellipse) -> EllipseIntersection {
        self.decide(
            Predicate::Pair,
            || intersect::filter_ellipses(a, b),
            || intersect::exact_ellipses(a, b),
        )
    }

    /// The common points of an ellipse and a segment (its end points included), in increasing
    /// order along the segment.
    pub fn intersect_segment(&self, e: &Ellipse, s: &Segment) -> SegmentIntersection {
        self.decide(
            Predicate::Segment,
            || intersect::filter_segment(e, s),
            || intersect::exact_segment(e, s),
        )
    }

    /// Exact order of two parameters of the same curve (`Equal` means the same point).
    pub fn compare(&self, a: &Param, b: &Param) -> Ordering {
        self.decide(
            Predicate::Compare,
            || a.cmp_filter(b),
            || a.exact_value().cmp(&b.exact_value()),
        )
    }

    /// A parameter strictly between `a < b` (same curve, in key order).
    ///
    /// # Panics
    /// If `a < b` does not hold (checked exactly when the enclosures overlap).
    pub fn sample_between(&self, a: &Param, b: &Param) -> Sample {
        let (_, ahi) = a.enclosure();
        let (blo, _) = b.enclosure();
        if ahi < blo {
            let m = 0.5 * (ahi + blo);
            if ahi < m && m < blo {
                return Sample::Key(m);
            }
        }
        let (x, y) = (a.exact_value(), b.exact_value());
        assert!(x.cmp(&y).is_lt(), "sample_between needs a < b");
        match (&*x, &*y) {
            (ExactParam::Finite(r), ExactParam::Infinity) => {
                Sample::Exact(Rational::from(r.hi() + 1u32))
            }
            (ExactParam::Finite(r), ExactParam::Finite(s)) => {
                let (mut r, mut s) = (r.clone(), s.clone());
                let mut bits: u32 = 60;
                while r.hi() >= s.lo() {
                    bits = bits.saturating_mul(2);
                    r.refine_bits(bits);
                    s.refine_bits(bits);
                }
                Sample::Exact(Rational::from(r.hi() + s.lo()) / 2u32)
            }
            (ExactParam::Infinity, _) => unreachable!("checked: a < b"),
        }
    }

    /// A parameter on an ellipse after `last` or before `first` (the arc through φ = π), where
    /// `first ≤ last` are the extreme parameters met on the ellipse.
    pub fn sample_wrapping(&self, first: &Param, last: &Param) -> Sample {
        if last.enclosure().1 < 2.0 || !matches!(*last.exact_value(), ExactParam::Infinity) {
            return Sample::Infinity;
        }
        if matches!(*first.exact_value(), ExactParam::Infinity) {
            return Sample::Key(0.0);
        }
        let lo = first.enclosure().0;
        let m = 0.5 * (lo - 2.0);
        if m > -2.0 && m < lo {
            return Sample::Key(m);
        }
        match &*first.exact_value() {
            ExactParam::Finite(r) => Sample::Exact(Rational::from(r.lo() - 1u32)),
            ExactParam::Infinity => unreachable!(),
        }
    }

    /// Which side of `of` the point of `on` at parameter `at` lies on.
    ///
    /// # Panics
    /// If `at` is a key that is not finite, or an ellipse key outside [−2, 2].
    pub fn side(&self, on: &Curve, at: &Sample, of: &Curve) -> Side {
        self.side_at(&self.sample_point(on, at), of)
    }

    /// The point of `on` at `at`, prepared once for side tests against several curves.
    ///
    /// # Panics
    /// If `at` is a key that is not finite, or an ellipse key outside [−2, 2].
    pub fn sample_point(&self, on: &Curve, at: &Sample) -> SamplePoint {
        let at = checked_sample(on, at);
        let fe = if self.exact_only {
            None
        } else {
            intersect::sample_fe(on, &at)
        };
        SamplePoint { on: *on, at, fe }
    }

    /// Which side of `of` a prepared sample point lies on.
    pub fn side_at(&self, p: &SamplePoint, of: &Curve) -> Side {
        self.decide(
            Predicate::Side,
            || p.fe.as_ref().and_then(|x| intersect::side_filter(x, of)),
            || intersect::side_exact(&p.on, &p.at, of),
        )
    }

    /// Which side of `of` the point `p` (exact coordinates) lies on: inside, on or outside an
    /// ellipse; left of, on or right of a segment's line. An error if `p` is not finite.
    ///
    /// ```
    /// use ptzcov::kernel::{Curve, CurveError, Ellipse, Kernel, Side};
    /// let c = Curve::Ellipse(Ellipse::from_axes([0.0, 0.0], 2.0, 1.0, 0.0).unwrap());
    /// let k = Kernel::new();
    /// assert_eq!(k.point_side([2.0, 0.0], &c), Ok(Side::On));
    /// assert_eq!(k.point_side([f64::NAN, 0.0], &c), Err(CurveError::NonFinite));
    /// ```
    pub fn point_side(&self, p: [f64; 2], of: &Curve) -> Result<Side, CurveError> {
        if !p.iter().all(|v| v.is_finite()) {
            return Err(CurveError::NonFinite);
        }
        Ok(self.decide(
            Predicate::Side,
            || intersect::point_side_filter(p, of),
            || intersect::point_side_exact(p, of),
        ))
    }

    /// The point of `on` at a sample parameter, in floating point.
    pub fn sample_coords(&self, on: &Curve, at: &Sample) -> [f64; 2] {
        match (on, at) {
            (Curve::Ellipse(e), Sample::Infinity) => e.point(std::f64::consts::PI),
            (Curve::Ellipse(e), Sample::Key(k)) => e.point(key_to_angle(*k)),
            (Curve::Ellipse(e), Sample::Exact(t)) => e.point(2.0 * t.to_f64().atan()),
            (Curve::Segment(s), Sample::Key(x)) => s.point(*x),
            (Curve::Segment(s), Sample::Exact(x)) => s.point(x.to_f64()),
            (Curve::Segment(s), Sample::Infinity) => s.point(1.0),
        }
    }
}

impl ConicKernel for Kernel {
    fn name(&self) -> &'static str {
        "certified"
    }
    fn intersect_ellipses(&self, a: &Ellipse, b: &Ellipse) -> EllipseIntersection {
        Kernel::intersect_ellipses(self, a, b)
    }
    fn intersect_segment(&self, e: &Ellipse, s: &Segment) -> SegmentIntersection {
        Kernel::intersect_segment(self, e, s)
    }
    fn compare(&self, a: &Param, b: &Param) -> Ordering {
        Kernel::compare(self, a, b)
    }
    fn sample_between(&self, a: &Param, b: &Param) -> Sample {
        Kernel::sample_between(self, a, b)
    }
    fn sample_wrapping(&self, first: &Param, last: &Param) -> Sample {
        Kernel::sample_wrapping(self, first, last)
    }
    fn sample_point(&self, on: &Curve, at: &Sample) -> SamplePoint {
        Kernel::sample_point(self, on, at)
    }
    fn side_at(&self, p: &SamplePoint, of: &Curve) -> Side {
        Kernel::side_at(self, p, of)
    }
    fn point_side(&self, p: [f64; 2], of: &Curve) -> Result<Side, CurveError> {
        Kernel::point_side(self, p, of)
    }
    fn counters(&self) -> Counters {
        Kernel::counters(self)
    }
}
