//! The gradient as the paper prints it: the control law of the theorem, eqs. (18)–(22), with the
//! Jacobians u, v, τ, σ, μ of eqs. (23)–(27) as the authors evaluate them. It is kept as an
//! option (`"law": "paper"`) to show what the printed law does; the controller's default is the
//! exact gradient of [`super::gradient`](mod@super::gradient). The two differ in three places
//! (proofs/gradient.md §5):
//!
//! 1. the boundary integrals run over `∂W_i ∩ ∂O` (weight f_i) and `∂W_i ∩ ∂W_j` (weight
//!    f_i − f_j) only: the arcs of ∂W_i bordering a common region W_c^l of other agents, which
//!    move with agent i, are dropped (the proof's claim that they lie on boundaries independent
//!    of agent i);
//! 2. the area term is `∂f_i/∂ξ ∫_{W_i} φ` with W_i the strict cell of eq. (14): at a tie it is
//!    neither one-sided derivative, and a region appearing at r = min(a, b) contributes nothing;
//! 3. the altitude Jacobian v_i^i scales the guaranteed ellipse about the ground point,
//!    ∂q/∂z = (q − q_i)/z, i.e. ∂(a − r)/∂z = (a − r)/z, where the true derivative is a/z.
//!
//! Where none of them applies the two laws are equal: with r = 0, no common region and no
//! region at the threshold r = min(a, b), [`paper_gradient`] is [`super::gradient()`].

use super::camera::BoundaryVelocity;
use super::density::Density;
use super::gradient::{AgentGradient, Flux, densities, flux_over, gradient};
use super::partition::{Label, Partition};
use super::swarm::Swarm;
use crate::arrangement::Placement;
use serde::{Deserialize, Serialize};

/// Which gradient drives the controller: `"exact"` (the default) or `"paper"`.
///
/// ```
/// use ptzcov::coverage::Law;
/// let law: Law = serde_json::from_str("\"paper\"").unwrap();
/// assert_eq!((law, law.name(), Law::default()), (Law::Paper, "paper", Law::Exact));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Law {
    /// ∂H as finite differences confirm it ([`gradient()`]).
    #[default]
    Exact,
    /// The paper's printed formulas ([`paper_gradient`]).
    Paper,
}

impl Law {
    /// The scenario-file spelling, `"exact"` or `"paper"`.
    pub fn name(&self) -> &'static str {
        match self {
            Law::Exact => "exact",
            Law::Paper => "paper",
        }
    }

    /// Whether this is the default, exact law.
    pub fn is_exact(&self) -> bool {
        *self == Law::Exact
    }

    /// The gradient this law steers with, for every agent of `swarm`.
    pub fn gradient(&self, p: &Partition, swarm: &Swarm) -> Vec<AgentGradient> {
        match self {
            Law::Exact => gradient(p, swarm),
            Law::Paper => paper_gradient(p, swarm),
        }
    }
}

/// The Jacobians of eqs. (23)–(27) on ∂C_i^gs of agent `i` as the printed law evaluates them:
/// those of the swarm's model ([`Swarm::boundary_velocity`]) except the altitude's matrix,
/// which scales the guaranteed ellipse R(θ)·diag(a′, b′) with z, R(θ)·diag(a′/z, b′/z) (for
/// eq. 9, ∂(a − r)/∂z = (a − r)/z; the centre offset w·z·T_s does scale so, and is kept).
pub fn printed_velocity(swarm: &Swarm, i: usize) -> BoundaryVelocity {
    let mut v = swarm.boundary_velocity(i);
    if let Some([ga, gb]) = swarm.guaranteed_axes(i) {
        let s = &swarm.agents[i].state;
        let (sin, cos) = s.theta.sin_cos();
        let (sa, sb) = (ga / s.z, gb / s.z);
        v.matrix[2] = [[cos * sa, -sin * sb], [sin * sa, cos * sb]];
    }
    v
}

/// The printed law's ∂H/∂X_i for every agent of `swarm`, from its partition: for the state ξ of
/// agent i (eqs. 18–22),
///
/// ```text
/// Σ_{∂W_i ∩ ∂O} f_i ∫ J_ξ n φ + Σ_{j ≠ i} Σ_{∂W_i ∩ ∂W_j} (f_i − f_j) ∫ J_ξ n φ + ∂f_i/∂ξ ∫_{W_i} φ,
/// ```
///
/// J_ξ the Jacobian of [`printed_velocity`]. The arcs are the sub-arcs of ∂C_i^gs inside Ω with
/// W_i on their inner side, read off the partition's side labels. One value per state:
/// `right`, `left` and `value` are equal.
pub fn paper_gradient(p: &Partition, swarm: &Swarm) -> Vec<AgentGradient> {
    let arr = &p.arrangement;
    let (density, local_density) = densities(p, swarm);
    let d: &dyn Density = &local_density;
    (0..swarm.agents.len())
        .map(|i| {
            let mut g = [0.0; 6];
            if let (Some(c), Some(e)) = (p.curve_of_agent[i], p.ellipse_of_agent(i)) {
                let vel = printed_velocity(swarm, i);
                let fl = Flux::of(&e, &vel);
                let fi = p.quality[i];
                for &ed in &arr.curves[c].edges {
                    let edge = &arr.edges[ed];
                    if edge.placement != Placement::Inside || p.sides[ed][0] != Label::Cell(i) {
                        continue;
                    }
                    let weight = match p.sides[ed][1] {
                        Label::Neutral => fi,
                        Label::Cell(j) => fi - p.quality[j],
                        // ∂W_i ∩ ∂W_c^l: dropped by the printed law.
                        Label::Common(_) | Label::Outside => continue,
                    };
                    let flux = flux_over(&e, &vel, &fl, &edge.span(), d, density);
                    for (gk, f) in g.iter_mut().zip(flux) {
                        *gk += weight * f;
                    }
                }
            }
            let df = swarm.quality_gradient(i);
            for (k, q) in [(2usize, df[0]), (4, df[1]), (5, df[2])] {
                g[k] += q * p.cell_mass[i];
            }
            AgentGradient {
                value: g,
                right: g,
                left: g,
            }
        })
        .collect()
}
