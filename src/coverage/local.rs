//! The distributed computation the paper's partition allows (remark after eq. 17): each agent
//! computes its cell, its share of H and its gradient from its own state and its neighbours'
//! states alone.

use super::gradient::{AgentGradient, gradient};
use super::partition::Partition;
use super::swarm::Swarm;
use crate::arrangement::candidates::{overlap, overlapping_pairs};
use crate::kernel::{ConicKernel, Ellipse, EllipseRelation};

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

/// Whether two guaranteed regions (closed ellipses) meet, decided exactly.
fn regions_meet<K: ConicKernel + ?Sized>(kernel: &K, a: &Ellipse, b: &Ellipse) -> bool {
    if !overlap(&a.bbox(), &b.bbox()) {
        return false;
    }
    !matches!(
        kernel.intersect_ellipses(a, b).relation,
        EllipseRelation::Disjoint
    )
}

/// N_i for agent `i`: found with exact intersection tests against every other agent's region
/// (bounding boxes first).
pub fn neighbors_of<K: ConicKernel + ?Sized>(swarm: &Swarm, i: usize, kernel: &K) -> Vec<usize> {
    let ellipses = swarm.guaranteed_ellipses_in(&swarm.frame().0);
    let Some(own) = ellipses[i] else {
        return Vec::new();
    };
    (0..swarm.agents.len())
        .filter(|&j| j != i)
        .filter(|&j| ellipses[j].is_some_and(|e| regions_meet(kernel, &own, &e)))
        .collect()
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
    view_with(swarm, i, neighbors_of(swarm, i, kernel), kernel)
}

/// Every agent's view at once: the guaranteed regions are computed once and candidate
/// neighbours come from a grid over their bounding boxes, so this is near linear in the number
/// of agents; each view is the same as [`local_view`]'s.
pub fn local_views<K: ConicKernel + ?Sized>(swarm: &Swarm, kernel: &K) -> Vec<LocalView> {
    let ellipses = swarm.guaranteed_ellipses_in(&swarm.frame().0);
    let present: Vec<usize> = (0..ellipses.len())
        .filter(|&i| ellipses[i].is_some())
        .collect();
    let boxes: Vec<_> = present
        .iter()
        .map(|&i| ellipses[i].expect("present").bbox())
        .collect();
    let mut neighbors = vec![Vec::new(); ellipses.len()];
    for (a, b) in overlapping_pairs(&boxes) {
        let (i, j) = (present[a], present[b]);
        let (ei, ej) = (ellipses[i].expect("present"), ellipses[j].expect("present"));
        if regions_meet(kernel, &ei, &ej) {
            neighbors[i].push(j);
            neighbors[j].push(i);
        }
    }
    neighbors
        .into_iter()
        .enumerate()
        .map(|(i, mut n)| {
            n.sort_unstable();
            view_with(swarm, i, n, kernel)
        })
        .collect()
}

/// Agent `i`'s view given its neighbours (increasing).
fn view_with<K: ConicKernel + ?Sized>(
    swarm: &Swarm,
    i: usize,
    neighbors: Vec<usize>,
    kernel: &K,
) -> LocalView {
    let sub = Swarm {
        region: swarm.region.clone(),
        agents: std::iter::once(i)
            .chain(neighbors.iter().copied())
            .map(|j| swarm.agents[j])
            .collect(),
        camera: swarm.camera,
        model: swarm.model,
        quality_fn: swarm.quality_fn.clone(),
        density: swarm.density.clone(),
    };
    let p = Partition::new(&sub, kernel);
    let g = gradient(&p, &sub)[0];
    let tied: f64 = p
        .common
        .iter()
        .zip(&p.common_mass)
        .filter(|(c, _)| c.agents.contains(&0))
        .map(|(c, m)| c.quality * m / c.agents.len() as f64)
        .sum();
    LocalView {
        agent: i,
        neighbors,
        cell_area: p.cell_area[0],
        cell_mass: p.cell_mass[0],
        share: p.quality[0] * p.cell_mass[0] + tied,
        gradient: g,
    }
}
