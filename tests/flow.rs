//! The projected flow (`Mode::Flow`, proofs/flow.md): self-convergence at the method's order,
//! ground tracks without chatter, the constraints and H kept on every accepted step, and events
//! located within their step: a tangency of two footprints and a constraint becoming active.

mod common;

use common::random_swarm;
use ptzcov::coverage::{CameraMode, Partition, Swarm};
use ptzcov::io::run::{GroundMotion, Trajectory};
use ptzcov::kernel::Kernel;
use ptzcov::sim::events::Signature;
use ptzcov::sim::{Mode, Run, Settings, Step, Stop, simulate};

fn scenario(path: &str) -> ptzcov::scenario::Scenario {
    ptzcov::io::load_scenario(std::path::Path::new(path)).expect("shipped scenario")
}

/// A flow run of `swarm` to `t_final` at tolerances `rtol` = `atol`.
fn flow(swarm: &Swarm, base: &Settings, t_final: f64, rtol: f64) -> Run {
    let st = Settings {
        t_final,
        rtol,
        atol: rtol,
        mode: Mode::Flow,
        ..*base
    };
    simulate(swarm, &st, &mut |_| {})
}

/// The integrator's location tolerance of an event in time: 10⁻²·rtol, at least a few units in
/// the last place of t.
fn event_width(rtol: f64, t: f64) -> f64 {
    (1e-2 * rtol).max(64.0 * f64::EPSILON * (1.0 + t))
}

fn swarm_at(swarm: &Swarm, step: &Step) -> Swarm {
    let mut s = swarm.clone();
    for (a, x) in s.agents.iter_mut().zip(&step.states) {
        a.state = *x;
    }
    s
}

fn signature(swarm: &Swarm, step: &Step) -> Signature {
    Signature::of(&Partition::new(&swarm_at(swarm, step), &Kernel::new()))
}

/// The largest difference of any state component between two instants.
fn distance(a: &Step, b: &Step) -> f64 {
    a.states
        .iter()
        .zip(&b.states)
        .flat_map(|(x, y)| {
            let (x, y) = (x.to_array(), y.to_array());
            (0..6).map(move |k| (x[k] - y[k]).abs())
        })
        .fold(0.0, f64::max)
}

/// Every recorded and accepted state within its limits, H never lower than at the accepted
/// step before.
fn assert_kept(swarm: &Swarm, run: &Run) {
    for step in run.steps.iter().chain(&run.accepted) {
        for (a, s) in swarm.agents.iter().zip(&step.states) {
            let l = &a.limits;
            let t = step.time;
            assert!(swarm.region.contains([s.x, s.y]), "q outside Ω at {t}");
            assert!(l.z_min <= s.z && s.z <= l.z_max, "z = {} at {t}", s.z);
            assert!(s.h.abs() < l.h_max, "h = {} at {t}", s.h);
            assert!(l.delta_min <= s.delta && s.delta <= l.delta_max);
            if swarm.camera == CameraMode::Downward {
                assert_eq!(s.h, 0.0);
            }
        }
    }
    assert_eq!(run.h_decreases, 0);
    assert!(
        run.accepted
            .windows(2)
            .all(|w| w[1].objective >= w[0].objective)
    );
}

/// Self-convergence: case study I to t = 1 s at rtol = atol = 10⁻⁴, 10⁻⁶, 10⁻⁸. The differences
/// of consecutive runs at t = 1 (the last row of the output grid) shrink with the number of steps
/// N as N^−p for the method's order p = 2 (RKC is second order): observed p ≥ 1.6, where a
/// first-order method would give about 1.
#[test]
fn flow_self_converges_at_second_order() {
    let sc = scenario("data/case_study_I.json");
    let base = Settings::from_scenario(&sc.simulation, Mode::Flow);
    let runs: Vec<Run> = [1e-4, 1e-6, 1e-8]
        .iter()
        .map(|&tol| flow(&sc.swarm, &base, 1.0, tol))
        .collect();
    let end: Vec<&Step> = runs.iter().map(|r| r.steps.last().unwrap()).collect();
    assert!(end.iter().all(|s| s.time == 1.0));
    let steps: Vec<f64> = runs.iter().map(|r| r.stats.accepted as f64).collect();
    let (d1, d2) = (distance(end[0], end[1]), distance(end[1], end[2]));
    let order = (d1 / d2).ln() / (steps[1] / steps[0]).ln();
    println!("steps {steps:?}, differences {d1:.3e} {d2:.3e}, observed order {order:.2}");
    assert!(d2 < d1 / 5.0 && d2 < 1e-4, "{d1} {d2}");
    assert!(order >= 1.6, "observed order {order}");
}

/// Chatter: on the output grid the ground velocity reverses between consecutive samples in at
/// most 1 % of the pairs in the PTZ runs of both case studies; monotone mode, whose steps overshoot
/// and flip, reverses in over 10 % on case I (so the metric tells them apart).
#[test]
fn flow_ground_tracks_do_not_chatter() {
    let reversals = |run: &Run| {
        let m = GroundMotion::of(&Trajectory::of(&run.steps).ground_tracks());
        assert!(m.pairs > 100);
        m.reversal_fraction
    };
    for (path, t) in [
        ("data/case_study_I.json", 20.0),
        ("data/case_study_II.json", 8.0),
    ] {
        let sc = scenario(path);
        let base = Settings::from_scenario(&sc.simulation, Mode::Flow);
        let run = flow(&sc.swarm, &base, t, base.rtol);
        assert_kept(&sc.swarm, &run);
        let f = reversals(&run);
        assert!(f <= 0.01, "{path}: {:.2} % reversals", 100.0 * f);
        if path.ends_with("I.json") {
            let st = Settings {
                t_final: t,
                ..Settings::from_scenario(&sc.simulation, Mode::Monotone)
            };
            let m = reversals(&simulate(&sc.swarm, &st, &mut |_| {}));
            assert!(m > 0.1, "monotone: {:.2} %", 100.0 * m);
        }
    }
}

/// The constraints and H: random swarms with large gains (which drive states to their limits and
/// footprints through one another), PTZ and downward.
#[test]
fn flow_keeps_the_constraints_and_never_decreases_h_on_accepted_steps() {
    let sc = scenario("data/case_study_I.json");
    for seed in 0..12 {
        let mut s = random_swarm(700 + seed, 2 + seed as usize % 5);
        if seed % 2 == 1 {
            s.camera = CameraMode::Downward;
        }
        let base = Settings {
            gains: [3.0, 3.0, 3.0, 3.0, 1.0],
            ..Settings::from_scenario(&sc.simulation, Mode::Flow)
        };
        let run = flow(&s, &base, 1.5, 1e-5);
        assert_ne!(run.stop, Stop::StepLimit);
        assert_kept(&s, &run);
        // The output grid: multiples of dt, then the last instant.
        for (k, step) in run.steps.iter().enumerate().take(run.steps.len() - 1) {
            assert_eq!(step.time, k as f64 * base.dt);
        }
    }
}

/// A constructed tangency: two downward-facing agents whose guaranteed discs start 0.1 apart and
/// grow into each other. The partition's combinatorics change exactly when the gap
/// |q₁ − q₂| − (ρ₁ + ρ₂) changes sign, and the step across it is no longer than the location
/// tolerance: no step straddles the event.
#[test]
fn a_tangency_is_located_within_its_step() {
    let sc = scenario("data/case_study_I.json");
    let mut s = sc.swarm.clone();
    s.camera = CameraMode::Downward;
    s.agents.truncate(2);
    for (a, x) in s.agents.iter_mut().zip([0.9, 1.7]) {
        (a.state.x, a.state.y, a.state.z, a.state.h, a.state.delta) = (x, 1.1, 0.8, 0.0, 0.5);
    }
    let gap = |step: &Step| {
        let sw = swarm_at(&s, step);
        let [p, q] = [&sw.agents[0], &sw.agents[1]];
        let rho = |a: &ptzcov::coverage::Agent| a.footprint().guaranteed_axes(a.limits.r)[0];
        (p.state.x - q.state.x).hypot(p.state.y - q.state.y) - rho(p) - rho(q)
    };
    let rtol = 1e-6;
    let base = Settings::from_scenario(&sc.simulation, Mode::Flow);
    let run = flow(&s, &base, 3.0, rtol);
    assert_kept(&s, &run);
    let g0 = gap(&run.accepted[0]);
    assert!(g0 > 0.09, "the discs start apart: {g0}");
    let k = run
        .accepted
        .iter()
        .position(|st| gap(st) <= 0.0)
        .expect("the discs meet");
    let (before, after) = (&run.accepted[k - 1], &run.accepted[k]);
    assert!(gap(before) > 0.0);
    assert!(after.step_length <= event_width(rtol, after.time));
    assert_ne!(signature(&s, before), signature(&s, after));
    // Before and after the tangency no accepted step changes the combinatorics.
    for w in run.accepted[..k].windows(2) {
        assert_eq!(
            signature(&s, &w[0]),
            signature(&s, &w[1]),
            "t = {}",
            w[1].time
        );
    }
    assert!(run.stats.events.combinatorial >= 1);
}

/// Every change of the partition's combinatorics along the case studies' first seconds (ties,
/// tangencies, crossings of ∂Ω: 20–40 of them) happens on a step no longer than the location
/// tolerance.
#[test]
fn every_combinatorial_event_is_located_within_its_step() {
    for (path, camera, t) in [
        ("data/case_study_I.json", CameraMode::Ptz, 2.0),
        ("data/case_study_II.json", CameraMode::Downward, 2.0),
    ] {
        let sc = scenario(path);
        let mut s = sc.swarm.clone();
        s.camera = camera;
        let base = Settings::from_scenario(&sc.simulation, Mode::Flow);
        let run = flow(&s, &base, t, base.rtol);
        let sigs: Vec<Signature> = run.accepted.iter().map(|st| signature(&s, st)).collect();
        let mut changes = 0;
        for (w, st) in sigs.windows(2).zip(&run.accepted[1..]) {
            if w[0] != w[1] {
                changes += 1;
                let width = event_width(base.rtol, st.time);
                assert!(
                    st.step_length <= width,
                    "{path}: t = {} step {}",
                    st.time,
                    st.step_length
                );
            }
        }
        assert!(changes >= 5, "{path}: {changes} changes");
        assert_eq!(changes, run.stats.events.combinatorial);
    }
}

/// A constraint hit: with the zoom gain raised to 1, the zoom δ of case study I runs to a limit.
/// The step that reaches the limit is no longer than the location tolerance, ends exactly on it
/// from strictly inside, and δ stays there while the flow presses against it.
#[test]
fn a_constraint_hit_is_located_within_its_step() {
    let sc = scenario("data/case_study_I.json");
    let mut base = Settings::from_scenario(&sc.simulation, Mode::Flow);
    base.gains[4] = 1.0;
    let run = flow(&sc.swarm, &base, 3.0, base.rtol);
    assert_kept(&sc.swarm, &run);
    let mut hits = 0;
    for (i, a) in sc.swarm.agents.iter().enumerate() {
        let l = &a.limits;
        let at_limit = |st: &Step| [l.delta_min, l.delta_max].contains(&st.states[i].delta);
        let Some(k) = run.accepted.iter().position(at_limit) else {
            continue;
        };
        hits += 1;
        let st = &run.accepted[k];
        assert!(k > 0 && !at_limit(&run.accepted[k - 1]));
        assert!(
            st.step_length <= event_width(base.rtol, st.time),
            "agent {i}: the step reaching δ's limit at t = {} is {}",
            st.time,
            st.step_length
        );
        assert!(run.accepted[k..].iter().take(5).all(at_limit));
    }
    assert!(hits >= 1, "no zoom reached its limit");
    assert!(run.stats.events.constraint_active >= hits);
}
