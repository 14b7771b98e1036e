//! `ptzcov check-gradient`: the analytic gradient of H against finite differences of the exact H,
//! as an aligned table or as JSON.

use super::{EXIT_CHECK_FAILED, Failure};
use crate::coverage::check::{ComponentCheck, Kind, check_against};
use crate::coverage::{Law, Partition};
use crate::kernel::Kernel;
use clap::{Args, ValueEnum};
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
    /// The gradient to check [default: the scenario's `simulation.law`, itself `exact` by
    /// default]; `paper`, the printed law, is expected to fail.
    #[arg(long, value_enum)]
    pub law: Option<LawArg>,
}

/// The gradient a command uses (see [`Law`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum LawArg {
    /// ∂H as finite differences confirm it.
    Exact,
    /// The paper's printed formulas, eqs. (18)–(22).
    Paper,
}

impl From<LawArg> for Law {
    fn from(l: LawArg) -> Law {
        match l {
            LawArg::Exact => Law::Exact,
            LawArg::Paper => Law::Paper,
        }
    }
}

/// The report of `check-gradient`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CheckReport {
    /// Every state of every agent, agent by agent in state order.
    pub components: Vec<ComponentCheck>,
    /// The largest relative error among the compared estimates larger than `abs_tol`
    /// analytically or numerically; 0 if there are none. A derivative that vanishes has a
    /// relative error near 1 between, say, 1e-17 and 0, which says nothing.
    pub max_relative_error: f64,
    /// How many components fail the tolerance.
    pub failures: usize,
    /// How many components have a contact event within their stencil.
    pub events: usize,
    /// The relative tolerance.
    pub rel_tol: f64,
    /// The absolute tolerance.
    pub abs_tol: f64,
    /// The gradient checked: `"exact"` or `"paper"`.
    pub law: &'static str,
}

impl CheckReport {
    /// The report of `components` of the gradient of `law`, checked with these tolerances.
    pub fn new(components: Vec<ComponentCheck>, rel_tol: f64, abs_tol: f64, law: Law) -> Self {
        let max_relative_error = components
            .iter()
            .flat_map(|c| c.differences.iter())
            .filter(|d| d.compared && d.analytic.abs().max(d.numeric.abs()) > abs_tol)
            .map(|d| d.relative_error)
            .fold(0.0, f64::max);
        CheckReport {
            failures: components.iter().filter(|c| !c.ok).count(),
            events: components.iter().filter(|c| c.event).count(),
            components,
            max_relative_error,
            rel_tol,
            abs_tol,
            law: law.name(),
        }
    }

    /// The aligned table: one row per estimate (the state, `(right)` for a forward
    /// difference, `(left)` for a backward one, `(mean)` for a central one at a kink), and a
    /// closing line with the totals. A row ends in `event` at a contact event, `not compared`
    /// for an estimate that could not be trusted there, and `FAIL` when its component fails.
    pub fn table(&self) -> String {
        let mut out = format!(
            "{:>5}  {:<14}  {:>16}  {:>16}  {:>7}  {:>9}  {:>9}\n",
            "agent", "state", "analytic", "numeric", "step", "rel. err", "abs. err"
        );
        for c in &self.components {
            let kink = c.differences.len() > 1;
            for d in &c.differences {
                let side = match (d.kind, kink) {
                    (Kind::Forward, _) => " (right)",
                    (Kind::Backward, _) => " (left)",
                    (Kind::Central, true) => " (mean)",
                    (Kind::Central, false) => "",
                };
                let notes = [
                    (c.event, "event"),
                    (!d.compared, "not compared"),
                    (!c.ok, "FAIL"),
                ];
                let _ = writeln!(
                    out,
                    "{:>5}  {:<14}  {:>16.9e}  {:>16.9e}  {:>7}  {:>9.2e}  {:>9.2e}{}",
                    c.agent,
                    format!("{}{side}", c.state),
                    d.analytic,
                    d.numeric,
                    format!("{:.0e}", d.step),
                    d.relative_error,
                    d.absolute_error,
                    notes
                        .iter()
                        .filter(|(on, _)| *on)
                        .map(|(_, n)| format!("  {n}"))
                        .collect::<String>()
                );
            }
        }
        let _ = writeln!(
            out,
            "{} components, {} outside the tolerance (relative {:e}, absolute {:e}), {} with a \
             contact event within the stencil; largest relative error of a compared derivative \
             beyond the absolute tolerance {:.2e}; the {} law's gradient",
            self.components.len(),
            self.failures,
            self.rel_tol,
            self.abs_tol,
            self.events,
            self.max_relative_error,
            self.law
        );
        out
    }
}

/// Runs `check-gradient`: prints the report, then fails with exit code 1 if a component is
/// outside the tolerance.
pub fn run(args: &CheckGradientArgs) -> Result<(), Failure> {
    let scenario = super::load(&args.scenario)?;
    let law = args.law.map_or(scenario.simulation.law, Law::from);
    let swarm = &scenario.swarm;
    let grads = law.gradient(&Partition::new(swarm, &Kernel::new()), swarm);
    let checks = check_against(swarm, &grads, args.rel_tol, args.abs_tol);
    let report = CheckReport::new(checks, args.rel_tol, args.abs_tol, law);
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
            "{} of {} components of the {} law's gradient are outside the tolerance: relative \
             error > {:e} and absolute error > {:e}",
            report.failures,
            report.components.len(),
            report.law,
            args.rel_tol,
            args.abs_tol
        )],
    })
}
