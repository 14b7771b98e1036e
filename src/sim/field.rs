//! The right-hand side of the projected flow Ẋ = Π(K·∇H): the swarm's states as one vector (agent
//! i's `[x, y, z, θ, h, δ]` at 6i … 6i + 5), the control input u = K·∇H from the exact partition
//! and gradient, and its projection onto the tangent cone of the active constraints.

use super::constraints::{Active, Constraints, Limit, saturate};
use super::events::Signature;
use crate::coverage::{AgentState, Law, Partition, Swarm};
use crate::kernel::{ConicKernel, Counters, Kernel};

/// One evaluation of the field at a state.
#[derive(Debug, Clone)]
pub(crate) struct Eval {
    /// The state evaluated (saturated into the constraint set).
    pub x: Vec<f64>,
    /// The control input u = K·∇H.
    pub u: Vec<f64>,
    /// The projected velocity Π(K·∇H).
    pub v: Vec<f64>,
    /// For each active constraint (in the order given), whether it binds.
    pub binding: Vec<bool>,
    /// H at `x`.
    pub objective: f64,
    /// |Ω ∖ O| at `x`.
    pub covered: f64,
    /// The partition's combinatorics at `x`.
    pub signature: Signature,
}

/// The field of one swarm: its agents' limits, Ω, the gains, and a count of evaluations.
pub(crate) struct Field {
    swarm: Swarm,
    constraints: Constraints,
    gains: [f64; 6],
    law: Law,
    kernel: Kernel,
    /// Evaluations of the full field (partition, H and gradient).
    pub evaluations: usize,
    /// Partitions made without the gradient (H and signature only).
    pub partitions: usize,
}

impl Field {
    /// The field of `swarm` with gains `[K_q, K_z, K_θ, K_h, K_δ]` (zero for the inputs its camera
    /// lacks), steering with the gradient of `law`.
    pub fn new(swarm: &Swarm, gains: &[f64; 5], law: Law) -> Self {
        let active = swarm.camera.active();
        let k = [gains[0], gains[0], gains[1], gains[2], gains[3], gains[4]];
        Field {
            swarm: swarm.clone(),
            constraints: Constraints::new(&swarm.region),
            gains: std::array::from_fn(|c| if active[c] { k[c] } else { 0.0 }),
            law,
            kernel: Kernel::new(),
            evaluations: 0,
            partitions: 0,
        }
    }

    /// The swarm the field belongs to.
    pub fn swarm(&self) -> &Swarm {
        &self.swarm
    }

    /// The constraint geometry.
    pub fn constraints(&self) -> &Constraints {
        &self.constraints
    }

    /// The kernel's counters over every evaluation so far.
    pub fn counters(&self) -> Counters {
        self.kernel.counters()
    }

    /// `x` saturated into the constraint set (every agent's z, h, δ clamped, q projected onto Ω).
    pub fn saturate(&self, x: &[f64]) -> Vec<f64> {
        let region = &self.swarm.region;
        let mut out = Vec::with_capacity(x.len());
        for (a, c) in self.swarm.agents.iter().zip(x.chunks_exact(6)) {
            out.extend(saturate(region, a, c.try_into().expect("six states")));
        }
        out
    }

    /// The swarm at state `x`.
    pub fn at(&self, x: &[f64]) -> Swarm {
        let mut s = self.swarm.clone();
        for (a, c) in s.agents.iter_mut().zip(x.chunks_exact(6)) {
            a.state = AgentState::from_array(c.try_into().expect("six states"));
        }
        s
    }

    /// The partition at `x` (saturated), with H and the signature; no gradient.
    pub fn partition(&mut self, x: &[f64]) -> (Vec<f64>, Partition) {
        self.partitions += 1;
        let x = self.saturate(x);
        let p = Partition::new(&self.at(&x), &self.kernel);
        (x, p)
    }

    /// Whether the flow moves component `c` (0–5) of an agent: its gain is positive and the
    /// camera has it.
    pub fn moves(&self, c: usize) -> bool {
        self.gains[c] > 0.0
    }

    /// The field at `x` (saturated first) with the active constraints `active`, increasing.
    pub fn eval(&mut self, x: &[f64], active: &[Active]) -> Eval {
        self.evaluations += 1;
        let x = self.saturate(x);
        let swarm = self.at(&x);
        let p = Partition::new(&swarm, &self.kernel);
        let u: Vec<f64> = self
            .law
            .gradient(&p, &swarm)
            .iter()
            .flat_map(|g| std::array::from_fn::<f64, 6, _>(|c| self.gains[c] * g.value[c]))
            .collect();
        let mut e = Eval {
            signature: Signature::of(&p),
            objective: p.objective(),
            covered: p.covered_area(),
            x,
            v: Vec::new(),
            u,
            binding: Vec::new(),
        };
        self.project(&mut e, active);
        e
    }

    /// Projects `e.u` onto the tangent cone of `active` (increasing) into `e.v` and `e.binding`.
    pub fn project(&self, e: &mut Eval, active: &[Active]) {
        e.v.clear();
        e.binding.clear();
        for (i, u) in e.u.chunks_exact(6).enumerate() {
            let limits: Vec<Limit> = active
                .iter()
                .filter(|(j, _)| *j == i)
                .map(|&(_, l)| l)
                .collect();
            let (d, b) = self
                .constraints
                .tangent(u.try_into().expect("six states"), &limits);
            e.v.extend(d);
            e.binding.extend(b);
        }
    }
}
