//! Named regression tests: one per defect found (most from `../shared/cases/`), each named for
//! what it shows. One module per area of the crate.

#[path = "../common/mod.rs"]
mod common;

mod commands;
mod geometry;
mod kernel;
mod numerics;
