//! The conic-kernel seam (CGAL's traits class, geo's `Kernel`): every predicate and construction
//! the arrangement, the partition, the order around a vertex and the orientation of loops ask of
//! geometry. The certified [`Kernel`](super::Kernel) decides each one exactly;
//! [`FloatKernel`](super::FloatKernel) answers the same questions in plain `f64`, to show what
//! exactness costs and what it buys.
//!
//! Both kernels speak the same value types ([`Param`], [`Sample`], [`SamplePoint`], the
//! intersection results, [`HorizontalTangents`]), so code written against
//! `K: ConicKernel + ?Sized` switches kernels by type alone (or takes `&dyn ConicKernel`). Values
//! are meaningful only to the kernel that produced them.

use super::counters::Counters;
use super::curve::{Curve, CurveError, Ellipse, Segment};
use super::intersect::{EllipseIntersection, SegmentIntersection, Side};
use super::orientation::{self, Heading, HorizontalTangents};
use super::refine::{self, RefinedParam};
use super::{Param, Sample, SamplePoint};
use std::cmp::Ordering;

/// A kernel's name for reports, and whether it decides every answer correctly for every finite
/// input ([`ConicKernel::info`]).
///
/// ```
/// use ptzcov::kernel::{ConicKernel, FloatKernel, Kernel, KernelInfo};
/// assert_eq!(Kernel::new().info(), KernelInfo::new("certified", true));
/// assert!(!FloatKernel::new().is_certified());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct KernelInfo {
    /// A short name for reports.
    pub name: &'static str,
    /// Whether every answer is decided correctly for every finite input.
    pub certified: bool,
}

impl KernelInfo {
    /// The kernel called `name`, certified or not.
    pub const fn new(name: &'static str, certified: bool) -> Self {
        KernelInfo { name, certified }
    }
}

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
    /// What the kernel is and what it promises.
    fn info(&self) -> KernelInfo;

    /// A short name for reports: `"certified"`, `"float"`.
    fn name(&self) -> &'static str {
        self.info().name
    }

    /// Whether every answer is decided correctly for every finite input. Only then do the
    /// arrangement and the partition check their invariants after each build in debug builds (a
    /// plain kernel's answers may break them: that is what it measures).
    fn is_certified(&self) -> bool {
        self.info().certified
    }

    /// The relation and common points of two ellipses, in increasing order along `a`.
    fn intersect_ellipses(&self, a: &Ellipse, b: &Ellipse) -> EllipseIntersection;

    /// The common points of an ellipse and a segment (its end points included), in increasing
    /// order along the segment.
    fn intersect_segment(&self, e: &Ellipse, s: &Segment) -> SegmentIntersection;

    /// The order of two parameters of the same curve (`Equal`: the same point).
    fn compare(&self, a: &Param, b: &Param) -> Ordering;

    /// A parameter strictly between `a < b` (same curve, in key order).
    ///
    /// # Panics
    /// The certified kernel panics if `a < b` does not hold.
    fn sample_between(&self, a: &Param, b: &Param) -> Sample;

    /// A parameter on an ellipse after `last` or before `first` (the arc through φ = π), where
    /// `first ≤ last` are the extreme parameters met on it.
    fn sample_wrapping(&self, first: &Param, last: &Param) -> Sample;

    /// The point of `on` at `at`, prepared once for side tests against several curves.
    ///
    /// # Panics
    /// If `at` is a key that is not finite, or an ellipse key outside [−2, 2].
    fn sample_point(&self, on: &Curve, at: &Sample) -> SamplePoint;

    /// Which side of `of` a prepared point lies on.
    fn side_at(&self, p: &SamplePoint, of: &Curve) -> Side;

    /// Which side of `of` the point of `on` at `at` lies on.
    ///
    /// # Panics
    /// If `at` is a key that is not finite, or an ellipse key outside [−2, 2].
    fn side(&self, on: &Curve, at: &Sample, of: &Curve) -> Side {
        self.side_at(&self.sample_point(on, at), of)
    }

    /// Which side of `of` the point `p` (exact coordinates) lies on: inside, on or outside an
    /// ellipse; left of, on or right of a segment's line. An error if `p` is not finite.
    ///
    /// ```
    /// use ptzcov::kernel::{ConicKernel, Curve, CurveError, Ellipse, Kernel, Side};
    /// let c = Curve::Ellipse(Ellipse::from_axes([0.0, 0.0], 2.0, 1.0, 0.0).unwrap());
    /// let k = Kernel::new();
    /// assert_eq!(k.point_side([2.0, 0.0], &c), Ok(Side::On));
    /// assert_eq!(k.point_side([f64::NAN, 0.0], &c), Err(CurveError::NonFinite));
    /// ```
    fn point_side(&self, p: [f64; 2], of: &Curve) -> Result<Side, CurveError>;

    /// The parameter `p` of ellipse `on` at a simple common point with `other`, to `f64`
    /// precision (for the closed-form integrals on arcs).
    ///
    /// ```
    /// use ptzcov::kernel::{ConicKernel, Curve, Ellipse, Kernel};
    /// let k = Kernel::new();
    /// let a = Ellipse::from_axes([0.0, 0.0], 1.0, 1.0, 0.0).unwrap();
    /// let b = Ellipse::from_axes([1.0, 0.0], 1.0, 1.0, 0.0).unwrap();
    /// let x = k.intersect_ellipses(&a, &b);
    /// let r = k.refine(&a, &Curve::Ellipse(b), &x.points[1].on_first);
    /// // The unit circles about (0, 0) and (1, 0) meet at φ = ±π/3.
    /// assert!((r.angle - std::f64::consts::FRAC_PI_3).abs() < 4e-16);
    /// assert!((r.cos_sin[0] - 0.5).abs() < 2e-16);
    /// ```
    ///
    /// Both kernels share this construction: it works on `f64` keys inside the parameter's
    /// enclosure (a plain kernel's is a single key, taken as it is).
    fn refine(&self, on: &Ellipse, other: &Curve, p: &Param) -> RefinedParam {
        refine::refine(on, other, p)
    }

    /// The parameter `p` of ellipse `on` at a common point already refined on another ellipse
    /// `from` to `u_from` = (cos, sin) there: the same point seen from `on`, kept inside `p`'s
    /// enclosure, so every ellipse through a vertex integrates up to one point.
    fn project(&self, on: &Ellipse, from: &Ellipse, u_from: [f64; 2], p: &Param) -> RefinedParam {
        refine::project(on, from, u_from, p)
    }

    /// The horizontal-tangent points of `e` (its east and west points), prepared for comparison
    /// with the parameters of its vertices.
    fn horizontal_tangents(&self, e: &Ellipse) -> HorizontalTangents;

    /// The order of the east (`east`) or west point of `t` against a parameter `p` of the same
    /// ellipse.
    fn compare_tangent(&self, t: &HorizontalTangents, east: bool, p: &Param) -> Ordering;

    /// Which way the forward tangent of the ellipse of `t` points at its parameter `p`: east or
    /// west at the horizontal-tangent points, north on the arc from the east point forward to
    /// the west point, south on the rest.
    ///
    /// ```
    /// use ptzcov::kernel::{ConicKernel, Ellipse, Heading, Kernel};
    /// let k = Kernel::new();
    /// let a = Ellipse::from_axes([0.0, 0.0], 1.0, 1.0, 0.0).unwrap();
    /// let b = Ellipse::from_axes([1.0, 0.0], 1.0, 1.0, 0.0).unwrap();
    /// let x = k.intersect_ellipses(&a, &b);
    /// let t = k.horizontal_tangents(&a);
    /// // The circles meet at φ = −π/3 and φ = π/3; a's tangent points up-left and up-right there.
    /// assert_eq!(k.heading(&t, &x.points[0].on_first), Heading::North);
    /// // The arc of a from φ = −π/3 to π/3 passes neither horizontal-tangent point (φ = ∓π/2).
    /// let (p, q) = (&x.points[0].on_first, &x.points[1].on_first);
    /// assert!(!k.passes(&t, true, p, q, false) && !k.passes(&t, false, p, q, false));
    /// // Its complement, from π/3 round through π to −π/3, passes both.
    /// assert!(k.passes(&t, true, q, p, true) && k.passes(&t, false, q, p, true));
    /// ```
    fn heading(&self, t: &HorizontalTangents, p: &Param) -> Heading {
        orientation::heading(
            t,
            self.compare_tangent(t, true, p),
            self.compare_tangent(t, false, p),
        )
    }

    /// Whether the arc of the ellipse of `t` from parameter `from` forward to `to` contains its
    /// east (`east`) or west point in the half-open range (from, to]. `wraps`: the arc passes
    /// φ = π (t = ∞), so it is (from, ∞] ∪ (−∞, to].
    fn passes(
        &self,
        t: &HorizontalTangents,
        east: bool,
        from: &Param,
        to: &Param,
        wraps: bool,
    ) -> bool {
        let after_from = self.compare_tangent(t, east, from) == Ordering::Greater;
        let up_to = || self.compare_tangent(t, east, to) != Ordering::Greater;
        if wraps {
            after_from || up_to()
        } else {
            after_from && up_to()
        }
    }

    /// How often each predicate took each path so far.
    fn counters(&self) -> Counters;
}

// The trait is object-safe: code may take `&dyn ConicKernel` as well as `K: ConicKernel`.
const _: Option<&dyn ConicKernel> = None;
