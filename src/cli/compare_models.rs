//! `ptzcov compare-models`: both case studies under each combination of camera model and
//! control law that makes sense, side by side: how much of the coverage a model calls
//! guaranteed is truly guaranteed, and whether the corrected law matters.

use super::Failure;
use super::job::{self, ModeArg};
use super::reproduce::CASES;
use crate::coverage::{AgentState, FootprintModel, GuaranteedModel, Law, Model, Partition, Swarm};
use crate::kernel::Kernel;
use crate::plot::Style;
use crate::plot::chart::{Bars, bar_chart};
use crate::scenario::Scenario;
use crate::sim::{Mode, Settings, simulate};
use clap::Args;
use serde::Serialize;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// Arguments of `ptzcov compare-models`.
#[derive(Debug, Args)]
pub struct CompareModelsArgs {
    /// Folder to write compare-models.json and compare-models.svg into. Written all or
    /// nothing; an existing folder is replaced only if it holds nothing but these files.
    #[arg(long, value_name = "DIR", default_value = "compare-models")]
    pub out: PathBuf,
    /// Folder holding case_study_I.json and case_study_II.json [default: the crate's data/]
    #[arg(long, value_name = "DIR")]
    pub data: Option<PathBuf>,
    /// How the simulator steps; monotone (the default) stops where no step length increases H.
    #[arg(long, value_enum, default_value_t = ModeArg::Monotone)]
    pub mode: ModeArg,
    /// Simulate this long (seconds, positive) instead of each scenario's `t_final`.
    #[arg(long, value_name = "SECONDS", value_parser = super::positive_finite)]
    pub t_final: Option<f64>,
}

/// One way to run a case study: the model that steers and the law it steers with.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Combination {
    /// Short name: `<footprint>+<guaranteed>/<law>`.
    pub name: &'static str,
    /// What it is, in words.
    pub description: &'static str,
    /// The footprint and guaranteed region the controller sees.
    pub model: Model,
    /// The gradient the controller uses.
    pub law: Law,
}

/// The paper's model.
const PAPER: Model = Model {
    footprint: FootprintModel::Paper,
    guaranteed: GuaranteedModel::Paper,
};

/// The model whose guaranteed region is truly guaranteed: the exact footprint (the view cone's
/// section) and the largest ellipse E′ with E′ ⊕ D_r inside it.
pub const TRULY: Model = Model {
    footprint: FootprintModel::Exact,
    guaranteed: GuaranteedModel::Inscribed,
};

/// The combinations compared, in table order.
pub const COMBINATIONS: [Combination; 4] = [
    Combination {
        name: "paper+paper/paper-law",
        description: "eqs. (5) and (9) steered by the printed law (eqs. 18-27), as the authors ran it",
        model: PAPER,
        law: Law::Paper,
    },
    Combination {
        name: "paper+paper/exact-law",
        description: "eqs. (5) and (9) steered by the exact gradient",
        model: PAPER,
        law: Law::Exact,
    },
    Combination {
        name: "paper+inscribed/exact-law",
        description: "eq. (5)'s footprint with the inscribed guaranteed region, exact gradient",
        model: Model {
            footprint: FootprintModel::Paper,
            guaranteed: GuaranteedModel::Inscribed,
        },
        law: Law::Exact,
    },
    Combination {
        name: "exact+inscribed/exact-law",
        description: "the exact footprint with the inscribed guaranteed region, exact gradient",
        model: TRULY,
        law: Law::Exact,
    },
];

/// One run's row of the table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Row {
    /// `"I"` or `"II"`.
    pub case: &'static str,
    /// The combination's name.
    pub combination: &'static str,
    /// The steering model, `"<footprint>+<guaranteed>"`.
    pub model: String,
    /// The law that steered: `"paper"` or `"exact"`.
    pub law: &'static str,
    /// H at the initial states, under the steering model.
    #[serde(rename = "initial_H")]
    pub initial_h: f64,
    /// H at the final states, under the steering model.
    #[serde(rename = "final_H")]
    pub final_h: f64,
    /// |Ω ∖ O| at the final states under the steering model: what it calls guaranteed.
    pub claimed_area: f64,
    /// The area of Ω truly guaranteed to be covered at the final states: the union of the
    /// inscribed regions of the exact footprints, ∩ Ω ([`TRULY`]).
    pub guaranteed_area: f64,
    /// H at the final states measured with [`TRULY`]'s regions.
    #[serde(rename = "guaranteed_H")]
    pub guaranteed_h: f64,
    /// Accepted steps.
    pub steps: usize,
    /// Why the run stopped: `final_time`, `converged`, `no_ascent` or `step_limit`.
    pub stop: &'static str,
    /// The simulated time it stopped at (s).
    pub end_time: f64,
}

/// `DIR/compare-models.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// How the simulator stepped.
    pub mode: &'static str,
    /// The final time of each case's runs (s).
    pub t_final: [f64; 2],
    /// |Ω| of the case studies' region.
    pub region_area: f64,
    /// The combinations, in row order within each case.
    pub combinations: Vec<CombinationInfo>,
    /// Case I's rows, then case II's.
    pub rows: Vec<Row>,
}

/// A combination as the report describes it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CombinationInfo {
    /// Its name.
    pub name: &'static str,
    /// What it is.
    pub description: &'static str,
}

/// The files `compare-models` writes.
pub const FILES: [&str; 2] = ["compare-models.json", "compare-models.svg"];

/// `swarm` at `states`, measured with the truly guaranteed regions ([`TRULY`]).
fn measured(swarm: &Swarm, states: &[AgentState]) -> Swarm {
    let mut s = Swarm {
        model: TRULY,
        ..swarm.clone()
    };
    for (a, st) in s.agents.iter_mut().zip(states) {
        a.state = *st;
    }
    s
}

/// Runs case `case` of `scenario` under `c`, stepping in `mode` to `t_final`.
fn run_case(
    case: &'static str,
    scenario: &Scenario,
    c: &Combination,
    mode: Mode,
    t_final: f64,
) -> Row {
    let swarm = &Swarm {
        model: c.model,
        ..scenario.swarm.clone()
    };
    let settings = Settings {
        t_final,
        law: c.law,
        ..Settings::from_scenario(&scenario.simulation, mode)
    };
    let run = simulate(swarm, &settings, &mut |_| {});
    let (first, last) = (&run.steps[0], &run.steps[run.steps.len() - 1]);
    let truly = Partition::new(&measured(swarm, &last.states), &Kernel::new());
    Row {
        case,
        combination: c.name,
        model: c.model.name(),
        law: c.law.name(),
        guaranteed_area: truly.covered_area(),
        guaranteed_h: truly.objective(),
        initial_h: first.objective,
        final_h: last.objective,
        claimed_area: last.covered_area,
        steps: run.stats.accepted,
        stop: job::stop_name(run.stop),
        end_time: last.time,
    }
}

/// The aligned table of `report`.
pub fn table(report: &Report) -> String {
    let mut out = format!(
        "{:<4}  {:<25}  {:>9}  {:>9}  {:>10}  {:>9}  {:>12}  {:>6}  {:<10}  {:>7}\n",
        "case",
        "combination",
        "initial H",
        "final H",
        "claimed %",
        "truly %",
        "H (truly)",
        "steps",
        "stop",
        "t (s)"
    );
    for r in &report.rows {
        let pct = |area: f64| 100.0 * area / report.region_area;
        let _ = writeln!(
            out,
            "{:<4}  {:<25}  {:>9.6}  {:>9.6}  {:>10.2}  {:>9.2}  {:>12.6}  {:>6}  {:<10}  {:>7.2}",
            r.case,
            r.combination,
            r.initial_h,
            r.final_h,
            pct(r.claimed_area),
            pct(r.guaranteed_area),
            r.guaranteed_h,
            r.steps,
            r.stop,
            r.end_time
        );
    }
    out
}

/// The figure: per case, the area of Ω each combination's final regions claim and the area
/// truly guaranteed, in % of Ω, one bar per combination.
fn figure(report: &Report) -> Result<Vec<u8>, Failure> {
    let pct = |a: f64| 100.0 * a / report.region_area;
    let values: Vec<Vec<f64>> = COMBINATIONS
        .iter()
        .map(|c| {
            CASES
                .iter()
                .flat_map(|(case, _)| {
                    let row = report
                        .rows
                        .iter()
                        .find(|r| r.case == *case && r.combination == c.name);
                    row.map_or([0.0; 2], |r| [pct(r.claimed_area), pct(r.guaranteed_area)])
                })
                .collect()
        })
        .collect();
    let fills = ["#bbbbbb", "#555555", "#8fb3de", "#1f4e8c"];
    let series: Vec<Bars> = COMBINATIONS
        .iter()
        .zip(&values)
        .zip(fills)
        .map(|((c, v), fill)| Bars {
            label: c.name,
            values: v,
            style: Style::stroke("black", 0.5).filled(fill),
        })
        .collect();
    let groups = ["I: claimed", "I: truly", "II: claimed", "II: truly"];
    let chart = bar_chart(&groups, &series, "% of Ω");
    Ok(super::drawn(chart)?.into_bytes())
}

/// Loads both case studies, or fails with every problem of both files.
fn cases(data: &Path) -> Result<Vec<Scenario>, Failure> {
    let mut out = Vec::new();
    let mut problems = Vec::new();
    for (_, name) in CASES {
        let path = data.join(name);
        match crate::io::load_scenario(&path) {
            Ok(s) => out.push(s),
            Err(e) => problems.extend(
                e.problems
                    .iter()
                    .map(|p| format!("{}: {p}", path.display())),
            ),
        }
    }
    if problems.is_empty() {
        Ok(out)
    } else {
        Err(Failure::bad_input(problems))
    }
}

/// Runs `compare-models`: every combination on both case studies, then the JSON and the figure
/// written all or nothing, and the table printed.
pub fn run(args: &CompareModelsArgs) -> Result<(), Failure> {
    let data = args
        .data
        .clone()
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("data"));
    let scenarios = cases(&data)?;
    let mode: Mode = args.mode.into();
    let mut t_final = [0.0; 2];
    for (k, s) in scenarios.iter().enumerate() {
        t_final[k] = args.t_final.unwrap_or(s.simulation.t_final);
        crate::sim::check_time_step(s.simulation.dt, t_final[k])
            .map_err(|e| Failure::bad_input(vec![format!("--t-final: {e}")]))?;
    }
    let names: Vec<PathBuf> = FILES.iter().map(PathBuf::from).collect();
    job::check_folder(&args.out, &names)?;
    let mut rows = Vec::new();
    for (k, ((case, _), s)) in CASES.iter().zip(&scenarios).enumerate() {
        for c in &COMBINATIONS {
            rows.push(run_case(case, s, c, mode, t_final[k]));
        }
    }
    let region_area = Partition::new(&scenarios[0].swarm, &Kernel::new()).region_area;
    let report = Report {
        mode: mode.name(),
        t_final,
        region_area,
        combinations: COMBINATIONS
            .iter()
            .map(|c| CombinationInfo {
                name: c.name,
                description: c.description,
            })
            .collect(),
        rows,
    };
    let files = vec![
        (names[0].clone(), super::finite_json(&report)?.into_bytes()),
        (names[1].clone(), figure(&report)?),
    ];
    job::write_folder(&args.out, files)?;
    super::print(&table(&report))
}
