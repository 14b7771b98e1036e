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

/// An end of a piece: a common point of its curve with the curve `by`, by its exact parameter
/// on its own curve.
#[derive(Debug, Clone)]
pub struct End {
    /// The parameter on the piece's curve.
    pub p: Param,
    /// The other curve through the point.
    pub by: Curve,
}

impl End {
    /// `points` as ends on the first curve of their pair (`on_first`) or on the second, each
    /// met there by `by`.
    fn all(points: &[IntersectionPoint], on_first: bool, by: Curve) -> Vec<End> {
        (points.iter())
            .map(|x| End {
                p: if on_first { &x.on_first } else { &x.on_second }.clone(),
                by,
            })
            .collect()
    }
}

impl std::ops::Deref for End {
    type Target = Param;
    fn deref(&self) -> &Param {
        &self.p
    }
}

/// A piece of a closed curve, by the exact parameters of its ends.
#[derive(Debug, Clone)]
pub enum Span {
    /// The whole curve (it meets nothing).
    Whole,
    /// From the first parameter to the second, increasing.
    Between(End, End),
    /// After the first parameter or before the second (the piece through φ = π).
    Wrapping(End, End),
}

impl Span {
    /// Whether parameter `p` lies on the closed piece.
    pub(super) fn holds<K: ConicKernel + ?Sized>(&self, kernel: &K, p: &Param) -> bool {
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

    /// Whether parameter `p` is an end of the piece (there a third curve meets its two).
    pub(super) fn has_end<K: ConicKernel + ?Sized>(&self, kernel: &K, p: &Param) -> bool {
        self.holds(kernel, p) && !self.strictly_holds(kernel, p)
    }

    /// Whether parameter `p` lies strictly inside the piece (not at an end).
    pub(super) fn strictly_holds<K: ConicKernel + ?Sized>(&self, kernel: &K, p: &Param) -> bool {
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
    agent: usize,
    bbox: BBox,
    arcs: Vec<VisibleArc>,
}

/// A finished piece of the visible boundary (proofs/partition.md §7b): a piece of the boundary
/// of `owner`'s region, outside every strictly better region, strictly inside `right`'s region
/// (`None`: no region) and inside no region of a quality between the two.
#[derive(Debug, Clone)]
pub struct Boundary {
    /// The agent whose region's boundary it is.
    pub owner: usize,
    /// The agent whose region covers it from outside (`None`: nothing does).
    pub right: Option<usize>,
    /// Its span on the owner's boundary.
    pub span: Span,
}

/// The finished boundary pieces, and whether anything degenerate was met that they do not
/// describe exactly (a vertex of three curves, identical regions, a sample on a member's
/// boundary without a strict cover): then the caller must fall back.
#[derive(Debug, Default)]
pub struct Recorder {
    /// The finished pieces.
    pub pieces: Vec<Boundary>,
    /// Whether the pieces may be wrong.
    pub degenerate: bool,
}

/// What examining one region found: whether it is hidden, its arcs, and its common points with
/// the members carrying an arc whose box meets its own (index into the set, points in order
/// along the region).
struct Examined {
    degenerate: bool,
    hidden: bool,
    arcs: Vec<VisibleArc>,
    near: Vec<(usize, Vec<IntersectionPoint>)>,
}

/// For each agent, whether its guaranteed region (`None`: empty) is hidden by strictly better
/// ones. Qualities are compared as the labeller compares them (`>` and `==` on `f64`); with a
/// quality that is not finite nothing is hidden.
pub fn hidden<K: ConicKernel + ?Sized>(
    kernel: &K,
    ellipses: &[Option<Ellipse>],
    quality: &[f64],
) -> Vec<bool> {
    hidden_recording(kernel, ellipses, quality, &mut None)
}

/// The hidden flags and every finished boundary piece: [`hidden`] with the pieces recorded and
/// every cover search exhaustive (proofs/partition.md §7b). Meant for swarms without ties (a
/// tie group's pieces are recorded with one partner only).
pub fn visible_boundary<K: ConicKernel + ?Sized>(
    kernel: &K,
    ellipses: &[Option<Ellipse>],
    quality: &[f64],
) -> (Vec<bool>, Recorder) {
    let mut rec = Some(Recorder::default());
    let h = hidden_recording(kernel, ellipses, quality, &mut rec);
    (h, rec.expect("set"))
}

fn hidden_recording<K: ConicKernel + ?Sized>(
    kernel: &K,
    ellipses: &[Option<Ellipse>],
    quality: &[f64],
    rec: &mut Option<Recorder>,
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
            let x = examine(kernel, &e, &set, rec.is_some());
            if let Some(r) = rec.as_mut() {
                r.degenerate |= x.degenerate;
            }
            if x.hidden {
                out[k] = true;
            } else {
                joining.push((k, e, x));
            }
        }
        let first = set.len();
        for (k, e, x) in joining {
            join(kernel, &mut set, k, e, x, rec);
        }
        let joined = first..set.len();
        if joined.len() > 1 {
            cut_tied(kernel, &mut set, joined, rec);
        }
    }
    if let Some(r) = rec {
        for m in &set {
            for arc in &m.arcs {
                r.pieces.push(Boundary {
                    owner: m.agent,
                    right: None,
                    span: arc.span.clone(),
                });
            }
        }
    }
    out
}

/// Rules (a) and (b) for region `e` against the visible set `set`.
fn examine<K: ConicKernel + ?Sized>(
    kernel: &K,
    e: &Ellipse,
    set: &[Member],
    exact: bool,
) -> Examined {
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
    let params: Vec<End> = (near.iter())
        .flat_map(|(m, pts)| End::all(pts, true, set[*m].curve))
        .collect();
    // Rule (a): each piece strictly inside some member, any member.
    let mut cover = Cover::new(set, &bbox);
    let mut arcs = Vec::new();
    let (cut, triple) = pieces(kernel, &Span::Whole, params);
    // The recorded pieces do not describe merged (identical) curves.
    let mut degenerate = triple || (exact && identical);
    for (span, at) in cut {
        let sample = kernel.sample_point(&curve, &at);
        if !cover.covers(kernel, e, &at, &sample) {
            if exact {
                // The pieces must be exact: every member is tried, and a sample on a member's
                // boundary (perhaps in the union's interior) cannot be decided here.
                match cover.exhaustive(kernel, &sample) {
                    Some(true) => continue,
                    Some(false) => {}
                    None => degenerate = true,
                }
            }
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
    Examined {
        hidden,
        arcs,
        near,
        degenerate,
    }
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
    /// Whether `sample` is strictly inside some candidate, trying all; `None` if it is in none
    /// and on the boundary of one.
    fn exhaustive<K: ConicKernel + ?Sized>(
        &self,
        kernel: &K,
        sample: &SamplePoint,
    ) -> Option<bool> {
        let mut on = false;
        for &m in &self.candidates {
            match kernel.side_at(sample, &self.set[m].curve) {
                Side::Inside => return Some(true),
                Side::On => on = true,
                Side::Outside => {}
            }
        }
        (!on).then_some(false)
    }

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
fn join<K: ConicKernel + ?Sized>(
    kernel: &K,
    set: &mut Vec<Member>,
    agent: usize,
    e: Ellipse,
    x: Examined,
    rec: &mut Option<Recorder>,
) {
    let curve = Curve::Ellipse(e);
    for (m, points) in x.near {
        let params = End::all(&points, false, curve);
        cut(kernel, &mut set[m], &curve, agent, params, rec);
    }
    set.push(Member {
        curve,
        agent,
        bbox: e.bbox(),
        arcs: x.arcs,
    });
}

/// After a tie group has joined as `group` (indices into the set), its members' arcs are cut
/// at their common points with each other: each was examined without the others, so its arcs
/// may still run inside them. (Only for completeness: uncut arcs are sound, just longer.)
fn cut_tied<K: ConicKernel + ?Sized>(
    kernel: &K,
    set: &mut [Member],
    group: Range<usize>,
    rec: &mut Option<Recorder>,
) {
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
            let (ga, gb) = (set[a].agent, set[b].agent);
            cut(
                kernel,
                &mut set[a],
                &cb,
                gb,
                End::all(&x.points, true, cb),
                rec,
            );
            cut(
                kernel,
                &mut set[b],
                &ca,
                ga,
                End::all(&x.points, false, ca),
                rec,
            );
        }
    }
}

/// Cuts `member`'s arcs at `params` (its common points with the curve `by`, on its own curve)
/// and drops the pieces strictly inside `by`: a piece between consecutive common points lies
/// on one side of `by`, which its sample decides.
fn cut<K: ConicKernel + ?Sized>(
    kernel: &K,
    member: &mut Member,
    by: &Curve,
    by_agent: usize,
    params: Vec<End>,
    rec: &mut Option<Recorder>,
) {
    let mut arcs = Vec::with_capacity(member.arcs.len());
    let recording = rec.is_some();
    let (mut finished, mut degenerate) = (Vec::new(), false);
    for arc in std::mem::take(&mut member.arcs) {
        // A common point at an arc's end is a vertex of three curves.
        degenerate |= recording && params.iter().any(|p| arc.span.has_end(kernel, p));
        let inner: Vec<End> = (params.iter())
            .filter(|p| arc.span.strictly_holds(kernel, p))
            .cloned()
            .collect();
        if inner.is_empty() {
            if kernel.side_at(&arc.sample, by) != Side::Inside {
                arcs.push(arc);
            } else if recording {
                finished.push(arc.span);
            }
            continue;
        }
        let (cut, triple) = pieces(kernel, &arc.span, inner);
        degenerate |= triple;
        for (span, at) in cut {
            let sample = kernel.sample_point(&member.curve, &at);
            if kernel.side_at(&sample, by) != Side::Inside {
                arcs.push(VisibleArc { span, sample });
            } else if recording {
                finished.push(span);
            }
        }
    }
    member.arcs = arcs;
    if let Some(r) = rec.as_mut() {
        r.degenerate |= degenerate;
        let owner = member.agent;
        (r.pieces).extend(finished.into_iter().map(|span| Boundary {
            owner,
            right: Some(by_agent),
            span,
        }));
    }
}

/// `span` cut at `cuts` (parameters strictly inside it, any order, repeats allowed), each piece
/// with a sample parameter strictly inside it; and whether two cuts from different curves met at
/// one point (a vertex of three curves).
pub(super) fn pieces<K: ConicKernel + ?Sized>(
    kernel: &K,
    span: &Span,
    mut cuts: Vec<End>,
) -> (Vec<(Span, Sample)>, bool) {
    cuts.sort_by(|a, b| kernel.compare(a, b));
    let mut triple = false;
    cuts.dedup_by(|a, b| {
        let same = kernel.compare(a, b) == Ordering::Equal;
        triple |= same && a.by != b.by;
        same
    });
    // The ends in order along the curve, and where the piece through φ = π starts.
    let (ends, wrap): (Vec<&End>, Option<usize>) = match span {
        Span::Whole if cuts.is_empty() => return (vec![(Span::Whole, Sample::Key(0.0))], false),
        Span::Whole => {
            let m = cuts.len();
            let mut ends: Vec<&End> = cuts.iter().collect();
            ends.push(&cuts[0]);
            (ends, Some(m - 1))
        }
        Span::Between(a, b) => {
            let ends = std::iter::once(a).chain(cuts.iter()).chain([b]).collect();
            (ends, None)
        }
        Span::Wrapping(last, first) => {
            // Cuts after `last` come first along the piece, then those before `first`.
            let high = cuts.partition_point(|p| kernel.compare(p, last) != Ordering::Greater);
            let (low, high_cuts) = cuts.split_at(high);
            let ends: Vec<&End> = std::iter::once(last)
                .chain(high_cuts.iter())
                .chain(low.iter())
                .chain([first])
                .collect();
            (ends, Some(high_cuts.len()))
        }
    };
    let out = (ends.windows(2).enumerate())
        .map(|(i, w)| {
            if Some(i) == wrap {
                let s = kernel.sample_wrapping(w[1], w[0]);
                (Span::Wrapping(w[0].clone(), w[1].clone()), s)
            } else {
                let s = kernel.sample_between(w[0], w[1]);
                (Span::Between(w[0].clone(), w[1].clone()), s)
            }
        })
        .collect();
    (out, triple)
}
