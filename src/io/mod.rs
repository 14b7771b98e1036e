//! Files: reading scenarios by extension, reading ellipse lists, the data files of a simulation
//! run, and writing outputs atomically so that a failed run never leaves a partial file behind.

pub mod ellipses;
pub mod run;

pub use ellipses::parse_ellipses;

use crate::kernel::Ellipse;
use crate::scenario::{Problem, Scenario, ScenarioError, ScenarioFile};
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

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

/// The text of a file, or a problem naming it.
fn read_text(path: &Path) -> Result<String, Problem> {
    fs::read_to_string(path)
        .map_err(|e| Problem::new(path.display().to_string(), format!("cannot read: {e}")))
}

/// Reads and validates a scenario file.
pub fn load_scenario(path: &Path) -> Result<Scenario, ScenarioError> {
    read_scenario(path)?.validate()
}

/// Writes `bytes` to `path` atomically: to a temporary file in the same directory, flushed to
/// disk, then renamed over `path`. On failure nothing is left at `path` or beside it.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let tmp = temp_path(path)?;
    let written = fs::File::create(&tmp).and_then(|mut f| {
        f.write_all(bytes)?;
        f.sync_all()
    });
    let result = written.and_then(|()| fs::rename(&tmp, path));
    if result.is_err() {
        // The temporary file may not exist (create failed); either way, nothing is left.
        let _ = fs::remove_file(&tmp);
    }
    result
}

/// `.<name>.<pid>.<n>.tmp` beside `path`: unique per process and call.
fn temp_path(path: &Path) -> std::io::Result<PathBuf> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let name = path.file_name().ok_or_else(|| {
        std::io::Error::new(std::io::ErrorKind::InvalidInput, "the path names no file")
    })?;
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let tmp = format!(".{}.{}.{n}.tmp", name.to_string_lossy(), std::process::id());
    Ok(path.with_file_name(tmp))
}
