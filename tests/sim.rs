//! The simulator: monotone mode never decreases H, constraints hold at every recorded step,
//! fixed mode counts its decreases honestly, and the paper's PTZ-versus-downward claim (flow
//! mode's own tests are in tests/flow.rs).

mod common;

use common::random_swarm;
use ptzcov::coverage::{CameraMode, Law, Swarm};
use ptzcov::sim::{Mode, Run, Settings, Stop, project_to_region, simulate};

fn settings(mode: Mode, t_final: f64) -> Settings {
    Settings {
        dt: 0.1,
        t_final,
        gains: [1.0, 1.0, 1.0, 1.0, 0.1],
        tolerance: 1e-6,
        mode,
        max_backtracks: 30,
        max_steps: 100_000,
        rtol: 1e-6,
        atol: 1e-6,
        law: Law::Exact,
    }
}

fn load(path: &str) -> Swarm {
    ptzcov::io::load_scenario(std::path::Path::new(path))
        .expect("shipped scenario")
        .swarm
}

fn assert_constraints(swarm: &Swarm, run: &Run) {
    for step in &run.steps {
        for (a, s) in swarm.agents.iter().zip(&step.states) {
            let l = &a.limits;
            assert!(
                swarm.region.contains([s.x, s.y]),
                "q outside Ω at t = {}",
                step.time
            );
            assert!(
                l.z_min <= s.z && s.z <= l.z_max,
                "z = {} at t = {}",
                s.z,
                step.time
            );
            assert!(s.h.abs() < l.h_max, "h = {} at t = {}", s.h, step.time);
            assert!(
                l.delta_min <= s.delta && s.delta <= l.delta_max,
                "δ = {} at t = {}",
                s.delta,
                step.time
            );
            if swarm.camera == CameraMode::Downward {
                assert_eq!(s.h, 0.0);
            }
        }
    }
}

fn assert_monotone(run: &Run) {
    assert_eq!(run.h_decreases, 0);
    for w in run.steps.windows(2) {
        assert!(
            w[1].objective >= w[0].objective,
            "H fell from {} to {} at t = {}",
            w[0].objective,
            w[1].objective,
            w[1].time
        );
    }
}

#[test]
fn monotone_mode_never_decreases_h_on_the_case_studies() {
    for path in ["data/case_study_I.json", "data/case_study_II.json"] {
        for camera in [CameraMode::Ptz, CameraMode::Downward] {
            let mut s = load(path);
            s.camera = camera;
            let run = simulate(&s, &settings(Mode::Monotone, 3.0), &mut |_| {});
            assert_monotone(&run);
            assert_constraints(&s, &run);
            assert!(run.steps.last().unwrap().objective > run.steps[0].objective);
        }
    }
}

#[test]
fn monotone_mode_never_decreases_h_on_random_scenarios() {
    for seed in 0..25 {
        let mut s = random_swarm(500 + seed, 2 + seed as usize % 6);
        // Large gains provoke overshoot; backtracking must still keep H monotone.
        let mut st = settings(Mode::Monotone, 2.0);
        st.gains = [3.0, 3.0, 3.0, 3.0, 1.0];
        if seed % 2 == 1 {
            s.camera = CameraMode::Downward;
        }
        let run = simulate(&s, &st, &mut |_| {});
        assert_monotone(&run);
        assert_constraints(&s, &run);
    }
}

#[test]
fn fixed_mode_counts_its_decreases() {
    let s = load("data/case_study_I.json");
    let mut st = settings(Mode::Fixed, 5.0);
    st.gains = [1.0; 5];
    let run = simulate(&s, &st, &mut |_| {});
    let counted = run
        .steps
        .windows(2)
        .filter(|w| w[1].objective < w[0].objective)
        .count();
    assert_eq!(run.h_decreases, counted);
    assert!(counted > 0, "with these gains the explicit steps overshoot");
    assert!(
        run.steps
            .windows(2)
            .all(|w| (w[1].time - w[0].time - 0.1).abs() < 1e-12)
    );
    assert_constraints(&s, &run);
}

#[test]
fn runs_stop_when_converged_or_at_final_time() {
    let s = load("data/case_study_I.json");
    let mut st = settings(Mode::Monotone, 1.0);
    let short = simulate(&s, &st, &mut |_| {});
    assert_eq!(short.stop, Stop::FinalTime);
    assert!((short.steps.last().unwrap().time - 1.0).abs() < 1e-9);
    // Converged is decided on the velocities at a state, before stepping from it.
    st.tolerance = 1e3;
    let loose = simulate(&s, &st, &mut |_| {});
    assert_eq!(loose.stop, Stop::Converged);
    assert_eq!(loose.steps.len(), 1);
}

#[test]
fn a_tiny_step_that_leaves_the_state_unchanged_is_not_convergence() {
    let s = load("data/case_study_I.json");
    let mut st = settings(Mode::Fixed, 1e-19);
    st.dt = 1e-20;
    let run = simulate(&s, &st, &mut |_| {});
    // dt·u is far below the states' rounding, so no state changes, yet nothing has converged.
    assert_eq!(run.steps[1].states, run.steps[0].states);
    assert_eq!(run.stop, Stop::FinalTime);
    assert_eq!(run.steps.len(), 11);
}

#[test]
fn effective_velocity_is_zero_only_against_a_limit() {
    use ptzcov::sim::effective_velocity;
    let mut s = load("data/case_study_I.json");
    let up = [[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]; 3];
    let v = effective_velocity(&s, &up, 0.1);
    assert_eq!(v[0][2], 1.0, "free: the velocity itself");
    s.agents[0].state.z = s.agents[0].limits.z_max;
    let v = effective_velocity(&s, &up, 0.1);
    assert_eq!(v[0][2], 0.0, "pressed against z_max");
    let down = [[0.0, 0.0, -1.0, 0.0, 0.0, 0.0]; 3];
    assert_eq!(effective_velocity(&s, &down, 0.1)[0][2], -1.0);
    // A tiny dt does not hide a velocity.
    assert_eq!(effective_velocity(&s, &down, 1e-300)[0][2], -1.0);
    // Pushed out of Ω across an edge, only the tangential part remains.
    s.agents[0].state.x = 1.0;
    s.agents[0].state.y = 0.0;
    let out = [[0.0, -1.0, 0.0, 0.0, 0.0, 0.0]; 3];
    let v = effective_velocity(&s, &out, 0.1);
    assert!(v[0][0].abs() < 1e-9 && v[0][1].abs() < 1e-9, "{:?}", v[0]);
}

#[test]
fn projection_lands_inside_omega() {
    let s = load("data/case_study_II.json");
    for p in [
        [-1.0, -1.0],
        [5.0, 1.6],
        [1.0, 10.0],
        [2.9325, 1.5],
        [3.0, 1.6],
    ] {
        let q = project_to_region(&s.region, p);
        assert!(s.region.contains(q), "{p:?} → {q:?}");
    }
}

/// The paper's claim: pan-tilt-zoom cameras end with a higher H than downward-facing ones from
/// the same initial positions, in both case studies (with the shipped scenarios' settings, run
/// to convergence in flow mode, as `reproduce` does).
#[test]
fn ptz_beats_downward_in_both_case_studies() {
    for path in ["data/case_study_I.json", "data/case_study_II.json"] {
        let sc = ptzcov::io::load_scenario(std::path::Path::new(path)).unwrap();
        let st = Settings::from_scenario(&sc.simulation, Mode::Flow);
        let final_h = |camera| {
            let mut s = sc.swarm.clone();
            s.camera = camera;
            let run = simulate(&s, &st, &mut |_| {});
            assert_eq!(run.h_decreases, 0);
            assert!(
                run.accepted
                    .windows(2)
                    .all(|w| w[1].objective >= w[0].objective)
            );
            // The shipped final times reach convergence (what `reproduce` reports).
            assert_eq!(run.stop, Stop::Converged, "{path}");
            run.steps.last().unwrap().objective
        };
        let (ptz, down) = (final_h(CameraMode::Ptz), final_h(CameraMode::Downward));
        assert!(ptz > down, "{path}: PTZ {ptz} vs downward {down}");
    }
}

/// The gradient of H at `swarm` as one vector over the agents' states.
fn flat_gradient(swarm: &Swarm) -> Vec<f64> {
    let p = ptzcov::coverage::Partition::new(swarm, &ptzcov::kernel::Kernel::new());
    ptzcov::coverage::gradient(&p, swarm)
        .iter()
        .flat_map(|g| g.value)
        .collect()
}

/// The most negative eigenvalue of K^½·∇²H·K^½ at the states of `swarm`, over the components
/// the control law moves freely there (not those of a camera that lacks them, nor a state
/// pressed against its limit); ∇²H by central differences (step 1e-6) of the analytic gradient.
fn stiffest_curvature(swarm: &Swarm, gains: &[f64; 5]) -> f64 {
    let k6 = [gains[0], gains[0], gains[1], gains[2], gains[3], gains[4]];
    let active = swarm.camera.active();
    let g = flat_gradient(swarm);
    let u: Vec<[f64; 6]> = g
        .chunks(6)
        .map(|c| std::array::from_fn(|k| if active[k] { k6[k] * c[k] } else { 0.0 }))
        .collect();
    let v = ptzcov::sim::effective_velocity(swarm, &u, 0.1);
    let free: Vec<usize> = (0..g.len())
        .filter(|&j| active[j % 6] && k6[j % 6] > 0.0 && v[j / 6][j % 6] == u[j / 6][j % 6])
        .collect();
    let eps = 1e-6;
    let n = free.len();
    let mut m = nalgebra::DMatrix::<f64>::zeros(n, n);
    for (c, &j) in free.iter().enumerate() {
        let at = |sign: f64| {
            let mut s = swarm.clone();
            let mut x = s.agents[j / 6].state.to_array();
            x[j % 6] += sign * eps;
            s.agents[j / 6].state = ptzcov::coverage::AgentState::from_array(x);
            flat_gradient(&s)
        };
        let (plus, minus) = (at(1.0), at(-1.0));
        for (r, &i) in free.iter().enumerate() {
            let d = (plus[i] - minus[i]) / (2.0 * eps);
            m[(r, c)] = (k6[i % 6] * k6[j % 6]).sqrt() * d;
        }
    }
    let sym = (&m + m.transpose()) * 0.5;
    sym.symmetric_eigen().eigenvalues.min()
}

/// Why fixed mode decreases H: explicit Euler on ẋ = K∇H is stable only while
/// dt < 2/|λ| for the most negative eigenvalue λ of K^½∇²H K^½ along the run. Prints λ and the
/// limit for the case studies' PTZ runs (monotone, to convergence, 40 states each) and checks
/// that the shipped dt = 0.1 is beyond it, as the fixed runs' decreases say. About a minute in
/// release: `cargo test --release --test sim -- --ignored --nocapture stability`.
#[test]
#[ignore]
fn fixed_steps_of_the_case_studies_are_beyond_the_stability_limit() {
    for path in ["data/case_study_I.json", "data/case_study_II.json"] {
        let sc = ptzcov::io::load_scenario(std::path::Path::new(path)).unwrap();
        let st = Settings::from_scenario(&sc.simulation, Mode::Monotone);
        let run = simulate(&sc.swarm, &st, &mut |_| {});
        let stride = (run.steps.len() / 40).max(1);
        let (mut worst, mut at) = (0.0f64, 0.0);
        for step in run.steps.iter().step_by(stride) {
            let mut s = sc.swarm.clone();
            for (a, x) in s.agents.iter_mut().zip(&step.states) {
                a.state = *x;
            }
            let lambda = stiffest_curvature(&s, &st.gains);
            if lambda < worst {
                (worst, at) = (lambda, step.time);
            }
        }
        let limit = 2.0 / worst.abs();
        println!(
            "{path}: most negative curvature λ = {worst:.4} (at t = {at:.2} s): explicit steps \
             are stable for dt < 2/|λ| = {limit:.4} s; shipped dt = {}",
            sc.simulation.dt
        );
        assert!(worst < 0.0 && sc.simulation.dt > limit);
    }
}
