//! Hidden guaranteed regions: the agents whose region lies in the closure of the union of the
//! strictly better regions, so that no label of the partition (eqs. 14–16) and no term of the
//! gradient depends on them. The output-sensitive partition ([`super::PartitionMethod::Visible`])
//! leaves them out of its arrangement. proofs/partition.md §"The output-sensitive partition"
//! proves the rule; every decision is one of the kernel's exact predicates.
//!
//! Regions are examined in decreasing quality, a tie group at a time. For region C_k the
//! *visible set* S is the strictly better regions kept so far whose boundary showed a visible
//! arc when they were examined. C_k is hidden when
//! (a) every arc of ∂C_k between consecutive common points with S lies strictly inside a
//! member of S, and (b) no visible arc of a member of S meets C_k (its sample point strictly
//! outside C_k and no common point of the two boundaries on it). Anything else keeps C_k, which
//! is always correct: keeping a region never changes the partition.

use crate::arrangement::candidates::{BBox, overlap};
use crate::kernel::{
    ConicKernel, Curve, Ellipse, IntersectionPoint, Param, Sample, SamplePoint, Side,
};
use std::cmp::Ordering;

/// A piece of a closed curve, by the exact parameters of its ends.
enum Span {
    /// The whole curve (it meets nothing).
    Whole,
    /// From the first parameter to the second, increasing.
    Between(Param, Param),
    /// After the first parameter or before the second (the piece through φ = π).
    Wrapping(Param, Param),
}

impl Span {
    /// Whether parameter `p` lies on the closed piece.
    fn holds<K: ConicKernel + ?Sized>(&self, kernel: &K, p: &Param) -> bool {
        match self {
            Span::Whole => true,
            Span::Between(a, b) => {
                kernel.compare(a, p) != Ordering::Greater
                    && kernel.compare(p, b) != Ordering::Greater
            }
            Span::Wrapping(last, first) => {
                kernel.compare(p, last) != Ordering::Less
                    || kernel.compare(p, first) != Ordering::Greater
            }
        }
    }

    /// Whether parameter `p` lies strictly inside the piece (not at an end).
    fn strictly_holds<K: ConicKernel + ?Sized>(&self, kernel: &K, p: &Param) -> bool {
        match self {
            Span::Whole => true,
            Span::Between(a, b) => {
                kernel.compare(a, p) == Ordering::Less && kernel.compare(p, b) == Ordering::Less
            }
            Span::Wrapping(last, first) => {
                kernel.compare(p, last) == Ordering::Greater
                    || kernel.compare(p, first) == Ordering::Less
            }
        }
    }
}

/// An arc of a member's boundary strictly inside no member of the visible set.
struct VisibleArc {
    span: Span,
    sample: SamplePoint,
}

/// A member of the visible set, with the arcs of its boundary on no other member's interior:
/// together they hold every point of the boundary of the set's union but finitely many.
struct Member {
    curve: Curve,
    bbox: BBox,
    arcs: Vec<VisibleArc>,
}

/// What examining one region found: whether it is hidden, its visible arcs, and its common
/// points with the members whose boxes meet its own (index into the set, points in order along
/// the region).
struct Examined {
    hidden: bool,
    arcs: Vec<VisibleArc>,
    near: Vec<(usize, Vec<IntersectionPoint>)>,
}

/// For each agent, whether its guaranteed region (`None`: empty) is hidden by strictly better
/// ones. Qualities are compared as the labeller compares them (`>` and `==` on `f64`); with a
/// quality that is not finite nothing is hidden.
pub(crate) fn hidden<K: ConicKernel + ?Sized>(
    kernel: &K,
    ellipses: &[Option<Ellipse>],
    quality: &[f64],
) -> Vec<bool> {
    let mut out = vec![false; ellipses.len()];
    if quality.iter().any(|q| !q.is_finite()) {
        return out;
    }
    let mut order: Vec<usize> = (0..ellipses.len())
        .filter(|&i| ellipses[i].is_some())
        .collect();
    order.sort_by(|&a, &b| quality[b].total_cmp(&quality[a]).then(a.cmp(&b)));
    let mut set: Vec<Member> = Vec::new();
    for group in order.chunk_by(|&a, &b| quality[a] == quality[b]) {
        // Tied agents are not better than each other: the group joins the set afterwards.
        let mut joining = Vec::new();
        for &k in group {
            let e = ellipses[k].expect("filtered");
            let x = examine(kernel, &e, &set);
            if x.hidden {
                out[k] = true;
            } else {
                joining.push((e, x));
            }
        }
        for (e, x) in joining {
            join(kernel, &mut set, e, x);
        }
    }
    out
}

/// Rules (a) and (b) for region `e` against the visible set `set`.
fn examine<K: ConicKernel + ?Sized>(kernel: &K, e: &Ellipse, set: &[Member]) -> Examined {
    let (curve, bbox) = (Curve::Ellipse(*e), e.bbox());
    let near: Vec<(usize, Vec<IntersectionPoint>)> = (0..set.len())
        .filter(|&m| overlap(&set[m].bbox, &bbox))
        .map(|m| {
            let Curve::Ellipse(f) = set[m].curve else {
                unreachable!("members are ellipses")
            };
            (m, kernel.intersect_ellipses(e, &f).points)
        })
        .collect();
    let params: Vec<&Param> = (near.iter())
        .flat_map(|(_, pts)| pts.iter().map(|p| &p.on_first))
        .collect();
    // Rule (a): the member that covered the previous piece is tried first.
    let mut last = 0;
    let mut arcs = Vec::new();
    for (span, at) in pieces(kernel, &Span::Whole, params) {
        let sample = kernel.sample_point(&curve, &at);
        let covering = (0..near.len())
            .map(|t| (last + t) % near.len())
            .find(|&t| kernel.side_at(&sample, &set[near[t].0].curve) == Side::Inside);
        match covering {
            Some(t) => last = t,
            None => arcs.push(VisibleArc { span, sample }),
        }
    }
    // Rule (b): no arc of a member reaches into C_k.
    let hidden = arcs.is_empty()
        && near.iter().all(|(m, points)| {
            set[*m].arcs.iter().all(|arc| {
                kernel.side_at(&arc.sample, &curve) == Side::Outside
                    && !points.iter().any(|p| arc.span.holds(kernel, &p.on_second))
            })
        });
    Examined { hidden, arcs, near }
}

/// Adds a kept region to the set: the members' arcs are cut at their common points with it and
/// the pieces strictly inside it dropped.
fn join<K: ConicKernel + ?Sized>(kernel: &K, set: &mut Vec<Member>, e: Ellipse, x: Examined) {
    let curve = Curve::Ellipse(e);
    for (m, points) in x.near {
        let member = &mut set[m];
        let mut arcs = Vec::with_capacity(member.arcs.len());
        for arc in std::mem::take(&mut member.arcs) {
            let inner: Vec<&Param> = (points.iter().map(|p| &p.on_second))
                .filter(|p| arc.span.strictly_holds(kernel, p))
                .collect();
            if inner.is_empty() {
                if kernel.side_at(&arc.sample, &curve) != Side::Inside {
                    arcs.push(arc);
                }
                continue;
            }
            for (span, at) in pieces(kernel, &arc.span, inner) {
                let sample = kernel.sample_point(&member.curve, &at);
                if kernel.side_at(&sample, &curve) != Side::Inside {
                    arcs.push(VisibleArc { span, sample });
                }
            }
        }
        member.arcs = arcs;
    }
    set.push(Member {
        curve,
        bbox: e.bbox(),
        arcs: x.arcs,
    });
}

/// `span` cut at `cuts` (parameters strictly inside it, any order, repeats allowed), each piece
/// with a sample parameter strictly inside it.
fn pieces<'a, K: ConicKernel + ?Sized>(
    kernel: &K,
    span: &'a Span,
    mut cuts: Vec<&'a Param>,
) -> Vec<(Span, Sample)> {
    cuts.sort_by(|a, b| kernel.compare(a, b));
    cuts.dedup_by(|a, b| kernel.compare(a, b) == Ordering::Equal);
    // The ends in order along the curve, and where the piece through φ = π starts.
    let (ends, wrap): (Vec<&Param>, Option<usize>) = match span {
        Span::Whole if cuts.is_empty() => return vec![(Span::Whole, Sample::Key(0.0))],
        Span::Whole => {
            let m = cuts.len();
            let mut ends = cuts.clone();
            ends.push(cuts[0]);
            (ends, Some(m - 1))
        }
        Span::Between(a, b) => {
            let ends = std::iter::once(a).chain(cuts).chain([b]).collect();
            (ends, None)
        }
        Span::Wrapping(last, first) => {
            // Cuts after `last` come first along the piece, then those before `first`.
            let high = cuts.partition_point(|p| kernel.compare(p, last) != Ordering::Greater);
            let (low, high_cuts) = cuts.split_at(high);
            let ends: Vec<&Param> = std::iter::once(last)
                .chain(high_cuts.iter().copied())
                .chain(low.iter().copied())
                .chain([first])
                .collect();
            (ends, Some(high_cuts.len()))
        }
    };
    (ends.windows(2).enumerate())
        .map(|(i, w)| {
            if Some(i) == wrap {
                let s = kernel.sample_wrapping(w[1], w[0]);
                (Span::Wrapping(w[0].clone(), w[1].clone()), s)
            } else {
                let s = kernel.sample_between(w[0], w[1]);
                (Span::Between(w[0].clone(), w[1].clone()), s)
            }
        })
        .collect()
}
