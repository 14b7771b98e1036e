//! `ptzcov._native`: the Python bindings' compiled core, a thin layer over the ptzcov crate.
//! Each call goes through the same library code as the command line and hands back the JSON
//! the command line prints (parsed into numpy arrays by the pure-Python package `ptzcov`), so
//! the values and the error messages are the CLI's. Long calls release the GIL; a panic,
//! should one happen, is turned into a `RuntimeError` at this boundary.

mod arrangement;
mod evaluate;
mod scenario;
mod simulate;

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use std::panic::{AssertUnwindSafe, catch_unwind};

pyo3::create_exception!(
    ptzcov,
    ScenarioError,
    PyValueError,
    "A scenario, an option or an ellipse list is invalid. The message has one line per problem, \
     as the command line prints them (without `error: `); `problems` lists them."
);

/// A `ScenarioError` listing `problems`, one line each.
pub(crate) fn scenario_error(py: Python<'_>, problems: Vec<String>) -> PyErr {
    let err = ScenarioError::new_err(problems.join("\n"));
    // Setting an attribute on a fresh exception instance cannot fail short of memory.
    let _ = err.value(py).setattr("problems", problems);
    err
}

/// Refuses, with one line each, the options given that are not positive finite numbers (the
/// CLI's clap check of tolerances and times).
pub(crate) fn positive_finite(py: Python<'_>, options: &[(&str, Option<f64>)]) -> PyResult<()> {
    let bad: Vec<String> = options
        .iter()
        .filter_map(|&(name, v)| {
            v.filter(|v| !(v.is_finite() && *v > 0.0))
                .map(|v| (name, v))
        })
        .map(|(name, v)| format!("{name}: {v} is not a positive finite number"))
        .collect();
    if bad.is_empty() {
        Ok(())
    } else {
        Err(scenario_error(py, bad))
    }
}

/// Runs `f` with the GIL released, turning a panic into a `RuntimeError`.
pub(crate) fn detached<T: Send>(py: Python<'_>, f: impl FnOnce() -> T + Send) -> PyResult<T> {
    py.allow_threads(|| catch_unwind(AssertUnwindSafe(f)))
        .map_err(|panic| {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            PyRuntimeError::new_err(format!(
                "ptzcov failed internally (please report it, with the scenario): {what}"
            ))
        })
}

/// A failed command as a Python error: bad input is a `ScenarioError`, anything else a
/// `RuntimeError`, both with the CLI's messages.
pub(crate) fn failure(py: Python<'_>, f: ptzcov::cli::Failure) -> PyErr {
    if f.code == ptzcov::cli::EXIT_BAD_INPUT {
        scenario_error(py, f.messages)
    } else {
        PyRuntimeError::new_err(f.messages.join("\n"))
    }
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("ScenarioError", m.py().get_type::<ScenarioError>())?;
    m.add_class::<scenario::Scenario>()?;
    m.add_function(wrap_pyfunction!(scenario::load_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(scenario::scenario_from_json, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate::eval_json, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate::boundaries_json, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate::check_gradient_json, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate_files, m)?)?;
    m.add_function(wrap_pyfunction!(arrangement::arrangement_json, m)?)?;
    Ok(())
}
