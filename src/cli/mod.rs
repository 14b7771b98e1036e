//! The `ptzcov` command line. Exit codes: 0 success, 1 an output could not be written (or, for
//! `check-gradient`, the check failed), 2 bad input (the scenario or the command line); every
//! error goes to stderr, one line per problem, and nothing goes to stdout.

pub mod arrangement;
pub mod bench;
pub mod check_gradient;
pub mod compare_models;
pub mod eval;
pub mod job;
pub mod reproduce;
pub mod simulate;

use crate::plot::PlotError;
use crate::scenario::Scenario;
use clap::error::ErrorKind;
use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use serde::Serialize;
use std::io::Write;
use std::path::Path;

/// Exit code for bad input: an invalid scenario or command line (clap uses it too).
pub const EXIT_BAD_INPUT: i32 = 2;
/// Exit code when an output file or stdout could not be written.
pub const EXIT_OUTPUT_FAILED: i32 = 1;
/// Exit code of `check-gradient` when some component is outside the tolerance.
pub const EXIT_CHECK_FAILED: i32 = 1;

/// ptzcov: exact geometry for the coverage control law of PTZ-camera swarms under positional
/// uncertainty.
#[derive(Debug, Parser)]
#[command(name = "ptzcov", version)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Evaluate the model at a scenario's agent states: each agent's quality f_i, sensing
    /// ellipse and guaranteed region, gradient of H and neighbours, and the partition into
    /// cells, common regions and the neutral region with its areas and the objective H.
    Eval(eval::EvalArgs),
    /// Build the arrangement of a list of ellipses and print its vertex, edge and face counts
    /// and the build time.
    Arrangement(arrangement::ArrangementArgs),
    /// Check the analytic gradient of H against Richardson-extrapolated finite differences of the
    /// exact H, for every agent and state; exit code 1 if some component is outside the
    /// tolerance.
    CheckGradient(check_gradient::CheckGradientArgs),
    /// Simulate a scenario under the control law and write its trajectory, H(t), final state,
    /// summary and figures into a folder.
    Simulate(simulate::SimulateArgs),
    /// Run the paper's two case studies with PTZ and with downward-facing cameras, write each
    /// run's files and the H(t) figures, and print a table of the results.
    Reproduce(reproduce::ReproduceArgs),
    /// Run both case studies under each combination of camera model and control law (the
    /// paper's model with its printed law, as the authors did; with the exact law; ...) and
    /// write a table of final H, area claimed and truly guaranteed, steps and stop reason.
    CompareModels(compare_models::CompareModelsArgs),
    /// Time the kernel, the arrangement, the full control step and the paper's polygon method
    /// (medians, about 10 s in release); `--json` for scripts.
    Bench(bench::BenchArgs),
}

/// A failed command: its exit code and its messages, one line each.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Failure {
    /// The exit code.
    pub code: i32,
    /// One message per problem, without the `error: ` prefix.
    pub messages: Vec<String>,
}

impl Failure {
    /// A bad-input failure with these messages.
    pub fn bad_input(messages: Vec<String>) -> Self {
        Failure {
            code: EXIT_BAD_INPUT,
            messages,
        }
    }

    /// An output failure with one message.
    pub fn output(message: String) -> Self {
        Failure {
            code: EXIT_OUTPUT_FAILED,
            messages: vec![message],
        }
    }
}

/// Reads and validates a scenario; every problem is a bad-input message.
fn load(path: &Path) -> Result<Scenario, Failure> {
    crate::io::load_scenario(path)
        .map_err(|e| Failure::bad_input(e.problems.iter().map(ToString::to_string).collect()))
}

/// A drawing, or the failure to draw it.
fn drawn(svg: Result<String, PlotError>) -> Result<String, Failure> {
    svg.map_err(|e| Failure::bad_input(vec![format!("cannot draw the scenario: {e}")]))
}

/// Writes `bytes` to `path` atomically.
fn write(path: &Path, bytes: &[u8]) -> Result<(), Failure> {
    crate::io::write_atomic(path, bytes)
        .map_err(|e| Failure::output(format!("cannot write {}: {e}", path.display())))
}

/// Parses a command-line number that must be positive and finite (tolerances, times).
fn positive_finite(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
        Ok(_) => Err(format!("{text} is not a positive finite number")),
        Err(e) => Err(format!("`{text}` is not a number: {e}")),
    }
}

/// `value` as pretty JSON with a final newline.
fn to_json(value: &impl Serialize) -> Result<String, Failure> {
    serde_json::to_string_pretty(value)
        .map(|text| text + "\n")
        .map_err(|e| Failure::output(format!("cannot format the report: {e}")))
}

/// The path of the first `null` in `v` (a number that was not finite), e.g. `agents[0].quality`.
fn first_null(v: &serde_json::Value, path: &str) -> Option<String> {
    use serde_json::Value;
    match v {
        Value::Null => Some(path.to_string()),
        Value::Array(items) => items
            .iter()
            .enumerate()
            .find_map(|(i, x)| first_null(x, &format!("{path}[{i}]"))),
        Value::Object(map) => map.iter().find_map(|(k, x)| {
            let p = if path.is_empty() {
                k.clone()
            } else {
                format!("{path}.{k}")
            };
            first_null(x, &p)
        }),
        _ => None,
    }
}

/// `value` as pretty JSON, refused if a number in it is not finite (serde_json would write
/// `null`): validation's supported ranges are meant to rule that out, and this is the check
/// that they did.
fn finite_json(value: &impl Serialize) -> Result<String, Failure> {
    let tree = serde_json::to_value(value)
        .map_err(|e| Failure::output(format!("cannot format the report: {e}")))?;
    match first_null(&tree, "") {
        Some(path) => Err(Failure::bad_input(vec![format!(
            "{path} is not a finite number: the scenario is outside the range the model can be \
             evaluated in (please report it, with the scenario)"
        )])),
        None => to_json(value),
    }
}

/// Writes `text` to stdout.
fn print(text: &str) -> Result<(), Failure> {
    std::io::stdout()
        .lock()
        .write_all(text.as_bytes())
        .map_err(|e| Failure::output(format!("cannot write to stdout: {e}")))
}

/// Parses `args` (the program name first). `--help` and `--version` come back as errors of
/// their kinds; every value may start with `-` when it is a number (`--t-final -1` is a negative
/// value, reported as such, not an unknown flag).
pub fn parse<I, T>(args: I) -> Result<Cli, clap::Error>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let command = Cli::command().mut_subcommands(|c| c.allow_negative_numbers(true));
    let matches = command.try_get_matches_from(args)?;
    Cli::from_arg_matches(&matches)
}

/// A command-line error as one line without the `error: ` prefix: clap's message with its tips
/// and value lists folded in, and no usage block.
///
/// ```
/// let e = ptzcov::cli::parse(["ptzcov", "simulate", "s.json", "--out"]).unwrap_err();
/// assert_eq!(
///     ptzcov::cli::one_line(&e),
///     "a value is required for '--out <DIR>' but none was supplied"
/// );
/// ```
pub fn one_line(e: &clap::Error) -> String {
    if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
        let names: Vec<String> = Cli::command()
            .get_subcommands()
            .map(|c| c.get_name().to_string())
            .collect();
        return format!(
            "a command is required: one of {} (ptzcov --help lists them)",
            names.join(", ")
        );
    }
    let text = e.render().to_string();
    let body = text.split("\n\nUsage:").next().unwrap_or(&text);
    let body = body
        .split("\n\nFor more information")
        .next()
        .unwrap_or(body);
    let mut line = String::new();
    for part in body.lines().map(str::trim).filter(|l| !l.is_empty()) {
        let part = part.strip_prefix("error: ").unwrap_or(part);
        if !line.is_empty() {
            let glue = line.ends_with(':') || part.starts_with('[');
            line.push_str(if glue { " " } else { "; " });
        }
        line.push_str(part);
    }
    line
}

/// Runs the command line of this process and returns the exit code.
pub fn run() -> i32 {
    let cli = match parse(std::env::args_os()) {
        Ok(cli) => cli,
        Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => {
            let _ = e.print();
            return 0;
        }
        Err(e) => {
            let _ = writeln!(std::io::stderr().lock(), "error: {}", one_line(&e));
            return EXIT_BAD_INPUT;
        }
    };
    let result = match &cli.command {
        Command::Eval(args) => eval::run(args),
        Command::Arrangement(args) => arrangement::run(args),
        Command::CheckGradient(args) => check_gradient::run(args),
        Command::Simulate(args) => simulate::run(args),
        Command::Reproduce(args) => reproduce::run(args),
        Command::CompareModels(args) => compare_models::run(args),
        Command::Bench(args) => bench::run(args),
    };
    match result {
        Ok(()) => 0,
        Err(failure) => {
            let mut stderr = std::io::stderr().lock();
            for m in &failure.messages {
                let _ = writeln!(stderr, "error: {m}");
            }
            failure.code
        }
    }
}
