//! Phase 5 of [`Arrangement::build`](super::Arrangement::build): splitting each curve into
//! sub-arcs.
//!
//! Input: phase 4's positions and vertices, and each curve's neighbours. Output: each curve's
//! sub-arcs in order (from each position to the next; an ellipse's last one wraps round through
//! φ = π to its first), with a sample parameter strictly inside, the end parameters refined to
//! `f64` precision, the ellipse curves strictly containing it, and the passages of the curve
//! through its vertices. Invariant: consecutive sub-arcs share a vertex and an end parameter, and
//! the containment of a sub-arc differs from its predecessor's exactly by the curves met with odd
//! multiplicity at the vertex between them (proofs/partition.md).

use super::incidences::{Incidences, Neighbors};
use super::vertices::{Position, VertexUnion};
use super::{Arrangement, Edge, NO_PARAM, ParamRef, Passage, Placement, Vertex};
use crate::kernel::{ConicKernel, Curve, RefinedParam, Sample, Side};
use std::f64::consts::PI;
use std::ops::Range;

/// Where a sub-arc starts and ends.
#[derive(Clone, Copy)]
struct SubArcEnds {
    /// Its parameter range (angles unwrapped on an ellipse).
    range: [f64; 2],
    /// (cos, sin) at each end (on an ellipse).
    cos_sin: [[f64; 2]; 2],
    /// Its end vertices.
    vertices: [Option<usize>; 2],
    /// Where their exact parameters are kept.
    params: [ParamRef; 2],
}

impl SubArcEnds {
    /// A closed curve meeting nothing: the whole ellipse from φ = −π, no vertices.
    const WHOLE: SubArcEnds = SubArcEnds {
        range: [-PI, PI],
        cos_sin: [[-1.0, 0.0]; 2],
        vertices: [None, None],
        params: [NO_PARAM; 2],
    };
}

/// One curve's positions as its sub-arcs' ends need them: vertex, refined parameter and
/// parameter reference of each (buffers reused from curve to curve).
#[derive(Default)]
struct Ends {
    vertex: Vec<usize>,
    refined: Vec<RefinedParam>,
    param: Vec<ParamRef>,
}

impl Ends {
    /// The ends of sub-arc `idx` of a curve with these `k > 0` positions.
    fn of(&self, idx: usize) -> SubArcEnds {
        let k = self.vertex.len();
        let (i, j) = (idx, (idx + 1) % k);
        let turn = if j == 0 { 2.0 * PI } else { 0.0 };
        SubArcEnds {
            range: [self.refined[i].angle, self.refined[j].angle + turn],
            cos_sin: [self.refined[i].cos_sin, self.refined[j].cos_sin],
            vertices: [Some(self.vertex[i]), Some(self.vertex[j])],
            params: [self.param[i], self.param[j]],
        }
    }
}

/// Phase 5, curve by curve.
pub(super) struct Splitter<'a, K: ?Sized> {
    pub kernel: &'a K,
    pub col: &'a Incidences,
    pub union: &'a VertexUnion,
    pub neighbors: &'a Neighbors,
    /// How many curves are ellipses (they come first).
    pub ellipses: usize,
    ends: Ends,
    inside: Vec<usize>,
    /// Per vertex, the first ellipse that refined it and the point's (cos, sin) there: the other
    /// ellipses through the vertex project this one point (one point per vertex).
    anchors: Vec<Option<(usize, [f64; 2])>>,
}

impl<'a, K: ConicKernel + ?Sized> Splitter<'a, K> {
    pub fn new(
        kernel: &'a K,
        col: &'a Incidences,
        union: &'a VertexUnion,
        neighbors: &'a Neighbors,
        ellipses: usize,
        vertices: usize,
    ) -> Self {
        Splitter {
            kernel,
            col,
            union,
            neighbors,
            ellipses,
            ends: Ends::default(),
            inside: Vec::new(),
            anchors: vec![None; vertices],
        }
    }

    /// Splits curve `c` of `arr` (see the module documentation). Containment is tested directly
    /// on the first sub-arc; afterwards a curve met with odd multiplicity toggles in or out.
    pub fn split(&mut self, arr: &mut Arrangement, c: usize) {
        let curve = arr.curves[c].curve;
        let union = self.union;
        let ps = union.positions(c);
        self.prepare_ends(arr, curve, c, ps);
        let k = ps.len();
        let n_sub = match (k, matches!(curve, Curve::Ellipse(_))) {
            (0, _) => 1,
            (_, true) => k,
            (_, false) => k - 1,
        };
        let mut first = Some(self.sample(ps, 0));
        self.first_containment(arr, &curve, c, first.as_ref().expect("set"));
        arr.curves[c].edges.reserve_exact(n_sub);
        for idx in 0..n_sub {
            if idx > 0 {
                self.toggle_containment(&ps[idx]);
            }
            let e = arr.edges.len();
            let range = arr.containment.len()..arr.containment.len() + self.inside.len();
            arr.containment.extend_from_slice(&self.inside);
            let ends = if k == 0 {
                SubArcEnds::WHOLE
            } else {
                self.ends.of(idx)
            };
            let sample = first.take().unwrap_or_else(|| self.sample(ps, idx));
            arr.edges.push(sub_arc(c, &ends, range, sample));
            arr.curves[c].edges.push(e);
            if let Some(v) = ends.vertices[0] {
                passage(&mut arr.vertices[v], c).leaving = Some(e);
            }
            if let Some(v) = ends.vertices[1] {
                passage(&mut arr.vertices[v], c).arriving = Some(e);
            }
        }
    }

    /// Each position's vertex, parameter reference and, on an ellipse, end point to `f64`
    /// precision, kept in the exact order (a refined value never passes its predecessor's).
    /// Every ellipse through a vertex after the first projects the first one's point.
    fn prepare_ends(&mut self, arr: &Arrangement, curve: Curve, c: usize, ps: &[Position]) {
        let (col, ends) = (self.col, &mut self.ends);
        ends.vertex.clear();
        ends.vertex
            .extend(ps.iter().map(|p| self.union.vertex(col, p)));
        ends.param.clear();
        ends.param.extend(ps.iter().map(|p| col.param_ref(&p.inc)));
        ends.refined.clear();
        for (pos, &v) in ps.iter().zip(&ends.vertex) {
            let at = col.param(&pos.inc);
            let r = match &curve {
                Curve::Ellipse(e) => match self.anchors[v] {
                    Some((a, u)) => {
                        let Curve::Ellipse(from) = &arr.curves[a].curve else {
                            unreachable!("anchors are ellipses")
                        };
                        self.kernel.project(e, from, u, at)
                    }
                    None => {
                        let other = &arr.curves[pos.inc.other as usize].curve;
                        let r = self.kernel.refine(e, other, at);
                        self.anchors[v] = Some((c, r.cos_sin));
                        r
                    }
                },
                Curve::Segment(_) => RefinedParam {
                    key: at.key(),
                    angle: at.key(),
                    cos_sin: [0.0; 2],
                },
            };
            let r = match ends.refined.last() {
                Some(prev) if prev.key > r.key => *prev,
                _ => r,
            };
            ends.refined.push(r);
        }
    }

    /// A parameter strictly inside sub-arc `idx`, which runs from position `idx` to the next.
    fn sample(&self, ps: &[Position], idx: usize) -> Sample {
        let param = |i: usize| self.col.param(&ps[i].inc);
        let k = ps.len();
        match (k, (idx + 1) % k.max(1)) {
            (0, _) => Sample::Key(0.0),
            (_, 0) => self.kernel.sample_wrapping(param(0), param(k - 1)),
            (_, j) => self.kernel.sample_between(param(idx), param(j)),
        }
    }

    /// The ellipse curves among `c`'s neighbours that strictly contain the point of `curve` at
    /// `first`, increasing.
    fn first_containment(&mut self, arr: &Arrangement, curve: &Curve, c: usize, first: &Sample) {
        let (kernel, ellipses) = (self.kernel, self.ellipses);
        let at = kernel.sample_point(curve, first);
        self.inside.clear();
        self.inside
            .extend(self.neighbors.of(c).iter().copied().filter(|&x| {
                x < ellipses && kernel.side_at(&at, &arr.curves[x].curve) == Side::Inside
            }));
        self.inside.sort_unstable();
        self.inside.dedup();
    }

    /// Crossing position `p`: each ellipse met there with odd multiplicity goes in or out.
    fn toggle_containment(&mut self, p: &Position) {
        for m in self.union.meets(p) {
            let other = m.other as usize;
            if other < self.ellipses && m.multiplicity % 2 == 1 {
                match self.inside.binary_search(&other) {
                    Ok(pos) => {
                        self.inside.remove(pos);
                    }
                    Err(pos) => self.inside.insert(pos, other),
                }
            }
        }
    }
}

/// Sub-arc of curve `c` with these ends, containment set (a range of the arrangement's list)
/// and sample; its placement is decided in phase 6.
fn sub_arc(c: usize, ends: &SubArcEnds, inside: Range<usize>, sample: Sample) -> Edge {
    Edge {
        curve: c,
        from: ends.vertices[0],
        to: ends.vertices[1],
        start: ends.range[0],
        end: ends.range[1],
        cos_sin: ends.cos_sin,
        params: ends.params,
        inside,
        placement: Placement::Inside,
        sample,
    }
}

/// The passage of `curve` through `v`, added if it is not there yet.
fn passage(v: &mut Vertex, curve: usize) -> &mut Passage {
    let i = match v.passages.iter().position(|p| p.curve == curve) {
        Some(i) => i,
        None => {
            v.passages.push(Passage {
                curve,
                arriving: None,
                leaving: None,
            });
            v.passages.len() - 1
        }
    };
    &mut v.passages[i]
}
