//! Evaluation at the scenario's states (`eval --json`), the regions' boundaries as exact arcs,
//! and the gradient check (`check-gradient --json`).

use crate::scenario::Scenario;
use crate::{detached, failure, positive_finite};
use ptzcov::cli::check_gradient::CheckReport;
use ptzcov::coverage::Partition;
use ptzcov::coverage::check::check_gradient;
use ptzcov::kernel::Kernel;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;

/// The JSON `ptzcov eval --json` prints for the scenario.
#[pyfunction]
pub fn eval_json(py: Python<'_>, scenario: &Scenario) -> PyResult<String> {
    detached(py, || ptzcov::cli::eval::report_json(&scenario.inner))?.map_err(|f| failure(py, f))
}

/// Every cell's and common region's boundary loops as exact arc records, as JSON.
#[pyfunction]
pub fn boundaries_json(py: Python<'_>, scenario: &Scenario) -> PyResult<String> {
    let b = detached(py, || {
        let kernel = Kernel::new();
        let p = Partition::new(&scenario.inner.swarm, &kernel);
        ptzcov::plot::arcs::boundaries(&p, &p.loops(&kernel))
    })?;
    serde_json::to_string(&b).map_err(|e| PyRuntimeError::new_err(e.to_string()))
}

/// The JSON `ptzcov check-gradient --json` prints for the scenario and tolerances.
#[pyfunction]
#[pyo3(signature = (scenario, rel_tol = 1e-6, abs_tol = 1e-9))]
pub fn check_gradient_json(
    py: Python<'_>,
    scenario: &Scenario,
    rel_tol: f64,
    abs_tol: f64,
) -> PyResult<String> {
    positive_finite(
        py,
        &[("rel_tol", Some(rel_tol)), ("abs_tol", Some(abs_tol))],
    )?;
    let report = detached(py, || {
        let checks = check_gradient(&scenario.inner.swarm, rel_tol, abs_tol);
        CheckReport::new(checks, rel_tol, abs_tol, ptzcov::coverage::Law::Exact)
    })?;
    serde_json::to_string(&report).map_err(|e| PyRuntimeError::new_err(e.to_string()))
}
