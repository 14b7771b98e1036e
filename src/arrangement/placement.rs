//! Phase 6 of [`Arrangement::build`](super::Arrangement::build): where each sub-arc lies
//! relative to Ω.
//!
//! Input: the split curves and Ω's edges. Output: each sub-arc's [`Placement`]. Invariant: a
//! piece of an edge of Ω is on the boundary; an ellipse's sub-arc is inside exactly when its
//! sample point is strictly left of every edge of Ω.

use super::{Arrangement, Placement};
use crate::kernel::{ConicKernel, Curve, Sample, Segment, Side};

impl Placement {
    fn flipped(self) -> Placement {
        match self {
            Placement::Inside => Placement::Outside,
            _ => Placement::Inside,
        }
    }
}

/// Decides placements by side tests against Ω's edges.
struct Placer<'a, K: ?Sized> {
    kernel: &'a K,
    region: Vec<Curve>,
}

impl<K: ConicKernel + ?Sized> Placer<'_, K> {
    /// The placement of the point of `on` at `at`, tested directly.
    fn status(&self, on: &Curve, at: &Sample) -> Placement {
        let p = self.kernel.sample_point(on, at);
        if self
            .region
            .iter()
            .all(|r| self.kernel.side_at(&p, r) == Side::Inside)
        {
            Placement::Inside
        } else {
            Placement::Outside
        }
    }
}

impl Arrangement {
    /// Runs phase 6 (see the module documentation); the first `ellipses` curves are ellipses.
    pub(super) fn place<K: ConicKernel + ?Sized>(
        &mut self,
        kernel: &K,
        ellipses: usize,
        region: &[Segment],
    ) {
        if region.is_empty() {
            return;
        }
        let placer = Placer {
            kernel,
            region: region.iter().map(|s| Curve::Segment(*s)).collect(),
        };
        for c in 0..self.curves.len() {
            if c >= ellipses {
                for &e in &self.curves[c].edges {
                    self.edges[e].placement = Placement::Boundary;
                }
            } else {
                self.place_ellipse(&placer, c, ellipses);
            }
        }
    }

    /// Tested directly on the first sub-arc of ellipse curve `c`; afterwards placement flips
    /// where the curve crosses the interior of one edge of Ω with odd multiplicity, and is
    /// tested again at a vertex of Ω (where a crossing need not flip it).
    fn place_ellipse<K: ConicKernel + ?Sized>(
        &mut self,
        placer: &Placer<K>,
        c: usize,
        ellipses: usize,
    ) {
        let curve = self.curves[c].curve;
        let first = self.curves[c].edges[0];
        let mut placement = placer.status(&curve, &self.edges[first].sample);
        for k in 0..self.curves[c].edges.len() {
            let e = self.curves[c].edges[k];
            if k > 0 {
                let v = self.edges[e]
                    .from
                    .expect("a curve with several sub-arcs has vertices");
                let vertex = &self.vertices[v];
                let mut region_here = vertex.passages.iter().filter(|p| p.curve >= ellipses);
                match (region_here.next(), region_here.next()) {
                    (None, _) => {}
                    (Some(edge), None) => {
                        if self.multiplicity_at(v, c, edge.curve) % 2 == 1 {
                            placement = placement.flipped();
                        }
                    }
                    (Some(_), Some(_)) => placement = placer.status(&curve, &self.edges[e].sample),
                }
            }
            self.edges[e].placement = placement;
        }
    }

    /// The multiplicity of the contact of curves `a` and `b` at vertex `v` (0: none recorded).
    pub(crate) fn multiplicity_at(&self, v: usize, a: usize, b: usize) -> u8 {
        self.vertices[v]
            .contacts
            .iter()
            .find(|x| (x.a == a && x.b == b) || (x.a == b && x.b == a))
            .map_or(0, |x| x.multiplicity)
    }
}
