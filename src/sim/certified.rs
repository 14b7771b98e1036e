//! Certified runs (issue 11, proofs/enclosures.md §8): every accepted step classified by H's
//! certified enclosures at its two ends ([`classify_enclosed`]), with a certificate of whether
//! its direction ascends ([`certify_displacement`]).
//!
//! Monotone mode accepts a step only when it is a *proven* non-decrease: a step still undecided
//! after the refinement ladder is refused like a decrease and halved. Fixed and flow modes
//! accept by their own rules (fixed: every step; flow: H non-decreasing as computed, the flow
//! integrator's safeguard), and each accepted step is then classified the same way, so a proven
//! decrease there is reported, never hidden. Where H is not certified (a density that
//! is not constant) the steps are [`StepClass::NotCertified`] and monotone mode falls back to
//! the computed comparison.

use super::{Acceptance, Mode, Proposal, Run, Settings, simulate_with};
use crate::certify::compare::{
    Ascent, Refined, StepClass, StepComparison, certify_displacement, classify_enclosed,
};
use crate::certify::{Enclosures, enclose};
use crate::coverage::{AgentState, Partition, Swarm};
use crate::kernel::Kernel;
use serde::Serialize;

/// One accepted step's certificates.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StepCertificate {
    /// H at the step's end against H at its start.
    pub comparison: StepComparison,
    /// Whether the step's direction (its exact displacement, u as applied after saturation)
    /// is proven to ascend, from the gradient enclosure at its start.
    pub ascent: Ascent,
}

/// How many accepted steps fell in each [`StepClass`].
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct ClassCounts {
    /// lo(H_new) > hi(H_old).
    pub proven_ascent: usize,
    /// lo(H_new) ≥ hi(H_old), or no agent moved.
    pub proven_non_decrease: usize,
    /// Overlapping enclosures after refinement at 512 bits.
    pub undecided: usize,
    /// hi(H_new) < lo(H_old).
    pub proven_decrease: usize,
    /// H not certified (the density is not constant).
    pub not_certified: usize,
}

/// How many accepted steps' directions fell in each [`Ascent`] class.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct AscentCounts {
    /// u · ∇H > 0 over the whole gradient enclosure.
    pub proven: usize,
    /// u · ∇H < 0 over it.
    pub proven_descent: usize,
    /// Its enclosure contains 0, or an agent at a kink moves several states.
    pub undecided: usize,
    /// A moving agent has no certified gradient.
    pub not_certified: usize,
}

/// A run with a certificate for every accepted step.
#[derive(Debug, Clone)]
pub struct CertifiedRun {
    /// The run.
    pub run: Run,
    /// One per accepted step, in order: `certificates[k]` is the step from `run.accepted[k]` to
    /// `run.accepted[k + 1]`.
    pub certificates: Vec<StepCertificate>,
}

impl CertifiedRun {
    /// How many certificates `index` puts in each of `N` bins.
    fn tally<const N: usize>(&self, index: impl Fn(&StepCertificate) -> usize) -> [usize; N] {
        let mut bins = [0; N];
        for s in &self.certificates {
            bins[index(s)] += 1;
        }
        bins
    }

    /// The counts of the steps' classes.
    pub fn classes(&self) -> ClassCounts {
        let [
            proven_ascent,
            proven_non_decrease,
            undecided,
            proven_decrease,
            not_certified,
        ] = self.tally(|s| s.comparison.class as usize);
        ClassCounts {
            proven_ascent,
            proven_non_decrease,
            undecided,
            proven_decrease,
            not_certified,
        }
    }

    /// The counts of the steps' ascent certificates.
    pub fn ascents(&self) -> AscentCounts {
        let [proven, proven_descent, undecided, not_certified] = self.tally(|s| s.ascent as usize);
        AscentCounts {
            proven,
            proven_descent,
            undecided,
            not_certified,
        }
    }
}

/// A state of the run with its partition and binary64 enclosures.
struct Enclosed {
    states: Vec<AgentState>,
    swarm: Swarm,
    partition: Partition,
    enclosures: Enclosures,
    refined: Refined,
}

impl Enclosed {
    fn new(swarm: &Swarm) -> Self {
        let partition = Partition::new(swarm, &Kernel::new());
        let enclosures = enclose(&partition, swarm);
        Enclosed {
            states: swarm.agents.iter().map(|a| a.state).collect(),
            swarm: swarm.clone(),
            partition,
            enclosures,
            refined: Refined::default(),
        }
    }

    fn at(base: &Swarm, states: &[AgentState]) -> Self {
        let mut s = base.clone();
        for (a, st) in s.agents.iter_mut().zip(states) {
            a.state = *st;
        }
        Enclosed::new(&s)
    }

    /// The certificates of the step from `self` to `next`.
    fn step_to(&self, next: &Enclosed) -> StepCertificate {
        let comparison = classify_enclosed(
            (
                &self.partition,
                &self.swarm,
                &self.enclosures,
                &self.refined,
            ),
            (
                &next.partition,
                &next.swarm,
                &next.enclosures,
                &next.refined,
            ),
        );
        let arrays = |s: &[AgentState]| s.iter().map(|a| a.to_array()).collect::<Vec<_>>();
        let ascent = certify_displacement(
            &arrays(&self.states),
            &arrays(&next.states),
            &self.enclosures.gradient,
        );
        StepCertificate { comparison, ascent }
    }
}

/// Monotone mode's certified acceptance: a step is taken only if it is a proven
/// non-decrease (or, H not being certified, if H does not decrease as computed). The
/// certificates of the steps it accepts are kept, with the state each ends at.
struct ProvenNonDecreasing {
    /// The last state accepted (the start of the next proposal).
    start: Option<Enclosed>,
    accepted: Vec<(Vec<AgentState>, StepCertificate)>,
}

impl Acceptance for ProvenNonDecreasing {
    fn accept(&mut self, p: &Proposal) -> bool {
        let same = |e: &Enclosed, s: &Swarm| e.swarm.agents == s.agents;
        let start = match self.start.take() {
            Some(e) if same(&e, p.before) => e,
            _ => Enclosed::new(p.before),
        };
        let end = Enclosed::new(p.after);
        let cert = start.step_to(&end);
        let take = match cert.comparison.class {
            StepClass::ProvenAscent | StepClass::ProvenNonDecrease => true,
            StepClass::NotCertified => p.h_after >= p.h_before,
            StepClass::Undecided | StepClass::ProvenDecrease => false,
        };
        if take {
            self.accepted.push((end.states.clone(), cert));
            self.start = Some(end);
        } else {
            self.start = Some(start);
        }
        take
    }
}

/// Simulates `swarm` as [`super::simulate`] does and certifies every accepted step; in monotone
/// mode the acceptance itself is certified (only proven non-decreases are taken).
///
/// ```
/// use ptzcov::sim::{Mode, Settings, certified::simulate_certified};
/// let s = ptzcov::io::load_scenario(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/case_study_I.json")).unwrap();
/// let settings = Settings { t_final: 0.3, ..Settings::from_scenario(&s.simulation, Mode::Monotone) };
/// let c = simulate_certified(&s.swarm, &settings, &mut |_| {});
/// assert_eq!(c.certificates.len(), c.run.stats.accepted);
/// assert_eq!(c.classes().proven_decrease, 0);
/// ```
pub fn simulate_certified(
    swarm: &Swarm,
    settings: &Settings,
    progress: &mut dyn FnMut(f64),
) -> CertifiedRun {
    let mut monotone = ProvenNonDecreasing {
        start: None,
        accepted: Vec::new(),
    };
    let run = if settings.mode == Mode::Monotone {
        simulate_with(swarm, settings, &mut monotone, progress)
    } else {
        super::simulate(swarm, settings, progress)
    };
    // Monotone mode takes a step as soon as it is accepted, so its certificates are the
    // accepted steps' in order; they are checked against the run's states all the same.
    let mut kept = monotone.accepted.into_iter().peekable();
    let mut certificates = Vec::with_capacity(run.accepted.len().saturating_sub(1));
    let mut prev: Option<Enclosed> = None;
    for w in run.accepted.windows(2) {
        if let Some((_, cert)) = kept.next_if(|(s, _)| *s == w[1].states) {
            certificates.push(cert);
            prev = None;
            continue;
        }
        let start = match prev.take() {
            Some(e) if e.states == w[0].states => e,
            _ => Enclosed::at(swarm, &w[0].states),
        };
        let end = Enclosed::at(swarm, &w[1].states);
        certificates.push(start.step_to(&end));
        prev = Some(end);
    }
    CertifiedRun { run, certificates }
}
