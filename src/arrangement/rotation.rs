//! The counter-clockwise order of the sub-arcs leaving a vertex, decided combinatorially from
//! what the kernel already answered: which curves contain each sub-arc, and the multiplicity of
//! each contact. Tangent curves are ordered by which lies inside which (their curvature order),
//! so the order is exact at tangencies and multiple points too. The rule is derived in
//! proofs/partition.md ("Order around a vertex").

use super::{Arrangement, Placement};
use crate::kernel::{ConicKernel, Side};
use std::cmp::Ordering;

/// A sub-arc traversed in one direction: `forward` follows the curve's parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct HalfEdge {
    /// Index into [`Arrangement::edges`].
    pub edge: usize,
    /// Whether it runs along the curve's parameter.
    pub forward: bool,
}

impl HalfEdge {
    /// The same sub-arc, the other way.
    pub fn twin(self) -> HalfEdge {
        HalfEdge {
            edge: self.edge,
            forward: !self.forward,
        }
    }
}

/// A half-edge leaving the vertex, with what the order needs.
#[derive(Debug, Clone, Copy)]
struct Germ {
    he: HalfEdge,
    curve: usize,
    dir: i8,
}

/// Angular classes relative to the reference germ's tangent line ℓ, counter-clockwise:
/// parallel above ℓ, transversal upper, antiparallel above, antiparallel on ℓ, antiparallel below,
/// transversal lower, parallel below.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Bucket {
    ParallelAbove,
    Upper,
    AntiAbove,
    AntiOn,
    AntiBelow,
    Lower,
    ParallelBelow,
}

struct Local<'a, K: ?Sized> {
    arr: &'a Arrangement,
    kernel: &'a K,
    v: usize,
}

impl<K: ConicKernel + ?Sized> Local<'_, K> {
    fn is_segment(&self, c: usize) -> bool {
        self.arr.curves[c].region_edge.is_some()
    }

    fn multiplicity(&self, a: usize, b: usize) -> u8 {
        self.arr.vertices[self.v]
            .contacts
            .iter()
            .find(|c| (c.a == a && c.b == b) || (c.a == b && c.b == a))
            .map_or(1, |c| c.multiplicity)
    }

    fn contains(&self, edge: usize, curve: usize) -> bool {
        self.arr.inside(edge).binary_search(&(curve as u32)).is_ok()
    }

    /// Whether `h`'s sub-arc starts into the left side of `g`'s curve, directed as `g`.
    fn left(&self, g: &Germ, h: &Germ) -> bool {
        let left_of_positive = if self.is_segment(g.curve) {
            // Participating sub-arcs are inside Ω or on ∂Ω, which lie left of every edge.
            self.arr.edges[h.he.edge].placement != Placement::Outside
        } else {
            self.contains(h.he.edge, g.curve)
        };
        left_of_positive == (g.dir > 0)
    }

    /// For curves tangent at the vertex: +1 when their positive directions agree there.
    fn sigma(&self, a: usize, b: usize) -> i8 {
        match (self.is_segment(a), self.is_segment(b)) {
            (false, false) => {
                if self.multiplicity(a, b) % 2 == 1 {
                    return 1;
                }
                let within = |x: usize, y: usize| {
                    let p = self.arr.vertices[self.v]
                        .passages
                        .iter()
                        .find(|p| p.curve == x)
                        .expect("passes");
                    [p.arriving, p.leaving]
                        .iter()
                        .flatten()
                        .all(|&e| self.contains(e, y))
                };
                if within(a, b) || within(b, a) { 1 } else { -1 }
            }
            (seg_a, _) => {
                // An ellipse tangent to a line lies on one side of it: test any of its points.
                let (ell, seg) = if seg_a { (b, a) } else { (a, b) };
                let e = self.arr.curves[ell].edges[0];
                let side = self.kernel.side(
                    &self.arr.curves[ell].curve,
                    &self.arr.edges[e].sample,
                    &self.arr.curves[seg].curve,
                );
                if side == Side::Inside { 1 } else { -1 }
            }
        }
    }

    fn bucket(&self, r: &Germ, h: &Germ) -> Bucket {
        if h.curve == r.curve {
            let straight = self.is_segment(r.curve);
            return match (h.he == r.he, straight, r.dir > 0) {
                (true, true, _) | (true, false, true) => Bucket::ParallelAbove,
                (true, false, false) => Bucket::ParallelBelow,
                (false, true, _) => Bucket::AntiOn,
                (false, false, true) => Bucket::AntiAbove,
                (false, false, false) => Bucket::AntiBelow,
            };
        }
        if self.multiplicity(r.curve, h.curve) < 2 {
            return if self.left(r, h) {
                Bucket::Upper
            } else {
                Bucket::Lower
            };
        }
        let sigma = self.sigma(r.curve, h.curve);
        let parallel = sigma * r.dir * h.dir > 0;
        // A tangent ellipse lies on the side of its interior, to the left of its positive
        // direction; a tangent segment lies on ℓ.
        let above = if self.is_segment(h.curve) {
            None
        } else {
            Some(sigma * r.dir > 0)
        };
        match (parallel, above) {
            (true, Some(false)) => Bucket::ParallelBelow,
            (true, _) => Bucket::ParallelAbove,
            (false, Some(true)) => Bucket::AntiAbove,
            (false, None) => Bucket::AntiOn,
            (false, Some(false)) => Bucket::AntiBelow,
        }
    }
}

/// How a path turns at a vertex from the direction it arrives in to the one it leaves in, the
/// exterior angle α ∈ (−π, π]: strictly left or right of straight on (a transversal crossing),
/// straight on (α = 0, possibly infinitesimally off at a tangency), or a cusp (α = ±π, its sign
/// the side the leaving sub-arc bends to).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Turn {
    /// 0 < α < π.
    Left,
    /// −π < α < 0.
    Right,
    /// α = 0.
    Straight,
    /// α = π: the path doubles back, turning counter-clockwise.
    CuspLeft,
    /// α = −π: the path doubles back, turning clockwise.
    CuspRight,
}

impl Arrangement {
    /// How a path arriving at vertex `v` along half-edge `arriving` and leaving along `leaving`
    /// turns there, from the exact order around `v` (§5 of proofs/partition.md): relative to
    /// r = the arrival reversed, a transversal upper germ is a right turn, a lower one a left
    /// turn; an antiparallel germ goes straight on; a parallel one is a cusp, counter-clockwise
    /// when it lies clockwise of r.
    pub fn turn<K: ConicKernel + ?Sized>(
        &self,
        kernel: &K,
        v: usize,
        arriving: HalfEdge,
        leaving: HalfEdge,
    ) -> Turn {
        let local = Local {
            arr: self,
            kernel,
            v,
        };
        let r = arriving.twin();
        match local.bucket(&self.germ(r), &self.germ(leaving)) {
            Bucket::Upper => Turn::Right,
            Bucket::Lower => Turn::Left,
            Bucket::AntiAbove | Bucket::AntiOn | Bucket::AntiBelow => Turn::Straight,
            Bucket::ParallelAbove | Bucket::ParallelBelow => {
                if self.lies_below(kernel, v, r, leaving) {
                    Turn::CuspLeft
                } else {
                    Turn::CuspRight
                }
            }
        }
    }

    fn germ(&self, he: HalfEdge) -> Germ {
        Germ {
            he,
            curve: self.edges[he.edge].curve,
            dir: if he.forward { 1 } else { -1 },
        }
    }

    /// Whether half-edge `h` leaving vertex `v` lies clockwise of `r` (also leaving `v`) by less
    /// than a half turn, infinitesimally so when the two are tangent: its counter-clockwise angle
    /// from `r`'s direction is in (π, 2π).
    pub fn lies_below<K: ConicKernel + ?Sized>(
        &self,
        kernel: &K,
        v: usize,
        r: HalfEdge,
        h: HalfEdge,
    ) -> bool {
        let local = Local {
            arr: self,
            kernel,
            v,
        };
        let (gr, gh) = (self.germ(r), self.germ(h));
        let (br, bh) = (local.bucket(&gr, &gr), local.bucket(&gr, &gh));
        // r itself bends off ℓ: within its own class, h is below r when it comes first.
        if br == bh {
            return local.left(&gh, &gr);
        }
        matches!(
            bh,
            Bucket::AntiBelow | Bucket::Lower | Bucket::ParallelBelow
        )
    }

    /// The half-edges leaving vertex `v` whose sub-arcs are not outside Ω, in counter-clockwise
    /// order (starting anywhere).
    pub fn rotation<K: ConicKernel + ?Sized>(&self, kernel: &K, v: usize) -> Vec<HalfEdge> {
        let local = Local {
            arr: self,
            kernel,
            v,
        };
        let mut germs = Vec::new();
        for p in &self.vertices[v].passages {
            if let Some(e) = p.leaving {
                germs.push(Germ {
                    he: HalfEdge {
                        edge: e,
                        forward: true,
                    },
                    curve: p.curve,
                    dir: 1,
                });
            }
            if let Some(e) = p.arriving {
                germs.push(Germ {
                    he: HalfEdge {
                        edge: e,
                        forward: false,
                    },
                    curve: p.curve,
                    dir: -1,
                });
            }
        }
        germs.retain(|g| self.edges[g.he.edge].placement != Placement::Outside);
        let Some(r) = germs.first().copied() else {
            return Vec::new();
        };
        let keyed: Vec<(Bucket, Germ)> = germs.iter().map(|g| (local.bucket(&r, g), *g)).collect();
        let before = |a: &(Bucket, Germ), b: &(Bucket, Germ)| match a.0.cmp(&b.0) {
            Ordering::Equal => a.1.he != b.1.he && local.left(&a.1, &b.1),
            o => o == Ordering::Less,
        };
        // Insertion sort: small, and it never depends on the comparator being checked total.
        let mut order: Vec<(Bucket, Germ)> = Vec::with_capacity(keyed.len());
        for g in keyed {
            let at = order
                .iter()
                .position(|o| before(&g, o))
                .unwrap_or(order.len());
            order.insert(at, g);
        }
        order.into_iter().map(|(_, g)| g.he).collect()
    }
}
