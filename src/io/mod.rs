//! Files: reading scenarios by extension (a UTF-8 byte-order mark is skipped), reading ellipse
//! lists, the data files of a simulation run, and writing outputs all or nothing ([`output`]).

pub mod ellipses;
pub mod output;
pub mod run;

pub use ellipses::parse_ellipses;
pub use output::{check_folder, write_atomic, write_folder};

use crate::kernel::Ellipse;
use crate::scenario::{Problem, Scenario, ScenarioError, ScenarioFile};
use std::fs;
use std::path::Path;

/// Reads a scenario file: `.json` as JSON, `.toml` as TOML, anything else as JSON (and, if that
/// fails, says which formats are accepted).
pub fn read_scenario(path: &Path) -> Result<ScenarioFile, ScenarioError> {
    let text = read_text(path)?;
    match path.extension().and_then(|e| e.to_str()) {
        Some("json") => ScenarioFile::from_json(&text),
        Some("toml") => ScenarioFile::from_toml(&text),
        _ => ScenarioFile::from_json(&text).map_err(|mut e| {
            let message = "not read as JSON; scenario files are JSON (.json) or TOML (.toml)";
            e.problems
                .push(Problem::new(path.display().to_string(), message));
            e
        }),
    }
}

/// Reads an ellipse list ([`ellipses`]); problems name the file and the line.
pub fn read_ellipses(path: &Path) -> Result<Vec<Ellipse>, Vec<Problem>> {
    let text = read_text(path).map_err(|p| vec![p])?;
    parse_ellipses(&text, &path.display().to_string())
}

/// The text of a file without a leading UTF-8 byte-order mark, or a problem naming it.
fn read_text(path: &Path) -> Result<String, Problem> {
    let text = fs::read_to_string(path)
        .map_err(|e| Problem::new(path.display().to_string(), format!("cannot read: {e}")))?;
    Ok(match text.strip_prefix('\u{feff}') {
        Some(rest) => rest.to_string(),
        None => text,
    })
}

/// Reads and validates a scenario file.
pub fn load_scenario(path: &Path) -> Result<Scenario, ScenarioError> {
    read_scenario(path)?.validate()
}
