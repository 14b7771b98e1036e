//! Certified enclosures of the model's numbers (issue 11): rigorous intervals containing the
//! exact H, each |W_i|, each common region's area, |O| and the gradient of the exact model, for
//! φ ≡ 1. What "exact model" means, and why each enclosure is sound, is in
//! proofs/enclosures.md.
//!
//! Layering: this module reads the kernel, the arrangement and the partition; nothing there
//! reads it. The enclosure code is generic over the interval arithmetic [`Arith`]: binary64
//! midpoint–radius balls ([`Ball`]) for speed, binary64 end-point intervals ([`Iv`]) as a
//! cross-check, exact rationals rounded to a chosen number of bits ([`Big`]) to refine
//! undecided comparisons and as the tests' independent reference.

pub mod big;
pub mod compare;
pub mod elementary;
pub mod gradient;
pub mod interval;

pub use ball::Ball;
pub use big::Big;
pub use interval::{Arith, Iv};
pub mod areas;
pub mod ball;
pub mod quality;
pub mod vertices;

use crate::coverage::{Model, Partition, Swarm};
use areas::{Areas, FromRationals};
use serde::Serialize;

/// Certified enclosures of one partition's numbers (binary64 bounds, each `[lo, hi]`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Enclosures {
    /// H of eq. (17) for a constant density; `None` otherwise (not certified).
    #[serde(rename = "H_enclosure")]
    pub h: Option<[f64; 2]>,
    /// |W_i| per agent.
    pub cell_area: Vec<[f64; 2]>,
    /// |W_c^l| per common region.
    pub common_area: Vec<[f64; 2]>,
    /// |O|.
    pub neutral_area: [f64; 2],
    /// The exact quality per agent.
    pub quality: Vec<[f64; 2]>,
    /// Whether H is certified (false for a non-constant density: its quadrature carries no
    /// rigorous remainder).
    pub certified: bool,
    /// Per agent, the right and left derivatives of H in `[x, y, z, θ, h, δ]` order, each
    /// `[lo, hi]`; `None` where not certified (a non-constant density, identical footprints, a
    /// region appearing at r = minor semi-axis).
    pub gradient: Vec<Option<GradientBounds>>,
    /// How the parameter enclosures were obtained: `[tight, sign, exact, derived]`
    /// ([`vertices::ParamCounters`]).
    pub params: [u64; 4],
}

/// One agent's derivative enclosures.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GradientBounds {
    /// Right derivatives, `[x, y, z, θ, h, δ]`.
    pub right: [[f64; 2]; 6],
    /// Left derivatives.
    pub left: [[f64; 2]; 6],
}

fn bounds<A: Arith>(x: &A) -> [f64; 2] {
    [x.lo(), x.hi()]
}

/// The exact qualities of `swarm`'s agents (the paper's, eq. 12), enclosed.
pub fn qualities<A: Arith>(swarm: &Swarm) -> Vec<A> {
    swarm
        .agents
        .iter()
        .map(|a| quality::paper_quality(&a.state, &a.limits))
        .collect()
}

/// Certified enclosures of H, the areas and the qualities of partition `p` of `swarm` (built
/// by [`Partition::new`]), in binary64 midpoint–radius arithmetic ([`Ball`]). The model they enclose is stated in
/// proofs/enclosures.md §0: the kernel's curves (every `f64` entry read exactly) and the
/// paper's quality at the given states (eq. 12, the real-number formula). The gradient is
/// enclosed only under the paper's model ([`Model::default`]): its Jacobians are eqs. (5) and
/// (9)'s.
///
/// ```
/// use ptzcov::certify::enclose;
/// use ptzcov::coverage::{Agent, AgentLimits, AgentState, CameraMode, Partition, Region, Swarm};
/// use ptzcov::kernel::Kernel;
/// let omega = Region::new(vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]).unwrap();
/// let limits = AgentLimits { z_min: 0.5, z_max: 3.0, h_max: 0.8, delta_min: 0.2, delta_max: 0.7, r: 0.1 };
/// let state = AgentState { x: 2.0, y: 2.0, z: 1.0, theta: 0.0, h: 0.3, delta: 0.5 };
/// let swarm = Swarm::new(omega, vec![Agent { state, limits }], CameraMode::Ptz);
/// let p = Partition::new(&swarm, &Kernel::new());
/// let e = enclose(&p, &swarm);
/// let [lo, hi] = e.h.unwrap();
/// assert!(lo <= p.objective() && p.objective() <= hi && hi - lo < 1e-14);
/// ```
pub fn enclose(p: &Partition, swarm: &Swarm) -> Enclosures {
    // The gradient's Jacobians are enclosed for the paper's model only (eqs. 5 and 9): under
    // another footprint or guaranteed region the gradient is left not certified.
    let jacobians = (swarm.model == Model::default()).then_some(swarm);
    enclose_with(
        p,
        &qualities::<Ball>(swarm),
        swarm.density.constant(),
        jacobians,
    )
}

/// [`enclose`] in arithmetic `A` with given quality enclosures `q` (one per agent) and density
/// `rho` (`None`: not constant, H not certified); the gradient only with a `swarm` (its
/// states' Jacobians).
pub fn enclose_with<A: Arith>(
    p: &Partition,
    q: &[A],
    rho: Option<f64>,
    swarm: Option<&Swarm>,
) -> Enclosures {
    let counters = vertices::ParamCounters::default();
    let read = areas::read_sub_arcs(p, q);
    let ends = areas::edge_ends::<A>(p, &read, &counters);
    let a = areas::areas(p, &ends, &|l| p.reference(l));
    let h = rho.map(|r| bounds(&areas::objective(p, &a, q, r)));
    let gradient = match (rho, swarm) {
        (Some(r), Some(s)) => gradient::gradients(p, s, &ends, &a, q, r)
            .into_iter()
            .map(|g| {
                g.map(|g| GradientBounds {
                    right: g.right.each_ref().map(bounds),
                    left: g.left.each_ref().map(bounds),
                })
            })
            .collect(),
        _ => vec![None; q.len()],
    };
    Enclosures {
        h,
        cell_area: a.cells.iter().map(bounds).collect(),
        common_area: a.commons.iter().map(bounds).collect(),
        neutral_area: bounds(&a.neutral),
        quality: q.iter().map(bounds).collect(),
        certified: rho.is_some(),
        gradient,
        params: counters.get(),
    }
}

/// The independent high-precision path: parameters from the kernel's exact root isolation at
/// `bits` bits, areas about the local origin, arithmetic in `A` (e.g. [`Big`]`<256>`), the paper's qualities of `swarm`; the
/// areas and, for a constant density, H.
pub fn reference<A: FromRationals>(
    p: &Partition,
    swarm: &Swarm,
    bits: u32,
) -> (Areas<A>, Option<A>) {
    reference_with(p, &qualities::<A>(swarm), swarm.density.constant(), bits)
}

/// [`reference()`] with given quality enclosures `q` and density `rho` (`None`: not constant).
pub fn reference_with<A: FromRationals>(
    p: &Partition,
    q: &[A],
    rho: Option<f64>,
    bits: u32,
) -> (Areas<A>, Option<A>) {
    let ends = areas::edge_ends_exact::<A>(p, bits);
    // About the local origin for every label: other terms than the binary64 path's.
    let a = areas::areas(p, &ends, &|_| [0.0, 0.0]);
    let h = rho.map(|r| areas::objective(p, &a, q, r));
    (a, h)
}
