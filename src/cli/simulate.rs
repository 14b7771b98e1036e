//! `ptzcov simulate`: one scenario under the control law, its run written into a folder.

use super::Failure;
use super::job::{self, Job, RunOptions};
use clap::Args;
use std::path::PathBuf;

/// Arguments of `ptzcov simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Scenario file (.json or .toml); its `simulation` section gives dt, t_final, the gains
    /// and the tolerance.
    pub scenario: PathBuf,
    /// Folder to write the run into: trajectory.csv, trajectory.json, objective.csv, final.json,
    /// summary.json, initial.svg, final.svg and objective.svg (and steps.csv with --record
    /// steps). Written all or nothing; an existing folder is replaced only if it holds nothing
    /// but these files.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Mode, final time, tolerances, output grid, recording and progress bar.
    #[command(flatten)]
    pub run: RunOptions,
}

/// Runs `simulate`: validates the scenario, simulates, makes every file, then writes them and
/// prints the one-row table.
pub fn run(args: &SimulateArgs) -> Result<(), Failure> {
    let job = Job::new(None, super::load(&args.scenario)?, &args.run)?;
    let names = job::RunFolder::run_files()
        .into_iter()
        .chain(["objective.svg"])
        .map(PathBuf::from);
    job::check_folder(&args.out, &names.collect::<Vec<_>>())?;
    let mut outcome = job::execute(&job, &job::progress_bar(&job, args.run.quiet))?;
    let figure = job::objective_figure(&[&outcome])?;
    outcome.files.push(("objective.svg", figure));
    let files = outcome.files.into_iter().map(|(n, b)| (n.into(), b));
    job::write_folder(&args.out, files.collect())?;
    let rows = [outcome.summary.run];
    super::print(&(job::table(&rows) + &job::certification_lines(&rows)))
}
