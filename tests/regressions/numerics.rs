//! Regression tests: numerics.
