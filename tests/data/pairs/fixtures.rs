//! The degenerate ellipse pairs of `tests/data/pairs/*.txt`, shared by tests/kernel.rs and
//! benches/kernel.rs (each includes this file with `#[path]`); the reader is the library's
//! (`ptzcov::benchmark::fixtures`, which `ptzcov bench` uses too). The pairs the kernel_pair
//! fuzz target reported are in `tests/data/pairs/fuzz/*.txt`, in the same format.
#![allow(dead_code)]

pub use ptzcov::benchmark::fixtures::PairFixture;

/// Every fixture, by name.
pub fn all() -> Vec<PairFixture> {
    let dir = ptzcov::benchmark::fixtures::dir();
    ptzcov::benchmark::fixtures::all_in(&dir).expect("the shipped fixtures")
}

/// The fuzz pairs (tests/data/pairs/fuzz/*.txt), by name.
pub fn fuzz() -> Vec<PairFixture> {
    let dir = ptzcov::benchmark::fixtures::dir().join("fuzz");
    ptzcov::benchmark::fixtures::all_in(&dir).expect("the shipped fuzz pairs")
}

/// The fixture `name` (`fuzz/…` for a fuzz pair).
pub fn named(name: &str) -> PairFixture {
    let path = ptzcov::benchmark::fixtures::dir().join(format!("{name}.txt"));
    ptzcov::benchmark::fixtures::read(&path).expect("a shipped fixture")
}
