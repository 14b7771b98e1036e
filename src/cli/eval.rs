//! `ptzcov eval`: the model evaluated at a scenario's states, as JSON and as a drawing.

use super::Failure;
use crate::coverage::Swarm;
use crate::{io, plot};
use clap::{ArgGroup, Args};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `ptzcov eval`.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("output").required(true).multiple(true).args(["json", "svg"])))]
pub struct EvalArgs {
    /// Scenario file (.json or .toml).
    pub scenario: PathBuf,
    /// Print each agent's quality, semi-axes a and b, centre q_c and guaranteed semi-axes as JSON.
    #[arg(long)]
    pub json: bool,
    /// Write an SVG drawing of Ω, the guaranteed regions and the ground positions to FILE.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
}

/// The JSON report of `eval`: one entry per agent, in scenario order.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EvalReport {
    /// The agents.
    pub agents: Vec<AgentReport>,
}

/// One agent's model values.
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
}

impl EvalReport {
    /// The report for the current states of `swarm`.
    pub fn of(swarm: &Swarm) -> Self {
        let agents = (0..swarm.agents.len())
            .map(|i| {
                let agent = &swarm.agents[i];
                let f = agent.footprint();
                AgentReport {
                    quality: swarm.quality(i),
                    a: f.a,
                    b: f.b,
                    center: f.center,
                    guaranteed_axes: f.guaranteed_axes(agent.limits.r),
                }
            })
            .collect();
        EvalReport { agents }
    }
}

/// Runs `eval`: validates the scenario, writes the drawing (atomically), then prints the JSON.
/// Nothing is printed or written unless everything before it succeeded.
pub fn run(args: &EvalArgs) -> Result<(), Failure> {
    let scenario = io::load_scenario(&args.scenario)
        .map_err(|e| Failure::bad_input(e.problems.iter().map(ToString::to_string).collect()))?;
    let swarm = &scenario.swarm;
    let json = if args.json {
        let text = serde_json::to_string_pretty(&EvalReport::of(swarm))
            .map_err(|e| Failure::output(format!("cannot format the report: {e}")))?;
        Some(text + "\n")
    } else {
        None
    };
    if let Some(path) = &args.svg {
        let svg = plot::configuration(swarm)
            .map_err(|e| Failure::bad_input(vec![format!("cannot draw the scenario: {e}")]))?;
        io::write_atomic(path, svg.as_bytes())
            .map_err(|e| Failure::output(format!("cannot write {}: {e}", path.display())))?;
    }
    if let Some(text) = json {
        std::io::stdout()
            .lock()
            .write_all(text.as_bytes())
            .map_err(|e| Failure::output(format!("cannot write to stdout: {e}")))?;
    }
    Ok(())
}
