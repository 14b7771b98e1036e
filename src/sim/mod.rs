//! The swarm simulator: single-integrator kinematics (eqs. 7–11) under the control law
//! u = K·∇H (eqs. 18–22), with the state constraints kept.
//!
//! Three modes. `Flow` (the default): the continuous-time law integrated as the projected flow
//! Ẋ = Π(K·∇H) by an adaptive Runge–Kutta–Chebyshev method ([`rkc`]) with local error control,
//! every non-smooth event located within its step ([`events`]) and H kept non-decreasing by an
//! [`Acceptance`] safeguard; the trajectory is sampled on a uniform output grid. `Fixed`:
//! explicit steps of `dt`, as in the paper's simulations; steps where H decreases are counted,
//! never hidden. `Monotone`: a step is accepted only if the exact H does not decrease, halving
//! the step length until it does. proofs/flow.md has the mathematics.
//!
//! | module | what |
//! |---|---|
//! | [`constraints`] | the constraint set, saturation, the tangent cone |
//! | `field` | the right-hand side Π(K·∇H) of the flow |
//! | [`events`] | the partition's combinatorial signature and bisection |
//! | [`rkc`] | the Runge–Kutta–Chebyshev coefficients, error estimate and dense output |
//! | `flow` | the adaptive integrator |
//! | `stepping` | the fixed and monotone steppers |
//! | [`certified`] | certified runs: each accepted step classified by H's enclosures |

pub mod certified;
pub mod constraints;
pub mod events;
mod field;
mod flow;
pub mod rkc;
mod stepping;

pub use constraints::{effective_velocity, project_to_region};
pub(crate) use stepping::View;

use crate::coverage::{AgentState, Law, Swarm};
use crate::kernel::Counters;
use serde::Serialize;

/// How the law is integrated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// The projected flow, adaptive with error control and event location.
    Flow,
    /// Explicit steps of `dt`.
    Fixed,
    /// Backtracking on the step length until H does not decrease.
    Monotone,
}

impl Mode {
    /// `"flow"`, `"fixed"` or `"monotone"`.
    pub fn name(&self) -> &'static str {
        match self {
            Mode::Flow => "flow",
            Mode::Fixed => "fixed",
            Mode::Monotone => "monotone",
        }
    }
}

/// Simulation settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Step length of fixed and monotone modes; the spacing of the output grid in flow mode.
    pub dt: f64,
    /// Final time (s).
    pub t_final: f64,
    /// Gains K for the inputs (q, z, θ, h, δ).
    pub gains: [f64; 5],
    /// Stop when every component of the velocity (the projected field in flow mode, the
    /// [`effective_velocity`] otherwise) is below this.
    pub tolerance: f64,
    /// Stepping mode.
    pub mode: Mode,
    /// Halvings of the step before a monotone step (or the flow's safeguard) gives up.
    pub max_backtracks: u32,
    /// A cap on the number of steps tried.
    pub max_steps: usize,
    /// Relative tolerance of the flow's local error control.
    pub rtol: f64,
    /// Absolute tolerance of the flow's local error control.
    pub atol: f64,
    /// The gradient the control law uses: the exact ∂H, or the paper's printed formulas.
    pub law: Law,
}

/// The flow's default relative tolerance.
pub const DEFAULT_RTOL: f64 = 1e-6;
/// The flow's default absolute tolerance: the relative one, the states (lengths in the units of
/// Ω, angles in radians) being of order one.
pub const DEFAULT_ATOL: f64 = DEFAULT_RTOL;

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
    /// The settings of a scenario file's `simulation` section, stepping in `mode`, with the
    /// default tolerances. The step cap is 50 nominal runs' worth of steps, enough for
    /// backtracking to shorten most of them.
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
            rtol: DEFAULT_RTOL,
            atol: DEFAULT_ATOL,
            law: s.law,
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
    /// The length of the step that led here (0 for the initial instant); on the flow's output
    /// grid, the length of the accepted step the instant lies in.
    pub step_length: f64,
}

/// Why the run stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    /// Reached `t_final`.
    FinalTime,
    /// Every component of the velocity fell below the tolerance: the state has stopped
    /// changing.
    Converged,
    /// No step length kept H from decreasing (monotone mode, or the flow's safeguard).
    NoAscent,
    /// Reached `max_steps`.
    StepLimit,
    /// Certified monotone mode: no step length was proven not to decrease H, and the shortest
    /// one tried was undecided — its change of H is below what H's enclosures resolve, so the
    /// run stops at the certification's resolution rather than at a proven lack of ascent.
    CertifiedResolution,
}

/// Counts of the events a flow run met, each located within its step.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct Events {
    /// A constraint became active (z, h or δ at the end of its range, q on ∂Ω).
    pub constraint_active: usize,
    /// An active constraint stopped binding.
    pub constraint_inactive: usize,
    /// The partition's combinatorics changed: a tangency, a crossing of ∂Ω, a tie of quality.
    pub combinatorial: usize,
}

/// The integrator's work over a run.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct Stats {
    /// Accepted steps.
    pub accepted: usize,
    /// Steps refused by the local error control (flow mode).
    pub rejected_error: usize,
    /// Steps refused by the H safeguard (monotone mode's backtracking, the flow's safeguard):
    /// how often the safeguard rather than the error control shortened a step.
    pub rejected_safeguard: usize,
    /// Steps shortened to end at a located event (flow mode).
    pub shortened_by_event: usize,
    /// Evaluations of the right-hand side K·∇H (partition, H and gradient), all included.
    pub evaluations: usize,
    /// Of these, for the spectral radius (flow mode).
    pub spectral_evaluations: usize,
    /// Partitions made without the gradient: H of a rejected step length, H and the
    /// combinatorics while locating an event or on the output grid.
    pub partitions: usize,
    /// Of the evaluations and partitions, those made while locating events (flow mode).
    pub event_evaluations: usize,
    /// The most stages one step took (flow mode).
    pub max_stages: usize,
    /// The events met.
    pub events: Events,
}

/// A whole run.
#[derive(Debug, Clone)]
pub struct Run {
    /// The recorded instants, the initial one first: every step in fixed and monotone modes,
    /// the output grid (multiples of `dt`, then the final instant) in flow mode.
    pub steps: Vec<Step>,
    /// Every accepted step, the initial instant first (the same as `steps` in fixed and
    /// monotone modes).
    pub accepted: Vec<Step>,
    /// Accepted steps where H is lower than at the step before (0 with the default
    /// acceptance, except in fixed mode).
    pub h_decreases: usize,
    /// Recorded instants where H is lower than at the one before (in flow mode the output
    /// grid, whose states come from the dense output between accepted steps, so H there may
    /// dip below its value at the last accepted step by the interpolation's error).
    pub output_h_decreases: usize,
    /// The largest such decrease of H on the recorded instants.
    pub largest_output_decrease: f64,
    /// Why it stopped.
    pub stop: Stop,
    /// The integrator's work.
    pub stats: Stats,
    /// The kernel's counters over the run.
    pub counters: Counters,
}

/// A step about to be accepted: the swarm before and after it, H at both, and its length.
#[derive(Debug, Clone, Copy)]
pub struct Proposal<'a> {
    /// The swarm at the start of the step.
    pub before: &'a Swarm,
    /// The swarm at its end.
    pub after: &'a Swarm,
    /// H at the start.
    pub h_before: f64,
    /// H at the end.
    pub h_after: f64,
    /// The step's length (s).
    pub length: f64,
}

/// The seam where a step's acceptance is decided after the error control has passed it:
/// monotone mode and the flow's safeguard refuse a step that decreases H, and a refused step is
/// halved and tried again. A certified test (H's enclosures at both ends) plugs in here.
///
/// ```
/// use ptzcov::sim::{simulate_with, Mode, Proposal, Settings};
/// let s = ptzcov::io::load_scenario(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/case_study_I.json")).unwrap();
/// let settings = Settings { t_final: 0.5, ..Settings::from_scenario(&s.simulation, Mode::Flow) };
/// // Accept a step only if H grows by at least 10⁻¹² of its value.
/// let mut strict = |p: &Proposal| p.h_after >= p.h_before * (1.0 + 1e-12);
/// let run = simulate_with(&s.swarm, &settings, &mut strict, &mut |_| {});
/// assert!(run.accepted.windows(2).all(|w| w[1].objective >= w[0].objective));
/// ```
pub trait Acceptance {
    /// Whether the step may be taken.
    fn accept(&mut self, p: &Proposal) -> bool;

    /// Why the run stops when monotone mode's halvings of a step ran out with every length
    /// refused: [`Stop::NoAscent`] unless the test knows better.
    fn exhausted(&mut self) -> Stop {
        Stop::NoAscent
    }
}

impl<F: FnMut(&Proposal) -> bool> Acceptance for F {
    fn accept(&mut self, p: &Proposal) -> bool {
        self(p)
    }
}

/// The default acceptance: H does not decrease (as computed).
#[derive(Debug, Clone, Copy, Default)]
pub struct NonDecreasing;

impl Acceptance for NonDecreasing {
    fn accept(&mut self, p: &Proposal) -> bool {
        p.h_after >= p.h_before
    }
}

/// Simulates `swarm` from its current states with [`NonDecreasing`] acceptance. `progress(t)`
/// is called after every accepted step.
///
/// ```
/// use ptzcov::sim::{simulate, Mode, Settings};
/// let s = ptzcov::io::load_scenario(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/case_study_I.json")).unwrap();
/// let settings = Settings { t_final: 0.5, ..Settings::from_scenario(&s.simulation, Mode::Monotone) };
/// let run = simulate(&s.swarm, &settings, &mut |_| {});
/// assert!(run.steps.windows(2).all(|w| w[1].objective >= w[0].objective));
/// ```
pub fn simulate(swarm: &Swarm, settings: &Settings, progress: &mut dyn FnMut(f64)) -> Run {
    simulate_with(swarm, settings, &mut NonDecreasing, progress)
}

/// [`simulate`] with the acceptance test `accept` (used by monotone mode and the flow's
/// safeguard; fixed mode accepts every step).
pub fn simulate_with(
    swarm: &Swarm,
    settings: &Settings,
    accept: &mut dyn Acceptance,
    progress: &mut dyn FnMut(f64),
) -> Run {
    let mut start = swarm.clone();
    let camera = start.camera();
    start
        .agents
        .iter_mut()
        .for_each(|a| a.state = camera.start_state(a.state));
    let mut run = match settings.mode {
        Mode::Flow => flow::integrate(&start, settings, accept, progress),
        Mode::Fixed | Mode::Monotone => stepping::step(&start, settings, accept, progress),
    };
    let drops = |steps: &[Step]| -> Vec<f64> {
        steps
            .windows(2)
            .map(|w| w[0].objective - w[1].objective)
            .filter(|&d| d > 0.0)
            .collect()
    };
    run.h_decreases = drops(&run.accepted).len();
    let output = drops(&run.steps);
    run.output_h_decreases = output.len();
    run.largest_output_decrease = output.into_iter().fold(0.0, f64::max);
    run
}
