//! The swarm simulator: single-integrator kinematics (eqs. 7–11) under the control law
//! u = K·∇H (eqs. 18–22), with the state constraints kept by saturation and projection.
//!
//! Two stepping modes. `Fixed`: explicit steps of `dt`, as in the paper's simulations; steps
//! where H decreases are counted, never hidden. `Monotone`: a step is accepted only if the exact H
//! does not decrease, halving the step length until it does.

use crate::coverage::{AgentState, CameraMode, Partition, Region, Swarm, gradient};
use crate::kernel::{ConicKernel, Counters, Kernel};

/// How steps are taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Explicit steps of `dt`.
    Fixed,
    /// Backtracking on the step length until H does not decrease.
    Monotone,
}

impl Mode {
    /// `"fixed"` or `"monotone"`.
    pub fn name(&self) -> &'static str {
        match self {
            Mode::Fixed => "fixed",
            Mode::Monotone => "monotone",
        }
    }
}

/// Simulation settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Nominal step length (s).
    pub dt: f64,
    /// Final time (s).
    pub t_final: f64,
    /// Gains K for the inputs (q, z, θ, h, δ).
    pub gains: [f64; 5],
    /// Stop when every component of the effective velocity (see [`effective_velocity`]) is below
    /// this.
    pub tolerance: f64,
    /// Stepping mode.
    pub mode: Mode,
    /// Halvings of the step before a monotone step gives up.
    pub max_backtracks: u32,
    /// A cap on the number of steps.
    pub max_steps: usize,
}

/// The most steps of `dt` a run may need to reach its final time: with the 30 halvings of
/// monotone mode a step is still more than 2⁻⁵² of the time reached, so time always advances.
pub const MAX_NOMINAL_STEPS: f64 = 1e6;

/// Checks that a run of `t_final` in steps of `dt` (both positive and finite) needs at most
/// [`MAX_NOMINAL_STEPS`] steps, which also means that time advances by every step (t + dt = t
/// needs dt below 2⁻⁵³·t, i.e. about 10¹⁶ steps); otherwise says why not.
///
/// ```
/// assert!(ptzcov::sim::check_time_step(0.1, 60.0).is_ok());
/// let e = ptzcov::sim::check_time_step(1e-20, 0.5).unwrap_err();
/// assert_eq!(e, "1e-20 s gives 5e19 steps to t_final = 0.5 s; supported: at most 1e6 steps, here dt ≥ 5e-7 s");
/// ```
pub fn check_time_step(dt: f64, t_final: f64) -> Result<(), String> {
    let steps = t_final / dt;
    if steps > MAX_NOMINAL_STEPS {
        return Err(format!(
            "{dt:e} s gives {steps:.0e} steps to t_final = {t_final} s; supported: at most \
             {MAX_NOMINAL_STEPS:e} steps, here dt ≥ {:e} s",
            t_final / MAX_NOMINAL_STEPS
        ));
    }
    Ok(())
}

impl Settings {
    /// The settings of a scenario file's `simulation` section, stepping in `mode`. The step cap
    /// is 50 nominal runs' worth of steps, enough for backtracking to shorten most of them.
    pub fn from_scenario(s: &crate::scenario::SimulationSettings, mode: Mode) -> Settings {
        let g = &s.gains;
        let nominal = (s.t_final / s.dt).ceil().min(MAX_NOMINAL_STEPS) as usize;
        Settings {
            dt: s.dt,
            t_final: s.t_final,
            gains: [g.q, g.z, g.theta, g.h, g.delta],
            tolerance: s.tolerance,
            mode,
            max_backtracks: 30,
            max_steps: 50 * nominal + 1000,
        }
    }
}

/// One recorded instant.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    /// Time.
    pub time: f64,
    /// Every agent's state.
    pub states: Vec<AgentState>,
    /// H.
    pub objective: f64,
    /// The area of Ω covered by some guaranteed region.
    pub covered_area: f64,
    /// The step length taken to get here (0 for the initial instant).
    pub step_length: f64,
}

/// Why the run stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    /// Reached `t_final`.
    FinalTime,
    /// Every component of the effective velocity fell below the tolerance: the state has
    /// stopped changing.
    Converged,
    /// Monotone mode found no step that does not decrease H.
    NoAscent,
    /// Reached `max_steps`.
    StepLimit,
}

/// A whole run.
#[derive(Debug, Clone)]
pub struct Run {
    /// The recorded instants, the initial one first.
    pub steps: Vec<Step>,
    /// Steps where H decreased (fixed mode; always 0 in monotone mode).
    pub h_decreases: usize,
    /// Step lengths rejected by backtracking (monotone mode).
    pub rejected: usize,
    /// Why it stopped.
    pub stop: Stop,
    /// The kernel's counters over the run.
    pub counters: Counters,
}

/// The closest point of convex Ω to `p` (p itself if inside), nudged so it is inside exactly.
pub fn project_to_region(region: &Region, p: [f64; 2]) -> [f64; 2] {
    if region.contains(p) {
        return p;
    }
    let v = region.vertices();
    let mut best = v[0];
    let mut best_d = f64::INFINITY;
    for i in 0..v.len() {
        let (a, b) = (v[i], v[(i + 1) % v.len()]);
        let ab = [b[0] - a[0], b[1] - a[1]];
        let t = (((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / (ab[0] * ab[0] + ab[1] * ab[1]))
            .clamp(0.0, 1.0);
        let q = [a[0] + t * ab[0], a[1] + t * ab[1]];
        let d = (q[0] - p[0]).hypot(q[1] - p[1]);
        if d < best_d {
            (best, best_d) = (q, d);
        }
    }
    // Rounding may leave the foot a hair outside: pull it toward the centroid until inside.
    let n = v.len() as f64;
    let centre = [
        v.iter().map(|x| x[0]).sum::<f64>() / n,
        v.iter().map(|x| x[1]).sum::<f64>() / n,
    ];
    let mut w = 1e-12;
    let mut q = best;
    while !region.contains(q) {
        q = [
            best[0] + w * (centre[0] - best[0]),
            best[1] + w * (centre[1] - best[1]),
        ];
        w *= 2.0;
    }
    q
}

/// One agent's state after moving with velocity `v` for `alpha`, with the constraints kept: z
/// and δ saturated to their ranges, h to (−h_max, h_max) by a margin of 10⁻⁹·h_max, q projected
/// onto Ω.
fn advance_agent(
    region: &Region,
    a: &crate::coverage::Agent,
    v: &[f64; 6],
    alpha: f64,
) -> [f64; 6] {
    let s = a.state.to_array();
    let mut x: [f64; 6] = std::array::from_fn(|k| s[k] + alpha * v[k]);
    let l = &a.limits;
    let q = project_to_region(region, [x[0], x[1]]);
    (x[0], x[1]) = (q[0], q[1]);
    x[2] = x[2].clamp(l.z_min, l.z_max);
    let h_lim = l.h_max * (1.0 - 1e-9);
    x[4] = x[4].clamp(-h_lim, h_lim);
    x[5] = x[5].clamp(l.delta_min, l.delta_max);
    x
}

/// Every agent's state after moving with velocity `u` for `alpha` ([`advance_agent`]).
fn advance(swarm: &Swarm, u: &[[f64; 6]], alpha: f64) -> Vec<AgentState> {
    swarm
        .agents
        .iter()
        .zip(u)
        .map(|(a, v)| AgentState::from_array(advance_agent(&swarm.region, a, v, alpha)))
        .collect()
}

/// The velocity the constraints let through: each input `u` as it is where a step of `dt` keeps
/// the state within its limits (q in Ω, z and δ in range, |h| inside its margin), else the
/// constrained displacement of that step over `dt` (0 for a state pressed against its limit).
/// It does not depend on whether `dt·u` changes the state in floating point, so a tiny step
/// never looks like convergence.
pub fn effective_velocity(swarm: &Swarm, u: &[[f64; 6]], dt: f64) -> Vec<[f64; 6]> {
    swarm
        .agents
        .iter()
        .zip(u)
        .map(|(a, v)| {
            let s = a.state.to_array();
            let moved = advance_agent(&swarm.region, a, v, dt);
            let free: [f64; 6] = std::array::from_fn(|k| s[k] + dt * v[k]);
            let q_free = moved[0] == free[0] && moved[1] == free[1];
            std::array::from_fn(|k| {
                let unconstrained = if k < 2 { q_free } else { moved[k] == free[k] };
                if unconstrained {
                    v[k]
                } else {
                    (moved[k] - s[k]) / dt
                }
            })
        })
        .collect()
}

fn with_states(swarm: &Swarm, states: &[AgentState]) -> Swarm {
    let mut s = swarm.clone();
    for (a, st) in s.agents.iter_mut().zip(states) {
        a.state = *st;
    }
    s
}

/// The control input u = K·∇H of every agent, zero for inputs its camera mode lacks.
fn control(swarm: &Swarm, p: &Partition, gains: &[f64; 5]) -> Vec<[f64; 6]> {
    let active = swarm.camera.active();
    let k = [gains[0], gains[0], gains[1], gains[2], gains[3], gains[4]];
    gradient(p, swarm)
        .iter()
        .map(|g| std::array::from_fn(|c| if active[c] { k[c] * g.value[c] } else { 0.0 }))
        .collect()
}

/// Simulates `swarm` from its current states. `progress(t)` is called after every step.
///
/// ```
/// use ptzcov::sim::{simulate, Mode, Settings};
/// let s = ptzcov::io::load_scenario(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/case_study_I.json")).unwrap();
/// let settings = Settings { dt: 0.1, t_final: 0.5, gains: [1.0; 5], tolerance: 1e-9, mode: Mode::Monotone, max_backtracks: 30, max_steps: 100 };
/// let run = simulate(&s.swarm, &settings, &mut |_| {});
/// assert!(run.steps.windows(2).all(|w| w[1].objective >= w[0].objective));
/// ```
pub fn simulate(swarm: &Swarm, settings: &Settings, progress: &mut dyn FnMut(f64)) -> Run {
    let kernel = Kernel::new();
    let mut current = swarm.clone();
    if current.camera == CameraMode::Downward {
        current.agents.iter_mut().for_each(|a| a.state.h = 0.0);
    }
    let mut part = Partition::new(&current, &kernel);
    let record = |s: &Swarm, p: &Partition, time: f64, step_length: f64| Step {
        time,
        states: s.agents.iter().map(|a| a.state).collect(),
        objective: p.objective(),
        covered_area: p.covered_area(),
        step_length,
    };
    let mut steps = vec![record(&current, &part, 0.0, 0.0)];
    let (mut t, mut h_decreases, mut rejected) = (0.0, 0, 0);
    let stop = loop {
        let u = control(&current, &part, &settings.gains);
        let still = effective_velocity(&current, &u, settings.dt)
            .iter()
            .flatten()
            .all(|v| v.abs() < settings.tolerance);
        if still {
            break Stop::Converged;
        }
        // Within a hair of t_final (accumulated rounding of t), the run has reached it.
        if settings.t_final - t <= 1e-9 * settings.dt {
            break Stop::FinalTime;
        }
        if steps.len() > settings.max_steps {
            break Stop::StepLimit;
        }
        let mut alpha = settings.dt.min(settings.t_final - t);
        let mut tries = 0;
        let (next, next_part) = loop {
            let cand = with_states(&current, &advance(&current, &u, alpha));
            let p = Partition::new(&cand, &kernel);
            if settings.mode == Mode::Fixed || p.objective() >= part.objective() {
                break (Some(cand), p);
            }
            rejected += 1;
            tries += 1;
            if tries > settings.max_backtracks {
                break (None, p);
            }
            alpha *= 0.5;
        };
        let Some(next) = next else {
            break Stop::NoAscent;
        };
        if next_part.objective() < part.objective() {
            h_decreases += 1;
        }
        t += alpha;
        current = next;
        part = next_part;
        steps.push(record(&current, &part, t, alpha));
        progress(t);
    };
    Run {
        steps,
        h_decreases,
        rejected,
        stop,
        counters: kernel.counters(),
    }
}
