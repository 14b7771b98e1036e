//! Regression tests: geometry.
