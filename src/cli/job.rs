//! One simulation run as `simulate` and `reproduce` do it: the run, then all its files in memory
//! (written only once everything has succeeded), its summary and the table row it prints.

use super::Failure;
use crate::coverage::{AgentState, CameraMode, Partition, Swarm};
use crate::io::run::{GroundMotion, Trajectory, objective_csv, steps_csv, trajectory_csv};
use crate::kernel::{Counters, Kernel};
use crate::plot::Style;
use crate::plot::chart::{Series, line_chart};
use crate::scenario::Scenario;
use crate::sim::certified::{AcceptanceCounts, AscentCounts, ClassCounts, simulate_certified};
use crate::sim::{Mode, Settings, Stats, Step, Stop, simulate};
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;
use std::fmt::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// How the simulator steps (see [`Mode`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ModeArg {
    /// The projected flow, integrated adaptively with local error control and event location;
    /// the trajectory is sampled every --output-dt.
    Flow,
    /// Explicit steps of dt, as in the paper; steps where H decreases are counted.
    Fixed,
    /// A step is accepted only if H does not decrease (the step length is halved until it
    /// does not).
    Monotone,
}

impl From<ModeArg> for Mode {
    fn from(m: ModeArg) -> Mode {
        match m {
            ModeArg::Flow => Mode::Flow,
            ModeArg::Fixed => Mode::Fixed,
            ModeArg::Monotone => Mode::Monotone,
        }
    }
}

/// What a run records besides its trajectory.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Record {
    /// Every accepted step of the integrator, in steps.csv.
    Steps,
}

/// The options `simulate` and `reproduce` share.
#[derive(Debug, Args)]
pub struct RunOptions {
    /// How the simulator steps.
    #[arg(long, value_enum, default_value_t = ModeArg::Flow)]
    pub mode: ModeArg,
    /// Simulate this long (seconds, positive) instead of the scenario's `t_final`.
    #[arg(long, value_name = "SECONDS", value_parser = super::positive_finite)]
    pub t_final: Option<f64>,
    /// Flow mode: relative tolerance of the local error control [default: 1e-6]
    #[arg(long, value_name = "TOL", value_parser = super::positive_finite)]
    pub rtol: Option<f64>,
    /// Flow mode: absolute tolerance of the local error control [default: the relative one]
    #[arg(long, value_name = "TOL", value_parser = super::positive_finite)]
    pub atol: Option<f64>,
    /// Flow mode: the spacing of the output grid (seconds) [default: the scenario's dt]
    #[arg(long, value_name = "SECONDS", value_parser = super::positive_finite)]
    pub output_dt: Option<f64>,
    /// The gradient the controller steers with [default: the scenario's `simulation.law`,
    /// itself `exact` by default]; `paper` is the printed law of eqs. (18)–(22).
    #[arg(long, value_enum)]
    pub law: Option<super::check_gradient::LawArg>,
    /// Also record every accepted step (steps.csv).
    #[arg(long, value_enum)]
    pub record: Option<Record>,
    /// Do not show the progress bar (it is hidden anyway when stderr is not a terminal).
    #[arg(long)]
    pub quiet: bool,
    /// Classify every accepted step by H's certified enclosures (certificates.csv, the class
    /// counts in summary.json); monotone mode then accepts only proven non-decreases.
    #[arg(long)]
    pub certify: bool,
}

/// The files of a run's folder.
pub struct RunFolder;

impl RunFolder {
    /// The files a run's folder may hold: those of [`RUN_FILES`], [`STEPS_FILE`] and
    /// [`CERTIFICATES_FILE`] (written only with `--record steps` and `--certify`, but a previous
    /// run's are replaced like the others).
    pub fn run_files() -> Vec<&'static str> {
        let mut files = RUN_FILES.to_vec();
        files.extend([STEPS_FILE, CERTIFICATES_FILE]);
        files
    }
}

/// One run to do: a validated scenario, the case study it belongs to, and how to step.
#[derive(Debug, Clone)]
pub struct Job {
    /// `"I"` or `"II"` in `reproduce`; none for `simulate`.
    pub case: Option<&'static str>,
    /// The scenario, whose camera mode is the run's.
    pub scenario: Scenario,
    /// The simulator settings: the scenario's, with the chosen mode, final time, tolerances
    /// and output spacing.
    pub settings: Settings,
    /// Whether the run's folder gets steps.csv.
    pub record_steps: bool,
    /// Whether every accepted step is certified (`--certify`).
    pub certify: bool,
}

impl Job {
    /// The job for `scenario` with `options`; fails if `--t-final` asks for more steps of the
    /// scenario's dt than a run supports.
    pub fn new(
        case: Option<&'static str>,
        scenario: Scenario,
        options: &RunOptions,
    ) -> Result<Self, Failure> {
        let mode: Mode = options.mode.into();
        if mode != Mode::Flow {
            let flags = [
                ("--rtol", options.rtol.is_some()),
                ("--atol", options.atol.is_some()),
                ("--output-dt", options.output_dt.is_some()),
            ];
            if let Some((flag, _)) = flags.iter().find(|f| f.1) {
                return Err(Failure::bad_input(vec![format!(
                    "{flag} applies to --mode flow only (fixed and monotone modes record every step \
                     of dt)"
                )]));
            }
        }
        let mut s = scenario.simulation;
        if let Some(t_final) = options.t_final {
            s.t_final = t_final;
        }
        if let Some(law) = options.law {
            s.law = law.into();
        }
        let check = |dt: f64, what: &str| {
            crate::sim::check_time_step(dt, s.t_final)
                .map_err(|e| Failure::bad_input(vec![format!("{what}{e}")]))
        };
        match options.output_dt {
            Some(d) => {
                check(d, "--output-dt: ")?;
                s.dt = d;
            }
            None if options.t_final.is_some() => check(s.dt, "--t-final: with simulation.dt = ")?,
            None => {}
        }
        let mut settings = Settings::from_scenario(&s, mode);
        settings.rtol = options.rtol.unwrap_or(settings.rtol);
        settings.atol = options.atol.unwrap_or(settings.rtol);
        Ok(Job {
            case,
            scenario,
            settings,
            record_steps: options.record == Some(Record::Steps),
            certify: options.certify,
        })
    }

    /// `<case>-<camera>`, e.g. `I-ptz`, or just the camera.
    pub fn name(&self) -> String {
        let camera = self.scenario.swarm.camera.name();
        match self.case {
            Some(case) => format!("{case}-{camera}"),
            None => camera.into(),
        }
    }
}

/// What `reproduce` reports of one run in its `summary.json`, and the start of the run's own.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunRow {
    /// The case study, in `reproduce`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub case: Option<&'static str>,
    /// `"ptz"` or `"downward"`.
    pub camera: &'static str,
    /// The footprint and guaranteed-region model, e.g. `"exact+inscribed"`; absent for the
    /// paper's.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub model: Option<String>,
    /// `"flow"`, `"fixed"` or `"monotone"`.
    pub mode: &'static str,
    /// `"paper"` when the printed law steered (absent for the default, exact law).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub law: Option<&'static str>,
    /// H at the final states.
    #[serde(rename = "final_H")]
    pub final_h: f64,
    /// H at the initial states.
    #[serde(rename = "initial_H")]
    pub initial_h: f64,
    /// |Ω ∖ O| / |Ω| at the final states.
    pub covered_fraction: f64,
    /// Steps taken: accepted steps of the integrator (in fixed and monotone modes, also the
    /// recorded instants after the initial one).
    pub steps: usize,
    /// Evaluations of the right-hand side K·∇H (partition, H and gradient).
    pub evaluations: usize,
    /// Events located (flow mode): constraints becoming active or inactive, changes of the
    /// partition's combinatorics.
    pub events: usize,
    /// Accepted steps where H is lower than at the step before (0 in monotone and flow modes).
    pub h_decreases: usize,
    /// Reversals of the ground velocity between consecutive recorded instants, over the pairs
    /// of consecutive displacements ([`GroundMotion`]).
    pub reversal_fraction: f64,
    /// Whether the final guaranteed regions overlap.
    pub overlapping_final: bool,
    /// Whether the final guaranteed regions all lie in Ω.
    pub inside_region_final: bool,
    /// Why the run stopped: `final_time`, `converged`, `no_ascent`, `step_limit` or
    /// (certified monotone mode) `certified_resolution`.
    pub stop: &'static str,
    /// The simulated time it stopped at (s).
    pub end_time: f64,
    /// Wall time of the simulation, seconds: the only value that differs between two runs.
    pub seconds: f64,
    /// With `--certify`: the accepted steps' classes and ascent certificates.
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub certify: Option<Certification>,
}

/// What `--certify` adds to a run's summary.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Certification {
    /// Always true: the run was certified.
    pub certify: bool,
    /// How many accepted steps are proven ascents, proven non-decreases, undecided, proven
    /// decreases, not certified.
    pub step_classes: ClassCounts,
    /// How many accepted steps' directions are proven to ascend (u · ∇H > 0).
    pub ascent_certificates: AscentCounts,
    /// Monotone mode: how the certified acceptance decided the proposed step lengths.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub certified_acceptance: Option<AcceptanceCounts>,
}

/// The `summary.json` of one run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunSummary {
    /// What `reproduce` also reports.
    #[serde(flatten)]
    pub run: RunRow,
    /// Steps refused: by the error control (flow mode) and by the H safeguard (monotone mode's
    /// backtracking, the flow's safeguard).
    pub rejected_steps: usize,
    /// Flow mode: the tolerances of the error control and the output spacing.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tolerances: Option<Tolerances>,
    /// Rows of objective.csv where H is lower than on the row before: `h_decreases` in fixed
    /// and monotone modes; in flow mode, dips of the dense output between accepted steps.
    pub output_h_decreases: usize,
    /// The largest such dip of H.
    pub largest_output_decrease: f64,
    /// The integrator's work over the run.
    pub integrator: Stats,
    /// The agents' ground motion on the recorded instants: reversals and path lengths.
    pub ground_motion: GroundMotion,
    /// The kernel's work over the run.
    pub kernel_counters: Counters,
}

/// The tolerances of a flow run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Tolerances {
    /// Relative tolerance of the local error control.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// The spacing of the output grid (s).
    pub output_dt: f64,
}

/// A finished run: its files (name and contents), summary and H(t).
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The files of the run's folder, in memory.
    pub files: Vec<(&'static str, Vec<u8>)>,
    /// What `summary.json` says.
    pub summary: RunSummary,
    /// The points (t, H).
    pub objective: Vec<[f64; 2]>,
}

/// The spelling of `stop` in summaries: `final_time`, `converged`, `no_ascent`, `step_limit` or
/// (certified monotone mode) `certified_resolution`.
pub(super) fn stop_name(stop: Stop) -> &'static str {
    match stop {
        Stop::FinalTime => "final_time",
        Stop::Converged => "converged",
        Stop::NoAscent => "no_ascent",
        Stop::StepLimit => "step_limit",
        Stop::CertifiedResolution => "certified_resolution",
    }
}

/// A progress bar on stderr for `job`, showing simulated time against the final time; hidden
/// when `quiet` (indicatif hides it by itself when stderr is not a terminal).
pub fn progress_bar(job: &Job, quiet: bool) -> ProgressBar {
    if quiet {
        return ProgressBar::hidden();
    }
    let t_final = job.settings.t_final;
    let bar = ProgressBar::new((t_final * 1000.0).round() as u64);
    let style = ProgressStyle::with_template("{prefix:<12} [{bar:40}] {msg} ({elapsed})")
        .map(|s| s.progress_chars("=> "));
    if let Ok(style) = style {
        bar.set_style(style);
    }
    bar.set_prefix(job.name());
    bar.set_message(format!("t = 0/{t_final} s"));
    bar
}

/// The swarm of `swarm` at `states`, with its partition.
fn at_states(swarm: &Swarm, states: &[AgentState]) -> (Swarm, Partition) {
    let mut s = swarm.clone();
    for (a, st) in s.agents.iter_mut().zip(states) {
        a.state = *st;
    }
    let p = Partition::new(&s, &Kernel::new());
    (s, p)
}

/// A partition drawing of `swarm` with `tracks`.
fn figure(swarm: &Swarm, p: &Partition, tracks: &[Vec<[f64; 2]>]) -> Result<Vec<u8>, Failure> {
    let loops = p.loops(&Kernel::new());
    let svg = crate::plot::partition::draw_with_tracks(swarm, p, &loops, tracks);
    Ok(super::drawn(svg)?.into_bytes())
}

/// Runs `job` and makes its files: `trajectory.csv`, `trajectory.json`, `objective.csv`,
/// `final.json`, `summary.json`, `initial.svg` and `final.svg` (with the ground tracks).
pub fn execute(job: &Job, bar: &ProgressBar) -> Result<Outcome, Failure> {
    let swarm = &job.scenario.swarm;
    let t_final = job.settings.t_final;
    let start = Instant::now();
    let mut progress = |t: f64| {
        bar.set_position((t * 1000.0).round() as u64);
        bar.set_message(format!("t = {t:.1}/{t_final} s"));
    };
    let (run, certified) = if job.certify {
        let c = simulate_certified(swarm, &job.settings, &mut progress);
        let row = Certification {
            certify: true,
            step_classes: c.classes(),
            ascent_certificates: c.ascents(),
            certified_acceptance: c.acceptance,
        };
        let csv = crate::io::run::certificates_csv(&c.run.accepted, &c.certificates);
        (c.run, Some((row, csv)))
    } else {
        (simulate(swarm, &job.settings, &mut progress), None)
    };
    let seconds = start.elapsed().as_secs_f64();
    bar.finish_and_clear();
    let (first, last) = match (run.steps.first(), run.steps.last()) {
        (Some(first), Some(last)) => (first, last),
        _ => return Err(Failure::output("the simulation recorded nothing".into())),
    };
    let finite = |s: &Step| {
        let numbers = [s.time, s.objective, s.covered_area, s.step_length];
        let states = s.states.iter().flat_map(|a| a.to_array());
        numbers.into_iter().chain(states).all(f64::is_finite)
    };
    if let Some(bad) = run.steps.iter().find(|s| !finite(s)) {
        return Err(Failure::bad_input(vec![format!(
            "the run reached a state or H that is not finite at t = {}: the scenario is outside \
             the range the model can be evaluated in (please report it, with the scenario)",
            bad.time
        )]));
    }
    let trajectory = Trajectory::of(&run.steps);
    let tracks = trajectory.ground_tracks();
    let motion = GroundMotion::of(&tracks);
    let (initial, initial_p) = at_states(swarm, &first.states);
    let (fin, final_p) = at_states(swarm, &last.states);
    let final_file = job
        .scenario
        .file
        .with_states(&last.states)
        .and_then(|f| f.to_json())
        .map_err(|e| Failure::output(format!("cannot write the final state: {e}")))?;
    let st = &job.settings;
    let stats = run.stats;
    let e = stats.events;
    let summary = RunSummary {
        run: RunRow {
            case: job.case,
            camera: swarm.camera.name(),
            model: (!swarm.model.is_paper()).then(|| swarm.model.name()),
            mode: st.mode.name(),
            law: (!st.law.is_exact()).then_some(st.law.name()),
            final_h: last.objective,
            initial_h: first.objective,
            covered_fraction: last.covered_area / final_p.region_area,
            steps: stats.accepted,
            evaluations: stats.evaluations,
            events: e.constraint_active + e.constraint_inactive + e.combinatorial,
            h_decreases: run.h_decreases,
            reversal_fraction: motion.reversal_fraction,
            overlapping_final: final_p.regions_overlap(),
            inside_region_final: final_p.regions_inside(),
            stop: stop_name(run.stop),
            end_time: last.time,
            seconds,
            certify: certified.as_ref().map(|c| c.0),
        },
        rejected_steps: stats.rejected_error + stats.rejected_safeguard,
        tolerances: (st.mode == Mode::Flow).then_some(Tolerances {
            rtol: st.rtol,
            atol: st.atol,
            output_dt: st.dt,
        }),
        output_h_decreases: run.output_h_decreases,
        largest_output_decrease: run.largest_output_decrease,
        integrator: stats,
        ground_motion: motion,
        kernel_counters: run.counters,
    };
    let trajectory_json = serde_json::to_string(&trajectory)
        .map_err(|e| Failure::output(format!("cannot format the trajectory: {e}")))?;
    let contents = [
        trajectory_csv(&run.steps).into_bytes(),
        (trajectory_json + "\n").into_bytes(),
        objective_csv(&run.steps).into_bytes(),
        final_file.into_bytes(),
        super::finite_json(&summary)?.into_bytes(),
        figure(&initial, &initial_p, &[])?,
        figure(&fin, &final_p, &tracks)?,
    ];
    let mut files: Vec<(&'static str, Vec<u8>)> = RUN_FILES.into_iter().zip(contents).collect();
    if job.record_steps {
        files.push((STEPS_FILE, steps_csv(&run.accepted).into_bytes()));
    }
    if let Some((_, csv)) = certified {
        files.push((CERTIFICATES_FILE, csv.into_bytes()));
    }
    let objective = run.steps.iter().map(|s| [s.time, s.objective]).collect();
    Ok(Outcome {
        files,
        summary,
        objective,
    })
}

/// The H(t) figure of `runs`, axes labelled `t (s)` and `H`, in the paper's styles (Figs. 3
/// and 5): PTZ solid black, downward-facing dashed red.
pub fn objective_figure(runs: &[&Outcome]) -> Result<Vec<u8>, Failure> {
    let curves: Vec<Series> = runs
        .iter()
        .map(|o| {
            let (label, style) = if o.summary.run.camera == CameraMode::Ptz.name() {
                ("PTZ", Style::stroke("black", 1.5))
            } else {
                ("downward-facing", Style::stroke("red", 1.5).dashed("6 4"))
            };
            Series {
                label,
                points: &o.objective,
                style,
            }
        })
        .collect();
    Ok(super::drawn(line_chart(&curves, "t (s)", "H"))?.into_bytes())
}

/// The file of the accepted steps, with `--record steps`.
pub const STEPS_FILE: &str = "steps.csv";

/// The certificates of the accepted steps, with `--certify`.
pub const CERTIFICATES_FILE: &str = "certificates.csv";

/// The files of one run's folder, as [`execute`] makes them (and [`STEPS_FILE`] if asked).
pub const RUN_FILES: [&str; 7] = [
    "trajectory.csv",
    "trajectory.json",
    "objective.csv",
    "final.json",
    "summary.json",
    "initial.svg",
    "final.svg",
];

/// Fails, before any run, if `dir` could not take `files` ([`crate::io::check_folder`]).
pub fn check_folder(dir: &Path, files: &[PathBuf]) -> Result<(), Failure> {
    crate::io::check_folder(dir, files)
        .map_err(|e| Failure::output(format!("cannot write {}: {e}", dir.display())))
}

/// Writes the folder `dir` with `files` (paths relative to it) all or nothing
/// ([`crate::io::write_folder`]).
pub fn write_folder(dir: &Path, files: Vec<(PathBuf, Vec<u8>)>) -> Result<(), Failure> {
    crate::io::write_folder(dir, &files)
        .map_err(|e| Failure::output(format!("cannot write {}: {e}", dir.display())))
}

/// The table of `runs`: case, camera, final H, covered %, H decreases, steps, evaluations of
/// the right-hand side, events, reversals of the ground velocity (%), why the run stopped, the
/// time it stopped at and seconds.
pub fn table(runs: &[RunRow]) -> String {
    let mut out = format!(
        "{:<4}  {:<8}  {:>10}  {:>9}  {:>11}  {:>6}  {:>6}  {:>6}  {:>10}  {:<10}  {:>8}  {:>7}\n",
        "case",
        "camera",
        "final H",
        "covered %",
        "H decreases",
        "steps",
        "evals",
        "events",
        "reversal %",
        "stop",
        "t (s)",
        "seconds"
    );
    for r in runs {
        let _ = writeln!(
            out,
            "{:<4}  {:<8}  {:>10.6}  {:>9.2}  {:>11}  {:>6}  {:>6}  {:>6}  {:>10.2}  {:<10}  {:>8.2}  {:>7.2}",
            r.case.unwrap_or("-"),
            r.camera,
            r.final_h,
            100.0 * r.covered_fraction,
            r.h_decreases,
            r.steps,
            r.evaluations,
            r.events,
            100.0 * r.reversal_fraction,
            r.stop,
            r.end_time,
            r.seconds
        );
    }
    out
}

/// With `--certify`, a line per run of `runs`: its steps' classes and ascent certificates.
pub fn certification_lines(runs: &[RunRow]) -> String {
    let mut out = String::new();
    for r in runs {
        let Some(c) = r.certify else { continue };
        let (s, a) = (c.step_classes, c.ascent_certificates);
        let _ = writeln!(
            out,
            "{}{}: steps proven ascent {}, proven non-decrease {}, undecided {}, proven decrease \
             {}, not certified {}; direction proven ascent {}, proven descent {}, undecided {}, \
             not certified {}",
            r.case.map_or(String::new(), |c| format!("{c}-")),
            r.camera,
            s.proven_ascent,
            s.proven_non_decrease,
            s.undecided,
            s.proven_decrease,
            s.not_certified,
            a.proven,
            a.proven_descent,
            a.undecided,
            a.not_certified
        );
        if let Some(m) = c.certified_acceptance {
            let _ = writeln!(
                out,
                "  refused step lengths: {} computed decrease, {} proven decrease, {} undecided \
                 (of {} proposed, {} enclosed, {} refined at 128 bits, {} at 512)",
                m.refused_computed_decrease,
                m.refused_proven_decrease,
                m.refused_undecided,
                m.proposals,
                m.enclosed,
                m.refined_128,
                m.refined_512
            );
        }
    }
    out
}
