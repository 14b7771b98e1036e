//! The arrangement of arcs: every guaranteed ellipse and every edge of Ω split at its intersection
//! points (exactly ordered along it) into sub-arcs, each knowing which ellipses strictly contain
//! it and where it lies relative to Ω. Pure combinatorics: every geometric question goes to the
//! kernel, any [`ConicKernel`]. The classification rule is in proofs/partition.md.
//!
//! [`Arrangement::build`] runs in six named phases, one module each, every one documented with
//! its input, output and invariant:
//!
//! 1. `curves`: candidate pairs (bounding boxes, [`candidates`]) and the kernel's answer for
//!    each; identical ellipses merged into one curve; Ω's corners;
//! 2. `incidences`: every common point seen from both its curves, grouped by curve;
//! 3. `order`: the exact order of the points along each curve;
//! 4. `vertices`: equal positions united into vertices, with their contacts;
//! 5. `split`: each curve split into sub-arcs with their containment sets;
//! 6. `placement`: each sub-arc inside, on or outside Ω.
//!
//! Afterwards `rotation` orders the sub-arcs around each vertex and [`check`] verifies the
//! invariants (in debug builds after every build with a certified kernel).

pub mod candidates;
pub mod check;
mod curves;
mod dsu;
mod incidences;
mod order;
mod placement;
mod rotation;
mod split;
mod vertices;

pub use rotation::{HalfEdge, Turn};

use crate::kernel::{ConicKernel, Curve, Ellipse, Param, Sample, Segment};
use curves::CurveSet;
pub(crate) use dsu::Dsu;
use incidences::{Incidences, PointStore};
use order::CurveOrder;
use smallvec::SmallVec;
use split::Splitter;
use vertices::VertexUnion;

/// A curve of the arrangement: a guaranteed ellipse (identical ellipses merged, all owners kept)
/// or an edge of Ω.
#[derive(Debug, Clone)]
pub struct ArrCurve {
    /// The curve.
    pub(crate) curve: Curve,
    /// Agents whose guaranteed ellipse this is (empty for an edge of Ω).
    pub(crate) owners: SmallVec<[usize; 1]>,
    /// For an edge of Ω, its index (edge k runs from vertex k to vertex k + 1).
    pub(crate) region_edge: Option<usize>,
    /// Its sub-arcs, in order along the curve.
    pub(crate) edges: Vec<usize>,
}

impl ArrCurve {
    /// The curve.
    pub fn curve(&self) -> Curve {
        self.curve
    }

    /// Agents whose guaranteed ellipse this is (empty for an edge of Ω).
    pub fn owners(&self) -> &[usize] {
        &self.owners
    }

    /// For an edge of Ω, its index (edge k runs from vertex k to vertex k + 1).
    pub fn region_edge(&self) -> Option<usize> {
        self.region_edge
    }

    /// Its sub-arcs, in order along the curve.
    pub fn edges(&self) -> &[usize] {
        &self.edges
    }
}

/// Where a sub-arc lies relative to Ω (ordered inside, boundary, outside, so the structural
/// signatures of a partition can sort sub-arcs by it).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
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
    pub(crate) curve: usize,
    /// Start vertex; `None` for a closed curve that meets nothing.
    pub(crate) from: Option<usize>,
    /// End vertex; `None` for a closed curve that meets nothing.
    pub(crate) to: Option<usize>,
    /// Start parameter: angle φ on an ellipse, s on a segment.
    pub(crate) start: f64,
    /// End parameter, not less than `start` (angles unwrapped; equal only for distinct
    /// vertices closer than `f64` resolves: the order of vertices is exact, not their angles).
    pub(crate) end: f64,
    /// On an ellipse, (cos, sin) of `start` and of `end`, to `f64` precision
    /// ([`ConicKernel::refine`]).
    pub(crate) cos_sin: [[f64; 2]; 2],
    /// Where the parameters of its start and end vertices are kept.
    params: [ParamRef; 2],
    /// Where [`Arrangement::inside`] keeps the ellipse curves strictly containing the sub-arc.
    pub(crate) inside: std::ops::Range<usize>,
    /// Where it lies relative to Ω.
    pub(crate) placement: Placement,
    /// A parameter strictly inside the sub-arc.
    pub(crate) sample: Sample,
}

impl Edge {
    /// Index into [`Arrangement::curves`].
    pub fn curve(&self) -> usize {
        self.curve
    }

    /// Start vertex; `None` for a closed curve that meets nothing.
    pub fn from(&self) -> Option<usize> {
        self.from
    }

    /// End vertex; `None` for a closed curve that meets nothing.
    pub fn to(&self) -> Option<usize> {
        self.to
    }

    /// Start parameter: angle φ on an ellipse, s on a segment.
    pub fn start(&self) -> f64 {
        self.start
    }

    /// End parameter, not less than `start` (angles unwrapped; equal only for distinct
    /// vertices closer than `f64` resolves: the order of vertices is exact, not their angles).
    pub fn end(&self) -> f64 {
        self.end
    }

    /// On an ellipse, (cos, sin) of `start` and of `end`, to `f64` precision
    /// ([`ConicKernel::refine`]).
    pub fn cos_sin(&self) -> [[f64; 2]; 2] {
        self.cos_sin
    }

    /// Where it lies relative to Ω.
    pub fn placement(&self) -> Placement {
        self.placement
    }

    /// A parameter strictly inside the sub-arc.
    pub fn sample(&self) -> &Sample {
        &self.sample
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
    pub(crate) point: [f64; 2],
    /// A bound on the distance to the exact point.
    pub(crate) error: f64,
    /// The curves through it.
    pub(crate) passages: SmallVec<[Passage; 2]>,
    /// Pairs of curves meeting here and their multiplicities.
    pub(crate) contacts: SmallVec<[Contact; 1]>,
}

impl Vertex {
    /// Coordinates (f64 approximation).
    pub fn point(&self) -> [f64; 2] {
        self.point
    }

    /// A bound on the distance to the exact point.
    pub fn error(&self) -> f64 {
        self.error
    }

    /// The curves through it.
    pub fn passages(&self) -> &[Passage] {
        &self.passages
    }

    /// Pairs of curves meeting here and their multiplicities.
    pub fn contacts(&self) -> &[Contact] {
        &self.contacts
    }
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
/// assert_eq!((arr.vertices().len(), arr.edges().len(), arr.face_count()), (2, 4, 4));
/// ```
#[derive(Debug, Clone, Default)]
pub struct Arrangement {
    /// Merged ellipses first (in order of their first owner), then the edges of Ω.
    pub(crate) curves: Vec<ArrCurve>,
    /// Vertices.
    pub(crate) vertices: Vec<Vertex>,
    /// Sub-arcs.
    pub(crate) edges: Vec<Edge>,
    /// For each input ellipse, the index of its (merged) curve.
    pub(crate) curve_of_input: Vec<usize>,
    /// The containment sets of all sub-arcs, end to end.
    containment: Vec<usize>,
    /// The kernel's answers, each common point with its parameters on both curves.
    points: PointStore,
}

impl Arrangement {
    /// Merged ellipses first (in order of their first owner), then the edges of Ω.
    pub fn curves(&self) -> &[ArrCurve] {
        &self.curves
    }

    /// Vertices.
    pub fn vertices(&self) -> &[Vertex] {
        &self.vertices
    }

    /// Sub-arcs.
    pub fn edges(&self) -> &[Edge] {
        &self.edges
    }

    /// For each input ellipse, the index of its (merged) curve.
    pub fn curve_of_input(&self) -> &[usize] {
        &self.curve_of_input
    }
}

impl Arrangement {
    /// Builds the arrangement of `ellipses` (each with its owner) and, if given, the edges of a
    /// convex Ω listed counter-clockwise, asking `kernel` every geometric question. In debug
    /// builds with a certified kernel, its invariants are checked ([`Arrangement::check`]).
    pub fn build<K: ConicKernel + ?Sized>(
        kernel: &K,
        ellipses: &[(Ellipse, usize)],
        region: Option<&[Segment]>,
    ) -> Arrangement {
        let arr = Arrangement::build_unchecked(kernel, ellipses, region);
        #[cfg(debug_assertions)]
        if kernel.is_certified() {
            // A fresh kernel, so the checks are not counted as the build's work.
            if let Err(e) = arr.check(&crate::kernel::Kernel::new()) {
                panic!("arrangement invariant violated: {e}");
            }
        }
        arr
    }

    /// [`Arrangement::build`] without the invariant check of debug builds (the partition checks
    /// the arrangement with its own invariants): the six phases in turn.
    pub(crate) fn build_unchecked<K: ConicKernel + ?Sized>(
        kernel: &K,
        ellipses: &[(Ellipse, usize)],
        region: Option<&[Segment]>,
    ) -> Arrangement {
        let region = region.unwrap_or(&[]);
        let set = CurveSet::build(kernel, ellipses, region);
        let (n_curves, n_ell) = (set.curves.len(), set.ellipses);
        let (col, by_curve, neighbors) = Incidences::collect(set.meetings, n_curves);
        let order = CurveOrder::sort(kernel, &col, by_curve);
        let mut union = VertexUnion::find(kernel, &order, &col);
        drop(order);
        // Every point lies on two curves: one position on each.
        let positions = 2 * col.points();
        let mut arr = Arrangement {
            curves: set.curves,
            vertices: std::mem::take(&mut union.vertices),
            edges: Vec::with_capacity(positions + n_ell),
            containment: Vec::with_capacity(2 * positions + n_ell),
            curve_of_input: set.curve_of_input,
            points: PointStore::default(),
        };
        let mut splitter =
            Splitter::new(kernel, &col, &union, &neighbors, n_ell, arr.vertices.len());
        for c in 0..n_curves {
            splitter.split(&mut arr, c);
        }
        arr.place(kernel, n_ell, region);
        arr.points = col.into_points();
        arr
    }

    /// The exact parameters, on its own curve, of the start and end vertices of sub-arc `e`
    /// (`None` for a closed curve that meets nothing).
    pub fn end_params(&self, e: usize) -> [Option<&Param>; 2] {
        self.edges[e].params.map(|r| self.points.param(r))
    }

    /// The ellipse curves (indices into `curves`) that strictly contain sub-arc `e`, increasing.
    pub fn inside(&self, e: usize) -> &[usize] {
        &self.containment[self.edges[e].inside.clone()]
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
