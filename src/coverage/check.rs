//! Validation of the analytic gradient: central finite differences of the exact H with
//! Richardson extrapolation over a sweep of steps (one-sided differences where H has a kink).

use super::camera::{AgentState, STATE_NAMES};
use super::gradient::{AgentGradient, gradient};
use super::partition::Partition;
use super::swarm::Swarm;
use crate::kernel::Kernel;

/// A finite-difference estimate and how far it can be trusted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// The derivative.
    pub value: f64,
    /// The step h of the finest difference used.
    pub step: f64,
    /// |difference of the last two Richardson values|: an error estimate.
    pub spread: f64,
}

/// Richardson-extrapolated differences D(h) for h = h₀·2⁻ᵐ; returns the extrapolated value
/// whose neighbour in the sweep agrees with it best. `kind` is 0 for central, +1 forward, −1
/// backward differences; `f(s)` is the objective at offset s.
pub fn richardson(f: &dyn Fn(f64) -> f64, h0: f64, kind: i8) -> Estimate {
    let f0 = f(0.0);
    let d = |h: f64| match kind {
        0 => (f(h) - f(-h)) / (2.0 * h),
        1 => (f(h) - f0) / h,
        _ => (f0 - f(-h)) / h,
    };
    // Central differences have error c₂h² + c₄h⁴…, one-sided c₁h + c₂h².
    let factor = if kind == 0 { 4.0 } else { 2.0 };
    let steps: Vec<f64> = (0..10).map(|m| h0 / f64::powi(2.0, m)).collect();
    let ds: Vec<f64> = steps.iter().map(|&h| d(h)).collect();
    let rs: Vec<f64> = ds
        .windows(2)
        .map(|w| (factor * w[1] - w[0]) / (factor - 1.0))
        .collect();
    let (k, spread) = rs
        .windows(2)
        .enumerate()
        .map(|(k, w)| (k + 1, (w[1] - w[0]).abs()))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .expect("several steps");
    Estimate {
        value: rs[k],
        step: steps[k + 1],
        spread,
    }
}

/// One state of one agent: the analytic derivative against finite differences.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ComponentCheck {
    /// Agent index.
    pub agent: usize,
    /// State name (`x`, `y`, `z`, `theta`, `h`, `delta`).
    pub state: &'static str,
    /// The analytic derivative (the right derivative where H has a kink).
    pub analytic: f64,
    /// The finite-difference estimate (forward where H has a kink).
    pub numeric: f64,
    /// The finest step used.
    pub step: f64,
    /// |analytic − numeric| / max(|analytic|, |numeric|) (0 when both vanish).
    pub relative_error: f64,
    /// |analytic − numeric|.
    pub absolute_error: f64,
    /// Where H has a kink: the left derivative, analytic and numeric.
    pub left: Option<[f64; 2]>,
    /// Whether the component passes: relative error ≤ rel_tol or absolute error ≤ abs_tol.
    pub ok: bool,
}

/// H with agent `i`'s state component `k` offset by `s`.
fn objective_at(swarm: &Swarm, i: usize, k: usize, s: f64) -> f64 {
    let mut t = swarm.clone();
    let mut x = t.agents[i].state.to_array();
    x[k] += s;
    t.agents[i].state = AgentState::from_array(x);
    Partition::new(&t, &Kernel::new()).objective()
}

fn errors(a: f64, n: f64) -> (f64, f64) {
    let abs = (a - n).abs();
    let scale = a.abs().max(n.abs());
    (if scale == 0.0 { 0.0 } else { abs / scale }, abs)
}

/// Checks every state of every agent: rel_tol on the relative error or abs_tol on the absolute
/// error, whichever is looser.
pub fn check_gradient(swarm: &Swarm, rel_tol: f64, abs_tol: f64) -> Vec<ComponentCheck> {
    let p = Partition::new(swarm, &Kernel::new());
    let grads: Vec<AgentGradient> = gradient(&p, swarm);
    let h0 = 1e-3;
    let mut out = Vec::new();
    for (i, g) in grads.iter().enumerate() {
        for (k, &state) in STATE_NAMES.iter().enumerate() {
            let f = |s: f64| objective_at(swarm, i, k, s);
            let kink = g.right[k] != g.left[k];
            let num = richardson(&f, h0, if kink { 1 } else { 0 });
            let (rel, abs) = errors(g.right[k], num.value);
            let mut ok = rel <= rel_tol || abs <= abs_tol;
            let left = kink.then(|| {
                let l = richardson(&f, h0, -1);
                let (lr, la) = errors(g.left[k], l.value);
                ok &= lr <= rel_tol || la <= abs_tol;
                [g.left[k], l.value]
            });
            out.push(ComponentCheck {
                agent: i,
                state,
                analytic: g.right[k],
                numeric: num.value,
                step: num.step,
                relative_error: rel,
                absolute_error: abs,
                left,
                ok,
            });
        }
    }
    out
}
