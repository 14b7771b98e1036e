//! The fixed and monotone steppers: explicit steps of `dt` along u = K·∇H, saturated into the
//! constraint set. Fixed mode takes every step; monotone mode halves a step's length until the
//! [`Acceptance`] test (H does not decrease) passes.

use super::constraints::{advance_agent, effective_velocity};
use super::{Acceptance, Mode, Proposal, Run, Settings, Stats, Step, Stop};
use crate::coverage::partition::StepInput;
use crate::coverage::visible::{VisibleStep, visible_step_of};
use crate::coverage::{AgentGradient, AgentState, Law, Partition, PartitionMethod, Swarm};
use crate::kernel::{ConicKernel, Kernel};

/// What a step reads of a configuration: its partition or, for a crowded swarm under the exact
/// law, its visible step (proofs/partition.md §7b: the same H, areas and gradient, without the
/// arrangement).
pub(crate) enum View {
    /// The partition.
    Partition(Box<Partition>),
    /// The visible step.
    Visible(VisibleStep),
}

impl View {
    /// The view of `swarm`: the visible step where `PartitionMethod::Auto` would look for
    /// hidden regions and the law is the exact one, unless it falls back; else the partition.
    pub(crate) fn of(swarm: &Swarm, kernel: &Kernel, law: Law) -> View {
        let parts = StepInput::of(swarm);
        let method = PartitionMethod::Auto.resolve(&parts.ellipses);
        if law == Law::Exact && method == PartitionMethod::Visible {
            if let Some(v) = visible_step_of(swarm, &parts, kernel) {
                return View::Visible(v);
            }
        }
        View::Partition(Box::new(Partition::of_parts(swarm, parts, kernel, method)))
    }

    /// H (eq. 17).
    pub(crate) fn objective(&self) -> f64 {
        match self {
            View::Partition(p) => p.objective(),
            View::Visible(v) => v.objective,
        }
    }

    /// The area covered inside Ω.
    fn covered_area(&self) -> f64 {
        match self {
            View::Partition(p) => p.covered_area(),
            View::Visible(v) => 0.0 + v.cell_area.iter().sum::<f64>(),
        }
    }

    /// ∇H by `law`.
    pub(crate) fn gradient(&self, swarm: &Swarm, law: Law) -> Vec<AgentGradient> {
        match self {
            View::Partition(p) => law.gradient(p, swarm),
            View::Visible(v) => v.gradient.clone(),
        }
    }
}

/// Every agent's state after moving with velocity `u` for `alpha`, saturated.
fn advance(swarm: &Swarm, u: &[[f64; 6]], alpha: f64) -> Swarm {
    let mut s = swarm.clone();
    for (a, v) in s.agents.iter_mut().zip(u) {
        a.state = AgentState::from_array(advance_agent(&swarm.region, a, v, alpha));
    }
    s
}

/// The control input u = K·∇H of every agent (∇H as `law` computes it), zero for inputs its
/// camera mode lacks.
fn control(swarm: &Swarm, p: &View, gains: &[f64; 5], law: Law) -> Vec<[f64; 6]> {
    let active = swarm.camera.active();
    let k = [gains[0], gains[0], gains[1], gains[2], gains[3], gains[4]];
    p.gradient(swarm, law)
        .iter()
        .map(|g| std::array::from_fn(|c| if active[c] { k[c] * g.value[c] } else { 0.0 }))
        .collect()
}

/// Runs fixed or monotone mode from `swarm`.
pub(crate) fn step(
    swarm: &Swarm,
    settings: &Settings,
    accept: &mut dyn Acceptance,
    progress: &mut dyn FnMut(f64),
) -> Run {
    let kernel = Kernel::new();
    let mut current = swarm.clone();
    let law = settings.law;
    let mut part = View::of(&current, &kernel, law);
    let record = |s: &Swarm, p: &View, time: f64, step_length: f64| Step {
        time,
        states: s.agents.iter().map(|a| a.state).collect(),
        objective: p.objective(),
        covered_area: p.covered_area(),
        step_length,
    };
    let mut steps = vec![record(&current, &part, 0.0, 0.0)];
    let mut stats = Stats {
        partitions: 1,
        ..Stats::default()
    };
    let mut t = 0.0;
    let stop = loop {
        let u = control(&current, &part, &settings.gains, settings.law);
        stats.evaluations += 1;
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
        let next = loop {
            let cand = advance(&current, &u, alpha);
            let p = View::of(&cand, &kernel, law);
            stats.partitions += 1;
            let proposal = Proposal {
                before: &current,
                after: &cand,
                h_before: part.objective(),
                h_after: p.objective(),
                length: alpha,
            };
            if settings.mode == Mode::Fixed || accept.accept(&proposal) {
                break Some((cand, p));
            }
            stats.rejected_safeguard += 1;
            tries += 1;
            if tries > settings.max_backtracks {
                break None;
            }
            alpha *= 0.5;
        };
        let Some((next, next_part)) = next else {
            break accept.exhausted();
        };
        t += alpha;
        current = next;
        part = next_part;
        stats.accepted += 1;
        steps.push(record(&current, &part, t, alpha));
        progress(t);
    };
    Run {
        accepted: steps.clone(),
        steps,
        h_decreases: 0,
        output_h_decreases: 0,
        largest_output_decrease: 0.0,
        stop,
        stats,
        counters: kernel.counters(),
    }
}
