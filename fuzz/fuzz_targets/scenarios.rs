//! Shared by the scenario targets: a scenario built from fuzz bytes around a regular polygon,
//! most of its numbers within the limits they are checked against.
#![allow(dead_code)] // each target uses part of it

use super::common;
use arbitrary::{Result, Unstructured};
use ptzcov::coverage::{AgentLimits, AgentState, CameraMode};
use ptzcov::scenario::{AgentSpec, ScenarioFile};
use std::f64::consts::PI;

/// A value between `lo` and `hi`, or now and then any double.
fn within(u: &mut Unstructured, lo: f64, hi: f64) -> Result<f64> {
    if u.ratio(1u8, 16)? {
        return common::double(u);
    }
    between(u, lo, hi)
}

/// A value between `lo` and `hi`.
fn between(u: &mut Unstructured, lo: f64, hi: f64) -> Result<f64> {
    let t = f64::from(u.int_in_range(0u32..=1_000_000)?) / 1e6;
    Ok(lo + t * (hi - lo))
}

fn agent(u: &mut Unstructured, centre: [f64; 2], radius: f64) -> Result<AgentSpec> {
    let z_min = within(u, 0.1, 1.0)?;
    let z_max = z_min + within(u, 0.0, 3.0)?;
    let delta_min = within(u, 0.05, 0.6)?;
    let delta_max = delta_min + within(u, 0.0, 0.6)?;
    let h_max = within(u, 0.01, (PI / 2.0 - delta_max).max(0.02))?;
    let (angle, dist) = (within(u, -PI, PI)?, within(u, 0.0, 0.7 * radius)?);
    let state = AgentState {
        x: centre[0] + dist * angle.cos(),
        y: centre[1] + dist * angle.sin(),
        z: within(u, z_min, z_max)?,
        theta: within(u, -PI, PI)?,
        h: within(u, -h_max, h_max)? * 0.999,
        delta: within(u, delta_min, delta_max)?,
    };
    let limits = AgentLimits {
        z_min,
        z_max,
        h_max,
        delta_min,
        delta_max,
        r: within(u, 0.0, 0.3)?,
    };
    Ok(AgentSpec { state, limits })
}

pub fn structured(u: &mut Unstructured) -> Result<ScenarioFile> {
    let sides = u.int_in_range(3u8..=8)?;
    // Ω of size 1 to 8 within 10⁷ of the origin: the model is evaluated in a frame at Ω's first
    // vertex, so areas keep their digits far from the origin (issue 10 §1).
    let centre = [between(u, -1e7, 1e7)?, between(u, -1e7, 1e7)?];
    let radius = between(u, 0.5, 4.0)?;
    let turn = within(u, 0.0, PI)?;
    let region = (0..sides)
        .map(|k| {
            let a = turn + 2.0 * PI * f64::from(k) / f64::from(sides);
            [centre[0] + radius * a.cos(), centre[1] + radius * a.sin()]
        })
        .collect();
    let n = u.int_in_range(0u8..=6)?;
    let mut agents = Vec::new();
    for _ in 0..n {
        agents.push(agent(u, centre, radius)?);
    }
    if n > 0 && u.ratio(1u8, 8)? {
        agents.push(agents[0]); // an exact duplicate
    }
    let camera = if u.ratio(1u8, 4)? {
        agents.iter_mut().for_each(|a| a.state.h = 0.0);
        CameraMode::Downward
    } else {
        CameraMode::Ptz
    };
    Ok(ScenarioFile {
        description: None,
        region,
        camera,
        model: Default::default(),
        density: Default::default(),
        simulation: Default::default(),
        agents,
    })
}
