//! Shared generators for the integration tests: the paper's region and limits, and seeded
//! random swarms in it.
#![allow(dead_code)]

use ptzcov::coverage::{Agent, AgentLimits, AgentState, CameraMode, Region, Swarm};
use std::f64::consts::PI;

/// The paper's region Ω (NOTES.md), area 5.080875.
pub fn paper_region() -> Region {
    Region::new(vec![
        [0.0, 0.0],
        [2.125, 0.0],
        [2.9325, 1.5],
        [2.975, 1.6],
        [2.9325, 1.7],
        [2.295, 2.1],
        [0.85, 2.3],
        [0.17, 1.2],
    ])
    .expect("the paper's region is valid")
}

/// The paper's limits with z ∈ [0.3, 1.8] (case study II) and uncertainty `r`.
pub fn paper_limits(r: f64) -> AgentLimits {
    let deg = PI / 180.0;
    AgentLimits {
        z_min: 0.3,
        z_max: 1.8,
        h_max: 50.0 * deg,
        delta_min: 15.0 * deg,
        delta_max: 35.0 * deg,
        r,
    }
}

pub use ptzcov::workload::Rng;

/// A random state inside the paper's limits with ground position in Ω.
pub fn random_agent(rng: &mut Rng, region: &Region) -> Agent {
    let limits = paper_limits(rng.range(0.02, 0.15));
    loop {
        let q = [rng.range(0.0, 3.0), rng.range(0.0, 2.3)];
        if region.contains(q) {
            let state = AgentState {
                x: q[0],
                y: q[1],
                z: rng.range(0.4, 1.6),
                theta: rng.range(-PI, PI),
                h: rng.range(-0.6, 0.6),
                delta: rng.range(limits.delta_min, limits.delta_max),
            };
            return Agent { state, limits };
        }
    }
}

/// `n` random agents in the paper's region.
pub fn random_swarm(seed: u64, n: usize) -> Swarm {
    let mut rng = Rng::new(seed);
    let region = paper_region();
    let agents = (0..n).map(|_| random_agent(&mut rng, &region)).collect();
    Swarm::new(region, agents, CameraMode::Ptz)
}

/// Two downward-looking agents (circles) whose guaranteed discs are `gap` apart (negative:
/// overlapping by |gap|), plus `extra` random agents.
pub fn near_tangent_swarm(seed: u64, gap: f64, extra: usize) -> Swarm {
    let mut rng = Rng::new(seed);
    let region = paper_region();
    let limits = paper_limits(0.05);
    let (z1, z2) = (rng.range(0.6, 1.2), rng.range(0.6, 1.2));
    let delta = 0.45;
    let r1 = z1 * f64::tan(delta) - limits.r;
    let r2 = z2 * f64::tan(delta) - limits.r;
    let angle = rng.range(-0.5, 0.5);
    let c1 = [1.2, 1.1];
    let d = r1 + r2 + gap;
    let c2 = [c1[0] + d * angle.cos(), c1[1] + d * angle.sin()];
    let circle = |c: [f64; 2], z: f64| Agent {
        state: AgentState {
            x: c[0],
            y: c[1],
            z,
            theta: 0.0,
            h: 0.0,
            delta,
        },
        limits,
    };
    let mut agents = vec![circle(c1, z1), circle(c2, z2)];
    agents.extend((0..extra).map(|_| random_agent(&mut rng, &region)));
    Swarm::new(region, agents, CameraMode::Ptz)
}
pub mod ellipse_clip;
