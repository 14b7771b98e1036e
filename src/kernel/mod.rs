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
//! [`ConicKernel::point_side`] (an error for NaN or infinity). Samples and parameters are the kernel's
//! own values; a method given one that breaks its documented contract (a non-finite key,
//! `sample_between` with a ≥ b) panics with a message saying so.
//!
//! ```
//! use ptzcov::kernel::{ConicKernel, Ellipse, EllipseRelation, Kernel};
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
pub(crate) use param::{rational_to_f64_down, rational_to_f64_up};
pub use refine::RefinedParam;
pub(crate) use refine::key_of_unit;
pub use traits::{ConicKernel, KernelInfo};

use counters::AtomicCounters;
use param::ExactParam;
use rug::Rational;
use std::cmp::Ordering;

/// A sample point of a curve prepared for repeated side tests ([`ConicKernel::side_at`]).
#[derive(Debug, Clone)]
pub struct SamplePoint {
    on: Curve,
    at: Sample,
    fe: Option<intersect::FilterPoint>,
}

/// The certified kernel: the predicates and constructions of [`ConicKernel`] on ellipses and
/// segments, each decided exactly, with counters. `Sync`: one kernel can serve several threads.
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
}

impl ConicKernel for Kernel {
    fn info(&self) -> KernelInfo {
        KernelInfo::new("certified", true)
    }

    fn intersect_ellipses(&self, a: &Ellipse, b: &Ellipse) -> EllipseIntersection {
        self.decide(
            Predicate::Pair,
            || intersect::filter_ellipses(a, b),
            || intersect::exact_ellipses(a, b),
        )
    }

    fn intersect_segment(&self, e: &Ellipse, s: &Segment) -> SegmentIntersection {
        self.decide(
            Predicate::Segment,
            || intersect::filter_segment(e, s),
            || intersect::exact_segment(e, s),
        )
    }

    fn compare(&self, a: &Param, b: &Param) -> Ordering {
        self.decide(
            Predicate::Compare,
            || a.cmp_filter(b),
            || a.exact_value().cmp(&b.exact_value()),
        )
    }

    fn sample_between(&self, a: &Param, b: &Param) -> Sample {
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

    fn sample_wrapping(&self, first: &Param, last: &Param) -> Sample {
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

    fn sample_point(&self, on: &Curve, at: &Sample) -> SamplePoint {
        let at = checked_sample(on, at);
        let fe = if self.exact_only {
            None
        } else {
            intersect::sample_fe(on, &at)
        };
        SamplePoint { on: *on, at, fe }
    }

    fn side_at(&self, p: &SamplePoint, of: &Curve) -> Side {
        self.decide(
            Predicate::Side,
            || p.fe.as_ref().and_then(|x| intersect::side_filter(x, of)),
            || intersect::side_exact(&p.on, &p.at, of),
        )
    }

    fn point_side(&self, p: [f64; 2], of: &Curve) -> Result<Side, CurveError> {
        if !p.iter().all(|v| v.is_finite()) {
            return Err(CurveError::NonFinite);
        }
        Ok(self.decide(
            Predicate::Side,
            || intersect::point_side_filter(p, of),
            || intersect::point_side_exact(p, of),
        ))
    }

    fn horizontal_tangents(&self, e: &Ellipse) -> HorizontalTangents {
        HorizontalTangents::of(e)
    }

    fn compare_tangent(&self, t: &HorizontalTangents, east: bool, p: &Param) -> Ordering {
        self.compare_tangent_exactly(t, east, p)
    }

    fn counters(&self) -> Counters {
        self.counters.snapshot()
    }
}
