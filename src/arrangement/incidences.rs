//! Phase 2 of [`Arrangement::build`](super::Arrangement::build): incidences.
//!
//! Input: phase 1's meetings and Ω's edges. Output: every common point, kept where the kernel
//! returned it (no point is moved or copied), seen from each of its two curves as an
//! [`Incidence`], grouped by curve ([`ByCurve`]); Ω's corners added as points of two consecutive
//! edges; and each curve's neighbours (the curves it was paired with). Invariant: each point has
//! exactly two incidences, one on each of its curves, and a global number (its [`ParamRef`]s are
//! twice that number, plus 1 on its second curve).
//!
//! The groups are filled in place from counts known before the first incidence is written: one
//! buffer of the final size, no growth and no second copy to sort by curve.

use super::curves::Meeting;
use super::{NO_PARAM, ParamRef};
use crate::kernel::{IntersectionPoint, Param};

/// A point of one curve met by another curve: the kernel's point, seen from its first or second
/// curve.
#[derive(Clone, Copy, Default)]
pub(super) struct Incidence {
    /// The other curve (the incidence's own curve is its group's, [`ByCurve`]).
    pub other: u32,
    /// Which of the kernel's answers, and which point of it.
    list: u32,
    index: u32,
    first: bool,
}

/// The output of phase 2: the kernel's answers.
#[derive(Default)]
pub(super) struct Incidences {
    lists: Vec<Vec<IntersectionPoint>>,
    /// Global number of each list's first point.
    offsets: Vec<u32>,
    total: u32,
}

/// The incidences grouped by curve, each group in the order the kernel's answers were collected
/// (phase 3 sorts each group in place).
pub(super) struct ByCurve {
    pub incs: Vec<Incidence>,
    /// Curve `c`'s group is `incs[start[c]..start[c + 1]]`.
    pub start: Vec<usize>,
}

impl Incidences {
    /// Runs phase 2 (see the module documentation) on the meetings of `n_curves` curves.
    pub fn collect(meetings: Vec<Meeting>, n_curves: usize) -> (Incidences, ByCurve, Neighbors) {
        let by_curve = ByCurve::fill(n_curves, &meetings);
        let neighbors = Neighbors::new(n_curves, &meetings);
        let mut col = Incidences::default();
        col.lists.reserve_exact(meetings.len());
        col.offsets.reserve_exact(meetings.len());
        for meeting in meetings {
            col.offsets.push(col.total);
            col.total += meeting.points.len() as u32;
            col.lists.push(meeting.points);
        }
        (col, by_curve, neighbors)
    }

    /// The number of points.
    pub fn points(&self) -> usize {
        self.total as usize
    }

    pub fn point(&self, i: &Incidence) -> &IntersectionPoint {
        &self.lists[i.list as usize][i.index as usize]
    }

    /// The global number of the point behind an incidence.
    pub fn id(&self, i: &Incidence) -> usize {
        (self.offsets[i.list as usize] + i.index) as usize
    }

    /// The incidence's parameter on its own curve.
    pub fn param(&self, i: &Incidence) -> &Param {
        let p = self.point(i);
        if i.first { &p.on_first } else { &p.on_second }
    }

    /// Where [`Arrangement::end_params`](super::Arrangement::end_params) finds the parameter.
    pub fn param_ref(&self, i: &Incidence) -> ParamRef {
        2 * self.id(i) as u32 + (!i.first) as u32
    }

    pub fn multiplicity(&self, i: &Incidence) -> u8 {
        self.point(i).multiplicity
    }

    /// The points in global order, each list once.
    pub fn all_points(&self) -> impl Iterator<Item = &IntersectionPoint> {
        self.lists.iter().flatten()
    }

    /// The kernel's answers and the global number of each one's first point, for the built
    /// arrangement to keep.
    pub fn into_points(self) -> PointStore {
        PointStore {
            lists: self.lists,
            offsets: self.offsets,
        }
    }
}

/// The kernel's answers kept by a built arrangement, looked up by [`ParamRef`].
#[derive(Debug, Clone, Default)]
pub(super) struct PointStore {
    lists: Vec<Vec<IntersectionPoint>>,
    offsets: Vec<u32>,
}

impl PointStore {
    /// The parameter a [`ParamRef`] names (`None` for [`NO_PARAM`]).
    pub fn param(&self, r: ParamRef) -> Option<&Param> {
        (r != NO_PARAM).then(|| {
            let id = r / 2;
            let list = self.offsets.partition_point(|&o| o <= id) - 1;
            let p = &self.lists[list][(id - self.offsets[list]) as usize];
            if r % 2 == 0 {
                &p.on_first
            } else {
                &p.on_second
            }
        })
    }
}

/// For each curve, the curves it was paired with, as ranges into one list.
pub(super) struct Neighbors {
    start: Vec<usize>,
    list: Vec<usize>,
}

impl Neighbors {
    /// Each meeting's two curves listed under each other.
    fn new(n: usize, meetings: &[Meeting]) -> Self {
        let (start, list) = group_by_curve(
            n,
            meetings,
            |_| 1,
            |_, m, _, first| if first { m.b } else { m.a },
        );
        Neighbors { start, list }
    }

    /// The curves `c` was paired with.
    pub fn of(&self, c: usize) -> &[usize] {
        &self.list[self.start[c]..self.start[c + 1]]
    }
}

impl ByCurve {
    /// Every point of `meetings` seen from each of its two curves.
    fn fill(n: usize, meetings: &[Meeting]) -> Self {
        let (start, incs) = group_by_curve(
            n,
            meetings,
            |m| m.points.len(),
            |list, m, index, first| Incidence {
                other: (if first { m.b } else { m.a }) as u32,
                list,
                index: index as u32,
                first,
            },
        );
        ByCurve { incs, start }
    }
}

/// A counting sort by curve of what each meeting gives its two curves: `per_curve(m)` entries to
/// each, the `k`-th being `entry(i, m, k, first)` for meeting `i` seen from its first curve
/// (`first`) or its second. Returns the group starts (`n + 1`, the last is the total) and the
/// entries, in meeting order within each group, written into one buffer of the final size.
fn group_by_curve<T: Copy + Default>(
    n: usize,
    meetings: &[Meeting],
    per_curve: impl Fn(&Meeting) -> usize,
    entry: impl Fn(u32, &Meeting, usize, bool) -> T,
) -> (Vec<usize>, Vec<T>) {
    let mut start = vec![0usize; n + 1];
    for m in meetings {
        let k = per_curve(m);
        start[m.a + 1] += k;
        start[m.b + 1] += k;
    }
    for c in 0..n {
        start[c + 1] += start[c];
    }
    let mut fill = start[..n].to_vec();
    let mut entries = vec![T::default(); start[n]];
    for (i, m) in (0u32..).zip(meetings) {
        for (curve, first) in [(m.a, true), (m.b, false)] {
            for k in 0..per_curve(m) {
                entries[fill[curve]] = entry(i, m, k, first);
                fill[curve] += 1;
            }
        }
    }
    (start, entries)
}
