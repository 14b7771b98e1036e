//! Invariants of a built partition (proofs/partition.md §8): the arrangement's own, labels that
//! agree around every vertex, areas that are non-negative and add up to |Ω|, and boundary loops
//! that close, cover every boundary once, have turning number ±1 agreeing with their orientation
//! and their area's sign, and add up to each label's area.

use super::loops::Tangents;
use super::partition::{Label, Partition};
use crate::arrangement::check::{InvariantError, ensure};
use crate::arrangement::{HalfEdge, Placement};
use crate::kernel::{ConicKernel, Curve};
use std::collections::BTreeMap;

impl Partition {
    /// Checks the partition's invariants; the error says which failed and where. Called after
    /// every build in debug builds, and by the property tests.
    ///
    /// ```
    /// use ptzcov::coverage::{Partition, Region, Uniform};
    /// use ptzcov::kernel::{Ellipse, Kernel};
    /// let omega = Region::new(vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]).unwrap();
    /// let e = Ellipse::from_axes([3.5, 2.0], 1.0, 0.5, 0.3).unwrap();
    /// let k = Kernel::new();
    /// let p = Partition::build(&omega, &[Some(e)], vec![0.7], &Uniform, &k);
    /// assert_eq!(p.check(&k), Ok(()));
    /// ```
    pub fn check<K: ConicKernel + ?Sized>(&self, kernel: &K) -> Result<(), InvariantError> {
        let rotations = self.arrangement.rotations(kernel);
        self.arrangement.check_with(&rotations)?;
        self.check_labels(&rotations)?;
        let tol = self.area_tolerance();
        let areas = self
            .cell_area
            .iter()
            .chain(&self.common_area)
            .chain(std::iter::once(&self.neutral_area));
        for a in areas.clone() {
            ensure!(*a >= -tol, "negative area {a} (tolerance {tol})");
        }
        let total: f64 = areas.sum();
        ensure!(
            (total - self.region_area).abs() <= tol,
            "areas add up to {total}, |Ω| = {} (tolerance {tol})",
            self.region_area
        );
        self.check_loops(kernel, &rotations, tol)
    }

    /// Sides agree with placement, and around each vertex the region between two consecutive
    /// sub-arcs is the same label seen from either.
    fn check_labels(&self, rotations: &[Vec<HalfEdge>]) -> Result<(), InvariantError> {
        let arr = &self.arrangement;
        for (e, ed) in arr.edges.iter().enumerate() {
            let [l, r] = self.sides[e];
            let fine = match ed.placement {
                Placement::Outside => l == Label::Outside && r == Label::Outside,
                Placement::Boundary => l != Label::Outside && r == Label::Outside,
                Placement::Inside => l != Label::Outside && r != Label::Outside,
            };
            ensure!(
                fine,
                "sub-arc {e} ({:?}) has sides {l:?}, {r:?}",
                ed.placement
            );
        }
        for (v, rot) in rotations.iter().enumerate() {
            for (k, &g) in rot.iter().enumerate() {
                let h = rot[(k + 1) % rot.len()];
                // Counter-clockwise from g to h: left of g, right of h.
                ensure!(
                    self.left_of(g) == self.left_of(h.twin()),
                    "vertex {v}: {:?} left of {g:?} but {:?} right of {h:?}",
                    self.left_of(g),
                    self.left_of(h.twin())
                );
            }
        }
        Ok(())
    }

    fn check_loops<K: ConicKernel + ?Sized>(
        &self,
        kernel: &K,
        rotations: &[Vec<HalfEdge>],
        tol: f64,
    ) -> Result<(), InvariantError> {
        let loops = self.loops_with(kernel, Some(rotations));
        let mut tangents = Tangents::new(self);
        let mut covered = vec![[0u8; 2]; self.sides.len()];
        let mut per_label: BTreeMap<Label, f64> = BTreeMap::new();
        for (n, l) in loops.iter().enumerate() {
            let hes = &l.half_edges;
            for (k, &h) in hes.iter().enumerate() {
                ensure!(
                    self.left_of(h) == l.label,
                    "loop {n}: {h:?} is not {:?}'s",
                    l.label
                );
                covered[h.edge][h.forward as usize] += 1;
                let next = hes[(k + 1) % hes.len()];
                ensure!(
                    self.target(h) == self.source(next),
                    "loop {n} is not closed after {h:?}"
                );
            }
            let turning = self.turning_number(kernel, hes, &mut tangents);
            ensure!(
                turning == if l.outer { 1 } else { -1 },
                "loop {n} of {:?}: turning number {turning}, outer {}",
                l.label,
                l.outer
            );
            ensure!(
                l.area.abs() <= tol || (l.area > 0.0) == l.outer,
                "loop {n} of {:?}: area {} but outer {}",
                l.label,
                l.area,
                l.outer
            );
            *per_label.entry(l.label).or_insert(0.0) += l.area;
        }
        for (e, c) in covered.iter().enumerate() {
            for forward in [true, false] {
                let h = HalfEdge { edge: e, forward };
                let expected = (self.is_boundary(e) && self.left_of(h) != Label::Outside) as u8;
                ensure!(
                    c[forward as usize] == expected,
                    "{h:?} is in {} loops, should be in {expected}",
                    c[forward as usize]
                );
            }
        }
        for (label, area) in per_label {
            let expected = match label {
                Label::Cell(i) => self.cell_area[i],
                Label::Common(k) => self.common_area[k],
                Label::Neutral => self.neutral_area,
                Label::Outside => unreachable!("loops are inside Ω"),
            };
            ensure!(
                (area - expected).abs() <= tol,
                "{label:?}: its loops enclose {area}, its area is {expected}"
            );
        }
        let pieces = self.cell_pieces(&loops);
        for (i, (&a, &k)) in self.cell_area.iter().zip(&pieces).enumerate() {
            ensure!(a <= tol || k > 0, "cell {i} has area {a} and no outer loop");
        }
        Ok(())
    }

    /// The vertex a half-edge starts at.
    fn source(&self, h: HalfEdge) -> Option<usize> {
        self.target(h.twin())
    }

    /// A bound on the rounding in the areas: each vertex's closing defect (the largest distance
    /// between its positions as seen from the ellipses through it) times the extent of the
    /// arrangement, plus 10⁻¹³ of |Ω| and of each arc's terms.
    fn area_tolerance(&self) -> f64 {
        let arr = &self.arrangement;
        let anchor = self.reference(Label::Neutral);
        let mut tol = 1e-13 * self.region_area.abs();
        let mut extent = 0.0f64;
        for ed in &arr.edges {
            if let Curve::Ellipse(e) = arr.curves[ed.curve].curve {
                let (c, m) = (e.center(), e.matrix());
                let size = m.iter().flatten().map(|x| x.abs()).sum::<f64>();
                let reach = (c[0] - anchor[0]).abs() + (c[1] - anchor[1]).abs() + size;
                extent = extent.max(reach);
                tol += 1e-13 * size * (reach + size * (ed.end - ed.start).abs());
            }
        }
        for v in &arr.vertices {
            extent = extent.max((v.point[0] - anchor[0]).abs() + (v.point[1] - anchor[1]).abs());
        }
        for (v, vertex) in arr.vertices.iter().enumerate() {
            let seen: Vec<[f64; 2]> = vertex
                .passages
                .iter()
                .filter_map(|p| self.passage_offset(v, p, anchor))
                .collect();
            let defect = seen
                .iter()
                .map(|q| (q[0] - seen[0][0]).abs() + (q[1] - seen[0][1]).abs())
                .fold(0.0, f64::max);
            tol += 4.0 * defect * extent;
        }
        tol
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coverage::{Region, Uniform};
    use crate::kernel::{Ellipse, Kernel};

    fn two_circles() -> Partition {
        let omega = Region::new(vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]).unwrap();
        let a = Ellipse::new([1.5, 2.0], [[1.0, 0.0], [0.0, 1.0]]).unwrap();
        let b = Ellipse::new([2.5, 2.0], [[1.0, 0.0], [0.0, 1.0]]).unwrap();
        Partition::build(
            &omega,
            &[Some(a), Some(b)],
            vec![0.4, 0.7],
            &Uniform,
            &Kernel::new(),
        )
    }

    #[test]
    fn a_consistent_partition_passes() {
        assert_eq!(two_circles().check(&Kernel::new()), Ok(()));
    }

    #[test]
    fn a_wrong_label_is_caught() {
        let mut p = two_circles();
        let e = (0..p.sides.len())
            .find(|&e| p.sides[e] == [Label::Cell(1), Label::Cell(0)])
            .expect("the better circle's arc inside the worse one");
        p.sides[e] = [Label::Cell(1), Label::Neutral];
        let err = p.check(&Kernel::new()).unwrap_err();
        assert!(err.0.contains("vertex"), "{err}");
    }

    #[test]
    fn a_wrong_area_is_caught() {
        let mut p = two_circles();
        p.cell_area[0] += 1e-6;
        let err = p.check(&Kernel::new()).unwrap_err();
        assert!(err.0.contains("add up"), "{err}");
    }

    #[test]
    fn a_broken_incidence_is_caught() {
        let mut p = two_circles();
        let e = p.arrangement.curves[0].edges[0];
        p.arrangement.edges[e].to = p.arrangement.edges[e].from;
        assert!(p.check(&Kernel::new()).is_err());
    }
}
