//! The exact conic kernel: the only place that does arithmetic on curves. The arrangement and the
//! partition ask it predicates (`compare`, `side`, `point_side`) and constructions
//! (`intersect_ellipses`, `intersect_segment`, `sample_between`), and never compute geometry
//! themselves.
//!
//! Every predicate is decided correctly for every finite input: a floating-point filter with a
//! certified error bound (`fe`) answers when it can, exact rational arithmetic (`exact`) when
//! it must. [`Counters`] records how often each path was taken. The mathematics is in
//! proofs/intersection.md.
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

pub mod curve;
mod exact;
mod fe;
mod intersect;
mod orientation;
mod param;
mod polys;
mod quartic;
mod refine;
mod ring;

pub use curve::{Curve, CurveError, Ellipse, Segment};
pub use intersect::{
    EllipseIntersection, EllipseRelation, IntersectionPoint, Sample, SegmentIntersection, Side,
};
pub use orientation::{Heading, HorizontalTangents};
pub use param::{Param, angle_to_key, key_to_angle};
pub use refine::RefinedParam;

use param::ExactParam;
use rug::Rational;
use std::cell::Cell;
use std::cmp::Ordering;

/// How often each predicate and construction was decided by the floating-point filter and how
/// often the exact path was needed.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct Counters {
    /// Ellipse pairs intersected by the filter.
    pub pair_filter: u64,
    /// Ellipse pairs that needed the exact path.
    pub pair_exact: u64,
    /// Ellipse–segment pairs intersected by the filter.
    pub segment_filter: u64,
    /// Ellipse–segment pairs that needed the exact path.
    pub segment_exact: u64,
    /// Parameter comparisons decided by the filter.
    pub compare_filter: u64,
    /// Parameter comparisons that needed the exact path.
    pub compare_exact: u64,
    /// Side tests decided by the filter.
    pub side_filter: u64,
    /// Side tests that needed the exact path.
    pub side_exact: u64,
}

impl Counters {
    /// What was counted since `earlier` (a snapshot of the same kernel).
    pub fn since(&self, earlier: &Counters) -> Counters {
        Counters {
            pair_filter: self.pair_filter - earlier.pair_filter,
            pair_exact: self.pair_exact - earlier.pair_exact,
            segment_filter: self.segment_filter - earlier.segment_filter,
            segment_exact: self.segment_exact - earlier.segment_exact,
            compare_filter: self.compare_filter - earlier.compare_filter,
            compare_exact: self.compare_exact - earlier.compare_exact,
            side_filter: self.side_filter - earlier.side_filter,
            side_exact: self.side_exact - earlier.side_exact,
        }
    }
}

#[derive(Debug, Default)]
struct CounterCells {
    pair: [Cell<u64>; 2],
    segment: [Cell<u64>; 2],
    compare: [Cell<u64>; 2],
    side: [Cell<u64>; 2],
}

fn bump(cells: &[Cell<u64>; 2], exact: bool) {
    let c = &cells[exact as usize];
    c.set(c.get() + 1);
}

/// A sample point of a curve prepared for repeated side tests ([`Kernel::side_at`]).
#[derive(Debug, Clone)]
pub struct SamplePoint {
    on: Curve,
    at: Sample,
    fe: Option<intersect::FilterPoint>,
}

/// The kernel: predicates and constructions on ellipses and segments, with counters. One per
/// thread; cheap to create.
#[derive(Debug, Default)]
pub struct Kernel {
    counters: CounterCells,
    /// Force every call down the exact path (for tests that compare the two paths).
    exact_only: bool,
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
        let c = &self.counters;
        Counters {
            pair_filter: c.pair[0].get(),
            pair_exact: c.pair[1].get(),
            segment_filter: c.segment[0].get(),
            segment_exact: c.segment[1].get(),
            compare_filter: c.compare[0].get(),
            compare_exact: c.compare[1].get(),
            side_filter: c.side[0].get(),
            side_exact: c.side[1].get(),
        }
    }

    /// The relation and common points of two ellipses, in increasing order along `a`.
    pub fn intersect_ellipses(&self, a: &Ellipse, b: &Ellipse) -> EllipseIntersection {
        if !self.exact_only {
            if let Some(x) = intersect::filter_ellipses(a, b) {
                bump(&self.counters.pair, false);
                return x;
            }
        }
        bump(&self.counters.pair, true);
        intersect::exact_ellipses(a, b)
    }

    /// The common points of an ellipse and a segment (its end points included), in increasing
    /// order along the segment.
    pub fn intersect_segment(&self, e: &Ellipse, s: &Segment) -> SegmentIntersection {
        if !self.exact_only {
            if let Some(x) = intersect::filter_segment(e, s) {
                bump(&self.counters.segment, false);
                return x;
            }
        }
        bump(&self.counters.segment, true);
        intersect::exact_segment(e, s)
    }

    /// Exact order of two parameters of the same curve (`Equal` means the same point).
    pub fn compare(&self, a: &Param, b: &Param) -> Ordering {
        if !self.exact_only {
            if let Some(o) = a.cmp_filter(b) {
                bump(&self.counters.compare, false);
                return o;
            }
        }
        bump(&self.counters.compare, true);
        a.exact_value().cmp(&b.exact_value())
    }

    /// A parameter strictly between `a < b` (same curve, in key order).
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
        match (&*x, &*y) {
            (ExactParam::Finite(r), ExactParam::Infinity) => {
                Sample::Exact(Rational::from(&r.hi + 1u32))
            }
            (ExactParam::Finite(r), ExactParam::Finite(s)) => {
                let (mut r, mut s) = (r.clone(), s.clone());
                while r.hi >= s.lo {
                    r.bisect();
                    s.bisect();
                }
                Sample::Exact(Rational::from(&r.hi + &s.lo) / 2u32)
            }
            _ => unreachable!("sample_between needs a < b"),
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
            ExactParam::Finite(r) => Sample::Exact(Rational::from(&r.lo - 1u32)),
            ExactParam::Infinity => unreachable!(),
        }
    }

    /// Which side of `of` the point of `on` at parameter `at` lies on.
    pub fn side(&self, on: &Curve, at: &Sample, of: &Curve) -> Side {
        self.side_at(&self.sample_point(on, at), of)
    }

    /// The point of `on` at `at`, prepared once for side tests against several curves.
    pub fn sample_point(&self, on: &Curve, at: &Sample) -> SamplePoint {
        let fe = if self.exact_only {
            None
        } else {
            intersect::sample_fe(on, at)
        };
        SamplePoint {
            on: *on,
            at: at.clone(),
            fe,
        }
    }

    /// Which side of `of` a prepared sample point lies on.
    pub fn side_at(&self, p: &SamplePoint, of: &Curve) -> Side {
        if let Some(s) = p.fe.as_ref().and_then(|x| intersect::side_filter(x, of)) {
            bump(&self.counters.side, false);
            return s;
        }
        bump(&self.counters.side, true);
        intersect::side_exact(&p.on, &p.at, of)
    }

    /// Which side of `of` the point `p` (exact coordinates) lies on: inside, on or outside an
    /// ellipse; left of, on or right of a segment's line.
    pub fn point_side(&self, p: [f64; 2], of: &Curve) -> Side {
        if !self.exact_only {
            if let Some(s) = intersect::point_side_filter(p, of) {
                bump(&self.counters.side, false);
                return s;
            }
        }
        bump(&self.counters.side, true);
        intersect::point_side_exact(p, of)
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
