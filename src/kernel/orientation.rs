//! The exact predicates behind the orientation of boundary loops: where an ellipse's tangent is
//! horizontal, which way it points at a parameter, and whether an arc passes a horizontal-tangent
//! point. The loop's turning number is then a signed count of these events (the degree of its
//! tangent map, proofs/partition.md §6); nothing is measured in floating point.
//!
//! On the ellipse c + M·u(φ) the forward (counter-clockwise) tangent M·u'(φ) is, with
//! t = tan(φ/2), proportional to M·(−2t, 1 − t²); its y-component vanishes at the roots of
//! Q(t) = m₂₂t² + 2m₂₁t − m₂₂, whose product is −1: two antipodal points, the *east* point where
//! the tangent points along +x (Q decreasing) and the *west* point (Q increasing), one of them
//! t = ∞ when m₂₂ = 0.

use super::algebraic::{self, RealAlg};
use super::fe::Fe;
use super::param::{ExactParam, Param, key_of_t};
use super::ring::Ring;
use super::{Ellipse, Kernel, Predicate};
use rug::Rational;
use std::cmp::Ordering;
use std::sync::OnceLock;

/// Which way a tangent points: along +x, into the upper half-plane, along −x, or into the lower
/// half-plane (the sign of its y-component, and of its x-component where that is 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Heading {
    /// Along +x.
    East,
    /// y-component positive.
    North,
    /// Along −x.
    West,
    /// y-component negative.
    South,
}

impl Heading {
    /// The heading of the opposite direction.
    pub fn reversed(self) -> Heading {
        match self {
            Heading::East => Heading::West,
            Heading::North => Heading::South,
            Heading::West => Heading::East,
            Heading::South => Heading::North,
        }
    }

    /// The heading of a direction `(dx, dy)` given exactly (e.g. a segment's).
    pub fn of(d: [f64; 2]) -> Heading {
        if d[1] > 0.0 {
            Heading::North
        } else if d[1] < 0.0 {
            Heading::South
        } else if d[0] > 0.0 {
            Heading::East
        } else {
            Heading::West
        }
    }
}

/// A horizontal-tangent point: a certified key enclosure and, on demand, its exact value.
#[derive(Debug, Clone)]
struct TangentPoint {
    lo: f64,
    hi: f64,
    exact: OnceLock<ExactParam>,
}

/// The east and west points of an ellipse (see the module documentation), prepared for exact
/// comparison with the parameters of its vertices.
///
/// Made by [`ConicKernel::horizontal_tangents`](super::ConicKernel::horizontal_tangents) and
/// read by its `heading` and `passes`.
#[derive(Debug, Clone)]
pub struct HorizontalTangents {
    m: [[f64; 2]; 2],
    east: TangentPoint,
    west: TangentPoint,
}

impl HorizontalTangents {
    /// Whether the east point comes before the west point in parameter order: for m₂₂ > 0 it is
    /// the smaller root of Q, for m₂₂ < 0 the larger; for m₂₂ = 0 it is t = 0 when m₂₁ < 0 and
    /// t = ∞ otherwise.
    fn east_first(&self) -> bool {
        let [m21, m22] = self.m[1];
        m22 > 0.0 || (m22 == 0.0 && m21 < 0.0)
    }

    fn point(&self, east: bool) -> &TangentPoint {
        if east { &self.east } else { &self.west }
    }

    /// The exact parameter of the east (`east`) or west point.
    fn exact(&self, east: bool) -> &ExactParam {
        self.point(east).exact.get_or_init(|| {
            let [m21, m22] = self.m[1];
            let first = self.east_first() == east;
            if m22 == 0.0 {
                return if first {
                    ExactParam::Finite(RealAlg::rational(Rational::new()))
                } else {
                    ExactParam::Infinity
                };
            }
            let q = |v: f64| Rational::from_f64(v).expect("finite matrix");
            // Q has two distinct real roots (its discriminant is 4(m₂₁² + m₂₂²) > 0).
            let roots = algebraic::isolate_real_roots(&[q(-m22), q(2.0 * m21), q(m22)]);
            let (small, large) = (roots[0].clone(), roots[1].clone());
            ExactParam::Finite(if first { small } else { large })
        })
    }
}

/// A certified key enclosure of a root t given with its error bound, or the whole key range when
/// it cannot be certified.
fn key_enclosure(t: Option<Fe>) -> (f64, f64) {
    match t {
        Some(t) if t.v.is_finite() && t.e.is_finite() => {
            // κ is increasing and computed within 3u (≤ 6.7e-16) of its exact value.
            let pad = 1e-15;
            (key_of_t(t.v - t.e) - pad, key_of_t(t.v + t.e) + pad)
        }
        _ => (-2.0, 2.0),
    }
}

impl HorizontalTangents {
    /// The horizontal-tangent points of `e`, with certified key enclosures (exact values are
    /// computed only when a comparison needs them).
    pub(super) fn of(e: &Ellipse) -> HorizontalTangents {
        let m = e.matrix();
        let [m21, m22] = m[1];
        let point = |lo: f64, hi: f64| TangentPoint {
            lo,
            hi,
            exact: OnceLock::new(),
        };
        let (first, second) = if m22 == 0.0 {
            (point(0.0, 0.0), point(2.0, 2.0))
        } else {
            // Roots t₁ = −(m₂₁ + s·r)/m₂₂ and t₂ = m₂₂/(m₂₁ + s·r), s = sign m₂₁ (+1 at 0),
            // r = |(m₂₁, m₂₂)|: no cancellation. t₁t₂ = −1, and t₂ has the sign of s·m₂₂, so t₁
            // is the smaller root exactly when s·m₂₂ > 0.
            let (a, b) = (Fe::exact(m21), Fe::exact(m22));
            let s = if m21 >= 0.0 { 1.0 } else { -1.0 };
            let r = a.square().add(&b.square()).sqrt();
            let den = r.map(|r| if s > 0.0 { a.add(&r) } else { a.sub(&r) });
            let t1 = den.and_then(|d| d.div(&b)).map(|x| Fe::exact(0.0).sub(&x));
            let t2 = den.and_then(|d| b.div(&d));
            let (k1, k2) = (key_enclosure(t1), key_enclosure(t2));
            let (small, large) = if s * m22 > 0.0 { (k1, k2) } else { (k2, k1) };
            (point(small.0, small.1), point(large.0, large.1))
        };
        let mut t = HorizontalTangents {
            m,
            east: first.clone(),
            west: second.clone(),
        };
        if !t.east_first() {
            (t.east, t.west) = (second, first);
        }
        t
    }

    /// The `f64` key of the east (`east`) or west point: the middle of its enclosure.
    pub(super) fn key(&self, east: bool) -> f64 {
        let tp = self.point(east);
        0.5 * (tp.lo + tp.hi)
    }
}

impl Kernel {
    /// Exact order of the east (`east`) or west point of `t` against a parameter `p` of the same
    /// ellipse.
    pub(super) fn compare_tangent_exactly(
        &self,
        t: &HorizontalTangents,
        east: bool,
        p: &Param,
    ) -> Ordering {
        let tp = t.point(east);
        let (lo, hi) = p.enclosure();
        self.decide(
            Predicate::Compare,
            || {
                if tp.hi < lo {
                    Some(Ordering::Less)
                } else if hi < tp.lo {
                    Some(Ordering::Greater)
                } else {
                    None
                }
            },
            || t.exact(east).cmp(&p.exact_value()),
        )
    }
}

/// The heading at a parameter whose order against the east and the west point of `t` is `e` and
/// `w` ([`ConicKernel::heading`](super::ConicKernel::heading)).
pub(super) fn heading(t: &HorizontalTangents, e: Ordering, w: Ordering) -> Heading {
    match (e, w) {
        (Ordering::Equal, _) => Heading::East,
        (_, Ordering::Equal) => Heading::West,
        _ => {
            // `p` strictly between the two points in parameter order.
            let between = e != w;
            if between == t.east_first() {
                Heading::North
            } else {
                Heading::South
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::ConicKernel;

    /// The forward tangent's heading in floating point, away from the horizontal points.
    fn float_heading(e: &Ellipse, phi: f64) -> Heading {
        let m = e.matrix();
        let (s, c) = phi.sin_cos();
        Heading::of([-m[0][0] * s + m[0][1] * c, -m[1][0] * s + m[1][1] * c])
    }

    #[test]
    fn headings_agree_with_the_tangent_away_from_horizontal_points() {
        let k = Kernel::new();
        for (theta, a, b) in [
            (0.0, 2.0, 1.0),
            (0.7, 1.0, 3.0),
            (-2.1, 0.5, 0.4),
            (1.2, 1.0, 2.0),
        ] {
            let e = Ellipse::from_axes([0.3, -0.2], a, b, theta).unwrap();
            let t = k.horizontal_tangents(&e);
            for j in 0..64 {
                let phi = -3.1 + j as f64 * 0.097;
                let s = crate::kernel::Segment::new(e.point(phi), [e.point(phi)[0] + 1.0, 10.0]);
                let Ok(s) = s else { continue };
                // A parameter of e at φ: where a segment starting on e leaves it.
                let x = k.intersect_segment(&e, &s);
                for p in &x.points {
                    let angle = p.on_first.angle();
                    let h = float_heading(&e, angle);
                    let m = e.matrix();
                    let (sn, c) = angle.sin_cos();
                    let dy = -m[1][0] * sn + m[1][1] * c;
                    if dy.abs() > 1e-9 {
                        assert_eq!(k.heading(&t, &p.on_first), h, "{theta} {a} {b} φ = {angle}");
                    }
                }
            }
        }
    }

    #[test]
    fn horizontal_points_of_a_circle_are_its_bottom_and_top() {
        let k = Kernel::exact_only();
        let e = Ellipse::new([0.0, 0.0], [[1.0, 0.0], [0.0, 1.0]]).unwrap();
        let t = k.horizontal_tangents(&e);
        // The circle and the line y = −1 touch at the bottom, (0, −1): the east point.
        let s = crate::kernel::Segment::new([-2.0, -1.0], [2.0, -1.0]).unwrap();
        let x = k.intersect_segment(&e, &s);
        assert_eq!(x.points.len(), 1);
        assert_eq!(k.heading(&t, &x.points[0].on_first), Heading::East);
        let top = crate::kernel::Segment::new([2.0, 1.0], [-2.0, 1.0]).unwrap();
        let y = k.intersect_segment(&e, &top);
        assert_eq!(k.heading(&t, &y.points[0].on_first), Heading::West);
    }
}
