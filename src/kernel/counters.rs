//! How often each predicate was decided by the floating-point filter and how often the exact path
//! was needed: one counter pair per [`Predicate`], atomic so one kernel can serve several threads.

use std::sync::atomic::{AtomicU64, Ordering};

/// The kinds of kernel calls that are counted. A new predicate is one variant here, its name in
/// [`Predicate::name`] and its place in [`Predicate::ALL`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Predicate {
    /// Ellipse–ellipse intersection.
    Pair,
    /// Ellipse–segment intersection.
    Segment,
    /// Order of two parameters on one curve.
    Compare,
    /// Side of a curve a point lies on.
    Side,
}

impl Predicate {
    /// Every kind, in the order of the JSON report.
    pub const ALL: [Predicate; 4] = [
        Predicate::Pair,
        Predicate::Segment,
        Predicate::Compare,
        Predicate::Side,
    ];

    /// The name in reports: `pair` gives the JSON fields `pair_filter` and `pair_exact`.
    pub fn name(self) -> &'static str {
        match self {
            Predicate::Pair => "pair",
            Predicate::Segment => "segment",
            Predicate::Compare => "compare",
            Predicate::Side => "side",
        }
    }
}

/// Which path decided a call.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Path {
    /// The floating-point filter (or, for a plain floating-point kernel, floating point alone).
    Filter,
    /// Exact rational arithmetic.
    Exact,
}

const KINDS: usize = Predicate::ALL.len();

/// A snapshot of a kernel's counters.
///
/// ```
/// use ptzcov::kernel::{ConicKernel, Ellipse, Kernel, Path, Predicate};
/// let k = Kernel::new();
/// let a = Ellipse::from_axes([0.0, 0.0], 1.0, 1.0, 0.0).unwrap();
/// let b = Ellipse::from_axes([2.0, 0.0], 1.0, 1.0, 0.0).unwrap(); // tangent: exact
/// k.intersect_ellipses(&a, &b);
/// let c = k.counters();
/// assert_eq!(c.get(Predicate::Pair, Path::Exact), 1);
/// let json = serde_json::to_string(&c).unwrap();
/// assert!(json.starts_with(r#"{"pair_filter":0,"pair_exact":1,"segment_filter":0"#));
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Counters {
    counts: [[u64; 2]; KINDS],
}

impl Counters {
    /// Calls of `kind` decided by `path`.
    pub fn get(&self, kind: Predicate, path: Path) -> u64 {
        self.counts[kind as usize][path as usize]
    }

    /// Calls of `kind` decided by the filter.
    pub fn filter(&self, kind: Predicate) -> u64 {
        self.get(kind, Path::Filter)
    }

    /// Calls of `kind` that needed the exact path.
    pub fn exact(&self, kind: Predicate) -> u64 {
        self.get(kind, Path::Exact)
    }

    /// What was counted since `earlier` (a snapshot of the same kernel).
    pub fn since(&self, earlier: &Counters) -> Counters {
        let mut out = *self;
        for (row, before) in out.counts.iter_mut().zip(&earlier.counts) {
            for (c, b) in row.iter_mut().zip(before) {
                *c = c.saturating_sub(*b);
            }
        }
        out
    }
}

impl serde::Serialize for Counters {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = s.serialize_map(Some(2 * KINDS))?;
        for kind in Predicate::ALL {
            for (path, suffix) in [(Path::Filter, "filter"), (Path::Exact, "exact")] {
                map.serialize_entry(&format!("{}_{suffix}", kind.name()), &self.get(kind, path))?;
            }
        }
        map.end()
    }
}

/// The live counters of a kernel: relaxed atomic increments, so `&Kernel` can be shared.
#[derive(Debug, Default)]
pub(crate) struct AtomicCounters([[AtomicU64; 2]; KINDS]);

impl AtomicCounters {
    /// Counts one call of `kind` decided by `path`.
    #[inline]
    pub fn bump(&self, kind: Predicate, path: Path) {
        self.0[kind as usize][path as usize].fetch_add(1, Ordering::Relaxed);
    }

    /// A snapshot.
    pub fn snapshot(&self) -> Counters {
        let mut c = Counters::default();
        for (row, cells) in c.counts.iter_mut().zip(&self.0) {
            for (v, cell) in row.iter_mut().zip(cells) {
                *v = cell.load(Ordering::Relaxed);
            }
        }
        c
    }
}
