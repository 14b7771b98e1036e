//! One simulation run, done as `ptzcov simulate` does it: its summary, trajectory, H(t) and
//! final scenario, as the run's files hold them.

use crate::scenario::Scenario;
use crate::{detached, failure, scenario_error};
use ptzcov::cli::job::{self, Job, ModeArg, RunOptions};
use pyo3::prelude::*;
use std::collections::HashMap;

/// Runs the scenario under the control law; `mode` is `"monotone"` or `"fixed"`, `t_final`
/// overrides the scenario's. Returns the text files of the run's folder by name
/// (`summary.json`, `trajectory.json`, `objective.csv`, `final.json`, ...).
#[pyfunction]
#[pyo3(signature = (scenario, mode = "monotone", t_final = None))]
pub fn simulate_files(
    py: Python<'_>,
    scenario: &Scenario,
    mode: &str,
    t_final: Option<f64>,
) -> PyResult<HashMap<&'static str, String>> {
    let mode = match mode {
        "monotone" => ModeArg::Monotone,
        "fixed" => ModeArg::Fixed,
        other => {
            return Err(scenario_error(
                py,
                vec![format!("mode: `{other}` is not one of `fixed`, `monotone`")],
            ));
        }
    };
    if let Some(t) = t_final.filter(|t| !(t.is_finite() && *t > 0.0)) {
        return Err(scenario_error(
            py,
            vec![format!("t_final: {t} is not a positive finite number")],
        ));
    }
    let options = RunOptions {
        mode,
        t_final,
        quiet: true,
    };
    let job = Job::new(None, scenario.inner.clone(), &options).map_err(|f| failure(py, f))?;
    let outcome = detached(py, || job::execute(&job, &indicatif::ProgressBar::hidden()))?
        .map_err(|f| failure(py, f))?;
    Ok(outcome
        .files
        .into_iter()
        .filter(|(name, _)| !name.ends_with(".svg"))
        .map(|(name, bytes)| (name, String::from_utf8_lossy(&bytes).into_owned()))
        .collect())
}
