//! The printed law (`"law": "paper"`, `coverage::gradient_paper`) against the exact gradient:
//! equal where the paper's three differences vanish (r = 0, no tie, no arc bordering a common
//! region of others), different by exactly the missing terms where they do not;
//! `check-gradient --law paper` fails on the case studies; `simulate` runs with it; and
//! `compare-models` (proofs/gradient.md §5).

// Agent and state indices are the point of these loops.
#![allow(clippy::needless_range_loop)]

mod cli;
mod common;

use cli::{bad_input, data, run, scratch, success};
use common::{Rng, common_region_swarm, paper_limits, paper_region, random_swarm};
use ptzcov::coverage::check::check_against;
use ptzcov::coverage::gradient::arc_flux;
use ptzcov::coverage::gradient_paper::printed_velocity;
use ptzcov::coverage::{
    Agent, AgentState, CameraMode, Label, Law, Partition, Swarm, gradient, paper_gradient,
};
use ptzcov::kernel::{Curve, Kernel};
use serde_json::Value;
use std::f64::consts::PI;
use std::path::Path;

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-300)
}

/// With r = 0 (so ∂(a − r)/∂z = a/z is what the printed Jacobian says too) and qualities that
/// never tie, the printed law is the exact gradient, component by component.
#[test]
fn paper_law_equals_the_exact_gradient_without_uncertainty_or_ties() {
    let mut nonzero = 0;
    for seed in 0..60u64 {
        let mut s = random_swarm(9000 + seed, 1 + seed as usize % 6);
        s.agents.iter_mut().for_each(|a| a.limits.r = 0.0);
        let p = Partition::new(&s, &Kernel::new());
        assert!(p.common().is_empty(), "seed {seed}: a tie");
        let (exact, paper) = (gradient(&p, &s), paper_gradient(&p, &s));
        for i in 0..s.agents.len() {
            for k in 0..6 {
                let (e, g) = (exact[i].value[k], paper[i].value[k]);
                assert!(
                    close(e, g, 1e-12),
                    "seed {seed} agent {i} state {k}: {e} vs {g}"
                );
                nonzero += usize::from(e.abs() > 1e-6);
            }
        }
    }
    assert!(nonzero > 500, "only {nonzero} nonzero components");
}

/// With r > 0 and no tie the two laws agree on every state but z, and for one agent whose
/// region lies inside Ω (φ = 1) they differ on z by f·∮(r/z)·R u × q' = f·π·r·(a + b − 2r)/z,
/// the printed (a − r)/z against the true a/z.
#[test]
fn paper_law_differs_from_the_exact_gradient_in_z_by_the_scaled_jacobian() {
    let limits = paper_limits(0.1);
    let mut rng = Rng::new(77);
    for _ in 0..20 {
        let state = AgentState {
            x: rng.range(1.2, 1.6),
            y: rng.range(0.9, 1.3),
            z: rng.range(0.6, 1.0),
            theta: rng.range(-PI, PI),
            h: rng.range(-0.4, 0.4),
            delta: rng.range(0.3, 0.45),
        };
        let s = Swarm::new(
            paper_region(),
            vec![Agent { state, limits }],
            CameraMode::Ptz,
        );
        let p = Partition::new(&s, &Kernel::new());
        assert!(p.regions_inside());
        let (e, g) = (gradient(&p, &s)[0].value, paper_gradient(&p, &s)[0].value);
        for k in [0, 1, 3, 4, 5] {
            assert!(close(e[k], g[k], 1e-12), "state {k}: {} vs {}", e[k], g[k]);
        }
        let f = s.agents[0].footprint();
        let (r, z) = (limits.r, state.z);
        let expected = p.quality()[0] * PI * r * (f.a + f.b - 2.0 * r) / z;
        assert!(
            close(e[2] - g[2], expected, 1e-9),
            "{} vs {expected}",
            e[2] - g[2]
        );
    }
}

/// Agent 0 is better than two agents tied over a common region it overlaps: the printed law
/// drops exactly the arcs of ∂W_0 bordering that region, and otherwise equals the exact
/// gradient in x (no Jacobian or area term differs there).
#[test]
fn paper_law_drops_exactly_the_arcs_bordering_common_regions() {
    let s = common_region_swarm();
    let p = Partition::new(&s, &Kernel::new());
    assert_eq!(p.common().len(), 1, "j and k tie");
    let arr = p.arrangement();
    let c = p.curve_of_agent()[0].unwrap();
    let Curve::Ellipse(e) = arr.curves()[c].curve() else {
        unreachable!()
    };
    let vel = printed_velocity(&s, 0);
    let mut missing = [0.0; 6];
    for &ed in arr.curves()[c].edges() {
        if let (Label::Cell(0), Label::Common(l)) = (p.sides()[ed][0], p.sides()[ed][1]) {
            let flux = arc_flux(&e, &vel, &arr.edges()[ed].span());
            for (m, f) in missing.iter_mut().zip(flux) {
                *m += (p.quality()[0] - p.common()[l].quality) * f;
            }
        }
    }
    let (exact, paper) = (gradient(&p, &s)[0], paper_gradient(&p, &s)[0]);
    assert!(missing[0].abs() > 1e-3, "nothing missing in x");
    for k in [0, 1, 3] {
        let want = exact.value[k] - missing[k];
        assert!(
            close(paper.value[k], want, 1e-12),
            "state {k}: {} vs {want}",
            paper.value[k]
        );
    }
}

/// Two agents of equal quality whose regions overlap, r = 0: the printed area term
/// ∂f/∂z·∫_{W_i}φ is the right derivative when ∂f/∂z < 0 and misses the common region on the
/// left, so check-gradient fails it on the left side of z only.
#[test]
fn paper_area_term_at_a_tie_is_one_sided_derivative_of_one_side_only() {
    let limits = paper_limits(0.0);
    let a = AgentState {
        x: 1.0,
        y: 1.0,
        z: 1.0,
        theta: 0.3,
        h: 0.1,
        delta: 0.4,
    };
    let b = AgentState {
        x: 1.5,
        y: 1.1,
        theta: 2.0,
        ..a
    };
    let s = Swarm::new(
        paper_region(),
        [a, b].map(|state| Agent { state, limits }).to_vec(),
        CameraMode::Ptz,
    );
    let p = Partition::new(&s, &Kernel::new());
    assert_eq!(p.common().len(), 1);
    assert!(s.quality_gradient(0)[0] < 0.0);
    let (exact, paper) = (gradient(&p, &s), paper_gradient(&p, &s));
    for i in 0..2 {
        assert!(close(paper[i].value[2], exact[i].right[2], 1e-12));
        assert!((paper[i].value[2] - exact[i].left[2]).abs() > 1e-3);
        // θ carries no quality: no kink, and the laws agree.
        assert!(close(paper[i].value[3], exact[i].value[3], 1e-12));
    }
    let checks = check_against(&s, &paper, 1e-6, 1e-9);
    let failed: Vec<(usize, &str)> = checks
        .iter()
        .filter(|c| !c.ok)
        .map(|c| (c.agent, c.state))
        .collect();
    assert!(!failed.is_empty() && failed.iter().all(|f| ["z", "h", "delta"].contains(&f.1)));
    assert!(check_against(&s, &exact, 1e-6, 1e-9).iter().all(|c| c.ok));
}

fn json(text: &str) -> Value {
    serde_json::from_str(text).expect("JSON")
}

/// `check-gradient --law paper` on both case studies: exit code 1 (a failed check), the
/// report says which law, and exactly the z components fail, each by more than 10 % (the
/// printed (a − r)/z); the exact law passes on the same states, and `"law": "paper"` in the
/// scenario selects the printed law without the flag.
#[test]
fn check_gradient_with_the_paper_law_fails_on_the_case_studies() {
    let dir = scratch("check_gradient_paper");
    for name in ["case_study_I.json", "case_study_II.json"] {
        let path = data(name);
        let p = path.to_str().unwrap();
        let out = run(&["check-gradient", p, "--law", "paper", "--json"]);
        assert_eq!(out.status.code(), Some(1), "{name}");
        let stderr = String::from_utf8(out.stderr).unwrap();
        assert!(stderr.contains("of the paper law's gradient are outside the tolerance"));
        let report = json(&String::from_utf8(out.stdout).unwrap());
        assert_eq!(report["law"], "paper");
        let comps = report["components"].as_array().unwrap();
        let failed: Vec<&Value> = comps.iter().filter(|c| c["ok"] == false).collect();
        assert_eq!(failed.len(), comps.len() / 6, "{name}: one per agent");
        for c in &failed {
            assert_eq!(c["state"], "z");
            let err = c["differences"][0]["relative_error"].as_f64().unwrap();
            assert!(err > 0.1, "{name}: {err}");
        }
        let exact = json(&success(&["check-gradient", p, "--law", "exact", "--json"]));
        assert_eq!(
            (exact["law"].as_str(), exact["failures"].as_u64()),
            (Some("exact"), Some(0))
        );

        let mut v = json(&std::fs::read_to_string(&path).unwrap());
        v["simulation"]["law"] = "paper".into();
        let file = dir.join(name);
        std::fs::write(&file, v.to_string()).unwrap();
        let out = run(&["check-gradient", file.to_str().unwrap(), "--json"]);
        assert_eq!(out.status.code(), Some(1));
        assert_eq!(json(&String::from_utf8(out.stdout).unwrap()), report);
    }
}

/// A misspelt law is bad input naming the field; a bad `--law` value too.
#[test]
fn law_is_validated() {
    let dir = scratch("law_is_validated");
    let mut v = json(&std::fs::read_to_string(data("case_study_I.json")).unwrap());
    v["simulation"]["law"] = "printed".into();
    let file = dir.join("bad.json");
    std::fs::write(&file, v.to_string()).unwrap();
    let stderr = bad_input(&["check-gradient", file.to_str().unwrap()]);
    assert!(
        stderr.contains("simulation.law: unknown variant `printed`, expected `exact` or `paper`"),
        "{stderr}"
    );
    let case = data("case_study_I.json");
    let stderr = bad_input(&["check-gradient", case.to_str().unwrap(), "--law", "papr"]);
    assert!(stderr.contains("possible values: exact, paper"), "{stderr}");
}

/// `simulate --law paper` runs, says so in summary.json, never lets H decrease in monotone
/// mode, and steers differently from the exact law.
#[test]
fn simulate_with_the_paper_law_runs_and_reports() {
    let dir = scratch("simulate_paper");
    let case = data("case_study_I.json");
    let mut finals = Vec::new();
    for law in ["paper", "exact"] {
        let out = dir.join(law);
        let args = [
            "simulate",
            case.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--mode",
            "monotone",
            "--t-final",
            "1",
            "--law",
            law,
            "--quiet",
        ];
        success(&args);
        let summary = json(&std::fs::read_to_string(out.join("summary.json")).unwrap());
        let reported = summary.get("law").and_then(Value::as_str);
        assert_eq!(reported, (law == "paper").then_some("paper"));
        assert_eq!(summary["stop"], "final_time");
        assert_eq!(summary["h_decreases"], 0);
        finals.push(summary["final_H"].as_f64().unwrap());
    }
    assert!(finals[0] < finals[1], "{finals:?}");
}

/// The law, the swarm and the settings of a library run: the paper law's monotone run keeps H
/// non-decreasing at every step.
#[test]
fn monotone_paper_law_never_decreases_h() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/case_study_II.json");
    let sc = ptzcov::io::load_scenario(&path).unwrap();
    let settings = ptzcov::sim::Settings {
        t_final: 0.5,
        law: Law::Paper,
        ..ptzcov::sim::Settings::from_scenario(&sc.simulation, ptzcov::sim::Mode::Monotone)
    };
    let run = ptzcov::simulate(&sc.swarm, &settings, &mut |_| {});
    assert!(run.steps.len() > 2);
    assert!(
        run.steps
            .windows(2)
            .all(|w| w[1].objective >= w[0].objective)
    );
}

/// `compare-models` with a short horizon: the same bytes twice (files and stdout), every
/// combination on both cases, and bad flags are bad input.
#[test]
fn compare_models_is_deterministic_and_checks_its_flags() {
    let dir = scratch("compare_models");
    let mut outputs = Vec::new();
    for k in 0..2 {
        let out = dir.join(format!("run{k}"));
        let args = [
            "compare-models",
            "--out",
            out.to_str().unwrap(),
            "--t-final",
            "0.3",
        ];
        let stdout = success(&args);
        let files: Vec<Vec<u8>> = ["compare-models.json", "compare-models.svg"]
            .iter()
            .map(|f| std::fs::read(out.join(f)).unwrap())
            .collect();
        outputs.push((stdout, files));
    }
    assert_eq!(outputs[0], outputs[1]);
    let report = json(std::str::from_utf8(&outputs[0].1[0]).unwrap());
    let rows = report["rows"].as_array().unwrap();
    let n = report["combinations"].as_array().unwrap().len();
    assert_eq!(rows.len(), 2 * n);
    assert!(rows.iter().all(|r| r["stop"] == "final_time"));
    // Measured with the truly guaranteed regions whatever steered: equal to the claim for the
    // exact footprint's inscribed regions, below it for eq. (9)'s (the tilts are not 0 yet).
    for r in rows {
        let (claimed, truly) = (
            r["claimed_area"].as_f64().unwrap(),
            r["guaranteed_area"].as_f64().unwrap(),
        );
        match r["model"].as_str().unwrap() {
            "exact+inscribed" => assert_eq!(claimed, truly),
            "paper+paper" => assert!(claimed > truly + 1e-3, "{r}"),
            _ => assert!(claimed > truly, "{r}"),
        }
    }
    assert_eq!(outputs[0].0.lines().count(), 1 + 2 * n);
    let target = dir.join("bad");
    let t = target.to_str().unwrap();
    for args in [
        vec!["compare-models", "--out", t, "--t-final", "-1"],
        vec!["compare-models", "--out", t, "--mode", "sideways"],
        vec!["compare-models", "--out", t, "--data", "/nonexistent"],
        vec!["compare-models", "--out", t, "--t-final", "1e9"],
    ] {
        bad_input(&args);
        assert!(!target.exists(), "{args:?} wrote something");
    }
}
