//! The boundary loops of the partition's regions, their orientation, and the pieces of each cell
//! (proofs/partition.md §6). Pure combinatorics: the order and the turn at a vertex come from the
//! arrangement, the heading of a tangent and whether an arc passes a horizontal tangent from the
//! kernel's exact predicates.

use super::partition::{Label, Partition};
use crate::arrangement::{HalfEdge, Turn};
use crate::kernel::{ConicKernel, Curve, Heading, HorizontalTangents};

/// A closed boundary loop of one label, traversed with the label on its left.
#[derive(Debug, Clone, PartialEq)]
pub struct Loop {
    /// The region it bounds.
    pub label: Label,
    /// Its half-edges in order.
    pub half_edges: Vec<HalfEdge>,
    /// Outer boundary (counter-clockwise, turning number +1) or hole (clockwise, −1).
    pub outer: bool,
    /// Signed area (positive for outer boundaries), taken about the label's reference point.
    pub area: f64,
}

/// The horizontal-tangent points of the arrangement's ellipses, computed when first needed.
pub(crate) struct Tangents(Vec<Option<HorizontalTangents>>);

impl Tangents {
    pub(crate) fn new(p: &Partition) -> Self {
        Tangents(vec![None; p.arrangement.curves.len()])
    }
}

impl Partition {
    /// The label on the left of a half-edge.
    pub fn left_of(&self, h: HalfEdge) -> Label {
        self.sides[h.edge][if h.forward { 0 } else { 1 }]
    }

    /// Whether sub-arc `e` separates two labels.
    pub(crate) fn is_boundary(&self, e: usize) -> bool {
        self.sides[e][0] != self.sides[e][1]
    }

    /// The vertex a half-edge ends at (`None` on a closed curve meeting nothing).
    pub(crate) fn target(&self, h: HalfEdge) -> Option<usize> {
        let e = &self.arrangement.edges[h.edge];
        if h.forward { e.to } else { e.from }
    }

    fn leaving(&self, v: usize) -> impl Iterator<Item = HalfEdge> + '_ {
        self.arrangement.vertices[v].passages.iter().flat_map(|p| {
            let out = p.leaving.map(|e| HalfEdge {
                edge: e,
                forward: true,
            });
            let back = p.arriving.map(|e| HalfEdge {
                edge: e,
                forward: false,
            });
            out.into_iter().chain(back)
        })
    }

    /// The boundary loops of every label inside Ω, each traversed with its label on the left.
    /// Where a region touches itself at a vertex, the next sub-arc is the first clockwise from
    /// the arrival direction in the exact order around the vertex.
    pub fn loops<K: ConicKernel + ?Sized>(&self, kernel: &K) -> Vec<Loop> {
        self.loops_with(kernel, None)
    }

    /// [`Partition::loops`], with the order around every vertex when it was already computed.
    pub(crate) fn loops_with<K: ConicKernel + ?Sized>(
        &self,
        kernel: &K,
        rotations: Option<&[Vec<HalfEdge>]>,
    ) -> Vec<Loop> {
        let mut tangents = Tangents::new(self);
        let mut seen = vec![[false; 2]; self.sides.len()];
        let mut out = Vec::new();
        for e in 0..self.sides.len() {
            for forward in [true, false] {
                let start = HalfEdge { edge: e, forward };
                let label = self.left_of(start);
                if !self.is_boundary(e) || label == Label::Outside || seen[e][(!forward) as usize] {
                    continue;
                }
                let mut hes = Vec::new();
                let mut cur = start;
                loop {
                    seen[cur.edge][(!cur.forward) as usize] = true;
                    hes.push(cur);
                    let Some(v) = self.target(cur) else { break };
                    let next = self.next_on_boundary(kernel, rotations, v, cur, label);
                    if next == start || seen[next.edge][(!next.forward) as usize] {
                        break;
                    }
                    cur = next;
                }
                let about = self.reference(label);
                let area = hes
                    .iter()
                    .map(|h| if h.forward { 1.0 } else { -1.0 } * self.edge_area(h.edge, about))
                    .sum();
                let outer = self.is_outer(kernel, &hes, &mut tangents);
                out.push(Loop {
                    label,
                    half_edges: hes,
                    outer,
                    area,
                });
            }
        }
        out
    }

    fn next_on_boundary<K: ConicKernel + ?Sized>(
        &self,
        kernel: &K,
        rotations: Option<&[Vec<HalfEdge>]>,
        v: usize,
        cur: HalfEdge,
        label: Label,
    ) -> HalfEdge {
        let ok = |h: &HalfEdge| self.is_boundary(h.edge) && self.left_of(*h) == label;
        let mut candidates = self.leaving(v).filter(ok);
        if let (Some(only), None) = (candidates.next(), candidates.next()) {
            return only;
        }
        let computed;
        let rot = match rotations {
            Some(r) => &r[v],
            None => {
                computed = self.arrangement.rotation(kernel, v);
                &computed
            }
        };
        let i = rot
            .iter()
            .position(|h| *h == cur.twin())
            .expect("arrival is around its vertex");
        (1..rot.len())
            .map(|k| rot[(i + rot.len() - k) % rot.len()])
            .find(ok)
            .expect("a boundary continues")
    }

    /// Whether a loop (traversed with its label on the left) is an outer boundary. A loop with a
    /// piece of ∂Ω, or with an arc traversed counter-clockwise (its ellipse's interior, which
    /// contains the label's region, on the left), has the unbounded complement of Ω or of that
    /// ellipse on its right: it is outer. Any other loop is outer when its turning number is +1.
    pub(crate) fn is_outer<K: ConicKernel + ?Sized>(
        &self,
        kernel: &K,
        hes: &[HalfEdge],
        t: &mut Tangents,
    ) -> bool {
        let arr = &self.arrangement;
        hes.iter().any(|h| {
            h.forward || matches!(arr.curves[arr.edges[h.edge].curve].curve, Curve::Segment(_))
        }) || self.turning_number(kernel, hes, t) > 0
    }

    /// The turning number of a closed loop of half-edges: the degree of its tangent map, counted
    /// as the signed number of times the tangent passes the direction +x (half-open at each
    /// piece's start), along arcs and through the turns at vertices.
    pub(crate) fn turning_number<K: ConicKernel + ?Sized>(
        &self,
        kernel: &K,
        hes: &[HalfEdge],
        t: &mut Tangents,
    ) -> i64 {
        let mut total = 0;
        for (k, &h) in hes.iter().enumerate() {
            total += self.arc_passes(kernel, h, t);
            if let Some(v) = self.target(h) {
                total += self.turn_passes(kernel, v, h, hes[(k + 1) % hes.len()], t);
            }
        }
        total
    }

    fn tangents<'a, K: ConicKernel + ?Sized>(
        &self,
        kernel: &K,
        curve: usize,
        t: &'a mut Tangents,
    ) -> &'a HorizontalTangents {
        t.0[curve].get_or_insert_with(|| match &self.arrangement.curves[curve].curve {
            Curve::Ellipse(e) => kernel.horizontal_tangents(e),
            Curve::Segment(_) => unreachable!("segments have no tangent points"),
        })
    }

    /// +1 (−1) when the tangent of half-edge `h` passes +x counter-clockwise (clockwise) along
    /// its arc: a counter-clockwise elliptic arc that contains its east point, a clockwise one
    /// that contains its west point; a whole ellipse passes once; a segment never.
    fn arc_passes<K: ConicKernel + ?Sized>(
        &self,
        kernel: &K,
        h: HalfEdge,
        t: &mut Tangents,
    ) -> i64 {
        let arr = &self.arrangement;
        let ed = &arr.edges[h.edge];
        if matches!(arr.curves[ed.curve].curve, Curve::Segment(_)) {
            return 0;
        }
        let sign = if h.forward { 1 } else { -1 };
        let on_curve = &arr.curves[ed.curve].edges;
        if on_curve.len() == 1 {
            return sign;
        }
        let [Some(a), Some(b)] = arr.end_params(h.edge) else {
            unreachable!("a curve with two sub-arcs has vertices")
        };
        let wraps = on_curve.last() == Some(&h.edge);
        let tangents = self.tangents(kernel, ed.curve, t);
        if kernel.passes(tangents, h.forward, a, b, wraps) {
            sign
        } else {
            0
        }
    }

    /// The heading of `h`'s direction of travel at its end (`at_end`) or start.
    fn heading<K: ConicKernel + ?Sized>(
        &self,
        kernel: &K,
        h: HalfEdge,
        at_end: bool,
        t: &mut Tangents,
    ) -> Heading {
        let arr = &self.arrangement;
        let ed = &arr.edges[h.edge];
        let forward = match &arr.curves[ed.curve].curve {
            Curve::Segment(s) => {
                let (p, q) = (s.start(), s.end());
                Heading::of([q[0] - p[0], q[1] - p[1]])
            }
            Curve::Ellipse(_) => {
                let at = arr.end_params(h.edge)[(at_end == h.forward) as usize]
                    .expect("a half-edge with a vertex has its parameter");
                kernel.heading(self.tangents(kernel, ed.curve, t), at)
            }
        };
        if h.forward {
            forward
        } else {
            forward.reversed()
        }
    }

    /// The signed passes of +x while the direction turns from `arriving`'s to `leaving`'s at
    /// vertex `v`: a left turn passes it when it starts south and ends north of or on the x-axis,
    /// a right turn when it ends south and starts north of or on it; a cusp counter-clockwise
    /// when it starts south or west, clockwise when it starts north or east.
    fn turn_passes<K: ConicKernel + ?Sized>(
        &self,
        kernel: &K,
        v: usize,
        arriving: HalfEdge,
        leaving: HalfEdge,
        t: &mut Tangents,
    ) -> i64 {
        let turn = self.arrangement.turn(kernel, v, arriving, leaving);
        if turn == Turn::Straight {
            return 0;
        }
        let before = self.heading(kernel, arriving, true, t);
        let south = |h: Heading| h == Heading::South;
        match turn {
            Turn::Left => (south(before) && !south(self.heading(kernel, leaving, false, t))) as i64,
            Turn::Right => {
                -((!south(before) && south(self.heading(kernel, leaving, false, t))) as i64)
            }
            Turn::CuspLeft => matches!(before, Heading::South | Heading::West) as i64,
            Turn::CuspRight => -(matches!(before, Heading::North | Heading::East) as i64),
            Turn::Straight => 0,
        }
    }

    /// The number of connected pieces of each cell W_i: its outer boundary loops.
    pub fn cell_pieces(&self, loops: &[Loop]) -> Vec<usize> {
        let mut pieces = vec![0; self.quality.len()];
        for l in loops {
            if let (Label::Cell(i), true) = (l.label, l.outer) {
                pieces[i] += 1;
            }
        }
        pieces
    }
}
