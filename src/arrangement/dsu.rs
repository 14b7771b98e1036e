//! Union–find over `0..n` with the smallest index of each class as its representative, so a
//! class is named by its first member.

/// Disjoint sets of `0..n`.
pub(crate) struct Dsu(Vec<usize>);

impl Dsu {
    /// `n` singletons.
    pub(crate) fn new(n: usize) -> Self {
        Dsu((0..n).collect())
    }

    /// The smallest member of `x`'s class.
    pub(crate) fn find(&mut self, mut x: usize) -> usize {
        while self.0[x] != x {
            self.0[x] = self.0[self.0[x]];
            x = self.0[x];
        }
        x
    }

    /// Merges the classes of `a` and `b`.
    pub(crate) fn union(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        let (lo, hi) = (ra.min(rb), ra.max(rb));
        self.0[hi] = lo;
    }
}
