//! The plain floating-point kernel: the certified kernel's polynomials evaluated and solved in
//! `f64`, with no error bound, no filter and no exact fallback. Equal means equal `f64` keys, a
//! tangency is a root the solver returns twice, a side is the sign of an `f64`, a heading the
//! order of two `f64` keys. It is there to measure what exactness costs (benches/kernel.rs,
//! `ptzcov bench`) and what it buys (tests/kernel.rs and `ptzcov bench` count the degenerate
//! fixtures and arrangements it gets wrong).

use super::counters::{AtomicCounters, Counters, Path, Predicate};
use super::curve::{Curve, CurveError, Ellipse, Segment};
use super::intersect::{
    EllipseIntersection, EllipseRelation, IntersectionPoint, Sample, SegmentIntersection, Side,
    relation_of, sample_in, side_from_sign,
};
use super::orientation::HorizontalTangents;
use super::param::{Param, angle_to_key, key_of_t};
use super::polys::{self, ellipse_on_line, quartic};
use super::quartic::{cubic_largest_root, float_real_roots};
use super::traits::{ConicKernel, KernelInfo};
use super::{SamplePoint, checked_sample};
use std::cmp::Ordering;

/// A conic kernel in plain `f64` (see the module documentation). Every call is counted on the
/// [`Path::Filter`] side: floating point decided it.
///
/// ```
/// use ptzcov::kernel::{ConicKernel, Ellipse, EllipseRelation, FloatKernel};
/// let k = FloatKernel::new();
/// let a = Ellipse::from_axes([0.0, 0.0], 2.0, 1.0, 0.0).unwrap();
/// let b = Ellipse::from_axes([0.0, 0.0], 2.0, 1.0, std::f64::consts::FRAC_PI_2).unwrap();
/// let x = k.intersect_ellipses(&a, &b);
/// assert_eq!(x.relation, EllipseRelation::Crossing { crossings: 4, tangencies: 0 });
/// ```
#[derive(Debug, Default)]
pub struct FloatKernel {
    counters: AtomicCounters,
}

impl FloatKernel {
    /// A kernel with zeroed counters.
    pub fn new() -> Self {
        FloatKernel::default()
    }

    fn count(&self, kind: Predicate) {
        self.counters.bump(kind, Path::Filter);
    }
}

/// Real roots of the quadratic c₀ + c₁s + c₂s² (c₂ ≠ 0), a double root listed twice.
fn quadratic_roots(c0: f64, c1: f64, c2: f64) -> Vec<f64> {
    let disc = c1 * c1 - 4.0 * c0 * c2;
    if disc < 0.0 {
        Vec::new()
    } else if disc == 0.0 {
        vec![-c1 / (2.0 * c2); 2]
    } else {
        let q = -0.5 * (c1 + disc.sqrt().copysign(c1));
        vec![q / c2, c0 / q]
    }
}

/// The real roots of c₀ + c₁t + … (at most degree 4) in `f64`, increasing, a drop below the
/// nominal degree giving roots at t = +∞; equal values are one root of their multiplicity.
fn real_roots(c: &[f64]) -> Vec<(f64, u8)> {
    let deg = c.iter().rposition(|&x| x != 0.0).unwrap_or(0);
    let mut t = match deg {
        0 => Vec::new(),
        1 => vec![-c[0] / c[1]],
        2 => quadratic_roots(c[0], c[1], c[2]),
        3 => {
            // x³ + ax² + bx + e = (x − r)(x² + px + q), p = a + r, q = b + rp.
            let (a, b, e) = (c[2] / c[3], c[1] / c[3], c[0] / c[3]);
            let r = cubic_largest_root(a, b, e);
            let p = a + r;
            let mut v = quadratic_roots(b + r * p, p, 1.0);
            v.push(r);
            v
        }
        _ => float_real_roots(&[c[0], c[1], c[2], c[3], c[4]]),
    };
    t.retain(|x| x.is_finite());
    t.sort_by(f64::total_cmp);
    t.extend(std::iter::repeat_n(f64::INFINITY, c.len() - 1 - deg));
    let mut out: Vec<(f64, u8)> = Vec::new();
    for x in t {
        match out.last_mut() {
            Some(last) if last.0 == x => last.1 += 1,
            _ => out.push((x, 1)),
        }
    }
    out
}

/// The point of `e` at parameter t (t = ∞ is φ = π).
fn ellipse_point(e: &Ellipse, t: f64) -> [f64; 2] {
    let (w, chart_t) = if t.abs() <= 1.0 {
        (t, true)
    } else {
        (1.0 / t, false)
    };
    let (x, den) = polys::ellipse_point_h::<f64>(e, &w, chart_t);
    [x[0] / den, x[1] / den]
}

/// The key of a point on `e`, from the angle of N(p − c).
fn key_on(e: &Ellipse, p: [f64; 2]) -> f64 {
    let (c, m) = (e.center(), e.matrix());
    let d = [p[0] - c[0], p[1] - c[1]];
    let y = [
        m[1][1] * d[0] - m[0][1] * d[1],
        -m[1][0] * d[0] + m[0][0] * d[1],
    ];
    angle_to_key(y[1].atan2(y[0]))
}

/// The sign of a pair polynomial off its roots: at the first of t = 0, 1, −1, 2 where it is
/// non-zero.
fn sign_off_roots(c: &[f64; 5]) -> i8 {
    let at = |t: f64| c.iter().rev().fold(0.0, |acc, &k| acc * t + k);
    [0.0, 1.0, -1.0, 2.0]
        .iter()
        .map(|&t| at(t))
        .find(|&v| v != 0.0)
        .map_or(0, |v| if v > 0.0 { 1 } else { -1 })
}

fn sign(v: f64) -> i8 {
    if v > 0.0 {
        1
    } else if v < 0.0 {
        -1
    } else {
        0
    }
}

impl ConicKernel for FloatKernel {
    fn info(&self) -> KernelInfo {
        KernelInfo::new("float", false)
    }

    fn intersect_ellipses(&self, a: &Ellipse, b: &Ellipse) -> EllipseIntersection {
        self.count(Predicate::Pair);
        let c = quartic::<f64>(a, b);
        if c.iter().all(|&x| x == 0.0) {
            return EllipseIntersection {
                relation: EllipseRelation::Identical,
                points: Vec::new(),
                filtered: true,
            };
        }
        let points: Vec<IntersectionPoint> = real_roots(&c)
            .into_iter()
            .map(|(t, multiplicity)| {
                let point = ellipse_point(a, t);
                IntersectionPoint {
                    on_first: Param::approximate(key_of_t(t), true),
                    on_second: Param::approximate(key_on(b, point), true),
                    point,
                    point_error: 0.0,
                    multiplicity,
                }
            })
            .collect();
        let relation = relation_of(&points, || {
            (sign_off_roots(&c), sign_off_roots(&quartic::<f64>(b, a)))
        });
        EllipseIntersection {
            relation,
            points,
            filtered: true,
        }
    }

    fn intersect_segment(&self, e: &Ellipse, s: &Segment) -> SegmentIntersection {
        self.count(Predicate::Segment);
        let points = real_roots(&ellipse_on_line::<f64>(s, e))
            .into_iter()
            .filter(|(x, _)| (0.0..=1.0).contains(x))
            .map(|(x, multiplicity)| {
                let point = s.point(x);
                IntersectionPoint {
                    on_first: Param::approximate(key_on(e, point), true),
                    on_second: Param::approximate(x, false),
                    point,
                    point_error: 0.0,
                    multiplicity,
                }
            })
            .collect();
        SegmentIntersection {
            points,
            filtered: true,
        }
    }

    fn compare(&self, a: &Param, b: &Param) -> Ordering {
        self.count(Predicate::Compare);
        a.key().partial_cmp(&b.key()).unwrap_or(Ordering::Equal)
    }

    fn sample_between(&self, a: &Param, b: &Param) -> Sample {
        Sample::Key(0.5 * (a.key() + b.key()))
    }

    fn sample_wrapping(&self, first: &Param, last: &Param) -> Sample {
        if last.key() < 2.0 {
            Sample::Infinity
        } else if first.key() >= 2.0 {
            Sample::Key(0.0)
        } else {
            Sample::Key(0.5 * (first.key() - 2.0))
        }
    }

    fn sample_point(&self, on: &Curve, at: &Sample) -> SamplePoint {
        SamplePoint {
            on: *on,
            at: checked_sample(on, at),
            fe: None,
        }
    }

    fn side_at(&self, p: &SamplePoint, of: &Curve) -> Side {
        self.count(Predicate::Side);
        let at = match (&p.on, &p.at) {
            (Curve::Ellipse(_), Sample::Exact(t)) => Sample::Key(key_of_t(t.to_f64())),
            (Curve::Segment(_), Sample::Exact(s)) => Sample::Key(s.to_f64()),
            (Curve::Segment(_), Sample::Infinity) => Sample::Key(1.0),
            (_, at) => at.clone(),
        };
        let (x, w) = sample_in::<f64>(&p.on, &at).expect("a key, or t = ∞ on an ellipse");
        let v = match of {
            Curve::Ellipse(e) => polys::implicit_h(e, &x, &w),
            Curve::Segment(s) => polys::line_h(s, &x, &w),
        };
        side_from_sign(of, sign(v))
    }

    fn point_side(&self, p: [f64; 2], of: &Curve) -> Result<Side, CurveError> {
        if !p.iter().all(|v| v.is_finite()) {
            return Err(CurveError::NonFinite);
        }
        self.count(Predicate::Side);
        let v = match of {
            Curve::Ellipse(e) => polys::implicit(e, &p),
            Curve::Segment(s) => polys::line(s, &p),
        };
        Ok(side_from_sign(of, sign(v)))
    }

    fn horizontal_tangents(&self, e: &Ellipse) -> HorizontalTangents {
        HorizontalTangents::of(e)
    }

    fn compare_tangent(&self, t: &HorizontalTangents, east: bool, p: &Param) -> Ordering {
        self.count(Predicate::Compare);
        t.key(east).partial_cmp(&p.key()).unwrap_or(Ordering::Equal)
    }

    fn counters(&self) -> Counters {
        self.counters.snapshot()
    }
}
