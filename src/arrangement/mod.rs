//! The arrangement of arcs: every guaranteed ellipse and every edge of Ω split at its intersection
//! points (exactly ordered along it) into sub-arcs, each knowing which ellipses strictly contain
//! it and where it lies relative to Ω. Pure combinatorics: every geometric question goes to the
//! [`Kernel`]. The classification rule is in proofs/partition.md.

pub mod candidates;
pub mod check;
mod rotation;

pub use rotation::{HalfEdge, Turn};

use crate::kernel::{
    Curve, Ellipse, EllipseRelation, IntersectionPoint, Kernel, Param, RefinedParam, Sample,
    Segment, Side,
};
use candidates::{overlap, overlapping_pairs};
use smallvec::SmallVec;

/// A curve of the arrangement: a guaranteed ellipse (identical ellipses merged, all owners kept)
/// or an edge of Ω.
#[derive(Debug, Clone)]
pub struct ArrCurve {
    /// The curve.
    pub curve: Curve,
    /// Agents whose guaranteed ellipse this is (empty for an edge of Ω).
    pub owners: SmallVec<[usize; 1]>,
    /// For an edge of Ω, its index (edge k runs from vertex k to vertex k + 1).
    pub region_edge: Option<usize>,
    /// Its sub-arcs, in order along the curve.
    pub edges: Vec<usize>,
}

/// Where a sub-arc lies relative to Ω.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Placement {
    /// In the interior of Ω.
    Inside,
    /// On ∂Ω (a piece of an edge of Ω): Ω lies to its left.
    Boundary,
    /// Outside Ω.
    Outside,
}

/// A sub-arc: the part of a curve between two consecutive vertices.
#[derive(Debug, Clone)]
pub struct Edge {
    /// Index into [`Arrangement::curves`].
    pub curve: usize,
    /// Start vertex; `None` for a closed curve that meets nothing.
    pub from: Option<usize>,
    /// End vertex; `None` for a closed curve that meets nothing.
    pub to: Option<usize>,
    /// Start parameter: angle φ on an ellipse, s on a segment.
    pub start: f64,
    /// End parameter, not less than `start` (angles unwrapped; equal only for distinct
    /// vertices closer than `f64` resolves: the order of vertices is exact, not their angles).
    pub end: f64,
    /// On an ellipse, (cos, sin) of `start` and of `end`, to `f64` precision
    /// ([`Kernel::refine`]).
    pub cos_sin: [[f64; 2]; 2],
    /// Where the parameters of its start and end vertices are kept.
    params: [ParamRef; 2],
    /// Where [`Arrangement::inside`] keeps the ellipse curves strictly containing the sub-arc.
    pub(crate) inside: std::ops::Range<usize>,
    /// Where it lies relative to Ω.
    pub placement: Placement,
    /// A parameter strictly inside the sub-arc.
    pub sample: Sample,
}

impl Edge {
    /// The parameter range with the cosines and sines at its ends (meaningful on an ellipse).
    pub fn span(&self) -> crate::coverage::integrals::ArcSpan {
        crate::coverage::integrals::ArcSpan {
            start: self.start,
            end: self.end,
            start_cs: self.cos_sin[0],
            end_cs: self.cos_sin[1],
        }
    }
}

/// Where a vertex's exact parameter on a curve is kept: twice the global number of the kernel's
/// point, plus 1 for its parameter on the second curve; [`NO_PARAM`] for none.
type ParamRef = u32;

/// No parameter (a closed curve meeting nothing).
const NO_PARAM: ParamRef = u32::MAX;

/// Two curves meeting at a vertex, with their intersection multiplicity there.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Contact {
    /// First curve.
    pub a: usize,
    /// Second curve.
    pub b: usize,
    /// Intersection multiplicity (1 crossing, 2 tangency, …).
    pub multiplicity: u8,
}

/// A curve passing through a vertex, with its sub-arcs on each side.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Passage {
    /// The curve.
    pub curve: usize,
    /// The sub-arc arriving at the vertex (`None` at the start of an edge of Ω).
    pub arriving: Option<usize>,
    /// The sub-arc leaving the vertex (`None` at the end of an edge of Ω).
    pub leaving: Option<usize>,
}

/// A vertex: a distinct intersection or tangency point (or a vertex of Ω).
#[derive(Debug, Clone)]
pub struct Vertex {
    /// Coordinates (f64 approximation).
    pub point: [f64; 2],
    /// A bound on the distance to the exact point.
    pub error: f64,
    /// The curves through it.
    pub passages: SmallVec<[Passage; 2]>,
    /// Pairs of curves meeting here and their multiplicities.
    pub contacts: SmallVec<[Contact; 1]>,
}

/// The arrangement of ellipses and, optionally, the edges of Ω.
///
/// ```
/// use ptzcov::arrangement::Arrangement;
/// use ptzcov::kernel::{Ellipse, Kernel};
/// let k = Kernel::new();
/// let a = Ellipse::from_axes([0.0, 0.0], 1.0, 1.0, 0.0).unwrap();
/// let b = Ellipse::from_axes([1.0, 0.0], 1.0, 1.0, 0.0).unwrap();
/// let arr = Arrangement::build(&k, &[(a, 0), (b, 1)], None);
/// assert_eq!((arr.vertices.len(), arr.edges.len(), arr.face_count()), (2, 4, 4));
/// ```
#[derive(Debug, Clone, Default)]
pub struct Arrangement {
    /// Merged ellipses first (in order of their first owner), then the edges of Ω.
    pub curves: Vec<ArrCurve>,
    /// Vertices.
    pub vertices: Vec<Vertex>,
    /// Sub-arcs.
    pub edges: Vec<Edge>,
    /// For each input ellipse, the index of its (merged) curve.
    pub curve_of_input: Vec<usize>,
    /// The containment sets of all sub-arcs, end to end.
    containment: Vec<usize>,
    /// The kernel's answers, each common point with its parameters on both curves.
    points: Vec<Vec<IntersectionPoint>>,
    /// The global number of each answer's first point.
    point_offsets: Vec<u32>,
}

/// Union–find with the smallest index as representative.
struct Dsu(Vec<usize>);

impl Dsu {
    fn new(n: usize) -> Self {
        Dsu((0..n).collect())
    }
    fn find(&mut self, mut x: usize) -> usize {
        while self.0[x] != x {
            self.0[x] = self.0[self.0[x]];
            x = self.0[x];
        }
        x
    }
    fn union(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        let (lo, hi) = (ra.min(rb), ra.max(rb));
        self.0[hi] = lo;
    }
}

/// A point of one curve met by another curve: the kernel's point `point`, seen from its first
/// or second curve.
#[derive(Clone, Copy)]
struct Incidence {
    curve: u32,
    other: u32,
    /// Which of the kernel's answers, and which point of it.
    list: u32,
    index: u32,
    first: bool,
}

/// A distinct position along a curve: a vertex, its parameter and who meets the curve there.
struct Position {
    inc: Incidence,
    meets: std::ops::Range<usize>,
}

/// The kernel's answers, kept where they were returned (no point is moved), each common point
/// seen from both its curves.
#[derive(Default)]
struct Collector {
    lists: Vec<Vec<IntersectionPoint>>,
    /// Global number of each list's first point.
    offsets: Vec<u32>,
    total: u32,
    incs: Vec<Incidence>,
}

impl Collector {
    fn add(&mut self, a: usize, b: usize, points: Vec<IntersectionPoint>) {
        let list = self.lists.len() as u32;
        let (a, b) = (a as u32, b as u32);
        for index in 0..points.len() as u32 {
            self.incs.push(Incidence {
                curve: a,
                other: b,
                list,
                index,
                first: true,
            });
            self.incs.push(Incidence {
                curve: b,
                other: a,
                list,
                index,
                first: false,
            });
        }
        self.offsets.push(self.total);
        self.total += points.len() as u32;
        self.lists.push(points);
    }

    fn point(&self, i: &Incidence) -> &IntersectionPoint {
        &self.lists[i.list as usize][i.index as usize]
    }

    /// The global number of the point behind an incidence.
    fn id(&self, i: &Incidence) -> usize {
        (self.offsets[i.list as usize] + i.index) as usize
    }

    fn param(&self, i: &Incidence) -> &Param {
        let p = self.point(i);
        if i.first { &p.on_first } else { &p.on_second }
    }

    fn param_ref(&self, i: &Incidence) -> ParamRef {
        2 * self.id(i) as u32 + (!i.first) as u32
    }

    fn multiplicity(&self, i: &Incidence) -> u8 {
        self.point(i).multiplicity
    }
}

/// Buffers reused from curve to curve while splitting.
#[derive(Default)]
struct Scratch {
    inside: Vec<usize>,
    vertices: Vec<usize>,
    refined: Vec<RefinedParam>,
    params: Vec<ParamRef>,
    /// Per vertex, the first ellipse curve that refined it and the point's (cos, sin) there:
    /// the other ellipses through the vertex project this one point.
    anchors: Vec<Option<(usize, [f64; 2])>>,
}

/// `neighbors` as ranges into one list: the curves each curve was paired with.
struct Neighbors {
    start: Vec<usize>,
    list: Vec<usize>,
}

impl Neighbors {
    fn new(n: usize, pairs: Vec<(usize, usize)>) -> Self {
        // Counting sort by curve: each pair is listed under both its curves.
        let mut start = vec![0; n + 1];
        for &(a, b) in &pairs {
            start[a + 1] += 1;
            start[b + 1] += 1;
        }
        for c in 0..n {
            start[c + 1] += start[c];
        }
        let mut fill = start.clone();
        let mut list = vec![0; 2 * pairs.len()];
        for &(a, b) in &pairs {
            list[fill[a]] = b;
            fill[a] += 1;
            list[fill[b]] = a;
            fill[b] += 1;
        }
        Neighbors { start, list }
    }

    fn of(&self, c: usize) -> &[usize] {
        &self.list[self.start[c]..self.start[c + 1]]
    }
}

impl Arrangement {
    /// Builds the arrangement of `ellipses` (each with its owner) and, if given, the edges of a
    /// convex Ω listed counter-clockwise.
    pub fn build(
        kernel: &Kernel,
        ellipses: &[(Ellipse, usize)],
        region: Option<&[Segment]>,
    ) -> Arrangement {
        let arr = Arrangement::build_unchecked(kernel, ellipses, region);
        #[cfg(debug_assertions)]
        if let Err(e) = arr.check(&Kernel::new()) {
            // A fresh kernel, so the checks are not counted as the build's work.
            panic!("arrangement invariant violated: {e}");
        }
        arr
    }

    /// [`Arrangement::build`] without the invariant check of debug builds (the partition checks
    /// the arrangement with its own invariants).
    pub(crate) fn build_unchecked(
        kernel: &Kernel,
        ellipses: &[(Ellipse, usize)],
        region: Option<&[Segment]>,
    ) -> Arrangement {
        let n = ellipses.len();
        let boxes: Vec<_> = ellipses.iter().map(|(e, _)| e.bbox()).collect();
        let mut identical = Dsu::new(n);
        let mut pairs = Vec::new();
        for (i, j) in overlapping_pairs(&boxes) {
            let x = kernel.intersect_ellipses(&ellipses[i].0, &ellipses[j].0);
            if x.relation == EllipseRelation::Identical {
                identical.union(i, j);
            } else {
                pairs.push((i, j, x));
            }
        }
        // Curves: one per class of identical ellipses, then Ω's edges.
        let mut curve_of_input = vec![usize::MAX; n];
        let mut curves: Vec<ArrCurve> = Vec::with_capacity(n + region.map_or(0, |r| r.len()));
        for i in 0..n {
            let r = identical.find(i);
            if r == i {
                curve_of_input[i] = curves.len();
                curves.push(ArrCurve {
                    curve: Curve::Ellipse(ellipses[i].0),
                    owners: SmallVec::new(),
                    region_edge: None,
                    edges: Vec::new(),
                });
            } else {
                curve_of_input[i] = curve_of_input[r];
            }
            curves[curve_of_input[i]].owners.push(ellipses[i].1);
        }
        let n_ell = curves.len();
        let edges_in = region.unwrap_or(&[]);
        for (k, s) in edges_in.iter().enumerate() {
            curves.push(ArrCurve {
                curve: Curve::Segment(*s),
                owners: SmallVec::new(),
                region_edge: Some(k),
                edges: Vec::new(),
            });
        }
        let mut segment_hits = Vec::new();
        for (c, curve) in curves.iter().enumerate().take(n_ell) {
            let Curve::Ellipse(e) = curve.curve else {
                unreachable!()
            };
            for (k, s) in edges_in.iter().enumerate() {
                if overlap(&e.bbox(), &s.bbox()) {
                    segment_hits.push((c, n_ell + k, kernel.intersect_segment(&e, s).points));
                }
            }
        }
        let mut paired: Vec<(usize, usize)> = Vec::with_capacity(pairs.len() + segment_hits.len());
        let mut col = Collector::default();
        let total: usize = pairs.iter().map(|p| p.2.points.len()).sum::<usize>()
            + segment_hits.iter().map(|s| s.2.len()).sum::<usize>()
            + edges_in.len();
        col.lists
            .reserve(pairs.len() + segment_hits.len() + edges_in.len());
        col.incs.reserve(2 * total);
        for (i, j, x) in pairs {
            if identical.find(i) != i || identical.find(j) != j {
                continue;
            }
            let (ci, cj) = (curve_of_input[i], curve_of_input[j]);
            paired.push((ci, cj));
            col.add(ci, cj, x.points);
        }
        for (c, ck, points) in segment_hits {
            paired.push((c, ck));
            col.add(c, ck, points);
        }
        // Ω's vertices: vertex k is s = 0 on edge k and s = 1 on edge k − 1.
        let m = edges_in.len();
        for (k, edge) in edges_in.iter().enumerate() {
            let corner = IntersectionPoint {
                on_first: Param::segment_point(0.0),
                on_second: Param::segment_point(1.0),
                point: edge.start(),
                point_error: 0.0,
                multiplicity: 1,
            };
            col.add(n_ell + k, n_ell + (k + m - 1) % m, vec![corner]);
        }
        let neighbors = Neighbors::new(curves.len(), paired);
        // Order each curve's points exactly; equal parameters are the same point. Incidences
        // are bucketed by curve, each bucket sorted by the f64 keys (which orders every pair
        // whose enclosures are disjoint), then one insertion pass with the exact comparison
        // fixes the rest (few, adjacent).
        let mut start = vec![0usize; curves.len() + 1];
        col.incs
            .iter()
            .for_each(|i| start[i.curve as usize + 1] += 1);
        for c in 0..curves.len() {
            start[c + 1] += start[c];
        }
        let mut fill = start.clone();
        let mut order = col.incs.clone();
        for inc in &col.incs {
            order[fill[inc.curve as usize]] = *inc;
            fill[inc.curve as usize] += 1;
        }
        for c in 0..curves.len() {
            let bucket = &mut order[start[c]..start[c + 1]];
            bucket.sort_unstable_by(|x, y| col.param(x).key().total_cmp(&col.param(y).key()));
            for i in 1..bucket.len() {
                let mut j = i;
                while j > 0
                    && kernel
                        .compare(col.param(&bucket[j - 1]), col.param(&bucket[j]))
                        .is_gt()
                {
                    bucket.swap(j - 1, j);
                    j -= 1;
                }
            }
        }
        let n_points = col.total as usize;
        let mut same = Dsu::new(n_points);
        let mut positions: Vec<Position> = Vec::with_capacity(order.len());
        let mut meets: Vec<(usize, u8)> = Vec::with_capacity(order.len());
        let mut curve_positions = vec![0..0; curves.len()];
        let mut k = 0;
        while k < order.len() {
            let c = order[k].curve as usize;
            let first = positions.len();
            while k < order.len() && order[k].curve as usize == c {
                let inc = order[k];
                let same_point = positions.len() > first
                    && kernel
                        .compare(
                            col.param(&positions[positions.len() - 1].inc),
                            col.param(&inc),
                        )
                        .is_eq();
                if same_point {
                    let last = positions.last_mut().expect("non-empty");
                    same.union(col.id(&last.inc), col.id(&inc));
                    last.meets.end += 1;
                } else {
                    positions.push(Position {
                        inc,
                        meets: meets.len()..meets.len() + 1,
                    });
                }
                meets.push((inc.other as usize, col.multiplicity(&inc)));
                k += 1;
            }
            curve_positions[c] = first..positions.len();
        }
        // Vertices are classes of points, numbered in order of first appearance.
        let mut vertex_of_root = vec![usize::MAX; n_points];
        let mut vertices: Vec<Vertex> = Vec::with_capacity(n_points);
        let mut by_id = Vec::with_capacity(n_points);
        for list in &col.lists {
            by_id.extend(list.iter());
        }
        for r in 0..n_points {
            let root = same.find(r);
            if vertex_of_root[root] == usize::MAX {
                vertex_of_root[root] = vertices.len();
                let p = by_id[root];
                vertices.push(Vertex {
                    point: p.point,
                    error: p.point_error,
                    passages: SmallVec::new(),
                    contacts: SmallVec::new(),
                });
            }
        }
        let mut arr = Arrangement {
            curves,
            vertices,
            edges: Vec::with_capacity(positions.len() + n_ell),
            containment: Vec::with_capacity(2 * positions.len() + n_ell),
            curve_of_input,
            points: Vec::new(),
            point_offsets: Vec::new(),
        };
        let mut scratch = Scratch {
            anchors: vec![None; arr.vertices.len()],
            ..Scratch::default()
        };
        for c in 0..arr.curves.len() {
            let ps = &positions[curve_positions[c].clone()];
            scratch.vertices.clear();
            scratch
                .vertices
                .extend(ps.iter().map(|p| vertex_of_root[same.find(col.id(&p.inc))]));
            arr.split_curve(
                kernel,
                c,
                ps,
                &col,
                &meets,
                &mut scratch,
                neighbors.of(c),
                n_ell,
            );
            for (p, &v) in ps.iter().zip(&scratch.vertices) {
                for &(other, multiplicity) in &meets[p.meets.clone()] {
                    if c < other {
                        arr.vertices[v].contacts.push(Contact {
                            a: c,
                            b: other,
                            multiplicity,
                        });
                    }
                }
            }
        }
        arr.place(kernel, n_ell, edges_in);
        (arr.points, arr.point_offsets) = (col.lists, col.offsets);
        arr
    }

    /// The exact parameters, on its own curve, of the start and end vertices of sub-arc `e`
    /// (`None` for a closed curve that meets nothing).
    pub fn end_params(&self, e: usize) -> [Option<&Param>; 2] {
        self.edges[e].params.map(|r| {
            (r != NO_PARAM).then(|| {
                let id = r / 2;
                let list = self.point_offsets.partition_point(|&o| o <= id) - 1;
                let p = &self.points[list][(id - self.point_offsets[list]) as usize];
                if r % 2 == 0 {
                    &p.on_first
                } else {
                    &p.on_second
                }
            })
        })
    }

    /// The ellipse curves (indices into `curves`) that strictly contain sub-arc `e`, increasing.
    pub fn inside(&self, e: usize) -> &[usize] {
        &self.containment[self.edges[e].inside.clone()]
    }

    /// Splits curve `c` at its positions into sub-arcs, with their containment sets.
    #[allow(clippy::too_many_arguments)]
    fn split_curve(
        &mut self,
        kernel: &Kernel,
        c: usize,
        ps: &[Position],
        col: &Collector,
        meets: &[(usize, u8)],
        scratch: &mut Scratch,
        neighbors: &[usize],
        n_ell: usize,
    ) {
        let curve = self.curves[c].curve;
        let is_ellipse = matches!(curve, Curve::Ellipse(_));
        let param = |i: usize| col.param(&ps[i].inc);
        let k = ps.len();
        // End points to f64 precision on an ellipse, kept in the exact order (a refined value
        // never passes its predecessor's).
        let refined = &mut scratch.refined;
        refined.clear();
        scratch.params.clear();
        scratch
            .params
            .extend(ps.iter().map(|p| col.param_ref(&p.inc)));
        for (pos, &v) in ps.iter().zip(&scratch.vertices) {
            let at = col.param(&pos.inc);
            let r = match &curve {
                Curve::Ellipse(e) => match scratch.anchors[v] {
                    Some((a, u)) => {
                        let Curve::Ellipse(from) = &self.curves[a].curve else {
                            unreachable!("anchors are ellipses")
                        };
                        kernel.project(e, from, u, at)
                    }
                    None => {
                        let r = kernel.refine(e, &self.curves[pos.inc.other as usize].curve, at);
                        scratch.anchors[v] = Some((c, r.cos_sin));
                        r
                    }
                },
                Curve::Segment(_) => RefinedParam {
                    key: at.key(),
                    angle: at.key(),
                    cos_sin: [0.0; 2],
                },
            };
            let r = match refined.last() {
                Some(prev) if prev.key > r.key => *prev,
                _ => r,
            };
            refined.push(r);
        }
        let (vs, refined, prefs) = (&scratch.vertices, &scratch.refined, &scratch.params);
        // Sub-arc `idx` runs from position idx to the next; an ellipse's last one wraps round
        // through φ = π to its first position.
        let sample = |idx: usize| match (k, (idx + 1) % k.max(1)) {
            (0, _) => Sample::Key(0.0),
            (_, 0) => kernel.sample_wrapping(param(0), param(k - 1)),
            (_, j) => kernel.sample_between(param(idx), param(j)),
        };
        let sub_arc = |idx: usize, sample: Sample, inside: std::ops::Range<usize>| {
            let pi = std::f64::consts::PI;
            let (range, cos_sin, ends, params) = if k == 0 {
                ([-pi, pi], [[-1.0, 0.0]; 2], [None, None], [NO_PARAM; 2])
            } else {
                let (i, j) = (idx, (idx + 1) % k);
                let turn = if j == 0 { 2.0 * pi } else { 0.0 };
                (
                    [refined[i].angle, refined[j].angle + turn],
                    [refined[i].cos_sin, refined[j].cos_sin],
                    [Some(vs[i]), Some(vs[j])],
                    [prefs[i], prefs[j]],
                )
            };
            Edge {
                curve: c,
                from: ends[0],
                to: ends[1],
                start: range[0],
                end: range[1],
                cos_sin,
                params,
                inside,
                placement: Placement::Inside,
                sample,
            }
        };
        let n_sub = match (k, is_ellipse) {
            (0, _) => 1,
            (_, true) => k,
            (_, false) => k - 1,
        };
        // Containment: direct side tests on the first sub-arc, then a curve met with odd
        // multiplicity toggles in or out.
        let inside = &mut scratch.inside;
        inside.clear();
        let mut first = (n_sub > 0).then(|| sample(0));
        if let Some(s) = &first {
            let at = kernel.sample_point(&curve, s);
            inside.extend(neighbors.iter().copied().filter(|&x| {
                x < n_ell && kernel.side_at(&at, &self.curves[x].curve) == Side::Inside
            }));
        }
        inside.sort_unstable();
        inside.dedup();
        self.curves[c].edges.reserve_exact(n_sub);
        for idx in 0..n_sub {
            if idx > 0 {
                for &(other, m) in &meets[ps[idx].meets.clone()] {
                    if other < n_ell && m % 2 == 1 {
                        match inside.binary_search(&other) {
                            Ok(pos) => {
                                inside.remove(pos);
                            }
                            Err(pos) => inside.insert(pos, other),
                        }
                    }
                }
            }
            let e = self.edges.len();
            let range = self.containment.len()..self.containment.len() + inside.len();
            self.containment.extend_from_slice(inside);
            let s = first.take().unwrap_or_else(|| sample(idx));
            self.edges.push(sub_arc(idx, s, range));
            self.curves[c].edges.push(e);
            let (from, to) = (self.edges[e].from, self.edges[e].to);
            if let Some(v) = from {
                Self::passage(&mut self.vertices[v], c).leaving = Some(e);
            }
            if let Some(v) = to {
                Self::passage(&mut self.vertices[v], c).arriving = Some(e);
            }
        }
    }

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

    /// Decides each sub-arc's placement relative to Ω.
    fn place(&mut self, kernel: &Kernel, n_ell: usize, region: &[Segment]) {
        if region.is_empty() {
            return;
        }
        let region_curves: Vec<Curve> = region.iter().map(|s| Curve::Segment(*s)).collect();
        let status = |on: &Curve, at: &Sample| {
            let p = kernel.sample_point(on, at);
            if region_curves
                .iter()
                .all(|r| kernel.side_at(&p, r) == Side::Inside)
            {
                Placement::Inside
            } else {
                Placement::Outside
            }
        };
        for c in 0..self.curves.len() {
            let curve = self.curves[c].curve;
            let n_edges = self.curves[c].edges.len();
            if c >= n_ell {
                for k in 0..n_edges {
                    let e = self.curves[c].edges[k];
                    self.edges[e].placement = Placement::Boundary;
                }
                continue;
            }
            // Tested directly on the first sub-arc; afterwards placement flips where the curve
            // crosses the interior of one edge of Ω with odd multiplicity, and is tested again
            // at a vertex of Ω (where a crossing need not flip it).
            let mut placement = status(&curve, &self.edges[self.curves[c].edges[0]].sample);
            for k in 0..n_edges {
                let e = self.curves[c].edges[k];
                if k > 0 {
                    let v = self.edges[e]
                        .from
                        .expect("a curve with several sub-arcs has vertices");
                    let vertex = &self.vertices[v];
                    let mut region_here = vertex.passages.iter().filter(|p| p.curve >= n_ell);
                    match (region_here.next(), region_here.next()) {
                        (None, _) => {}
                        (Some(edge), None) => {
                            let m = vertex
                                .contacts
                                .iter()
                                .find(|x| {
                                    (x.a == c && x.b == edge.curve)
                                        || (x.b == c && x.a == edge.curve)
                                })
                                .map_or(0, |x| x.multiplicity);
                            if m % 2 == 1 {
                                placement = match placement {
                                    Placement::Inside => Placement::Outside,
                                    _ => Placement::Inside,
                                };
                            }
                        }
                        (Some(_), Some(_)) => placement = status(&curve, &self.edges[e].sample),
                    }
                }
                self.edges[e].placement = placement;
            }
        }
    }

    /// Number of faces of the planar arrangement, the unbounded one included (Euler's formula,
    /// with one virtual vertex on each closed curve that meets nothing).
    pub fn face_count(&self) -> usize {
        let mut comp = Dsu::new(self.curves.len());
        for v in &self.vertices {
            for w in v.passages.windows(2) {
                comp.union(w[0].curve, w[1].curve);
            }
        }
        let components = (0..self.curves.len())
            .filter(|&c| comp.find(c) == c)
            .count();
        let isolated = self.edges.iter().filter(|e| e.from.is_none()).count();
        self.edges.len() + 1 + components - self.vertices.len() - isolated
    }
}
