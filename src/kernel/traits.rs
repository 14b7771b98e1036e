//! The conic-kernel seam (CGAL's traits class, geo's `Kernel`): every predicate and construction
//! the arrangement, the partition and the order around a vertex ask of geometry. The certified
//! [`Kernel`](super::Kernel) decides each one exactly; [`FloatKernel`](super::FloatKernel)
//! answers the same questions in plain `f64`, to show what exactness costs and what it buys.
//!
//! Both kernels speak the same value types ([`Param`], [`Sample`], [`SamplePoint`], the
//! intersection results), so code written against `K: ConicKernel` switches kernels by type
//! alone. Values are meaningful only to the kernel that produced them.

use super::counters::Counters;
use super::curve::{Curve, CurveError, Ellipse, Segment};
use super::intersect::{EllipseIntersection, SegmentIntersection, Side};
use super::{Param, Sample, SamplePoint};
use std::cmp::Ordering;

/// The predicates and constructions on ellipses and segments that the combinatorics use.
///
/// ```
/// use ptzcov::kernel::{ConicKernel, Ellipse, EllipseRelation, FloatKernel, Kernel};
/// fn relation<K: ConicKernel>(k: &K, a: &Ellipse, b: &Ellipse) -> EllipseRelation {
///     k.intersect_ellipses(a, b).relation
/// }
/// // Circles of radius 10⁻³⁰⁰ a radius apart cross twice; in plain f64 the quartic underflows.
/// let a = Ellipse::from_axes([0.0, 0.0], 1e-300, 1e-300, 0.0).unwrap();
/// let b = Ellipse::from_axes([1e-300, 0.0], 1e-300, 1e-300, 0.0).unwrap();
/// let crossing = EllipseRelation::Crossing { crossings: 2, tangencies: 0 };
/// assert_eq!(relation(&Kernel::new(), &a, &b), crossing);
/// assert_ne!(relation(&FloatKernel::new(), &a, &b), crossing);
/// ```
pub trait ConicKernel: Sync {
    /// A short name for reports: `"certified"`, `"float"`.
    fn name(&self) -> &'static str;

    /// The relation and common points of two ellipses, in increasing order along `a`.
    fn intersect_ellipses(&self, a: &Ellipse, b: &Ellipse) -> EllipseIntersection;

    /// The common points of an ellipse and a segment (its end points included), in increasing
    /// order along the segment.
    fn intersect_segment(&self, e: &Ellipse, s: &Segment) -> SegmentIntersection;

    /// The order of two parameters of the same curve (`Equal`: the same point).
    fn compare(&self, a: &Param, b: &Param) -> Ordering;

    /// A parameter strictly between `a < b` (same curve).
    fn sample_between(&self, a: &Param, b: &Param) -> Sample;

    /// A parameter on an ellipse after `last` or before `first` (the arc through φ = π), where
    /// `first ≤ last` are the extreme parameters met on it.
    fn sample_wrapping(&self, first: &Param, last: &Param) -> Sample;

    /// The point of `on` at `at`, prepared for side tests against several curves.
    fn sample_point(&self, on: &Curve, at: &Sample) -> SamplePoint;

    /// Which side of `of` a prepared point lies on.
    fn side_at(&self, p: &SamplePoint, of: &Curve) -> Side;

    /// Which side of `of` the point of `on` at `at` lies on.
    fn side(&self, on: &Curve, at: &Sample, of: &Curve) -> Side {
        self.side_at(&self.sample_point(on, at), of)
    }

    /// Which side of `of` the point `p` lies on; an error if `p` is not finite.
    fn point_side(&self, p: [f64; 2], of: &Curve) -> Result<Side, CurveError>;

    /// How often each predicate took each path so far.
    fn counters(&self) -> Counters;
}

// The trait is object-safe: code may take `&dyn ConicKernel` as well as `K: ConicKernel`.
const _: Option<&dyn ConicKernel> = None;
