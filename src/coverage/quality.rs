//! Coverage quality, eqs. (12)–(13): a trait with the paper's choice as the default.

use super::camera::{AgentLimits, AgentState};

/// A coverage-quality function f_i(z, h, δ) ∈ [0, 1], uniform over the guaranteed region, with its
/// partial derivatives. Pan θ and ground position q do not affect quality (section II).
///
/// Implement it to plug in your own quality; the partition and the gradient only call these
/// two methods.
pub trait QualityFunction: Send + Sync {
    /// f_i at state `s` with limits `l`.
    fn quality(&self, s: &AgentState, l: &AgentLimits) -> f64;
    /// (∂f/∂z, ∂f/∂h, ∂f/∂δ) at state `s`.
    fn gradient(&self, s: &AgentState, l: &AgentLimits) -> [f64; 3];
}

/// The paper's quality, eq. (12): f = [p(z; z_min, z_max) + p(h; 0, h_max) + p(δ; δ_min, δ_max)]/3
/// with p of eq. (13).
///
/// ```
/// use ptzcov::coverage::{AgentLimits, AgentState, PaperQuality, QualityFunction};
/// let l = AgentLimits { z_min: 0.3, z_max: 3.8, h_max: 0.8, delta_min: 0.26, delta_max: 0.6, r: 0.1 };
/// let best = AgentState { x: 0.0, y: 0.0, z: 0.3, theta: 0.0, h: 0.0, delta: 0.26 };
/// assert_eq!(PaperQuality.quality(&best, &l), 1.0);
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct PaperQuality;

/// Eq. (13): p(x; x_min, x_max) = ((x − x_min)² − (x_max − x_min)²)² / (x_max − x_min)⁴, with
/// p(x_min) = 1 and p(x_max) = 0. When x_min = x_max the range is a single value and p ≡ 1.
///
/// Evaluated as (t² − 1)² with t = (x − x_min)/(x_max − x_min): no fourth power of the width,
/// so p is finite for every width, however small or large (|t| ≤ 1 within the limits).
///
/// ```
/// use ptzcov::coverage::quality::p;
/// assert_eq!(p(0.0, 0.0, 1e-300), 1.0); // the fourth power 1e-1200 would underflow
/// assert_eq!(p(1e-300, 0.0, 1e-300), 0.0);
/// assert_eq!(p(0.5, 0.0, 1.0), 0.5625);
/// ```
pub fn p(x: f64, x_min: f64, x_max: f64) -> f64 {
    let w = x_max - x_min;
    if w == 0.0 {
        return 1.0;
    }
    let t = (x - x_min) / w;
    let g = t * t - 1.0;
    g * g
}

/// dp/dx = 4 (x − x_min)((x − x_min)² − w²)/w⁴ = 4t(t² − 1)/w with w = x_max − x_min and
/// t = (x − x_min)/w (0 when w = 0). Within the limits |dp/dx| ≤ 8/(3√3·w) ≈ 1.54/w.
pub fn dp(x: f64, x_min: f64, x_max: f64) -> f64 {
    let w = x_max - x_min;
    if w == 0.0 {
        return 0.0;
    }
    let t = (x - x_min) / w;
    4.0 * t * (t * t - 1.0) / w
}

impl QualityFunction for PaperQuality {
    fn quality(&self, s: &AgentState, l: &AgentLimits) -> f64 {
        (p(s.z, l.z_min, l.z_max) + p(s.h, 0.0, l.h_max) + p(s.delta, l.delta_min, l.delta_max))
            / 3.0
    }

    fn gradient(&self, s: &AgentState, l: &AgentLimits) -> [f64; 3] {
        [
            dp(s.z, l.z_min, l.z_max) / 3.0,
            dp(s.h, 0.0, l.h_max) / 3.0,
            dp(s.delta, l.delta_min, l.delta_max) / 3.0,
        ]
    }
}
