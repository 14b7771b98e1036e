//! Boundary integrals on the arcs of the partition: Green's theorem in closed form for areas
//! (φ = 1), and Gauss–Legendre quadrature for a general density (proofs/partition.md).

use super::density::Density;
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

/// Gauss–Legendre nodes and weights on [−1, 1], 8 points.
const GL8: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_47),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_26),
];

fn gl8(f: &dyn Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    let (h, mid) = (0.5 * (b - a), 0.5 * (a + b));
    h * GL8.iter().map(|(x, w)| w * f(mid + h * x)).sum::<f64>()
}

/// Adaptive 8-point Gauss–Legendre: an interval is accepted when its two halves agree with it to
/// `tol` (absolute), else both halves are refined with `tol/2`. The error of an accepted
/// interval is far below `tol` for smooth integrands (the halves' estimate is of order 16).
pub fn adaptive_gl(f: &dyn Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
    fn rec(f: &dyn Fn(f64) -> f64, a: f64, b: f64, whole: f64, tol: f64, depth: u32) -> f64 {
        let m = 0.5 * (a + b);
        let (l, r) = (gl8(f, a, m), gl8(f, m, b));
        if depth == 0 || (l + r - whole).abs() <= tol {
            return l + r;
        }
        rec(f, a, m, l, 0.5 * tol, depth - 1) + rec(f, m, b, r, 0.5 * tol, depth - 1)
    }
    rec(f, a, b, gl8(f, a, b), tol, 30)
}

/// Absolute tolerance of the density integrals per unit of arc parameter.
pub const DENSITY_TOL: f64 = 1e-12;

/// ∫ Φ dy along the arc φ₁ → φ₂ of `e`, with ∂Φ/∂x = φ, by adaptive quadrature.
pub fn ellipse_arc_density(e: &Ellipse, phi1: f64, phi2: f64, d: &dyn Density) -> f64 {
    let m = e.matrix();
    let f = |phi: f64| {
        let (s, c) = phi.sin_cos();
        let dy = -m[1][0] * s + m[1][1] * c;
        d.x_antiderivative(e.point(phi)) * dy
    };
    adaptive_gl(
        &f,
        phi1,
        phi2,
        DENSITY_TOL * (phi2 - phi1).abs().max(1e-300),
    )
}

/// ∫ Φ dy along the segment from `p` to `q`.
pub fn segment_density(p: [f64; 2], q: [f64; 2], d: &dyn Density) -> f64 {
    let dy = q[1] - p[1];
    if dy == 0.0 {
        return 0.0;
    }
    let f = |s: f64| d.x_antiderivative([p[0] + s * (q[0] - p[0]), p[1] + s * dy]) * dy;
    adaptive_gl(&f, 0.0, 1.0, DENSITY_TOL)
}

/// The piece of `s` between parameters `s1 < s2`.
pub fn segment_piece(s: &Segment, s1: f64, s2: f64) -> ([f64; 2], [f64; 2]) {
    (s.point(s1), s.point(s2))
}
