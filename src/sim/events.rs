//! The non-smooth events of the flow and their location. Two kinds of event function: the
//! constraints (a component reaching the end of its range, q reaching an edge's line, an active
//! constraint ceasing to bind) and the partition's combinatorics ([`Signature`]: which curves
//! meet with which multiplicities, and the labels on each side of every sub-arc, so a tangency,
//! a crossing of ∂Ω or a tie of quality changes it). An event inside a step is located by
//! bisection ([`bisect`]) on its event function along the step's dense output.

use crate::arrangement::Placement;
use crate::coverage::{Label, Partition};

/// The combinatorial structure of a partition: the contacts between curves (by agent or edge of
/// Ω, with multiplicity) and, for every sub-arc, its curve, its placement and the labels on its
/// two sides; each sorted, so the numbering of vertices and sub-arcs does not matter.
///
/// ```
/// use ptzcov::coverage::Partition;
/// use ptzcov::kernel::Kernel;
/// use ptzcov::sim::events::Signature;
/// let mut s = ptzcov::io::load_scenario(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/case_study_I.json")).unwrap().swarm;
/// let of = |s: &ptzcov::coverage::Swarm| Signature::of(&Partition::new(s, &Kernel::new()));
/// let before = of(&s);
/// // A small move changes no contact and no label; moving agent 1 onto agent 0 does.
/// s.agents[0].state.x += 1e-3;
/// assert_eq!(of(&s), before);
/// (s.agents[1].state.x, s.agents[1].state.y) = (s.agents[0].state.x + 0.05, s.agents[0].state.y);
/// assert_ne!(of(&s), before);
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Signature {
    contacts: Vec<(u32, u32, u8)>,
    arcs: Vec<(u32, Placement, [Label; 2])>,
}

impl Signature {
    /// The signature of `p`.
    pub fn of(p: &Partition) -> Self {
        let arr = &p.arrangement;
        // A curve is named by its first owner, or by 2³¹ + k for edge k of Ω.
        let key = |c: usize| -> u32 {
            let curve = &arr.curves[c];
            match curve.region_edge {
                Some(k) => (1 << 31) + k as u32,
                None => curve.owners[0] as u32,
            }
        };
        let mut contacts: Vec<(u32, u32, u8)> = arr
            .vertices
            .iter()
            .flat_map(|v| v.contacts.iter())
            .map(|c| {
                let (a, b) = (key(c.a), key(c.b));
                (a.min(b), a.max(b), c.multiplicity)
            })
            .collect();
        contacts.sort_unstable();
        // Identical footprints merge into one curve: its owner count is part of the structure.
        contacts.extend(
            arr.curves
                .iter()
                .filter(|c| c.owners.len() > 1)
                .map(|c| (c.owners[0] as u32, c.owners.len() as u32, 0)),
        );
        let mut arcs: Vec<(u32, Placement, [Label; 2])> = arr
            .edges
            .iter()
            .zip(&p.sides)
            .map(|(e, s)| (key(e.curve), e.placement, *s))
            .collect();
        arcs.sort_unstable();
        Signature { contacts, arcs }
    }
}

/// Bisection on `[lo, hi]` for the first change of a predicate that is false at `lo` and true at
/// `hi`: halves the bracket until it is at most `width` wide or `max_halvings` were made, and
/// returns it, still false at its left end and true at its right end.
///
/// ```
/// # use ptzcov::sim::events::bisect;
/// let (a, b) = bisect(0.0, 1.0, 1e-9, 60, &mut |t| t * t > 0.5);
/// assert!(a * a <= 0.5 && b * b > 0.5 && b - a <= 1e-9);
/// ```
pub fn bisect(
    mut lo: f64,
    mut hi: f64,
    width: f64,
    max_halvings: u32,
    changed: &mut dyn FnMut(f64) -> bool,
) -> (f64, f64) {
    for _ in 0..max_halvings {
        if hi - lo <= width {
            break;
        }
        let mid = lo + 0.5 * (hi - lo);
        if mid <= lo || mid >= hi {
            break;
        }
        if changed(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    (lo, hi)
}
