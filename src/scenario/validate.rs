//! Validation: every problem of a [`ScenarioFile`], one message each, then the [`Scenario`].
//!
//! A field is compared with its limits only when the limits themselves are finite and consistent,
//! so one mistake gives one message; the supported ranges ([`super::ranges`]) are checked once
//! every field is valid on its own.

use super::SimulationSettings;
use super::{AgentSpec, DensitySpec, Problem, ScenarioError, ScenarioFile};
use crate::coverage::Uniform;
use crate::coverage::{Agent, CameraMode, Density, GaussianBump, GaussianMixture, Region, Swarm};
use std::f64::consts::FRAC_PI_2;
use std::sync::Arc;

/// A validated scenario: the swarm it describes, the simulator settings, and the file it came
/// from (to write back, e.g. with final states).
#[derive(Debug, Clone)]
pub struct Scenario {
    /// Ω, the agents, the camera mode, the paper's quality and the density.
    pub swarm: Swarm,
    /// Time step, horizon, gains and tolerance.
    pub simulation: SimulationSettings,
    /// The file as parsed.
    pub file: ScenarioFile,
}

/// The problems found so far.
struct Problems(Vec<Problem>);

impl Problems {
    fn push(&mut self, field: impl Into<String>, message: impl Into<String>) {
        self.0.push(Problem::new(field, message));
    }

    /// Reports "`field`: must `rule` (got `v`)" unless `ok`; says whether `v` is finite and
    /// `ok`. Non-finite values are reported once, elsewhere.
    fn rule(&mut self, field: &str, v: f64, ok: bool, rule: &str) -> bool {
        if !v.is_finite() {
            return false;
        }
        if !ok {
            self.push(field, format!("must {rule} (got {v})"));
        }
        ok
    }

    fn positive(&mut self, field: &str, v: f64) -> bool {
        self.rule(field, v, v > 0.0, "be > 0")
    }

    fn non_negative(&mut self, field: &str, v: f64) -> bool {
        self.rule(field, v, v >= 0.0, "be ≥ 0")
    }
}

impl ScenarioFile {
    /// Checks every field and builds the [`Scenario`]; on failure, every problem found, one
    /// message each: non-finite numbers first, then region, density, simulation and agents.
    ///
    /// ```
    /// use ptzcov::scenario::ScenarioFile;
    /// let text = r#"{"region": [[0, 0], [1, 0], [2, 0]], "agents": []}"#;
    /// let err = ScenarioFile::from_json(text).unwrap().validate().unwrap_err();
    /// assert_eq!(err.to_string(), "region: all vertices are collinear");
    /// ```
    pub fn validate(&self) -> Result<Scenario, ScenarioError> {
        let mut problems = Problems(self.non_finite());
        let region = self.region(&mut problems);
        let density = density(&self.density, &mut problems);
        simulation(&self.simulation, &mut problems);
        for (i, a) in self.agents.iter().enumerate() {
            agent(i, a, self.camera, region.as_ref(), &mut problems);
        }
        // The supported ranges, once every field is valid on its own (so they add no cascade).
        if let (Some(region), true) = (&region, problems.0.is_empty()) {
            problems.0.extend(super::ranges::model(self, region));
        }
        match region {
            Some(region) if problems.0.is_empty() => {
                let agents = self.agents.iter().map(|a| Agent {
                    state: a.state(),
                    limits: a.limits(),
                });
                let mut swarm = Swarm::new(region, agents.collect(), self.camera);
                swarm.model = self.model;
                swarm.density = density;
                Ok(Scenario {
                    swarm,
                    simulation: self.simulation,
                    file: self.clone(),
                })
            }
            _ => Err(ScenarioError {
                problems: problems.0,
            }),
        }
    }

    /// Ω, unless a vertex is non-finite (reported already), beyond the supported range, or the
    /// polygon is invalid.
    fn region(&self, problems: &mut Problems) -> Option<Region> {
        if self.region.iter().flatten().any(|v| !v.is_finite()) {
            return None;
        }
        let beyond = super::ranges::region_coordinates(self);
        if !beyond.is_empty() {
            problems.0.extend(beyond);
            return None;
        }
        Region::new(self.region.clone())
            .map_err(|e| problems.push("region", e.to_string()))
            .ok()
    }
}

/// φ as the file describes it; meaningful only if no problem was reported.
fn density(d: &DensitySpec, problems: &mut Problems) -> Arc<dyn Density> {
    match d {
        DensitySpec::Uniform => Arc::new(Uniform),
        DensitySpec::GaussianMixture(g) => {
            let base = g.base.unwrap_or(0.0);
            problems.non_negative("density.base", base);
            for (k, c) in g.components.iter().enumerate() {
                let p = format!("density.components[{k}]");
                problems.non_negative(&format!("{p}.weight"), c.weight);
                problems.positive(&format!("{p}.sigma[0]"), c.sigma[0]);
                problems.positive(&format!("{p}.sigma[1]"), c.sigma[1]);
            }
            let bumps = g.components.iter().map(|c| GaussianBump {
                weight: c.weight,
                mean: c.mean,
                sigma: c.sigma,
            });
            let mixture = GaussianMixture {
                base,
                bumps: bumps.collect(),
            };
            for (field, message) in mixture.problems() {
                problems.push(format!("density.{field}"), message);
            }
            Arc::new(mixture)
        }
    }
}

fn simulation(s: &SimulationSettings, problems: &mut Problems) {
    let dt_ok = problems.positive("simulation.dt", s.dt);
    if problems.non_negative("simulation.t_final", s.t_final) && dt_ok {
        if let Err(e) = crate::sim::check_time_step(s.dt, s.t_final) {
            problems.push("simulation.dt", e);
        }
    }
    let g = &s.gains;
    for (name, v) in [
        ("q", g.q),
        ("z", g.z),
        ("theta", g.theta),
        ("h", g.h),
        ("delta", g.delta),
    ] {
        problems.non_negative(&format!("simulation.gains.{name}"), v);
    }
    problems.non_negative("simulation.tolerance", s.tolerance);
}

/// Limits first; then the state against the limits that are consistent; then q ∈ Ω.
fn agent(i: usize, a: &AgentSpec, camera: CameraMode, region: Option<&Region>, p: &mut Problems) {
    let f = |name: &str| format!("agents[{i}].{name}");
    let z_ok = ordered(p, &f, "z", a.limits.z_min, a.limits.z_max);
    let delta_ordered = ordered(p, &f, "delta", a.limits.delta_min, a.limits.delta_max);
    let acute = a.limits.delta_max < FRAC_PI_2;
    let delta_max_acute = p.rule(
        &f("delta_max"),
        a.limits.delta_max,
        acute,
        "be < π/2 = 1.5708",
    );
    let delta_ok = delta_ordered && delta_max_acute;
    let h_ok = if delta_max_acute && a.limits.delta_max > 0.0 {
        let bound = FRAC_PI_2 - a.limits.delta_max;
        let rule = format!("0 < h_max ≤ π/2 − delta_max = {bound:.4}");
        p.rule(
            &f("h_max"),
            a.limits.h_max,
            a.limits.h_max > 0.0 && a.limits.h_max <= bound,
            &format!("satisfy {rule}"),
        )
    } else {
        p.positive(&f("h_max"), a.limits.h_max)
    };
    p.non_negative(&f("r"), a.limits.r);

    let outside = |v: f64, lo: f64, hi: f64| format!("{v} is outside its limits [{lo}, {hi}]");
    if z_ok && a.state.z.is_finite() && !(a.limits.z_min..=a.limits.z_max).contains(&a.state.z) {
        p.push(f("z"), outside(a.state.z, a.limits.z_min, a.limits.z_max));
    }
    // The camera's own rules first; a field they flag is not compared with its limits too.
    let own = camera.camera().state_problems(&a.state(), &a.limits());
    let flagged = |name: &str| own.iter().any(|(field, _)| *field == name);
    let (h_flagged, delta_flagged) = (flagged("h"), flagged("delta"));
    for (name, message) in own {
        p.push(f(name), message);
    }
    if !h_flagged && h_ok && a.state.h.is_finite() && a.state.h.abs() >= a.limits.h_max {
        p.push(
            f("h"),
            format!(
                "{} is outside its limits ({}, {})",
                a.state.h, -a.limits.h_max, a.limits.h_max
            ),
        );
    }
    if !delta_flagged
        && delta_ok
        && a.state.delta.is_finite()
        && !(a.limits.delta_min..=a.limits.delta_max).contains(&a.state.delta)
    {
        p.push(
            f("delta"),
            outside(a.state.delta, a.limits.delta_min, a.limits.delta_max),
        );
    }
    if let Some(region) = region {
        if a.state.x.is_finite()
            && a.state.y.is_finite()
            && !region.contains([a.state.x, a.state.y])
        {
            let message = format!(
                "ground position ({}, {}) lies outside the region",
                a.state.x, a.state.y
            );
            p.push(format!("agents[{i}]"), message);
        }
    }
}

/// Checks 0 < `{name}_min` = lo ≤ `{name}_max` = hi; says whether both are finite and consistent.
fn ordered(p: &mut Problems, f: &dyn Fn(&str) -> String, name: &str, lo: f64, hi: f64) -> bool {
    let (lo_name, hi_name) = (format!("{name}_min"), format!("{name}_max"));
    p.positive(&f(&lo_name), lo)
        && p.rule(
            &f(&hi_name),
            hi,
            hi >= lo,
            &format!("be ≥ {lo_name} = {lo}"),
        )
}
