//! A swarm on Ω: agents with states and limits, the camera and its model, quality and density.

use super::camera::{
    AgentLimits, AgentState, BoundaryVelocity, Camera, CameraMode, Footprint, Model,
};
use super::density::{Density, Uniform};
use super::frame::Frame;
use super::quality::{PaperQuality, QualityFunction};
use super::region::Region;
use crate::kernel::Ellipse;
use std::sync::Arc;

/// One agent: its state and its limits (with its uncertainty radius r).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Agent {
    /// State X_i.
    pub state: AgentState,
    /// Limits and uncertainty radius.
    pub limits: AgentLimits,
}

impl Agent {
    /// The paper's sensing ellipse, eqs. (2)–(6) ([`Swarm::footprint`] follows the swarm's
    /// model).
    pub fn footprint(&self) -> Footprint {
        Footprint::of(&self.state)
    }

    /// The paper's guaranteed sensed region, eq. (9); `None` when empty
    /// ([`Swarm::guaranteed_ellipse`] follows the swarm's model).
    pub fn guaranteed_ellipse(&self) -> Option<Ellipse> {
        self.footprint().guaranteed_ellipse(self.limits.r)
    }

    /// The state with the ground position in `frame`'s local coordinates q − o, so that the
    /// footprint centre q − o + w·z·(…) is computed from local numbers.
    pub fn local_state(&self, frame: &Frame) -> AgentState {
        let [x, y] = frame.to_local([self.state.x, self.state.y]);
        AgentState { x, y, ..self.state }
    }

    /// The paper's guaranteed sensed region in `frame`'s local coordinates.
    pub fn guaranteed_ellipse_in(&self, frame: &Frame) -> Option<Ellipse> {
        Footprint::of(&self.local_state(frame)).guaranteed_ellipse(self.limits.r)
    }
}

/// The whole problem: Ω, the agents, how their cameras move, the quality f and the density φ.
///
/// ```
/// use ptzcov::coverage::{Agent, AgentLimits, AgentState, CameraMode, Region, Swarm};
/// let omega = Region::new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]).unwrap();
/// let limits = AgentLimits { z_min: 0.3, z_max: 2.0, h_max: 0.8, delta_min: 0.2, delta_max: 0.6, r: 0.05 };
/// let state = AgentState { x: 1.0, y: 1.0, z: 1.0, theta: 0.0, h: 0.1, delta: 0.4 };
/// let swarm = Swarm::new(omega, vec![Agent { state, limits }], CameraMode::Ptz);
/// assert!(swarm.quality(0) > 0.0 && swarm.quality(0) < 1.0);
/// ```
#[derive(Clone)]
pub struct Swarm {
    /// Ω.
    pub region: Region,
    /// Agents in input order.
    pub agents: Vec<Agent>,
    /// Camera mode shared by all agents.
    pub camera: CameraMode,
    /// The footprint and guaranteed-region model (the paper's by default).
    pub model: Model,
    /// Quality function f (eq. 12 by default).
    pub quality_fn: Arc<dyn QualityFunction>,
    /// Density φ (φ = 1 by default).
    pub density: Arc<dyn Density>,
}

impl std::fmt::Debug for Swarm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Swarm")
            .field("region", &self.region)
            .field("agents", &self.agents)
            .field("camera", &self.camera)
            .field("model", &self.model)
            .finish_non_exhaustive()
    }
}

impl Swarm {
    /// A swarm with the paper's model and quality and φ = 1.
    pub fn new(region: Region, agents: Vec<Agent>, camera: CameraMode) -> Self {
        Swarm {
            region,
            agents,
            camera,
            model: Model::default(),
            quality_fn: Arc::new(PaperQuality),
            density: Arc::new(Uniform),
        }
    }

    /// f_i of agent `i`.
    pub fn quality(&self, i: usize) -> f64 {
        let a = &self.agents[i];
        self.quality_fn.quality(&a.state, &a.limits)
    }

    /// (∂f_i/∂z, ∂f_i/∂h, ∂f_i/∂δ) of agent `i`.
    pub fn quality_gradient(&self, i: usize) -> [f64; 3] {
        let a = &self.agents[i];
        self.quality_fn.gradient(&a.state, &a.limits)
    }

    /// The camera the agents carry.
    pub fn camera(&self) -> &'static dyn Camera {
        self.camera.camera()
    }

    /// The sensing ellipse of agent `i` under the swarm's model.
    pub fn footprint(&self, i: usize) -> Footprint {
        self.camera().footprint(&self.agents[i].state, &self.model)
    }

    /// The guaranteed semi-axes of agent `i` under the swarm's model (`None` or an axis ≤ 0:
    /// empty).
    pub fn guaranteed_axes(&self, i: usize) -> Option<[f64; 2]> {
        let a = &self.agents[i];
        self.camera()
            .guaranteed_axes(&a.state, a.limits.r, &self.model)
    }

    /// The guaranteed region of agent `i` under the swarm's model; `None` when empty.
    pub fn guaranteed_ellipse(&self, i: usize) -> Option<Ellipse> {
        let a = &self.agents[i];
        self.camera()
            .guaranteed_ellipse(&a.state, a.limits.r, &self.model)
    }

    /// The boundary Jacobians of agent `i`'s guaranteed region (eqs. 23–27).
    pub fn boundary_velocity(&self, i: usize) -> BoundaryVelocity {
        let a = &self.agents[i];
        self.camera()
            .boundary_velocity(&a.state, a.limits.r, &self.model)
    }

    /// The guaranteed ellipses, `None` where empty.
    pub fn guaranteed_ellipses(&self) -> Vec<Option<Ellipse>> {
        (0..self.agents.len())
            .map(|i| self.guaranteed_ellipse(i))
            .collect()
    }

    /// The frame the partition is computed in, and Ω in it ([`Frame::for_region`]).
    pub fn frame(&self) -> (Frame, std::borrow::Cow<'_, Region>) {
        Frame::for_region(&self.region)
    }

    /// The guaranteed ellipses in `frame`'s local coordinates, `None` where empty: the curves
    /// the partition is built from.
    pub fn guaranteed_ellipses_in(&self, frame: &Frame) -> Vec<Option<Ellipse>> {
        let camera = self.camera();
        self.agents
            .iter()
            .map(|a| camera.guaranteed_ellipse(&a.local_state(frame), a.limits.r, &self.model))
            .collect()
    }
}
