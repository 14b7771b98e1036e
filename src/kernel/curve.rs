//! The two curve kinds the kernel decides predicates on: ellipses given as an affine image of the
//! unit circle, and segments (edges of Ω). Every `f64` stored here is read as the exact rational it
//! denotes, so the floating-point filter and the exact layer see the same curve.

use super::fe::{down, up};
use std::fmt;

/// Why a curve could not be built.
#[derive(Debug, Clone, PartialEq)]
pub enum CurveError {
    /// An entry is NaN or infinite.
    NonFinite,
    /// The matrix is singular or reverses orientation (exact sign of its determinant ≤ 0).
    NotPositivelyOriented,
    /// The two end points of a segment coincide.
    DegenerateSegment,
}

impl fmt::Display for CurveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CurveError::NonFinite => write!(f, "a coordinate is not a finite number"),
            CurveError::NotPositivelyOriented => {
                write!(
                    f,
                    "the ellipse matrix has determinant ≤ 0 (degenerate or reflected)"
                )
            }
            CurveError::DegenerateSegment => write!(f, "the segment's end points coincide"),
        }
    }
}

impl std::error::Error for CurveError {}

/// An ellipse `E = { c + M·(cos φ, sin φ) : φ ∈ (−π, π] }` with `det M > 0`, so increasing φ runs
/// counter-clockwise and the interior lies to the left.
///
/// The kernel parametrises it rationally by `t = tan(φ/2)`:
/// `p(t) = c + M·((1 − t²)/(1 + t²), 2t/(1 + t²))`, with `t = ∞` the point `c − M·e₁` (φ = π).
///
/// ```
/// use ptzcov::kernel::Ellipse;
/// let e = Ellipse::new([1.0, 2.0], [[2.0, 0.0], [0.0, 1.0]]).unwrap();
/// let p = e.point(0.0);
/// assert_eq!(p, [3.0, 2.0]);
/// assert!((e.area() - 2.0 * std::f64::consts::PI).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ellipse {
    c: [f64; 2],
    m: [[f64; 2]; 2],
    /// Certified bounds (σ_min, σ_max) on the singular values of `m` (see [`radii`]).
    radii: (f64, f64),
}

/// Certified bounds `(σ_min, σ_max)` on the singular values of M: the ellipse lies in the disc
/// of radius σ_max about its centre and contains the disc of radius σ_min. With F = |M|²_F and
/// D = det M > 0, σ_max² = (F + √(F² − 4D²))/2, increasing in F and decreasing in D, and
/// σ_min = D/σ_max. When every non-zero entry has magnitude in [2⁻²⁰⁰, 2²⁰⁰] no operation
/// underflows or overflows, each rounding is a factor 1 ± u, and margins of 2⁻⁴⁰ cover them;
/// otherwise every operation is rounded outward (proofs/intersection.md, "Discs first"). `(0, ∞)`
/// when the bounds are not finite.
fn radii(m: &[[f64; 2]; 2]) -> (f64, f64) {
    const LO: f64 = f64::from_bits((1023 - 200) << 52);
    const HI: f64 = f64::from_bits((1023 + 200) << 52);
    const T: f64 = f64::from_bits((1023 - 40) << 52);
    let plain = m
        .iter()
        .flatten()
        .all(|v| *v == 0.0 || (LO..=HI).contains(&v.abs()));
    let (p, q) = (m[0][0] * m[1][1], m[0][1] * m[1][0]);
    let (f, d, disc) = if plain {
        let f = m.iter().flatten().map(|v| v * v).sum::<f64>() * (1.0 + T);
        let d = ((p - q) - T * (p.abs() + q.abs())).max(0.0);
        let f2 = f * f;
        (f, d, ((f2 - 4.0 * (d * d)) + T * f2).max(0.0))
    } else {
        let f = m.iter().flatten().fold(0.0, |acc, v| up(acc + up(v * v)));
        let d = down(down(p) - up(q)).max(0.0);
        // F ≥ 2D exactly, so F⁺² − 4D⁻² ≥ 0.
        (f, d, up(up(f * f) - down(4.0 * down(d * d))).max(0.0))
    };
    let smax = if plain {
        up((0.5 * (f + disc.sqrt()) * (1.0 + T)).sqrt())
    } else {
        up(up(0.5 * up(f + up(disc.sqrt()))).sqrt())
    };
    let smin = down(d / smax).max(0.0);
    if smax.is_finite() {
        (smin, smax)
    } else {
        (0.0, f64::INFINITY)
    }
}

impl Ellipse {
    /// An ellipse from its centre `c` and the row-major matrix `m` (columns are the images of the
    /// unit vectors). Fails unless every entry is finite and `det m > 0` exactly.
    pub fn new(c: [f64; 2], m: [[f64; 2]; 2]) -> Result<Self, CurveError> {
        if !c.iter().chain(m.iter().flatten()).all(|v| v.is_finite()) {
            return Err(CurveError::NonFinite);
        }
        // Exact sign of m11·m22 − m12·m21, for every finite entry (tiny and huge ones too).
        if super::orient::det_sign(m) != Some(std::cmp::Ordering::Greater) {
            return Err(CurveError::NotPositivelyOriented);
        }
        Ok(Ellipse {
            c,
            m,
            radii: radii(&m),
        })
    }

    /// The ellipse with centre `c`, semi-axes `a` (along direction `theta`) and `b`.
    ///
    /// ```
    /// use ptzcov::kernel::Ellipse;
    /// let e = Ellipse::from_axes([0.0, 0.0], 2.0, 1.0, 0.0).unwrap();
    /// assert_eq!(e.matrix(), [[2.0, -0.0], [0.0, 1.0]]);
    /// ```
    pub fn from_axes(c: [f64; 2], a: f64, b: f64, theta: f64) -> Result<Self, CurveError> {
        let (s, co) = theta.sin_cos();
        Ellipse::new(c, [[a * co, -b * s], [a * s, b * co]])
    }

    /// The ellipse scaled by 2^k about the origin, or `None` unless that is exact for every entry
    /// (no bit lost to underflow, no overflow).
    pub(crate) fn scaled(&self, k: i32) -> Option<Ellipse> {
        let m = [scale_exact(self.m[0], k)?, scale_exact(self.m[1], k)?];
        Some(Ellipse {
            c: scale_exact(self.c, k)?,
            m,
            radii: radii(&m),
        })
    }

    /// Certified bounds `(σ_min, σ_max)`: the ellipse contains the disc of radius σ_min about
    /// its centre and lies in the disc of radius σ_max.
    #[inline]
    pub(crate) fn radii(&self) -> (f64, f64) {
        self.radii
    }

    /// The centre `c`.
    pub fn center(&self) -> [f64; 2] {
        self.c
    }

    /// The row-major matrix `M`.
    pub fn matrix(&self) -> [[f64; 2]; 2] {
        self.m
    }

    /// `det M` in floating point (the exact value is positive).
    pub fn det(&self) -> f64 {
        self.m[0][0] * self.m[1][1] - self.m[0][1] * self.m[1][0]
    }

    /// The point at angle parameter φ, in floating point.
    pub fn point(&self, phi: f64) -> [f64; 2] {
        let (s, co) = phi.sin_cos();
        [
            self.c[0] + self.m[0][0] * co + self.m[0][1] * s,
            self.c[1] + self.m[1][0] * co + self.m[1][1] * s,
        ]
    }

    /// The area π·det M.
    pub fn area(&self) -> f64 {
        std::f64::consts::PI * self.det()
    }

    /// Half-widths of the axis-aligned bounding box, `(√(m11² + m12²), √(m21² + m22²))`, enlarged
    /// so that they bound the exact values from above.
    pub fn half_extent(&self) -> [f64; 2] {
        let grow = 1.0 + 8.0 * f64::EPSILON;
        [
            self.m[0][0].hypot(self.m[0][1]) * grow,
            self.m[1][0].hypot(self.m[1][1]) * grow,
        ]
    }

    /// Conservative bounding box `[xmin, ymin, xmax, ymax]`: it contains the exact ellipse.
    pub fn bbox(&self) -> [f64; 4] {
        let [hx, hy] = self.half_extent();
        let pad = |v: f64| v.abs() * 4.0 * f64::EPSILON + f64::MIN_POSITIVE;
        [
            self.c[0] - hx - pad(self.c[0]),
            self.c[1] - hy - pad(self.c[1]),
            self.c[0] + hx + pad(self.c[0]),
            self.c[1] + hy + pad(self.c[1]),
        ]
    }
}

/// A closed segment from `p` to `q`, parametrised by `s ∈ [0, 1]` as `p + s·(q − p)`. Its left side
/// (looking from `p` to `q`) is its interior side: Ω's edges are stored counter-clockwise.
///
/// ```
/// use ptzcov::kernel::Segment;
/// let s = Segment::new([0.0, 0.0], [2.0, 0.0]).unwrap();
/// assert_eq!(s.point(0.5), [1.0, 0.0]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    p: [f64; 2],
    q: [f64; 2],
}

impl Segment {
    /// A segment between two distinct finite points.
    pub fn new(p: [f64; 2], q: [f64; 2]) -> Result<Self, CurveError> {
        if !p.iter().chain(q.iter()).all(|v| v.is_finite()) {
            return Err(CurveError::NonFinite);
        }
        if p == q {
            return Err(CurveError::DegenerateSegment);
        }
        Ok(Segment { p, q })
    }

    /// The segment scaled by 2^k about the origin, or `None` unless that is exact.
    pub(crate) fn scaled(&self, k: i32) -> Option<Segment> {
        Some(Segment {
            p: scale_exact(self.p, k)?,
            q: scale_exact(self.q, k)?,
        })
    }

    /// The start point (s = 0).
    pub fn start(&self) -> [f64; 2] {
        self.p
    }

    /// The end point (s = 1).
    pub fn end(&self) -> [f64; 2] {
        self.q
    }

    /// The point at parameter `s`, in floating point (exactly the end points at 0 and 1).
    pub fn point(&self, s: f64) -> [f64; 2] {
        if s == 1.0 {
            return self.q;
        }
        [
            self.p[0] + s * (self.q[0] - self.p[0]),
            self.p[1] + s * (self.q[1] - self.p[1]),
        ]
    }

    /// Conservative bounding box `[xmin, ymin, xmax, ymax]` (exact: the end points are exact).
    pub fn bbox(&self) -> [f64; 4] {
        [
            self.p[0].min(self.q[0]),
            self.p[1].min(self.q[1]),
            self.p[0].max(self.q[0]),
            self.p[1].max(self.q[1]),
        ]
    }
}

/// `v·2^k` for both coordinates, if exact: scaling back must give `v` again.
pub(crate) fn scale_exact(v: [f64; 2], k: i32) -> Option<[f64; 2]> {
    let w = v.map(|x| libm::scalbn(x, k));
    (w.map(|x| libm::scalbn(x, -k)) == v && w.iter().all(|x| x.is_finite())).then_some(w)
}

/// The power of two 2^k that brings the largest magnitude among `values` into [1, 2), if it is
/// not 1 already (`None` also when every value is zero).
pub(crate) fn normalising_exponent(values: impl Iterator<Item = f64>) -> Option<i32> {
    let max = values.fold(0.0f64, |m, v| m.max(v.abs()));
    let k = -libm::ilogb(max);
    (max > 0.0 && k != 0).then_some(k)
}

/// Either curve kind, as the arrangement stores them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Curve {
    /// A guaranteed sensing ellipse (or any ellipse).
    Ellipse(Ellipse),
    /// An edge of Ω.
    Segment(Segment),
}

impl Curve {
    /// The curve scaled by 2^k about the origin, or `None` unless that is exact.
    pub(crate) fn scaled(&self, k: i32) -> Option<Curve> {
        match self {
            Curve::Ellipse(e) => e.scaled(k).map(Curve::Ellipse),
            Curve::Segment(s) => s.scaled(k).map(Curve::Segment),
        }
    }

    /// Every coordinate of the curve (a segment's padded with zeros).
    #[inline]
    pub(crate) fn coordinates(&self) -> [f64; 6] {
        match self {
            Curve::Ellipse(e) => [e.c[0], e.c[1], e.m[0][0], e.m[0][1], e.m[1][0], e.m[1][1]],
            Curve::Segment(s) => [s.p[0], s.p[1], s.q[0], s.q[1], 0.0, 0.0],
        }
    }

    /// Conservative bounding box `[xmin, ymin, xmax, ymax]`.
    pub fn bbox(&self) -> [f64; 4] {
        match self {
            Curve::Ellipse(e) => e.bbox(),
            Curve::Segment(s) => s.bbox(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rug::Rational;

    /// Exactly: σ_min⁻ ≤ σ_min and σ_max ≤ σ_max⁺, where σ_max² = (F + √(F² − 4D²))/2 and
    /// σ_min = D/σ_max, tested by squaring in rationals.
    fn bounds_hold(m: &[[f64; 2]; 2]) -> bool {
        let q = |v: f64| Rational::from_f64(v).expect("finite");
        let (lo, hi) = radii(m);
        let f: Rational = m.iter().flatten().map(|&v| q(v) * q(v)).sum();
        let d = q(m[0][0]) * q(m[1][1]) - q(m[0][1]) * q(m[1][0]);
        let disc = Rational::from(&f * &f) - Rational::from(&d * &d) * 4u32;
        // σ_max ≤ hi ⟺ 2hi² − F ≥ √disc.
        let upper = hi.is_infinite() || {
            let g = q(hi) * q(hi) * 2u32 - &f;
            g >= 0 && Rational::from(&g * &g) >= disc
        };
        // lo ≤ D/σ_max ⟺ lo²(F + √disc) ≤ 2D² ⟺ lo²√disc ≤ 2D² − lo²F.
        let l2 = q(lo) * q(lo);
        let rhs = Rational::from(&d * &d) * 2u32 - Rational::from(&l2 * &f);
        let lower = rhs >= 0 && Rational::from(&l2 * &l2) * disc <= Rational::from(&rhs * &rhs);
        upper && lower
    }

    #[test]
    fn radii_bound_the_singular_values_exactly() {
        // Near-circular matrices (where F² − 4D² cancels), at scales from 2⁻¹⁰⁷⁰ to 2¹⁰⁰⁰, in
        // both the plain and the outward-rounded regime.
        crate::workload::at_scales(16, (-1070..=1000).step_by(10), 40, |rng, s| {
            let t = rng.range(0.0, 6.3);
            let eps = 2f64.powi(-(rng.range(0.0, 60.0) as i32));
            let (c, si) = (t.cos(), t.sin());
            let m = [
                [c * s, -si * s * (1.0 + eps)],
                [si * s, c * s * (1.0 + eps)],
            ];
            if let Ok(ell) = Ellipse::new([0.0, 0.0], m) {
                assert!(bounds_hold(&ell.m), "{m:?}");
            }
        });
    }
}
