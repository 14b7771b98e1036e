//! Enclosures of the partition's areas and of H (φ ≡ constant): Green's theorem on every
//! sub-arc, each label's taken about its own point as the partition does, evaluated in interval
//! arithmetic on enclosures of the sub-arcs' exact end points (proofs/enclosures.md §4–§5).

use super::elementary::atan;
use super::interval::{Arith, pair};
use super::vertices::{ParamCounters, chart, cross, det, mat_vec, sub_points, tighten, unit_on};
use crate::arrangement::Placement;
use crate::coverage::{Label, Partition};
use crate::kernel::{Curve, Param, key_of_unit};
use rug::Rational;
use std::sync::atomic::Ordering;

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
pub(crate) fn unit_of_keys<A: Arith>(a: f64, b: f64) -> [A; 2] {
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

/// The enclosures of the end points of the sub-arcs marked in `read` (`None` for the others)
/// from certified key (or s) enclosures `[a, b]` of the parameters: `at(param, guess)` gives
/// them. Per curve, the end of a sub-arc is the start of the next, so each position is
/// enclosed once.
fn edge_ends_with<A: Arith, P: Clone>(
    p: &Partition,
    read: &[bool],
    order: &[usize],
    mut at: impl FnMut(&Param, f64, Option<usize>, usize) -> P,
    arc_end: impl Fn(&P) -> (A, [A; 2]),
    piece_end: impl Fn(&P, &crate::kernel::Segment) -> [A; 2],
) -> Vec<Option<EdgeEnds<A>>> {
    let arr = &p.arrangement;
    let mut out: Vec<Option<EdgeEnds<A>>> = vec![None; arr.edges.len()];
    let two_pi = A::pi().scale(2.0);
    for &c in order {
        let curve = &arr.curves[c];
        let Some(&first) = curve.edges.first() else {
            continue;
        };
        let closed = arr.edges[first].from.is_none();
        if !curve.edges.iter().any(|&e| read[e]) {
            continue;
        }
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
        let edges = &curve.edges;
        let n = edges.len();
        let last = edges[n - 1];
        // Position k is the start of sub-arc k and the end of sub-arc k − 1 (an ellipse's
        // first position also ends its last sub-arc); it is enclosed once, if a sub-arc ending
        // there is read.
        let ellipse = matches!(curve.curve, Curve::Ellipse(_));
        let wanted = |k: usize| {
            (k < n && read[edges[k]])
                || (k > 0 && read[edges[k - 1]])
                || (ellipse && k == 0 && read[last])
        };
        let starts: Vec<Option<P>> = (0..n)
            .map(|k| {
                wanted(k).then(|| {
                    let ed = &arr.edges[edges[k]];
                    let [from, _] = arr.end_params(edges[k]);
                    let guess = if ellipse {
                        key_of_unit(ed.cos_sin[0])
                    } else {
                        ed.start
                    };
                    at(from.expect("a sub-arc with vertices"), guess, ed.from, c)
                })
            })
            .collect();
        match &curve.curve {
            Curve::Ellipse(_) => {
                let ends: Vec<Option<(A, [A; 2])>> =
                    starts.iter().map(|q| q.as_ref().map(&arc_end)).collect();
                for (k, &e) in edges.iter().enumerate() {
                    if !read[e] {
                        continue;
                    }
                    let end = |k: usize| ends[k].clone().expect("a read sub-arc's ends");
                    let (phi1, u1) = end(k);
                    let (mut phi2, u2) = end((k + 1) % n);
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
                let tail = wanted(n).then(|| {
                    let [_, to] = arr.end_params(last);
                    let ed = &arr.edges[last];
                    at(to.expect("a piece of Ω has ends"), ed.end, ed.to, c)
                });
                let ends: Vec<Option<[A; 2]>> = starts
                    .iter()
                    .chain([&tail])
                    .map(|q| q.as_ref().map(|q| piece_end(q, s)))
                    .collect();
                for (k, &e) in edges.iter().enumerate() {
                    if !read[e] {
                        continue;
                    }
                    let end = |k: usize| ends[k].clone().expect("a read sub-arc's ends");
                    out[e] = Some(EdgeEnds::Piece {
                        points: [end(k), end(k + 1)],
                    });
                }
            }
        }
    }
    out
}

/// The sub-arcs the areas and the gradient read: those with different labels on their two
/// sides, and those of an agent's own curve across which its quality may gain
/// (`gradient::sub_arc_gain`). The rest need no end points.
pub fn read_sub_arcs<A: Arith>(p: &Partition, q: &[A]) -> Vec<bool> {
    let arr = &p.arrangement;
    (0..arr.edges.len())
        .map(|e| {
            let [l, r] = p.sides[e];
            let ed = &arr.edges[e];
            // The gradient reads only curves with one owner (identical footprints: not certified).
            l != r
                || (ed.placement == Placement::Inside
                    && matches!(arr.curves[ed.curve].owners[..],
                        [i] if super::gradient::sub_arc_gain(p, q, i, e).hi() > 0.0))
        })
        .collect()
}

/// P + s·(Q − P) for s in `s`.
fn segment_point<A: Arith>(seg: &crate::kernel::Segment, s: &A) -> [A; 2] {
    let f = sub_points::<A>(seg.end(), seg.start());
    pair(|k| A::exact(seg.start()[k]).add(&s.mul(&f[k])))
}

/// An end point on the binary64 path: φ and u on an ellipse, an s interval on a segment.
#[derive(Clone)]
enum EndPoint<A> {
    Arc(A, [A; 2]),
    Piece(f64, f64),
}

/// φ and u over the key interval [a, b]. φ is increasing with dφ/dκ ∈ [1, 2]:
/// φ([a, b]) ⊆ φ(a) + [0, 2(b − a)].
fn arc_of_keys<A: Arith>(a: f64, b: f64) -> (A, [A; 2]) {
    let phi = angle_of_key::<A>(a);
    let phi = if a == b {
        phi
    } else {
        phi.add(&A::between(0.0, (2.0 * (b - a)).next_up()))
    };
    (phi, unit_of_keys(a, b))
}

/// φ ∈ (−π, π) of a point of the unit circle known only as a box `u` containing it:
/// tan(φ/2) = s/(1 + c) where the box's midpoint has c ≥ 0, cot(φ/2) = s/(1 − c) otherwise
/// (both denominators ≥ 1 there), the latter giving φ = ±π − 2 atan(cot(φ/2)) with the sign of
/// sin φ. `None` where that sign is not certified (φ within the box of ±π).
fn angle_of_unit<A: Arith>(u: &[A; 2]) -> Option<A> {
    let one = A::exact(1.0);
    let [c, s] = u;
    if c.lo() + c.hi() >= 0.0 {
        let den = one.add(c);
        return (den.lo() > 0.0).then(|| atan(&s.div(&den)).scale(2.0));
    }
    let den = one.sub(c);
    if den.lo() <= 0.0 {
        return None;
    }
    let half = atan(&s.div(&den)).scale(2.0);
    if s.lo() > 0.0 {
        Some(A::pi().sub(&half))
    } else if s.hi() < 0.0 {
        Some(A::pi().neg().sub(&half))
    } else {
        None
    }
}

/// A derived u is used when its box is at most this wide (as a tightened one is, a few ulps);
/// a wider one (a thin ellipse, a far centre) gives way to the sign test.
const DERIVED_WIDTH: f64 = 64.0 * f64::EPSILON;

/// The binary64 path, for the sub-arcs marked in `read` (`None` for the others): the kernel's
/// key enclosures tightened by [`tighten`]; at a vertex of exactly two ellipses only on the
/// first to reach it (the smaller; curves go by size), the other's u then derived from the
/// enclosed point by `vertices::unit_on` and its φ by
/// `angle_of_unit` (proofs/enclosures.md §3).
pub fn edge_ends<A: Arith>(
    p: &Partition,
    read: &[bool],
    counters: &ParamCounters,
) -> Vec<Option<EdgeEnds<A>>> {
    let arr = &p.arrangement;
    let mut by_size: Vec<(f64, usize)> = (arr.curves.iter().enumerate())
        .map(|(c, curve)| match &curve.curve {
            // |det M| = ab: small ellipses first.
            Curve::Ellipse(e) => (e.det().abs(), c),
            Curve::Segment(_) => (0.0, c),
        })
        .collect();
    by_size.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let order: Vec<usize> = by_size.into_iter().map(|(_, c)| c).collect();
    let two_ellipses = |v: usize| {
        let through = &arr.vertices[v].passages;
        through.len() == 2
            && through
                .iter()
                .all(|w| matches!(arr.curves[w.curve].curve, Curve::Ellipse(_)))
    };
    // Per vertex of two ellipses: the first one's centre and the enclosed point minus it.
    let mut found: Vec<Option<([f64; 2], [A; 2])>> = vec![None; arr.vertices.len()];
    edge_ends_with(
        p,
        read,
        &order,
        |param, guess, vertex, c| {
            let Curve::Ellipse(e) = &arr.curves[c].curve else {
                let (a, b) = tighten(param, guess, counters);
                return EndPoint::Piece(a, b);
            };
            let shared = vertex.filter(|&v| two_ellipses(v));
            if let Some((from, x)) = shared.and_then(|v| found[v].as_ref()) {
                let u = unit_on(e, *from, x);
                if u.iter().all(|x| x.width() <= DERIVED_WIDTH)
                    && let Some(phi) = angle_of_unit(&u)
                {
                    counters.derived.fetch_add(1, Ordering::Relaxed);
                    return EndPoint::Arc(phi, u);
                }
            }
            let (a, b) = tighten(param, guess, counters);
            let (phi, u) = arc_of_keys(a, b);
            if let Some(v) = shared
                && found[v].is_none()
            {
                found[v] = Some((e.center(), mat_vec(&e.matrix(), &u)));
            }
            EndPoint::Arc(phi, u)
        },
        |q| match q {
            EndPoint::Arc(phi, u) => (phi.clone(), u.clone()),
            EndPoint::Piece(..) => unreachable!("an ellipse's end point"),
        },
        |q, seg| match q {
            EndPoint::Piece(a, b) => segment_point(seg, &A::between(*a, *b)),
            EndPoint::Arc(..) => unreachable!("a segment's end point"),
        },
    )
}

/// The reference path: every parameter from the kernel's exact root isolation refined to
/// 2^−`bits` (t = tan(φ/2) on an ellipse), φ = 2 atan t and u = ((1 − t²), 2t)/(1 + t²) —
/// no key, no sign test, shared with the binary64 path only in the arc formulas.
pub fn edge_ends_exact<A: Arith + FromRationals>(
    p: &Partition,
    bits: u32,
) -> Vec<Option<EdgeEnds<A>>> {
    let curves: Vec<usize> = (0..p.arrangement.curves.len()).collect();
    edge_ends_with(
        p,
        &vec![true; p.arrangement.edges.len()],
        &curves,
        |param, _, _, _| param.exact_enclosure(bits),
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
    ends: &[Option<EdgeEnds<A>>],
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
            (Curve::Ellipse(el), Some(EdgeEnds::Arc { phi, u })) => {
                let du = [u[1][0].sub(&u[0][0]), u[1][1].sub(&u[0][1])];
                let chord = mat_vec(&el.matrix(), &du);
                let sweep = det::<A>(el).mul(&phi[1].sub(&phi[0]));
                [l, r].map(|label| {
                    let c = sub_points::<A>(el.center(), about(label));
                    cross(&c, &chord).add(&sweep).scale(0.5)
                })
            }
            (Curve::Segment(_), Some(EdgeEnds::Piece { points })) => {
                let o = about(l);
                let rel = |q: &[A; 2]| pair(|k| q[k].sub(&A::exact(o[k])));
                [
                    cross(&rel(&points[0]), &rel(&points[1])).scale(0.5),
                    A::exact(0.0),
                ]
            }
            _ => {
                unreachable!("sub-arc {e}: read, so its ends are enclosed and of its curve's kind")
            }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::certify::elementary::sin_cos;
    use crate::certify::{Ball, Big};

    /// (cos φ, sin φ) of an exact φ as balls: binary64 bounds of 256-bit enclosures.
    fn unit_at(phi: f64) -> [Ball; 2] {
        let (s, c) = sin_cos(&Big::<256>::exact(phi));
        [c, s].map(|x| Ball::between(x.lo(), x.hi()))
    }

    #[test]
    fn angle_of_unit_contains_the_angle_in_every_chart() {
        let pi = std::f64::consts::PI;
        let mut phis: Vec<f64> = (-63..=63).map(|k| k as f64 * pi / 64.0).collect();
        // Near the chart boundaries (c = 0) and near ±π, where the sign of sin decides.
        phis.extend([
            0.5 * pi,
            -0.5 * pi,
            pi - 1e-9,
            -pi + 1e-9,
            pi - 1e-3,
            -pi + 1e-3,
        ]);
        for phi in phis {
            let got = angle_of_unit(&unit_at(phi)).expect("sin φ is certified away from ±π");
            assert!(got.lo() <= phi && phi <= got.hi(), "{phi}: {got:?}");
            assert!(got.width() < 1e-14, "{phi}: {got:?}");
        }
    }

    #[test]
    fn angle_of_unit_declines_at_plus_minus_pi() {
        // sin π is not certified positive or negative by a box around (−1, 0).
        let u = [
            Ball::between(-1.0, (-1.0f64).next_up()),
            Ball::between(-1e-300, 1e-300),
        ];
        assert!(angle_of_unit(&u).is_none());
    }
}
