//! The arrangement of arcs: every guaranteed ellipse and every edge of Ω split at its intersection
//! points (exactly ordered along it) into sub-arcs, each knowing which ellipses strictly contain
//! it and where it lies relative to Ω. Pure combinatorics: every geometric question goes to the
//! [`Kernel`]. The classification rule is in proofs/partition.md.

pub mod candidates;
mod rotation;

pub use rotation::HalfEdge;

use crate::kernel::{Curve, Ellipse, EllipseRelation, Kernel, Param, Sample, Segment, Side};
use candidates::{overlap, overlapping_pairs};

/// A curve of the arrangement: a guaranteed ellipse (identical ellipses merged, all owners kept)
/// or an edge of Ω.
#[derive(Debug, Clone)]
pub struct ArrCurve {
    /// The curve.
    pub curve: Curve,
    /// Agents whose guaranteed ellipse this is (empty for an edge of Ω).
    pub owners: Vec<usize>,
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
    /// End parameter, greater than `start` (angles unwrapped).
    pub end: f64,
    /// Ellipse curves (indices into `curves`) that strictly contain the sub-arc.
    pub inside: Vec<usize>,
    /// Where it lies relative to Ω.
    pub placement: Placement,
    /// A parameter strictly inside the sub-arc.
    pub sample: Sample,
}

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
    pub passages: Vec<Passage>,
    /// Pairs of curves meeting here and their multiplicities.
    pub contacts: Vec<Contact>,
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

/// A sub-arc before it is stored: end vertices, parameter range and a sample.
type Span = (Option<usize>, Option<usize>, f64, f64, Sample);

/// A point of one curve met by another curve.
struct Incidence {
    param: Param,
    raw: usize,
    other: usize,
    multiplicity: u8,
}

/// A distinct position along a curve: a vertex, its parameter and who meets the curve there.
struct Position {
    raw: usize,
    param: Param,
    meets: Vec<(usize, u8)>,
}

impl Arrangement {
    /// Builds the arrangement of `ellipses` (each with its owner) and, if given, the edges of a
    /// convex Ω listed counter-clockwise.
    pub fn build(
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
        let mut curves: Vec<ArrCurve> = Vec::new();
        for i in 0..n {
            let r = identical.find(i);
            if r == i {
                curve_of_input[i] = curves.len();
                curves.push(ArrCurve {
                    curve: Curve::Ellipse(ellipses[i].0),
                    owners: Vec::new(),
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
                owners: Vec::new(),
                region_edge: Some(k),
                edges: Vec::new(),
            });
        }
        let mut incs: Vec<Vec<Incidence>> = (0..curves.len()).map(|_| Vec::new()).collect();
        let mut neighbors: Vec<Vec<usize>> = vec![Vec::new(); curves.len()];
        let mut raw_points: Vec<([f64; 2], f64)> = Vec::new();
        let mut add = |incs: &mut Vec<Vec<Incidence>>,
                       a: usize,
                       pa: Param,
                       b: usize,
                       pb: Param,
                       pt: ([f64; 2], f64),
                       m: u8| {
            let raw = raw_points.len();
            raw_points.push(pt);
            incs[a].push(Incidence {
                param: pa,
                raw,
                other: b,
                multiplicity: m,
            });
            incs[b].push(Incidence {
                param: pb,
                raw,
                other: a,
                multiplicity: m,
            });
        };
        for (i, j, x) in pairs {
            if identical.find(i) != i || identical.find(j) != j {
                continue;
            }
            let (ci, cj) = (curve_of_input[i], curve_of_input[j]);
            neighbors[ci].push(cj);
            neighbors[cj].push(ci);
            for p in x.points {
                add(
                    &mut incs,
                    ci,
                    p.on_first,
                    cj,
                    p.on_second,
                    (p.point, p.point_error),
                    p.multiplicity,
                );
            }
        }
        for c in 0..n_ell {
            let Curve::Ellipse(e) = curves[c].curve else {
                unreachable!()
            };
            for (k, s) in edges_in.iter().enumerate() {
                if !overlap(&e.bbox(), &s.bbox()) {
                    continue;
                }
                let ck = n_ell + k;
                neighbors[c].push(ck);
                neighbors[ck].push(c);
                for p in kernel.intersect_segment(&e, s).points {
                    add(
                        &mut incs,
                        c,
                        p.on_first,
                        ck,
                        p.on_second,
                        (p.point, p.point_error),
                        p.multiplicity,
                    );
                }
            }
        }
        // Ω's vertices: vertex k is s = 0 on edge k and s = 1 on edge k − 1.
        let m = edges_in.len();
        for (k, edge) in edges_in.iter().enumerate() {
            let prev = n_ell + (k + m - 1) % m;
            let zero = Param::rational(rug::Rational::new(), false);
            let one = Param::rational(rug::Rational::from(1), false);
            add(
                &mut incs,
                n_ell + k,
                zero,
                prev,
                one,
                (edge.start(), 0.0),
                1,
            );
        }
        // Order each curve's points exactly; equal parameters are the same point.
        let mut same = Dsu::new(raw_points.len());
        let mut positions: Vec<Vec<Position>> = Vec::with_capacity(curves.len());
        for list in incs.iter_mut() {
            list.sort_by(|a, b| kernel.compare(&a.param, &b.param));
            let mut ps: Vec<Position> = Vec::new();
            for inc in list.drain(..) {
                match ps.last_mut() {
                    Some(last) if kernel.compare(&last.param, &inc.param).is_eq() => {
                        same.union(last.raw, inc.raw);
                        last.meets.push((inc.other, inc.multiplicity));
                    }
                    _ => ps.push(Position {
                        raw: inc.raw,
                        param: inc.param,
                        meets: vec![(inc.other, inc.multiplicity)],
                    }),
                }
            }
            positions.push(ps);
        }
        // Vertices are classes of raw points, numbered in order of first appearance.
        let mut vertex_of_root = vec![usize::MAX; raw_points.len()];
        let mut vertices: Vec<Vertex> = Vec::new();
        let mut vertex_of = |raw: usize, same: &mut Dsu, vertices: &mut Vec<Vertex>| {
            let r = same.find(raw);
            if vertex_of_root[r] == usize::MAX {
                vertex_of_root[r] = vertices.len();
                let (point, error) = raw_points[r];
                vertices.push(Vertex {
                    point,
                    error,
                    passages: Vec::new(),
                    contacts: Vec::new(),
                });
            }
            vertex_of_root[r]
        };
        for r in 0..raw_points.len() {
            vertex_of(r, &mut same, &mut vertices);
        }
        let mut arr = Arrangement {
            curves,
            vertices,
            edges: Vec::new(),
            curve_of_input,
        };
        for (c, ps) in positions.iter().enumerate() {
            let vs: Vec<usize> = ps
                .iter()
                .map(|p| vertex_of(p.raw, &mut same, &mut arr.vertices))
                .collect();
            arr.split_curve(kernel, c, ps, &vs, &neighbors[c], n_ell);
            for (p, &v) in ps.iter().zip(&vs) {
                for &(other, multiplicity) in &p.meets {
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
        arr
    }

    /// Splits curve `c` at its positions into sub-arcs, with their containment sets.
    fn split_curve(
        &mut self,
        kernel: &Kernel,
        c: usize,
        ps: &[Position],
        vs: &[usize],
        neighbors: &[usize],
        n_ell: usize,
    ) {
        let curve = self.curves[c].curve;
        let is_ellipse = matches!(curve, Curve::Ellipse(_));
        let k = ps.len();
        let mut spans: Vec<Span> = Vec::new();
        if k == 0 {
            let pi = std::f64::consts::PI;
            spans.push((None, None, -pi, pi, Sample::Key(0.0)));
        } else {
            for i in 0..k - 1 {
                let s = kernel.sample_between(&ps[i].param, &ps[i + 1].param);
                spans.push((
                    Some(vs[i]),
                    Some(vs[i + 1]),
                    ps[i].param.angle(),
                    ps[i + 1].param.angle(),
                    s,
                ));
            }
            if is_ellipse {
                let s = kernel.sample_wrapping(&ps[0].param, &ps[k - 1].param);
                let tau = 2.0 * std::f64::consts::PI;
                spans.push((
                    Some(vs[k - 1]),
                    Some(vs[0]),
                    ps[k - 1].param.angle(),
                    ps[0].param.angle() + tau,
                    s,
                ));
            }
        }
        // Containment: direct side tests on the first sub-arc, then a curve met with odd
        // multiplicity toggles in or out.
        let ellipse_neighbors: Vec<usize> =
            neighbors.iter().copied().filter(|&x| x < n_ell).collect();
        let mut inside: Vec<usize> = match spans.first() {
            Some(first) => ellipse_neighbors
                .iter()
                .copied()
                .filter(|&x| kernel.side(&curve, &first.4, &self.curves[x].curve) == Side::Inside)
                .collect(),
            None => Vec::new(),
        };
        inside.sort_unstable();
        inside.dedup();
        let first_edge = self.edges.len();
        for (idx, (from, to, start, end, sample)) in spans.into_iter().enumerate() {
            if idx > 0 {
                for &(other, m) in &ps[idx].meets {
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
            self.edges.push(Edge {
                curve: c,
                from,
                to,
                start,
                end,
                inside: inside.clone(),
                placement: Placement::Inside,
                sample,
            });
            self.curves[c].edges.push(e);
            if let Some(v) = from {
                Self::passage(&mut self.vertices[v], c).leaving = Some(e);
            }
            if let Some(v) = to {
                Self::passage(&mut self.vertices[v], c).arriving = Some(e);
            }
        }
        debug_assert!(self.edges.len() > first_edge || !is_ellipse);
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
            if region_curves
                .iter()
                .all(|r| kernel.side(on, at, r) == Side::Inside)
            {
                Placement::Inside
            } else {
                Placement::Outside
            }
        };
        for c in 0..self.curves.len() {
            let curve = self.curves[c].curve;
            let ids = self.curves[c].edges.clone();
            if c >= n_ell {
                ids.iter()
                    .for_each(|&e| self.edges[e].placement = Placement::Boundary);
                continue;
            }
            let meets_region = ids.iter().any(|&e| {
                let ed = &self.edges[e];
                [ed.from, ed.to]
                    .iter()
                    .flatten()
                    .any(|&v| self.vertices[v].passages.iter().any(|p| p.curve >= n_ell))
            });
            if meets_region {
                for &e in &ids {
                    self.edges[e].placement = status(&curve, &self.edges[e].sample);
                }
            } else {
                let p = status(&curve, &self.edges[ids[0]].sample);
                ids.iter().for_each(|&e| self.edges[e].placement = p);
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
