//! Certified comparisons for the simulator (issue 11's monotonicity and gradient certificates):
//! H at two states, refined at higher precision while undecided, and whether a direction is
//! proven to ascend (proofs/enclosures.md §7).

use super::{Arith, Big, Enclosures, GradientBounds, Iv, enclose, reference};
use crate::coverage::{Partition, Swarm};
use crate::kernel::Kernel;
use rug::Rational;
use serde::Serialize;
use std::cell::OnceCell;

/// How H at a new state compares with H at an old one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StepClass {
    /// H_new > H_old: lo(H_new) > hi(H_old).
    ProvenAscent,
    /// H_new ≥ H_old: lo(H_new) ≥ hi(H_old), or the two states are identical.
    ProvenNonDecrease,
    /// The enclosures still overlap after refinement at [`REFINE_BITS`].
    Undecided,
    /// H_new < H_old: hi(H_new) < lo(H_old).
    ProvenDecrease,
    /// H is not certified (a density that is not constant).
    NotCertified,
}

impl StepClass {
    /// The class's name in the outputs, as serialized: `proven_ascent`, `proven_non_decrease`,
    /// `undecided`, `proven_decrease` or `not_certified`.
    pub fn name(&self) -> &'static str {
        match self {
            StepClass::ProvenAscent => "proven_ascent",
            StepClass::ProvenNonDecrease => "proven_non_decrease",
            StepClass::Undecided => "undecided",
            StepClass::ProvenDecrease => "proven_decrease",
            StepClass::NotCertified => "not_certified",
        }
    }
}

/// The precisions the comparison is refined at, in turn, after binary64: parameters from the
/// exact root isolation and arithmetic at this many bits. The documented limit: 512 bits.
pub const REFINE_BITS: [u32; 2] = [128, 512];

/// A comparison of H at two states.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StepComparison {
    /// The class.
    pub class: StepClass,
    /// H_old's binary64 enclosure.
    pub h_old: [f64; 2],
    /// H_new's binary64 enclosure.
    pub h_new: [f64; 2],
    /// The precision that decided (53 for binary64, 0 when the states are identical), or the
    /// last one tried.
    pub bits: u32,
}

/// Classifies H(new) against H(old) from two intervals' exact bounds.
fn decide(old: (&Rational, &Rational), new: (&Rational, &Rational)) -> Option<StepClass> {
    if new.0 > old.1 {
        Some(StepClass::ProvenAscent)
    } else if new.0 >= old.1 {
        Some(StepClass::ProvenNonDecrease)
    } else if new.1 < old.0 {
        Some(StepClass::ProvenDecrease)
    } else {
        None
    }
}

fn exact_bounds(b: [f64; 2]) -> (Rational, Rational) {
    let r = |x: f64| Rational::from_f64(x).unwrap_or_default();
    (r(b[0]), r(b[1]))
}

/// One state's H on the reference path at each of [`REFINE_BITS`], made when first needed and
/// kept: a state compared with several others (the start of a step whose length is halved) is
/// refined once.
#[derive(Debug, Default)]
pub struct Refined {
    low: OnceCell<Option<Big<{ REFINE_BITS[0] }>>>,
    high: OnceCell<Option<Big<{ REFINE_BITS[1] }>>>,
}

/// H of `(p, s)` at `BITS` bits, cached in `cell`.
fn h_at<'c, const BITS: u32>(
    cell: &'c OnceCell<Option<Big<BITS>>>,
    (p, s): (&Partition, &Swarm),
) -> Option<&'c Big<BITS>> {
    cell.get_or_init(|| reference::<Big<BITS>>(p, s, BITS + 16).1)
        .as_ref()
}

/// The comparison of two refined H: `None` while undecided.
fn refined<const BITS: u32>(ho: Option<&Big<BITS>>, hn: Option<&Big<BITS>>) -> Option<StepClass> {
    let (ho, hn) = (ho?, hn?);
    decide(
        (ho.lo_exact()?, ho.hi_exact()?),
        (hn.lo_exact()?, hn.hi_exact()?),
    )
}

/// Classifies H at swarm `new` against H at swarm `old` (same region, density and quality):
/// binary64 enclosures first; while they overlap, the high-precision path at each of
/// [`REFINE_BITS`]; identical states are a proven non-decrease (H_new = H_old).
///
/// ```
/// use ptzcov::certify::compare::{StepClass, classify_step};
/// use ptzcov::coverage::{Agent, AgentLimits, AgentState, CameraMode, Region, Swarm};
/// let omega = Region::new(vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]).unwrap();
/// let limits = AgentLimits { z_min: 0.5, z_max: 3.0, h_max: 0.8, delta_min: 0.2, delta_max: 0.7, r: 0.1 };
/// let state = AgentState { x: 2.0, y: 2.0, z: 1.0, theta: 0.0, h: 0.0, delta: 0.5 };
/// let old = Swarm::new(omega, vec![Agent { state, limits }], CameraMode::Ptz);
/// let mut new = old.clone();
/// new.agents[0].state.delta = 0.6; // a larger disc, still inside Ω
/// assert_eq!(classify_step(&old, &new).class, StepClass::ProvenAscent);
/// assert_eq!(classify_step(&new, &old).class, StepClass::ProvenDecrease);
/// ```
pub fn classify_step(old: &Swarm, new: &Swarm) -> StepComparison {
    let po = Partition::new(old, &Kernel::new());
    let pn = Partition::new(new, &Kernel::new());
    classify_partitions((&po, old), (&pn, new))
}

/// [`classify_step`] on partitions already built.
pub fn classify_partitions(
    (po, old): (&Partition, &Swarm),
    (pn, new): (&Partition, &Swarm),
) -> StepComparison {
    let (eo, en) = (enclose(po, old), enclose(pn, new));
    let (ro, rn) = (Refined::default(), Refined::default());
    classify_enclosed((po, old, &eo, &ro), (pn, new, &en, &rn))
}

/// [`classify_partitions`] with the binary64 enclosures ([`enclose`]) of both partitions
/// already made, and each state's refinements kept in its [`Refined`].
pub fn classify_enclosed(
    (po, old, eo, ro): (&Partition, &Swarm, &Enclosures, &Refined),
    (pn, new, en, rn): (&Partition, &Swarm, &Enclosures, &Refined),
) -> StepComparison {
    let (Some(h_old), Some(h_new)) = (eo.h, en.h) else {
        return StepComparison {
            class: StepClass::NotCertified,
            h_old: [f64::NAN; 2],
            h_new: [f64::NAN; 2],
            bits: 0,
        };
    };
    let done = |class, bits| StepComparison {
        class,
        h_old,
        h_new,
        bits,
    };
    if old.agents == new.agents && old.region == new.region {
        return done(StepClass::ProvenNonDecrease, 0);
    }
    let (o, n) = (exact_bounds(h_old), exact_bounds(h_new));
    if let Some(c) = decide((&o.0, &o.1), (&n.0, &n.1)) {
        return done(c, 53);
    }
    let (o, n) = ((po, old), (pn, new));
    if let Some(c) = refined(h_at(&ro.low, o), h_at(&rn.low, n)) {
        return done(c, REFINE_BITS[0]);
    }
    match refined(h_at(&ro.high, o), h_at(&rn.high, n)) {
        Some(c) => done(c, REFINE_BITS[1]),
        None => done(StepClass::Undecided, REFINE_BITS[1]),
    }
}

/// Whether a direction is proven to ascend.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Ascent {
    /// u · ∇H > 0 for every gradient in the enclosure.
    Proven,
    /// u · ∇H < 0 for every gradient in the enclosure.
    ProvenDescent,
    /// The enclosure of u · ∇H contains 0, or the derivative along u is not the sum of
    /// one-sided partials (u moves several states of an agent at a kink).
    Undecided,
    /// Some agent that moves has no certified gradient.
    NotCertified,
}

impl Ascent {
    /// The certificate's name in the outputs, as serialized: `proven`, `proven_descent`,
    /// `undecided` or `not_certified`.
    pub fn name(&self) -> &'static str {
        match self {
            Ascent::Proven => "proven",
            Ascent::ProvenDescent => "proven_descent",
            Ascent::Undecided => "undecided",
            Ascent::NotCertified => "not_certified",
        }
    }
}

/// Certifies that `u` (one `[x, y, z, θ, h, δ]` per agent) is an ascent direction of H: the
/// enclosure of Σ u_k·∂_kH, each partial one-sided on the side u_k moves it (right for
/// u_k > 0, left for u_k < 0), lies above 0. Where H is differentiable in an agent's states
/// (its right and left enclosures agree) that is the derivative along u; at a kink it is only
/// when u moves a single state there, so a kinked agent moving several states is
/// [`Ascent::Undecided`].
pub fn certify_ascent(u: &[[f64; 6]], g: &[Option<GradientBounds>]) -> Ascent {
    let u: Vec<[Iv; 6]> = u.iter().map(|ui| ui.map(Iv::exact)).collect();
    ascent_along(&u, g)
}

/// [`certify_ascent`] along the exact displacement `after − before` of every agent's states
/// (enclosed with outward rounding; each component's sign is exact, so the side of each
/// one-sided partial is the one the step moves it to).
pub fn certify_displacement(
    before: &[[f64; 6]],
    after: &[[f64; 6]],
    g: &[Option<GradientBounds>],
) -> Ascent {
    let d: Vec<[Iv; 6]> = before
        .iter()
        .zip(after)
        .map(|(b, a)| std::array::from_fn(|k| Iv::exact(a[k]).sub(&Iv::exact(b[k]))))
        .collect();
    ascent_along(&d, g)
}

/// [`certify_ascent`] along `u`, each component an interval of one sign (or exactly 0).
fn ascent_along(u: &[[Iv; 6]], g: &[Option<GradientBounds>]) -> Ascent {
    let mut dot = Iv::exact(0.0);
    for (ui, gi) in u.iter().zip(g) {
        let moving = ui.iter().filter(|x| x.lo() != 0.0 || x.hi() != 0.0).count();
        if moving == 0 {
            continue;
        }
        let Some(gi) = gi else {
            return Ascent::NotCertified;
        };
        if moving > 1 && gi.right != gi.left {
            return Ascent::Undecided;
        }
        for (k, uk) in ui.iter().enumerate() {
            let side = if uk.lo() >= 0.0 {
                gi.right[k]
            } else {
                gi.left[k]
            };
            dot = dot.add(&uk.mul(&Iv::between(side[0], side[1])));
        }
    }
    if dot.positive() {
        Ascent::Proven
    } else if dot.negative() {
        Ascent::ProvenDescent
    } else {
        Ascent::Undecided
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bounds(right: [[f64; 2]; 6], left: [[f64; 2]; 6]) -> Option<GradientBounds> {
        Some(GradientBounds { right, left })
    }

    #[test]
    fn names_are_the_serialized_ones() {
        use StepClass::*;
        for c in [
            ProvenAscent,
            ProvenNonDecrease,
            Undecided,
            ProvenDecrease,
            NotCertified,
        ] {
            assert_eq!(serde_json::to_value(c).unwrap(), c.name());
        }
        for a in [
            Ascent::Proven,
            Ascent::ProvenDescent,
            Ascent::Undecided,
            Ascent::NotCertified,
        ] {
            assert_eq!(serde_json::to_value(a).unwrap(), a.name());
        }
    }

    #[test]
    fn displacement_signs_pick_the_sides() {
        let mut right = [[0.0; 2]; 6];
        let mut left = [[0.0; 2]; 6];
        right[5] = [0.9, 1.1];
        left[5] = [-2.1, -1.9];
        let g = vec![bounds(right, left)];
        let at = |d: f64| [[1.0, 1.0, 1.0, 0.0, 0.0, d]];
        let (up, down) = (at(0.3_f64.next_up()), at(0.3_f64.next_down()));
        // One ulp either way: the exact sign picks the side, the kink ascends both ways.
        assert_eq!(certify_displacement(&at(0.3), &up, &g), Ascent::Proven);
        assert_eq!(certify_displacement(&at(0.3), &down, &g), Ascent::Proven);
        let smooth = vec![bounds(right, right)];
        assert_eq!(
            certify_displacement(&at(0.3), &down, &smooth),
            Ascent::ProvenDescent
        );
        // Not moving proves nothing.
        assert_eq!(
            certify_displacement(&at(0.3), &at(0.3), &g),
            Ascent::Undecided
        );
    }

    #[test]
    fn ascent_uses_the_side_each_component_moves() {
        let mut right = [[0.0; 2]; 6];
        let mut left = [[0.0; 2]; 6];
        right[2] = [0.9, 1.1]; // ∂⁺_z H ≈ 1
        left[2] = [-2.1, -1.9]; // ∂⁻_z H ≈ −2: a kink
        let g = vec![bounds(right, left)];
        let up = [[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]];
        let down = [[0.0, 0.0, -1.0, 0.0, 0.0, 0.0]];
        assert_eq!(certify_ascent(&up, &g), Ascent::Proven);
        // Down: −1·∂⁻ = 2 > 0 — the kink ascends both ways.
        assert_eq!(certify_ascent(&down, &g), Ascent::Proven);
        let both = [[1.0, 0.0, 1.0, 0.0, 0.0, 0.0]];
        assert_eq!(certify_ascent(&both, &g), Ascent::Undecided);
        let smooth = vec![bounds(right, right)];
        let against = [[0.0, 0.0, -1.0, 0.0, 0.0, 0.0]];
        assert_eq!(certify_ascent(&against, &smooth), Ascent::ProvenDescent);
        assert_eq!(certify_ascent(&up, &[None]), Ascent::NotCertified);
        let straddle = vec![bounds([[-1.0, 1.0]; 6], [[-1.0, 1.0]; 6])];
        assert_eq!(certify_ascent(&up, &straddle), Ascent::Undecided);
    }
}
