//! Writes a swarm launched from one spot as a scenario file: `n` agents within 0.15 of one
//! point of the paper's octagon (`ptzcov::workload::launched_swarm`), seeded, with the
//! simulator settings of data/launch_50.json. The same arguments give the same bytes.
//!
//! `cargo run --example launch -- [N [SEED [ptz|downward]]] > launch_N.json` (default 50 1 ptz:
//! data/launch_50.json)

use ptzcov::coverage::{CameraMode, Law};
use ptzcov::scenario::{AgentSpec, Gains, SimulationSettings};
use ptzcov::workload::{LAUNCH_POINT, LAUNCH_RADIUS, OCTAGON, launch_limits, launched_states};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: usize = args.first().map_or(Ok(50), |a| a.parse())?;
    let seed: u64 = args.get(1).map_or(Ok(1), |a| a.parse())?;
    let camera = match args.get(2).map(String::as_str) {
        None | Some("ptz") => CameraMode::Ptz,
        Some("downward") => CameraMode::Downward,
        Some(other) => return Err(format!("camera {other:?}: ptz or downward").into()),
    };
    let l = launch_limits();
    let agents: Vec<AgentSpec> = launched_states(n, seed, camera)
        .iter()
        .map(|&state| AgentSpec { state, limits: l })
        .collect();
    let simulation = SimulationSettings {
        dt: 0.1,
        t_final: 1000.0,
        gains: Gains {
            delta: 0.1,
            ..Gains::default()
        },
        tolerance: 1e-3,
        law: Law::Exact,
    };
    let description = format!(
        "{n} agents launched from one spot, written by `cargo run --example launch -- {n} {seed} {}` \
         (ptzcov::workload::launched_swarm): ground positions uniform in the disc of radius \
         {LAUNCH_RADIUS} about ({}, {}) in the paper's octagon (data/region.json), z in [0.8, 1.6], \
         delta in [20°, 34°], pan uniform, tilt in [-0.2, 0.2] (0 for downward cameras), r = {}; \
         limits of case study II (z in [0.3, 1.8], h_max = 50°, delta in [15°, 35°]), phi = 1. \
         At the start nearly every guaranteed region meets every other. Simulator settings as \
         in the case studies (dt = 0.1 s, unit gains but the zoom gain 0.1) but the convergence \
         tolerance 1e-3: the monotone run (50 agents, seed 1) converges at t = 844.65 s; with \
         1e-6 it still creeps at t = 3000 s (velocities about 1e-4, H 4.5692 against 4.5688).",
        camera.name(),
        LAUNCH_POINT[0],
        LAUNCH_POINT[1],
        l.r,
    );
    // One agent per line, as in the case studies' files.
    use serde_json::to_string as json;
    let lines: Vec<String> = agents.iter().map(json).collect::<Result<_, _>>()?;
    println!("{{");
    println!("  \"description\": {},", json(&description)?);
    println!("  \"region\": {},", json(&OCTAGON)?);
    println!("  \"camera\": \"{}\",", camera.name());
    println!("  \"density\": {{\"kind\": \"uniform\"}},");
    println!("  \"simulation\": {},", json(&simulation)?);
    println!("  \"agents\": [\n    {}\n  ]", lines.join(",\n    "));
    println!("}}");
    Ok(())
}
