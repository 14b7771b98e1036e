//! Phase 3 of [`Arrangement::build`](super::Arrangement::build): the order along each curve.
//!
//! Input: phase 2's incidences grouped by curve. Output: each group (bucket) in
//! increasing exact order of its parameters. Invariant: `kernel.compare` of consecutive
//! incidences of a bucket is never `Greater`; `Equal` ones (the same point met by several curves)
//! are adjacent.

use super::incidences::{ByCurve, Incidence, Incidences};
use crate::kernel::ConicKernel;

/// The output of phase 3.
pub(super) struct CurveOrder {
    incs: Vec<Incidence>,
    start: Vec<usize>,
}

impl CurveOrder {
    /// Runs phase 3, sorting each curve's group of `by_curve` in place. Each group is sorted by
    /// the `f64` keys (which orders every pair whose enclosures are disjoint), then one insertion
    /// pass with the exact comparison fixes the rest (few, and adjacent).
    pub fn sort<K: ConicKernel + ?Sized>(kernel: &K, col: &Incidences, by_curve: ByCurve) -> Self {
        let ByCurve { mut incs, start } = by_curve;
        for w in start.windows(2) {
            let bucket = &mut incs[w[0]..w[1]];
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
        CurveOrder { incs, start }
    }

    /// The incidences on curve `c`, in order.
    pub fn of(&self, c: usize) -> &[Incidence] {
        &self.incs[self.start[c]..self.start[c + 1]]
    }

    /// The number of curves.
    pub fn curves(&self) -> usize {
        self.start.len() - 1
    }
}
