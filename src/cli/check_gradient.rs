//! `ptzcov check-gradient`: the analytic gradient of H against finite differences of the exact H,
//! as an aligned table or as JSON.

use super::{EXIT_CHECK_FAILED, Failure};
use crate::coverage::check::{ComponentCheck, check_gradient};
use clap::Args;
use serde::Serialize;
use std::fmt::Write;
use std::path::PathBuf;

/// Arguments of `ptzcov check-gradient`.
#[derive(Debug, Args)]
pub struct CheckGradientArgs {
    /// Scenario file (.json or .toml).
    pub scenario: PathBuf,
    /// Print the report as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// A component passes if its relative error is at most this (positive, finite)...
    #[arg(long, value_name = "TOL", default_value_t = 1e-6, value_parser = super::positive_finite)]
    pub rel_tol: f64,
    /// ...or its absolute error is at most this (positive, finite).
    #[arg(long, value_name = "TOL", default_value_t = 1e-9, value_parser = super::positive_finite)]
    pub abs_tol: f64,
}

/// The report of `check-gradient`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CheckReport {
    /// Every state of every agent, agent by agent in state order.
    pub components: Vec<ComponentCheck>,
    /// The largest relative error among the derivatives (right ones and, at kinks, left ones)
    /// larger than `abs_tol` analytically or numerically; 0 if there are none. A derivative that
    /// vanishes has a relative error near 1 between, say, 1e-17 and 0, which says nothing.
    pub max_relative_error: f64,
    /// How many components fail the tolerance.
    pub failures: usize,
    /// The relative tolerance.
    pub rel_tol: f64,
    /// The absolute tolerance.
    pub abs_tol: f64,
}

/// |a − n| / max(|a|, |n|), 0 when both vanish: the relative error of [`ComponentCheck`].
fn relative(a: f64, n: f64) -> f64 {
    let scale = a.abs().max(n.abs());
    if scale == 0.0 {
        0.0
    } else {
        (a - n).abs() / scale
    }
}

impl CheckReport {
    /// The report of `components`, checked with these tolerances.
    pub fn new(components: Vec<ComponentCheck>, rel_tol: f64, abs_tol: f64) -> Self {
        let max_relative_error = components
            .iter()
            .flat_map(|c| std::iter::once([c.analytic, c.numeric]).chain(c.left))
            .filter(|[a, n]| a.abs().max(n.abs()) > abs_tol)
            .map(|[a, n]| relative(a, n))
            .fold(0.0, f64::max);
        CheckReport {
            failures: components.iter().filter(|c| !c.ok).count(),
            components,
            max_relative_error,
            rel_tol,
            abs_tol,
        }
    }

    /// The aligned table: one row per component, a second row for the left derivative where H
    /// has a kink, and a closing line with the totals.
    pub fn table(&self) -> String {
        let mut out = format!(
            "{:>5}  {:<13}  {:>16}  {:>16}  {:>7}  {:>9}  {:>9}\n",
            "agent", "state", "analytic", "numeric", "step", "rel. err", "abs. err"
        );
        let mut row = |agent: usize, state: &str, a: f64, n: f64, step: &str, ok: bool| {
            let _ = writeln!(
                out,
                "{agent:>5}  {state:<13}  {a:>16.9e}  {n:>16.9e}  {step:>7}  {:>9.2e}  {:>9.2e}{}",
                relative(a, n),
                (a - n).abs(),
                if ok { "" } else { "  FAIL" }
            );
        };
        for c in &self.components {
            let step = format!("{:.0e}", c.step);
            match c.left {
                None => row(c.agent, c.state, c.analytic, c.numeric, &step, c.ok),
                Some([a, n]) => {
                    let (right, left) = (
                        format!("{} (right)", c.state),
                        format!("{} (left)", c.state),
                    );
                    row(c.agent, &right, c.analytic, c.numeric, &step, c.ok);
                    row(c.agent, &left, a, n, &step, c.ok);
                }
            }
        }
        let _ = writeln!(
            out,
            "{} components, {} outside the tolerance (relative {:e}, absolute {:e}); largest \
             relative error of a derivative beyond the absolute tolerance {:.2e}",
            self.components.len(),
            self.failures,
            self.rel_tol,
            self.abs_tol,
            self.max_relative_error
        );
        out
    }
}

/// Runs `check-gradient`: prints the report, then fails with exit code 1 if a component is
/// outside the tolerance.
pub fn run(args: &CheckGradientArgs) -> Result<(), Failure> {
    let scenario = super::load(&args.scenario)?;
    let checks = check_gradient(&scenario.swarm, args.rel_tol, args.abs_tol);
    let report = CheckReport::new(checks, args.rel_tol, args.abs_tol);
    let text = if args.json {
        super::to_json(&report)?
    } else {
        report.table()
    };
    super::print(&text)?;
    if report.failures == 0 {
        return Ok(());
    }
    Err(Failure {
        code: EXIT_CHECK_FAILED,
        messages: vec![format!(
            "{} of {} components are outside the tolerance: relative error > {:e} and absolute \
             error > {:e}",
            report.failures,
            report.components.len(),
            args.rel_tol,
            args.abs_tol
        )],
    })
}
