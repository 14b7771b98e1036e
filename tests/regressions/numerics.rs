//! Regression tests: numerics. Densities with huge, tiny and narrow weights (`density_weight_*`,
//! `grad_narrow_gaussian`), the gradient's edge cases (r equal to the minor semi-axis,
//! duplicated agents) and `check-gradient` near contact events (`cg_tangent_equal_disks`,
//! `checkgrad-false-fail_*`, `fd-near-*`). Each reproducer of `../shared/cases/` is a file in
//! `cases/`; each expected value comes from an independent computation: a brute-force integral
//! of the density, a closed form, or finite differences at safe steps computed here.

use crate::common::{along, objective, reference_ellipse_mass};
use ptzcov::coverage::check::{check_component, check_gradient};
use ptzcov::coverage::{AgentState, GaussianMixture, Partition, Swarm, gradient};
use ptzcov::io::load_scenario;
use ptzcov::kernel::Kernel;
use ptzcov::scenario::{DensityComponent, DensitySpec, ScenarioFile};
use std::f64::consts::PI;
use std::path::PathBuf;

/// A reproducer in `cases/`.
fn case(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/regressions/cases")
        .join(format!("{name}.json"))
}

fn swarm(name: &str) -> Swarm {
    load_scenario(&case(name)).expect("a valid scenario").swarm
}

/// Central difference at h, once Richardson-extrapolated: error O(h⁴).
fn central(f: &dyn Fn(f64) -> f64, h: f64) -> f64 {
    let d = |h: f64| (f(h) - f(-h)) / (2.0 * h);
    (4.0 * d(0.5 * h) - d(h)) / 3.0
}

/// One-sided difference at h on `side` (±1), twice Richardson-extrapolated: error O(h³).
fn one_sided(f: &dyn Fn(f64) -> f64, h: f64, side: f64) -> f64 {
    let f0 = f(0.0);
    let d = |h: f64| side * (f(side * h) - f0) / h;
    let (d1, d2, d4) = (d(h), d(0.5 * h), d(0.25 * h));
    let (r1, r2) = (2.0 * d2 - d1, 2.0 * d4 - d2);
    (4.0 * r2 - r1) / 3.0
}

fn close(a: f64, b: f64, rel: f64, abs: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()) || (a - b).abs() <= abs
}

/// H of a swarm whose guaranteed regions lie inside Ω and do not overlap (checked on the
/// partition: each cell is its whole ellipse), from [`reference_ellipse_mass`].
fn reference_objective(s: &Swarm, d: &GaussianMixture) -> f64 {
    let p = Partition::new(s, &Kernel::new());
    let ellipses = s.guaranteed_ellipses();
    (0..s.agents.len())
        .map(|i| {
            let Some(e) = ellipses[i] else { return 0.0 };
            assert!(
                close(p.cell_area()[i], e.area(), 1e-12, 0.0),
                "agent {i}'s cell is not its whole region"
            );
            s.quality(i) * reference_ellipse_mass(&e, d)
        })
        .sum()
}

/// The Gaussian mixture of a scenario.
fn mixture(name: &str) -> GaussianMixture {
    let file = ptzcov::io::read_scenario(&case(name)).expect("a scenario file");
    let DensitySpec::GaussianMixture(d) = file.density else {
        panic!("{name}: a Gaussian mixture")
    };
    GaussianMixture {
        base: d.base.unwrap_or(0.0),
        bumps: d
            .components
            .iter()
            .map(|c| ptzcov::coverage::GaussianBump {
                weight: c.weight,
                mean: c.mean,
                sigma: c.sigma,
            })
            .collect(),
    }
}

/// `density_weight_1e10_hang`, `density_weight_1e308_hang` (no result after 300 s / 600 s): the
/// quadrature works on φ/S with a tolerance relative to S, so a weight costs nothing, and H is
/// the brute-force integral to 1e-12; check-gradient passes on them. The scenario layer refuses
/// the 1e308 file at once (∫φ may exceed its supported 1e300, proofs/model-ranges.md), so that
/// weight is given to the library directly, which computes it.
#[test]
fn huge_density_weights_give_h_without_hanging() {
    let refused = ptzcov::io::read_scenario(&case("density_weight_1e308_hang"))
        .unwrap()
        .validate()
        .expect_err("outside the scenario's supported range");
    assert!(
        refused
            .problems
            .iter()
            .any(|p| p.field == "density.components[0].weight" && p.message.contains("supported")),
        "{:?}",
        refused.problems
    );
    for name in ["density_weight_1e10_hang", "density_weight_1e308_hang"] {
        let mut s = swarm("density_weight_1e10_hang");
        s.density = std::sync::Arc::new(mixture(name));
        let h = objective(&s);
        let expect = reference_objective(&s, &mixture(name));
        assert!(
            h.is_finite() && close(h, expect, 1e-12, 0.0),
            "{name}: {h} vs {expect}"
        );
        // check-gradient differences H/|H|, so nothing overflows near the largest f64.
        let checks = check_gradient(&s, 1e-6, 1e-9);
        assert!(
            checks.iter().all(|c| c.ok),
            "{name}: {:?}",
            checks.iter().find(|c| !c.ok)
        );
    }
}

/// `density_weight_1e-20` … `_1e-308`: tiny weights stay correct, down to subnormal results
/// (1e-308 · 0.12 has about 47 significant bits), and so does the gradient (linear in the
/// weight: against the weight-1 gradient, itself checked by differences).
#[test]
fn tiny_density_weights_stay_correct() {
    let unit = {
        let mut s = swarm("density_weight_1e-20");
        let mut d = mixture("density_weight_1e-20");
        d.bumps[0].weight = 1.0;
        s.density = std::sync::Arc::new(d);
        s
    };
    assert!(check_gradient(&unit, 1e-6, 1e-9).iter().all(|c| c.ok));
    let g1 = gradient(&Partition::new(&unit, &Kernel::new()), &unit);
    for (name, w) in [
        ("density_weight_1e-20", 1e-20),
        ("density_weight_1e-100", 1e-100),
        ("density_weight_1e-200", 1e-200),
        ("density_weight_1e-300", 1e-300),
        ("density_weight_1e-308", 1e-308),
    ] {
        let s = swarm(name);
        let d = mixture(name);
        assert_eq!(d.bumps[0].weight, w);
        let (h, expect) = (objective(&s), reference_objective(&s, &d));
        let rel = if w < 1e-300 { 1e-9 } else { 1e-12 };
        assert!(close(h, expect, rel, 0.0), "{name}: {h} vs {expect}");
        let g = gradient(&Partition::new(&s, &Kernel::new()), &s);
        for (a, b) in g.iter().zip(&g1) {
            for k in 0..6 {
                assert!(
                    close(a.value[k] / w, b.value[k], rel.max(1e-9), 1e-300),
                    "{name}: {} vs {}",
                    a.value[k] / w,
                    b.value[k]
                );
            }
        }
    }
}

/// `grad_narrow_gaussian` (σ = (5, 0.001)): H against the brute-force integral, and the
/// gradient against central differences (the quadrature used to miss the ridge: ∂H/∂y of
/// agent 0 was −5.5e-12).
#[test]
fn narrow_gaussian_is_resolved_in_h_and_gradient() {
    let s = swarm("grad_narrow_gaussian");
    let h = objective(&s);
    let expect = reference_objective(&s, &mixture("grad_narrow_gaussian"));
    assert!(close(h, expect, 1e-11, 0.0), "{h} vs {expect}");
    let g = gradient(&Partition::new(&s, &Kernel::new()), &s);
    for (i, gi) in g.iter().enumerate() {
        for k in 0..6 {
            let num = central(&along(&s, i, k), 1e-4);
            assert!(
                close(gi.value[k], num, 1e-6, 1e-10),
                "agent {i} state {k}: {} vs {num}",
                gi.value[k]
            );
        }
    }
    // The reproducer's −2.186e-4 was the derivative of the old, wrong H (its masses missed
    // the ridge too): of the right H it is −6.08e-4.
    assert!(
        close(g[0].value[1], -6.0776e-4, 1e-4, 0.0),
        "{}",
        g[0].value[1]
    );
}

/// `grad_r_equals_minor_axis`: r equals b, the guaranteed region is a segment, and it appears
/// as z, h or δ grows. The right derivative is f·π(a − r)·∂b/∂ξ (the region inside Ω and
/// alone), the left one 0; both against one-sided differences. ptzcov used to say 0 on both.
#[test]
fn r_equal_to_the_minor_axis_gives_one_sided_derivatives() {
    let s = swarm("grad_r_equals_minor_axis");
    let agent = &s.agents[0];
    let f = agent.footprint();
    assert_eq!(f.b, agent.limits.r, "the reproducer sits at the threshold");
    let g = gradient(&Partition::new(&s, &Kernel::new()), &s)[0];
    // ∂b/∂ξ by central differences of the footprint's b (smooth in the state).
    let db = |k: usize| {
        let b = |eps: f64| {
            let mut x = agent.state.to_array();
            x[k] += eps;
            ptzcov::coverage::Footprint::of(&AgentState::from_array(x)).b
        };
        central(&b, 1e-4)
    };
    for k in 0..6 {
        let closed = s.quality(0) * PI * (f.a - agent.limits.r) * db(k).max(0.0);
        let (fwd, bwd) = (
            one_sided(&along(&s, 0, k), 1e-5, 1.0),
            one_sided(&along(&s, 0, k), 1e-5, -1.0),
        );
        assert!(
            close(g.right[k], closed, 1e-9, 1e-12),
            "state {k}: {} vs {closed}",
            g.right[k]
        );
        assert!(
            close(g.right[k], fwd, 1e-6, 1e-9),
            "state {k}: {} vs {fwd}",
            g.right[k]
        );
        assert!(
            close(g.left[k], bwd, 1e-6, 1e-9),
            "state {k}: {} vs {bwd}",
            g.left[k]
        );
    }
    assert!(close(g.right[2], 0.00906, 1e-3, 0.0));
    assert!(!g.differentiable());
}

/// `grad_duplicate_agent{0,1}_partition_shapes`: two agents with the same state and limits.
/// Every one-sided derivative of both against one-sided differences (∂H/∂y was ±0.1172
/// against ±0.2488: a sign change of V·n exactly on the sampling grid was missed).
#[test]
fn duplicated_agents_match_one_sided_differences() {
    for (name, twins) in [
        ("grad_duplicate_agent0_partition_shapes", [0, 1]),
        ("grad_duplicate_agent1_partition_shapes", [1, 2]),
    ] {
        let s = swarm(name);
        assert_eq!(s.agents[twins[0]], s.agents[twins[1]]);
        let g = gradient(&Partition::new(&s, &Kernel::new()), &s);
        for i in twins {
            for k in 0..6 {
                let f = along(&s, i, k);
                let (fwd, bwd) = (one_sided(&f, 1e-6, 1.0), one_sided(&f, 1e-6, -1.0));
                assert!(
                    close(g[i].right[k], fwd, 1e-6, 1e-9),
                    "{name} agent {i} state {k}: right {} vs {fwd}",
                    g[i].right[k]
                );
                assert!(
                    close(g[i].left[k], bwd, 1e-6, 1e-9),
                    "{name} agent {i} state {k}: left {} vs {bwd}",
                    g[i].left[k]
                );
            }
        }
    }
}

/// `cg_tangent_equal_disks`: two equal discs touching. The derivatives are right (≈ 0 in x by
/// symmetry; on the separating side the backward difference is exactly 0), but the forward
/// difference shrinks like √h: check-gradient flags the event and passes.
#[test]
fn tangent_equal_disks_pass_check_gradient_with_events() {
    let s = swarm("cg_tangent_equal_disks");
    let checks = check_gradient(&s, 1e-6, 1e-9);
    assert!(
        checks.iter().all(|c| c.ok),
        "{:?}",
        checks.iter().find(|c| !c.ok)
    );
    let x = checks
        .iter()
        .find(|c| c.agent == 0 && c.state == "x")
        .unwrap();
    assert!(x.event);
    let g = gradient(&Partition::new(&s, &Kernel::new()), &s);
    assert!(g[0].value[0].abs() < 1e-8 && g[1].value[0].abs() < 1e-8);
    assert_eq!(one_sided(&along(&s, 0, 0), 1e-4, -1.0), 0.0);
}

/// The states of the shipped II-ptz run on which check-gradient failed (a tangency of agents 2
/// and 4 within the finest step), and the random ones with an event within 1.5e-5: they pass,
/// with events flagged, and the analytic gradient matches central differences at h = 5e-8 to
/// their rounding.
#[test]
fn states_near_contact_events_pass_check_gradient() {
    for name in [
        "checkgrad-false-fail_II-ptz-monotone-final_near-tangency-2-4",
        "checkgrad-false-fail_II-ptz-monotone-step4537_near-tangency-2-4",
        "checkgrad-false-fail_II-ptz-monotone-step8725_4h-relerr0.95",
        "fd-near-event_rand-119-10_agent8-h-delta",
        "fd-near-tangency_rand-65-11_agent1-y",
    ] {
        let s = swarm(name);
        let checks = check_gradient(&s, 1e-6, 1e-9);
        assert!(
            checks.iter().all(|c| c.ok),
            "{name}: {:?}",
            checks.iter().find(|c| !c.ok)
        );
        assert!(checks.iter().any(|c| c.event), "{name}");
    }
    let s = swarm("checkgrad-false-fail_II-ptz-monotone-final_near-tangency-2-4");
    let g = gradient(&Partition::new(&s, &Kernel::new()), &s);
    // A rounding bound of the difference at h = 5e-8: 8ε|H|/h.
    let noise = 8.0 * f64::EPSILON * objective(&s) / 5e-8;
    for i in [2, 4] {
        for k in 0..6 {
            let f = along(&s, i, k);
            let num = (f(5e-8) - f(-5e-8)) / 1e-7;
            assert!(
                close(g[i].value[k], num, 1e-3, noise),
                "agent {i} state {k}: {} vs {num}",
                g[i].value[k]
            );
        }
    }
}

/// Never hide a real error: near the same events, an analytic gradient off by 1% (or by 10⁻⁶
/// where that is more) fails, in components whose stencils do meet an event.
#[test]
fn a_wrong_gradient_still_fails_near_an_event() {
    for (name, components) in [
        (
            "cg_tangent_equal_disks",
            vec![(0, 0), (0, 2), (1, 4), (0, 5)],
        ),
        (
            "checkgrad-false-fail_II-ptz-monotone-final_near-tangency-2-4",
            vec![(2, 0), (2, 4), (4, 0), (4, 5)],
        ),
        (
            "grad_duplicate_agent0_partition_shapes",
            vec![(0, 1), (1, 0), (0, 2)],
        ),
        ("grad_r_equals_minor_axis", vec![(0, 2), (0, 4), (0, 5)]),
    ] {
        let s = swarm(name);
        let right = gradient(&Partition::new(&s, &Kernel::new()), &s);
        for (i, k) in components {
            let c = check_component(&s, &right[i], i, k, 1e-6, 1e-9);
            assert!(c.event && c.ok, "{name}: agent {i} state {k}: {c:?}");
            let mut wrong = right[i];
            for v in [&mut wrong.right[k], &mut wrong.left[k], &mut wrong.value[k]] {
                *v += (0.01 * *v).abs().max(1e-6);
            }
            let c = check_component(&s, &wrong, i, k, 1e-6, 1e-9);
            assert!(
                !c.ok,
                "{name}: agent {i} state {k} passes with a wrong gradient: {c:?}"
            );
        }
    }
}

/// A density outside the supported range (σ in [1e-150, 1e150], base + Σ weights finite) is a
/// validation error naming the field.
#[test]
fn density_outside_its_range_is_a_named_error() {
    let file = ptzcov::io::read_scenario(&case("density_weight_1e308_hang")).unwrap();
    fn components(f: &mut ScenarioFile) -> &mut Vec<DensityComponent> {
        match &mut f.density {
            DensitySpec::GaussianMixture(d) => &mut d.components,
            DensitySpec::Uniform => panic!("a Gaussian mixture"),
        }
    }
    let mut twice = file.clone();
    let c = components(&mut twice)[0];
    components(&mut twice).push(c);
    let mut narrow = file.clone();
    components(&mut narrow)[0].sigma[1] = 1e-200;
    for (f, field, says) in [
        (twice, "density.components[1].weight", "largest f64"),
        (narrow, "density.components[0].sigma[1]", "supported range"),
    ] {
        let e = f.validate().expect_err("outside the range");
        assert!(
            e.problems
                .iter()
                .any(|p| p.field == field && p.message.contains(says)),
            "{:?}",
            e.problems
        );
    }
}
