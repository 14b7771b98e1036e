//! Certified enclosures (src/certify, proofs/enclosures.md): they contain the independent
//! 256-bit reference and the f64 results, on random and degenerate configurations.

mod cli;
mod common;

use ptzcov::certify::{Arith, Big, Enclosures, enclose, reference};
use ptzcov::coverage::{Partition, Swarm};
use ptzcov::kernel::Kernel;

type R = Big<256>;

fn inside(b: [f64; 2], x: &R, what: &str) {
    assert!(
        b[0] <= x.lo() && x.hi() <= b[1],
        "{what}: enclosure {b:?} does not contain the reference [{}, {}]",
        x.lo(),
        x.hi()
    );
}

fn holds(b: [f64; 2], x: f64, what: &str) {
    assert!(
        b[0] <= x && x <= b[1],
        "{what}: {b:?} does not contain the f64 value {x}"
    );
}

/// Every enclosure of `s` contains the 256-bit reference (itself ≤ 1e-60 wide) and the f64
/// value; returns the enclosures and the relative width of H's.
fn check(s: &Swarm) -> (Enclosures, f64) {
    let p = Partition::new(s, &Kernel::new());
    let e = enclose(&p, s);
    let (a, h) = reference::<R>(&p, s, 300);
    let h = h.expect("uniform density");
    // The areas' reference is 2⁻³⁰⁰-sharp; H's also carries near-ties of quality, whose
    // labels were decided in f64 (proofs/enclosures.md §5).
    for x in a.cells.iter().chain(&a.commons) {
        assert!(x.width() <= 1e-60, "reference width {}", x.width());
    }
    assert!(
        h.width() <= 1e-15 * h.hi().abs(),
        "reference width {}",
        h.width()
    );
    let hb = e.h.expect("certified");
    inside(hb, &h, "H");
    // The end-point interval arithmetic encloses it too.
    let iv = enclose_with(&p, &qualities::<Iv>(s), Some(1.0), Some(s));
    inside(iv.h.unwrap(), &h, "H (Iv)");
    holds(hb, p.objective(), "H");
    for (i, (b, x)) in e.cell_area.iter().zip(&a.cells).enumerate() {
        inside(*b, x, &format!("|W_{i}|"));
        holds(*b, p.cell_area()[i], &format!("|W_{i}|"));
    }
    for (k, (b, x)) in e.common_area.iter().zip(&a.commons).enumerate() {
        inside(*b, x, &format!("common {k}"));
        holds(*b, p.common_area()[k], &format!("common {k}"));
    }
    inside(e.neutral_area, &a.neutral, "|O|");
    holds(e.neutral_area, p.neutral_area(), "|O|");
    let rel = (hb[1] - hb[0]) / hb[1].abs().max(f64::MIN_POSITIVE);
    (e, rel)
}

#[test]
fn enclosures_contain_the_reference_on_random_swarms() {
    let mut worst: f64 = 0.0;
    for seed in 0..12 {
        let (_, rel) = check(&common::random_swarm(seed, 2 + (seed as usize % 9)));
        worst = worst.max(rel);
    }
    eprintln!("worst relative width of H: {worst:e}");
    assert!(worst <= 1e-12, "relative width of H {worst}");
}

use ptzcov::certify::{Iv, enclose_with, qualities, reference_with};
use ptzcov::coverage::{Region, Uniform};
use ptzcov::kernel::Ellipse;

/// The enclosures of the partition of Ω = [−3, 5] × [−3, 3] by `ellipses` with exact qualities
/// `q` contain the 256-bit reference and the f64 values.
fn check_ellipses(name: &str, ellipses: &[Option<Ellipse>], q: &[f64]) -> Partition {
    let omega = Region::new(vec![[-3.0, -3.0], [5.0, -3.0], [5.0, 3.0], [-3.0, 3.0]]).unwrap();
    let p = Partition::build(&omega, ellipses, q.to_vec(), &Uniform, &Kernel::new());
    let qi: Vec<Iv> = q.iter().map(|&f| Iv::exact(f)).collect();
    let qr: Vec<R> = q.iter().map(|&f| R::exact(f)).collect();
    let e = enclose_with(&p, &qi, Some(1.0), None);
    let (a, h) = reference_with::<R>(&p, &qr, Some(1.0), 300);
    let hb = e.h.unwrap();
    inside(hb, &h.unwrap(), &format!("{name}: H"));
    holds(hb, p.objective(), &format!("{name}: H"));
    for (i, b) in e.cell_area.iter().enumerate() {
        inside(*b, &a.cells[i], &format!("{name}: |W_{i}|"));
        holds(*b, p.cell_area()[i], &format!("{name}: |W_{i}|"));
    }
    for (k, b) in e.common_area.iter().enumerate() {
        inside(*b, &a.commons[k], &format!("{name}: common {k}"));
        holds(*b, p.common_area()[k], &format!("{name}: common {k}"));
    }
    inside(e.neutral_area, &a.neutral, &format!("{name}: |O|"));
    // |Ω| = 48 exactly: the regions' enclosures must add up to an interval containing it.
    let total = e
        .cell_area
        .iter()
        .chain(&e.common_area)
        .fold(e.neutral_area, |s, b| [s[0] + b[0], s[1] + b[1]]);
    assert!(
        total[0] - 1e-12 <= 48.0 && 48.0 <= total[1] + 1e-12,
        "{name}: {total:?}"
    );
    assert!(
        hb[1] - hb[0] <= 1e-13 * hb[1].abs().max(1.0),
        "{name}: width {hb:?}"
    );
    p
}

fn circle(c: [f64; 2], r: f64) -> Option<Ellipse> {
    Some(Ellipse::from_axes(c, r, r, 0.0).unwrap())
}

#[test]
fn enclosures_contain_the_reference_on_degenerate_configurations() {
    let tilted = |c, a, b, t| Some(Ellipse::from_axes(c, a, b, t).unwrap());
    // Externally tangent circles, and one tangent to ∂Ω from inside.
    check_ellipses(
        "tangent",
        &[
            circle([0.0, 0.0], 1.0),
            circle([2.0, 0.0], 1.0),
            circle([0.0, -2.0], 1.0),
        ],
        &[0.5, 0.7, 0.6],
    );
    // Internally tangent: the small circle inside the big one touches it at (2, 0).
    check_ellipses(
        "internally tangent",
        &[circle([0.0, 0.0], 2.0), circle([1.0, 0.0], 1.0)],
        &[0.3, 0.8],
    );
    // Nested without contact: the better small one is a hole in the big one's cell; the worse
    // small one has an empty cell.
    let p = check_ellipses(
        "nested and empty",
        &[
            circle([0.0, 0.0], 2.5),
            circle([0.5, 0.3], 0.5),
            circle([-0.7, -0.2], 0.4),
        ],
        &[0.4, 0.9, 0.1],
    );
    assert_eq!(p.cell_area()[2], 0.0);
    // Twins: one footprint, two agents, tied (a common region), and a third crossing them.
    let t = tilted([1.0, 0.5], 1.5, 0.7, 0.3);
    let p = check_ellipses("twins", &[t, t, circle([1.5, 1.0], 0.9)], &[0.6, 0.6, 0.5]);
    assert_eq!(p.common().len(), 1);
    // Ties between distinct footprints, one crossing ∂Ω.
    let p = check_ellipses(
        "ties",
        &[
            circle([0.0, 0.0], 1.2),
            circle([1.0, 0.2], 1.1),
            tilted([4.5, 2.5], 1.0, 0.6, 1.0),
        ],
        &[0.55, 0.55, 0.2],
    );
    assert!(!p.common().is_empty());
    // A split cell: a long thin ellipse cut in two by a better circle across its middle.
    check_ellipses(
        "split",
        &[tilted([1.0, 0.0], 2.5, 0.4, 0.1), circle([1.0, 0.1], 0.8)],
        &[0.3, 0.9],
    );
    // An empty region and a full-Ω cover by an ellipse containing Ω.
    check_ellipses(
        "empty region",
        &[None, circle([1.0, 0.0], 1.0)],
        &[0.9, 0.4],
    );
    check_ellipses(
        "cover",
        &[circle([1.0, 0.0], 10.0), circle([1.0, 0.0], 1.0)],
        &[0.4, 0.5],
    );
}

#[test]
fn near_tangent_and_near_tie_swarms_are_enclosed() {
    for (seed, gap) in [(1, 0.0), (2, 1e-9), (3, -1e-12), (4, 1e-15), (5, -3e-16)] {
        check(&common::near_tangent_swarm(seed, gap, 4));
    }
    // Near-ties of quality: states differing in the last bit.
    let mut s = common::random_swarm(7, 6);
    let first = s.agents[0].state;
    for a in s.agents.iter_mut().skip(1).take(3) {
        (a.state.z, a.state.h, a.state.delta) = (first.z.next_up(), first.h, first.delta);
    }
    check(&s);
}

/// Whether the interval `b` meets [x − tol, x + tol].
fn near(b: [f64; 2], x: f64, tol: f64) -> bool {
    b[0] - tol <= x && x <= b[1] + tol
}

#[test]
fn gradient_enclosures_contain_the_f64_gradient() {
    for seed in 0..8 {
        let s = common::random_swarm(100 + seed, 3 + seed as usize % 6);
        let p = Partition::new(&s, &Kernel::new());
        let e = enclose(&p, &s);
        let g = ptzcov::coverage::gradient(&p, &s);
        for (i, gi) in g.iter().enumerate() {
            let Some(b) = &e.gradient[i] else { continue };
            for k in 0..6 {
                // The f64 gradient carries its own rounding (and the f64 ellipse's): a few
                // ulps of the terms it sums.
                let tol = 1e-13 * (1.0 + gi.right[k].abs());
                assert!(
                    near(b.right[k], gi.right[k], tol),
                    "{seed} {i} {k}: {:?} {}",
                    b.right[k],
                    gi.right[k]
                );
                assert!(
                    near(b.left[k], gi.left[k], tol),
                    "{seed} {i} {k}: {:?} {}",
                    b.left[k],
                    gi.left[k]
                );
                assert!(b.right[k][1] - b.right[k][0] <= 1e-11 * (1.0 + gi.right[k].abs()));
            }
        }
    }
}

/// The mean-value property along a shrinking perturbation: with H's certified enclosures at X
/// and X + ε·e_k, the difference quotient's enclosure meets the trapezoid of the gradient
/// enclosures at both ends up to O(ε²) (H is C³ between contact events; a step that changes
/// the arrangement's combinatorics is skipped). A wrong gradient leaves a gap that does not
/// shrink: at ε = 10⁻⁵ the bound 10³ε² is 10⁻⁷.
#[test]
fn difference_quotients_shrink_onto_the_gradient_enclosure() {
    let mut checked = 0;
    for seed in 0..4 {
        let s = common::random_swarm(200 + seed, 4);
        let p0 = Partition::new(&s, &Kernel::new());
        let e0 = enclose(&p0, &s);
        let h0 = e0.h.unwrap();
        for i in 0..s.agents.len() {
            for k in 0..6 {
                let Some(g0) = &e0.gradient[i] else { continue };
                let mut gaps = Vec::new();
                for eps in [1e-3, 1e-4, 1e-5] {
                    let mut t = s.clone();
                    let mut x = t.agents[i].state.to_array();
                    x[k] += eps;
                    let eps = x[k] - s.agents[i].state.to_array()[k]; // the step taken exactly
                    t.agents[i].state = ptzcov::coverage::AgentState::from_array(x);
                    let p1 = Partition::new(&t, &Kernel::new());
                    if p1.arrangement().vertices().len() != p0.arrangement().vertices().len() {
                        break;
                    }
                    let e1 = enclose(&p1, &t);
                    let Some(g1) = &e1.gradient[i] else { break };
                    let h1 = e1.h.unwrap();
                    let dq = [(h1[0] - h0[1]) / eps, (h1[1] - h0[0]) / eps];
                    let (a, b) = (g0.right[k], g1.left[k]);
                    let trap = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
                    let gap = (dq[0] - trap[1]).max(trap[0] - dq[1]).max(0.0);
                    gaps.push((eps, gap, trap));
                }
                for &(eps, gap, trap) in &gaps {
                    let scale = 1.0 + trap[1].abs();
                    assert!(
                        gap <= 1e3 * scale * eps * eps,
                        "agent {i} state {k}: ε = {eps:e}, gap {gap:e}, {gaps:?}"
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 100, "{checked}");
}

fn eval_certify(path: &str) -> serde_json::Value {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_ptzcov"))
        .args(["eval", path, "--json", "--certify"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn pair(v: &serde_json::Value) -> [f64; 2] {
    [v[0].as_f64().unwrap(), v[1].as_f64().unwrap()]
}

#[test]
fn eval_certify_reports_enclosures_of_both_case_studies() {
    for path in ["data/case_study_I.json", "data/case_study_II.json"] {
        let v = eval_certify(path);
        assert_eq!(v["certified"], true);
        let h = pair(&v["H_enclosure"]);
        holds(h, v["H"].as_f64().unwrap(), path);
        assert!(h[1] - h[0] <= 1e-12 * h[1], "{path}: {h:?}");
        holds(
            pair(&v["neutral_area_enclosure"]),
            v["neutral_area"].as_f64().unwrap(),
            path,
        );
        for a in v["agents"].as_array().unwrap() {
            holds(
                pair(&a["cell_area_enclosure"]),
                a["cell_area"].as_f64().unwrap(),
                path,
            );
            holds(
                pair(&a["quality_enclosure"]),
                a["quality"].as_f64().unwrap(),
                path,
            );
            for k in ptzcov::coverage::STATE_NAMES {
                let g = pair(&a["gradient_enclosure"][k]);
                let f = a["gradient"][k].as_f64().unwrap();
                assert!(near(g, f, 1e-12 * (1.0 + f.abs())), "{path} {k}: {g:?} {f}");
            }
        }
    }
    // Without --certify the report has no enclosures.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_ptzcov"))
        .args(["eval", "data/case_study_I.json", "--json"])
        .output()
        .unwrap();
    assert!(!String::from_utf8_lossy(&out.stdout).contains("enclosure"));
}

#[test]
fn a_gaussian_density_is_reported_not_certified() {
    let v = eval_certify("tests/regressions/cases/density_weight_1e-20.json");
    assert_eq!(v["certified"], false);
    assert!(v.get("H_enclosure").is_none());
    assert!(v["agents"][0].get("gradient_enclosure").is_none());
    // The areas are geometry: still enclosed.
    let a = &v["agents"][0];
    holds(
        pair(&a["cell_area_enclosure"]),
        a["cell_area"].as_f64().unwrap(),
        "cell",
    );
}

#[test]
fn another_model_has_h_enclosed_but_its_gradient_not_certified() {
    // The gradient enclosures use eqs. (5) and (9)'s Jacobians: under the inscribed region they
    // would enclose the wrong derivative, so they are left out; H is of the ellipses built.
    let mut file: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string("data/case_study_I.json").unwrap()).unwrap();
    file["model"] = serde_json::json!({"footprint": "exact", "guaranteed": "inscribed"});
    let path =
        std::env::temp_dir().join(format!("ptzcov-certify-model-{}.json", std::process::id()));
    std::fs::write(&path, file.to_string()).unwrap();
    let v = eval_certify(path.to_str().unwrap());
    std::fs::remove_file(&path).unwrap();
    holds(pair(&v["H_enclosure"]), v["H"].as_f64().unwrap(), "H");
    for a in v["agents"].as_array().unwrap() {
        assert!(a.get("gradient_enclosure").is_none(), "{a}");
        holds(
            pair(&a["cell_area_enclosure"]),
            a["cell_area"].as_f64().unwrap(),
            "cell",
        );
    }
}

/// Relative widths of H's enclosure on `count` random swarms of 100 agents (both generators:
/// the benchmark's square and the paper's region), sorted.
fn widths(count: u64) -> Vec<f64> {
    let mut w: Vec<f64> = (0..count)
        .flat_map(|seed| {
            [
                ptzcov::workload::random_swarm(100, seed),
                common::random_swarm(seed, 100),
            ]
        })
        .map(|s| {
            let p = Partition::new(&s, &Kernel::new());
            let h = enclose(&p, &s).h.unwrap();
            (h[1] - h[0]) / h[1]
        })
        .collect();
    w.sort_by(f64::total_cmp);
    w
}

#[test]
fn h_enclosures_of_100_agent_swarms_are_within_1e_12_relative() {
    let w = widths(1);
    assert!(w.iter().all(|&x| x <= 1e-12), "{w:?}");
}

/// The width distribution the README reports:
/// `cargo test --release --test certify width_distribution -- --ignored --nocapture`.
#[test]
#[ignore]
fn width_distribution() {
    let w = widths(50);
    let q = |f: f64| w[((w.len() - 1) as f64 * f) as usize];
    eprintln!(
        "{} swarms of 100 agents: relative width of H min {:.2e}, median {:.2e}, 90 % {:.2e}, max {:.2e}",
        w.len(),
        q(0.0),
        q(0.5),
        q(0.9),
        q(1.0)
    );
    assert!(q(1.0) <= 1e-12);
}

mod steps {
    use super::common;
    use ptzcov::certify::compare::{StepClass, classify_step};

    #[test]
    fn a_one_ulp_change_of_zoom_is_decided_by_refinement() {
        let old = common::random_swarm(11, 5);
        let mut new = old.clone();
        new.agents[2].state.delta = new.agents[2].state.delta.next_up();
        let c = classify_step(&old, &new);
        assert!(c.bits >= 128, "{c:?}");
        let back = classify_step(&new, &old);
        let opposite = match c.class {
            StepClass::ProvenAscent => StepClass::ProvenDecrease,
            StepClass::ProvenDecrease => StepClass::ProvenAscent,
            other => panic!("undecided: {other:?} {c:?}"),
        };
        assert_eq!(back.class, opposite);
    }

    #[test]
    fn equal_h_at_different_states_stays_undecided_at_the_limit() {
        // One disc well inside Ω moved by one ulp: the exact H is unchanged.
        let mut old = common::random_swarm(3, 1);
        old.agents[0].state = ptzcov::coverage::AgentState {
            x: 1.2,
            y: 1.1,
            z: 0.5,
            theta: 0.0,
            h: 0.0,
            delta: 0.3,
        };
        let mut new = old.clone();
        new.agents[0].state.x = 1.2f64.next_up();
        let c = classify_step(&old, &new);
        assert_eq!((c.class, c.bits), (StepClass::Undecided, 512), "{c:?}");
        assert_eq!(
            classify_step(&old, &old).class,
            StepClass::ProvenNonDecrease
        );
    }
}

/// `simulate --certify` and `reproduce --certify` (src/sim/certified.rs, proofs/enclosures.md
/// §8).
mod runs {
    use super::cli;
    use serde_json::Value;
    use std::path::Path;

    /// Runs `simulate SCENARIO --certify ARGS`; its summary and certificates.csv's rows.
    fn certified(test: &str, scenario: &Path, args: &[&str]) -> (Value, Vec<Vec<String>>) {
        let dir = cli::scratch(test);
        let out = dir.join("run");
        let (scenario, out_s) = (scenario.to_str().unwrap(), out.to_str().unwrap());
        let mut all = vec!["simulate", scenario, "--out", out_s, "--certify", "--quiet"];
        all.extend(args);
        let table = cli::success(&all);
        assert!(table.contains("steps proven ascent"), "{table}");
        let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
        let csv = std::fs::read_to_string(out.join("certificates.csv")).unwrap();
        let rows = csv
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(String::from).collect())
            .collect();
        (serde_json::from_str(&summary).unwrap(), rows)
    }

    /// The class counts of `summary`, checked against `rows` and the step count.
    fn classes(summary: &Value, rows: &[Vec<String>]) -> [usize; 5] {
        assert_eq!(summary["certify"], true);
        let c = &summary["step_classes"];
        let names = [
            "proven_ascent",
            "proven_non_decrease",
            "undecided",
            "proven_decrease",
            "not_certified",
        ];
        let counts = names.map(|n| c[n].as_u64().unwrap() as usize);
        assert_eq!(
            counts.iter().sum::<usize>(),
            summary["steps"].as_u64().unwrap() as usize
        );
        assert_eq!(rows.len(), summary["steps"].as_u64().unwrap() as usize);
        for (n, &k) in names.iter().zip(&counts) {
            assert_eq!(rows.iter().filter(|r| r[2] == *n).count(), k, "{n}");
        }
        counts
    }

    #[test]
    fn monotone_certified_runs_of_the_case_studies_prove_no_decrease() {
        for case in ["case_study_I.json", "case_study_II.json"] {
            let (s, rows) = certified(
                "monotone",
                &cli::data(case),
                &["--mode", "monotone", "--t-final", "1"],
            );
            let [ascent, non_decrease, undecided, decrease, not_certified] = classes(&s, &rows);
            assert_eq!((decrease, not_certified), (0, 0), "{case}: {s}");
            assert!(ascent + non_decrease > 0, "{case}");
            eprintln!("{case}: {undecided} undecided steps");
            // Every accepted step: H's enclosure at its end lies above the one at its start.
            for r in &rows {
                let f = |k: usize| r[k].parse::<f64>().unwrap();
                assert!(f(6) >= f(5), "{r:?}");
            }
            assert_eq!(s["ascent_certificates"]["not_certified"], 0);
            acceptance_adds_up(&s);
        }
    }

    /// `summary`'s `certified_acceptance` (monotone mode) accounts for every proposed step
    /// length: accepted or refused for one reason; enclosed unless the computed H refused it.
    fn acceptance_adds_up(summary: &Value) -> [u64; 3] {
        let a = &summary["certified_acceptance"];
        let n = |k: &str| a[k].as_u64().unwrap_or_else(|| panic!("{k} in {summary}"));
        let refused = [
            n("refused_computed_decrease"),
            n("refused_proven_decrease"),
            n("refused_undecided"),
        ];
        let steps = summary["steps"].as_u64().unwrap();
        let rejected = summary["rejected_steps"].as_u64().unwrap();
        assert_eq!(refused.iter().sum::<u64>(), rejected, "{summary}");
        assert_eq!(n("proposals"), steps + rejected, "{summary}");
        assert_eq!(n("enclosed"), n("proposals") - refused[0], "{summary}");
        assert!(n("refined_512") <= n("refined_128") && n("refined_128") <= n("enclosed"));
        refused
    }

    /// The full monotone runs of both case studies, as `reproduce` does them:
    /// `cargo test --release --test certify full_monotone_reproduce -- --ignored`.
    #[test]
    #[ignore]
    fn full_monotone_reproduce_proves_no_decrease() {
        let dir = cli::scratch("full_monotone");
        let out = dir.join("out");
        let args = ["reproduce", "--out", out.to_str().unwrap(), "--quiet"];
        cli::success(&[&args[..], &["--mode", "monotone", "--certify"]].concat());
        let summary: Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap())
                .unwrap();
        for r in summary["runs"].as_array().unwrap() {
            let c = &r["step_classes"];
            assert_eq!(c["proven_decrease"], 0, "{r}");
            assert_eq!(c["not_certified"], 0, "{r}");
            assert_eq!(r["stop"], "converged", "{r}");
            let name = format!(
                "{}-{}",
                r["case"].as_str().unwrap(),
                r["camera"].as_str().unwrap()
            );
            let own = std::fs::read_to_string(out.join(&name).join("summary.json")).unwrap();
            let [computed, proven, undecided] =
                acceptance_adds_up(&serde_json::from_str(&own).unwrap());
            eprintln!(
                "{}: {} steps, {} undecided; refused: {computed} computed decrease, {proven} \
                 proven decrease, {undecided} undecided; {} s",
                name, r["steps"], c["undecided"], r["seconds"]
            );
        }
    }

    #[test]
    fn fixed_steps_that_decrease_h_are_proven_decreases() {
        // Case study I's explicit steps of 0.1 s overshoot after a few seconds.
        let (s, rows) = certified(
            "fixed",
            &cli::data("case_study_I.json"),
            &["--mode", "fixed", "--t-final", "5"],
        );
        let [_, _, undecided, decrease, _] = classes(&s, &rows);
        assert!(decrease > 0, "{s}");
        assert!(s.get("certified_acceptance").is_none(), "{s}");
        // Every decrease the f64 values show is proven or undecided, never an ascent.
        assert!(
            decrease + undecided >= s["h_decreases"].as_u64().unwrap() as usize,
            "{s}"
        );
        for r in rows.iter().filter(|r| r[2] == "proven_decrease") {
            let f = |k: usize| r[k].parse::<f64>().unwrap();
            assert!(f(7) < f(4), "{r:?}");
        }
    }

    #[test]
    fn a_gaussian_density_runs_not_certified() {
        // Case study I with a Gaussian bump on a uniform base.
        let mut v: Value =
            serde_json::from_str(&std::fs::read_to_string(cli::data("case_study_I.json")).unwrap())
                .unwrap();
        v["density"] = serde_json::json!({"kind": "gaussian_mixture", "base": 1.0,
            "components": [{"weight": 1.0, "mean": [1.0, 1.0], "sigma": [0.3, 0.2]}]});
        let case = cli::scratch("gaussian_scenario").join("gaussian.json");
        std::fs::write(&case, v.to_string()).unwrap();
        for mode in ["monotone", "flow"] {
            let (s, rows) = certified("gaussian", &case, &["--mode", mode, "--t-final", "0.3"]);
            let [.., not_certified] = classes(&s, &rows);
            assert!(
                not_certified > 0 && not_certified == rows.len(),
                "{mode}: {s}"
            );
            let a = &s["ascent_certificates"];
            assert_eq!(a["not_certified"].as_u64().unwrap() as usize, rows.len());
        }
    }

    #[test]
    fn bad_certify_flags_exit_2_without_output() {
        let dir = cli::scratch("bad_flags");
        let out = dir.join("run");
        let scenario = cli::data("case_study_I.json");
        let (sc, o) = (scenario.to_str().unwrap(), out.to_str().unwrap());
        for args in [
            vec!["simulate", sc, "--out", o, "--certify=yes"],
            vec![
                "simulate",
                sc,
                "--out",
                o,
                "--certify",
                "--mode",
                "fixed",
                "--rtol",
                "1e-3",
            ],
            vec!["reproduce", "--out", o, "--certify", "--certify"],
        ] {
            cli::bad_input(&args);
            assert!(!out.exists(), "{args:?}");
        }
    }
}
