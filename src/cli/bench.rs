//! `ptzcov bench`: quick median timings of the kernel, the arrangement, the full control step
//! and the paper's polygon-clipping method, for scripts (`--json`) or as a table.

use super::Failure;
use crate::benchmark::{Report, launched, quick};
use clap::Args;
use std::fmt::Write;
use std::path::PathBuf;

/// Arguments of `ptzcov bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Print the report as JSON.
    #[arg(long)]
    pub json: bool,
    /// Folder holding case_study_I.json and case_study_II.json [default: the crate's data/]
    #[arg(long, value_name = "DIR")]
    pub data: Option<PathBuf>,
    /// Measure only a launched swarm of N agents in this process and print it as JSON (what
    /// `bench` runs in a child process per size, so that each peak memory is its own).
    #[arg(long, value_name = "N", hide = true)]
    pub launched_one: Option<usize>,
}

fn table(r: &Report) -> String {
    let mut t = String::new();
    let _ = writeln!(
        t,
        "kernel: {:.0} ns per random pair, exact fallback on {:.2} %",
        r.kernel_pair_ns,
        100.0 * r.exact_fallback_fraction
    );
    let _ = writeln!(t, "{:<22} {:>8} {:>12}", "arrangement", "n", "seconds");
    for a in &r.arrangement {
        let _ = writeln!(t, "{:<22} {:>8} {:>12.6}", "", a.n, a.seconds);
    }
    let _ = writeln!(t, "{:<22} {:>8} {:>12}", "step", "n", "seconds");
    for s in &r.step {
        let _ = writeln!(t, "{:<22} {:>8} {:>12.6}", "", s.n, s.seconds);
    }
    let _ = writeln!(
        t,
        "{:<22} {:>8} {:>12} {:>12} {:>10} {:>10}",
        "polygon baseline", "vertices", "seconds", "exact (s)", "ratio", "rel error"
    );
    for b in &r.polygon_baseline {
        let _ = writeln!(
            t,
            "{:<22} {:>8} {:>12.6} {:>12.6} {:>10.0} {:>10.2e}",
            b.scenario,
            b.vertices,
            b.seconds,
            b.exact_seconds,
            b.seconds / b.exact_seconds,
            b.rel_error
        );
    }
    let _ = writeln!(
        t,
        "{:<22} {:>12} {:>16} {:>16}",
        "kernel", "pair (ns)", "arr. 1000 (s)", "wrong / cases"
    );
    for k in &r.kernels {
        let wrong = format!("{} / {}", k.wrong.len(), k.degenerate_arrangements);
        let times = format!("{:>12.0} {:>16.6}", k.pair_ns, k.arrangement_1000_seconds);
        let _ = writeln!(
            t,
            "{:<22} {times} {wrong:>16} {}",
            k.kernel,
            k.wrong.join(" ")
        );
    }
    let _ = writeln!(
        t,
        "{:<22} {:>8} {:>12} {:>12} {:>10}",
        "certified step", "n", "seconds", "plain (s)", "ratio"
    );
    for c in &r.certified_step {
        let _ = writeln!(
            t,
            "{:<22} {:>8} {:>12.6} {:>12.6} {:>10.2}",
            "",
            c.n,
            c.seconds,
            c.plain_seconds,
            c.seconds / c.plain_seconds
        );
    }
    let _ = writeln!(
        t,
        "{:<22} {:>8} {:>12} {:>12} {:>12} {:>14}",
        "launched", "n", "step (s)", "eval (s)", "peak (MB)", "full arr. (s)"
    );
    for l in &r.launched {
        let full = l
            .full_arrangement_seconds
            .map_or("too large".to_string(), |s| format!("{s:.6}"));
        let _ = writeln!(
            t,
            "{:<22} {:>8} {:>12.6} {:>12.6} {:>12.1} {:>14}",
            "",
            l.n,
            l.step_seconds,
            l.eval_seconds,
            l.peak_bytes as f64 / 1e6,
            full
        );
    }
    let b = &r.arrangement_bytes;
    let _ = writeln!(
        t,
        "arrangement records: {:.0} bytes per vertex, {:.0} per sub-arc",
        b.per_vertex, b.per_edge
    );
    t
}

/// Runs `bench`: loads the case studies, times everything, prints the report.
pub fn run(args: &BenchArgs) -> Result<(), Failure> {
    if let Some(n) = args.launched_one {
        let one = launched::measure_one(n, launched::ArrangementBytes::measure());
        return super::print(&super::to_json(&one)?);
    }
    let data = args
        .data
        .clone()
        .unwrap_or_else(|| std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data"));
    let mut cases = Vec::new();
    for (name, file) in super::reproduce::CASES {
        cases.push((
            format!("case_study_{name}"),
            super::load(&data.join(file))?.swarm,
        ));
    }
    let mut report = quick(&cases).map_err(|e| Failure::bad_input(vec![e]))?;
    let exe = std::env::current_exe()
        .map_err(|e| Failure::output(format!("cannot find the ptzcov binary: {e}")))?;
    report.launched = launched::measure_all(&exe).map_err(Failure::output)?;
    super::print(&if args.json {
        super::to_json(&report)?
    } else {
        table(&report)
    })
}
