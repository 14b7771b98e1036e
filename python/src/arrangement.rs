//! The arrangement of a list of full ellipses, as `ptzcov arrangement` builds and reports it.

use crate::{detached, scenario_error};
use ptzcov::arrangement::Arrangement;
use ptzcov::cli::arrangement::{ArrangementReport, ArrangementSize};
use ptzcov::kernel::Kernel;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use std::fmt::Write;
use std::time::Instant;

/// The JSON `ptzcov arrangement` prints for the ellipses `(cx, cy, a, b, theta)`. The rows are
/// read as the lines of an ellipse list (each number in its shortest round-trip form), so a bad
/// row gets the CLI's message, `ellipses:ROW: …` with ROW counted from 1.
#[pyfunction]
pub fn arrangement_json(py: Python<'_>, ellipses: Vec<[f64; 5]>) -> PyResult<String> {
    let mut text = String::new();
    for row in &ellipses {
        let line: Vec<String> = row.iter().map(f64::to_string).collect();
        let _ = writeln!(text, "{}", line.join(" "));
    }
    let list = ptzcov::io::parse_ellipses(&text, "ellipses")
        .map_err(|ps| scenario_error(py, ps.iter().map(ToString::to_string).collect()))?;
    let report = detached(py, || {
        let input: Vec<_> = list.into_iter().zip(0..).collect();
        let kernel = Kernel::new();
        let start = Instant::now();
        let arr = Arrangement::build(&kernel, &input, None);
        ArrangementReport {
            size: ArrangementSize::of(&arr),
            seconds: start.elapsed().as_secs_f64(),
        }
    })?;
    serde_json::to_string(&report).map_err(|e| PyRuntimeError::new_err(e.to_string()))
}
