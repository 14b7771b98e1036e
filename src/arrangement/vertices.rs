//! Phase 4 of [`Arrangement::build`](super::Arrangement::build): the union of points into
//! vertices.
//!
//! Input: phase 3's order along each curve. Output: each curve's distinct positions (consecutive
//! incidences with equal parameters are one position, which records every curve meeting it
//! there), and the vertices: the classes of points that share a position on some curve, numbered
//! in order of their first point, each with every pair of curves meeting there and its
//! multiplicity. Invariant: two incidences name the same vertex exactly when their points are
//! the same point of the plane.

use super::dsu::Dsu;
use super::incidences::{Incidence, Incidences};
use super::order::CurveOrder;
use super::{Contact, Vertex};
use crate::kernel::ConicKernel;
use smallvec::SmallVec;
use std::ops::Range;

/// Another curve meeting a curve at a position, with the multiplicity of the contact.
#[derive(Clone, Copy)]
pub(super) struct Meet {
    pub other: u32,
    pub multiplicity: u8,
}

/// A distinct position along a curve: its first incidence and who meets the curve there.
pub(super) struct Position {
    pub inc: Incidence,
    /// Where [`VertexUnion::meets`] keeps them (`u32`, as the incidences' indices).
    meets: Range<u32>,
}

impl Position {
    fn meets(&self) -> Range<usize> {
        self.meets.start as usize..self.meets.end as usize
    }
}

/// The output of phase 4.
pub(super) struct VertexUnion {
    positions: Vec<Position>,
    meets: Vec<Meet>,
    of_curve: Vec<Range<usize>>,
    /// The vertex of each point (by global number).
    vertex_of_point: Vec<usize>,
    pub vertices: Vec<Vertex>,
}

impl VertexUnion {
    /// Runs phase 4 (see the module documentation).
    pub fn find<K: ConicKernel + ?Sized>(kernel: &K, order: &CurveOrder, col: &Incidences) -> Self {
        let n_points = col.points();
        let mut same = Dsu::new(n_points);
        let capacity = 2 * n_points;
        let mut positions: Vec<Position> = Vec::with_capacity(capacity);
        let mut meets: Vec<Meet> = Vec::with_capacity(capacity);
        let mut of_curve = Vec::with_capacity(order.curves());
        for c in 0..order.curves() {
            let first = positions.len();
            for &inc in order.of(c) {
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
                        meets: meets.len() as u32..meets.len() as u32 + 1,
                    });
                }
                meets.push(Meet {
                    other: inc.other,
                    multiplicity: col.multiplicity(&inc),
                });
            }
            of_curve.push(first..positions.len());
        }
        let (vertices, vertex_of_point) = number_vertices(&mut same, col);
        let mut union = VertexUnion {
            positions,
            meets,
            of_curve,
            vertex_of_point,
            vertices,
        };
        union.record_contacts(col);
        union
    }

    /// Curve `c`'s positions, in order.
    pub fn positions(&self, c: usize) -> &[Position] {
        &self.positions[self.of_curve[c].clone()]
    }

    /// The curves meeting at position `p`.
    pub fn meets(&self, p: &Position) -> &[Meet] {
        &self.meets[p.meets()]
    }

    /// The vertex at position `p`.
    pub fn vertex(&self, col: &Incidences, p: &Position) -> usize {
        self.vertex_of_point[col.id(&p.inc)]
    }

    /// Each pair of curves meeting at a vertex, once (from its lower curve), in curve order.
    fn record_contacts(&mut self, col: &Incidences) {
        for c in 0..self.of_curve.len() {
            for p in &self.positions[self.of_curve[c].clone()] {
                let v = self.vertex_of_point[col.id(&p.inc)];
                for m in &self.meets[p.meets()] {
                    let other = m.other as usize;
                    if c < other {
                        self.vertices[v].contacts.push(Contact {
                            a: c,
                            b: other,
                            multiplicity: m.multiplicity,
                        });
                    }
                }
            }
        }
    }
}

/// The vertices, one per class of `same` in order of its first point (a class's representative
/// is its smallest member, so it is met first), and the vertex of each point.
fn number_vertices(same: &mut Dsu, col: &Incidences) -> (Vec<Vertex>, Vec<usize>) {
    let mut vertices = Vec::with_capacity(col.points());
    let mut vertex_of_point = Vec::with_capacity(col.points());
    for (r, p) in col.all_points().enumerate() {
        let root = same.find(r);
        if root == r {
            vertex_of_point.push(vertices.len());
            vertices.push(Vertex {
                point: p.point,
                error: p.point_error,
                passages: SmallVec::new(),
                contacts: SmallVec::new(),
            });
        } else {
            vertex_of_point.push(vertex_of_point[root]);
        }
    }
    (vertices, vertex_of_point)
}
