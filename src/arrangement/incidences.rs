//! Phase 2 of [`Arrangement::build`](super::Arrangement::build): incidences.
//!
//! Input: phase 1's meetings and Ω's edges. Output: every common point, kept where the kernel
//! returned it (no point is moved or copied), seen from each of its two curves as an
//! [`Incidence`]; Ω's corners added as points of two consecutive edges; and each curve's
//! neighbours (the curves it was paired with). Invariant: each point has exactly two incidences,
//! one on each of its curves, and a global number (its [`ParamRef`]s are twice that number,
//! plus 1 on its second curve).

use super::curves::Meeting;
use super::{NO_PARAM, ParamRef};
use crate::kernel::{IntersectionPoint, Param, Segment};

/// A point of one curve met by another curve: the kernel's point, seen from its first or second
/// curve.
#[derive(Clone, Copy)]
pub(super) struct Incidence {
    pub curve: u32,
    pub other: u32,
    /// Which of the kernel's answers, and which point of it.
    list: u32,
    index: u32,
    first: bool,
}

/// The output of phase 2: the kernel's answers and their incidences.
#[derive(Default)]
pub(super) struct Incidences {
    lists: Vec<Vec<IntersectionPoint>>,
    /// Global number of each list's first point.
    offsets: Vec<u32>,
    total: u32,
    pub incs: Vec<Incidence>,
}

impl Incidences {
    /// Runs phase 2 (see the module documentation); Ω's edge k is curve `first_edge + k`.
    pub fn collect(
        meetings: Vec<Meeting>,
        first_edge: usize,
        region: &[Segment],
    ) -> (Incidences, Neighbors) {
        let total = meetings.iter().map(|m| m.points.len()).sum::<usize>() + region.len();
        let mut col = Incidences::default();
        col.lists.reserve_exact(meetings.len() + region.len());
        col.incs.reserve_exact(2 * total);
        let mut paired = Vec::with_capacity(meetings.len());
        for m in meetings {
            paired.push((m.a, m.b));
            col.add(m.a, m.b, m.points);
        }
        // Ω's vertices: vertex k is s = 0 on edge k and s = 1 on edge k − 1.
        let m = region.len();
        for (k, edge) in region.iter().enumerate() {
            let corner = IntersectionPoint {
                on_first: Param::segment_point(0.0),
                on_second: Param::segment_point(1.0),
                point: edge.start(),
                point_error: 0.0,
                multiplicity: 1,
            };
            col.add(first_edge + k, first_edge + (k + m - 1) % m, vec![corner]);
        }
        (col, Neighbors::new(first_edge + m, paired))
    }

    fn add(&mut self, a: usize, b: usize, points: Vec<IntersectionPoint>) {
        let list = self.lists.len() as u32;
        let (a, b) = (a as u32, b as u32);
        for index in 0..points.len() as u32 {
            for (curve, other, first) in [(a, b, true), (b, a, false)] {
                self.incs.push(Incidence {
                    curve,
                    other,
                    list,
                    index,
                    first,
                });
            }
        }
        self.offsets.push(self.total);
        self.total += points.len() as u32;
        self.lists.push(points);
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
    fn new(n: usize, pairs: Vec<(usize, usize)>) -> Self {
        // Counting sort by curve: each pair is listed under both its curves.
        let mut start = vec![0; n + 1];
        for &(a, b) in &pairs {
            start[a + 1] += 1;
            start[b + 1] += 1;
        }
        for c in 0..n {
            start[c + 1] += start[c];
        }
        let mut fill = start.clone();
        let mut list = vec![0; 2 * pairs.len()];
        for &(a, b) in &pairs {
            list[fill[a]] = b;
            fill[a] += 1;
            list[fill[b]] = a;
            fill[b] += 1;
        }
        Neighbors { start, list }
    }

    /// The curves `c` was paired with.
    pub fn of(&self, c: usize) -> &[usize] {
        &self.list[self.start[c]..self.start[c + 1]]
    }
}
