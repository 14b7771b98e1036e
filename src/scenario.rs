//! Scenario files: one schema, written in JSON or TOML, angles in radians.
//!
//! [`ScenarioFile`] is the file as plain data; [`ScenarioFile::validate`] checks every field,
//! reports every problem with its field path, and builds a [`Scenario`]. Parse errors carry the
//! field path and the line and column.
//!
//! ```
//! use ptzcov::scenario::ScenarioFile;
//! let text = r#"{
//!   "region": [[0, 0], [2, 0], [2, 2], [0, 2]],
//!   "agents": [{"x": 1, "y": 1, "z": 1, "theta": 0, "h": 0.1, "delta": 0.4, "r": 0.05,
//!               "z_min": 0.3, "z_max": 2, "h_max": 0.8, "delta_min": 0.2, "delta_max": 0.6}]
//! }"#;
//! let scenario = ScenarioFile::from_json(text).unwrap().validate().unwrap();
//! assert_eq!(scenario.swarm.agents.len(), 1);
//! assert_eq!(scenario.simulation.dt, 0.1); // the default
//! ```

mod error;
pub mod ranges;
mod text;
mod validate;

use crate::coverage::{
    AgentLimits, AgentState, CameraMode, FootprintModel, GuaranteedModel, Law, Model, STATE_NAMES,
};
use serde::{Deserialize, Serialize};

pub use error::{Problem, ScenarioError};
pub use validate::Scenario;

/// A scenario file as written, before validation. Unknown fields are rejected, so typos are
/// reported rather than ignored.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Free text, e.g. how the file was made.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// Vertices `[x, y]` of the convex region Ω, in either orientation.
    #[serde(deserialize_with = "text::pairs")]
    pub region: Vec<[f64; 2]>,
    /// `"ptz"` (default) or `"downward"`.
    #[serde(default, with = "CameraModeDef")]
    pub camera: CameraMode,
    /// The footprint and guaranteed-region model, `{"footprint": "paper" | "exact",
    /// "guaranteed": "paper" | "inscribed"}`; each part defaults to the paper's, and the
    /// paper's model is not written.
    #[serde(default, skip_serializing_if = "Model::is_paper", with = "ModelDef")]
    pub model: Model,
    /// The density φ; default `{"kind": "uniform"}`.
    #[serde(default)]
    pub density: DensitySpec,
    /// Time step, horizon, gains and tolerance of the simulator.
    #[serde(default)]
    pub simulation: SimulationSettings,
    /// The agents, in order; may be empty.
    pub agents: Vec<AgentSpec>,
}

/// The file's spelling of [`CameraMode`].
#[derive(Serialize, Deserialize)]
#[serde(remote = "CameraMode", rename_all = "lowercase")]
enum CameraModeDef {
    Ptz,
    Downward,
}

/// The file's spelling of [`Model`].
#[derive(Serialize, Deserialize)]
#[serde(remote = "Model", deny_unknown_fields)]
struct ModelDef {
    #[serde(default, with = "FootprintModelDef")]
    footprint: FootprintModel,
    #[serde(default, with = "GuaranteedModelDef")]
    guaranteed: GuaranteedModel,
}

/// The file's spelling of [`FootprintModel`].
#[derive(Serialize, Deserialize)]
#[serde(remote = "FootprintModel", rename_all = "lowercase")]
enum FootprintModelDef {
    Paper,
    Exact,
}

/// The file's spelling of [`GuaranteedModel`].
#[derive(Serialize, Deserialize)]
#[serde(remote = "GuaranteedModel", rename_all = "lowercase")]
enum GuaranteedModelDef {
    Paper,
    Inscribed,
}

/// One agent: its state X_i = (x, y, z, θ, h, δ), its limits and its uncertainty radius r,
/// written as twelve flat numbers named by [`AGENT_FIELDS`] (`text.rs` reads and writes them;
/// unknown, duplicate and missing fields are errors naming the field).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AgentSpec {
    /// The state: x, y (in Ω), z in [z_min, z_max], θ (any), |h| < h_max, δ in
    /// [delta_min, delta_max].
    pub state: AgentState,
    /// The limits and r: 0 < z_min ≤ z_max, 0 < h_max ≤ π/2 − delta_max,
    /// 0 < delta_min ≤ delta_max < π/2, r ≥ 0.
    pub limits: AgentLimits,
}

/// The names of the limits and r in an agent's schema, after the state's [`STATE_NAMES`].
pub const LIMIT_NAMES: [&str; 6] = ["r", "z_min", "z_max", "h_max", "delta_min", "delta_max"];

/// An agent's twelve field names in schema order: the state's, then the limits'.
pub const AGENT_FIELDS: [&str; 12] = {
    let mut names = [""; 12];
    let mut k = 0;
    while k < 6 {
        names[k] = STATE_NAMES[k];
        names[k + 6] = LIMIT_NAMES[k];
        k += 1;
    }
    names
};

impl AgentSpec {
    /// The state X_i.
    pub fn state(&self) -> AgentState {
        self.state
    }

    /// The limits and r.
    pub fn limits(&self) -> AgentLimits {
        self.limits
    }

    /// This agent with its state replaced by `s` (limits unchanged).
    pub fn with_state(self, s: &AgentState) -> Self {
        AgentSpec { state: *s, ..self }
    }

    /// The twelve numbers in the order of [`AGENT_FIELDS`].
    pub fn values(&self) -> [f64; 12] {
        let (s, l) = (self.state.to_array(), &self.limits);
        let limits = [l.r, l.z_min, l.z_max, l.h_max, l.delta_min, l.delta_max];
        std::array::from_fn(|k| if k < 6 { s[k] } else { limits[k - 6] })
    }

    /// The agent from its twelve numbers in the order of [`AGENT_FIELDS`].
    pub fn from_values(v: [f64; 12]) -> Self {
        let [r, z_min, z_max, h_max, delta_min, delta_max] = std::array::from_fn(|k| v[k + 6]);
        AgentSpec {
            state: AgentState::from_array(std::array::from_fn(|k| v[k])),
            limits: AgentLimits {
                z_min,
                z_max,
                h_max,
                delta_min,
                delta_max,
                r,
            },
        }
    }
}

/// The density φ, tagged by its `kind`: `{"kind": "uniform"}` or
/// `{"kind": "gaussian_mixture", "base": 0.1, "components": [...]}`. A new kind is one variant
/// with its own fields (and its spelling in `text::DensityFields`, which reads the fields so
/// that parse errors inside them keep their path).
///
/// ```
/// use ptzcov::scenario::{DensitySpec, GaussianMixtureSpec};
/// let d: DensitySpec = serde_json::from_str(r#"{"kind": "gaussian_mixture", "base": 0.5}"#).unwrap();
/// assert_eq!(d, DensitySpec::GaussianMixture(GaussianMixtureSpec { base: Some(0.5), components: vec![] }));
/// let e = serde_json::from_str::<DensitySpec>(r#"{"kind": "uniform", "base": 1}"#).unwrap_err();
/// assert!(e.to_string().contains("`base` is not a field of kind \"uniform\""));
/// ```
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(
    tag = "kind",
    rename_all = "snake_case",
    try_from = "text::DensityFields"
)]
pub enum DensitySpec {
    /// φ ≡ 1, the paper's choice.
    #[default]
    Uniform,
    /// φ = base + Σ Gaussian bumps.
    GaussianMixture(GaussianMixtureSpec),
}

/// The fields of a Gaussian mixture density.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct GaussianMixtureSpec {
    /// Constant floor, ≥ 0; absent means 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base: Option<f64>,
    /// The bumps.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub components: Vec<DensityComponent>,
}

/// One bump `weight · exp(−(x − μx)²/(2σx²) − (y − μy)²/(2σy²))`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DensityComponent {
    /// Peak height, ≥ 0.
    pub weight: f64,
    /// Mean (μx, μy).
    #[serde(deserialize_with = "text::pair")]
    pub mean: [f64; 2],
    /// Standard deviations (σx, σy), both > 0.
    #[serde(deserialize_with = "text::pair")]
    pub sigma: [f64; 2],
}

/// Simulator settings; every field is optional, with the defaults dt = 0.1 s, t_final = 30 s,
/// all gains 1, tolerance 1e-6 and the exact law.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimulationSettings {
    /// Time step in seconds, > 0.
    pub dt: f64,
    /// Simulated time in seconds, ≥ 0.
    pub t_final: f64,
    /// The gains K of the control law.
    pub gains: Gains,
    /// Convergence tolerance of the simulator, ≥ 0.
    pub tolerance: f64,
    /// The gradient the controller steers with: `"exact"` (default) or `"paper"`, the printed
    /// law of eqs. (18)–(22) ([`Law`]).
    #[serde(skip_serializing_if = "Law::is_exact")]
    pub law: Law,
}

impl Default for SimulationSettings {
    fn default() -> Self {
        SimulationSettings {
            dt: 0.1,
            t_final: 30.0,
            gains: Gains::default(),
            tolerance: 1e-6,
            law: Law::Exact,
        }
    }
}

/// The gains K_{i,q}, K_{i,z}, K_{i,θ}, K_{i,h}, K_{i,δ} of the control law (eqs. 18–22), shared by
/// all agents; each ≥ 0 and 1 when absent.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Gains {
    /// K_{i,q}, for the ground position.
    pub q: f64,
    /// K_{i,z}, for the altitude.
    pub z: f64,
    /// K_{i,θ}, for the pan.
    pub theta: f64,
    /// K_{i,h}, for the tilt.
    pub h: f64,
    /// K_{i,δ}, for the zoom.
    pub delta: f64,
}

impl Default for Gains {
    fn default() -> Self {
        Gains {
            q: 1.0,
            z: 1.0,
            theta: 1.0,
            h: 1.0,
            delta: 1.0,
        }
    }
}

impl ScenarioFile {
    /// This file with the agents' states replaced by `states` (one per agent, in order), e.g. to
    /// write the final states of a simulation as a scenario that loads again.
    pub fn with_states(&self, states: &[AgentState]) -> Result<Self, ScenarioError> {
        if states.len() != self.agents.len() {
            let message = format!(
                "{} states given for {} agents",
                states.len(),
                self.agents.len()
            );
            return Err(Problem::new("agents", message).into());
        }
        let agents = self
            .agents
            .iter()
            .zip(states)
            .map(|(a, s)| a.with_state(s))
            .collect();
        Ok(ScenarioFile {
            agents,
            ..self.clone()
        })
    }

    /// Every number in the file with its field path, in file order.
    fn numbers(&self) -> Vec<(String, f64)> {
        let mut out = Vec::new();
        for (i, v) in self.region.iter().enumerate() {
            out.push((format!("region[{i}][0]"), v[0]));
            out.push((format!("region[{i}][1]"), v[1]));
        }
        if let DensitySpec::GaussianMixture(d) = &self.density {
            if let Some(base) = d.base {
                out.push(("density.base".into(), base));
            }
            for (k, c) in d.components.iter().enumerate() {
                let p = format!("density.components[{k}]");
                out.push((format!("{p}.weight"), c.weight));
                for (name, pair) in [("mean", c.mean), ("sigma", c.sigma)] {
                    out.push((format!("{p}.{name}[0]"), pair[0]));
                    out.push((format!("{p}.{name}[1]"), pair[1]));
                }
            }
        }
        let (s, g) = (&self.simulation, &self.simulation.gains);
        let simulation = [
            ("dt", s.dt),
            ("t_final", s.t_final),
            ("gains.q", g.q),
            ("gains.z", g.z),
            ("gains.theta", g.theta),
            ("gains.h", g.h),
            ("gains.delta", g.delta),
            ("tolerance", s.tolerance),
        ];
        for (name, v) in simulation {
            out.push((format!("simulation.{name}"), v));
        }
        for (i, a) in self.agents.iter().enumerate() {
            for (name, v) in AGENT_FIELDS.iter().zip(a.values()) {
                out.push((format!("agents[{i}].{name}"), v));
            }
        }
        out
    }

    /// One problem per number that is NaN or infinite.
    fn non_finite(&self) -> Vec<Problem> {
        self.numbers()
            .into_iter()
            .filter(|(_, v)| !v.is_finite())
            .map(|(field, v)| Problem::new(field, format!("not a finite number ({v})")))
            .collect()
    }
}
