//! The gradient through the command line: `eval --json` reports each agent's gradient (and both
//! one-sided derivatives at ties), its neighbours and its local computation; `check-gradient`
//! compares the analytic gradient with finite differences and fails when they disagree.

use ptzcov::coverage::check::check_gradient;
use ptzcov::coverage::{AgentState, Partition, Swarm, gradient, neighbors};
use ptzcov::io::load_scenario;
use ptzcov::kernel::Kernel;
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

mod cli;
use cli::{bad_input, data, keys, run, scratch, success};

const STATES: [&str; 6] = ["x", "y", "z", "theta", "h", "delta"];

/// The JSON that a successful command prints.
fn success_json(args: &[&str]) -> Value {
    serde_json::from_str(&success(args)).expect("JSON on stdout")
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("{v} is not a number"))
}

fn swarm(path: &Path) -> Swarm {
    load_scenario(path).expect("a valid scenario").swarm
}

/// `[x, y, …, delta]` of a `{x, y, z, theta, h, delta}` object, which must have exactly those
/// keys.
fn state_vector(v: &Value) -> [f64; 6] {
    assert_eq!(keys(v), ["delta", "h", "theta", "x", "y", "z"], "{v}");
    STATES.map(|k| num(&v[k]))
}

/// Two agents with identical altitude, tilt, zoom and limits (so equal quality) whose guaranteed
/// regions overlap: H has a kink in their states.
fn tied_scenario(dir: &Path) -> PathBuf {
    let mut v: Value =
        serde_json::from_str(&std::fs::read_to_string(data("case_study_I.json")).unwrap()).unwrap();
    let mut a = v["agents"][0].clone();
    a["x"] = json!(1.0);
    a["y"] = json!(1.0);
    a["z"] = json!(1.0);
    a["theta"] = json!(0.3);
    a["h"] = json!(0.1);
    a["delta"] = json!(0.4);
    let mut b = a.clone();
    b["x"] = json!(1.5);
    b["y"] = json!(1.1);
    b["theta"] = json!(2.0);
    v["agents"] = json!([a, b]);
    let path = dir.join("tied.json");
    std::fs::write(&path, v.to_string()).unwrap();
    path
}

/// Checks the gradient, neighbour and local fields of an `eval --json` report against the
/// library; returns, per agent, whether it reported one-sided derivatives.
fn assert_gradient_fields(path: &Path) -> Vec<bool> {
    let report = success_json(&["eval", path.to_str().unwrap(), "--json"]);
    let s = swarm(path);
    let p = Partition::new(&s, &Kernel::new());
    let (grads, ns) = (gradient(&p, &s), neighbors(&p));
    let agents = report["agents"].as_array().expect("agents");
    assert_eq!(agents.len(), s.agents.len());
    let mut share_sum = 0.0;
    let mut kinks = Vec::new();
    for (i, a) in agents.iter().enumerate() {
        assert_eq!(state_vector(&a["gradient"]), grads[i].value, "agent {i}");
        let kink = !grads[i].differentiable();
        for (key, side) in [
            ("gradient_right", grads[i].right),
            ("gradient_left", grads[i].left),
        ] {
            match a.get(key) {
                Some(v) => assert_eq!(state_vector(v), side, "agent {i} {key}"),
                None => assert!(!kink, "agent {i}: {key} missing at a kink"),
            }
            assert_eq!(a.get(key).is_some(), kink, "agent {i} {key}");
        }
        kinks.push(kink);
        let listed: Vec<usize> = a["neighbors"]
            .as_array()
            .expect("neighbors")
            .iter()
            .map(|j| j.as_u64().expect("an index") as usize)
            .collect();
        assert_eq!(listed, ns[i], "agent {i}");
        assert!(!listed.contains(&i));
        for &j in &listed {
            let back = agents[j]["neighbors"].as_array().unwrap();
            assert!(back.contains(&json!(i)), "{j} ∈ N_{i} but {i} ∉ N_{j}");
        }
        let local = &a["local"];
        assert_eq!(keys(local), ["neighbors_needed", "share"]);
        assert_eq!(local["neighbors_needed"], json!(listed.len()), "agent {i}");
        share_sum += num(&local["share"]);
    }
    let h = num(&report["H"]);
    assert!(
        (share_sum - h).abs() <= 1e-12 * h.max(1.0),
        "{path:?}: shares add up to {share_sum}, H = {h}"
    );
    kinks
}

#[test]
fn eval_reports_gradients_neighbors_and_local_views() {
    for name in [
        "case_study_I.json",
        "case_study_II.json",
        "partition_shapes.json",
    ] {
        assert_gradient_fields(&data(name));
    }
    // Case study II's regions overlap: some agents do have neighbours.
    let report = success_json(&[
        "eval",
        data("case_study_II.json").to_str().unwrap(),
        "--json",
    ]);
    let listed = report["agents"].as_array().unwrap().iter();
    assert!(
        listed
            .map(|a| a["neighbors"].as_array().unwrap().len())
            .sum::<usize>()
            > 0
    );
}

#[test]
fn ties_show_both_one_sided_derivatives() {
    let dir = scratch("tied");
    let path = tied_scenario(&dir);
    let report = success_json(&["eval", path.to_str().unwrap(), "--json"]);
    assert_eq!(report["common_regions"][0]["agents"], json!([0, 1]));
    assert_eq!(assert_gradient_fields(&path), [true, true]);
    for a in report["agents"].as_array().unwrap() {
        let (r, l) = (
            state_vector(&a["gradient_right"]),
            state_vector(&a["gradient_left"]),
        );
        assert_ne!(r, l);
    }
    // The finite differences agree with both sides.
    let check = success_json(&["check-gradient", path.to_str().unwrap(), "--json"]);
    assert_eq!(check["failures"], json!(0));
    let components = check["components"].as_array().unwrap();
    let kinds = |c: &Value| -> Vec<Value> {
        c["differences"]
            .as_array()
            .unwrap()
            .iter()
            .map(|d| d["kind"].clone())
            .collect()
    };
    assert!(
        components
            .iter()
            .any(|c| kinds(c).contains(&json!("backward")))
    );
}

#[test]
fn check_gradient_passes_on_the_case_studies() {
    for name in ["case_study_I.json", "case_study_II.json"] {
        let report = success_json(&["check-gradient", data(name).to_str().unwrap(), "--json"]);
        assert_eq!(
            keys(&report),
            [
                "abs_tol",
                "components",
                "events",
                "failures",
                "law",
                "max_relative_error",
                "rel_tol"
            ]
        );
        assert_eq!(report["failures"], json!(0));
        assert_eq!(report["rel_tol"], json!(1e-6));
        assert_eq!(report["abs_tol"], json!(1e-9));
        let components = report["components"].as_array().unwrap();
        let agents = swarm(&data(name)).agents.len();
        assert_eq!(components.len(), 6 * agents);
        let events = components
            .iter()
            .filter(|c| c["event"] == json!(true))
            .count();
        assert_eq!(report["events"], json!(events));
        for (k, c) in components.iter().enumerate() {
            assert_eq!(keys(c), ["agent", "differences", "event", "ok", "state"]);
            assert_eq!(c["agent"], json!(k / 6));
            assert_eq!(c["state"], json!(STATES[k % 6]));
            assert_eq!(c["ok"], json!(true));
            for d in c["differences"].as_array().unwrap() {
                let (a, n) = (num(&d["analytic"]), num(&d["numeric"]));
                let (rel, abs) = (num(&d["relative_error"]), num(&d["absolute_error"]));
                assert_eq!(abs, (a - n).abs());
                if d["compared"] == json!(true) {
                    assert!(
                        rel <= 1e-6 || abs <= 1e-9f64.max(num(&d["allowance"])),
                        "{name}: {c}"
                    );
                }
                assert!(num(&d["step"]) > 0.0);
                assert_eq!(d["ok"], json!(true));
                if c["event"] == json!(false) {
                    assert_eq!(num(&d["allowance"]), 0.0);
                }
            }
        }
        assert!(num(&report["max_relative_error"]) <= 1e-6);
    }
}

#[test]
fn check_gradient_prints_a_table_and_fails_beyond_the_tolerance() {
    let path = data("case_study_I.json");
    let out = run(&["check-gradient", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    let table = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = table.lines().collect();
    assert!(lines[0].starts_with("agent  state") && lines[0].contains("rel. err"));
    assert_eq!(lines.len(), 1 + 18 + 1, "{table}");
    assert!(lines[19].starts_with("18 components, 0 outside the tolerance"));
    // Every row's columns line up with the header's.
    let end = lines[0].len();
    assert!(lines[1..19].iter().all(|l| l.len() == end), "{table}");

    // Tolerances no finite difference meets: the report is still printed, and the exit code is 1.
    let out = run(&[
        "check-gradient",
        path.to_str().unwrap(),
        "--rel-tol",
        "1e-300",
        "--abs-tol",
        "1e-300",
        "--json",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let report: Value = serde_json::from_slice(&out.stdout).expect("the report");
    assert!(report["failures"].as_u64().unwrap() > 0);
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(stderr.starts_with("error: ") && stderr.contains("outside the tolerance"));
}

#[test]
fn bad_input_exits_2_with_nothing_on_stdout() {
    let dir = scratch("bad");
    let invalid = dir.join("invalid.json");
    let text = std::fs::read_to_string(data("case_study_I.json")).unwrap();
    std::fs::write(&invalid, text.replacen("\"z\": 1.1", "\"z\": 9.1", 1)).unwrap();
    let good = data("case_study_I.json");
    let (good, missing) = (good.to_str().unwrap(), dir.join("missing.json"));
    let cases: Vec<Vec<&str>> = vec![
        vec!["check-gradient", missing.to_str().unwrap()],
        vec!["check-gradient", invalid.to_str().unwrap()],
        vec!["eval", invalid.to_str().unwrap(), "--json"],
        vec!["check-gradient", good, "--rel-tol", "0"],
        vec!["check-gradient", good, "--rel-tol=-1e-6"],
        vec!["check-gradient", good, "--abs-tol", "nan"],
        vec!["check-gradient", good, "--abs-tol", "inf"],
        vec!["check-gradient", good, "--abs-tol", "small"],
    ];
    for args in cases {
        bad_input(&args);
    }
    let stderr = bad_input(&["check-gradient", invalid.to_str().unwrap()]);
    assert!(
        stderr.contains("agents[0].z: 9.1 is outside its limits"),
        "{stderr}"
    );
}

/// The states of a `trajectory.csv` (one row per recorded step: time, then x, y, z, θ, h, δ of
/// each agent).
fn trajectory_states(path: &Path) -> Vec<Vec<AgentState>> {
    let text = std::fs::read_to_string(path).expect("trajectory.csv");
    text.lines()
        .skip(1)
        .map(|line| {
            let v: Vec<f64> = line
                .split(',')
                .map(|x| x.parse().expect("a number"))
                .collect();
            v[1..]
                .chunks(6)
                .map(|c| AgentState::from_array(c.try_into().expect("six states")))
                .collect()
        })
        .collect()
}

/// What checking many states found.
#[derive(Debug, Default)]
struct Sweep {
    states: usize,
    components: usize,
    events: usize,
    failures: Vec<String>,
    largest_allowance: f64,
    /// Components whose compared estimates needed an allowance beyond the tolerance.
    loose: usize,
    /// The largest allowance relative to the compared derivative (or to abs_tol).
    largest_relative_allowance: f64,
}

/// `check_gradient` (the default tolerances of `check-gradient`) on every state of `states` for
/// the agents and limits of `scenario`, on all cores.
fn sweep(scenario: &Swarm, states: &[Vec<AgentState>], label: &str) -> Sweep {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let parts: Vec<Sweep> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads)
            .map(|t| {
                scope.spawn(move || {
                    let mut out = Sweep::default();
                    for (row, st) in states.iter().enumerate().skip(t).step_by(threads) {
                        let mut s = scenario.clone();
                        for (a, x) in s.agents.iter_mut().zip(st) {
                            a.state = *x;
                        }
                        let checks = check_gradient(&s, 1e-6, 1e-9);
                        out.states += 1;
                        out.components += checks.len();
                        for c in &checks {
                            out.events += c.event as usize;
                            let compared = c.differences.iter().filter(|d| d.compared);
                            let mut loose = false;
                            for d in compared {
                                let tol = (1e-6 * d.analytic.abs()).max(1e-9);
                                loose |= d.allowance > tol;
                                out.largest_allowance = out.largest_allowance.max(d.allowance);
                                out.largest_relative_allowance = out
                                    .largest_relative_allowance
                                    .max(d.allowance / d.analytic.abs().max(1e-9));
                            }
                            out.loose += loose as usize;
                            if !c.ok {
                                out.failures.push(format!("{label} row {row}: {c:?}"));
                            }
                        }
                    }
                    out
                })
            })
            .collect();
        workers.into_iter().map(|w| w.join().unwrap()).collect()
    });
    parts.into_iter().fold(Sweep::default(), |mut a, b| {
        a.states += b.states;
        a.components += b.components;
        a.events += b.events;
        a.failures.extend(b.failures);
        a.largest_allowance = a.largest_allowance.max(b.largest_allowance);
        a.loose += b.loose;
        a.largest_relative_allowance = a
            .largest_relative_allowance
            .max(b.largest_relative_allowance);
        a
    })
}

/// `check-gradient` passes on every recorded state of both `reproduce` PTZ runs (about 10⁴
/// states, 10 minutes on two cores in release). Run with
/// `cargo test --release --test cli_gradient -- --ignored check_gradient_passes_on_every_reproduce_state --nocapture`.
#[test]
#[ignore]
fn check_gradient_passes_on_every_reproduce_state() {
    let dir = scratch("reproduce_sweep");
    success(&["reproduce", "--out", dir.to_str().unwrap()]);
    let start = std::time::Instant::now();
    let mut failures = Vec::new();
    for (case, file) in [("I", "case_study_I.json"), ("II", "case_study_II.json")] {
        let states = trajectory_states(&dir.join(format!("{case}-ptz")).join("trajectory.csv"));
        let found = sweep(&swarm(&data(file)), &states, &format!("{case}-ptz"));
        println!(
            "{case}-ptz: {} states, {} components, {} with an event, {} failures; {} compared \
             with an allowance beyond the tolerance, the largest {:.1e} ({:.1e} of its \
             derivative); {:.0} s so far",
            found.states,
            found.components,
            found.events,
            found.failures.len(),
            found.loose,
            found.largest_allowance,
            found.largest_relative_allowance,
            start.elapsed().as_secs_f64()
        );
        assert_eq!(found.states, states.len());
        failures.extend(found.failures);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A sample of the states of both `reproduce` PTZ runs (tests/data/reproduce_states_*.csv:
/// rows of their trajectory.csv, among them states next to contact events): check-gradient
/// passes on each; see the ignored test below for all of them.
#[test]
fn check_gradient_passes_on_sampled_reproduce_states() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    let mut events = 0;
    for (case, file) in [("I", "case_study_I.json"), ("II", "case_study_II.json")] {
        let states = trajectory_states(&dir.join(format!("reproduce_states_{case}-ptz.csv")));
        assert!(states.len() >= 10);
        let found = sweep(&swarm(&data(file)), &states, &format!("{case}-ptz sample"));
        assert!(found.failures.is_empty(), "{}", found.failures.join("\n"));
        events += found.events;
    }
    assert!(
        events > 0,
        "the sample includes states next to contact events"
    );
}
