//! `ptzcov eval`: the model and the partition evaluated at a scenario's states, as JSON and as an
//! exact drawing.

use super::Failure;
use super::arrangement::ArrangementSize;
use crate::certify;
use crate::coverage::camera::shortfall::ModelError;
use crate::coverage::local::local_views_given;
use crate::coverage::{Loop, Partition, STATE_NAMES, Swarm, gradient, neighbors};
use crate::kernel::{Counters, Kernel};
use crate::plot;
use crate::scenario::Scenario;
use clap::{ArgGroup, Args};
use serde::Serialize;
use serde::ser::{SerializeMap, Serializer};
use std::path::PathBuf;

/// Arguments of `ptzcov eval`.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("output").required(true).multiple(true).args(["json", "svg"])))]
pub struct EvalArgs {
    /// Scenario file (.json or .toml).
    pub scenario: PathBuf,
    /// Print the objective H, the areas of Ω, its covered part and the neutral region, each
    /// agent's model values (quality, semi-axes, centre, guaranteed semi-axes) with its cell's
    /// area and number of pieces, its gradient of H (and both one-sided derivatives where H has a
    /// kink), its neighbours and what its own computation needed, the common regions, and the
    /// arrangement's size, as JSON.
    #[arg(long)]
    pub json: bool,
    /// Write an SVG drawing of the partition to FILE: the cells and common regions drawn
    /// exactly, Ω, the guaranteed regions and the ground positions.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Add certified enclosures `[lo, hi]` to the JSON: `H_enclosure`, per agent
    /// `quality_enclosure`, `cell_area_enclosure` and `gradient_enclosure` (the right
    /// derivative; `gradient_left_enclosure` too where H has a kink), per common region
    /// `area_enclosure`, and `neutral_area_enclosure` (proofs/enclosures.md). For a density that
    /// is not constant, H and the gradient are not enclosed and `certified` is false.
    #[arg(long, requires = "json")]
    pub certify: bool,
}

/// The JSON report of `eval`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EvalReport {
    /// The objective H of eq. (17).
    #[serde(rename = "H")]
    pub h: f64,
    /// |Ω|.
    pub region_area: f64,
    /// |Ω ∖ O|: the part of Ω in some guaranteed region.
    pub covered_area: f64,
    /// |O|, the neutral region of eq. (18).
    pub neutral_area: f64,
    /// The agents, in scenario order.
    pub agents: Vec<AgentReport>,
    /// The common regions W_c^l, sorted by their agent lists.
    pub common_regions: Vec<CommonReport>,
    /// The arrangement of the guaranteed ellipses and ∂Ω behind the partition.
    pub arrangement: ArrangementCounts,
    /// With `--certify`: whether H and the gradient are enclosed (φ constant).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub certified: Option<bool>,
    /// With `--certify`: an interval containing the exact H.
    #[serde(rename = "H_enclosure", skip_serializing_if = "Option::is_none")]
    pub h_enclosure: Option<[f64; 2]>,
    /// With `--certify`: an interval containing the exact |O|.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub neutral_area_enclosure: Option<[f64; 2]>,
    /// With `--certify`: how the vertex parameters were enclosed, `[tight, sign, exact, derived]`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub enclosure_paths: Option<[u64; 4]>,
}

/// One agent's model values, cell, gradient and neighbours.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AgentReport {
    /// Coverage quality f_i, eq. (12).
    pub quality: f64,
    /// Semi-axis along w, eq. (4).
    pub a: f64,
    /// Semi-axis across w, eq. (5).
    pub b: f64,
    /// Centre q_c, eq. (6).
    pub center: [f64; 2],
    /// Semi-axes of the guaranteed region: (a − r, b − r) with eq. (9), the region empty unless
    /// both are positive; (0, 0) for an empty inscribed region.
    pub guaranteed_axes: [f64; 2],
    /// How far eq. (5) is from the exact footprint and eq. (9) from the truly guaranteed region.
    pub model_error: ModelError,
    /// |W_i|, eq. (14).
    pub cell_area: f64,
    /// The number of connected pieces of W_i (0 for an empty cell).
    pub cell_pieces: usize,
    /// ∫_{W_i} φ; given unless φ ≡ 1.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cell_mass: Option<f64>,
    /// ∂H/∂X_i as the control law uses it: where H has a kink, the one-sided derivative of
    /// steepest ascent, component by component (0 if neither side ascends).
    pub gradient: StateVector,
    /// The right derivative, given only where H is not differentiable in this agent's states.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gradient_right: Option<StateVector>,
    /// The left derivative, given only where H is not differentiable in this agent's states.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gradient_left: Option<StateVector>,
    /// N_i (`eq:neighbors`, the remark after eq. 17): the agents whose guaranteed regions meet this agent's, increasing.
    pub neighbors: Vec<usize>,
    /// The agent's own computation of its cell, share and gradient.
    pub local: LocalReport,
    /// With `--certify`: an interval containing the exact f_i.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub quality_enclosure: Option<[f64; 2]>,
    /// With `--certify`: an interval containing the exact |W_i|.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cell_area_enclosure: Option<[f64; 2]>,
    /// With `--certify`, where certified: intervals containing the right derivatives.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gradient_enclosure: Option<StateBounds>,
    /// With `--certify`, where H has a kink: intervals containing the left derivatives.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gradient_left_enclosure: Option<StateBounds>,
}

/// An interval per state, written as `{"x": [lo, hi], …, "delta": [lo, hi]}`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateBounds(pub [[f64; 2]; 6]);

impl Serialize for StateBounds {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        by_state(&self.0, serializer)
    }
}

/// One value per state as a map keyed by the states' names ([`STATE_NAMES`]).
fn by_state<T: Serialize, S: Serializer>(
    values: &[T; 6],
    serializer: S,
) -> Result<S::Ok, S::Error> {
    let mut map = serializer.serialize_map(Some(6))?;
    for (name, v) in STATE_NAMES.iter().zip(values) {
        map.serialize_entry(name, v)?;
    }
    map.end()
}

/// A vector over one agent's six states, e.g. a derivative of H, written as
/// `{"x": …, "y": …, "z": …, "theta": …, "h": …, "delta": …}`.
///
/// ```
/// use ptzcov::cli::eval::StateVector;
/// let json = serde_json::to_string(&StateVector([1.0, 2.0, 3.0, 4.0, 5.0, 0.5])).unwrap();
/// assert_eq!(json, r#"{"x":1.0,"y":2.0,"z":3.0,"theta":4.0,"h":5.0,"delta":0.5}"#);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StateVector(pub [f64; 6]);

impl Serialize for StateVector {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        by_state(&self.0, serializer)
    }
}

/// What one agent's computation from its own and its neighbours' states alone gives (the remark
/// after eq. 17).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LocalReport {
    /// How many neighbours' states it needed.
    pub neighbors_needed: usize,
    /// Its share of H: f_i ∫_{W_i} φ plus an equal part of each common region it ties in; the
    /// shares add up to H.
    pub share: f64,
}

/// One common region W_c^l, eq. (16).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CommonReport {
    /// The agents tied at the highest quality, increasing.
    pub agents: Vec<usize>,
    /// Their common quality f^l.
    pub quality: f64,
    /// |W_c^l|.
    pub area: f64,
    /// ∫_{W_c^l} φ; given unless φ ≡ 1.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mass: Option<f64>,
    /// With `--certify`: an interval containing the exact |W_c^l|.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub area_enclosure: Option<[f64; 2]>,
}

/// The arrangement's size and the kernel's work building the partition.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ArrangementCounts {
    /// Vertices, edges and faces (the faces include the unbounded one and those outside Ω).
    #[serde(flatten)]
    pub size: ArrangementSize,
    /// How often the kernel's filter decided and how often the exact path was needed.
    pub counters: Counters,
}

impl EvalReport {
    /// The report for the current states of `swarm`, its partition `p` and the partition's
    /// boundary loops `loops`; `kernel` computes each agent's local view. Panics if `p` was built
    /// for a swarm of other agents.
    pub fn new(swarm: &Swarm, p: &Partition, loops: &[Loop], kernel: &Kernel) -> Self {
        let masses = swarm.density.constant() != Some(1.0);
        let mass = |m: &[f64], k: usize| masses.then(|| m[k]);
        let pieces = p.cell_pieces(loops);
        let gradients = gradient(p, swarm);
        let mut neighbors = neighbors(p);
        let locals = local_views_given(swarm, kernel, (p, &gradients));
        let agents = swarm
            .agents
            .iter()
            .enumerate()
            .map(|(i, agent)| {
                let f = swarm.footprint(i);
                let g = &gradients[i];
                let kink = |side| (!g.differentiable()).then_some(StateVector(side));
                let local = &locals[i];
                AgentReport {
                    quality: p.quality[i],
                    a: f.a,
                    b: f.b,
                    center: f.center,
                    guaranteed_axes: swarm.guaranteed_axes(i).unwrap_or([0.0; 2]),
                    model_error: ModelError::of(&agent.state, agent.limits.r, &swarm.model),
                    cell_area: p.cell_area[i],
                    cell_pieces: pieces[i],
                    cell_mass: mass(&p.cell_mass, i),
                    gradient: StateVector(g.value),
                    gradient_right: kink(g.right),
                    gradient_left: kink(g.left),
                    neighbors: std::mem::take(&mut neighbors[i]),
                    local: LocalReport {
                        neighbors_needed: local.neighbors.len(),
                        share: local.share,
                    },
                    quality_enclosure: None,
                    cell_area_enclosure: None,
                    gradient_enclosure: None,
                    gradient_left_enclosure: None,
                }
            })
            .collect();
        let common_regions = p
            .common
            .iter()
            .enumerate()
            .map(|(k, c)| CommonReport {
                agents: c.agents.clone(),
                quality: c.quality,
                area: p.common_area[k],
                mass: mass(&p.common_mass, k),
                area_enclosure: None,
            })
            .collect();
        // A sum over nothing is −0.0; adding 0.0 makes it print as 0.
        EvalReport {
            h: p.objective() + 0.0,
            region_area: p.region_area,
            covered_area: p.covered_area() + 0.0,
            neutral_area: p.neutral_area,
            agents,
            common_regions,
            arrangement: ArrangementCounts {
                size: ArrangementSize::of(&p.arrangement),
                counters: p.counters,
            },
            certified: None,
            h_enclosure: None,
            neutral_area_enclosure: None,
            enclosure_paths: None,
        }
    }

    /// The report with the certified enclosures of `p` ([`certify::enclose`]) added.
    pub fn with_enclosures(mut self, swarm: &Swarm, p: &Partition) -> Self {
        let e = certify::enclose(p, swarm);
        self.certified = Some(e.certified);
        self.h_enclosure = e.h;
        self.neutral_area_enclosure = Some(e.neutral_area);
        self.enclosure_paths = Some(e.params);
        for (i, a) in self.agents.iter_mut().enumerate() {
            a.quality_enclosure = Some(e.quality[i]);
            a.cell_area_enclosure = Some(e.cell_area[i]);
            if let Some(g) = &e.gradient[i] {
                a.gradient_enclosure = Some(StateBounds(g.right));
                a.gradient_left_enclosure =
                    a.gradient_right.is_some().then_some(StateBounds(g.left));
            }
        }
        for (c, b) in self.common_regions.iter_mut().zip(&e.common_area) {
            c.area_enclosure = Some(*b);
        }
        self
    }
}

/// The partition of `swarm` and its boundary loops, with the kernel that built them.
fn partition_of(swarm: &Swarm) -> (Kernel, Partition, Vec<Loop>) {
    let kernel = Kernel::new();
    let partition = Partition::new(swarm, &kernel);
    let loops = partition.loops(&kernel);
    (kernel, partition, loops)
}

/// The JSON report of `eval` for a validated scenario, refused if a number in it is not finite.
pub fn report_json(scenario: &Scenario) -> Result<String, Failure> {
    report_json_with(scenario, false)
}

/// [`report_json`], with the certified enclosures when `certify`.
pub fn report_json_with(scenario: &Scenario, certify: bool) -> Result<String, Failure> {
    let (kernel, partition, loops) = partition_of(&scenario.swarm);
    let report = EvalReport::new(&scenario.swarm, &partition, &loops, &kernel);
    let report = match certify {
        true => report.with_enclosures(&scenario.swarm, &partition),
        false => report,
    };
    super::finite_json(&report)
}

/// Runs `eval`: validates the scenario, computes the partition once, writes the drawing
/// (atomically), then prints the JSON. Nothing is printed or written unless everything before
/// it succeeded.
pub fn run(args: &EvalArgs) -> Result<(), Failure> {
    let scenario = super::load(&args.scenario)?;
    let swarm = &scenario.swarm;
    let (kernel, partition, loops) = partition_of(swarm);
    let json = if args.json {
        let report = EvalReport::new(swarm, &partition, &loops, &kernel);
        let report = match args.certify {
            true => report.with_enclosures(swarm, &partition),
            false => report,
        };
        Some(super::finite_json(&report)?)
    } else {
        None
    };
    if let Some(path) = &args.svg {
        let svg = super::drawn(plot::partition::draw(swarm, &partition, &loops))?;
        super::write(path, svg.as_bytes())?;
    }
    match json {
        Some(text) => super::print(&text),
        None => Ok(()),
    }
}

/// Checks the invariants of an `eval --json` report: every number finite (no `null`), every
/// area ≥ 0 and the cell, common and neutral areas adding up to `region_area`, both up to
/// 10⁻¹² of |Ω| (the rounding of the boundary integrals). The fuzz target and the mutation test
/// of scenarios use it.
///
/// ```
/// use ptzcov::cli::eval::check_report;
/// let ok = r#"{"H": 0.5, "region_area": 4.0, "neutral_area": 3.0, "covered_area": 1.0,
///              "agents": [{"cell_area": 1.0}], "common_regions": []}"#;
/// assert_eq!(check_report(ok), Ok(()));
/// let bad = ok.replace("3.0", "-3.0");
/// assert!(check_report(&bad).unwrap_err().contains("neutral_area"));
/// ```
pub fn check_report(text: &str) -> Result<(), String> {
    let v: serde_json::Value = serde_json::from_str(text).map_err(|e| format!("not JSON: {e}"))?;
    if let Some(path) = super::first_null(&v, "") {
        return Err(format!("{path} is null"));
    }
    let num = |x: &serde_json::Value, what: &str| {
        x.as_f64().ok_or_else(|| format!("{what} is not a number"))
    };
    let region = num(&v["region_area"], "region_area")?;
    if region < 0.0 {
        return Err(format!("region_area = {region:e} is negative"));
    }
    let slack = 1e-12 * region;
    let mut areas = vec![(
        "neutral_area".to_string(),
        num(&v["neutral_area"], "neutral_area")?,
    )];
    let list = |key: &str| v[key].as_array().cloned().unwrap_or_default();
    for (i, a) in list("agents").iter().enumerate() {
        areas.push((
            format!("agents[{i}].cell_area"),
            num(&a["cell_area"], "cell_area")?,
        ));
    }
    for (k, c) in list("common_regions").iter().enumerate() {
        areas.push((
            format!("common_regions[{k}].area"),
            num(&c["area"], "area")?,
        ));
    }
    if let Some((name, a)) = areas.iter().find(|(_, a)| *a < -slack) {
        return Err(format!("{name} = {a:e} is negative (|Ω| = {region:e})"));
    }
    let sum: f64 = areas.iter().map(|(_, a)| a).sum();
    if (sum - region).abs() > slack {
        return Err(format!("the areas add up to {sum:e}, not |Ω| = {region:e}"));
    }
    Ok(())
}
