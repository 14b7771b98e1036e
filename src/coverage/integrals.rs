//! Boundary integrals on the arcs of the partition: Green's theorem in closed form for areas
//! (φ = 1, proofs/partition.md), and adaptive Gauss–Kronrod quadrature for a general density
//! (proofs/quadrature.md).

use super::density::Density;
use super::quadrature::{self, ArcPath, Factor, Path, SegmentPath};
use crate::kernel::{Ellipse, Segment};

/// An arc's parameter range φ₁ → φ₂ (φ₂ > φ₁) with (cos, sin) at both ends, so the closed
/// forms need no trigonometry (the arrangement computes them from its exact keys).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArcSpan {
    /// φ₁.
    pub start: f64,
    /// φ₂.
    pub end: f64,
    /// (cos φ₁, sin φ₁).
    pub start_cs: [f64; 2],
    /// (cos φ₂, sin φ₂).
    pub end_cs: [f64; 2],
}

impl ArcSpan {
    /// The span φ₁ → φ₂, its end points' cosines and sines evaluated.
    pub fn new(start: f64, end: f64) -> Self {
        let ((s1, c1), (s2, c2)) = (start.sin_cos(), end.sin_cos());
        ArcSpan {
            start,
            end,
            start_cs: [c1, s1],
            end_cs: [c2, s2],
        }
    }
}

/// ½∫(x dy − y dx) along the arc φ₁ → φ₂ of c + M·u(φ):
/// ½[c × M(u(φ₂) − u(φ₁)) + det M·(φ₂ − φ₁)].
///
/// ```
/// use ptzcov::coverage::integrals::{ArcSpan, ellipse_arc_area};
/// use ptzcov::kernel::Ellipse;
/// let e = Ellipse::from_axes([3.0, -1.0], 2.0, 1.0, 0.4).unwrap();
/// let full = ellipse_arc_area(&e, &ArcSpan::new(-1.0, -1.0 + 2.0 * std::f64::consts::PI));
/// assert!((full - 2.0 * std::f64::consts::PI).abs() < 1e-12);
/// ```
pub fn ellipse_arc_area(e: &Ellipse, arc: &ArcSpan) -> f64 {
    let (c, m) = (e.center(), e.matrix());
    let (du, dv) = (
        arc.end_cs[0] - arc.start_cs[0],
        arc.end_cs[1] - arc.start_cs[1],
    );
    let w = [m[0][0] * du + m[0][1] * dv, m[1][0] * du + m[1][1] * dv];
    0.5 * (c[0] * w[1] - c[1] * w[0] + e.det() * (arc.end - arc.start))
}

/// ½(p × q) for the segment from `p` to `q`.
pub fn segment_area(p: [f64; 2], q: [f64; 2]) -> f64 {
    0.5 * (p[0] * q[1] - p[1] * q[0])
}

/// ∫ Φ dy along the arc φ₁ → φ₂ of `e`, with ∂Φ/∂x = φ: the scaled Φ/S integrated by
/// [`quadrature::integrate`], which resolves each bump of the density, then multiplied by S.
pub fn ellipse_arc_density(e: &Ellipse, phi1: f64, phi2: f64, d: &dyn Density) -> f64 {
    let path = ArcPath {
        center: e.center(),
        matrix: e.matrix(),
    };
    let m = path.matrix;
    let f = |phi: f64| {
        let (s, c) = phi.sin_cos();
        let dy = -m[1][0] * s + m[1][1] * c;
        [d.scaled_x_antiderivative(path.point(phi)) * dy]
    };
    let [v] = quadrature::integrate(&path, phi1, phi2, d.bumps(), Factor::XAntiderivative, &f);
    d.scale() * v
}

/// ∫ Φ dy along the segment from `p` to `q`, as [`ellipse_arc_density`].
pub fn segment_density(p: [f64; 2], q: [f64; 2], d: &dyn Density) -> f64 {
    let dy = q[1] - p[1];
    if dy == 0.0 {
        return 0.0;
    }
    let path = SegmentPath {
        start: p,
        direction: [q[0] - p[0], dy],
    };
    let f = |s: f64| [d.scaled_x_antiderivative(path.point(s)) * dy];
    let [v] = quadrature::integrate(&path, 0.0, 1.0, d.bumps(), Factor::XAntiderivative, &f);
    d.scale() * v
}

/// The piece of `s` between parameters `s1 < s2`.
pub fn segment_piece(s: &Segment, s1: f64, s2: f64) -> ([f64; 2], [f64; 2]) {
    (s.point(s1), s.point(s2))
}
