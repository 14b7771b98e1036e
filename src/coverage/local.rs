//! The distributed computation the paper's partition allows (remark after eq. 17): each agent
//! computes its cell, its share of H and its gradient from its own state and its neighbours'
//! states alone.

use super::gradient::{AgentGradient, gradient};
use super::partition::Partition;
use super::swarm::Swarm;
use crate::arrangement::candidates::{BBox, overlap, overlapping_pairs};
use crate::kernel::{ConicKernel, Curve, Ellipse, EllipseRelation, Sample, SamplePoint, Side};
use std::cell::OnceCell;

/// What agent i computes on its own.
#[derive(Debug, Clone, PartialEq)]
pub struct LocalView {
    /// The agent.
    pub agent: usize,
    /// N_i (`eq:neighbors`, the remark after eq. 17): the agents whose guaranteed regions meet its own, increasing.
    pub neighbors: Vec<usize>,
    /// |W_i|.
    pub cell_area: f64,
    /// ∫_{W_i} φ.
    pub cell_mass: f64,
    /// Its share of H: f_i∫_{W_i}φ plus an equal share of each common region it ties in.
    pub share: f64,
    /// ∂H/∂X_i.
    pub gradient: AgentGradient,
}

/// A guaranteed region as [`regions_meet`] tests it: its box, and four exact points of its
/// boundary made when a pair first needs them and reused for every other pair.
pub(crate) struct Probe {
    ellipse: Ellipse,
    bbox: BBox,
    points: OnceCell<[SamplePoint; 4]>,
}

impl Probe {
    pub(crate) fn new(ellipse: Ellipse) -> Probe {
        Probe {
            ellipse,
            bbox: ellipse.bbox(),
            points: OnceCell::new(),
        }
    }

    fn points<K: ConicKernel + ?Sized>(&self, kernel: &K) -> &[SamplePoint; 4] {
        self.points.get_or_init(|| {
            let at = [
                Sample::Key(0.0),
                Sample::Key(1.0),
                Sample::Key(-1.0),
                Sample::Infinity,
            ];
            at.map(|a| kernel.sample_point(&Curve::Ellipse(self.ellipse), &a))
        })
    }
}

/// Whether two guaranteed regions (closed ellipses) meet, decided exactly: disjoint bounding
/// boxes never meet; regions whose inscribed discs about their centres overlap with a margin
/// far above the rounding of the test do, and so do regions with a boundary point of one inside
/// or on the other (settling most pairs of a crowded swarm without the pair's quartic); the
/// kernel's relation decides the rest.
pub(crate) fn regions_meet<K: ConicKernel + ?Sized>(kernel: &K, a: &Probe, b: &Probe) -> bool {
    if !overlap(&a.bbox, &b.bbox) {
        return false;
    }
    let touches = |p: &Probe, q: &Probe| {
        (p.points(kernel).iter())
            .any(|s| kernel.side_at(s, &Curve::Ellipse(q.ellipse)) != Side::Outside)
    };
    discs_overlap(&a.ellipse, &b.ellipse)
        || touches(a, b)
        || touches(b, a)
        || kernel.intersect_ellipses(&a.ellipse, &b.ellipse).relation != EllipseRelation::Disjoint
}

/// Whether the discs of radius σ_min (certified to lie in each ellipse) about the two centres
/// surely overlap: the distance of the centres is below the sum of the radii by a relative
/// margin of 10⁻⁹, which the few roundings of the test (each 2⁻⁵³ relative) cannot close.
/// Launched swarms, where nearly every pair meets, are decided here without the pair's quartic.
pub(crate) fn discs_overlap(a: &Ellipse, b: &Ellipse) -> bool {
    let (ca, cb) = (a.center(), b.center());
    let d = (ca[0] - cb[0]).hypot(ca[1] - cb[1]);
    d < (a.radii().0 + b.radii().0) * (1.0 - 1e-9)
}

/// N_i for agent `i`: found with exact intersection tests against every other agent's region
/// (bounding boxes first).
pub fn neighbors_of<K: ConicKernel + ?Sized>(swarm: &Swarm, i: usize, kernel: &K) -> Vec<usize> {
    let ellipses = swarm.guaranteed_ellipses_in(&swarm.frame().0);
    let Some(own) = ellipses[i] else {
        return Vec::new();
    };
    let own = Probe::new(own);
    (0..swarm.agents.len())
        .filter(|&j| j != i)
        .filter(|&j| ellipses[j].is_some_and(|e| regions_meet(kernel, &own, &Probe::new(e))))
        .collect()
}

/// N_i for every agent, each increasing: the guaranteed regions are computed once and candidate
/// pairs come from a grid over their bounding boxes.
pub fn neighbor_lists<K: ConicKernel + ?Sized>(swarm: &Swarm, kernel: &K) -> Vec<Vec<usize>> {
    let ellipses = swarm.guaranteed_ellipses_in(&swarm.frame().0);
    let present: Vec<usize> = (0..ellipses.len())
        .filter(|&i| ellipses[i].is_some())
        .collect();
    let probes: Vec<Probe> = (present.iter())
        .map(|&i| Probe::new(ellipses[i].expect("present")))
        .collect();
    let boxes: Vec<BBox> = probes.iter().map(|p| p.bbox).collect();
    let mut neighbors = vec![Vec::new(); ellipses.len()];
    for (a, b) in overlapping_pairs(&boxes) {
        let (i, j) = (present[a], present[b]);
        if regions_meet(kernel, &probes[a], &probes[b]) {
            neighbors[i].push(j);
            neighbors[j].push(i);
        }
    }
    for n in &mut neighbors {
        n.sort_unstable();
    }
    neighbors
}

/// Agent `i`'s view: the partition of Ω by its own and its neighbours' regions only.
///
/// ```
/// use ptzcov::coverage::{local::local_view, Partition, gradient};
/// use ptzcov::kernel::Kernel;
/// let s = ptzcov::io::load_scenario(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/case_study_II.json")).unwrap();
/// let central = gradient(&Partition::new(&s.swarm, &Kernel::new()), &s.swarm);
/// let mine = local_view(&s.swarm, 0, &Kernel::new());
/// assert!((mine.gradient.value[0] - central[0].value[0]).abs() < 1e-12);
/// ```
pub fn local_view<K: ConicKernel + ?Sized>(swarm: &Swarm, i: usize, kernel: &K) -> LocalView {
    let neighbors = neighbors_of(swarm, i, kernel);
    let mut members = neighbors.clone();
    members.push(i);
    members.sort_unstable();
    let mut view = views_in(swarm, &members, &[i], kernel);
    let mut only = view.pop().expect("one view");
    only.neighbors = neighbors;
    only
}

/// Every agent's view at once, with shared work: one partition per connected component of the
/// neighbour graph (agents joined when their regions meet), read by all of its agents; each
/// view equals [`local_view`]'s. A launched swarm, one component, costs one partition instead
/// of one per agent, each of nearly the whole swarm.
///
/// Why this is still what agent i computes from its neighbours: its cell
/// W_i = C_i ∖ ⋃_{f_j > f_i} C_j (eq. 14), the common regions it ties in and every sub-arc of
/// ∂W_i lie in its closed guaranteed region C_i, which no region of an agent outside
/// {i} ∪ N_i meets. So such a region adds no vertex on ∂C_i nor inside C_i: the component's
/// partition and the partition of {i} ∪ N_i alone have the same sub-arcs bounding W_i, with the
/// same end points from the same pair intersections, and the same labels on both sides of each.
/// The area, mass, share and gradient of agent i are sums over exactly those sub-arcs; both
/// partitions number the agents in increasing order, so the sub-arcs are met in the same order
/// and the sums agree to the last bit (`distributed_equals_centralized` in tests/gradient.rs
/// checks it on random swarms).
pub fn local_views<K: ConicKernel + ?Sized>(swarm: &Swarm, kernel: &K) -> Vec<LocalView> {
    views_by_component(swarm, kernel, None)
}

/// [`local_views`], given `whole`, the partition of all of `swarm` and its gradients (what
/// `eval` has built anyway): a component holding every agent (a launched swarm) has that
/// partition as its own, built from the same agents in the same order, so it is read, not
/// built again; each view is still the same as [`local_view`]'s.
pub fn local_views_given<K: ConicKernel + ?Sized>(
    swarm: &Swarm,
    kernel: &K,
    whole: (&Partition, &[AgentGradient]),
) -> Vec<LocalView> {
    views_by_component(swarm, kernel, Some(whole))
}

/// The views of every agent, one partition per component (`whole`, if given, for a component
/// of every agent).
fn views_by_component<K: ConicKernel + ?Sized>(
    swarm: &Swarm,
    kernel: &K,
    whole: Option<(&Partition, &[AgentGradient])>,
) -> Vec<LocalView> {
    let mut neighbors = neighbor_lists(swarm, kernel);
    let mut views: Vec<Option<LocalView>> = vec![None; swarm.agents.len()];
    for members in components(&neighbors) {
        let read = match whole {
            Some((p, g)) if members.len() == swarm.agents.len() => {
                read_views(p, g, &members, &members)
            }
            _ => views_in(swarm, &members, &members, kernel),
        };
        for view in read {
            let i = view.agent;
            views[i] = Some(LocalView {
                neighbors: std::mem::take(&mut neighbors[i]),
                ..view
            });
        }
    }
    views
        .into_iter()
        .map(|v| v.expect("every agent is in a component"))
        .collect()
}

/// The connected components of the graph `neighbors`, each increasing, in order of their
/// smallest member.
fn components(neighbors: &[Vec<usize>]) -> Vec<Vec<usize>> {
    let mut seen = vec![false; neighbors.len()];
    let mut out = Vec::new();
    for start in 0..neighbors.len() {
        if seen[start] {
            continue;
        }
        seen[start] = true;
        let mut members = vec![start];
        let mut k = 0;
        while k < members.len() {
            for &j in &neighbors[members[k]] {
                if !std::mem::replace(&mut seen[j], true) {
                    members.push(j);
                }
            }
            k += 1;
        }
        members.sort_unstable();
        out.push(members);
    }
    out
}

/// The views of agents `wanted` read off the partition of Ω by the regions of `members`
/// (increasing, holding `wanted` and all their neighbours) alone; their `neighbors` are left
/// empty for the caller.
fn views_in<K: ConicKernel + ?Sized>(
    swarm: &Swarm,
    members: &[usize],
    wanted: &[usize],
    kernel: &K,
) -> Vec<LocalView> {
    let sub = Swarm {
        region: swarm.region.clone(),
        agents: members.iter().map(|&j| swarm.agents[j]).collect(),
        camera: swarm.camera,
        model: swarm.model,
        quality_fn: swarm.quality_fn.clone(),
        density: swarm.density.clone(),
    };
    let p = Partition::new(&sub, kernel);
    read_views(&p, &gradient(&p, &sub), members, wanted)
}

/// The views of agents `wanted` read off `p`, the partition of the agents `members`
/// (increasing) numbered in that order, with its gradients `g`.
fn read_views(
    p: &Partition,
    g: &[AgentGradient],
    members: &[usize],
    wanted: &[usize],
) -> Vec<LocalView> {
    wanted
        .iter()
        .map(|&i| {
            let k = members
                .binary_search(&i)
                .expect("wanted agents are members");
            let tied: f64 = p
                .common
                .iter()
                .zip(&p.common_mass)
                .filter(|(c, _)| c.agents.contains(&k))
                .map(|(c, m)| c.quality * m / c.agents.len() as f64)
                .sum();
            LocalView {
                agent: i,
                neighbors: Vec::new(),
                cell_area: p.cell_area[k],
                cell_mass: p.cell_mass[k],
                share: p.quality[k] * p.cell_mass[k] + tied,
                gradient: g[k],
            }
        })
        .collect()
}
