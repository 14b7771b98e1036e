//! `ptzcov reproduce`: the paper's two case studies, each with pan-tilt-zoom cameras and with
//! downward-facing ones, their runs and H(t) figures written under one folder.

use super::Failure;
use super::job::{self, Job, Outcome, RunOptions, RunRow};
use crate::coverage::CameraMode;
use crate::scenario::Scenario;
use clap::Args;
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// The case studies and their scenario files in the data folder.
pub const CASES: [(&str, &str); 2] = [("I", "case_study_I.json"), ("II", "case_study_II.json")];

/// Arguments of `ptzcov reproduce`.
#[derive(Debug, Args)]
pub struct ReproduceArgs {
    /// Folder to write into: a folder per run (I-ptz, I-downward, II-ptz, II-downward),
    /// I-objective.svg, II-objective.svg and summary.json. Written all or nothing; an existing
    /// folder is replaced only if it holds nothing but these files.
    #[arg(long, value_name = "DIR", default_value = "out")]
    pub out: PathBuf,
    /// Folder holding case_study_I.json and case_study_II.json [default: the crate's data/]
    #[arg(long, value_name = "DIR")]
    pub data: Option<PathBuf>,
    /// Mode, final time, tolerances, output grid, recording and progress bar.
    #[command(flatten)]
    pub run: RunOptions,
}

/// `DIR/summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReproduceSummary {
    /// The four runs: I-ptz, I-downward, II-ptz, II-downward.
    pub runs: Vec<RunRow>,
    /// Per case, final H with PTZ cameras over final H with downward-facing ones.
    pub ptz_over_downward: BTreeMap<&'static str, f64>,
}

/// The default data folder: the crate's `data/`, wherever the command runs from.
fn default_data() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("data")
}

/// The downward-facing variant of `scenario`: the same file with `camera = "downward"` and
/// h = 0 for every agent (δ keeps its initial value; θ does not matter for a disc).
fn downward(scenario: &Scenario) -> Result<Scenario, Failure> {
    let mut file = scenario.file.clone();
    file.camera = CameraMode::Downward;
    let camera = file.camera.camera();
    for a in &mut file.agents {
        *a = a.with_state(&camera.start_state(a.state()));
    }
    file.validate().map_err(|e| {
        Failure::bad_input(
            e.problems
                .iter()
                .map(|p| format!("downward: {p}"))
                .collect(),
        )
    })
}

/// The four jobs, or every problem of both scenario files (each message naming its file).
fn jobs(data: &Path, options: &RunOptions) -> Result<Vec<Job>, Failure> {
    let mut jobs = Vec::new();
    let mut problems = Vec::new();
    for (case, name) in CASES {
        let path = data.join(name);
        let file = path.display().to_string();
        match crate::io::load_scenario(&path) {
            Ok(ptz) => {
                let down = downward(&ptz)?;
                jobs.push(Job::new(Some(case), ptz, options)?);
                jobs.push(Job::new(Some(case), down, options)?);
            }
            // Problems with the file as a whole name it already.
            Err(e) => problems.extend(e.problems.iter().map(|p| {
                if p.field == file {
                    p.to_string()
                } else {
                    format!("{file}: {p}")
                }
            })),
        }
    }
    if problems.is_empty() {
        Ok(jobs)
    } else {
        Err(Failure::bad_input(problems))
    }
}

/// Every file `reproduce` may write for `jobs`, relative to its folder.
fn output_names(jobs: &[Job]) -> Vec<PathBuf> {
    let files = job::RunFolder::run_files();
    let runs = jobs.iter().flat_map(|j| {
        let folder = PathBuf::from(j.name());
        files.iter().map(move |f| folder.join(f))
    });
    let top = CASES
        .iter()
        .map(|(case, _)| PathBuf::from(format!("{case}-objective.svg")));
    runs.chain(top)
        .chain([PathBuf::from("summary.json")])
        .collect()
}

/// Runs `reproduce`: loads both case studies, runs the four jobs, makes every file, then writes
/// them all and prints the table with the PTZ/downward ratios.
pub fn run(args: &ReproduceArgs) -> Result<(), Failure> {
    let jobs = jobs(args.data.as_deref().unwrap_or(&default_data()), &args.run)?;
    job::check_folder(&args.out, &output_names(&jobs))?;
    let outcomes = jobs
        .iter()
        .map(|j| job::execute(j, &job::progress_bar(j, args.run.quiet)))
        .collect::<Result<Vec<Outcome>, Failure>>()?;
    let (mut top, mut ratios) = (Vec::new(), BTreeMap::new());
    for ((case, _), pair) in CASES.iter().zip(outcomes.chunks_exact(2)) {
        let (ptz, down) = (&pair[0], &pair[1]);
        let figure = job::objective_figure(&[ptz, down])?;
        top.push((format!("{case}-objective.svg"), figure));
        ratios.insert(*case, ptz.summary.run.final_h / down.summary.run.final_h);
    }
    let summary = ReproduceSummary {
        runs: outcomes.iter().map(|o| o.summary.run.clone()).collect(),
        ptz_over_downward: ratios,
    };
    top.push((
        "summary.json".into(),
        super::finite_json(&summary)?.into_bytes(),
    ));

    let mut files: Vec<(PathBuf, Vec<u8>)> = Vec::new();
    for (j, o) in jobs.iter().zip(&outcomes) {
        let folder = PathBuf::from(j.name());
        files.extend(o.files.iter().map(|(n, b)| (folder.join(n), b.clone())));
    }
    files.extend(top.into_iter().map(|(n, b)| (n.into(), b)));
    job::write_folder(&args.out, files)?;
    let mut text = job::table(&summary.runs) + &job::certification_lines(&summary.runs);
    for (case, r) in &summary.ptz_over_downward {
        let _ = writeln!(
            text,
            "case {case}: final H with PTZ / downward-facing = {r:.4}"
        );
    }
    super::print(&text)
}
