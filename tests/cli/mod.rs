//! Shared by the tests that run the `ptzcov` binary: the shipped data, scratch directories and
//! the binary itself.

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
