//! Enclosures of the paper's quality f (eqs. 12–13) at an `f64` state: the real-number formula,
//! evaluated in interval arithmetic (proofs/enclosures.md §5).

use super::interval::Arith;
use crate::coverage::{AgentLimits, AgentState};

/// Eq. (13), p(x; x_min, x_max) = (t² − 1)² with t = (x − x_min)/(x_max − x_min), and 1 when
/// x_max = x_min (as [`crate::coverage::quality::p`]; the `f64` difference is 0 exactly then).
fn p<A: Arith>(x: f64, x_min: f64, x_max: f64) -> A {
    if x_max == x_min {
        return A::exact(1.0);
    }
    let w = A::exact(x_max).sub(&A::exact(x_min));
    let t = A::exact(x).sub(&A::exact(x_min)).div(&w);
    t.square().sub(&A::exact(1.0)).square()
}

/// The paper's quality, eq. (12), of state `s` with limits `l`, enclosed.
///
/// ```
/// use ptzcov::certify::{Iv, Arith, quality::paper_quality};
/// use ptzcov::coverage::{AgentLimits, AgentState, PaperQuality, QualityFunction};
/// let l = AgentLimits { z_min: 0.3, z_max: 3.8, h_max: 0.8, delta_min: 0.26, delta_max: 0.6, r: 0.1 };
/// let s = AgentState { x: 0.0, y: 0.0, z: 1.1, theta: 0.0, h: 0.2, delta: 0.4 };
/// let q: Iv = paper_quality(&s, &l);
/// let f = PaperQuality.quality(&s, &l);
/// assert!(q.lo() <= f + 1e-15 && f - 1e-15 <= q.hi() && q.width() < 1e-15);
/// ```
pub fn paper_quality<A: Arith>(s: &AgentState, l: &AgentLimits) -> A {
    p::<A>(s.z, l.z_min, l.z_max)
        .add(&p::<A>(s.h, 0.0, l.h_max))
        .add(&p::<A>(s.delta, l.delta_min, l.delta_max))
        .div(&A::exact(3.0))
}
