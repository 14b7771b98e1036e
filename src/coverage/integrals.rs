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

/// ½∫((x − o) × dx) along the arc φ₁ → φ₂ of c + M·u(φ), about the point o = `about`:
/// ½[(c − o) × M(u(φ₂) − u(φ₁)) + det M·(φ₂ − φ₁)]. Summed over a closed boundary it is the
/// enclosed area for any o; an o near the arc (its own centre, or the centre of the ellipse
/// containing the region) keeps every term as small as the ellipse, so nothing cancels at large
/// coordinates (proofs/partition.md §3).
///
/// ```
/// use ptzcov::coverage::integrals::{ArcSpan, ellipse_arc_area};
/// use ptzcov::kernel::Ellipse;
/// let e = Ellipse::from_axes([3.0, -1.0], 2.0, 1.0, 0.4).unwrap();
/// let full = ArcSpan::new(-1.0, -1.0 + 2.0 * std::f64::consts::PI);
/// assert!((ellipse_arc_area(&e, &full, [0.0, 0.0]) - 2.0 * std::f64::consts::PI).abs() < 1e-12);
/// assert!((ellipse_arc_area(&e, &full, e.center()) - 2.0 * std::f64::consts::PI).abs() < 1e-15);
/// ```
pub fn ellipse_arc_area(e: &Ellipse, arc: &ArcSpan, about: [f64; 2]) -> f64 {
    ArcGreen::of(e, arc).about(about)
}

/// The terms of an elliptic arc's ½∫((x − o) × dx) that do not depend on o: the centre c, the
/// chord M(u(φ₂) − u(φ₁)) and det M·(φ₂ − φ₁), so the integral about several points costs one
/// cross product each.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArcGreen {
    center: [f64; 2],
    chord: [f64; 2],
    sweep: f64,
}

impl ArcGreen {
    /// The terms of the arc `arc` of `e`.
    pub fn of(e: &Ellipse, arc: &ArcSpan) -> Self {
        let m = e.matrix();
        let (du, dv) = (
            arc.end_cs[0] - arc.start_cs[0],
            arc.end_cs[1] - arc.start_cs[1],
        );
        ArcGreen {
            center: e.center(),
            chord: [m[0][0] * du + m[0][1] * dv, m[1][0] * du + m[1][1] * dv],
            sweep: e.det() * (arc.end - arc.start),
        }
    }

    /// ½[(c − o) × chord + det M·(φ₂ − φ₁)] for o = `about`.
    pub fn about(&self, about: [f64; 2]) -> f64 {
        let c = [self.center[0] - about[0], self.center[1] - about[1]];
        0.5 * (c[0] * self.chord[1] - c[1] * self.chord[0] + self.sweep)
    }
}

/// ½(p × q) for the segment from `p` to `q`, both relative to the point the area is taken
/// about.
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
