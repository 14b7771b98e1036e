//! Hidden guaranteed regions: the agents whose region lies in the closure of the union of the
//! strictly better regions, so that no label of the partition (eqs. 14–16) and no term of the
//! gradient depends on them. The output-sensitive partition ([`super::PartitionMethod::Visible`])
//! leaves them out of its arrangement. proofs/partition.md §"The output-sensitive partition"
//! proves the rule; every decision is one of the kernel's exact predicates.
//!
//! Regions are examined in decreasing quality, a tie group at a time, against the *set* S of
//! the strictly better regions kept so far. Each member keeps *arcs*, pieces of its boundary
//! that together hold the boundary of S's union; a member whose arcs are all gone is interior
//! and only matters as a cover. With A the members carrying arcs whose box meets C_k's box,
//! C_k is hidden when (a) every piece of ∂C_k between consecutive common points with A lies
//! strictly inside some member (any member), and (b) no arc of A meets C_k (its sample point
//! strictly outside C_k and no common point of the two boundaries on it). Anything else keeps
//! C_k, which is always correct: keeping a region never changes the partition.

use crate::arrangement::candidates::{BBox, overlap};
use crate::kernel::{
    ConicKernel, Curve, Ellipse, EllipseRelation, IntersectionPoint, Param, Sample, SamplePoint,
    Side, key_to_angle,
};
use std::cmp::Ordering;
use std::ops::Range;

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

/// A piece of a member's boundary that may bound the set's union: every point of the union's
/// boundary lies on the closure of some member's arc (proofs/partition.md §7a).
struct VisibleArc {
    span: Span,
    sample: SamplePoint,
}

/// A member of the visible set: a kept strictly better region, with its arcs (none once the
/// union's boundary has left its curve: it then only covers).
struct Member {
    curve: Curve,
    bbox: BBox,
    arcs: Vec<VisibleArc>,
}

/// What examining one region found: whether it is hidden, its arcs, and its common points with
/// the members carrying an arc whose box meets its own (index into the set, points in order
/// along the region).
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
        let first = set.len();
        for (e, x) in joining {
            join(kernel, &mut set, e, x);
        }
        let joined = first..set.len();
        if joined.len() > 1 {
            cut_tied(kernel, &mut set, joined);
        }
    }
    out
}

/// Rules (a) and (b) for region `e` against the visible set `set`.
fn examine<K: ConicKernel + ?Sized>(kernel: &K, e: &Ellipse, set: &[Member]) -> Examined {
    let (curve, bbox) = (Curve::Ellipse(*e), e.bbox());
    // Only members with an arc near C_k can bring the union's boundary to it.
    let mut identical = false;
    let near: Vec<(usize, Vec<IntersectionPoint>)> = (0..set.len())
        .filter(|&m| !set[m].arcs.is_empty() && overlap(&set[m].bbox, &bbox))
        .map(|m| {
            let Curve::Ellipse(f) = set[m].curve else {
                unreachable!("members are ellipses")
            };
            let x = kernel.intersect_ellipses(e, &f);
            identical |= x.relation == EllipseRelation::Identical;
            (m, x.points)
        })
        .collect();
    let params: Vec<&Param> = (near.iter())
        .flat_map(|(_, pts)| pts.iter().map(|p| &p.on_first))
        .collect();
    // Rule (a): each piece strictly inside some member, any member.
    let mut cover = Cover::new(set, &bbox);
    let mut arcs = Vec::new();
    for (span, at) in pieces(kernel, &Span::Whole, params) {
        let sample = kernel.sample_point(&curve, &at);
        if !cover.covers(kernel, e, &at, &sample) {
            arcs.push(VisibleArc { span, sample });
        }
    }
    // Rule (b): no arc of a member reaches into C_k (an identical member's arcs lie on ∂C_k).
    let hidden = arcs.is_empty()
        && !identical
        && near.iter().all(|(m, points)| {
            set[*m].arcs.iter().all(|arc| {
                kernel.side_at(&arc.sample, &curve) == Side::Outside
                    && !points.iter().any(|p| arc.span.holds(kernel, &p.on_second))
            })
        });
    Examined { hidden, arcs, near }
}

/// The members that may strictly contain a point of C_k: those whose boxes meet C_k's, searched
/// from the one that covered the previous piece, then those whose boxes hold the sample's
/// approximate position. The positions only order the search: the kernel's exact side test
/// decides, and a member missed keeps the region, which is always correct.
struct Cover<'a> {
    set: &'a [Member],
    candidates: Vec<usize>,
    last: Option<usize>,
}

impl<'a> Cover<'a> {
    fn new(set: &'a [Member], bbox: &BBox) -> Self {
        let candidates = (0..set.len())
            .filter(|&m| overlap(&set[m].bbox, bbox))
            .collect();
        Cover {
            set,
            candidates,
            last: None,
        }
    }

    /// Whether the point `sample` of `e` at `at` is strictly inside some member.
    fn covers<K: ConicKernel + ?Sized>(
        &mut self,
        kernel: &K,
        e: &Ellipse,
        at: &Sample,
        sample: &SamplePoint,
    ) -> bool {
        let inside = |m: usize| kernel.side_at(sample, &self.set[m].curve) == Side::Inside;
        if self.last.is_some_and(inside) {
            return true;
        }
        let q = approximate_point(e, at);
        let holds = |b: &BBox| b[0] <= q[0] && q[0] <= b[2] && b[1] <= q[1] && q[1] <= b[3];
        let found = (self.candidates.iter().copied())
            .filter(|&m| Some(m) != self.last && holds(&self.set[m].bbox))
            .find(|&m| inside(m));
        if found.is_some() {
            self.last = found;
        }
        found.is_some()
    }
}

/// The point of `e` at sample parameter `at`, in floating point (only to order a search).
fn approximate_point(e: &Ellipse, at: &Sample) -> [f64; 2] {
    let phi = match at {
        Sample::Key(k) => key_to_angle(*k),
        Sample::Exact(t) => 2.0 * t.to_f64().atan(),
        Sample::Infinity => std::f64::consts::PI,
    };
    e.point(phi)
}

/// Adds a kept region to the set: the arcs of the members it was examined against (those with
/// an arc near it) are cut at their common points with it and the pieces strictly inside it
/// dropped.
fn join<K: ConicKernel + ?Sized>(kernel: &K, set: &mut Vec<Member>, e: Ellipse, x: Examined) {
    let curve = Curve::Ellipse(e);
    for (m, points) in x.near {
        let params = points.iter().map(|p| &p.on_second).collect();
        cut(kernel, &mut set[m], &curve, params);
    }
    set.push(Member {
        curve,
        bbox: e.bbox(),
        arcs: x.arcs,
    });
}

/// After a tie group has joined as `group` (indices into the set), its members' arcs are cut
/// at their common points with each other: each was examined without the others, so its arcs
/// may still run inside them. (Only for completeness: uncut arcs are sound, just longer.)
fn cut_tied<K: ConicKernel + ?Sized>(kernel: &K, set: &mut [Member], group: Range<usize>) {
    for a in group.clone() {
        for b in a + 1..group.end {
            let carries = |m: &Member| !m.arcs.is_empty();
            if !(carries(&set[a]) || carries(&set[b])) || !overlap(&set[a].bbox, &set[b].bbox) {
                continue;
            }
            let (Curve::Ellipse(ea), Curve::Ellipse(eb)) = (set[a].curve, set[b].curve) else {
                unreachable!("members are ellipses")
            };
            let x = kernel.intersect_ellipses(&ea, &eb);
            if x.relation == EllipseRelation::Identical {
                continue;
            }
            let (ca, cb) = (set[a].curve, set[b].curve);
            cut(
                kernel,
                &mut set[a],
                &cb,
                x.points.iter().map(|p| &p.on_first).collect(),
            );
            cut(
                kernel,
                &mut set[b],
                &ca,
                x.points.iter().map(|p| &p.on_second).collect(),
            );
        }
    }
}

/// Cuts `member`'s arcs at `params` (its common points with the curve `by`, on its own curve)
/// and drops the pieces strictly inside `by`: a piece between consecutive common points lies
/// on one side of `by`, which its sample decides.
fn cut<K: ConicKernel + ?Sized>(kernel: &K, member: &mut Member, by: &Curve, params: Vec<&Param>) {
    let mut arcs = Vec::with_capacity(member.arcs.len());
    for arc in std::mem::take(&mut member.arcs) {
        let inner: Vec<&Param> = (params.iter().copied())
            .filter(|p| arc.span.strictly_holds(kernel, p))
            .collect();
        if inner.is_empty() {
            if kernel.side_at(&arc.sample, by) != Side::Inside {
                arcs.push(arc);
            }
            continue;
        }
        for (span, at) in pieces(kernel, &arc.span, inner) {
            let sample = kernel.sample_point(&member.curve, &at);
            if kernel.side_at(&sample, by) != Side::Inside {
                arcs.push(VisibleArc { span, sample });
            }
        }
    }
    member.arcs = arcs;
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
