//! The adaptive integrator of the projected flow Ẋ = Π(K·∇H): Runge–Kutta–Chebyshev steps
//! ([`super::rkc`]) with local error control (`rtol`, `atol`), the stage count from a power-method
//! estimate of the spectral radius, events located by bisection on the step's dense output so
//! that no step straddles one by more than the location tolerance, an [`Acceptance`] safeguard
//! (H non-decreasing: refuse and halve), and the trajectory sampled on the grid of multiples of
//! `dt`. proofs/flow.md has the argument.

use super::constraints::{Active, BOXED, Limit, range};
use super::events::bisect;
use super::field::{Eval, Field};
use super::rkc::{self, Coefficients};
use super::{Acceptance, Proposal, Run, Settings, Stats, Step, Stop};
use crate::coverage::{Agent, AgentState, Swarm};

/// Accepted steps between two estimates of the spectral radius (RKC's choice).
const RHO_EVERY: usize = 25;
/// Iterations of the power method, and its relative convergence tolerance.
const RHO_ITERATIONS: usize = 20;
const RHO_TOL: f64 = 0.01;
/// The safety factor on the estimated spectral radius.
const RHO_SAFETY: f64 = 1.2;

/// What the next step is for.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Plan {
    /// An ordinary step, its length chosen by the error control.
    Free,
    /// Ending just before an event located in `[a, b]`.
    ToEvent { a: f64, b: f64 },
    /// Crossing an event located in `[t, b]`.
    Cross { b: f64 },
}

/// A step tried: the last stage (before saturation), the evaluation at its end, and the stage
/// count.
struct Trial {
    y1: Vec<f64>,
    end: Eval,
    stages: usize,
}

struct Integrator<'a> {
    field: Field,
    settings: &'a Settings,
    active: Vec<Active>,
    cur: Eval,
    t: f64,
    rho: f64,
    eigenvector: Option<Vec<f64>>,
    coefficients: Vec<Option<Coefficients>>,
    stats: Stats,
}

/// Euclidean norm.
fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

impl Integrator<'_> {
    /// Every agent with its number and its six components of `x`.
    fn agents<'x>(
        &self,
        x: &'x [f64],
    ) -> impl Iterator<Item = (usize, &Agent, &'x [f64])> + use<'_, 'x> {
        let agents = self.field.swarm().agents.iter();
        agents
            .zip(x.chunks_exact(6))
            .enumerate()
            .map(|(i, (a, xi))| (i, a, xi))
    }

    /// The constraints that `x` violates among those not active, for the components that move.
    fn violations(&self, x: &[f64]) -> Vec<Active> {
        let c = self.field.constraints();
        let moving = |v: &Active| match v.1 {
            Limit::Low(k) | Limit::High(k) => self.field.moves(k),
            Limit::Edge(_) => self.field.moves(0),
        };
        self.agents(x)
            .flat_map(|(i, a, xi)| c.violated(i, a, xi))
            .filter(|v| moving(v) && !self.active.contains(v))
            .collect()
    }

    /// The constraints that `x` lies on exactly, for the components that move.
    fn touching(&self, x: &[f64]) -> Vec<Active> {
        let c = self.field.constraints();
        let mut out = Vec::new();
        for (i, a, xi) in self.agents(x) {
            for k in BOXED.into_iter().filter(|&k| self.field.moves(k)) {
                let [lo, hi] = range(a, k);
                if xi[k] == lo {
                    out.push((i, Limit::Low(k)));
                } else if xi[k] == hi {
                    out.push((i, Limit::High(k)));
                }
            }
            if self.field.moves(0) {
                let q = [xi[0], xi[1]];
                out.extend(
                    (0..c.edge_count())
                        .filter(|&e| c.on_edge(e, q))
                        .map(|e| (i, Limit::Edge(e))),
                );
            }
        }
        out
    }

    /// Adds `new` to the active set and re-projects the current velocity.
    fn activate(&mut self, new: Vec<Active>) {
        if new.is_empty() {
            return;
        }
        self.stats.events.constraint_active += new.len();
        self.active.extend(new);
        self.active.sort_unstable();
        self.active.dedup();
        self.field.project(&mut self.cur, &self.active);
    }

    /// Drops the active constraints that no longer bind at the current state: the projection
    /// did not use them, so the velocity is unchanged.
    fn release(&mut self) -> bool {
        let keep: Vec<bool> = self.cur.binding.clone();
        if keep.iter().all(|&b| b) {
            return false;
        }
        self.stats.events.constraint_inactive += keep.iter().filter(|&&b| !b).count();
        let mut k = keep.iter();
        self.active
            .retain(|_| *k.next().expect("one flag per constraint"));
        self.cur.binding.retain(|&b| b);
        true
    }

    /// The field at `x` with the current active set.
    fn eval(&mut self, x: &[f64]) -> Eval {
        self.field.eval(x, &self.active)
    }

    /// The weighted RMS norm of the local error estimate of a step to `y1` with end slope `f1`.
    fn error(&self, y1: &[f64], f1: &[f64], h: f64) -> f64 {
        let (y0, f0) = (&self.cur.x, &self.cur.v);
        let est = rkc::error_estimate(y0, y1, f0, f1, h);
        let s: f64 = (0..y0.len())
            .map(|k| {
                let w = self.settings.atol + self.settings.rtol * y0[k].abs().max(y1[k].abs());
                (est[k] / w).powi(2)
            })
            .sum();
        (s / y0.len() as f64).sqrt()
    }

    /// Estimates the spectral radius of the field's Jacobian at the current state by the
    /// nonlinear power method (differences of the field along a direction that converges to
    /// the dominant eigenvector).
    fn estimate_rho(&mut self) {
        let before = self.field.evaluations;
        let x = self.cur.x.clone();
        let scale = norm(&x).max(1.0);
        let eps = 1e-7 * scale;
        let mut dir = self
            .eigenvector
            .clone()
            .filter(|d| norm(d) > 0.0)
            .unwrap_or_else(|| self.cur.v.clone());
        if norm(&dir) == 0.0 {
            dir = (0..x.len())
                .map(|k| if self.field.moves(k % 6) { 1.0 } else { 0.0 })
                .collect();
        }
        let mut rho = 0.0;
        for it in 0..RHO_ITERATIONS {
            let n = norm(&dir);
            if n == 0.0 {
                break;
            }
            let z: Vec<f64> = x.iter().zip(&dir).map(|(a, d)| a + eps * d / n).collect();
            let fz = self.eval(&z);
            // The saturated point may sit closer than eps: difference over the true offset.
            let offset: Vec<f64> = fz.x.iter().zip(&x).map(|(a, b)| a - b).collect();
            let dist = norm(&offset);
            if dist == 0.0 {
                break;
            }
            let w: Vec<f64> = fz.v.iter().zip(&self.cur.v).map(|(a, b)| a - b).collect();
            let next = norm(&w) / dist;
            dir = w;
            let done = it > 0 && (next - rho).abs() <= RHO_TOL * next.max(rho);
            rho = next;
            if done {
                break;
            }
        }
        self.stats.spectral_evaluations += self.field.evaluations - before;
        self.eigenvector = Some(dir);
        self.rho = (RHO_SAFETY * rho).max(1e-3);
    }

    /// The coefficients of `s` stages, made once.
    fn coefficients(&mut self, s: usize) -> Coefficients {
        if self.coefficients.len() <= s {
            self.coefficients.resize(s + 1, None);
        }
        self.coefficients[s]
            .get_or_insert_with(|| Coefficients::new(s))
            .clone()
    }

    /// One RKC step of length `h` with `s` stages from the current state.
    fn trial(&mut self, h: f64, s: usize) -> Trial {
        let c = self.coefficients(s);
        let (y0, f0) = (self.cur.x.clone(), self.cur.v.clone());
        let mut prev = y0.clone();
        let mut y: Vec<f64> = y0
            .iter()
            .zip(&f0)
            .map(|(a, f)| a + c.stages[1].mu_tilde * h * f)
            .collect();
        for stage in &c.stages[2..=s] {
            let f = self.eval(&y).v;
            let next: Vec<f64> = (0..y0.len())
                .map(|k| stage.combine(y0[k], y[k], prev[k], h, f[k], f0[k]))
                .collect();
            prev = std::mem::replace(&mut y, next);
        }
        let end = self.eval(&y);
        Trial {
            y1: y,
            end,
            stages: s,
        }
    }

    /// The location tolerance of events in time.
    fn event_width(&self) -> f64 {
        (1e-2 * self.settings.rtol).max(64.0 * f64::EPSILON * (1.0 + self.t))
    }

    /// The first event inside the trial step of length `h`, as a bracket `[a, b]` of absolute
    /// times (no event at a, the event by b), or `None`.
    fn locate(&mut self, trial: &Trial, h: f64) -> Option<(f64, f64)> {
        let (x0, f0) = (self.cur.x.clone(), self.cur.v.clone());
        let (y1, f1) = (trial.y1.clone(), trial.end.v.clone());
        let dense = |th: f64| rkc::hermite(&x0, &y1, &f0, &f1, h, th);
        let need_signature = trial.end.signature != self.cur.signature;
        let need_release = trial.end.binding.iter().any(|b| !b);
        let mut hi = 1.0;
        if self.violations(&y1).is_empty() && !need_signature && !need_release {
            // A component may cross its range and come back within the step.
            hi = [0.25, 0.5, 0.75]
                .into_iter()
                .find(|&th| !self.violations(&dense(th)).is_empty())?;
        }
        let signature = self.cur.signature.clone();
        // The bracket and the step to its left end are each at most half the tolerance, so the
        // step across the event is at most the tolerance long.
        let width = 0.5 * self.event_width() / h;
        let before = self.field.evaluations + self.field.partitions;
        let (a, b) = bisect(0.0, hi, width, 64, &mut |th| {
            let y = dense(th);
            if !self.violations(&y).is_empty() {
                return true;
            }
            if need_release {
                let e = self.eval(&y);
                e.signature != signature || e.binding.iter().any(|b| !b)
            } else if need_signature {
                let (_, p) = self.field.partition(&y);
                super::events::Signature::of(&p) != signature
            } else {
                false
            }
        });
        self.stats.event_evaluations += self.field.evaluations + self.field.partitions - before;
        Some((self.t + a * h, self.t + b * h))
    }
}

/// The swarm's states as one vector.
fn flatten(swarm: &Swarm) -> Vec<f64> {
    swarm
        .agents
        .iter()
        .flat_map(|a| a.state.to_array())
        .collect()
}

fn states(x: &[f64]) -> Vec<AgentState> {
    x.chunks_exact(6)
        .map(|c| AgentState::from_array(c.try_into().expect("six states")))
        .collect()
}

/// Integrates the flow from `swarm` ([`super::simulate_with`]).
pub(crate) fn integrate(
    swarm: &Swarm,
    settings: &Settings,
    accept: &mut dyn Acceptance,
    progress: &mut dyn FnMut(f64),
) -> Run {
    let mut field = Field::new(swarm, &settings.gains);
    let x0 = field.saturate(&flatten(swarm));
    let cur = field.eval(&x0, &[]);
    let mut it = Integrator {
        field,
        settings,
        active: Vec::new(),
        cur,
        t: 0.0,
        rho: 0.0,
        eigenvector: None,
        coefficients: Vec::new(),
        stats: Stats::default(),
    };
    let touching = it.touching(&x0);
    it.activate(touching);
    it.stats.events.constraint_active = 0;
    it.estimate_rho();
    let step_of = |e: &Eval, time: f64, step_length: f64| Step {
        time,
        states: states(&e.x),
        objective: e.objective,
        covered_area: e.covered,
        step_length,
    };
    let mut accepted = vec![step_of(&it.cur, 0.0, 0.0)];
    let mut grid = accepted.clone();
    let dt = settings.dt;
    let mut next_row = 1usize;
    // The controller's step length: the first from the size of the velocity.
    let vnorm = norm(&it.cur.v);
    let mut h = if vnorm > 0.0 {
        (0.01 * norm(&it.cur.x).max(1.0) / vnorm).min(dt)
    } else {
        dt
    };
    let (mut plan, mut tries, mut refusals) = (Plan::Free, 0usize, 0u32);
    let (mut last, mut since_rho): (Option<(f64, f64)>, usize) = (None, 0);
    // Whether the current state ends a step across an event. The field may jump there (at a tie
    // of quality the gradient is discontinuous), so a difference quotient across it measures
    // the jump, not the curvature: the spectral radius is estimated one step later instead.
    let mut at_event = false;
    let stop = loop {
        if it.cur.v.iter().all(|v| v.abs() < settings.tolerance) {
            break Stop::Converged;
        }
        if it.t >= settings.t_final {
            break Stop::FinalTime;
        }
        if tries > settings.max_steps {
            break Stop::StepLimit;
        }
        tries += 1;
        it.release();
        let remaining = settings.t_final - it.t;
        let mut length = match plan {
            Plan::Free => h.min(remaining),
            Plan::ToEvent { a, .. } => a - it.t,
            Plan::Cross { b } if b > it.t => b - it.t,
            Plan::Cross { .. } => {
                plan = Plan::Free;
                h.min(remaining)
            }
        };
        let stages = match rkc::stages_for(length * it.rho) {
            Some(s) => s,
            None if plan == Plan::Free => {
                length = 0.99 * rkc::max_stable_step(it.rho);
                rkc::MAX_STAGES
            }
            None => rkc::MAX_STAGES,
        };
        let trial = it.trial(length, stages);
        let err = it.error(&trial.y1, &trial.end.v, length);
        if err > 1.0 && !matches!(plan, Plan::Cross { .. }) {
            it.stats.rejected_error += 1;
            h = length * (0.8 * err.powf(-1.0 / 3.0)).clamp(0.1, 1.0);
            plan = Plan::Free;
            if since_rho > 0 && !at_event {
                it.estimate_rho();
                since_rho = 0;
            }
            continue;
        }
        let (before, after) = (it.field.at(&it.cur.x), it.field.at(&trial.end.x));
        let proposal = Proposal {
            before: &before,
            after: &after,
            h_before: it.cur.objective,
            h_after: trial.end.objective,
            length,
        };
        if !accept.accept(&proposal) {
            it.stats.rejected_safeguard += 1;
            refusals += 1;
            if refusals > settings.max_backtracks {
                break Stop::NoAscent;
            }
            h = 0.5 * length;
            plan = Plan::Free;
            continue;
        }
        refusals = 0;
        // A step to a located event is checked again: its end is the method's, not the dense
        // output's, and may already be past the event.
        if !matches!(plan, Plan::Cross { .. }) {
            if let Some((a, b)) = it.locate(&trial, length) {
                it.stats.shortened_by_event += 1;
                plan = if a - it.t > 0.5 * it.event_width() {
                    Plan::ToEvent { a, b }
                } else {
                    Plan::Cross { b }
                };
                continue;
            }
        }
        // Accepted.
        let t0 = it.t;
        let reaches_end = plan == Plan::Free && length == remaining;
        it.t = if reaches_end {
            settings.t_final
        } else {
            t0 + length
        };
        let (x0, f0) = (std::mem::take(&mut it.cur.x), std::mem::take(&mut it.cur.v));
        let changed = trial.end.signature != it.cur.signature;
        if changed {
            it.stats.events.combinatorial += 1;
        }
        let hits = it.violations(&trial.y1);
        it.cur = trial.end;
        it.activate(hits.clone());
        it.stats.accepted += 1;
        it.stats.max_stages = it.stats.max_stages.max(trial.stages);
        // The output grid: multiples of dt inside the step, from the dense output.
        while (next_row as f64) * dt <= it.t {
            let time = next_row as f64 * dt;
            let th = ((time - t0) / length).clamp(0.0, 1.0);
            let x = rkc::hermite(&x0, &it.cur.x, &f0, &it.cur.v, length, th);
            let (x, p) = it.field.partition(&x);
            grid.push(Step {
                time,
                states: states(&x),
                objective: p.objective(),
                covered_area: p.covered_area(),
                step_length: length,
            });
            next_row += 1;
        }
        accepted.push(step_of(&it.cur, it.t, length));
        progress(it.t);
        since_rho += 1;
        match plan {
            Plan::Free => {
                // RKC's controller: the error's growth from the last accepted step predicts the
                // next (Sommeijer et al., section 2.3).
                let err = err.max(1e-12);
                let fac = match last {
                    Some((h_old, err_old)) => {
                        0.8 * (length / h_old) * err_old.powf(1.0 / 3.0) / err.powf(2.0 / 3.0)
                    }
                    None => 0.8 * err.powf(-1.0 / 3.0),
                };
                h = length * fac.clamp(0.1, 10.0);
                last = Some((length, err));
            }
            Plan::ToEvent { b, .. } => plan = Plan::Cross { b },
            Plan::Cross { .. } => plan = Plan::Free,
        }
        at_event = changed || !hits.is_empty();
        if at_event {
            // Due at the next accepted step, away from the event.
            since_rho = since_rho.max(RHO_EVERY - 1);
        } else if since_rho >= RHO_EVERY {
            it.estimate_rho();
            since_rho = 0;
        }
    };
    if grid.last().is_some_and(|g| g.time < it.t) {
        let last = accepted.last().expect("the initial instant").clone();
        grid.push(last);
    }
    it.stats.evaluations = it.field.evaluations;
    it.stats.partitions = it.field.partitions;
    Run {
        steps: grid,
        accepted,
        h_decreases: 0,
        output_h_decreases: 0,
        largest_output_decrease: 0.0,
        stop,
        stats: it.stats,
        counters: it.field.counters(),
    }
}
