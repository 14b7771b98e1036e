//! Shared by the tests that run the `ptzcov` binary: the shipped data, scratch directories, the
//! binary itself and the keys of its JSON objects.
// Each test crate uses some of these.
#![allow(dead_code)]

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A file of `data/`.
pub fn data(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("data")
        .join(name)
}

/// A fresh, empty directory for one test, under a directory of its own test crate.
pub fn scratch(test: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(env!("CARGO_CRATE_NAME"))
        .join(test);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

/// Runs `ptzcov` with `args`.
pub fn ptzcov(args: &[&Path]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ptzcov"))
        .args(args)
        .output()
        .expect("run ptzcov")
}

/// Runs `ptzcov` with string arguments.
pub fn run(args: &[&str]) -> Output {
    let paths: Vec<&Path> = args.iter().map(Path::new).collect();
    ptzcov(&paths)
}

/// The stdout of a command that must succeed with nothing on stderr.
pub fn success(args: &[&str]) -> String {
    let out = run(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{args:?}: {stderr}");
    assert!(stderr.is_empty(), "{stderr}");
    String::from_utf8(out.stdout).expect("UTF-8 on stdout")
}

/// Runs a command that must fail as bad input: exit code 2, nothing on stdout, `error: ` lines
/// on stderr; returns stderr.
pub fn bad_input(args: &[&str]) -> String {
    let out = run(args);
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    assert!(out.stdout.is_empty(), "{args:?}");
    let stderr = String::from_utf8(out.stderr).expect("UTF-8 on stderr");
    assert!(stderr.starts_with("error: "), "{args:?}: {stderr}");
    stderr
}

/// The keys of a JSON object, sorted.
pub fn keys(v: &Value) -> Vec<&str> {
    let mut k: Vec<&str> = v
        .as_object()
        .expect("an object")
        .keys()
        .map(String::as_str)
        .collect();
    k.sort_unstable();
    k
}

/// The names in a folder, hidden ones included, sorted.
pub fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("the folder exists")
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}
