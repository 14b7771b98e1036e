//! The selectable models of issue 12 §1–3 (proofs/guaranteed-region.md, proofs/camera-model.md
//! §5): the inscribed guaranteed region decided exactly against the offset condition and maximal
//! in its family, the exact footprint on the cone, their derivatives, eq. (9)'s shortfall, the
//! scenario schema and check-gradient with each model.

use proptest::prelude::*;
use ptzcov::coverage::camera::inscribed::{inscribed, offset_inside};
use ptzcov::coverage::camera::shortfall::{Shortfall, eroded_area, perimeter};
use ptzcov::coverage::check::check_gradient;
use ptzcov::coverage::{AgentState, FootprintModel, GuaranteedModel, Model};
use ptzcov::io::load_scenario;
use ptzcov::scenario::ScenarioFile;
use serde_json::{Value, json};
use std::f64::consts::PI;
use std::path::PathBuf;

mod cli;
use cli::{bad_input, data, scratch, success};

/// The four combinations of footprint and guaranteed region.
fn models() -> [Model; 4] {
    let f = [FootprintModel::Paper, FootprintModel::Exact];
    let g = [GuaranteedModel::Paper, GuaranteedModel::Inscribed];
    [(0, 0), (0, 1), (1, 0), (1, 1)].map(|(i, j)| Model {
        footprint: f[i],
        guaranteed: g[j],
    })
}

/// Axes (a, b) and a radius r below both (the inscribed region exists).
fn ellipse_and_radius() -> impl Strategy<Value = (f64, f64, f64)> {
    (0.05f64..20.0, 0.02f64..1.0, 0.0f64..0.999).prop_map(|(a, ratio, t)| {
        let b = a * ratio;
        (a, b, t * b)
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// E′ ⊕ D_r ⊆ E decided exactly, and a member of the family 10⁻⁹ larger fails it.
    #[test]
    fn inscribed_region_is_guaranteed_and_maximal((a, b, r) in ellipse_and_radius(), swap in any::<bool>()) {
        let (a, b) = if swap { (b, a) } else { (a, b) };
        let e = inscribed(a, b, r).expect("r below both axes");
        let [a2, b2] = e.axes;
        prop_assert!(offset_inside(a, b, a2, b2, r));
        prop_assert!(a2 <= a - r && b2 <= b - r);
        if r > 0.0 {
            let s = 1.0 + 1e-9;
            prop_assert!(!offset_inside(a, b, a2 * s, b2 * s, r), "{a} {b} {r}: {a2} {b2}");
        }
    }

    /// No concentric aligned ellipse E(α, β) that passes the exact test has a larger area, and
    /// every member of the tangent family passes it (proofs/guaranteed-region.md §2–3).
    #[test]
    fn inscribed_region_has_the_largest_area_of_its_family(
        (a, b, r) in ellipse_and_radius(), u in 0.0f64..1.0, v in 0.0f64..1.0, w in 0.0f64..1.0,
    ) {
        let [a2, b2] = inscribed(a, b, r).unwrap().axes;
        let (alpha, beta) = (u * (a - r), v * (b - r));
        if offset_inside(a, b, alpha, beta, r) {
            prop_assert!(alpha * beta <= a2 * b2 * (1.0 + 1e-9));
        }
        // A tangent-family member at support value H ∈ [b, min(a, b²/r)], shrunk by 10⁻⁹.
        let hi = if r > 0.0 { a.min(b * b / r) } else { a };
        let h = b + w * (hi - b);
        let scale = 1.0 - r / h;
        let (pa, pb) = (scale * (a * a - r * h), scale * (b * b - r * h));
        if pa > 0.0 && pb > 0.0 {
            let s = 1.0 - 1e-9;
            prop_assert!(offset_inside(a, b, pa.sqrt() * s, pb.sqrt() * s, r));
            prop_assert!(pa.sqrt() * pb.sqrt() <= a2 * b2 * (1.0 + 1e-9));
        }
    }

    /// The exact predicate agrees with the support functions sampled at 2000 directions
    /// whenever the sampled margin is clear of rounding.
    #[test]
    fn offset_inside_agrees_with_sampled_support_functions(
        (a, b, r) in ellipse_and_radius(), u in 0.5f64..1.0, v in 0.5f64..1.0,
    ) {
        let (alpha, beta) = (u * (a - r), v * (b - r));
        let margin = (0..2000)
            .map(|k| {
                let (s, c) = (k as f64 * PI / 4000.0).sin_cos();
                (a * a * c * c + b * b * s * s).sqrt() - (alpha * alpha * c * c + beta * beta * s * s).sqrt() - r
            })
            .fold(f64::INFINITY, f64::min);
        if margin < -1e-9 * a {
            prop_assert!(!offset_inside(a, b, alpha, beta, r));
        }
        if offset_inside(a, b, alpha, beta, r) {
            prop_assert!(margin >= -1e-12 * a);
        }
    }
}

#[test]
fn the_papers_region_is_not_guaranteed_unless_circular() {
    assert!(!offset_inside(2.0, 1.0, 1.7, 0.7, 0.3));
    assert!(offset_inside(1.0, 1.0, 0.7, 0.7, 0.3));
    // A circle's inscribed region is eq. (9)'s, up to the certification shrink.
    let [a2, b2] = inscribed(1.0, 1.0, 0.3).unwrap().axes;
    assert!((a2 - 0.7).abs() < 1e-11 && (b2 - 0.7).abs() < 1e-11);
    assert!(inscribed(1.0, 0.5, 0.5).is_none() && inscribed(1.0, 0.5, 0.6).is_none());
}

/// Beyond the cusp radius r ≥ b²/a the inscribed region still exists (the tangency leaves the
/// major axis), and eq. (9)'s shortfall is continuous across it.
#[test]
fn beyond_the_cusp_radius_the_region_and_the_shortfall_are_continuous() {
    let (a, b) = (2.0, 1.0); // b²/a = 0.5
    let e = inscribed(a, b, 0.8).unwrap();
    assert!(offset_inside(a, b, e.axes[0], e.axes[1], 0.8));
    assert!(e.support < b * b / 0.8);
    let below = Shortfall::of(a, b, 0.5 - 1e-9).unwrap();
    let above = Shortfall::of(a, b, 0.5 + 1e-9).unwrap();
    assert!(!below.cusps && above.cusps);
    assert!(
        (below.distance - above.distance).abs() < 1e-7,
        "{below:?} {above:?}"
    );
    assert!(
        (below.area - above.area).abs() < 1e-7,
        "{below:?} {above:?}"
    );
    // Growing r: eq. (9) pokes out further.
    let d: Vec<f64> = [0.1, 0.3, 0.5, 0.7, 0.9]
        .iter()
        .map(|&r| Shortfall::of(a, b, r).unwrap().distance)
        .collect();
    assert!(d.windows(2).all(|w| w[1] > w[0]), "{d:?}");
}

/// The erosion's area by quadrature equals Steiner's formula πab − rP + πr² below the cusp
/// radius, and the shortfall is eq. (9)'s area minus it.
#[test]
fn eroded_area_matches_steiners_formula() {
    for (a, b, r) in [
        (2.0, 1.0, 0.3),
        (1.0, 0.9, 0.1),
        (1.0, 0.5, 0.2),
        (3.0, 2.9, 1.0),
    ] {
        let steiner = PI * a * b - r * perimeter(a, b) + PI * r * r;
        let quad = eroded_area(a, b, r, 0.0);
        assert!(
            (steiner - quad).abs() < 1e-12 * a * b,
            "{a} {b} {r}: {steiner} {quad}"
        );
        let s = Shortfall::of(a, b, r).unwrap();
        assert!((s.area - (PI * (a - r) * (b - r) - steiner)).abs() < 1e-12 * a * b);
    }
    // The perimeter of a circle and of the NOTES.md-style flat ellipse.
    assert!((perimeter(1.0, 1.0) - 2.0 * PI).abs() < 1e-15);
    assert!((perimeter(1.0, 1e-9) - 4.0).abs() < 1e-8);
}

/// The shortfall distance against brute force: the largest, over sampled points p of eq. (9)'s
/// boundary, of r − dist(p, ∂E) (a point of E is in the erosion iff its distance to ∂E is ≥ r,
/// and moving inward along the normal lowers the deficit at unit rate, up to the curvature).
#[test]
fn shortfall_distance_bounds_the_sampled_deficit() {
    for (a, b, r) in [(2.0, 1.0, 0.3), (2.0, 1.0, 0.8), (1.0, 0.5, 0.2)] {
        let s = Shortfall::of(a, b, r).unwrap();
        let dist_to_boundary = |p: [f64; 2]| {
            (0..20000)
                .map(|k| {
                    let (sn, c) = (k as f64 * 2.0 * PI / 20000.0).sin_cos();
                    ((p[0] - a * c).powi(2) + (p[1] - b * sn).powi(2)).sqrt()
                })
                .fold(f64::INFINITY, f64::min)
        };
        let deficit = (0..200)
            .map(|k| {
                let (sn, c) = (k as f64 * PI / 400.0).sin_cos();
                r - dist_to_boundary([(a - r) * c, (b - r) * sn])
            })
            .fold(0.0, f64::max);
        assert!(s.distance > 0.0 && deficit > 0.0);
        // The distance to the erosion is at least the deficit r − dist(p, ∂E).
        assert!(
            s.distance >= deficit - 1e-6,
            "{a} {b} {r}: {s:?} vs {deficit}"
        );
        assert!(
            s.distance <= 2.0 * deficit + 1e-6,
            "{a} {b} {r}: {s:?} vs {deficit}"
        );
    }
}

/// The exact footprint's boundary lies on the view cone: every boundary point is seen at
/// exactly δ from the camera's axis.
#[test]
fn exact_footprint_lies_on_the_view_cone() {
    for (z, h, delta) in [
        (1.0, 0.3, 0.3),
        (1.5, -0.8, 0.5),
        (2.0, 0.87, 0.61),
        (0.4, 0.0, 0.2),
    ] {
        let theta: f64 = 0.7;
        let s = AgentState {
            x: 0.3,
            y: -0.2,
            z,
            theta,
            h,
            delta,
        };
        let f = FootprintModel::Exact.footprint(&s);
        let (w, wp) = ([theta.cos(), theta.sin()], [-theta.sin(), theta.cos()]);
        let axis = [h.sin() * w[0], h.sin() * w[1], -h.cos()];
        for k in 0..64 {
            let (sn, c) = (k as f64 * PI / 32.0).sin_cos();
            let p = [
                f.center[0] + f.a * c * w[0] + f.b * sn * wp[0],
                f.center[1] + f.a * c * w[1] + f.b * sn * wp[1],
            ];
            let v = [p[0] - s.x, p[1] - s.y, -z];
            let norm = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            let cos = (v[0] * axis[0] + v[1] * axis[1] + v[2] * axis[2]) / norm;
            assert!(
                (cos - delta.cos()).abs() < 1e-12,
                "{z} {h} {delta} at {k}: {cos}"
            );
        }
    }
}

/// Central differences of the footprints' semi-axes and centre offset match their jets.
#[test]
fn footprint_jets_match_finite_differences() {
    let s = AgentState {
        x: 0.0,
        y: 0.0,
        z: 1.3,
        theta: 0.2,
        h: 0.45,
        delta: 0.33,
    };
    for model in [FootprintModel::Paper, FootprintModel::Exact] {
        let j = model.jet(&s);
        for k in 0..3 {
            let eps = 1e-6;
            let at = |d: f64| {
                let mut v = s;
                match k {
                    0 => v.z += d,
                    1 => v.h += d,
                    _ => v.delta += d,
                }
                model.jet(&v)
            };
            let (p, m) = (at(eps), at(-eps));
            let fd = |f: fn(&ptzcov::coverage::camera::FootprintJet) -> f64| {
                (f(&p) - f(&m)) / (2.0 * eps)
            };
            assert!((fd(|j| j.a) - j.da[k]).abs() < 1e-7);
            assert!((fd(|j| j.b) - j.db[k]).abs() < 1e-7, "{model:?} {k}");
            assert!((fd(|j| j.offset) - j.doffset[k]).abs() < 1e-7);
        }
    }
}

/// ∂(a′, b′)/∂(a, b) of the inscribed region matches central differences, across the cusp
/// radius and for either axis the larger.
#[test]
fn inscribed_jacobian_matches_finite_differences() {
    for (a, b, r) in [
        (2.0, 1.0, 0.3),
        (2.0, 1.0, 0.8),
        (0.7, 1.9, 0.4),
        (1.0, 0.999, 0.2),
    ] {
        let e = inscribed(a, b, r).unwrap();
        let eps = 1e-6;
        for (col, (da, db)) in [(eps, 0.0), (0.0, eps)].into_iter().enumerate() {
            let p = inscribed(a + da, b + db, r).unwrap().axes;
            let m = inscribed(a - da, b - db, r).unwrap().axes;
            for row in 0..2 {
                let fd = (p[row] - m[row]) / (2.0 * eps);
                let got = e.jacobian[row][col];
                assert!(
                    (fd - got).abs() < 1e-6 * (1.0 + got.abs()),
                    "{a} {b} {r} [{row}][{col}]: {fd} vs {got}"
                );
            }
        }
    }
}

/// A copy of a case study with `model` set and, to keep its regions apart, its agents as given.
fn with_model(name: &str, model: Value, tag: &str) -> PathBuf {
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(data(name)).unwrap()).unwrap();
    v["model"] = model;
    let path = scratch(&format!("models_{tag}")).join(name);
    std::fs::write(&path, v.to_string()).unwrap();
    path
}

#[test]
fn check_gradient_passes_with_every_model() {
    for name in ["case_study_I.json", "case_study_II.json"] {
        for m in models() {
            let model = json!({"footprint": m.footprint.name(), "guaranteed": m.guaranteed.name()});
            let path = with_model(name, model, &m.name());
            let s = load_scenario(&path).unwrap().swarm;
            assert_eq!(s.model, m);
            let failures: Vec<_> = check_gradient(&s, 1e-6, 1e-9)
                .into_iter()
                .filter(|c| !c.ok)
                .collect();
            assert!(failures.is_empty(), "{name} {}: {failures:?}", m.name());
        }
    }
}

#[test]
fn model_is_read_written_and_defaults_to_the_papers() {
    let base = r#""region": [[0, 0], [2, 0], [2, 2], [0, 2]], "agents": []"#;
    let parse = |extra: &str| ScenarioFile::from_json(&format!("{{{base}{extra}}}"));
    assert_eq!(parse("").unwrap().model, Model::default());
    let m = parse(r#", "model": {"footprint": "exact"}"#).unwrap().model;
    assert_eq!(
        (m.footprint, m.guaranteed),
        (FootprintModel::Exact, GuaranteedModel::Paper)
    );
    let m = parse(r#", "model": {"guaranteed": "inscribed"}"#)
        .unwrap()
        .model;
    assert_eq!(
        (m.footprint, m.guaranteed),
        (FootprintModel::Paper, GuaranteedModel::Inscribed)
    );
    // The paper's model is not written; another is, and reads back.
    let file = parse("").unwrap();
    assert!(!file.to_json().unwrap().contains("model"));
    let file = parse(r#", "model": {"footprint": "exact", "guaranteed": "inscribed"}"#).unwrap();
    assert_eq!(
        ScenarioFile::from_json(&file.to_json().unwrap()).unwrap(),
        file
    );
    let toml =
        "region = [[0, 0], [2, 0], [2, 2], [0, 2]]\nagents = []\n[model]\nfootprint = \"exact\"\n";
    assert_eq!(
        ScenarioFile::from_toml(toml).unwrap().model.footprint,
        FootprintModel::Exact
    );
    // Errors name the field.
    for (extra, field) in [
        (r#", "model": {"footprint": "cone"}"#, "model.footprint"),
        (r#", "model": {"guaranteed": "eroded"}"#, "model.guaranteed"),
        (r#", "model": {"law": "paper"}"#, "model"),
    ] {
        let e = parse(extra).unwrap_err().to_string();
        assert!(e.starts_with(field), "{e}");
    }
}

#[test]
fn a_bad_model_is_bad_input_naming_the_field() {
    let path = with_model("case_study_I.json", json!({"footprint": "cone"}), "bad");
    let stderr = bad_input(&["eval", path.to_str().unwrap(), "--json"]);
    assert!(stderr.contains("model.footprint"), "{stderr}");
    assert!(
        stderr.contains("paper") && stderr.contains("exact"),
        "{stderr}"
    );
}

/// `eval --json` reports each agent's model error; with the default model the other fields are
/// those of eqs. (4)–(9).
#[test]
fn eval_reports_the_model_error() {
    let out = success(&[
        "eval",
        data("case_study_I.json").to_str().unwrap(),
        "--json",
    ]);
    let report: Value = serde_json::from_str(&out).unwrap();
    let s = load_scenario(&data("case_study_I.json")).unwrap().swarm;
    for (i, a) in report["agents"].as_array().unwrap().iter().enumerate() {
        let e = &a["model_error"];
        let (bp, be) = (
            e["footprint"]["b_paper"].as_f64().unwrap(),
            e["footprint"]["b_exact"].as_f64().unwrap(),
        );
        assert_eq!(bp, a["b"].as_f64().unwrap());
        assert!(bp >= be);
        let f = s.footprint(i);
        let sf = Shortfall::of(f.a, f.b, s.agents[i].limits.r);
        assert_eq!(e["guaranteed"]["distance"].as_f64(), sf.map(|x| x.distance));
        assert_eq!(e["guaranteed"]["area"].as_f64(), sf.map(|x| x.area));
        let g = a["guaranteed_axes"].as_array().unwrap();
        assert_eq!(g[0].as_f64().unwrap(), f.a - s.agents[i].limits.r);
    }
}

/// `check-gradient --json` through the command line passes on a case study under the exact
/// footprint and the inscribed region.
#[test]
fn check_gradient_command_passes_with_the_exact_inscribed_model() {
    let model = json!({"footprint": "exact", "guaranteed": "inscribed"});
    let path = with_model("case_study_II.json", model, "cli");
    let report: Value = serde_json::from_str(&success(&[
        "check-gradient",
        path.to_str().unwrap(),
        "--json",
    ]))
    .unwrap();
    assert_eq!(report["failures"], json!(0), "{report}");
    assert!(report["max_relative_error"].as_f64().unwrap() <= 1e-6);
}
