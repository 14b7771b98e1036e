//! Regression tests: commands. The scenario files are copies of the reproducers of
//! `../shared/cases/` (section 2 and 6 of the issue), in `tests/regressions/cases/`.

#[path = "../cli/mod.rs"]
mod cli;

use cli::{bad_input, data, listing, run, scratch};
use ptzcov::cli::eval::check_report;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// A reproducer.
fn case(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/regressions/cases")
        .join(name)
}

fn text(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// `eval --json` of `file` must be refused as bad input with one `error: FIELD: …` line per
/// message in `expect` (each a prefix), and print nothing.
fn assert_refused(file: &Path, expect: &[&str]) {
    let stderr = bad_input(&["eval", text(file), "--json"]);
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), expect.len(), "{stderr}");
    for (line, want) in lines.iter().zip(expect) {
        assert!(line.starts_with(&format!("error: {want}")), "{line}");
        assert!(
            line.contains("supported"),
            "names the supported range: {line}"
        );
    }
}

#[test]
fn tilt_limits_too_small_for_a_finite_gradient_are_rejected_naming_h_max() {
    for name in ["hmax_1e-300.json", "hmax_1e-308.json", "hmax_5e-324.json"] {
        assert_refused(&case(name), &["agents[0].h_max: h_max = "]);
    }
    let stderr = bad_input(&["eval", text(&case("hmax_1e-300.json")), "--json"]);
    assert!(stderr.contains("so here h_max ≥ 2.64e-300"), "{stderr}");
}

#[test]
fn altitudes_beyond_the_footprint_range_are_rejected_naming_z_max() {
    for name in ["zmax_maxf64.json", "z_1e308_null_H.json"] {
        assert_refused(&case(name), &["agents[0].z_max: "]);
    }
}

#[test]
fn region_coordinates_beyond_1e150_are_rejected_naming_each_one() {
    for name in ["region_1e154_null_area.json", "region_1e155_null_area.json"] {
        let at = [
            "region[1][0]: ",
            "region[2][0]: ",
            "region[2][1]: ",
            "region[3][1]: ",
        ];
        assert_refused(&case(name), &at);
    }
}

#[test]
fn the_quality_of_a_tiny_tilt_range_is_finite_with_a_gradient_inside_the_supported_range() {
    // h_max = 1e-290 is within the range (∂H/∂h ≤ 1e300); eq. (13) as printed divides by
    // h_max⁴, which underflows to 0, and gives NaN.
    let mut v: Value =
        serde_json::from_str(&std::fs::read_to_string(case("hmax_1e-300.json")).unwrap()).unwrap();
    v["agents"][0]["h_max"] = serde_json::json!(1e-290);
    // A step of dt·K_h·∂H/∂h must stay within 1e150 too: the tilt gain goes with the range.
    v["simulation"]["gains"]["h"] = serde_json::json!(1e-141);
    let dir = scratch("tiny_tilt_range");
    let file = dir.join("s.json");
    std::fs::write(&file, v.to_string()).unwrap();
    let out = cli::success(&["eval", text(&file), "--json"]);
    check_report(&out).unwrap();
    let report: Value = serde_json::from_str(&out).unwrap();
    assert!(report["agents"][0]["quality"].as_f64().unwrap() > 0.0);
}

#[test]
fn a_chart_of_h_near_the_smallest_double_does_not_panic() {
    let dir = scratch("chart_tiny_h");
    let out = dir.join("out");
    let input = case("panic_objective_chart.json");
    let args = ["simulate", text(&input), "--out", text(&out)];
    cli::success(&[&args[..], &["--t-final", "0.5", "--quiet"]].concat());
    let svg = std::fs::read_to_string(out.join("objective.svg")).unwrap();
    assert!(svg.starts_with("<svg ") && !svg.contains("NaN") && !svg.contains("inf"));
    // H is tiny (a 1e-308 bump) but must be that of the final state: eval of final.json agrees.
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let final_h = summary["final_H"].as_f64().expect("a number");
    let report: Value = serde_json::from_str(&cli::success(&[
        "eval",
        text(&out.join("final.json")),
        "--json",
    ]))
    .unwrap();
    assert!(final_h > 0.0 && final_h < 1e-300, "{final_h}");
    assert_eq!(report["H"].as_f64(), Some(final_h));
}

#[test]
fn a_time_step_too_small_to_advance_time_is_a_validation_error() {
    for name in ["region_no_agents_dt_5e-324.json", "caseI_dt_5e-324.json"] {
        let dir = scratch("dt_5e-324");
        let out = dir.join("out");
        let input = case(name);
        let args = [
            "simulate",
            text(&input),
            "--out",
            text(&out),
            "--t-final",
            "0.5",
        ];
        let stderr = bad_input(&args);
        assert!(
            stderr.starts_with("error: simulation.dt: 5e-324 s gives inf steps"),
            "{stderr}"
        );
        assert!(stderr.contains("supported: at most 1e6 steps"), "{stderr}");
        assert!(!out.exists());
    }
    // --t-final is held to the same limit.
    let case_i = data("case_study_I.json");
    let args = [
        "simulate",
        text(&case_i),
        "--out",
        "unused",
        "--t-final",
        "1e6",
    ];
    let stderr = bad_input(&args);
    assert!(
        stderr.starts_with("error: --t-final: with simulation.dt = 1e-1 s gives 1e7 steps"),
        "{stderr}"
    );
}

#[test]
fn a_tiny_time_step_is_never_reported_as_converged() {
    let file = case("dt_1e-20_false_converged.json");
    let stderr = bad_input(&["eval", text(&file), "--json"]);
    assert!(
        stderr.starts_with("error: simulation.dt: 1e-20 s gives 6e21 steps"),
        "{stderr}"
    );
    // Within the step limit, steps of 1e-20 change no state but are not convergence.
    let dir = scratch("tiny_dt");
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
    v["simulation"]["t_final"] = serde_json::json!(1e-19);
    let small = dir.join("small.json");
    std::fs::write(&small, v.to_string()).unwrap();
    let out = dir.join("out");
    cli::success(&[
        "simulate",
        text(&small),
        "--out",
        text(&out),
        "--mode",
        "fixed",
        "--quiet",
    ]);
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["stop"], "final_time");
    assert_eq!(summary["steps"], 10);
}

#[test]
fn an_output_folder_with_other_content_is_refused_and_nothing_is_written() {
    let dir = scratch("foreign_output");
    let out = dir.join("o");
    std::fs::create_dir_all(out.join("summary.json")).unwrap();
    let input = case("partial_output_summary_dir.IN.json");
    let input = text(&input);
    let o = run(&["simulate", input, "--out", text(&out), "--quiet"]);
    assert_eq!(o.status.code(), Some(1));
    let stderr = String::from_utf8(o.stderr).unwrap();
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.contains("summary.json is a folder"), "{stderr}");
    assert_eq!(listing(&out), ["summary.json"]);
    assert_eq!(listing(&dir), ["o"], "no temporary folder is left");

    // reproduce refuses before running anything; a file of its own kind is fine, another is not.
    let rep = dir.join("r");
    std::fs::create_dir_all(rep.join("I-ptz").join("notes.txt")).unwrap();
    let args = [
        "reproduce",
        "--out",
        text(&rep),
        "--t-final",
        "0.1",
        "--quiet",
    ];
    let o = run(&args);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("I-ptz/notes.txt is not a file"));
    assert_eq!(listing(&rep.join("I-ptz")), ["notes.txt"]);

    // Nor is a file, or a link to a folder, replaced by a folder.
    let file = dir.join("f");
    std::fs::write(&file, "keep").unwrap();
    let link = dir.join("l");
    std::os::unix::fs::symlink(&rep, &link).unwrap();
    for (out, kind) in [(&file, "a regular file"), (&link, "a symbolic link")] {
        let o = run(&["simulate", input, "--out", text(out), "--quiet"]);
        assert_eq!(o.status.code(), Some(1));
        let stderr = String::from_utf8(o.stderr).unwrap();
        assert!(
            stderr.contains(&format!("it exists and is {kind}, not a folder")),
            "{stderr}"
        );
    }
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "keep");
}

#[test]
fn a_rerun_replaces_its_own_previous_output() {
    let dir = scratch("rerun");
    let out = dir.join("out");
    let case_i = data("case_study_I.json");
    let args = ["simulate", text(&case_i), "--out", text(&out), "--quiet"];
    cli::success(&[&args[..], &["--t-final", "0.2"]].concat());
    cli::success(&[&args[..], &["--t-final", "0.3"]].concat());
    let csv = std::fs::read_to_string(out.join("objective.csv")).unwrap();
    assert!(csv.lines().last().unwrap().starts_with("0.3"), "{csv}");
    assert_eq!(listing(&dir), ["out"]);
}

/// A run of case study II long enough to be killed midway.
fn long_run(out: &Path) -> std::process::Child {
    Command::new(env!("CARGO_BIN_EXE_ptzcov"))
        .args([
            "simulate",
            text(&data("case_study_II.json")),
            "--out",
            text(out),
            "--quiet",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("start ptzcov")
}

/// Whether this process ignores signal number `signal`. Children inherit an ignored signal: a
/// background job of a non-interactive shell ignores SIGINT, so there `kill -INT` cannot stop
/// the run (found when `cargo test` ran as such a job).
fn ignored(signal: u32) -> bool {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    (status.lines())
        .find_map(|l| l.strip_prefix("SigIgn:"))
        .and_then(|mask| u64::from_str_radix(mask.trim(), 16).ok())
        .is_some_and(|mask| mask & (1 << (signal - 1)) != 0)
}

#[test]
fn a_killed_run_leaves_no_output_and_the_next_run_cleans_up() {
    for (signal, number) in [("INT", 2), ("TERM", 15), ("KILL", 9)] {
        if ignored(number) {
            eprintln!("SIG{signal} is ignored by this process and its children: not sent");
            continue;
        }
        let dir = scratch(&format!("killed_{signal}"));
        let out = dir.join("out");
        let mut child = long_run(&out);
        std::thread::sleep(std::time::Duration::from_millis(300));
        let status = Command::new("kill")
            .args([&format!("-{signal}"), &child.id().to_string()])
            .status()
            .unwrap();
        assert!(status.success());
        assert!(!child.wait().unwrap().success());
        let left = listing(&dir);
        assert!(
            left.iter().all(|n| n.starts_with(".out.ptzcov-tmp.")),
            "{signal}: {left:?}"
        );
    }
    // What a kill while writing leaves: a temporary folder of a process that is gone.
    let dir = scratch("stale");
    let stale = dir.join(".out.ptzcov-tmp.4194999");
    std::fs::create_dir_all(&stale).unwrap();
    std::fs::write(stale.join("trajectory.csv"), "time\n").unwrap();
    let out = dir.join("out");
    let case_i = data("case_study_I.json");
    let args = ["simulate", text(&case_i), "--out", text(&out)];
    cli::success(&[&args[..], &["--t-final", "0.1", "--quiet"]].concat());
    assert_eq!(listing(&dir), ["out"]);
}

#[test]
fn an_svg_is_never_written_over_something_that_is_not_a_regular_file() {
    let dir = scratch("not_regular");
    let target = dir.join("target.svg");
    std::fs::write(&target, "keep").unwrap();
    let link = dir.join("link.svg");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let fifo = dir.join("pipe.svg");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let folder = dir.join("folder.svg");
    std::fs::create_dir(&folder).unwrap();
    let scenario = data("case_study_I.json");
    for (path, kind) in [
        (&link, "a symbolic link"),
        (&fifo, "a named pipe"),
        (&folder, "a folder"),
    ] {
        let o = run(&["eval", text(&scenario), "--svg", text(path)]);
        assert_eq!(o.status.code(), Some(1), "{}", path.display());
        let stderr = String::from_utf8(o.stderr).unwrap();
        assert_eq!(
            stderr,
            format!(
                "error: cannot write {}: it exists and is {kind}; only regular files are replaced\n",
                path.display()
            )
        );
    }
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(std::fs::read_to_string(&target).unwrap(), "keep");
    let kinds: Vec<String> = listing(&dir);
    assert_eq!(kinds, ["folder.svg", "link.svg", "pipe.svg", "target.svg"]);
}

#[test]
fn flag_errors_are_one_line_naming_the_flag_and_the_problem() {
    let good = data("case_study_I.json");
    let g = text(&good);
    let cases: [(&[&str], &str); 7] = [
        (
            &["simulate", g, "--out", "o", "--t-final", "-1"],
            "invalid value '-1' for '--t-final <SECONDS>': -1 is not a positive finite number",
        ),
        (
            &["simulate", g, "--out"],
            "a value is required for '--out <DIR>' but none was supplied",
        ),
        (
            &["simulate", g],
            "the following required arguments were not provided: --out <DIR>",
        ),
        (
            &["eval", g, "--jsn"],
            "unexpected argument '--jsn' found; tip: a similar argument exists: '--json'",
        ),
        (
            &["simulate", g, "--out", "o", "--mode", "bad"],
            "invalid value 'bad' for '--mode <MODE>' [possible values: flow, fixed, monotone]",
        ),
        (&["frob"], "unrecognized subcommand 'frob'"),
        (
            &[],
            "a command is required: one of eval, arrangement, check-gradient, simulate, reproduce, compare-models, bench (ptzcov --help lists them)",
        ),
    ];
    for (args, message) in cases {
        let stderr = bad_input(args);
        assert_eq!(stderr, format!("error: {message}\n"), "{args:?}");
    }
    for flag in ["--help", "--version"] {
        let o = run(&[flag]);
        assert_eq!(o.status.code(), Some(0));
        assert!(o.stderr.is_empty() && !o.stdout.is_empty());
    }
}

#[test]
fn a_utf8_byte_order_mark_is_skipped() {
    let with = case("utf8_bom.json");
    let bytes = std::fs::read(&with).unwrap();
    assert_eq!(&bytes[..3], b"\xef\xbb\xbf");
    let dir = scratch("bom");
    let without = dir.join("plain.json");
    std::fs::write(&without, &bytes[3..]).unwrap();
    let a = cli::success(&["eval", text(&with), "--json"]);
    let b = cli::success(&["eval", text(&without), "--json"]);
    assert_eq!(a, b);
}
