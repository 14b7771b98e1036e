//! Cameras and their models (section II): agent state and limits, the [`Camera`] trait with the
//! paper's pan-tilt-zoom camera and the downward-facing baseline as its two implementations, the
//! sensing ellipse (eqs. 2–6, or the exact cone section: [`footprint`]), the guaranteed sensed
//! region (eq. 9, or the truly guaranteed [`inscribed`] one) chosen by a [`Model`], and the
//! derivatives of its boundary that the control law (eqs. 18–22) needs ([`BoundaryVelocity`]).

mod cameras;
pub mod footprint;
pub mod inscribed;
mod model;
pub mod shortfall;

pub use cameras::{Downward, Ptz};
pub use footprint::{Footprint, FootprintJet, FootprintModel};
pub use model::{BoundaryVelocity, GuaranteedAxes, GuaranteedModel, Model};

use crate::kernel::Ellipse;

/// Agent state X_i = (x, y, z, θ, h, δ): ground position q = (x, y), altitude z, pan θ, tilt h and
/// half view angle δ (radians).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AgentState {
    /// Ground position, x.
    pub x: f64,
    /// Ground position, y.
    pub y: f64,
    /// Altitude z.
    pub z: f64,
    /// Pan θ: the direction w = (cos θ, sin θ) of the tilt (eq. 6).
    pub theta: f64,
    /// Tilt h, |h| < h_max.
    pub h: f64,
    /// Half view angle δ (zoom).
    pub delta: f64,
}

impl AgentState {
    /// The state as the array `[x, y, z, θ, h, δ]`, in the order of [`STATE_NAMES`].
    pub fn to_array(&self) -> [f64; 6] {
        [self.x, self.y, self.z, self.theta, self.h, self.delta]
    }

    /// The state from `[x, y, z, θ, h, δ]`.
    pub fn from_array(v: [f64; 6]) -> Self {
        AgentState {
            x: v[0],
            y: v[1],
            z: v[2],
            theta: v[3],
            h: v[4],
            delta: v[5],
        }
    }
}

/// Names of the six state components, in array order.
pub const STATE_NAMES: [&str; 6] = ["x", "y", "z", "theta", "h", "delta"];

/// Per-agent limits: z ∈ [z_min, z_max], |h| < h_max, δ ∈ [δ_min, δ_max], with
/// 0 < δ_min ≤ δ_max < π/2 and 0 < h_max ≤ π/2 − δ_max; positioning uncertainty radius r ≥ 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AgentLimits {
    /// Lowest altitude.
    pub z_min: f64,
    /// Highest altitude.
    pub z_max: f64,
    /// Tilt bound: |h| < h_max.
    pub h_max: f64,
    /// Smallest half view angle.
    pub delta_min: f64,
    /// Largest half view angle.
    pub delta_max: f64,
    /// Positioning uncertainty radius r (eq. 7).
    pub r: f64,
}

/// A camera: which of the states (x, y, z, θ, h, δ) it moves, what its states must satisfy
/// beyond the limits, and its sensing geometry under a [`Model`]. The paper's pan-tilt-zoom
/// camera ([`Ptz`]) and the downward-facing baseline ([`Downward`]) implement it; a new camera
/// is a new type implementing it plus its spelling in [`CameraMode`]. The arrangement,
/// partition, integrals, gradient and simulator see only what these methods return.
pub trait Camera: Send + Sync + std::fmt::Debug {
    /// The scenario-file spelling, e.g. `"ptz"`.
    fn name(&self) -> &'static str;

    /// Names of the state components, in array order.
    fn state_names(&self) -> [&'static str; 6] {
        STATE_NAMES
    }

    /// Which of the six states `[x, y, z, θ, h, δ]` the control law moves.
    fn active(&self) -> [bool; 6];

    /// What is wrong with `s` for this camera beyond the limits (the state's field and the
    /// message), e.g. a downward camera's tilt must be 0.
    fn state_problems(&self, _s: &AgentState, _l: &AgentLimits) -> Vec<(&'static str, String)> {
        Vec::new()
    }

    /// The state a run starts from (e.g. the tilt zeroed for a camera that cannot tilt).
    fn start_state(&self, s: AgentState) -> AgentState {
        s
    }

    /// The sensing ellipse of `s` under `model`.
    fn footprint(&self, s: &AgentState, model: &Model) -> Footprint {
        model.footprint(s)
    }

    /// The guaranteed semi-axes of `s` with uncertainty `r` under `model` (`None` or an axis
    /// ≤ 0: empty).
    fn guaranteed_axes(&self, s: &AgentState, r: f64, model: &Model) -> Option<[f64; 2]> {
        model.guaranteed_axes(s, r)
    }

    /// The guaranteed region as the kernel's ellipse; `None` when empty.
    fn guaranteed_ellipse(&self, s: &AgentState, r: f64, model: &Model) -> Option<Ellipse> {
        model.guaranteed_ellipse(s, r)
    }

    /// The boundary Jacobians of the guaranteed region (eqs. 23–27).
    fn boundary_velocity(&self, s: &AgentState, r: f64, model: &Model) -> BoundaryVelocity {
        BoundaryVelocity::with_model(s, r, model)
    }
}

/// The cameras a scenario file can name: `"ptz"` (the default) or `"downward"`; each is an
/// implementation of [`Camera`] ([`CameraMode::camera`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CameraMode {
    /// The paper's pan-tilt-zoom camera: all six states move.
    #[default]
    Ptz,
    /// A downward-facing camera that cannot pan, tilt or zoom (h = 0, δ fixed; q and z move).
    Downward,
}

impl CameraMode {
    /// The camera this spelling names.
    pub fn camera(&self) -> &'static dyn Camera {
        match self {
            CameraMode::Ptz => &Ptz,
            CameraMode::Downward => &Downward,
        }
    }

    /// Which of the six states `[x, y, z, θ, h, δ]` the control law moves.
    pub fn active(&self) -> [bool; 6] {
        self.camera().active()
    }

    /// The scenario-file spelling, `"ptz"` or `"downward"`.
    pub fn name(&self) -> &'static str {
        self.camera().name()
    }
}
