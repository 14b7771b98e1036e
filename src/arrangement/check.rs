//! Invariants of a built arrangement, checked from its combinatorics (spade's sanity checks):
//! incidences agree both ways, sub-arcs follow each other along every curve, and the order around
//! the vertices is a planar embedding (Euler's formula, proofs/partition.md §8).

use super::{Arrangement, HalfEdge, Placement};
use crate::kernel::{ConicKernel, Curve};
use std::fmt;

/// A violated invariant of an arrangement or a partition: what failed, and where.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InvariantError(pub String);

impl fmt::Display for InvariantError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for InvariantError {}

/// `Err` with a formatted message unless `cond` (a NaN comparison fails it).
macro_rules! ensure {
    ($cond:expr, $($msg:tt)+) => {{
        let holds: bool = $cond;
        if !holds {
            return Err(InvariantError(format!($($msg)+)));
        }
    }};
}
pub(crate) use ensure;

impl Arrangement {
    /// Checks the arrangement's invariants: every sub-arc's end vertices list it among their
    /// passages and every passage names sub-arcs that end there; each curve's sub-arcs are in
    /// order, consecutive ones sharing a vertex and a parameter, an ellipse's closing up and an
    /// edge of Ω's running from s = 0 to s = 1; containment sets are sorted ellipse curves other
    /// than the sub-arc's own; contacts name curves through their vertex; and the part of the
    /// arrangement in Ω, with the exact order around each vertex, satisfies Euler's formula
    /// V − E + W = 2C (W its face boundary walks, C its components).
    ///
    /// ```
    /// use ptzcov::arrangement::Arrangement;
    /// use ptzcov::kernel::{Ellipse, Kernel};
    /// let k = Kernel::new();
    /// let a = Ellipse::from_axes([0.0, 0.0], 1.0, 1.0, 0.0).unwrap();
    /// let b = Ellipse::from_axes([1.0, 0.0], 1.0, 1.0, 0.0).unwrap();
    /// assert_eq!(Arrangement::build(&k, &[(a, 0), (b, 1)], None).check(&k), Ok(()));
    /// ```
    pub fn check<K: ConicKernel + ?Sized>(&self, kernel: &K) -> Result<(), InvariantError> {
        self.check_with(&self.rotations(kernel))
    }

    /// The counter-clockwise order around every vertex ([`Arrangement::rotation`]).
    pub fn rotations<K: ConicKernel + ?Sized>(&self, kernel: &K) -> Vec<Vec<HalfEdge>> {
        (0..self.vertices.len())
            .map(|v| self.rotation(kernel, v))
            .collect()
    }

    /// [`Arrangement::check`] with the order around every vertex already computed.
    pub fn check_with(&self, rotations: &[Vec<HalfEdge>]) -> Result<(), InvariantError> {
        self.check_incidences()?;
        self.check_curves()?;
        self.check_euler(rotations)
    }

    fn check_incidences(&self) -> Result<(), InvariantError> {
        for (e, ed) in self.edges.iter().enumerate() {
            for (end, v) in [(0, ed.from), (1, ed.to)] {
                let Some(v) = v else {
                    ensure!(
                        ed.from.is_none() && ed.to.is_none(),
                        "sub-arc {e} has one end vertex"
                    );
                    continue;
                };
                let listed = self.vertices[v].passages.iter().any(|p| {
                    p.curve == ed.curve && if end == 0 { p.leaving } else { p.arriving } == Some(e)
                });
                ensure!(listed, "vertex {v} does not list sub-arc {e} ending there");
                ensure!(
                    ed.params[end] != super::NO_PARAM,
                    "sub-arc {e} has no parameter at vertex {v}"
                );
            }
            let inside = self.inside(e);
            ensure!(
                inside.windows(2).all(|w| w[0] < w[1])
                    && inside.iter().all(|&c| c as usize != ed.curve
                        && matches!(self.curves[c as usize].curve, Curve::Ellipse(_))),
                "containment set {inside:?} of sub-arc {e} (curve {})",
                ed.curve
            );
        }
        for (v, vertex) in self.vertices.iter().enumerate() {
            ensure!(
                vertex.passages.len() >= 2,
                "vertex {v} has fewer than two curves"
            );
            for p in &vertex.passages {
                let fine = p.leaving.is_none_or(|e| {
                    self.edges[e].from == Some(v) && self.edges[e].curve == p.curve
                }) && p
                    .arriving
                    .is_none_or(|e| self.edges[e].to == Some(v) && self.edges[e].curve == p.curve);
                ensure!(
                    fine,
                    "vertex {v}: passage {p:?} names sub-arcs not ending there"
                );
            }
            for c in &vertex.contacts {
                let through = |x: usize| vertex.passages.iter().any(|p| p.curve == x);
                ensure!(
                    c.a < c.b && through(c.a) && through(c.b) && c.multiplicity >= 1,
                    "vertex {v}: contact {c:?}"
                );
            }
        }
        Ok(())
    }

    fn check_curves(&self) -> Result<(), InvariantError> {
        let mut listed = vec![0u32; self.edges.len()];
        for (c, curve) in self.curves.iter().enumerate() {
            let es = &curve.edges;
            ensure!(!es.is_empty(), "curve {c} has no sub-arcs");
            for (i, &e) in es.iter().enumerate() {
                listed[e] += 1;
                let ed = &self.edges[e];
                ensure!(
                    ed.curve == c,
                    "sub-arc {e} listed by curve {c} is on {}",
                    ed.curve
                );
                ensure!(
                    ed.start <= ed.end,
                    "sub-arc {e}: parameters {} > {}",
                    ed.start,
                    ed.end
                );
                if let Some(&n) = es.get(i + 1) {
                    let next = &self.edges[n];
                    ensure!(
                        ed.to == next.from && ed.end == next.start,
                        "sub-arcs {e} and {n} of curve {c} do not follow each other"
                    );
                }
            }
            let (first, last) = (&self.edges[es[0]], &self.edges[es[es.len() - 1]]);
            match curve.curve {
                Curve::Ellipse(_) => ensure!(
                    last.to == first.from
                        && (last.end - first.start - 2.0 * std::f64::consts::PI).abs() <= 1e-12,
                    "the sub-arcs of ellipse {c} do not close up"
                ),
                Curve::Segment(_) => ensure!(
                    first.start == 0.0 && last.end == 1.0 && first.from.is_some(),
                    "the sub-arcs of edge {c} do not run from its start to its end"
                ),
            }
        }
        if let Some(e) = listed.iter().position(|&n| n != 1) {
            return Err(InvariantError(format!(
                "sub-arc {e} is listed by {} curves",
                listed[e]
            )));
        }
        Ok(())
    }

    /// Euler's formula on the part of the arrangement in Ω (sub-arcs inside it or on ∂Ω), with
    /// the face walks traced through the exact order around each vertex. A closed curve meeting
    /// nothing is a component of its own (one vertex, one sub-arc, two walks) and is left out.
    fn check_euler(&self, rotations: &[Vec<HalfEdge>]) -> Result<(), InvariantError> {
        let kept = |e: usize| {
            self.edges[e].placement != Placement::Outside && self.edges[e].from.is_some()
        };
        let mut component = super::Dsu::new(self.vertices.len());
        let mut edges = 0usize;
        for (e, ed) in self.edges.iter().enumerate() {
            if let (true, Some(a), Some(b)) = (kept(e), ed.from, ed.to) {
                edges += 1;
                component.union(a, b);
            }
        }
        let used: Vec<usize> = (0..self.vertices.len())
            .filter(|&v| !rotations[v].is_empty())
            .collect();
        let components = used.iter().filter(|&&v| component.find(v) == v).count();
        let mut seen = vec![[false; 2]; self.edges.len()];
        let mut walks = 0usize;
        for e in (0..self.edges.len()).filter(|&e| kept(e)) {
            for forward in [true, false] {
                if seen[e][forward as usize] {
                    continue;
                }
                walks += 1;
                let mut h = HalfEdge { edge: e, forward };
                while !seen[h.edge][h.forward as usize] {
                    seen[h.edge][h.forward as usize] = true;
                    let ed = &self.edges[h.edge];
                    let v = if h.forward { ed.to } else { ed.from }
                        .expect("kept sub-arcs end at vertices");
                    let rot = &rotations[v];
                    let Some(i) = rot.iter().position(|g| *g == h.twin()) else {
                        return Err(InvariantError(format!(
                            "vertex {v}: half-edge {:?} is missing from the order around it",
                            h.twin()
                        )));
                    };
                    h = rot[(i + rot.len() - 1) % rot.len()];
                }
            }
        }
        let (v, w, c) = (used.len() as i64, walks as i64, components as i64);
        ensure!(
            v - edges as i64 + w == 2 * c,
            "Euler's formula fails in Ω: V − E + W = {v} − {edges} + {w} ≠ 2C = {}",
            2 * c
        );
        Ok(())
    }
}
