//! Certified runs (issue 11, proofs/enclosures.md §8): every accepted step classified by H's
//! certified enclosures at its two ends ([`classify_enclosed`]), with a certificate of whether
//! its direction ascends ([`certify_displacement`]).
//!
//! Monotone mode accepts a step only when the computed H does not decrease (the plain run's
//! rule, which refuses a step without enclosing it) and it is a *proven* non-decrease: a step
//! still undecided after the refinement ladder is refused like a decrease and halved, and when
//! the halvings run out on an undecided step the run stops with
//! [`Stop::CertifiedResolution`]. The start's refinements are kept across its halvings. Fixed
//! and flow modes accept by their own rules (fixed: every step; flow: H non-decreasing as
//! computed, the flow integrator's safeguard), and each accepted step is then
//! classified the same way, so a proven decrease there is reported, never hidden. Where H is
//! not certified (a density that is not constant) the steps are [`StepClass::NotCertified`]
//! and monotone mode falls back to the computed comparison.

use super::{Acceptance, Mode, Proposal, Run, Settings, Stop, simulate_with};
use crate::certify::compare::{
    Ascent, REFINE_BITS, Refined, StepClass, StepComparison, certify_displacement,
    classify_enclosed,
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
    /// Monotone mode: how its proposals were decided.
    pub acceptance: Option<AcceptanceCounts>,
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

/// A state of the run with its partition and binary64 enclosures (H, the areas and the
/// gradient: a proposal that gets this far is almost always accepted, and then starts the next
/// step, whose ascent certificate needs its gradient).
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

    /// H at `next` against H at `self`, refined while undecided.
    fn compare(&self, next: &Enclosed) -> StepComparison {
        classify_enclosed(self.side(), next.side())
    }

    fn side(&self) -> (&Partition, &Swarm, &Enclosures, &Refined) {
        (
            &self.partition,
            &self.swarm,
            &self.enclosures,
            &self.refined,
        )
    }

    /// The certificate of the step from `self` to `next` whose comparison is `comparison`.
    fn certificate(&self, next: &Enclosed, comparison: StepComparison) -> StepCertificate {
        let arrays = |s: &[AgentState]| s.iter().map(|a| a.to_array()).collect::<Vec<_>>();
        let ascent = certify_displacement(
            &arrays(&self.states),
            &arrays(&next.states),
            &self.enclosures.gradient,
        );
        StepCertificate { comparison, ascent }
    }
}

/// How monotone mode's certified acceptance decided its proposals (`summary.json`'s
/// `certified_acceptance`). A refused proposal is not an accepted step: it has no class in
/// [`ClassCounts`].
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct AcceptanceCounts {
    /// Step lengths proposed.
    pub proposals: usize,
    /// Refused without enclosing: the computed H decreases (as the plain monotone run refuses
    /// them).
    pub refused_computed_decrease: usize,
    /// Refused: a proven decrease.
    pub refused_proven_decrease: usize,
    /// Refused: undecided after refinement at 512 bits.
    pub refused_undecided: usize,
    /// Proposals enclosed (those the computed H does not refuse).
    pub enclosed: usize,
    /// Of these, comparisons refined at 128 bits (the binary64 enclosures overlapped).
    pub refined_128: usize,
    /// Of these, comparisons refined at 512 bits.
    pub refined_512: usize,
}

/// Monotone mode's certified acceptance: a step is taken only if the computed H does not
/// decrease (as in the plain run) and it is a proven non-decrease (or, H not being certified,
/// on the computed comparison alone). The certificates of the steps it accepts are kept, with
/// the state each ends at.
#[derive(Default)]
struct ProvenNonDecreasing {
    /// The last state accepted (the start of the next proposal), its refinements kept across
    /// the halvings of its step.
    start: Option<Enclosed>,
    accepted: Vec<(Vec<AgentState>, StepCertificate)>,
    counts: AcceptanceCounts,
    /// Whether the last refusal was undecided.
    unresolved: bool,
}

impl Acceptance for ProvenNonDecreasing {
    fn accept(&mut self, p: &Proposal) -> bool {
        let n = &mut self.counts;
        n.proposals += 1;
        // Refusing is always safe here: a computed decrease is not looked at further.
        if p.h_after < p.h_before {
            n.refused_computed_decrease += 1;
            self.unresolved = false;
            return false;
        }
        let same = |e: &Enclosed, s: &Swarm| e.swarm.agents == s.agents;
        let start = match self.start.take() {
            Some(e) if same(&e, p.before) => e,
            _ => Enclosed::new(p.before),
        };
        let end = Enclosed::new(p.after);
        let comparison = start.compare(&end);
        n.enclosed += 1;
        n.refined_128 += usize::from(comparison.bits >= REFINE_BITS[0]);
        n.refined_512 += usize::from(comparison.bits >= REFINE_BITS[1]);
        let class = comparison.class;
        self.unresolved = class == StepClass::Undecided;
        let take = match class {
            // Not certified: the computed comparison, passed above, decides.
            StepClass::ProvenAscent | StepClass::ProvenNonDecrease | StepClass::NotCertified => {
                true
            }
            StepClass::Undecided => {
                n.refused_undecided += 1;
                false
            }
            StepClass::ProvenDecrease => {
                n.refused_proven_decrease += 1;
                false
            }
        };
        if take {
            let cert = start.certificate(&end, comparison);
            self.accepted.push((end.states.clone(), cert));
            self.start = Some(end);
        } else {
            self.start = Some(start);
        }
        take
    }

    /// The halvings ran out: `certified_resolution` when the shortest step was undecided (its
    /// change of H is below what the enclosures at 512 bits resolve), `no_ascent` when H
    /// decreased along it.
    fn exhausted(&mut self) -> Stop {
        if self.unresolved {
            Stop::CertifiedResolution
        } else {
            Stop::NoAscent
        }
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
    let mut monotone = ProvenNonDecreasing::default();
    let monotone_mode = settings.mode == Mode::Monotone;
    let run = if monotone_mode {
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
        let comparison = start.compare(&end);
        certificates.push(start.certificate(&end, comparison));
        prev = Some(end);
    }
    CertifiedRun {
        run,
        certificates,
        acceptance: monotone_mode.then_some(monotone.counts),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coverage::{Agent, AgentLimits, CameraMode, Region};

    /// One disc well inside a 4 × 4 square.
    fn disc() -> Swarm {
        let omega = Region::new(vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]).unwrap();
        let limits = AgentLimits {
            z_min: 0.5,
            z_max: 3.0,
            h_max: 0.8,
            delta_min: 0.2,
            delta_max: 0.7,
            r: 0.1,
        };
        let state = AgentState {
            x: 2.0,
            y: 2.0,
            z: 1.0,
            theta: 0.0,
            h: 0.0,
            delta: 0.5,
        };
        Swarm::new(omega, vec![Agent { state, limits }], CameraMode::Ptz)
    }

    /// `acc`'s verdict on the step from `before` to `after`, the computed H at its ends being
    /// `h` (as the stepper would report them).
    fn propose(acc: &mut ProvenNonDecreasing, before: &Swarm, after: &Swarm, h: [f64; 2]) -> bool {
        acc.accept(&Proposal {
            before,
            after,
            h_before: h[0],
            h_after: h[1],
            length: 0.1,
        })
    }

    #[test]
    fn an_undecided_shortest_step_stops_at_the_certified_resolution() {
        let old = disc();
        let mut moved = old.clone();
        // A one-ulp move inside Ω: the exact H is unchanged, undecided at 512 bits.
        moved.agents[0].state.x = 2.0f64.next_up();
        let mut acc = ProvenNonDecreasing::default();
        assert!(!propose(&mut acc, &old, &moved, [1.0, 1.0]));
        assert_eq!(acc.exhausted(), Stop::CertifiedResolution);
        let c = acc.counts;
        assert_eq!((c.refused_undecided, c.enclosed, c.refined_512), (1, 1, 1));
        // A computed decrease is refused without being enclosed, and ends in no ascent.
        assert!(!propose(&mut acc, &old, &moved, [1.0, 0.5]));
        assert_eq!(acc.exhausted(), Stop::NoAscent);
        let c = acc.counts;
        assert_eq!(
            (c.proposals, c.refused_computed_decrease, c.enclosed),
            (2, 1, 1)
        );
        assert!(acc.accepted.is_empty());
    }

    #[test]
    fn the_certificate_refuses_a_decrease_the_computed_h_hides() {
        let old = disc();
        let (mut smaller, mut larger) = (old.clone(), old.clone());
        smaller.agents[0].state.delta = 0.4;
        larger.agents[0].state.delta = 0.6;
        let mut acc = ProvenNonDecreasing::default();
        // Computed values claiming no decrease do not carry a proven decrease through.
        assert!(!propose(&mut acc, &old, &smaller, [1.0, 1.0]));
        assert_eq!(acc.counts.refused_proven_decrease, 1);
        assert_eq!(acc.exhausted(), Stop::NoAscent);
        // A larger disc is a proven ascent along a proven ascent direction, and is kept.
        assert!(propose(&mut acc, &old, &larger, [1.0, 1.0]));
        let [(states, cert)] = &acc.accepted[..] else {
            panic!("{} accepted", acc.accepted.len())
        };
        assert_eq!(states[0].delta, 0.6);
        assert_eq!(cert.comparison.class, StepClass::ProvenAscent);
        assert_eq!(cert.ascent, Ascent::Proven);
        // The accepted state starts the next proposal.
        assert!(
            acc.start
                .as_ref()
                .is_some_and(|e| e.swarm.agents == larger.agents)
        );
    }
}
