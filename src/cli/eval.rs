//! `ptzcov eval`: the model and the partition evaluated at a scenario's states, as JSON and as an
//! exact drawing.

use super::Failure;
use super::arrangement::ArrangementSize;
use crate::coverage::{Loop, Partition, Swarm};
use crate::kernel::{Counters, Kernel};
use crate::{io, plot};
use clap::{ArgGroup, Args};
use serde::Serialize;
use std::path::PathBuf;

/// Arguments of `ptzcov eval`.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("output").required(true).multiple(true).args(["json", "svg"])))]
pub struct EvalArgs {
    /// Scenario file (.json or .toml).
    pub scenario: PathBuf,
    /// Print the objective H, the areas of Ω, its covered part and the neutral region, each
    /// agent's model values (quality, semi-axes, centre, guaranteed semi-axes) with its cell's
    /// area and number of pieces, the common regions, and the arrangement's size, as JSON.
    #[arg(long)]
    pub json: bool,
    /// Write an SVG drawing of the partition to FILE: the cells and common regions drawn
    /// exactly, Ω, the guaranteed regions and the ground positions.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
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
}

/// One agent's model values and cell.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AgentReport {
    /// Coverage quality f_i, eq. (12).
    pub quality: f64,
    /// Semi-axis along w, eq. (4).
    pub a: f64,
    /// Semi-axis across w, eq. (5).
    pub b: f64,
    /// Centre q_c, eq. (6).
    pub center: [f64; 2],
    /// Semi-axes (a − r, b − r) of the guaranteed region, eq. (9); the region is empty unless
    /// both are positive.
    pub guaranteed_axes: [f64; 2],
    /// |W_i|, eq. (14).
    pub cell_area: f64,
    /// The number of connected pieces of W_i (0 for an empty cell).
    pub cell_pieces: usize,
    /// ∫_{W_i} φ; given unless φ ≡ 1.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cell_mass: Option<f64>,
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
    /// boundary loops `loops`. Panics if `p` was built for a swarm of other agents.
    pub fn new(swarm: &Swarm, p: &Partition, loops: &[Loop]) -> Self {
        let masses = swarm.density.constant() != Some(1.0);
        let mass = |m: &[f64], k: usize| masses.then(|| m[k]);
        let pieces = p.cell_pieces(loops);
        let agents = swarm
            .agents
            .iter()
            .enumerate()
            .map(|(i, agent)| {
                let f = agent.footprint();
                AgentReport {
                    quality: p.quality[i],
                    a: f.a,
                    b: f.b,
                    center: f.center,
                    guaranteed_axes: f.guaranteed_axes(agent.limits.r),
                    cell_area: p.cell_area[i],
                    cell_pieces: pieces[i],
                    cell_mass: mass(&p.cell_mass, i),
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
        }
    }
}

/// Runs `eval`: validates the scenario, computes the partition once, writes the drawing
/// (atomically), then prints the JSON. Nothing is printed or written unless everything before
/// it succeeded.
pub fn run(args: &EvalArgs) -> Result<(), Failure> {
    let scenario = io::load_scenario(&args.scenario)
        .map_err(|e| Failure::bad_input(e.problems.iter().map(ToString::to_string).collect()))?;
    let swarm = &scenario.swarm;
    let kernel = Kernel::new();
    let partition = Partition::new(swarm, &kernel);
    let loops = partition.loops(&kernel);
    let json = if args.json {
        Some(super::to_json(&EvalReport::new(swarm, &partition, &loops))?)
    } else {
        None
    };
    if let Some(path) = &args.svg {
        let svg = plot::partition::draw(swarm, &partition, &loops)
            .map_err(|e| Failure::bad_input(vec![format!("cannot draw the scenario: {e}")]))?;
        io::write_atomic(path, svg.as_bytes())
            .map_err(|e| Failure::output(format!("cannot write {}: {e}", path.display())))?;
    }
    match json {
        Some(text) => super::print(&text),
        None => Ok(()),
    }
}
