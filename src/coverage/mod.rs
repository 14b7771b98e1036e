//! The paper's model: cameras and their guaranteed regions (eqs. 2–9), quality (eqs. 12–13),
//! density, the region Ω, and the swarm they make up.

pub mod baseline;
pub mod camera;
pub mod check;
pub mod density;
pub mod frame;
pub mod gradient;
pub mod gradient_paper;
pub mod hidden;
pub mod integrals;
mod invariants;
pub mod local;
pub mod loops;
pub mod partition;
pub mod quadrature;
pub mod quality;
pub mod region;
pub mod swarm;
pub mod visible;

pub use camera::{
    AgentLimits, AgentState, BoundaryVelocity, Camera, CameraMode, Footprint, FootprintModel,
    GuaranteedModel, Model, STATE_NAMES,
};
pub use density::{Density, GaussianBump, GaussianMixture, Uniform};
pub use frame::{Frame, FrameDensity, Shifted};
pub use gradient::{AgentGradient, gradient, neighbors};
pub use gradient_paper::{Law, paper_gradient};
pub use loops::Loop;
pub use partition::{CROWDED, CommonRegion, Label, Partition, PartitionMethod};
pub use quality::{PaperQuality, QualityFunction};
pub use region::{Region, RegionError};
pub use swarm::{Agent, Swarm};
