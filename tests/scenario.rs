//! Scenario files: round trips, the shipped data, one test per class of bad input (checked both
//! in the library and through the `ptzcov eval` binary), and deterministic output.

use ptzcov::coverage::{AgentState, CameraMode, Footprint};
use ptzcov::io::{load_scenario, read_scenario, write_atomic};
use ptzcov::scenario::{DensitySpec, ScenarioError, ScenarioFile, SimulationSettings};
use serde_json::{Value, json};
use std::path::Path;
use std::process::Output;

mod cli;
use cli::{data, ptzcov, scratch};

fn eval(file: &Path, svg: &Path) -> Output {
    ptzcov(&[
        Path::new("eval"),
        file,
        Path::new("--json"),
        Path::new("--svg"),
        svg,
    ])
}

/// A valid scenario on the square [0, 4]², with two agents, as JSON to mutate.
fn square() -> Value {
    let agent = |x: f64, y: f64| {
        json!({"x": x, "y": y, "z": 1.0, "theta": 0.3, "h": 0.1, "delta": 0.4, "r": 0.1,
               "z_min": 0.3, "z_max": 3.8, "h_max": 0.8726646259971648,
               "delta_min": 0.2617993877991494, "delta_max": 0.6108652381980153})
    };
    let agents = [agent(1.0, 1.0), agent(3.0, 2.5)];
    json!({"region": [[0, 0], [4, 0], [4, 4], [0, 4]], "agents": agents})
}

/// Asserts that `text` (a file with extension `ext`) is rejected with exactly these messages, by
/// the library (parse, then `validate`) and by the binary (exit code 2, every line on stderr,
/// nothing on stdout, no SVG written).
fn assert_rejected(test: &str, ext: &str, text: &str, messages: &[&str]) {
    let parsed = match ext {
        "toml" => ScenarioFile::from_toml(text),
        _ => ScenarioFile::from_json(text),
    };
    let err = match parsed {
        Ok(file) => file.validate().expect_err(test),
        Err(err) => err,
    };
    let problems: Vec<String> = err.problems.iter().map(ToString::to_string).collect();
    assert_eq!(problems, messages, "library messages of {test}");
    let dir = scratch(test);
    let (file, svg) = (dir.join(format!("scenario.{ext}")), dir.join("out.svg"));
    std::fs::write(&file, text).expect("write scenario");
    let out = eval(&file, &svg);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let expected: Vec<String> = messages.iter().map(|m| format!("error: {m}")).collect();
    assert_eq!(
        stderr.lines().collect::<Vec<_>>(),
        expected,
        "stderr of {test}"
    );
    assert_eq!(out.status.code(), Some(2), "{test}");
    assert!(
        out.stdout.is_empty(),
        "{test} printed {:?}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(!svg.exists(), "{test} wrote an SVG");
    assert_eq!(
        std::fs::read_dir(&dir).expect("list").count(),
        1,
        "{test} left files behind"
    );
}

fn assert_json_rejected(test: &str, v: &Value, messages: &[&str]) {
    assert_rejected(test, "json", &v.to_string(), messages);
}

type Parse = fn(&str) -> Result<ScenarioFile, ScenarioError>;
type Print = fn(&ScenarioFile) -> Result<String, ScenarioError>;
const PARSERS: [(Parse, Print); 2] = [
    (ScenarioFile::from_json, ScenarioFile::to_json),
    (ScenarioFile::from_toml, ScenarioFile::to_toml),
];

#[test]
fn json_and_toml_round_trip_byte_stably() {
    for name in [
        "region.json",
        "case_study_I.json",
        "case_study_II.json",
        "case_study_I.toml",
    ] {
        let file = read_scenario(&data(name)).expect(name);
        for (parse, print) in PARSERS {
            let text = print(&file).expect(name);
            let again = parse(&text).expect(name);
            assert_eq!(again, file, "{name}");
            assert_eq!(print(&again).expect(name), text, "{name}: byte-stable");
        }
    }
}

#[test]
fn toml_copy_of_case_study_i_validates_to_the_same_swarm() {
    let json = load_scenario(&data("case_study_I.json")).expect("JSON");
    let toml = load_scenario(&data("case_study_I.toml")).expect("TOML");
    assert_eq!(json.swarm.region, toml.swarm.region);
    assert_eq!(json.swarm.agents, toml.swarm.agents);
    assert_eq!(json.swarm.camera, toml.swarm.camera);
    assert_eq!(json.simulation, toml.simulation);
    assert_eq!(json.file.density, toml.file.density);
}

#[test]
fn shipped_data_files_validate() {
    let mut names: Vec<_> = std::fs::read_dir(data(""))
        .expect("data/")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "json" || e == "toml"))
        .collect();
    names.sort();
    assert_eq!(names.len(), 6, "{names:?}");
    for path in &names {
        let s = load_scenario(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            (s.swarm.region.area() - 5.080875).abs() < 1e-12,
            "{}",
            path.display()
        );
        assert!(
            s.file.description.is_some(),
            "{} says how it was made",
            path.display()
        );
        assert_eq!(s.swarm.camera, CameraMode::Ptz);
        assert_eq!(s.file.density, DensitySpec::Uniform);
        for a in &s.swarm.agents {
            let l = a.limits;
            // The launched swarm has the issue's r = 0.05 (issue 13), the others the paper's.
            let r = match path.ends_with("launch_50.json") {
                true => 0.05,
                false => 0.1,
            };
            let paper = [
                50f64.to_radians(),
                15f64.to_radians(),
                35f64.to_radians(),
                r,
            ];
            assert_eq!(
                [l.h_max, l.delta_min, l.delta_max, l.r],
                paper,
                "{}",
                path.display()
            );
            assert!(a.guaranteed_ellipse().is_some());
        }
    }
    let agents = |name: &str| load_scenario(&data(name)).unwrap().swarm.agents;
    assert!(agents("region.json").is_empty());
    let (one, two) = (agents("case_study_I.json"), agents("case_study_II.json"));
    assert_eq!(one.len(), 3);
    assert!(
        one.iter()
            .all(|a| (a.limits.z_min, a.limits.z_max) == (0.3, 3.8))
    );
    assert_eq!(two.len(), 6);
    assert!(
        two.iter()
            .all(|a| (a.limits.z_min, a.limits.z_max) == (0.3, 1.8))
    );
}

#[test]
fn defaults_apply_when_fields_are_absent() {
    let s = ScenarioFile::from_json(&square().to_string())
        .unwrap()
        .validate()
        .unwrap();
    let sim = SimulationSettings::default();
    assert_eq!((sim.dt, sim.t_final, sim.tolerance), (0.1, 30.0, 1e-6));
    let g = sim.gains;
    assert_eq!([g.q, g.z, g.theta, g.h, g.delta], [1.0; 5]);
    assert_eq!(s.simulation, sim);
    assert_eq!(s.swarm.camera, CameraMode::Ptz);
    assert_eq!(s.swarm.density.constant(), Some(1.0));
    let mut partial = square();
    partial["simulation"] = json!({"gains": {"z": 0.5}});
    let s = ScenarioFile::from_json(&partial.to_string())
        .unwrap()
        .validate()
        .unwrap();
    assert_eq!(
        (s.simulation.gains.z, s.simulation.gains.q, s.simulation.dt),
        (0.5, 1.0, 0.1)
    );
}

#[test]
fn a_gaussian_mixture_is_built() {
    let mut v = square();
    let bump = json!({"weight": 2.0, "mean": [1.0, 2.0], "sigma": [0.5, 0.25]});
    v["density"] = json!({"kind": "gaussian_mixture", "base": 0.1, "components": [bump]});
    let s = ScenarioFile::from_json(&v.to_string())
        .unwrap()
        .validate()
        .unwrap();
    assert!((s.swarm.density.value([1.0, 2.0]) - 2.1).abs() < 1e-15);
    assert!((s.swarm.density.value([1.5, 2.0]) - (0.1 + 2.0 * (-0.5f64).exp())).abs() < 1e-15);
}

#[test]
fn final_states_are_written_back_and_load_again() {
    let s = load_scenario(&data("case_study_II.json")).unwrap();
    let moved: Vec<AgentState> = s
        .swarm
        .agents
        .iter()
        .map(|a| AgentState {
            x: a.state.x + 0.01,
            z: a.state.z * 1.1,
            ..a.state
        })
        .collect();
    let written = s.file.with_states(&moved).unwrap();
    let dir = scratch("final_states");
    let path = dir.join("final.json");
    write_atomic(&path, written.to_json().unwrap().as_bytes()).unwrap();
    let again = load_scenario(&path).expect("final.json loads");
    let states: Vec<AgentState> = again.swarm.agents.iter().map(|a| a.state).collect();
    assert_eq!(states, moved);
    assert_eq!(again.swarm.agents[3].limits, s.swarm.agents[3].limits);
    assert!(s.file.with_states(&moved[1..]).is_err());
    let nan = vec![
        AgentState {
            z: f64::NAN,
            ..moved[0]
        };
        6
    ];
    let err = s.file.with_states(&nan).unwrap().to_json().unwrap_err();
    assert_eq!(err.to_string().lines().count(), 6, "{err}");
    assert!(
        err.to_string()
            .starts_with("agents[0].z: not a finite number (NaN)"),
        "{err}"
    );
}

#[test]
fn non_finite_numbers_are_reported() {
    let toml = r#"
region = [[0, 0], [4, 0], [4, 4], [0, nan]]
[simulation]
dt = inf
[[agents]]
x = 1
y = 1
z = nan
theta = 0
h = 0.1
delta = 0.4
r = 0.1
z_min = 0.3
z_max = -inf
h_max = 0.8
delta_min = 0.26
delta_max = 0.6
"#;
    assert_rejected(
        "non_finite_toml",
        "toml",
        toml,
        &[
            "region[3][1]: not a finite number (NaN)",
            "simulation.dt: not a finite number (inf)",
            "agents[0].z: not a finite number (NaN)",
            "agents[0].z_max: not a finite number (-inf)",
        ],
    );
    // JSON cannot spell NaN: serde_json writes it as null, which is a parse error with its path.
    let mut v = square();
    v["agents"][1]["h"] = Value::Null;
    let err = ScenarioFile::from_json(&v.to_string())
        .unwrap_err()
        .to_string();
    assert!(
        err.starts_with("agents[1].h: invalid type: null, expected f64 at line 1 column "),
        "{err}"
    );
    assert_json_rejected("non_finite_json", &v, &[&err]);
}

#[test]
fn a_state_outside_its_limits_is_reported() {
    let mut v = square();
    v["agents"][1]["z"] = json!(4.2);
    v["agents"][0]["h"] = json!(-0.9);
    v["agents"][0]["delta"] = json!(0.2);
    assert_json_rejected(
        "state_outside_limits",
        &v,
        &[
            "agents[0].h: -0.9 is outside its limits (-0.8726646259971648, 0.8726646259971648)",
            "agents[0].delta: 0.2 is outside its limits [0.2617993877991494, 0.6108652381980153]",
            "agents[1].z: 4.2 is outside its limits [0.3, 3.8]",
        ],
    );
    // |h| < h_max is strict.
    let mut v = square();
    v["agents"][0]["h"] = json!(0.8726646259971648);
    let err = ScenarioFile::from_json(&v.to_string())
        .unwrap()
        .validate()
        .unwrap_err();
    assert_eq!(err.problems.len(), 1);
    assert_eq!(err.problems[0].field, "agents[0].h");
}

#[test]
fn inconsistent_limits_are_reported_without_cascades() {
    let mut v = square();
    // z = 1 lies outside [2, 0.5], but the limits are the problem: one message, not two.
    v["agents"][0]["z_min"] = json!(2.0);
    v["agents"][0]["z_max"] = json!(0.5);
    v["agents"][0]["h_max"] = json!(1.2);
    v["agents"][1]["delta_min"] = json!(0.0);
    v["agents"][1]["delta_max"] = json!(1.6);
    v["agents"][1]["r"] = json!(-0.1);
    v["agents"][1]["delta"] = json!(5.0);
    assert_json_rejected(
        "inconsistent_limits",
        &v,
        &[
            "agents[0].z_max: must be ≥ z_min = 2 (got 0.5)",
            "agents[0].h_max: must satisfy 0 < h_max ≤ π/2 − delta_max = 0.9599 (got 1.2)",
            "agents[1].delta_min: must be > 0 (got 0)",
            "agents[1].delta_max: must be < π/2 = 1.5708 (got 1.6)",
            "agents[1].r: must be ≥ 0 (got -0.1)",
        ],
    );
}

fn with_region(region: Value) -> Value {
    let mut v = square();
    v["region"] = region;
    v["agents"] = json!([]);
    v
}

#[test]
fn a_repeated_vertex_is_reported() {
    let v = with_region(json!([[0, 0], [4, 0], [4, 0], [4, 4], [0, 4]]));
    assert_json_rejected(
        "repeated_vertex",
        &v,
        &["region: vertex 2 repeats vertex 1"],
    );
}

#[test]
fn a_self_intersecting_region_is_reported() {
    let v = with_region(json!([[0, 0], [4, 4], [4, 0], [0, 4]]));
    let message = "region: edges 0 and 2 intersect: the polygon is self-intersecting";
    assert_json_rejected("self_intersecting", &v, &[message]);
}

#[test]
fn a_non_convex_region_is_reported() {
    let v = with_region(json!([[0, 0], [4, 0], [2, 1], [4, 4], [0, 4]]));
    assert_json_rejected(
        "non_convex",
        &v,
        &["region: the polygon is not convex at vertex 2"],
    );
}

#[test]
fn a_collinear_or_too_small_region_is_reported() {
    let v = with_region(json!([[0, 0], [1, 1], [3, 3]]));
    assert_json_rejected("collinear", &v, &["region: all vertices are collinear"]);
    let v = with_region(json!([[0, 0], [1, 1]]));
    assert_json_rejected(
        "two_vertices",
        &v,
        &["region: needs at least 3 vertices, has 2"],
    );
}

#[test]
fn a_region_in_clockwise_order_is_accepted() {
    let v = with_region(json!([[0, 0], [0, 4], [4, 4], [4, 0]]));
    let s = ScenarioFile::from_json(&v.to_string())
        .unwrap()
        .validate()
        .unwrap();
    assert_eq!(s.swarm.region.area(), 16.0);
}

#[test]
fn an_agent_outside_the_region_is_reported() {
    let mut v = square();
    v["agents"][1]["x"] = json!(5);
    v["agents"][1]["y"] = json!(5);
    v["agents"][0]["x"] = json!(4); // on the boundary: Ω is closed
    assert_json_rejected(
        "agent_outside",
        &v,
        &["agents[1]: ground position (5, 5) lies outside the region"],
    );
}

#[test]
fn a_bad_density_is_reported() {
    let mut v = square();
    v["density"] = json!({"kind": "gaussian_mixture", "base": -0.5, "components": [
        {"weight": 1.0, "mean": [1, 1], "sigma": [0.5, 0.5]},
        {"weight": -2.0, "mean": [1, 1], "sigma": [0.0, 0.5]}]});
    assert_json_rejected(
        "bad_density",
        &v,
        &[
            "density.base: must be ≥ 0 (got -0.5)",
            "density.components[1].weight: must be ≥ 0 (got -2)",
            "density.components[1].sigma[0]: must be > 0 (got 0)",
        ],
    );
    v["density"] = json!({"kind": "uniform", "base": 1.0});
    assert_json_rejected(
        "uniform_base",
        &v,
        &["density: `base` is not a field of kind \"uniform\" at line 1 column 409 (JSON)"],
    );
}

#[test]
fn bad_simulation_settings_are_reported() {
    let mut v = square();
    v["simulation"] =
        json!({"dt": 0.0, "t_final": -1.0, "gains": {"theta": -1.0}, "tolerance": -1e-3});
    assert_json_rejected(
        "bad_simulation",
        &v,
        &[
            "simulation.dt: must be > 0 (got 0)",
            "simulation.t_final: must be ≥ 0 (got -1)",
            "simulation.gains.theta: must be ≥ 0 (got -1)",
            "simulation.tolerance: must be ≥ 0 (got -0.001)",
        ],
    );
}

#[test]
fn a_downward_camera_must_not_tilt() {
    let mut v = square();
    v["camera"] = json!("downward");
    v["agents"][0]["h"] = json!(0.0);
    v["agents"][1]["h"] = json!(0.0);
    assert!(
        ScenarioFile::from_json(&v.to_string())
            .unwrap()
            .validate()
            .is_ok()
    );
    v["agents"][1]["h"] = json!(0.9); // beyond h_max too, but one message is enough
    assert_json_rejected(
        "downward",
        &v,
        &["agents[1].h: must be 0 for camera \"downward\""],
    );
}

#[test]
fn unknown_fields_are_reported_with_path_and_position() {
    let mut v = square();
    v["agents"][1]["zmax"] = json!(3.0);
    let text = serde_json::to_string_pretty(&v).unwrap();
    let err = ScenarioFile::from_json(&text).unwrap_err().to_string();
    assert!(
        err.starts_with("agents[1].zmax: unknown field `zmax`, expected one of"),
        "{err}"
    );
    // serde_json points at the closing quote of the unknown key.
    let (line, text_line) = text
        .lines()
        .enumerate()
        .find(|(_, l)| l.contains("\"zmax\""))
        .unwrap();
    let column = text_line.find("\"zmax\"").unwrap() + "\"zmax\"".len();
    assert!(
        err.ends_with(&format!("at line {} column {column} (JSON)", line + 1)),
        "{err}"
    );
    assert_rejected("unknown_json", "json", &text, &[&err]);

    let toml =
        "region = [[0, 0], [4, 0], [4, 4], [0, 4]]\nagents = []\n\n[simulation]\ndtt = 0.1\n";
    let err = ScenarioFile::from_toml(toml).unwrap_err().to_string();
    assert!(
        err.starts_with("simulation.dtt: unknown field `dtt`, expected one of"),
        "{err}"
    );
    assert!(err.ends_with("at line 5 column 1 (TOML)"), "{err}");
    assert_rejected("unknown_toml", "toml", toml, &[&err]);
}

#[test]
fn points_need_exactly_two_coordinates() {
    let toml = "region = [[0, 0], [4, 0], [4, 4, 1], [0, 4]]\nagents = []\n";
    let message =
        "region[2]: invalid length 3, expected a pair of numbers [x, y] at line 1 column 27 (TOML)";
    assert_rejected("three_coordinates", "toml", toml, &[message]);
}

#[test]
fn an_unreadable_file_is_reported() {
    let dir = scratch("unreadable");
    let (missing, svg) = (dir.join("missing.json"), dir.join("out.svg"));
    let out = eval(&missing, &svg);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.starts_with(&format!("error: {}: cannot read: ", missing.display())),
        "{stderr}"
    );
    assert_eq!(stderr.lines().count(), 1);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty() && !svg.exists());
}

#[test]
fn other_extensions_are_read_as_json() {
    let dir = scratch("extensions");
    let file = dir.join("scenario.txt");
    std::fs::write(&file, square().to_string()).unwrap();
    assert_eq!(read_scenario(&file).unwrap().agents.len(), 2);
    std::fs::write(&file, "region = []").unwrap();
    let err = read_scenario(&file).unwrap_err();
    let last = err.problems.last().unwrap().to_string();
    assert!(
        last.ends_with("scenario files are JSON (.json) or TOML (.toml)"),
        "{last}"
    );
}

#[test]
fn eval_reports_the_model_deterministically() {
    let dir = scratch("deterministic");
    let path = data("case_study_II.json");
    let (svg1, svg2) = (dir.join("one.svg"), dir.join("two.svg"));
    let (one, two) = (eval(&path, &svg1), eval(&path, &svg2));
    assert_eq!(
        one.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&one.stderr)
    );
    assert!(one.stderr.is_empty());
    assert_eq!(one.stdout, two.stdout);
    assert_eq!(std::fs::read(&svg1).unwrap(), std::fs::read(&svg2).unwrap());

    let report: Value = serde_json::from_slice(&one.stdout).unwrap();
    let swarm = load_scenario(&path).unwrap().swarm;
    let agents = report["agents"].as_array().unwrap();
    assert_eq!(agents.len(), 6);
    for (i, (got, agent)) in agents.iter().zip(&swarm.agents).enumerate() {
        let f = Footprint::of(&agent.state);
        let r = agent.limits.r;
        assert_eq!(got["quality"], json!(swarm.quality(i)));
        assert_eq!(
            (got["a"].clone(), got["b"].clone()),
            (json!(f.a), json!(f.b))
        );
        assert_eq!(got["center"], json!(f.center));
        assert_eq!(got["guaranteed_axes"], json!([f.a - r, f.b - r]));
    }
    // The drawing: Ω, six dashed ellipses of two half arcs each, six dots (the cells are checked
    // in tests/cli_partition.rs).
    let svg = std::fs::read_to_string(&svg1).unwrap();
    assert_eq!(svg.matches("<polygon").count(), 1);
    let dashed: Vec<&str> = svg
        .lines()
        .filter(|l| l.contains("stroke-dasharray"))
        .collect();
    assert_eq!(dashed.len(), 6);
    assert!(dashed.iter().all(|l| l.matches(" A").count() == 2));
    assert_eq!(svg.matches("<circle").count(), 6);
}

#[test]
fn eval_needs_an_output_and_help_lists_the_commands() {
    let out = ptzcov(&[Path::new("eval"), &data("region.json")]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let help = ptzcov(&[Path::new("--help")]);
    assert_eq!(help.status.code(), Some(0));
    let text = String::from_utf8_lossy(&help.stdout);
    let commands: Vec<&str> = text
        .lines()
        .skip_while(|l| *l != "Commands:")
        .skip(1)
        .take_while(|l| !l.is_empty())
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert_eq!(
        commands,
        [
            "eval",
            "arrangement",
            "check-gradient",
            "simulate",
            "reproduce",
            "compare-models",
            "bench",
            "help"
        ]
    );
}

#[test]
fn write_atomic_replaces_the_whole_file_and_leaves_nothing_on_failure() {
    let dir = scratch("atomic");
    let path = dir.join("out.txt");
    write_atomic(&path, b"a long first version").unwrap();
    write_atomic(&path, b"second").unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), b"second");
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        1,
        "no temporary file is left"
    );
    assert!(write_atomic(&dir.join("no-such-dir").join("out.txt"), b"x").is_err());
    assert!(
        write_atomic(&dir, b"x").is_err(),
        "a directory is not replaced"
    );
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
}

#[test]
fn a_parse_error_inside_a_density_names_its_field() {
    // The density is a tagged enum read through its fields, so errors inside them keep their
    // path, in JSON and in TOML; a field of another kind is named too.
    let mut v = square();
    v["density"] = json!({"kind": "gaussian_mixture", "components": [
        {"weight": "heavy", "mean": [1, 1], "sigma": [0.5, 0.5]}]});
    let err = ScenarioFile::from_json(&v.to_string()).unwrap_err();
    assert!(
        err.problems[0]
            .to_string()
            .starts_with("density.components[0].weight: invalid type"),
        "{err}"
    );
    let toml = "region = [[0, 0], [4, 0], [4, 4]]\nagents = []\n[density]\nkind = \"gaussian_mixture\"\ncomponents = [{ weight = 1.0, mean = [1, 1], sigma = [0.5] }]\n";
    let err = ScenarioFile::from_toml(toml).unwrap_err();
    assert!(
        err.problems[0]
            .to_string()
            .starts_with("density.components[0].sigma"),
        "{err}"
    );
    let err = ScenarioFile::from_toml(
        "region = []\nagents = []\n[density]\nkind = \"uniform\"\ncomponents = []\n",
    )
    .unwrap_err();
    assert!(
        err.problems[0]
            .to_string()
            .starts_with("density: `components` is not a field of kind \"uniform\""),
        "{err}"
    );
    v["density"] = json!({"kind": "gaussian_mixture", "base": 1, "sigma": 2});
    let err = ScenarioFile::from_json(&v.to_string()).unwrap_err();
    assert!(
        err.problems[0]
            .to_string()
            .contains("unknown field `sigma`"),
        "{err}"
    );
}
