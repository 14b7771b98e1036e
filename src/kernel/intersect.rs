//! Ellipse–ellipse and ellipse–segment intersection: the floating-point filter first, the exact
//! path when the filter cannot certify its answer (proofs/intersection.md).

use super::algebraic::{RealAlg, isolate_real_roots};
use super::curve::{Curve, Ellipse, Segment, normalising_exponent, scale_exact};
use super::exact;
use super::fe::{Ab, Fe, ab_range, down, up};
use super::param::{ExactParam, PairSource, Param, key_of_t, key_to_param};
use super::polys::{self, ellipse_on_line, implicit, line_on_ellipse, quartic};
use super::quartic::certified_real_roots;
use super::ring::Ring;
use rug::Rational;
use std::cmp::Ordering;

/// One common point of two curves.
#[derive(Debug, Clone)]
pub struct IntersectionPoint {
    /// Its parameter on the first curve.
    pub on_first: Param,
    /// Its parameter on the second curve.
    pub on_second: Param,
    /// Its coordinates (f64 approximation).
    pub point: [f64; 2],
    /// A bound on the Euclidean distance from `point` to the exact point.
    pub point_error: f64,
    /// Intersection multiplicity: 1 a transversal crossing, 2 a tangency, 3 or 4 higher-order
    /// contact (odd: the curves cross; even: they touch).
    pub multiplicity: u8,
}

impl SegmentIntersection {
    /// The common points at an end point of the segment (a vertex of Ω on the ellipse), decided
    /// exactly: the filter never certifies a parameter touching 0 or 1, so an end point is the
    /// exact rational s = 0 or s = 1.
    pub fn through_end_points(&self) -> impl Iterator<Item = &IntersectionPoint> {
        self.points
            .iter()
            .filter(|p| matches!(p.on_second.enclosure(), (0.0, 0.0) | (1.0, 1.0)))
    }

    /// The points where the ellipse is tangent to the segment's line (multiplicity 2).
    pub fn tangencies(&self) -> impl Iterator<Item = &IntersectionPoint> {
        self.points.iter().filter(|p| p.multiplicity == 2)
    }
}

/// How two ellipses meet, decided exactly.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EllipseRelation {
    /// The same curve (possibly with different parametrisations).
    Identical,
    /// No common point, each outside the other.
    Disjoint,
    /// No common point, the first strictly inside the second.
    FirstInsideSecond,
    /// No common point, the second strictly inside the first.
    SecondInsideFirst,
    /// Only tangent contacts, each outside the other.
    ExternallyTangent,
    /// Only tangent contacts, one inside the other.
    InternallyTangent {
        /// Whether the first lies inside the second.
        first_inside: bool,
    },
    /// At least one crossing.
    Crossing {
        /// Points of odd multiplicity.
        crossings: usize,
        /// Points of even multiplicity.
        tangencies: usize,
    },
}

/// The intersection of two ellipses: their relation and common points, in increasing order of
/// their parameter on the first ellipse.
#[derive(Debug, Clone)]
pub struct EllipseIntersection {
    /// The relation.
    pub relation: EllipseRelation,
    /// The common points (empty for `Identical`).
    pub points: Vec<IntersectionPoint>,
    /// Whether the floating-point filter decided (false: the exact path did).
    pub filtered: bool,
}

/// The common points of an ellipse (first) and a segment (second), in increasing order of the
/// segment parameter; end points of the segment included.
#[derive(Debug, Clone)]
pub struct SegmentIntersection {
    /// The common points (multiplicity 1 crossing, 2 tangency).
    pub points: Vec<IntersectionPoint>,
    /// Whether the floating-point filter decided.
    pub filtered: bool,
}

const U: f64 = 1.0 / 9_007_199_254_740_992.0;
const SLACK: f64 = 1.0 / 1_099_511_627_776.0;

/// A certified key interval of the point `p` (coordinates with error bounds) on ellipse `e`, from
/// the angle of Y = N(p − c); `None` if it touches the cut at κ = ±2 or the angle is not certain.
fn key_from_point(e: &Ellipse, p: &[Fe; 2]) -> Option<(f64, f64, f64)> {
    let m = e.matrix();
    let c = e.center().map(Fe::exact);
    let n = [[m[1][1], -m[0][1]], [-m[1][0], m[0][0]]].map(|r| r.map(Fe::exact));
    let d = [p[0].sub(&c[0]), p[1].sub(&c[1])];
    let y = [
        n[0][0].mul(&d[0]).add(&n[0][1].mul(&d[1])),
        n[1][0].mul(&d[0]).add(&n[1][1].mul(&d[1])),
    ];
    let norm = (y[0].v * y[0].v + y[1].v * y[1].v).sqrt();
    let dy = (y[0].e + y[1].e) * (1.0 + SLACK);
    if !(dy < 0.5 * norm) {
        return None;
    }
    // |angle(Y_exact) − angle(Ŷ)| ≤ asin(dy/|Ŷ|) ≤ (π/2)·dy/|Ŷ|; |dκ/dφ| ≤ 1.
    let dphi = std::f64::consts::FRAC_PI_2 * dy / norm * (1.0 + SLACK);
    let (u, v) = (y[0].v / norm, y[1].v / norm);
    let key = if u >= 0.0 {
        v / (1.0 + u)
    } else {
        v.signum() * 2.0 - v / (1.0 - u)
    };
    let rad = dphi + 16.0 * U;
    interval_inside_cut(key, rad)
}

/// `(lo, hi, key)` rounded outward, if strictly inside (−2, 2).
fn interval_inside_cut(key: f64, rad: f64) -> Option<(f64, f64, f64)> {
    let (lo, hi) = ((key - rad).next_down(), (key + rad).next_up());
    (lo > -2.0 && hi < 2.0 && rad.is_finite()).then_some((lo, hi, key))
}

/// The point of ellipse `e` at t ∈ [t − rad, t + rad], with certified error bounds.
fn ellipse_point_fe(e: &Ellipse, t: f64, rad: f64) -> Option<[Fe; 2]> {
    let one = Fe::exact(1.0);
    let tf = Fe::with_error(t, rad);
    // Chart t for |t| ≤ 1, chart s = 1/t beyond: cos φ = ±(1 − w²)/(1 + w²), sin φ = 2w/(1 + w²).
    let (w, sign) = if t.abs() <= 1.0 {
        (tf, 1.0)
    } else {
        (one.div(&tf)?, -1.0)
    };
    let w2 = w.square();
    let den = one.add(&w2);
    let cos = Fe::exact(sign).mul(&one.sub(&w2)).div(&den)?;
    let sin = w.double().div(&den)?;
    let m = e.matrix().map(|r| r.map(Fe::exact));
    let c = e.center().map(Fe::exact);
    Some([
        c[0].add(&m[0][0].mul(&cos)).add(&m[0][1].mul(&sin)),
        c[1].add(&m[1][0].mul(&cos)).add(&m[1][1].mul(&sin)),
    ])
}

/// Key interval on an ellipse of the t-interval [t − rad, t + rad]: κ is 1-Lipschitz, and
/// 1/(|t| − rad)²-Lipschitz away from [−1, 1].
fn key_from_t(t: f64, rad: f64) -> Option<(f64, f64, f64)> {
    let far = t.abs() - rad;
    let lip = if far > 1.0 { 1.0 / (far * far) } else { 1.0 };
    interval_inside_cut(key_of_t(t), rad * lip * (1.0 + SLACK) + 4.0 * U)
}

fn disjoint_sorted(keys: &[(f64, f64, f64)]) -> bool {
    keys.windows(2).all(|w| w[0].1 < w[1].0)
}

fn fe_point(p: &[Fe; 2]) -> ([f64; 2], f64) {
    ([p[0].v, p[1].v], (p[0].e + p[1].e) * (1.0 + SLACK))
}

/// Certified bounds on the distance between the centres. Far from underflow and overflow each
/// of the five operations errs by a factor within 1 ± u, so 2⁻⁵⁰ of relative slack covers them;
/// elsewhere every operation is rounded outward.
fn centre_distance(a: &Ellipse, b: &Ellipse) -> (f64, f64) {
    let (ca, cb) = (a.center(), b.center());
    let d = [(ca[0] - cb[0]).abs(), (ca[1] - cb[1]).abs()];
    let plain = |v: f64| v == 0.0 || (1e-150..=1e150).contains(&v);
    if plain(d[0]) && plain(d[1]) {
        let dist = (d[0] * d[0] + d[1] * d[1]).sqrt();
        const SLACK: f64 = 1.0 / 1_125_899_906_842_624.0; // 2^-50
        return (dist * (1.0 - SLACK), dist * (1.0 + SLACK));
    }
    let (mut lo2, mut hi2) = (0.0, 0.0);
    for v in d {
        let (lo, hi) = (down(v).max(0.0), up(v));
        lo2 = down(lo2 + down(lo * lo)).max(0.0);
        hi2 = up(hi2 + up(hi * hi));
    }
    (down(lo2.sqrt()).max(0.0), up(hi2.sqrt()))
}

/// Disjoint or nested by bounding and inscribed discs alone, when the discs decide it.
fn disc_relation(a: &Ellipse, b: &Ellipse) -> Option<EllipseRelation> {
    let ((amin, amax), (bmin, bmax)) = (a.radii(), b.radii());
    let (lo, hi) = centre_distance(a, b);
    if lo > up(amax + bmax) {
        Some(EllipseRelation::Disjoint)
    } else if up(hi + amax) < bmin {
        Some(EllipseRelation::FirstInsideSecond)
    } else if up(hi + bmax) < amin {
        Some(EllipseRelation::SecondInsideFirst)
    } else {
        None
    }
}

/// A bound on the operations along any path of `quartic`'s formulas (8, counted in
/// proofs/intersection.md), with margin.
pub(crate) const QUARTIC_DEPTH: u32 = 12;
/// The same for a sample point followed by an implicit or line form (at most 11).
pub(crate) const SIDE_DEPTH: u32 = 16;
/// The same for a sample point alone (at most 5).
pub(crate) const SAMPLE_DEPTH: u32 = 8;

/// Whether all of an ellipse's entries suit the [`Ab`] bounds.
#[inline]
fn in_ab_range(e: &Ellipse) -> bool {
    curve_in_ab_range(&Curve::Ellipse(*e))
}

/// Whether all of a curve's coordinates suit the [`Ab`] bounds.
#[inline]
fn curve_in_ab_range(c: &Curve) -> bool {
    c.coordinates().iter().all(|&x| ab_range(x))
}

/// The curves scaled by the common power of two 2^k that brings their largest coordinate into
/// [1, 2), when that is exact for every coordinate: relations, parameters and sides are
/// unchanged, and points scale back by 2^−k (proofs/intersection.md, "Scaling"). Used when some
/// coordinate does not suit [`Ab`].
fn normalised<const N: usize>(curves: [Curve; N]) -> Option<(i32, [Curve; N])> {
    let k = normalising_exponent(curves.iter().flat_map(|c| c.coordinates()))?;
    let mut out = curves;
    for c in out.iter_mut() {
        *c = c.scaled(k)?;
    }
    Some((k, out))
}

/// A point and its error bound computed on curves scaled by 2^k, scaled back: exact but for
/// underflow, which errs by less than the smallest subnormal.
fn unscaled((p, e): ([f64; 2], f64), k: i32) -> ([f64; 2], f64) {
    if k == 0 {
        return (p, e);
    }
    (
        p.map(|v| libm::scalbn(v, -k)),
        libm::scalbn(e, -k).next_up() + f64::from_bits(1),
    )
}

/// The filter for two ellipses; `None` hands over to the exact path.
pub(crate) fn filter_ellipses(a: &Ellipse, b: &Ellipse) -> Option<EllipseIntersection> {
    let source = [Curve::Ellipse(*a), Curve::Ellipse(*b)];
    let ab = in_ab_range(a) && in_ab_range(b);
    // Scaled only when the plain attempt fails on coordinates outside the Ab range.
    filter_pair(a, b, source, 0, ab).or_else(|| match normalised(source).filter(|_| !ab) {
        Some((k, [Curve::Ellipse(sa), Curve::Ellipse(sb)])) => {
            filter_pair(&sa, &sb, source, k, in_ab_range(&sa) && in_ab_range(&sb))
        }
        _ => None,
    })
}

/// The filter on two ellipses scaled by 2^k from `source`; `ab` when their coordinates suit
/// [`Ab`].
fn filter_pair(
    a: &Ellipse,
    b: &Ellipse,
    source: [Curve; 2],
    k: i32,
    ab: bool,
) -> Option<EllipseIntersection> {
    if let Some(relation) = disc_relation(a, b) {
        return Some(EllipseIntersection {
            relation,
            points: Vec::new(),
            filtered: true,
        });
    }
    let coeffs = if ab {
        // Every path in the quartic's formulas has at most 8 operations.
        quartic::<Ab>(a, b).map(|c| c.to_fe(QUARTIC_DEPTH))
    } else {
        quartic::<Fe>(a, b)
    };
    let roots = certified_real_roots(&coeffs)?;
    let [ca, cb] = source;
    let roots = roots.as_slice();
    // Roots come increasing in t, hence in key on A; the keys on B must be isolating too.
    let mut keys_a = [(0.0, 0.0, 0.0); 4];
    let mut keys_b = keys_a;
    let mut pts = [([0.0; 2], 0.0); 4];
    for (i, r) in roots.iter().enumerate() {
        keys_a[i] = key_from_t(r.t, r.rad)?;
        let p = ellipse_point_fe(a, r.t, r.rad)?;
        keys_b[i] = key_from_point(b, &p)?;
        pts[i] = unscaled(fe_point(&p), k);
    }
    let n = roots.len();
    let mut sorted_b = keys_b;
    sorted_b[..n].sort_unstable_by(|x, y| x.2.total_cmp(&y.2));
    if !disjoint_sorted(&keys_a[..n]) || !disjoint_sorted(&sorted_b[..n]) {
        return None;
    }
    let points = (0..n)
        .map(|i| {
            let (ka, kb, (point, point_error)) = (keys_a[i], keys_b[i], pts[i]);
            IntersectionPoint {
                on_first: Param::filtered(ka.0, ka.1, ka.2, PairSource { on: ca, other: cb }),
                on_second: Param::filtered(kb.0, kb.1, kb.2, PairSource { on: cb, other: ca }),
                point,
                point_error,
                multiplicity: 1,
            }
        })
        .collect::<Vec<_>>();
    let relation = if points.is_empty() {
        // P_AB(0) = G_B(c_A + M_A e₁): the sign of the constant coefficient places A.
        let a_in_b = coeffs[0].sign()?;
        // G_A(c_B + M_B e₁) places B; the point's rounding is carried in its Fe bound.
        let (cb, mb) = (b.center(), b.matrix());
        let pb = [0, 1].map(|r| Fe::exact(cb[r]).add(&Fe::exact(mb[r][0])));
        let b_in_a = if a_in_b < 0 {
            1
        } else {
            implicit::<Fe>(a, &pb).sign()?
        };
        containment_relation(a_in_b, b_in_a, false)
    } else {
        EllipseRelation::Crossing {
            crossings: points.len(),
            tangencies: 0,
        }
    };
    Some(EllipseIntersection {
        relation,
        points,
        filtered: true,
    })
}

/// The relation of two ellipses from their common points (in multiplicity) and, when none is a
/// crossing, the signs of a point of each in the other (`sides`; negative: inside).
pub(crate) fn relation_of(
    points: &[IntersectionPoint],
    sides: impl FnOnce() -> (i8, i8),
) -> EllipseRelation {
    let crossings = points.iter().filter(|p| p.multiplicity % 2 == 1).count();
    let tangencies = points.len() - crossings;
    if crossings > 0 {
        EllipseRelation::Crossing {
            crossings,
            tangencies,
        }
    } else {
        let (a_in_b, b_in_a) = sides();
        containment_relation(a_in_b, b_in_a, tangencies > 0)
    }
}

/// The relation from the signs of each curve's sample point in the other (negative: inside).
fn containment_relation(a_in_b: i8, b_in_a: i8, touching: bool) -> EllipseRelation {
    match (a_in_b < 0, b_in_a < 0, touching) {
        (true, _, false) => EllipseRelation::FirstInsideSecond,
        (_, true, false) => EllipseRelation::SecondInsideFirst,
        (false, false, false) => EllipseRelation::Disjoint,
        (true, _, true) => EllipseRelation::InternallyTangent { first_inside: true },
        (_, true, true) => EllipseRelation::InternallyTangent {
            first_inside: false,
        },
        (false, false, true) => EllipseRelation::ExternallyTangent,
    }
}

/// Real roots with multiplicities of an exact pair polynomial with `full` coefficients
/// (5 or 3 for an ellipse's parameter, where a degree drop is a root at t = ∞).
fn exact_roots(full: Vec<Rational>, on_ellipse: bool) -> Vec<(ExactParam, u8)> {
    let nominal = full.len() - 1;
    let p = exact::trim(full);
    let mut out = Vec::new();
    let deg = exact::degree(&p).unwrap_or(0);
    if deg > 0 {
        for (f, k) in exact::squarefree_decomposition(&p) {
            for mut r in isolate_real_roots(&f) {
                r.refine_bits(60);
                out.push((ExactParam::Finite(r), k as u8));
            }
        }
    }
    out.sort_by(|x, y| x.0.cmp(&y.0));
    if on_ellipse && deg < nominal {
        out.push((ExactParam::Infinity, (nominal - deg) as u8));
    }
    out
}

/// A box `centre ± radius` (per coordinate) around the point of `curve` at parameter `x`.
struct PointBox {
    center: [Rational; 2],
    radius: [Rational; 2],
}

fn point_box(curve: &Curve, x: &ExactParam) -> PointBox {
    let q = |v: f64| Rational::from_f64(v).expect("finite");
    match (curve, x) {
        (Curve::Ellipse(e), ExactParam::Infinity) => {
            let (c, m) = (e.center(), e.matrix());
            PointBox {
                center: [q(c[0]) - q(m[0][0]), q(c[1]) - q(m[1][0])],
                radius: [Rational::new(), Rational::new()],
            }
        }
        (Curve::Ellipse(e), ExactParam::Finite(r)) => {
            let t = r.midpoint();
            let t2 = Rational::from(t.square_ref());
            let den = Rational::from(&t2 + 1u32);
            let cos = (Rational::from(1) - &t2) / &den;
            let sin = Rational::from(&t * 2u32) / &den;
            let (c, m) = (e.center(), e.matrix());
            let width = Rational::from(r.hi() - r.lo());
            let row = |k: usize| {
                let centre = q(c[k]) + q(m[k][0]) * cos.clone() + q(m[k][1]) * sin.clone();
                let lip = q(m[k][0].abs()) + q(m[k][1].abs());
                (centre, lip * width.clone())
            };
            let ((cx, rx), (cy, ry)) = (row(0), row(1));
            PointBox {
                center: [cx, cy],
                radius: [rx, ry],
            }
        }
        (Curve::Segment(s), ExactParam::Finite(r)) => {
            let sm = r.midpoint();
            let half = Rational::from(r.hi() - r.lo()) / 2u32;
            let (p, e) = (s.start(), s.end());
            let row = |k: usize| {
                let f = q(e[k]) - q(p[k]);
                (
                    q(p[k]) + f.clone() * sm.clone(),
                    Rational::from(f.abs_ref()) * half.clone(),
                )
            };
            let ((cx, rx), (cy, ry)) = (row(0), row(1));
            PointBox {
                center: [cx, cy],
                radius: [rx, ry],
            }
        }
        (Curve::Segment(_), ExactParam::Infinity) => {
            unreachable!("segments have no point at infinity")
        }
    }
}

fn boxes_meet(a: &PointBox, b: &PointBox) -> bool {
    (0..2).all(|k| {
        let gap = Rational::from(&a.center[k] - &b.center[k]).abs();
        gap <= Rational::from(&a.radius[k] + &b.radius[k])
    })
}

fn refine(x: &mut ExactParam, bits: u32) {
    if let ExactParam::Finite(r) = x {
        r.refine_bits(bits);
    }
}

/// For each point on the left curve, the index of the same point among the right curve's:
/// boxes are refined until each left box meets exactly one right box, and no right box meets two.
fn match_points(
    lc: &Curve,
    left: &mut [(ExactParam, u8)],
    rc: &Curve,
    right: &mut [(ExactParam, u8)],
) -> Vec<usize> {
    // Terminates: both lists name the same points, and distinct points are a positive distance
    // apart, so shrinking every interval eventually separates their boxes. The precision doubles
    // each round, so points 2^−b apart take about log₂ b rounds.
    let mut bits: u32 = 60;
    loop {
        let lb: Vec<_> = left.iter().map(|x| point_box(lc, &x.0)).collect();
        let rb: Vec<_> = right.iter().map(|x| point_box(rc, &x.0)).collect();
        let hits: Vec<Vec<usize>> = lb
            .iter()
            .map(|l| (0..rb.len()).filter(|&j| boxes_meet(l, &rb[j])).collect())
            .collect();
        let unique = hits.iter().all(|h| h.len() == 1);
        let mut used = vec![0u8; right.len()];
        hits.iter()
            .filter(|h| h.len() == 1)
            .for_each(|h| used[h[0]] += 1);
        if unique && used.iter().all(|&u| u <= 1) {
            return hits.into_iter().map(|h| h[0]).collect();
        }
        bits = bits.saturating_mul(2);
        left.iter_mut().for_each(|x| refine(&mut x.0, bits));
        right.iter_mut().for_each(|x| refine(&mut x.0, bits));
    }
}

fn exact_point(curve: &Curve, x: &ExactParam) -> ([f64; 2], f64) {
    let b = point_box(curve, x);
    let c = [b.center[0].to_f64(), b.center[1].to_f64()];
    let err = |k: usize| {
        let off = (&b.center[k] - Rational::from_f64(c[k]).expect("finite")).abs();
        (b.radius[k].clone() + off).to_f64()
    };
    (c, err(0).hypot(err(1)) * (1.0 + SLACK) + f64::MIN_POSITIVE)
}

/// A rational parameter of `on` that is not a root of its pair polynomial with `other`, and the
/// sign of that polynomial there (negative: inside `other` when it is an ellipse).
fn exact_sample_sign(on: &Curve, other: &Curve) -> i8 {
    let poly = polys::pair_poly::<Rational>(on, other);
    let full = poly.as_slice();
    let candidates = [0i32, 1, -1, 2, -2, 3, -3, 5, -5, 7];
    for &k in &candidates {
        let s = exact::sign_at(full, &Rational::from(k));
        if s != 0 {
            return s;
        }
    }
    unreachable!("a non-zero polynomial of degree ≤ 4 has at most 4 roots")
}

/// The exact path for two ellipses.
pub(crate) fn exact_ellipses(a: &Ellipse, b: &Ellipse) -> EllipseIntersection {
    let (ca, cb) = (Curve::Ellipse(*a), Curve::Ellipse(*b));
    let pab = quartic::<Rational>(a, b).to_vec();
    if exact::trim(pab.clone()).is_empty() {
        return EllipseIntersection {
            relation: EllipseRelation::Identical,
            points: Vec::new(),
            filtered: false,
        };
    }
    let mut ra = exact_roots(pab, true);
    let mut rb = exact_roots(quartic::<Rational>(b, a).to_vec(), true);
    let matched = match_points(&ca, &mut ra, &cb, &mut rb);
    let points: Vec<IntersectionPoint> = ra
        .iter()
        .zip(&matched)
        .map(|((xa, mult), &j)| {
            let (point, point_error) = exact_point(&ca, xa);
            IntersectionPoint {
                on_first: Param::from_exact(xa.clone(), true),
                on_second: Param::from_exact(rb[j].0.clone(), true),
                point,
                point_error,
                multiplicity: *mult,
            }
        })
        .collect();
    let relation = relation_of(&points, || {
        (exact_sample_sign(&ca, &cb), exact_sample_sign(&cb, &ca))
    });
    EllipseIntersection {
        relation,
        points,
        filtered: false,
    }
}

/// The filter for an ellipse and a segment.
pub(crate) fn filter_segment(e: &Ellipse, s: &Segment) -> Option<SegmentIntersection> {
    let source = [Curve::Ellipse(*e), Curve::Segment(*s)];
    // Scaled only when the plain attempt fails on coordinates outside the Ab range.
    let in_range = || source.iter().all(curve_in_ab_range);
    filter_on_segment(e, s, source, 0).or_else(|| match normalised(source) {
        Some((k, [Curve::Ellipse(se), Curve::Segment(ss)])) if !in_range() => {
            filter_on_segment(&se, &ss, source, k)
        }
        _ => None,
    })
}

/// The filter on an ellipse and a segment scaled by 2^k from `source`.
fn filter_on_segment(
    e: &Ellipse,
    s: &Segment,
    source: [Curve; 2],
    k: i32,
) -> Option<SegmentIntersection> {
    let [r0, r1, r2] = ellipse_on_line::<Fe>(s, e);
    let disc = r1.square().sub(&Fe::exact(4.0).mul(&r0).mul(&r2));
    match disc.sign()? {
        -1 => {
            return Some(SegmentIntersection {
                points: Vec::new(),
                filtered: true,
            });
        }
        0 => return None,
        _ => {}
    }
    let sq = disc.sqrt()?;
    // Stable roots: q = −(r1 + sign(r1)·√disc)/2, s = q/r2 and r0/q.
    let q = if r1.v >= 0.0 {
        r1.add(&sq)
    } else {
        r1.sub(&sq)
    }
    .mul(&Fe::exact(-0.5));
    let roots = [q.div(&r2)?, r0.div(&q)?];
    let [ce, cs] = source;
    let mut out = Vec::new();
    for root in roots {
        let (lo, hi) = ((root.v - root.e).next_down(), (root.v + root.e).next_up());
        if hi < 0.0 || lo > 1.0 {
            continue;
        }
        if !(lo > 0.0 && hi < 1.0) {
            return None;
        }
        let a = s.start().map(Fe::exact);
        let f = [0, 1].map(|k| Fe::exact(s.end()[k]).sub(&a[k]));
        let p = [a[0].add(&f[0].mul(&root)), a[1].add(&f[1].mul(&root))];
        let ke = key_from_point(e, &p)?;
        let (point, point_error) = unscaled(fe_point(&p), k);
        out.push((
            (lo, hi, root.v),
            IntersectionPoint {
                on_first: Param::filtered(ke.0, ke.1, ke.2, PairSource { on: ce, other: cs }),
                on_second: Param::filtered(lo, hi, root.v, PairSource { on: cs, other: ce }),
                point,
                point_error,
                multiplicity: 1,
            },
        ));
    }
    out.sort_by(|x, y| x.0.2.total_cmp(&y.0.2));
    let seg_keys: Vec<_> = out.iter().map(|x| x.0).collect();
    let mut ell_keys: Vec<_> = out.iter().map(|x| x.1.on_first.enclosure()).collect();
    ell_keys.sort_by(|x, y| x.0.total_cmp(&y.0));
    if !disjoint_sorted(&seg_keys) || !ell_keys.windows(2).all(|w| w[0].1 < w[1].0) {
        return None;
    }
    Some(SegmentIntersection {
        points: out.into_iter().map(|x| x.1).collect(),
        filtered: true,
    })
}

/// The exact path for an ellipse and a segment.
pub(crate) fn exact_segment(e: &Ellipse, s: &Segment) -> SegmentIntersection {
    let (ce, cs) = (Curve::Ellipse(*e), Curve::Segment(*s));
    let zero = RealAlg::rational(Rational::new());
    let one = RealAlg::rational(Rational::from(1));
    let mut on_seg: Vec<(ExactParam, u8)> =
        exact_roots(ellipse_on_line::<Rational>(s, e).to_vec(), false)
            .into_iter()
            .filter(|(x, _)| match x {
                ExactParam::Finite(r) => {
                    r.cmp(&zero) != Ordering::Less && r.cmp(&one) != Ordering::Greater
                }
                ExactParam::Infinity => false,
            })
            .collect();
    let mut on_ell = exact_roots(line_on_ellipse::<Rational>(e, s).to_vec(), true);
    let matched = match_points(&cs, &mut on_seg, &ce, &mut on_ell);
    let points = on_seg
        .iter()
        .zip(&matched)
        .map(|((xs, mult), &j)| {
            let (point, point_error) = exact_point(&cs, xs);
            IntersectionPoint {
                on_first: Param::from_exact(on_ell[j].0.clone(), true),
                on_second: Param::from_exact(xs.clone(), false),
                point,
                point_error,
                multiplicity: *mult,
            }
        })
        .collect();
    SegmentIntersection {
        points,
        filtered: false,
    }
}

/// Where a sample parameter of a curve lies.
#[derive(Debug, Clone)]
pub enum Sample {
    /// An exact key (κ on an ellipse, s on a segment).
    Key(f64),
    /// An exact rational parameter (t on an ellipse, s on a segment).
    Exact(Rational),
    /// t = ∞ on an ellipse.
    Infinity,
}

/// Where a point lies relative to a curve: for an ellipse its interior, for a segment the open
/// half-plane to its left.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// Strictly inside (or left of the segment's line).
    Inside,
    /// On the curve (or the segment's line).
    On,
    /// Strictly outside (or right).
    Outside,
}

pub(crate) fn side_from_sign(of: &Curve, s: i8) -> Side {
    let inside_sign = if matches!(of, Curve::Ellipse(_)) {
        -1
    } else {
        1
    };
    match s {
        0 => Side::On,
        x if x == inside_sign => Side::Inside,
        _ => Side::Outside,
    }
}

/// A sample point in homogeneous coordinates, in the cheaper [`Ab`] arithmetic when its inputs
/// allow, else in [`Fe`], computed on its curve scaled by 2^`scale` (see [`normalised`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct FilterPoint {
    at: PointIn,
    scale: i32,
}

#[derive(Debug, Clone, Copy)]
enum PointIn {
    Ab([Ab; 2], Ab),
    Fe([Fe; 2], Fe),
}

pub(crate) fn sample_in<R: Ring>(on: &Curve, at: &Sample) -> Option<([R; 2], R)> {
    Some(match (on, at) {
        (_, Sample::Exact(_)) | (Curve::Segment(_), Sample::Infinity) => return None,
        (Curve::Ellipse(e), Sample::Infinity) => {
            polys::ellipse_point_h(e, &R::from_f64(0.0), false)
        }
        (Curve::Ellipse(e), Sample::Key(k)) if k.abs() <= 1.0 => {
            polys::ellipse_point_h(e, &R::from_f64(*k), true)
        }
        (Curve::Ellipse(e), Sample::Key(k)) => {
            let s = if *k > 0.0 { 2.0 - k } else { -2.0 - k };
            polys::ellipse_point_h(e, &R::from_f64(s), false)
        }
        (Curve::Segment(seg), Sample::Key(s)) => {
            let (p, q) = (seg.start().map(R::from_f64), seg.end().map(R::from_f64));
            let s = R::from_f64(*s);
            (
                [0, 1].map(|k| p[k].add(&q[k].sub(&p[k]).mul(&s))),
                R::from_f64(1.0),
            )
        }
    })
}

/// The point of `on` at sample `at`, when the filter can use it. A curve whose coordinates do not
/// suit [`Ab`] is first scaled to unit size when that is exact: a side does not change when both
/// curves are scaled by the same power of two.
pub(crate) fn sample_fe(on: &Curve, at: &Sample) -> Option<FilterPoint> {
    let key_ok = match at {
        Sample::Key(k) => ab_range(*k) && ab_range(if k.abs() > 1.0 { 2.0 - k.abs() } else { *k }),
        _ => true,
    };
    let in_range = curve_in_ab_range(on);
    let (scale, on) = if in_range {
        (0, *on)
    } else {
        normalised([*on]).map_or((0, *on), |(k, [scaled])| (k, scaled))
    };
    let at = if key_ok && (in_range || curve_in_ab_range(&on)) {
        let (x, w) = sample_in::<Ab>(&on, at)?;
        PointIn::Ab(x, w)
    } else {
        let (x, w) = sample_in::<Fe>(&on, at)?;
        PointIn::Fe(x, w)
    };
    Some(FilterPoint { at, scale })
}

/// The side of `of` at a prepared sample point, by the filter: the implicit (or line) form of
/// `of` in homogeneous coordinates has the sign of the pair polynomial there, at a fraction of
/// its cost.
pub(crate) fn side_filter(point: &FilterPoint, of: &Curve) -> Option<Side> {
    fn form<R: Ring>(x: &[R; 2], w: &R, of: &Curve) -> R {
        match of {
            Curve::Ellipse(e) => polys::implicit_h(e, x, w),
            Curve::Segment(s) => polys::line_h(s, x, w),
        }
    }
    let scaled;
    let of = if point.scale == 0 {
        of
    } else {
        scaled = of.scaled(point.scale)?;
        &scaled
    };
    let value = match &point.at {
        PointIn::Ab(x, w) if curve_in_ab_range(of) => form(x, w, of).to_fe(SIDE_DEPTH),
        // The point alone has at most 5 operations on any path.
        PointIn::Ab(x, w) => form(
            &x.map(|c| c.to_fe(SAMPLE_DEPTH)),
            &w.to_fe(SAMPLE_DEPTH),
            of,
        ),
        PointIn::Fe(x, w) => form(x, w, of),
    };
    value.sign().map(|s| side_from_sign(of, s))
}

/// Sign of the pair polynomial of `(on, of)` at `at`, exactly.
pub(crate) fn side_exact(on: &Curve, at: &Sample, of: &Curve) -> Side {
    let poly = polys::pair_poly::<Rational>(on, of);
    let coeffs = poly.as_slice();
    let s = match at {
        Sample::Infinity => coeffs.last().expect("non-empty").cmp0() as i8,
        Sample::Exact(x) => exact::sign_at(coeffs, x),
        Sample::Key(k) => {
            let x = if matches!(on, Curve::Ellipse(_)) {
                key_to_param(*k)
            } else {
                Rational::from_f64(*k).expect("finite")
            };
            exact::sign_at(coeffs, &x)
        }
    };
    side_from_sign(of, s)
}

/// Sign of G or L at a point, by the filter (on the point and curve scaled together to unit
/// size when that is exact).
pub(crate) fn point_side_filter(p: [f64; 2], of: &Curve) -> Option<Side> {
    let sign = |p: [f64; 2], of: &Curve| {
        let q = p.map(Fe::exact);
        match of {
            Curve::Ellipse(e) => implicit::<Fe>(e, &q),
            Curve::Segment(s) => polys::line::<Fe>(s, &q),
        }
        .sign()
    };
    let in_range = || curve_in_ab_range(of) && p.iter().all(|&v| ab_range(v));
    sign(p, of)
        .or_else(|| {
            let k = normalising_exponent(of.coordinates().into_iter().chain(p))?;
            let (p, of) = (scale_exact(p, k)?, of.scaled(k)?);
            (!in_range()).then(|| sign(p, &of)).flatten()
        })
        .map(|s| side_from_sign(of, s))
}

/// Sign of G or L at a point, exactly.
pub(crate) fn point_side_exact(p: [f64; 2], of: &Curve) -> Side {
    let q = p.map(Rational::from_f64).map(|x| x.expect("finite point"));
    let v = match of {
        Curve::Ellipse(e) => implicit::<Rational>(e, &q),
        Curve::Segment(s) => polys::line::<Rational>(s, &q),
    };
    side_from_sign(of, v.cmp0() as i8)
}
