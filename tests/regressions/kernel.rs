//! Regression tests: kernel.
