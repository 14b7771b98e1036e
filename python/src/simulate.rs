//! One simulation run, done as `ptzcov simulate` does it: its summary, trajectory, H(t) and
//! final scenario, as the run's files hold them.

use crate::scenario::Scenario;
use crate::{detached, failure, positive_finite, scenario_error};
use ptzcov::cli::job::{self, Job, ModeArg, Record, RunOptions};
use pyo3::prelude::*;
use std::collections::HashMap;

/// Runs the scenario under the control law as `ptzcov simulate` with the same options:
/// `mode` is `"flow"`, `"monotone"` or `"fixed"`; `t_final` overrides the scenario's; `rtol`,
/// `atol` and `output_dt` are flow mode's; `record_steps` adds `steps.csv`. Returns the text
/// files of the run's folder by name (`summary.json`, `trajectory.json`, `objective.csv`,
/// `final.json`, ...).
#[pyfunction]
#[pyo3(signature = (scenario, mode = "flow", t_final = None, rtol = None, atol = None,
                    output_dt = None, record_steps = false))]
#[allow(clippy::too_many_arguments)] // the CLI's options, one keyword argument each
pub fn simulate_files(
    py: Python<'_>,
    scenario: &Scenario,
    mode: &str,
    t_final: Option<f64>,
    rtol: Option<f64>,
    atol: Option<f64>,
    output_dt: Option<f64>,
    record_steps: bool,
) -> PyResult<HashMap<&'static str, String>> {
    let mode = match mode {
        "flow" => ModeArg::Flow,
        "monotone" => ModeArg::Monotone,
        "fixed" => ModeArg::Fixed,
        other => {
            return Err(scenario_error(
                py,
                vec![format!(
                    "mode: `{other}` is not one of `flow`, `fixed`, `monotone`"
                )],
            ));
        }
    };
    positive_finite(
        py,
        &[
            ("t_final", t_final),
            ("rtol", rtol),
            ("atol", atol),
            ("output_dt", output_dt),
        ],
    )?;
    let options = RunOptions {
        mode,
        t_final,
        rtol,
        atol,
        output_dt,
        law: None,
        record: record_steps.then_some(Record::Steps),
        quiet: true,
        certify: false,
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
