//! Scenarios: loaded from a file or from JSON text (a dict, through `json.dumps`), validated by
//! the library's validator, written back as the JSON the file would hold.

use crate::{detached, scenario_error};
use ptzcov::scenario::{Problem, Scenario as Validated, ScenarioError, ScenarioFile};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyList, PyTuple};
use std::path::PathBuf;

/// A validated scenario: Ω, the agents with their states and limits, the camera mode, quality,
/// density and simulation settings.
#[pyclass(module = "ptzcov", frozen)]
pub struct Scenario {
    pub(crate) inner: Validated,
}

/// Every problem of `e`, as the CLI prints them.
fn problems(py: Python<'_>, e: ScenarioError) -> PyErr {
    scenario_error(py, e.problems.iter().map(ToString::to_string).collect())
}

/// Every non-finite float in `v` (dicts and lists walked in order) as the validator words it,
/// with its field path in the validator's notation (`agents[1].x`).
fn non_finite(v: &Bound<'_, PyAny>, path: String, out: &mut Vec<Problem>) {
    if let Ok(d) = v.downcast::<PyDict>() {
        for (k, v) in d.iter() {
            let key = k.str().map_or_else(|_| "?".to_string(), |k| k.to_string());
            let field = if path.is_empty() {
                key
            } else {
                format!("{path}.{key}")
            };
            non_finite(&v, field, out);
        }
    } else if let Ok(l) = v.downcast::<PyList>() {
        for (i, v) in l.iter().enumerate() {
            non_finite(&v, format!("{path}[{i}]"), out);
        }
    } else if let Ok(x) = v.downcast::<PyFloat>().map(|f| f.value()) {
        if !x.is_finite() {
            out.push(Problem::new(path, format!("not a finite number ({x})")));
        }
    }
}

/// Reads and validates a scenario file (.json or .toml).
#[pyfunction]
pub fn load_scenario(py: Python<'_>, path: PathBuf) -> PyResult<Scenario> {
    let inner = detached(py, || ptzcov::io::load_scenario(&path))?.map_err(|e| problems(py, e))?;
    Ok(Scenario { inner })
}

/// Parses and validates a scenario from the JSON text of a scenario file.
#[pyfunction]
pub fn scenario_from_json(py: Python<'_>, text: &str) -> PyResult<Scenario> {
    let inner = detached(py, || {
        ScenarioFile::from_json(text).and_then(|f| f.validate())
    })?
    .map_err(|e| problems(py, e))?;
    Ok(Scenario { inner })
}

#[pymethods]
impl Scenario {
    /// Reads and validates a scenario file (.json or .toml); raises `ScenarioError` listing
    /// every problem.
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<Scenario> {
        load_scenario(py, path)
    }

    /// Validates a scenario given as a dict shaped like a scenario file (through its JSON, so
    /// the checks and messages are the file's); raises `ScenarioError` listing every problem.
    #[staticmethod]
    fn from_dict(py: Python<'_>, d: &Bound<'_, PyAny>) -> PyResult<Scenario> {
        // JSON has no NaN or infinity: name the field here rather than report a column of
        // text the user never wrote.
        let mut bad = Vec::new();
        non_finite(d, String::new(), &mut bad);
        if !bad.is_empty() {
            return Err(problems(py, ScenarioError { problems: bad }));
        }
        let text: String = py.import("json")?.call_method1("dumps", (d,))?.extract()?;
        scenario_from_json(py, &text)
    }

    /// Validates a scenario from the JSON text of a scenario file.
    #[staticmethod]
    fn from_json(py: Python<'_>, text: &str) -> PyResult<Scenario> {
        scenario_from_json(py, text)
    }

    /// The scenario as a dict shaped like its file (what `from_dict` takes back).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        py.import("json")?
            .call_method1("loads", (self.to_json(py)?,))
    }

    /// The scenario as the JSON text of its file.
    pub(crate) fn to_json(&self, py: Python<'_>) -> PyResult<String> {
        self.inner.file.to_json().map_err(|e| problems(py, e))
    }

    /// How many agents.
    #[getter]
    fn n_agents(&self) -> usize {
        self.inner.swarm.agents.len()
    }

    /// Pickling (for process pools and Dask): rebuilt from its JSON.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let rebuild = py.import("ptzcov._native")?.getattr("scenario_from_json")?;
        (rebuild, (self.to_json(py)?,)).into_pyobject(py)
    }

    fn __repr__(&self) -> String {
        format!(
            "<ptzcov.Scenario: {} agents, {} cameras>",
            self.inner.swarm.agents.len(),
            self.inner.swarm.camera.name()
        )
    }
}
