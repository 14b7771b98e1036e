//! Phase 1 of [`Arrangement::build`](super::Arrangement::build): the candidate pairs and the
//! merging of identical ellipses.
//!
//! Input: the ellipses with their owners, and Ω's edges. Output: the arrangement's curves (one
//! per class of identical ellipses, in order of its first member, then one per edge of Ω), the
//! curve of each input ellipse, the kernel's answer for every pair of distinct curves whose
//! bounding boxes meet, and Ω's corners (the common points of consecutive edges). Invariant: no
//! two curves are the same ellipse, and every common point of two curves is in exactly one
//! [`Meeting`].

use super::ArrCurve;
use super::candidates::{overlap, overlapping_pairs};
use super::dsu::Dsu;
use crate::kernel::{
    ConicKernel, Curve, Ellipse, EllipseRelation, IntersectionPoint, Param, Segment,
};
use smallvec::SmallVec;

/// What two curves `a` and `b` of the arrangement have in common, as the kernel answered: the
/// points in increasing order along `a` (`a < b`, except at Ω's corners).
pub(super) struct Meeting {
    pub a: usize,
    pub b: usize,
    pub points: Vec<IntersectionPoint>,
}

/// The output of phase 1.
pub(super) struct CurveSet {
    /// Ellipse curves first, then Ω's edges.
    pub curves: Vec<ArrCurve>,
    /// For each input ellipse, its curve.
    pub curve_of_input: Vec<usize>,
    /// How many of `curves` are ellipses.
    pub ellipses: usize,
    /// Meetings of two ellipses (in pair order), then of an ellipse and an edge of Ω, then of
    /// two consecutive edges of Ω at its corners.
    pub meetings: Vec<Meeting>,
}

impl CurveSet {
    /// Runs phase 1 (see the module documentation).
    pub fn build<K: ConicKernel + ?Sized>(
        kernel: &K,
        ellipses: &[(Ellipse, usize)],
        region: &[Segment],
    ) -> CurveSet {
        let n = ellipses.len();
        let boxes: Vec<_> = ellipses.iter().map(|(e, _)| e.bbox()).collect();
        let mut identical = Dsu::new(n);
        let mut pairs = Vec::new();
        for (i, j) in overlapping_pairs(&boxes) {
            let x = kernel.intersect_ellipses(&ellipses[i].0, &ellipses[j].0);
            if x.relation == EllipseRelation::Identical {
                identical.union(i, j);
            } else {
                pairs.push((i, j, x.points));
            }
        }
        let mut set = CurveSet::merged(ellipses, &mut identical, region);
        let hits = set.segment_hits(kernel, region);
        set.meetings
            .reserve_exact(pairs.len() + hits.len() + region.len());
        for (i, j, points) in pairs {
            // A pair with a merged duplicate repeats its representative's pair.
            if identical.find(i) == i && identical.find(j) == j {
                let (a, b) = (set.curve_of_input[i], set.curve_of_input[j]);
                set.meetings.push(Meeting { a, b, points });
            }
        }
        set.meetings.extend(hits);
        set.add_corners(region);
        set
    }

    /// Ω's vertices: vertex k is s = 0 on edge k and s = 1 on edge k − 1.
    fn add_corners(&mut self, region: &[Segment]) {
        let m = region.len();
        for (k, edge) in region.iter().enumerate() {
            let corner = IntersectionPoint {
                on_first: Param::segment_point(0.0),
                on_second: Param::segment_point(1.0),
                point: edge.start(),
                point_error: 0.0,
                multiplicity: 1,
            };
            self.meetings.push(Meeting {
                a: self.ellipses + k,
                b: self.ellipses + (k + m - 1) % m,
                points: vec![corner],
            });
        }
    }

    /// The curves: one per class of `identical` ellipses (all owners kept), then Ω's edges.
    fn merged(ellipses: &[(Ellipse, usize)], identical: &mut Dsu, region: &[Segment]) -> Self {
        let n = ellipses.len();
        let mut curve_of_input = vec![usize::MAX; n];
        let mut curves: Vec<ArrCurve> = Vec::with_capacity(n + region.len());
        for (i, &(e, owner)) in ellipses.iter().enumerate() {
            let r = identical.find(i);
            if r == i {
                curve_of_input[i] = curves.len();
                curves.push(ArrCurve::new(Curve::Ellipse(e), None));
            } else {
                curve_of_input[i] = curve_of_input[r];
            }
            curves[curve_of_input[i]].owners.push(owner);
        }
        let n_ell = curves.len();
        curves.extend(
            (region.iter().enumerate()).map(|(k, s)| ArrCurve::new(Curve::Segment(*s), Some(k))),
        );
        CurveSet {
            curves,
            curve_of_input,
            ellipses: n_ell,
            meetings: Vec::new(),
        }
    }

    /// The meetings of every ellipse curve with the edges of Ω whose boxes meet its own.
    fn segment_hits<K: ConicKernel + ?Sized>(
        &self,
        kernel: &K,
        region: &[Segment],
    ) -> Vec<Meeting> {
        let mut hits = Vec::new();
        for (c, curve) in self.curves[..self.ellipses].iter().enumerate() {
            let Curve::Ellipse(e) = curve.curve else {
                unreachable!("ellipse curves come first")
            };
            for (k, s) in region.iter().enumerate() {
                if overlap(&e.bbox(), &s.bbox()) {
                    let points = kernel.intersect_segment(&e, s).points;
                    hits.push(Meeting {
                        a: c,
                        b: self.ellipses + k,
                        points,
                    });
                }
            }
        }
        hits
    }
}

impl ArrCurve {
    fn new(curve: Curve, region_edge: Option<usize>) -> Self {
        ArrCurve {
            curve,
            owners: SmallVec::new(),
            region_edge,
            edges: Vec::new(),
        }
    }
}
