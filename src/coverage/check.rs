//! Validation of the analytic gradient: Richardson-extrapolated finite differences of the exact H
//! over a sweep of steps, which know where the partition's combinatorics change. Where a contact
//! event (a tangency, a vertex or a relation appearing, a tie) lies within the stencil, the
//! differences across it say nothing about the derivative: the stencil is then fitted between
//! the state and the event, each side is also differenced on its own over steps on which the
//! combinatorics stay the same, and every estimate accurate enough to be trusted is compared
//! (proofs/gradient.md §4).

use super::camera::{AgentState, STATE_NAMES};
use super::gradient::{AgentGradient, gradient};
use super::partition::{Label, Partition};
use super::swarm::Swarm;
use crate::arrangement::Placement;
use crate::kernel::Kernel;
use serde::Serialize;

/// A finite-difference estimate and how far it can be trusted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// The derivative.
    pub value: f64,
    /// The step h of the finest difference used.
    pub step: f64,
    /// The larger of the chosen Richardson value's last two changes: its truncation error.
    pub spread: f64,
    /// The error bound: `spread` plus the rounding of H over the step, 8ε|H|/h.
    pub error: f64,
    /// Whether the extrapolations converge there: the last change is at most half the one
    /// before (or zero). Differences across a tangency, which behave like √h, do not.
    pub converging: bool,
}

/// A bound on H's rounding error relative to |H| (observed: about one ulp of H, with
/// evaluations at nearby states strongly correlated), times 4 for the extrapolation.
const ROUNDING: f64 = 8.0 * f64::EPSILON;

/// Richardson extrapolation of differences `ds[m]` at steps `steps[m]` (halving), of a function
/// of size `size`: the extrapolated values R_k, and of them the R_{k+1} whose two preceding
/// changes a = |R_k − R_{k−1}|, b = |R_{k+1} − R_k| give the smallest error bound
/// max(a, b) + 8ε·size/h (h the finest step R_{k+1} uses); it converges if b ≤ a/2 (or b = 0).
/// `factor` is 4 for central differences of a smooth function (error c₂h² + c₄h⁴ …), 2 for
/// one-sided ones and for central ones across a kink (c₁h + c₂h² …).
fn extrapolate(ds: &[f64], steps: &[f64], factor: f64, size: f64) -> Estimate {
    let rs: Vec<f64> = ds
        .windows(2)
        .map(|w| (factor * w[1] - w[0]) / (factor - 1.0))
        .collect();
    (1..rs.len() - 1)
        .map(|k| {
            let (a, b) = ((rs[k] - rs[k - 1]).abs(), (rs[k + 1] - rs[k]).abs());
            let spread = a.max(b);
            Estimate {
                value: rs[k + 1],
                step: steps[k + 2],
                spread,
                error: spread + ROUNDING * size.abs() / steps[k + 2],
                converging: b == 0.0 || b <= 0.5 * a,
            }
        })
        .min_by(|x, y| x.error.total_cmp(&y.error))
        .expect("several steps")
}

/// Richardson-extrapolated differences D(h) for h = h₀·2⁻ᵐ, m = 0…9; returns the extrapolated
/// value with the smallest error bound. `kind` is 0 for central, +1 forward, −1 backward
/// differences; `f(s)` is the objective at offset s.
///
/// ```
/// use ptzcov::coverage::check::richardson;
/// let e = richardson(&|s: f64| (1.0 + s).exp(), 1e-2, 0);
/// assert!((e.value - 1f64.exp()).abs() < 1e-10);
/// ```
pub fn richardson(f: &dyn Fn(f64) -> f64, h0: f64, kind: i8) -> Estimate {
    let f0 = f(0.0);
    let steps: Vec<f64> = (0..SWEEP).map(|m| h0 / f64::powi(2.0, m as i32)).collect();
    let ds: Vec<f64> = steps
        .iter()
        .map(|&h| match kind {
            0 => (f(h) - f(-h)) / (2.0 * h),
            1 => (f(h) - f0) / h,
            _ => (f0 - f(-h)) / h,
        })
        .collect();
    extrapolate(&ds, &steps, if kind == 0 { 4.0 } else { 2.0 }, f0)
}

/// Steps per sweep.
const SWEEP: usize = 10;

/// Rounds of moving a one-sided sweep below an event before giving up on that side.
const ROUNDS: usize = 4;

/// What must stay the same along a stencil for H to be one smooth function there: the curves
/// (with merged footprints), every contact with its multiplicity, the number of vertices, and
/// every sub-arc's curve, placement and side labels (a multiset: the order of sub-arcs along a
/// curve depends on where its parametrisation starts, not on the geometry). A tangency
/// appearing, a crossing, a region appearing or vanishing, a tie or a change of containment
/// changes it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Combinatorics {
    owners: Vec<Vec<usize>>,
    contacts: Vec<(usize, usize, u8)>,
    vertices: usize,
    arcs: Vec<(usize, Placement, Label, Label)>,
    common: Vec<Vec<usize>>,
}

impl Combinatorics {
    /// The combinatorics of partition `p`.
    pub fn of(p: &Partition) -> Self {
        let arr = &p.arrangement;
        let mut contacts: Vec<(usize, usize, u8)> = arr
            .vertices
            .iter()
            .flat_map(|v| v.contacts.iter())
            .map(|c| (c.a.min(c.b), c.a.max(c.b), c.multiplicity))
            .collect();
        contacts.sort_unstable();
        let mut arcs: Vec<(usize, Placement, Label, Label)> = arr
            .edges
            .iter()
            .zip(&p.sides)
            .map(|(e, s)| (e.curve, e.placement, s[0], s[1]))
            .collect();
        arcs.sort_unstable();
        Combinatorics {
            owners: arr.curves.iter().map(|c| c.owners.to_vec()).collect(),
            contacts,
            vertices: arr.vertices.len(),
            arcs,
            common: p.common.iter().map(|c| c.agents.clone()).collect(),
        }
    }
}

/// H at one point of a stencil, with the actual offset and the combinatorics there.
#[derive(Debug, Clone)]
struct Sample {
    offset: f64,
    value: f64,
    comb: Combinatorics,
}

/// H with agent `i`'s state component `k` offset by `s`: the offset actually applied
/// ((x + s) − x, exact in binary floating point), H and the combinatorics.
fn sample(swarm: &Swarm, i: usize, k: usize, s: f64) -> Sample {
    let mut t = swarm.clone();
    let mut x = t.agents[i].state.to_array();
    let base = x[k];
    x[k] = base + s;
    t.agents[i].state = AgentState::from_array(x);
    let p = Partition::new(&t, &Kernel::new());
    Sample {
        offset: x[k] - base,
        value: p.objective(),
        comb: Combinatorics::of(&p),
    }
}

/// The first step for a unit length: 2⁻¹⁰.
fn first_step_unit() -> f64 {
    f64::powi(2.0, -10)
}

/// The first step of every sweep for state `k`: 2⁻¹⁰ ≈ 10⁻³ for angles, and for x, y and z
/// the same relative to the altitude (a power of two near z), the scale of the footprint.
fn first_step(state: &AgentState, k: usize) -> f64 {
    let length = if k <= 2 && state.z > 0.0 {
        f64::powi(2.0, state.z.log2().round() as i32)
    } else {
        1.0
    };
    length * first_step_unit()
}

/// Which difference an estimate is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    /// (H(x + h) − H(x − h))/2h, against (D⁺ + D⁻)/2 (the derivative where H is
    /// differentiable).
    Central,
    /// (H(x + h) − H(x))/h, against the right derivative D⁺.
    Forward,
    /// (H(x) − H(x − h))/h, against the left derivative D⁻.
    Backward,
}

/// One finite-difference estimate of one state's derivative against the analytic value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Difference {
    /// Which difference.
    pub kind: Kind,
    /// The analytic derivative it estimates.
    pub analytic: f64,
    /// The Richardson-extrapolated estimate.
    pub numeric: f64,
    /// The finest step used.
    pub step: f64,
    /// |analytic − numeric| / max(|analytic|, |numeric|) (0 when both vanish).
    pub relative_error: f64,
    /// |analytic − numeric|.
    pub absolute_error: f64,
    /// The absolute error accepted beyond the tolerances: 0 without an event; at an event,
    /// twice the estimate's own error bound (Richardson spread plus 8ε|H|/h), plus
    /// √(ulp/L)·(the agent's largest derivative) for a side whose event lies within rounding
    /// of the state.
    pub allowance: f64,
    /// Whether it was compared: at an event, an estimate whose error bound exceeds 1000 times
    /// the tolerance, or one that straddles an event, is shown but not compared.
    pub compared: bool,
    /// Compared and within the tolerance (or the allowance), or not compared.
    pub ok: bool,
}

/// One state of one agent: the analytic derivative against finite differences.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ComponentCheck {
    /// Agent index.
    pub agent: usize,
    /// State name (`x`, `y`, `z`, `theta`, `h`, `delta`).
    pub state: &'static str,
    /// Whether the partition's combinatorics change within the first stencil (a contact
    /// event).
    pub event: bool,
    /// The estimates: the central difference where H is smooth across the stencil, forward and
    /// backward ones where the analytic derivative has a kink, all three at an event.
    pub differences: Vec<Difference>,
    /// Whether the component passes: some estimate was compared, and every compared one is
    /// within the tolerance.
    pub ok: bool,
}

fn errors(a: f64, n: f64) -> (f64, f64) {
    let abs = (a - n).abs();
    let scale = a.abs().max(n.abs());
    (if scale == 0.0 { 0.0 } else { abs / scale }, abs)
}

/// Tolerances of a check.
#[derive(Debug, Clone, Copy)]
struct Tolerance {
    rel: f64,
    abs: f64,
}

impl Tolerance {
    fn accepts(&self, a: f64, n: f64, allowance: f64) -> bool {
        let (rel, abs) = errors(a, n);
        rel <= self.rel || abs <= self.abs.max(allowance)
    }

    /// Whether an estimate may be compared at an event: its error bound is within the
    /// tolerance, or its extrapolations converge and its error bound is within `USABLE` times
    /// the tolerance.
    fn usable(&self, e: &Estimate) -> bool {
        let tol = (self.rel * e.value.abs()).max(self.abs);
        e.error <= tol || (e.converging && e.error <= USABLE * tol)
    }
}

/// At an event, an estimate is compared only if its error bound is within this many times the
/// tolerance.
const USABLE: f64 = 1000.0;

/// The smallest distance to an event below which a stencil is fitted between the state and the
/// event, relative to the first step (≈ 10⁻⁹ for a first step of 10⁻³).
const RADIUS_MIN: f64 = 1.0 / 1048576.0;

/// The next float above a non-negative finite x.
fn next_up(x: f64) -> f64 {
    f64::from_bits(x.to_bits() + 1)
}

/// An estimate, whether it may be compared, and its allowance.
#[derive(Debug, Clone, Copy)]
struct Candidate {
    kind: Kind,
    estimate: Estimate,
    trusted: bool,
    allowance: f64,
}

/// The stencil of one component: H at offsets of one state of one agent about the state.
struct Component<'a> {
    swarm: &'a Swarm,
    agent: usize,
    state: usize,
    center: &'a Sample,
    tol: Tolerance,
    /// The agent's largest derivative, for the allowance at an event at the state.
    scale: f64,
}

impl Component<'_> {
    fn at(&self, s: f64) -> Sample {
        sample(self.swarm, self.agent, self.state, s)
    }

    /// The first step, and the unit in the last place of the state (at least ε times its
    /// length scale).
    fn scales(&self) -> (f64, f64) {
        let st = &self.swarm.agents[self.agent].state;
        let h0 = first_step(st, self.state);
        let x = st.to_array()[self.state].abs();
        let length = h0 / first_step_unit();
        (h0, (next_up(x) - x).max(f64::EPSILON * length))
    }

    /// Samples at side·top·2⁻ᵐ, m = 0…SWEEP − 1.
    fn sweep(&self, top: f64, side: f64) -> Vec<Sample> {
        (0..SWEEP)
            .map(|m| self.at(side * top / f64::powi(2.0, m as i32)))
            .collect()
    }

    /// Whether every sample has the state's own combinatorics.
    fn own(&self, samples: &[Sample]) -> bool {
        samples.iter().all(|s| s.comb == self.center.comb)
    }

    /// |H| at the state (1 if it vanishes): differences are formed of H/|H| and scaled back,
    /// so that nothing overflows when H is near the largest `f64`.
    fn size(&self) -> f64 {
        let h = self.center.value.abs();
        if h > 0.0 && h.is_finite() { h } else { 1.0 }
    }

    /// `e` of H/|H| as an estimate of H.
    fn unscaled(&self, e: Estimate) -> Estimate {
        let s = self.size();
        Estimate {
            value: s * e.value,
            spread: s * e.spread,
            error: s * e.error,
            ..e
        }
    }

    fn one_sided(&self, samples: &[Sample], side: f64) -> Estimate {
        let (c, s) = (self.center.value, self.size());
        let steps: Vec<f64> = samples.iter().map(|x| x.offset.abs()).collect();
        let ds: Vec<f64> = samples
            .iter()
            .map(|x| side * (x.value / s - c / s) / x.offset.abs())
            .collect();
        self.unscaled(extrapolate(&ds, &steps, 2.0, c / s))
    }

    /// Central differences; `factor` 4 where H is smooth over the stencil, 2 across a kink.
    fn central(&self, plus: &[Sample], minus: &[Sample], factor: f64) -> Estimate {
        let (c, s) = (self.center.value, self.size());
        let ds: Vec<f64> = plus
            .iter()
            .zip(minus)
            .map(|(p, m)| (p.value / s - m.value / s) / (p.offset - m.offset))
            .collect();
        let steps: Vec<f64> = plus.iter().map(|x| x.offset).collect();
        self.unscaled(extrapolate(&ds, &steps, factor, c / s))
    }

    /// A candidate at an event: compared if its error bound u is small enough, with the
    /// allowance 2u + `extra`.
    fn candidate(&self, kind: Kind, estimate: Estimate, extra: f64) -> Candidate {
        Candidate {
            kind,
            estimate,
            trusted: self.tol.usable(&estimate),
            allowance: 2.0 * estimate.error + extra,
        }
    }

    fn untrusted(kind: Kind, estimate: Estimate) -> Candidate {
        Candidate {
            kind,
            estimate,
            trusted: false,
            allowance: 0.0,
        }
    }

    /// The largest step r ≥ `floor` at which, and at every finer step of the sweep, both sides
    /// keep the state's combinatorics; probed further by halving below the finest step.
    fn smooth_radius(&self, plus: &[Sample], minus: &[Sample], floor: f64) -> Option<f64> {
        let own = &self.center.comb;
        let clean = |k: usize| plus[k].comb == *own && minus[k].comb == *own;
        let run = (0..SWEEP).rev().take_while(|&k| clean(k)).count();
        if run > 0 {
            return Some(plus[SWEEP - run].offset);
        }
        let mut h = plus[SWEEP - 1].offset;
        while h >= 2.0 * floor {
            h *= 0.5;
            if self.at(h).comb == *own && self.at(-h).comb == *own {
                return Some(h);
            }
        }
        None
    }

    /// Central differences fitted between the state and the nearest event: a sweep from a
    /// quarter of the largest step with the state's combinatorics on both sides, moved in again
    /// if it still meets an event (up to `ROUNDS` times); `None` if the event is closer than
    /// `RADIUS_MIN`.
    fn fitted(&self, plus: &[Sample], minus: &[Sample], h0: f64) -> Option<Estimate> {
        let (mut p, mut m) = (plus.to_vec(), minus.to_vec());
        for _ in 0..ROUNDS {
            let r = self.smooth_radius(&p, &m, RADIUS_MIN * h0)?;
            (p, m) = (self.sweep(0.25 * r, 1.0), self.sweep(0.25 * r, -1.0));
            if self.own(&p) && self.own(&m) {
                return Some(self.central(&p, &m, 4.0));
            }
        }
        None
    }

    /// The largest offset side·t, t < `below`, with the state's combinatorics, probing by
    /// halving down to one unit in the last place: `None` if there is none (the event lies
    /// within rounding of the state).
    fn own_offset(&self, side: f64, below: f64) -> Option<f64> {
        let (_, ulp) = self.scales();
        let mut h = below;
        while h > ulp {
            h *= 0.5;
            let s = self.at(side * h);
            if s.comb == self.center.comb {
                return Some(s.offset.abs());
            }
        }
        None
    }

    /// The side `side` of an event. Its sweep is first moved below every change of the
    /// combinatorics until all its samples agree (up to `ROUNDS` times). If they are the
    /// state's own, it is a candidate. Otherwise the event lies between the state and the
    /// sweep: if the state's combinatorics reappear closer in, a sweep fitted below them is the
    /// candidate (none if that is closer than `RADIUS_MIN`); if they never do down to one ulp,
    /// the event is at the state up to rounding, the sweep sees the branch the one-sided
    /// derivative belongs to, and it is a candidate with the extra allowance √(ulp/L)·`scale`
    /// for the derivative's change over that rounding (√ because a tangency's contact grows as
    /// s^{3/2}).
    fn side(&self, mut samples: Vec<Sample>, side: f64) -> Candidate {
        let kind = if side > 0.0 {
            Kind::Forward
        } else {
            Kind::Backward
        };
        let (h0, ulp) = self.scales();
        let mut consistent = false;
        for _ in 0..ROUNDS {
            let finest = &samples[SWEEP - 1].comb;
            let run = samples
                .iter()
                .rev()
                .take_while(|s| s.comb == *finest)
                .count();
            if run == SWEEP {
                consistent = true;
                break;
            }
            let mut h = samples[SWEEP - 1].offset.abs();
            samples.drain(..SWEEP - run);
            while samples.len() < SWEEP {
                h *= 0.5;
                samples.push(self.at(side * h));
            }
        }
        let estimate = self.one_sided(&samples, side);
        if !consistent {
            return Self::untrusted(kind, estimate);
        }
        if self.own(&samples) {
            return self.candidate(kind, estimate, 0.0);
        }
        match self.own_offset(side, samples[SWEEP - 1].offset.abs()) {
            Some(t) if t >= RADIUS_MIN * h0 => {
                let inner = self.sweep(0.25 * t, side);
                let e = self.one_sided(&inner, side);
                if self.own(&inner) {
                    self.candidate(kind, e, 0.0)
                } else {
                    Self::untrusted(kind, e)
                }
            }
            Some(_) => Self::untrusted(kind, estimate),
            None => {
                let extra = (ulp * first_step_unit() / h0).sqrt() * self.scale;
                self.candidate(kind, estimate, extra)
            }
        }
    }

    /// The comparison of `right`, `left` (the analytic one-sided derivatives) with the
    /// differences. Without an event: central differences (one-sided ones where the analytic
    /// derivative has a kink), compared strictly. At an event: central differences fitted
    /// below the event (or, if it is too close, the plain first sweep's), and each side's own;
    /// every candidate accurate enough is compared, with its allowance.
    fn check(&self, right: f64, left: f64) -> ComponentCheck {
        let (h0, _) = self.scales();
        let (plus, minus) = (self.sweep(h0, 1.0), self.sweep(h0, -1.0));
        let event = !(self.own(&plus) && self.own(&minus));
        let strict = |kind, estimate| Candidate {
            kind,
            estimate,
            trusted: true,
            allowance: 0.0,
        };
        let candidates = if !event && right == left {
            vec![strict(Kind::Central, self.central(&plus, &minus, 4.0))]
        } else if !event {
            vec![
                strict(Kind::Forward, self.one_sided(&plus, 1.0)),
                strict(Kind::Backward, self.one_sided(&minus, -1.0)),
            ]
        } else {
            // Fitted below the event; else (or if that is not accurate enough) across it, as
            // for a kink at the state.
            let fitted = self
                .fitted(&plus, &minus, h0)
                .map(|e| self.candidate(Kind::Central, e, 0.0))
                .filter(|c| c.trusted);
            let central = fitted.unwrap_or_else(|| {
                let across = self.candidate(Kind::Central, self.central(&plus, &minus, 2.0), 0.0);
                // Only where both sides see the same combinatorics at every step (an event
                // confined to the state, or rounding): otherwise it mixes two branches.
                let symmetric = plus.iter().zip(&minus).all(|(p, m)| p.comb == m.comb);
                Candidate {
                    trusted: across.trusted && symmetric,
                    ..across
                }
            });
            let mut all = vec![central, self.side(plus, 1.0), self.side(minus, -1.0)];
            // If none converged to within the tolerance's reach, the most accurate one is
            // still compared, at the resolution its own error bound allows.
            if !all.iter().any(|c| c.trusted) {
                let best = (0..all.len())
                    .min_by(|&a, &b| all[a].estimate.error.total_cmp(&all[b].estimate.error))
                    .expect("three candidates");
                all[best].trusted = true;
                all[best].allowance = all[best].allowance.max(2.0 * all[best].estimate.error);
            }
            all
        };
        let differences: Vec<Difference> = candidates
            .iter()
            .map(|c| {
                let analytic = match c.kind {
                    Kind::Central => 0.5 * (right + left),
                    Kind::Forward => right,
                    Kind::Backward => left,
                };
                let numeric = c.estimate.value;
                let (relative_error, absolute_error) = errors(analytic, numeric);
                Difference {
                    kind: c.kind,
                    analytic,
                    numeric,
                    step: c.estimate.step,
                    relative_error,
                    absolute_error,
                    allowance: c.allowance,
                    compared: c.trusted,
                    ok: !c.trusted || self.tol.accepts(analytic, numeric, c.allowance),
                }
            })
            .collect();
        ComponentCheck {
            agent: self.agent,
            state: STATE_NAMES[self.state],
            event,
            ok: differences.iter().any(|d| d.compared) && differences.iter().all(|d| d.ok),
            differences,
        }
    }
}

/// Checks every state of every agent against `grads` (the analytic gradient, one per agent):
/// rel_tol on the relative error or abs_tol on the absolute error, whichever is looser. Where
/// the partition's combinatorics change within the stencil (a contact event), central
/// differences fitted below the event and each side's own differences are all tried, and every
/// one accurate enough to be trusted is compared; a component none of whose estimates can be
/// trusted fails (proofs/gradient.md §4).
pub fn check_against(
    swarm: &Swarm,
    grads: &[AgentGradient],
    rel_tol: f64,
    abs_tol: f64,
) -> Vec<ComponentCheck> {
    let Some(center) = (!grads.is_empty()).then(|| sample(swarm, 0, 0, 0.0)) else {
        return Vec::new();
    };
    let tol = Tolerance {
        rel: rel_tol,
        abs: abs_tol,
    };
    let mut out = Vec::new();
    for (i, g) in grads.iter().enumerate() {
        for k in 0..STATE_NAMES.len() {
            out.push(component(swarm, g, i, k, &center, tol));
        }
    }
    out
}

/// Checks state `state` of agent `agent` against its analytic gradient `g`, as
/// [`check_against`] does.
pub fn check_component(
    swarm: &Swarm,
    g: &AgentGradient,
    agent: usize,
    state: usize,
    rel_tol: f64,
    abs_tol: f64,
) -> ComponentCheck {
    let tol = Tolerance {
        rel: rel_tol,
        abs: abs_tol,
    };
    component(swarm, g, agent, state, &sample(swarm, 0, 0, 0.0), tol)
}

fn component(
    swarm: &Swarm,
    g: &AgentGradient,
    agent: usize,
    state: usize,
    center: &Sample,
    tol: Tolerance,
) -> ComponentCheck {
    // The size of the agent's derivatives, for the allowance at an event at the state.
    let scale = g
        .right
        .iter()
        .chain(&g.left)
        .fold(0.0, |m: f64, v| m.max(v.abs()));
    let c = Component {
        swarm,
        agent,
        state,
        center,
        tol,
        scale,
    };
    c.check(g.right[state], g.left[state])
}

/// Checks the analytic gradient of `swarm` ([`gradient`]) by [`check_against`].
pub fn check_gradient(swarm: &Swarm, rel_tol: f64, abs_tol: f64) -> Vec<ComponentCheck> {
    let p = Partition::new(swarm, &Kernel::new());
    check_against(swarm, &gradient(&p, swarm), rel_tol, abs_tol)
}
