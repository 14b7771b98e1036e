//! Enclosures of the partition's areas and of H (φ ≡ constant): Green's theorem on every
//! sub-arc, each label's taken about its own point as the partition does, evaluated in interval
//! arithmetic on enclosures of the sub-arcs' exact end points (proofs/enclosures.md §4–§5).

use super::elementary::atan;
use super::interval::Arith;
use super::vertices::{ParamCounters, chart, cross, det, mat_vec, sub_points, tighten};
use crate::arrangement::Placement;
use crate::coverage::{Label, Partition};
use crate::kernel::{Curve, Param, angle_to_key};
use rug::Rational;

/// Enclosures of a sub-arc's exact end points.
#[derive(Debug, Clone)]
pub enum EdgeEnds<A> {
    /// On an ellipse: the angles φ₁ ≤ φ₂ (unwrapped) and u(φ) = (cos φ, sin φ) at both.
    Arc {
        /// φ₁ and φ₂.
        phi: [A; 2],
        /// u(φ₁) and u(φ₂).
        u: [[A; 2]; 2],
    },
    /// On an edge of Ω: its two end points.
    Piece {
        /// The start and end points.
        points: [[A; 2]; 2],
    },
}

/// Enclosures of the areas of the partition's regions.
#[derive(Debug, Clone)]
pub struct Areas<A> {
    /// |W_i| per agent.
    pub cells: Vec<A>,
    /// |W_c^l| per common region.
    pub commons: Vec<A>,
    /// |O|.
    pub neutral: A,
}

/// φ(κ) of an exact key: 2 atan κ for |κ| ≤ 1, ±π − 2 atan(±2 − κ) beyond.
fn angle_of_key<A: Arith>(key: f64) -> A {
    let (w, sign) = chart(key);
    let a = atan(&A::exact(w)).scale(2.0);
    match (sign > 0.0, key > 0.0) {
        (true, _) => a,
        (false, true) => A::pi().sub(&a),
        (false, false) => A::pi().neg().sub(&a),
    }
}

/// u(κ) for κ in one chart's interval of w: (±(2/(1 + w²) − 1), 2w/(1 + w²)).
fn unit_of_chart<A: Arith>(w_lo: f64, w_hi: f64, sign: f64) -> [A; 2] {
    let w = A::between(w_lo, w_hi);
    let one = A::exact(1.0);
    let inv = one.div(&one.add(&w.square()));
    [inv.scale(2.0).sub(&one).scale(sign), w.mul(&inv).scale(2.0)]
}

/// u(κ) over the key interval [a, b], split where it crosses a chart boundary (|κ| = 1; both
/// charts give u = (0, ±1) there). w = 2 − κ on [1, 2] and −2 − κ on [−2, −1] are exact
/// (Sterbenz's lemma), and decrease with κ.
fn unit_of_keys<A: Arith>(a: f64, b: f64) -> [A; 2] {
    // [a, b] cut at the chart boundaries inside it: at most three pieces.
    let mut cuts = [a; 4];
    let mut n = 1;
    for c in [-1.0, 1.0] {
        if a < c && c < b {
            cuts[n] = c;
            n += 1;
        }
    }
    cuts[n] = b;
    let mut out: Option<[A; 2]> = None;
    for w in cuts[..=n].windows(2) {
        let (x0, x1) = (w[0], w[1]);
        let mid = 0.5 * (x0 + x1);
        let piece = if mid > 1.0 {
            unit_of_chart::<A>(2.0 - x1, 2.0 - x0, -1.0)
        } else if mid < -1.0 {
            unit_of_chart::<A>(-2.0 - x1, -2.0 - x0, -1.0)
        } else {
            unit_of_chart::<A>(x0, x1, 1.0)
        };
        out = Some(match out {
            None => piece,
            Some(u) => [u[0].hull(&piece[0]), u[1].hull(&piece[1])],
        });
    }
    out.expect("at least one piece")
}

/// The enclosures of the end points of every sub-arc from certified key (or s) enclosures
/// `[a, b]` of the parameters: `at(param, guess)` gives them. Per curve, the end of a sub-arc is
/// the start of the next, so each position is enclosed once.
fn edge_ends_with<A: Arith, P: Clone>(
    p: &Partition,
    mut at: impl FnMut(&Param, f64) -> P,
    arc_end: impl Fn(&P) -> (A, [A; 2]),
    piece_end: impl Fn(&P, &crate::kernel::Segment) -> [A; 2],
) -> Vec<EdgeEnds<A>> {
    let arr = &p.arrangement;
    let mut out: Vec<Option<EdgeEnds<A>>> = vec![None; arr.edges.len()];
    let two_pi = A::pi().scale(2.0);
    for curve in &arr.curves {
        let Some(&first) = curve.edges.first() else {
            continue;
        };
        let closed = arr.edges[first].from.is_none();
        if closed {
            // A closed curve meeting nothing: φ from −π to π.
            let pi = A::pi();
            let u = [A::exact(-1.0), A::exact(0.0)];
            out[first] = Some(EdgeEnds::Arc {
                phi: [pi.neg(), pi],
                u: [u.clone(), u],
            });
            continue;
        }
        let starts: Vec<P> = curve
            .edges
            .iter()
            .map(|&e| {
                let ed = &arr.edges[e];
                let [from, _] = arr.end_params(e);
                let guess = match curve.curve {
                    Curve::Ellipse(_) => angle_to_key(ed.start),
                    Curve::Segment(_) => ed.start,
                };
                at(from.expect("a sub-arc with vertices"), guess)
            })
            .collect();
        let last = *curve.edges.last().expect("edges");
        // Each position's end point is enclosed once: the end of sub-arc k is the start of
        // sub-arc k + 1; an ellipse's last sub-arc wraps round to its first position.
        match &curve.curve {
            Curve::Ellipse(_) => {
                let ends: Vec<(A, [A; 2])> = starts.iter().map(&arc_end).collect();
                for (k, &e) in curve.edges.iter().enumerate() {
                    let (phi1, u1) = ends[k].clone();
                    let (mut phi2, u2) = ends.get(k + 1).unwrap_or(&ends[0]).clone();
                    if e == last {
                        phi2 = phi2.add(&two_pi);
                    }
                    out[e] = Some(EdgeEnds::Arc {
                        phi: [phi1, phi2],
                        u: [u1, u2],
                    });
                }
            }
            Curve::Segment(s) => {
                let [_, to] = arr.end_params(last);
                let tail = at(to.expect("a piece of Ω has ends"), arr.edges[last].end);
                let ends: Vec<[A; 2]> = starts
                    .iter()
                    .chain([&tail])
                    .map(|q| piece_end(q, s))
                    .collect();
                for (k, &e) in curve.edges.iter().enumerate() {
                    out[e] = Some(EdgeEnds::Piece {
                        points: [ends[k].clone(), ends[k + 1].clone()],
                    });
                }
            }
        }
    }
    out.into_iter()
        .map(|e| e.expect("every sub-arc is on a curve"))
        .collect()
}

/// P + s·(Q − P) for s in `s`.
fn segment_point<A: Arith>(seg: &crate::kernel::Segment, s: &A) -> [A; 2] {
    let f = sub_points::<A>(seg.end(), seg.start());
    super::interval::pair(|k| A::exact(seg.start()[k]).add(&s.mul(&f[k])))
}

/// The binary64 path: the kernel's key enclosures tightened by [`tighten`].
pub fn edge_ends<A: Arith>(p: &Partition, counters: &ParamCounters) -> Vec<EdgeEnds<A>> {
    edge_ends_with(
        p,
        |param, guess| tighten(param, guess, counters),
        |&(a, b)| {
            // φ is increasing with dφ/dκ ∈ [1, 2]: φ([a, b]) ⊆ φ(a) + [0, 2(b − a)].
            let phi = angle_of_key::<A>(a);
            let phi = if a == b {
                phi
            } else {
                phi.add(&A::between(0.0, (2.0 * (b - a)).next_up()))
            };
            (phi, unit_of_keys(a, b))
        },
        |&(a, b), seg| segment_point(seg, &A::between(a, b)),
    )
}

/// The reference path: every parameter from the kernel's exact root isolation refined to
/// 2^−`bits` (t = tan(φ/2) on an ellipse), φ = 2 atan t and u = ((1 − t²), 2t)/(1 + t²) —
/// no key, no sign test, shared with the binary64 path only in the arc formulas.
pub fn edge_ends_exact<A: Arith + FromRationals>(p: &Partition, bits: u32) -> Vec<EdgeEnds<A>> {
    edge_ends_with(
        p,
        |param, _| param.exact_enclosure(bits),
        |t| match t {
            None => (A::pi(), [A::exact(-1.0), A::exact(0.0)]),
            Some((lo, hi)) => {
                let (l, h) = (A::rational(lo, lo), A::rational(hi, hi));
                let phi = atan(&l).hull(&atan(&h)).scale(2.0);
                let t = A::rational(lo, hi);
                let one = A::exact(1.0);
                let inv = one.div(&one.add(&t.square()));
                (phi, [inv.scale(2.0).sub(&one), t.mul(&inv).scale(2.0)])
            }
        },
        |s, seg| {
            let (lo, hi) = s.as_ref().expect("segment parameters are finite");
            segment_point(seg, &A::rational(lo, hi))
        },
    )
}

/// An arithmetic that can hold exact rational bounds.
pub trait FromRationals: Arith {
    /// An interval containing `[lo, hi]`.
    fn rational(lo: &Rational, hi: &Rational) -> Self;
}

impl<const B: u32> FromRationals for super::Big<B> {
    fn rational(lo: &Rational, hi: &Rational) -> Self {
        super::Big::from_rationals(lo.clone(), hi.clone())
    }
}

/// The areas of every region from enclosures of the sub-arcs' end points: ½∮(x − o) × dx about
/// the point o = `about(label)` of each label (any o gives the area of a closed boundary; the
/// partition's own [`Partition::reference`] keeps the terms small).
pub fn areas<A: Arith>(
    p: &Partition,
    ends: &[EdgeEnds<A>],
    about: &dyn Fn(Label) -> [f64; 2],
) -> Areas<A> {
    let arr = &p.arrangement;
    let zero = A::exact(0.0);
    let mut cells = vec![zero.clone(); p.quality.len()];
    let mut commons = vec![zero.clone(); p.common.len()];
    let mut neutral = zero;
    for (e, &[l, r]) in p.sides.iter().enumerate() {
        if l == r {
            continue;
        }
        let ed = &arr.edges[e];
        let [vl, vr] = match (&arr.curves[ed.curve].curve, &ends[e]) {
            (Curve::Ellipse(el), EdgeEnds::Arc { phi, u }) => {
                let du = [u[1][0].sub(&u[0][0]), u[1][1].sub(&u[0][1])];
                let chord = mat_vec(&el.matrix(), &du);
                let sweep = det::<A>(el).mul(&phi[1].sub(&phi[0]));
                [l, r].map(|label| {
                    let c = sub_points::<A>(el.center(), about(label));
                    cross(&c, &chord).add(&sweep).scale(0.5)
                })
            }
            (Curve::Segment(_), EdgeEnds::Piece { points }) => {
                let o = about(l);
                let rel = |q: &[A; 2]| super::interval::pair(|k| q[k].sub(&A::exact(o[k])));
                [
                    cross(&rel(&points[0]), &rel(&points[1])).scale(0.5),
                    A::exact(0.0),
                ]
            }
            _ => unreachable!("sub-arc {e}: ends of the wrong kind"),
        };
        debug_assert!(ed.placement != Placement::Outside || l == Label::Outside);
        for (label, v, plus) in [(l, vl, true), (r, vr, false)] {
            let slot = match label {
                Label::Cell(i) => &mut cells[i],
                Label::Common(k) => &mut commons[k],
                Label::Neutral => &mut neutral,
                Label::Outside => continue,
            };
            *slot = if plus { slot.add(&v) } else { slot.sub(&v) };
        }
    }
    Areas {
        cells,
        commons,
        neutral,
    }
}

/// The qualities H sees on each label, from enclosures `q` of the exact qualities: a region the
/// partition labels W_i (decided on the `f64` qualities f) is covered by agents k with f_k ≤ f_i,
/// i among them, so max_k q_k lies in [lo(q_i), max{hi(q_k) : f_k ≤ f_i}] even where rounding
/// reorders near-ties; a common region's lower bound is its best tied agent's.
pub fn label_qualities<A: Arith>(p: &Partition, q: &[A]) -> (Vec<A>, Vec<A>) {
    let mut order: Vec<usize> = (0..p.quality.len()).collect();
    order.sort_by(|&a, &b| p.quality[a].total_cmp(&p.quality[b]));
    // prefix[j] contains the largest exact quality among the j + 1 lowest f.
    let mut prefix: Vec<A> = Vec::with_capacity(order.len());
    for &k in &order {
        let m = prefix.last().map_or_else(|| q[k].clone(), |m| m.max(&q[k]));
        prefix.push(m);
    }
    let between = |lo: &A, f: f64| {
        let j = order.partition_point(|&k| p.quality[k] <= f);
        lo.hull(&lo.max(&prefix[j - 1]))
    };
    let cells = (0..p.quality.len())
        .map(|i| between(&q[i], p.quality[i]))
        .collect();
    let commons = p
        .common
        .iter()
        .map(|c| {
            let best = c
                .agents
                .iter()
                .map(|&k| &q[k])
                .max_by(|a, b| a.lo().total_cmp(&b.lo()))
                .expect("tied agents");
            between(best, c.quality)
        })
        .collect();
    (cells, commons)
}

/// H = ρ·(Σ q(W_i)|W_i| + Σ q(W_c^l)|W_c^l|) for a constant density ρ.
pub fn objective<A: Arith>(p: &Partition, a: &Areas<A>, q: &[A], rho: f64) -> A {
    let (qc, qk) = label_qualities(p, q);
    let mut h = A::exact(0.0);
    for (area, f) in a.cells.iter().zip(&qc).chain(a.commons.iter().zip(&qk)) {
        h = h.add(&area.mul(f));
    }
    h.mul(&A::exact(rho))
}
