//! The partition through the command line: `eval --json` reports every field consistently,
//! `eval --svg` draws the cells exactly (its paths parsed back against the arrangement), and
//! `arrangement` counts vertices, edges and faces of hand-built ellipse lists and rejects bad ones.

use ptzcov::coverage::{Label, Partition, Swarm};
use ptzcov::io::load_scenario;
use ptzcov::kernel::{Curve, Kernel};
use ptzcov::plot::partition::{CELL_FILL, COMMON_FILL, FULL_TURN_MARGIN};
use ptzcov::plot::{SvgCanvas, WIDTH_PX, frame};
use serde_json::{Value, json};
use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::process::Output;

mod cli;
use cli::{data, keys, ptzcov, scratch};

/// Runs a command that must succeed silently on stderr and returns its stdout.
fn success(args: &[&Path]) -> Vec<u8> {
    let out = ptzcov(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{args:?}: {stderr}");
    assert!(stderr.is_empty(), "{stderr}");
    out.stdout
}

fn eval_json(scenario: &Path) -> Value {
    let stdout = success(&[Path::new("eval"), scenario, Path::new("--json")]);
    serde_json::from_slice(&stdout).expect("eval prints JSON")
}

/// The SVG that `eval --svg` writes for `scenario`.
fn eval_svg(scenario: &Path, out: &Path) -> String {
    success(&[Path::new("eval"), scenario, Path::new("--svg"), out]);
    std::fs::read_to_string(out).expect("the SVG was written")
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("{v} is not a number"))
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-300)
}

fn swarm(scenario: &Path) -> Swarm {
    load_scenario(scenario).expect("a valid scenario").swarm
}

/// Checks every field of an `eval --json` report against the identities it must satisfy and
/// against the library's partition of the same scenario.
fn assert_report_consistent(report: &Value, swarm: &Swarm, masses: bool) {
    assert_eq!(
        keys(report),
        [
            "H",
            "agents",
            "arrangement",
            "common_regions",
            "covered_area",
            "neutral_area",
            "region_area"
        ]
    );
    let mut agent_keys = vec![
        "a",
        "b",
        "cell_area",
        "cell_pieces",
        "center",
        "guaranteed_axes",
        "model_error",
        "quality",
    ];
    let mut common_keys = vec!["agents", "area", "quality"];
    if masses {
        agent_keys.push("cell_mass");
        common_keys.push("mass");
        agent_keys.sort_unstable();
        common_keys.sort_unstable();
    }
    let agents = report["agents"].as_array().expect("agents");
    let commons = report["common_regions"].as_array().expect("common regions");
    assert_eq!(agents.len(), swarm.agents.len());
    let (mut covered, mut h) = (0.0, 0.0);
    // The gradient, neighbour and local fields are checked in tests/cli_gradient.rs.
    let gradient_keys = [
        "gradient",
        "gradient_left",
        "gradient_right",
        "local",
        "neighbors",
    ];
    for a in agents {
        let mut own = keys(a);
        own.retain(|k| !gradient_keys.contains(k));
        assert_eq!(own, agent_keys);
        let (area, pieces) = (
            num(&a["cell_area"]),
            a["cell_pieces"].as_u64().expect("pieces"),
        );
        assert_eq!(pieces > 0, area > 0.0, "{a}");
        covered += area;
        h += num(&a["quality"]) * num(&a[if masses { "cell_mass" } else { "cell_area" }]);
    }
    for c in commons {
        assert_eq!(keys(c), common_keys);
        assert!(c["agents"].as_array().expect("tied agents").len() >= 2);
        covered += num(&c["area"]);
        h += num(&c["quality"]) * num(&c[if masses { "mass" } else { "area" }]);
    }
    let region = num(&report["region_area"]);
    assert!(close(covered + num(&report["neutral_area"]), region, 1e-12));
    assert!(close(covered, num(&report["covered_area"]), 1e-12));
    assert!(close(h, num(&report["H"]), 1e-12), "{h} vs {}", report["H"]);

    let p = Partition::new(swarm, &Kernel::new());
    assert_eq!(report["H"], json!(p.objective()));
    assert_eq!(report["region_area"], json!(swarm.region.area()));
    let pieces = p.cell_pieces(&p.loops(&Kernel::new()));
    for (i, a) in agents.iter().enumerate() {
        assert_eq!(a["cell_area"], json!(p.cell_area()[i]));
        assert_eq!(a["cell_pieces"], json!(pieces[i]));
    }
    let arr = &report["arrangement"];
    assert_eq!(keys(arr), ["counters", "edges", "faces", "vertices"]);
    assert_eq!(arr["vertices"], json!(p.arrangement().vertices().len()));
    assert_eq!(arr["edges"], json!(p.arrangement().edges().len()));
    assert_eq!(arr["faces"], json!(p.arrangement().face_count()));
    assert_eq!(
        arr["counters"],
        serde_json::to_value(p.counters()).expect("counters")
    );
}

#[test]
fn eval_json_reports_the_partition_consistently() {
    for name in [
        "case_study_I.json",
        "case_study_II.json",
        "partition_shapes.json",
    ] {
        let path = data(name);
        assert_report_consistent(&eval_json(&path), &swarm(&path), false);
    }
    // The shapes scenario is what its description says.
    let shapes = eval_json(&data("partition_shapes.json"));
    let pieces: Vec<u64> = shapes["agents"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| a["cell_pieces"].as_u64().unwrap())
        .collect();
    assert_eq!(pieces, [2, 1, 1, 1, 1, 1, 1]);
    assert_eq!(shapes["common_regions"][0]["agents"], json!([5, 6]));
    // No agents: nothing is covered, and the empty sums print as 0, not −0.
    let empty = success(&[Path::new("eval"), &data("region.json"), Path::new("--json")]);
    let text = String::from_utf8(empty).unwrap();
    assert!(text.contains(r#""H": 0.0,"#) && text.contains(r#""covered_area": 0.0,"#));
    assert_report_consistent(
        &serde_json::from_str(&text).unwrap(),
        &swarm(&data("region.json")),
        false,
    );
}

#[test]
fn a_non_uniform_density_adds_masses() {
    let dir = scratch("masses");
    let mut v: Value =
        serde_json::from_str(&std::fs::read_to_string(data("partition_shapes.json")).unwrap())
            .unwrap();
    let bump = json!({"weight": 2.0, "mean": [6.0, 3.0], "sigma": [1.5, 1.0]});
    v["density"] = json!({"kind": "gaussian_mixture", "base": 0.5, "components": [bump]});
    let path = dir.join("bump.json");
    std::fs::write(&path, v.to_string()).unwrap();
    let report = eval_json(&path);
    assert_report_consistent(&report, &swarm(&path), true);
    // φ ≥ 0.5 everywhere and the bump lies under agent 2's cell: its mass exceeds half its area.
    let cell = &report["agents"][2];
    assert!(num(&cell["cell_mass"]) > 0.5 * num(&cell["cell_area"]));
}

/// The `d` attribute of every path filled with `fill`, in document order.
fn paths_filled(svg: &str, fill: &str) -> Vec<String> {
    let marker = format!(r#"fill="{fill}""#);
    svg.lines()
        .filter(|l| l.starts_with("<path ") && l.contains(&marker))
        .map(|l| {
            let start = l.find(r#"d=""#).expect("a d attribute") + 3;
            let len = l[start..].find('"').expect("closing quote");
            l[start..start + len].to_string()
        })
        .collect()
}

/// A parsed path command: its letter and its numbers.
type Cmd = (char, Vec<f64>);

/// The subpaths of a path's `d`, each a list of commands (the final `Z` dropped).
fn subpaths(d: &str) -> Vec<Vec<Cmd>> {
    let mut out: Vec<Vec<Cmd>> = Vec::new();
    for token in d.split_whitespace() {
        let (head, rest) = token.split_at(1);
        let letter = head.chars().next().unwrap();
        if letter.is_ascii_alphabetic() {
            match letter {
                'M' => out.push(vec![('M', Vec::new())]),
                'Z' => continue,
                _ => out
                    .last_mut()
                    .expect("a subpath")
                    .push((letter, Vec::new())),
            }
            if rest.is_empty() {
                continue;
            }
            let cmd = out.last_mut().unwrap().last_mut().unwrap();
            cmd.1.push(rest.parse().expect("a number"));
        } else {
            let cmd = out.last_mut().unwrap().last_mut().unwrap();
            cmd.1.push(token.parse().expect("a number"));
        }
    }
    out
}

fn end_point(cmd: &Cmd) -> [f64; 2] {
    let n = cmd.1.len();
    [cmd.1[n - 2], cmd.1[n - 1]]
}

/// How far, in pixels (roughly), screen point `p` lies off the SVG ellipse centred at `c` with
/// semi-axes `rx`, `ry` and rotation `degrees`.
fn off_ellipse(p: [f64; 2], c: [f64; 2], rx: f64, ry: f64, degrees: f64) -> f64 {
    let (s, co) = degrees.to_radians().sin_cos();
    let (dx, dy) = (p[0] - c[0], p[1] - c[1]);
    let u = [(co * dx + s * dy) / rx, (-s * dx + co * dy) / ry];
    (u[0].hypot(u[1]) - 1.0).abs() * rx.min(ry)
}

/// Asserts that `d` draws the loops of `label` exactly: one subpath per loop, `M` at its first
/// vertex, then per half-edge an `L` (a piece of ∂Ω) or one or two `A` commands ending at the
/// arrangement's vertex, whose ends lie on the half-edge's ellipse as the command's radii and
/// rotation describe it about the ellipse's centre, with the half-edge's direction and span.
fn assert_path_matches(d: &str, p: &Partition, kernel: &Kernel, canvas: &SvgCanvas, label: Label) {
    let arr = &p.arrangement();
    let loops: Vec<_> = p
        .loops(kernel)
        .into_iter()
        .filter(|l| l.label == label)
        .collect();
    let subs = subpaths(d);
    assert_eq!(subs.len(), loops.len(), "{label:?}: one subpath per loop");
    let near = |got: [f64; 2], v: Option<usize>| {
        let Some(v) = v else { return };
        let want = canvas.to_screen(arr.vertices()[v].point());
        assert!(
            (got[0] - want[0]).abs() < 6e-4 && (got[1] - want[1]).abs() < 6e-4,
            "{label:?}: {got:?} is not vertex {v} at {want:?}"
        );
    };
    for (sub, l) in subs.iter().zip(&loops) {
        let mut at = end_point(&sub[0]);
        let first = &arr.edges()[l.half_edges[0].edge];
        near(
            at,
            if l.half_edges[0].forward {
                first.from()
            } else {
                first.to()
            },
        );
        let mut cmds = sub[1..].iter();
        for &h in &l.half_edges {
            let e = &arr.edges()[h.edge];
            let (span, split) = (
                e.end() - e.start(),
                e.end() - e.start() >= 2.0 * PI - FULL_TURN_MARGIN,
            );
            let parts = match arr.curves()[e.curve()].curve() {
                Curve::Segment(_) => 1,
                Curve::Ellipse(_) if split => 2,
                Curve::Ellipse(_) => 1,
            };
            for _ in 0..parts {
                let cmd = cmds.next().expect("a command per piece");
                match (arr.curves()[e.curve()].curve(), &cmd.1[..]) {
                    (Curve::Segment(_), _) => assert_eq!(cmd.0, 'L'),
                    (Curve::Ellipse(el), &[rx, ry, degrees, large, sweep, x, y]) => {
                        assert_eq!(cmd.0, 'A');
                        let c = canvas.to_screen(el.center());
                        for q in [at, [x, y]] {
                            let off = off_ellipse(q, c, rx, ry, degrees);
                            assert!(off < 2e-3, "{label:?}: {q:?} is {off} px off {cmd:?}");
                        }
                        assert_eq!(large == 1.0, !split && span > PI);
                        // Counter-clockwise in the world is sweep-flag 0 on screen (y down).
                        assert_eq!(sweep == 0.0, h.forward);
                    }
                    _ => panic!("{label:?}: not an arc: {cmd:?}"),
                }
                at = end_point(cmd);
            }
            near(at, if h.forward { e.to() } else { e.from() });
        }
        assert!(cmds.next().is_none(), "{label:?}: no command left over");
    }
}

#[test]
fn svg_paths_are_the_partition_exactly() {
    let dir = scratch("svg");
    let kernel = Kernel::new();
    for name in ["case_study_II.json", "partition_shapes.json"] {
        let path = data(name);
        let (one, two) = (dir.join("one.svg"), dir.join("two.svg"));
        let svg = eval_svg(&path, &one);
        assert_eq!(svg, eval_svg(&path, &two), "{name}: byte-identical");

        let swarm = swarm(&path);
        let p = Partition::new(&swarm, &kernel);
        let canvas = SvgCanvas::new(frame(&swarm), WIDTH_PX).unwrap();
        let cells: Vec<usize> = (0..swarm.agents.len())
            .filter(|&i| p.cell_area()[i] > 0.0)
            .collect();
        let cell_paths = paths_filled(&svg, CELL_FILL);
        assert_eq!(
            cell_paths.len(),
            cells.len(),
            "{name}: one path per non-empty cell"
        );
        for (d, &i) in cell_paths.iter().zip(&cells) {
            assert!(d.contains('A'), "{name}: cell {i} has arcs");
            assert_path_matches(d, &p, &kernel, &canvas, Label::Cell(i));
        }
        let common_paths = paths_filled(&svg, COMMON_FILL);
        assert_eq!(common_paths.len(), p.common().len());
        for (k, d) in common_paths.iter().enumerate() {
            assert_path_matches(d, &p, &kernel, &canvas, Label::Common(k));
        }
        assert_eq!(
            svg.matches(r#"fill-rule="evenodd""#).count(),
            cells.len() + p.common().len()
        );
        let guaranteed = swarm.guaranteed_ellipses().iter().flatten().count();
        let dashed: Vec<&str> = svg
            .lines()
            .filter(|l| l.contains(r#"stroke="red""#) && l.contains("stroke-dasharray"))
            .collect();
        assert_eq!(dashed.len(), guaranteed, "{name}: dashed red ellipses");
        assert!(dashed.iter().all(|l| l.matches(" A").count() == 2));
        assert_eq!(svg.matches("<circle").count(), swarm.agents.len());
    }
}

#[test]
fn svg_holes_and_pieces_are_subpaths_of_one_path() {
    let dir = scratch("holes");
    let svg = eval_svg(&data("partition_shapes.json"), &dir.join("shapes.svg"));
    let cells = paths_filled(&svg, CELL_FILL);
    let subpath_counts: Vec<usize> = cells.iter().map(|d| subpaths(d).len()).collect();
    // Agent 0: two pieces; agent 2: its outer boundary and the hole of agent 3's disk.
    assert_eq!(subpath_counts, [2, 1, 2, 1, 1, 1, 1]);
    // Agent 4's disk bites agent 2's: what lies outside is more than half of agent 4's circle,
    // one large arc; likewise for agent 5 outside the common lens.
    for i in [4, 5] {
        let large = |c: &&Cmd| c.0 == 'A' && c.1[3] == 1.0;
        assert_eq!(
            subpaths(&cells[i]).iter().flatten().filter(large).count(),
            1
        );
    }
}

/// Runs `ptzcov arrangement` on `text` written to a scratch file.
fn arrangement_on(test: &str, text: &str) -> (Output, PathBuf) {
    let file = scratch(test).join("ellipses.txt");
    std::fs::write(&file, text).unwrap();
    (ptzcov(&[Path::new("arrangement"), &file]), file)
}

fn counts(test: &str, text: &str) -> [u64; 3] {
    let (out, _) = arrangement_on(test, text);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(keys(&v), ["edges", "faces", "seconds", "vertices"]);
    let seconds = num(&v["seconds"]);
    assert!(seconds.is_finite() && seconds >= 0.0);
    ["vertices", "edges", "faces"].map(|k| v[k].as_u64().expect("a count"))
}

#[test]
fn arrangement_counts_known_configurations() {
    let cases = [
        ("crossing", "0 0 1 1 0\n1 0 1 1 0\n", [2, 4, 4]),
        ("disjoint", "0 0 1 1 0\n3 0 1 1 0\n", [0, 2, 3]),
        ("nested", "0 0 2 2 0\n0.5 0 1 1 0\n", [0, 2, 3]),
        ("tangent", "0 0 1 1 0\n2 0 1 1 0\n", [1, 2, 3]),
        (
            "rotated",
            "0 0 2 1 0\n0 0 2 1 1.5707963267948966\n",
            [4, 8, 6],
        ),
        ("three", "0 0 1 1 0\n1 0 1 1 0\n0.5 0.8 1 1 0\n", [6, 12, 8]),
        ("comments", "# nothing\n\n   \n  # indented\n", [0, 0, 1]),
        ("tabs", "\t0\t0 1 1 0  \n# c\n1 0\t1 1 0\n", [2, 4, 4]),
    ];
    for (test, text, want) in cases {
        assert_eq!(counts(test, text), want, "{test}");
    }
    let example = std::fs::read_to_string(data("ellipses_example.txt")).unwrap();
    assert!(example.starts_with('#'));
    // Crossing (2, 4, 4) + tangent (1, 2, 3) + nested (0, 2, 3) + rotated (4, 8, 6), one outside.
    assert_eq!(counts("example", &example), [7, 16, 13]);
}

#[test]
fn arrangement_reports_every_bad_line() {
    let text = "# cx cy a b theta\n\
                0 0 1 1\n\
                0 0 x 1 0\n\
                1 1 1 1 0\n\
                0 nan 1 inf 0\n\
                0 0 0 -2 0\n\
                0 0 1 1 0 7\n\
                0 0 1e-200 1e-200 0.5\n";
    let (out, file) = arrangement_on("bad", text);
    let f = file.display();
    let expected = [
        format!("error: {f}:2: expected 5 numbers `cx cy a b theta`, found 4"),
        format!("error: {f}:3: a `x` is not a number"),
        format!("error: {f}:5: cy = NaN is not finite; b = inf is not finite"),
        format!("error: {f}:6: a = 0 must be positive; b = -2 must be positive"),
        format!("error: {f}:7: expected 5 numbers `cx cy a b theta`, found 6"),
    ];
    let stderr = String::from_utf8_lossy(&out.stderr);
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines[..5], expected, "{stderr}");
    // Line 8's determinant underflows in f64, but its sign is decided exactly: it is accepted.
    assert_eq!(lines.len(), 5, "{stderr}");
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());

    let missing = file.with_file_name("missing.txt");
    let out = ptzcov(&[Path::new("arrangement"), &missing]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.starts_with(&format!("error: {}: cannot read: ", missing.display())),
        "{stderr}"
    );
    assert_eq!((stderr.lines().count(), out.status.code()), (1, Some(2)));
    assert!(out.stdout.is_empty());
}
