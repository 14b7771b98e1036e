//! Scenario parsing, validation and `eval`: never a panic; a scenario that validates gives a
//! report with every number finite, areas ≥ 0 and adding up to |Ω| (`check_report`).
//! The input is either scenario text (JSON or TOML) or numbers that build a scenario around a
//! regular polygon, most of them within the limits they are checked against.
#![no_main]

mod common;

use arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use ptzcov::cli::eval::{check_report, report_json};
use ptzcov::coverage::{AgentLimits, AgentState, CameraMode};
use ptzcov::scenario::{AgentSpec, DensitySpec, ScenarioFile};
use ptzcov::{Kernel, Partition};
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

fn structured(u: &mut Unstructured) -> Result<ScenarioFile> {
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
        agents.iter_mut().for_each(|a| a.h = 0.0);
        CameraMode::Downward
    } else {
        CameraMode::Ptz
    };
    Ok(ScenarioFile {
        description: None,
        region,
        camera,
        density: Default::default(),
        simulation: Default::default(),
        agents,
    })
}

fn scenario(data: &[u8]) -> Option<ScenarioFile> {
    let (&mode, rest) = data.split_first()?;
    match mode % 4 {
        0 => ScenarioFile::from_json(std::str::from_utf8(rest).ok()?).ok(),
        1 => ScenarioFile::from_toml(std::str::from_utf8(rest).ok()?).ok(),
        _ => structured(&mut Unstructured::new(rest)).ok(),
    }
}

fuzz_target!(|data: &[u8]| {
    let Some(file) = scenario(data) else { return };
    // Cost is not what this target is about: big swarms and Gaussian densities are for the
    // benchmarks and the density tests.
    if file.agents.len() > 12 || file.density != DensitySpec::Uniform {
        return;
    }
    let Ok(scenario) = file.validate() else {
        return;
    };
    let text = report_json(&scenario).unwrap_or_else(|e| panic!("validated but {:?}", e.messages));
    if let Err(e) = check_report(&text) {
        panic!("{e}\n{}", file.to_json().unwrap_or_default());
    }
    let kernel = Kernel::new();
    let p = Partition::new(&scenario.swarm, &kernel);
    if let Err(e) = p.check(&kernel) {
        panic!(
            "Partition::check: {e}\n{}",
            file.to_json().unwrap_or_default()
        );
    }
});
