//! How far the paper's model is from the camera (proofs/guaranteed-region.md §6–7): eq. (5)'s
//! footprint against the exact cone section, and eq. (9)'s region E(a − r, b − r) against the
//! erosion E ⊖ D_r, the set truly seen for every position in the uncertainty disk.

use super::{AgentState, FootprintModel, Model};
use serde::Serialize;
use std::f64::consts::PI;

/// Per agent, how far the paper's model is from the camera: `eval --json`'s `model_error`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModelError {
    /// Eq. (5)'s footprint against the exact one.
    pub footprint: FootprintError,
    /// Eq. (9)'s region against the erosion of the footprint `model` uses; `None` where eq. (9)'s
    /// region is empty.
    pub guaranteed: Option<Shortfall>,
    /// The inscribed region's semi-axes for that footprint (`None`: empty).
    pub inscribed_axes: Option<[f64; 2]>,
}

impl ModelError {
    /// The comparison for state `s` with uncertainty `r`, the footprint taken from `model`.
    pub fn of(s: &AgentState, r: f64, model: &Model) -> Self {
        let f = model.footprint(s);
        ModelError {
            footprint: FootprintError::of(s),
            guaranteed: Shortfall::of(f.a, f.b, r),
            inscribed_axes: super::inscribed::inscribed(f.a, f.b, r).map(|e| e.axes),
        }
    }
}

/// Eq. (5)'s footprint against the exact one (same a and centre; eq. 5's b is never smaller).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FootprintError {
    /// Eq. (5)'s minor semi-axis.
    pub b_paper: f64,
    /// The cone section's.
    pub b_exact: f64,
    /// Hausdorff distance of the two ellipses (nested: the largest gap of their support
    /// functions, in closed form).
    pub hausdorff: f64,
    /// Area of the symmetric difference, π·a·(b_paper − b_exact).
    pub symmetric_difference_area: f64,
}

impl FootprintError {
    /// The comparison at state `s`.
    ///
    /// ```
    /// use ptzcov::coverage::{AgentState, camera::shortfall::FootprintError};
    /// let s = AgentState { x: 0.0, y: 0.0, z: 1.0, theta: 0.0, h: 0.8, delta: 0.5 };
    /// let e = FootprintError::of(&s);
    /// assert!((e.b_paper - e.b_exact - 0.2516).abs() < 1e-4);
    /// assert!(e.hausdorff >= e.b_paper - e.b_exact - 1e-15);
    /// ```
    pub fn of(s: &AgentState) -> Self {
        let paper = FootprintModel::Paper.footprint(s);
        let exact = FootprintModel::Exact.footprint(s);
        let (a2, b1, b2) = (paper.a * paper.a, paper.b, exact.b);
        FootprintError {
            b_paper: b1,
            b_exact: b2,
            hausdorff: max_gap([a2, b1 * b1], [a2, b2 * b2], 0.0, 1.0).abs(),
            symmetric_difference_area: PI * paper.a * (b1 - b2).abs(),
        }
    }
}

/// Eq. (9)'s region against the erosion E ⊖ D_r of the footprint E = E(a, b).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Shortfall {
    /// Whether r exceeds the least radius of curvature min(a, b)²/max(a, b): the inner
    /// parallel curve then has cusps and the erosion has two corners.
    pub cusps: bool,
    /// The largest distance from a point of eq. (9)'s region to the erosion.
    pub distance: f64,
    /// The area of eq. (9)'s region outside the erosion (the erosion lies inside it).
    pub area: f64,
}

impl Shortfall {
    /// The shortfall of eq. (9) for E(a, b) and radius r; `None` when eq. (9)'s region is
    /// empty (r ≥ min(a, b)).
    ///
    /// ```
    /// use ptzcov::coverage::camera::shortfall::Shortfall;
    /// assert_eq!(Shortfall::of(1.0, 1.0, 0.2).unwrap().distance, 0.0); // a circle: exact
    /// let s = Shortfall::of(2.0, 1.0, 0.3).unwrap();
    /// assert!(!s.cusps && s.distance > 0.0 && s.area > 0.0);
    /// assert!(Shortfall::of(2.0, 1.0, 0.6).unwrap().cusps); // r > b²/a = 0.5
    /// ```
    pub fn of(a: f64, b: f64, r: f64) -> Option<Self> {
        if !(r < a && r < b && r >= 0.0) {
            return None;
        }
        let (a, b) = (a.max(b), a.min(b));
        if a == b {
            // A circle: eq. (9) is its erosion (proofs/camera-model.md §3).
            return Some(Shortfall {
                cusps: false,
                distance: 0.0,
                area: 0.0,
            });
        }
        let (ga2, gb2) = ((a - r) * (a - r), (b - r) * (b - r));
        let cusps = r * a > b * b;
        if !cusps {
            // h_{E⊖D} = h_E − r: the gap of support functions, and Steiner's formula.
            let distance = (r + max_gap([ga2, gb2], [a * a, b * b], 0.0, 1.0)).max(0.0);
            let area = (r * (perimeter(a, b) - PI * (a + b))).max(0.0);
            return Some(Shortfall {
                cusps,
                distance,
                area,
            });
        }
        // The erosion's corner (±x_max, 0), reached at the parameter φc of the parallel curve
        // where it crosses the major axis; its normal cone spans the directions within θc of it.
        let (a2, b2) = (a * a, b * b);
        let sin2 = ((r * a / b).powi(2) - b2) / (a2 - b2);
        let phi_c = sin2.clamp(0.0, 1.0).sqrt().asin();
        let x_max = ((a2 - b2) * (1.0 - r * r / b2)).max(0.0).sqrt();
        let theta_c = (a * phi_c.sin()).atan2(b * phi_c.cos());
        let t_c = theta_c.cos().powi(2);
        let smooth = r + max_gap([ga2, gb2], [a2, b2], 0.0, t_c);
        let corner = corner_gap(ga2, gb2, x_max, t_c);
        let area = PI * (a - r) * (b - r) - eroded_area(a, b, r, phi_c);
        Some(Shortfall {
            cusps,
            distance: smooth.max(corner).max(0.0),
            area: area.max(0.0),
        })
    }
}

/// The largest of g(t) = √(B1 + (A1 − B1)t) − √(B2 + (A2 − B2)t) over t ∈ [t0, t1]: the gap of
/// the support functions of E(√A1, √B1) and E(√A2, √B2) at directions with cos² = t. g′ = 0 is
/// linear after squaring, t* = (c2²B1 − c1²B2)/(c1c2(c1 − c2)) with c_i = A_i − B_i.
fn max_gap([a1, b1]: [f64; 2], [a2, b2]: [f64; 2], t0: f64, t1: f64) -> f64 {
    let g = |t: f64| (b1 + (a1 - b1) * t).max(0.0).sqrt() - (b2 + (a2 - b2) * t).max(0.0).sqrt();
    let (c1, c2) = (a1 - b1, a2 - b2);
    let mut best = g(t0).max(g(t1));
    let den = c1 * c2 * (c1 - c2);
    if den != 0.0 {
        let t = (c2 * c2 * b1 - c1 * c1 * b2) / den;
        if t > t0 && t < t1 {
            best = best.max(g(t));
        }
    }
    best
}

/// The largest of √(B + kt) − x·√t over t ∈ [t_c, 1], k = A − B: eq. (9)'s support function
/// against the corner's, over the corner's normal cone. The critical point is
/// t = x²B/(k(k − x²)).
fn corner_gap(ga2: f64, gb2: f64, x: f64, t_c: f64) -> f64 {
    let k = ga2 - gb2;
    let g = |t: f64| (gb2 + k * t).max(0.0).sqrt() - x * t.sqrt();
    let mut best = g(t_c).max(g(1.0));
    let den = k * (k - x * x);
    if den > 0.0 {
        let t = x * x * gb2 / den;
        if t > t_c && t < 1.0 {
            best = best.max(g(t));
        }
    }
    best
}

/// The perimeter of E(a, b) by the arithmetic–geometric mean:
/// P = 2π(a² − Σ_{n≥0} 2^{n−1}c_n²)/M(a, b), c₀² = a² − b², c_{n+1} = (a_n − b_n)/2.
pub fn perimeter(a: f64, b: f64) -> f64 {
    let (mut x, mut y) = (a, b);
    let mut sum = 0.5 * (a * a - b * b);
    let mut weight = 1.0;
    for _ in 0..64 {
        let c = 0.5 * (x - y);
        (x, y) = (0.5 * (x + y), (x * y).sqrt());
        sum += weight * c * c;
        weight *= 2.0;
        if c.abs() <= f64::EPSILON * x {
            break;
        }
    }
    2.0 * PI * (a * a - sum) / x
}

/// The area of the erosion E(a, b) ⊖ D_r (a ≥ b), bounded by the inner parallel curve
/// p(φ) = x(φ) − r·n(φ) for φ ∈ [φc, π − φc] and its mirror: Green's theorem,
/// ½ p × p′ = ½(N − r·ab/N²)(ab/N − r) with N = √(b² cos² φ + a² sin² φ), integrated by
/// composite Simpson's rule (2048 panels; checked against Steiner's formula when φc = 0).
pub fn eroded_area(a: f64, b: f64, r: f64, phi_c: f64) -> f64 {
    let ab = a * b;
    let f = |phi: f64| {
        let (s, c) = phi.sin_cos();
        let n = (b * b * c * c + a * a * s * s).sqrt();
        0.5 * (n - r * ab / (n * n)) * (ab / n - r)
    };
    let panels = 2048;
    let (lo, hi) = (phi_c, 0.5 * PI);
    let step = (hi - lo) / panels as f64;
    let mut sum = f(lo) + f(hi);
    for k in 1..panels {
        sum += f(lo + k as f64 * step) * if k % 2 == 1 { 4.0 } else { 2.0 };
    }
    4.0 * sum * step / 3.0
}
