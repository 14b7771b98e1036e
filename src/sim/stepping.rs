//! The fixed and monotone steppers: explicit steps of `dt` along u = K·∇H, saturated into the
//! constraint set. Fixed mode takes every step; monotone mode halves a step's length until the
//! [`Acceptance`] test (H does not decrease) passes.

use super::constraints::{advance_agent, effective_velocity};
use super::{Acceptance, Mode, Proposal, Run, Settings, Stats, Step, Stop};
use crate::coverage::{AgentState, Law, Partition, Swarm};
use crate::kernel::{ConicKernel, Kernel};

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
fn control(swarm: &Swarm, p: &Partition, gains: &[f64; 5], law: Law) -> Vec<[f64; 6]> {
    let active = swarm.camera.active();
    let k = [gains[0], gains[0], gains[1], gains[2], gains[3], gains[4]];
    law.gradient(p, swarm)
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
    let mut part = Partition::new(&current, &kernel);
    let record = |s: &Swarm, p: &Partition, time: f64, step_length: f64| Step {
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
            let p = Partition::new(&cand, &kernel);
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
