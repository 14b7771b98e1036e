//! Regression tests: commands.
