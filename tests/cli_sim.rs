//! `simulate` and `reproduce` through the command line: every file is written and consistent
//! with the others, the final state loads again, every recorded state keeps the constraints, H
//! never decreases on accepted steps in flow and monotone modes and fixed mode counts its decreases,
//! flow mode samples a grid shared by runs at different tolerances, the same input gives the
//! same bytes, and bad input writes nothing.

use ptzcov::coverage::{AgentState, CameraMode, Swarm};
use ptzcov::io::load_scenario;
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

mod cli;
use cli::{bad_input, data, keys, listing, scratch, success};

/// The files of one run's folder.
const RUN_FILES: [&str; 7] = [
    "final.json",
    "final.svg",
    "initial.svg",
    "objective.csv",
    "summary.json",
    "trajectory.csv",
    "trajectory.json",
];

/// `simulate` of a shipped scenario into `dir`, with extra arguments.
fn simulate(name: &str, dir: &Path, extra: &[&str]) -> String {
    let scenario = data(name);
    let mut args = vec![
        "simulate",
        scenario.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ];
    args.extend(extra);
    success(&args)
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn json(path: &Path) -> Value {
    serde_json::from_str(&read(path)).expect("JSON")
}

/// A CSV file: its header and its rows of numbers.
fn csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = read(path);
    let mut lines = text.lines();
    let header = lines
        .next()
        .expect("a header")
        .split(',')
        .map(String::from)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse().expect("a number")).collect())
        .collect();
    (header, rows)
}

/// The agents' states in one trajectory row.
fn states(row: &[f64]) -> Vec<AgentState> {
    row[1..]
        .chunks(6)
        .map(|c| AgentState::from_array(c.try_into().unwrap()))
        .collect()
}

/// Every state of every recorded step within its limits, q in Ω.
fn assert_constraints(swarm: &Swarm, rows: &[Vec<f64>]) {
    for row in rows {
        let t = row[0];
        for (a, s) in swarm.agents.iter().zip(states(row)) {
            let l = &a.limits;
            assert!(
                swarm.region.contains([s.x, s.y]),
                "q = ({}, {}) outside Ω at t = {t}",
                s.x,
                s.y
            );
            assert!(l.z_min <= s.z && s.z <= l.z_max, "z = {} at t = {t}", s.z);
            assert!(s.h.abs() < l.h_max, "h = {} at t = {t}", s.h);
            assert!(
                l.delta_min <= s.delta && s.delta <= l.delta_max,
                "δ = {} at t = {t}",
                s.delta
            );
        }
    }
}

/// The H column of objective.csv.
fn objective(dir: &Path) -> Vec<f64> {
    let (header, rows) = csv(&dir.join("objective.csv"));
    assert_eq!(header, ["time", "H", "covered_area", "step_length"]);
    rows.iter().map(|r| r[1]).collect()
}

fn decreases(h: &[f64]) -> usize {
    h.windows(2).filter(|w| w[1] < w[0]).count()
}

/// Checks one run's folder: the files, their agreement with each other and with the scenario,
/// the constraints, and H never decreasing in monotone mode. Returns the summary.
fn assert_run(dir: &Path, scenario: &Path, camera: &str, mode: &str) -> Value {
    let sc = load_scenario(scenario).expect("the input loads");
    let n = sc.swarm.agents.len();
    let (header, rows) = csv(&dir.join("trajectory.csv"));
    let mut expected = vec!["time".to_string()];
    for i in 0..n {
        expected.extend(["x", "y", "z", "theta", "h", "delta"].map(|s| format!("{s}{i}")));
    }
    assert_eq!(header, expected);
    assert!(rows.iter().all(|r| r.len() == 1 + 6 * n));
    assert_constraints(&sc.swarm, &rows);
    if camera == "downward" {
        assert!(rows.iter().all(|r| states(r).iter().all(|s| s.h == 0.0)));
    }

    // The JSON trajectory holds the same numbers.
    let traj = json(&dir.join("trajectory.json"));
    assert_eq!(keys(&traj), ["agents", "time"]);
    let times: Vec<f64> = traj["time"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(times, rows.iter().map(|r| r[0]).collect::<Vec<_>>());
    for (i, a) in traj["agents"].as_array().unwrap().iter().enumerate() {
        assert_eq!(keys(a), ["delta", "h", "theta", "x", "y", "z"]);
        for (k, name) in ["x", "y", "z", "theta", "h", "delta"].iter().enumerate() {
            let series: Vec<f64> = a[name]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            assert_eq!(
                series,
                rows.iter().map(|r| r[1 + 6 * i + k]).collect::<Vec<_>>()
            );
        }
    }

    // final.json loads again: the input file (made downward-facing for a downward run) with the
    // last recorded states.
    let mut input = sc.file.clone();
    if camera == "downward" {
        input.camera = CameraMode::Downward;
    }
    let last = input.with_states(&states(rows.last().unwrap())).unwrap();
    let fin = load_scenario(&dir.join("final.json")).expect("final.json loads");
    assert_eq!(fin.file, last);
    assert_eq!(fin.file.camera.name(), camera);

    let h = objective(dir);
    assert_eq!(h.len(), rows.len());
    let summary = json(&dir.join("summary.json"));
    let mut expected_keys = vec![
        "camera",
        "covered_fraction",
        "end_time",
        "evaluations",
        "events",
        "final_H",
        "ground_motion",
        "h_decreases",
        "initial_H",
        "inside_region_final",
        "integrator",
        "kernel_counters",
        "largest_output_decrease",
        "mode",
        "output_h_decreases",
        "overlapping_final",
        "rejected_steps",
        "reversal_fraction",
        "seconds",
        "steps",
        "stop",
    ];
    if summary.get("case").is_some() {
        expected_keys.insert(1, "case");
    }
    if mode == "flow" {
        expected_keys.push("tolerances");
    }
    assert_eq!(keys(&summary), expected_keys);
    assert_eq!(summary["camera"], camera);
    assert_eq!(summary["mode"], mode);
    assert_eq!(summary["initial_H"].as_f64(), Some(h[0]));
    assert_eq!(summary["final_H"].as_f64(), Some(*h.last().unwrap()));
    assert_eq!(summary["end_time"].as_f64(), Some(rows.last().unwrap()[0]));
    let integrator = &summary["integrator"];
    assert_eq!(summary["steps"], integrator["accepted"]);
    assert_eq!(summary["evaluations"], integrator["evaluations"]);
    let output_decreases = Some(decreases(&h) as u64);
    assert_eq!(summary["output_h_decreases"].as_u64(), output_decreases);
    if mode == "flow" {
        // The output grid: multiples of --output-dt, then the end.
        let dt = summary["tolerances"]["output_dt"].as_f64().unwrap();
        for (k, r) in rows.iter().enumerate().take(rows.len() - 1) {
            assert_eq!(r[0], k as f64 * dt);
        }
        assert_eq!(summary["h_decreases"].as_u64(), Some(0));
    } else {
        assert_eq!(summary["steps"].as_u64(), Some(rows.len() as u64 - 1));
        assert_eq!(summary["h_decreases"].as_u64(), output_decreases);
    }
    let motion = &summary["ground_motion"];
    assert_eq!(summary["reversal_fraction"], motion["reversal_fraction"]);
    assert_eq!(motion["path_length"].as_array().unwrap().len(), n);
    let covered = summary["covered_fraction"].as_f64().unwrap();
    assert!(covered > 0.0 && covered <= 1.0);
    if mode == "monotone" {
        assert_eq!(decreases(&h), 0, "H decreased in monotone mode");
    }
    for figure in ["initial.svg", "final.svg"] {
        let svg = read(&dir.join(figure));
        assert!(svg.starts_with("<svg ") && svg.contains(r#"stroke="red""#));
    }
    // One blue ground track per agent on the final figure only.
    let tracks = |f: &str| read(&dir.join(f)).matches(r#"stroke="blue""#).count();
    assert_eq!((tracks("initial.svg"), tracks("final.svg")), (0, n));
    summary
}

#[test]
fn simulate_writes_every_file_consistently() {
    let dir = scratch("simulate");
    let stdout = simulate("case_study_I.json", &dir, &["--t-final", "2"]);
    let mut expected: Vec<&str> = RUN_FILES.to_vec();
    expected.push("objective.svg");
    expected.sort_unstable();
    assert_eq!(listing(&dir), expected);
    let summary = assert_run(&dir, &data("case_study_I.json"), "ptz", "flow");
    assert!(summary.get("case").is_none());
    // The default tolerances and output grid: 10⁻⁶ and the scenario's dt.
    let tolerances = &summary["tolerances"];
    assert_eq!(keys(tolerances), ["atol", "output_dt", "rtol"]);
    assert_eq!(tolerances["rtol"].as_f64(), Some(1e-6));
    assert_eq!(tolerances["atol"].as_f64(), Some(1e-6));
    assert_eq!(tolerances["output_dt"].as_f64(), Some(0.1));
    let times = csv(&dir.join("trajectory.csv")).1;
    assert!(
        (times.last().unwrap()[0] - 2.0).abs() < 1e-9,
        "ran to --t-final"
    );
    let svg = read(&dir.join("objective.svg"));
    assert!(svg.contains(">t (s)</text>") && svg.contains(">H</text>"));
    // The table: a header and one row.
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 2, "{stdout}");
    assert!(lines[0].starts_with("case") && lines[1].starts_with("-     ptz"));
}

#[test]
fn case_study_ii_keeps_the_constraints_and_never_decreases_h() {
    let dir = scratch("case_ii");
    simulate(
        "case_study_II.json",
        &dir,
        &["--t-final", "1.5", "--quiet", "--mode", "monotone"],
    );
    assert_run(&dir, &data("case_study_II.json"), "ptz", "monotone");
}

/// `--record steps` adds steps.csv, the integrator's accepted steps; two runs at different
/// tolerances share the output grid (`--output-dt`), so their rows compare one for one.
#[test]
fn flow_records_its_steps_and_samples_a_common_grid() {
    let (a, b) = (scratch("flow_a"), scratch("flow_b"));
    let common = ["--t-final", "2", "--output-dt", "0.05", "--record", "steps"];
    for (dir, tol) in [(&a, "1e-4"), (&b, "1e-7")] {
        let mut args = common.to_vec();
        args.extend(["--rtol", tol]);
        simulate("case_study_I.json", dir, &args);
    }
    let summary = assert_run(&a, &data("case_study_I.json"), "ptz", "flow");
    assert_eq!(summary["tolerances"]["rtol"].as_f64(), Some(1e-4));
    assert_eq!(summary["tolerances"]["atol"].as_f64(), Some(1e-4));
    let (ra, rb) = (
        csv(&a.join("trajectory.csv")).1,
        csv(&b.join("trajectory.csv")).1,
    );
    assert_eq!(ra.len(), 41);
    assert!(ra.iter().zip(&rb).all(|(x, y)| x[0] == y[0]));
    // Loose and tight runs agree to about the loose tolerance, and differ.
    let diff = ra
        .iter()
        .zip(&rb)
        .flat_map(|(x, y)| x[1..].iter().zip(&y[1..]).map(|(p, q)| (p - q).abs()))
        .fold(0.0, f64::max);
    assert!(diff > 0.0 && diff < 1e-2, "{diff}");
    let (header, steps) = csv(&a.join("steps.csv"));
    assert_eq!(header[..4], ["time", "step_length", "H", "covered_area"]);
    assert_eq!(steps.len() as u64, summary["steps"].as_u64().unwrap() + 1);
    assert!(
        steps
            .windows(2)
            .all(|w| w[1][0] > w[0][0] && w[1][2] >= w[0][2])
    );
    assert_eq!(steps.last().unwrap()[0], 2.0);
}

#[test]
fn fixed_mode_counts_the_decreases_of_its_objective_column() {
    let dir = scratch("fixed");
    simulate(
        "case_study_I.json",
        &dir,
        &["--t-final", "3", "--mode", "fixed"],
    );
    let summary = assert_run(&dir, &data("case_study_I.json"), "ptz", "fixed");
    // Fixed steps of dt: one row per 0.1 s.
    assert_eq!(summary["steps"].as_u64(), Some(30));
    assert_eq!(summary["rejected_steps"].as_u64(), Some(0));
    // With these gains some explicit steps overshoot, so the count is not trivially 0.
    assert!(summary["h_decreases"].as_u64().unwrap() > 0);
}

/// The file with every `"seconds": …` value replaced, the one value that differs between runs.
fn masked(text: &str) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(at) = rest.find("\"seconds\": ") {
        let (head, tail) = rest.split_at(at + "\"seconds\": ".len());
        out.push_str(head);
        out.push('#');
        let end = tail.find([',', '\n']).unwrap_or(tail.len());
        rest = &tail[end..];
    }
    out + rest
}

/// Every file under `dir` (recursively) with its bytes, `seconds` masked.
fn contents(dir: &Path) -> BTreeMap<PathBuf, String> {
    let mut out = BTreeMap::new();
    for name in listing(dir) {
        let path = dir.join(&name);
        if path.is_dir() {
            for (p, c) in contents(&path) {
                out.insert(Path::new(&name).join(p), c);
            }
        } else {
            out.insert(PathBuf::from(name), masked(&read(&path)));
        }
    }
    out
}

#[test]
fn the_same_input_gives_the_same_bytes() {
    let (a, b) = (scratch("same_a"), scratch("same_b"));
    for dir in [&a, &b] {
        simulate("case_study_I.json", dir, &["--t-final", "1"]);
    }
    let (ca, cb) = (contents(&a), contents(&b));
    assert_eq!(ca.len(), 8);
    assert_eq!(ca, cb);
    assert!(ca[Path::new("summary.json")].contains("\"seconds\": #,"));
}

#[test]
fn reproduce_writes_four_runs_the_figures_and_the_summary() {
    let dir = scratch("reproduce");
    let out = dir.join("out");
    let stdout = success(&[
        "reproduce",
        "--out",
        out.to_str().unwrap(),
        "--t-final",
        "3",
    ]);
    assert_eq!(
        listing(&out),
        [
            "I-downward",
            "I-objective.svg",
            "I-ptz",
            "II-downward",
            "II-objective.svg",
            "II-ptz",
            "summary.json"
        ]
    );
    let summary = json(&out.join("summary.json"));
    assert_eq!(keys(&summary), ["ptz_over_downward", "runs"]);
    let runs = summary["runs"].as_array().unwrap();
    let order: Vec<(&str, &str)> = runs
        .iter()
        .map(|r| (r["case"].as_str().unwrap(), r["camera"].as_str().unwrap()))
        .collect();
    assert_eq!(
        order,
        [
            ("I", "ptz"),
            ("I", "downward"),
            ("II", "ptz"),
            ("II", "downward")
        ]
    );
    let lines: Vec<&str> = stdout.lines().collect();
    assert!(lines[0].starts_with("case  camera") && lines[0].contains("covered %"));
    for (k, r) in runs.iter().enumerate() {
        assert_eq!(
            keys(r),
            [
                "camera",
                "case",
                "covered_fraction",
                "end_time",
                "evaluations",
                "events",
                "final_H",
                "h_decreases",
                "initial_H",
                "inside_region_final",
                "mode",
                "overlapping_final",
                "reversal_fraction",
                "seconds",
                "steps",
                "stop"
            ]
        );
        let (case, camera) = order[k];
        let folder = out.join(format!("{case}-{camera}"));
        assert_eq!(listing(&folder), RUN_FILES);
        let scenario = data(if case == "I" {
            "case_study_I.json"
        } else {
            "case_study_II.json"
        });
        let own = assert_run(&folder, &scenario, camera, "flow");
        assert_eq!(own["case"], case);
        for key in keys(r) {
            assert_eq!(r[key], own[key], "{case}-{camera}: {key}");
        }
        // The table's row: case, camera, final H, …, steps, evaluations, events, …, stop.
        let cells: Vec<&str> = lines[1 + k].split_whitespace().collect();
        assert_eq!(cells[..2], [case, camera]);
        assert_eq!(cells[5], r["steps"].to_string());
        assert_eq!(cells[6], r["evaluations"].to_string());
        assert_eq!(cells[7], r["events"].to_string());
        assert_eq!(cells[9], r["stop"].as_str().unwrap());
        let final_h: f64 = cells[2].parse().unwrap();
        assert!((final_h - r["final_H"].as_f64().unwrap()).abs() < 1e-6);
    }
    let ratios = &summary["ptz_over_downward"];
    assert_eq!(keys(ratios), ["I", "II"]);
    for (case, pair) in ["I", "II"].iter().zip(runs.chunks(2)) {
        let ratio = pair[0]["final_H"].as_f64().unwrap() / pair[1]["final_H"].as_f64().unwrap();
        assert_eq!(ratios[case].as_f64(), Some(ratio));
        assert!(stdout.contains(&format!(
            "case {case}: final H with PTZ / downward-facing = {ratio:.4}"
        )));
        let svg = read(&out.join(format!("{case}-objective.svg")));
        assert!(svg.contains(">PTZ</text>") && svg.contains(">downward-facing</text>"));
        assert!(svg.contains(">t (s)</text>") && svg.contains(">H</text>"));
        // Two curves, PTZ solid black and downward dashed red, each also in the legend.
        let curve = |style: &str| {
            svg.lines()
                .filter(|l| l.starts_with("<polyline") && l.contains(style))
                .count()
        };
        assert_eq!(curve(r#"stroke="black" stroke-width="1.5"/>"#), 2);
        assert_eq!(
            curve(r#"stroke="red" stroke-width="1.5" stroke-dasharray="6 4"/>"#),
            2
        );
    }
}

#[test]
fn bad_input_writes_nothing_and_exits_2() {
    let dir = scratch("bad");
    let invalid = dir.join("invalid.json");
    let text = read(&data("case_study_I.json"));
    std::fs::write(
        &invalid,
        text.replacen("\"delta\": 0.36", "\"delta\": 1.2", 1),
    )
    .unwrap();
    let bad_data = dir.join("data");
    std::fs::create_dir_all(&bad_data).unwrap();
    std::fs::copy(&invalid, bad_data.join("case_study_I.json")).unwrap();
    std::fs::copy(
        data("case_study_II.json"),
        bad_data.join("case_study_II.json"),
    )
    .unwrap();
    let out = dir.join("out");
    let (good, out_s) = (data("case_study_I.json"), out.to_str().unwrap());
    let good = good.to_str().unwrap();
    let (missing, no_data) = (dir.join("missing.json"), dir.join("none"));
    let cases: Vec<Vec<&str>> = vec![
        vec!["simulate", missing.to_str().unwrap(), "--out", out_s],
        vec!["simulate", invalid.to_str().unwrap(), "--out", out_s],
        vec!["simulate", good, "--out", out_s, "--mode", "monotonic"],
        vec!["simulate", good, "--out", out_s, "--t-final", "0"],
        vec!["simulate", good, "--out", out_s, "--t-final=-3"],
        vec!["simulate", good, "--out", out_s, "--t-final", "nan"],
        vec!["simulate", good],
        vec![
            "simulate", good, "--out", out_s, "--mode", "monotone", "--rtol", "1e-3",
        ],
        vec!["simulate", good, "--out", out_s, "--rtol", "0"],
        vec!["simulate", good, "--out", out_s, "--output-dt", "1e-12"],
        vec![
            "reproduce",
            "--out",
            out_s,
            "--data",
            bad_data.to_str().unwrap(),
        ],
        vec![
            "reproduce",
            "--out",
            out_s,
            "--data",
            no_data.to_str().unwrap(),
        ],
        vec!["reproduce", "--out", out_s, "--mode", "Fixed"],
        vec!["reproduce", "--out", out_s, "--t-final", "inf"],
    ];
    for args in cases {
        bad_input(&args);
        assert!(!out.exists(), "{args:?} wrote {}", out.display());
    }
    let stderr = bad_input(&[
        "reproduce",
        "--out",
        out_s,
        "--data",
        bad_data.to_str().unwrap(),
    ]);
    assert!(
        stderr.contains("case_study_I.json: agents[0].delta: 1.2"),
        "{stderr}"
    );
}
