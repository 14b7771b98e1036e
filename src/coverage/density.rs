//! Space density φ: Ω → ℝ₊ (section II, eq. 14): a trait with the paper's φ = 1 as the default and
//! one non-uniform density shipped, an axis-aligned Gaussian mixture.

/// A density φ(q) ≥ 0 over the plane.
///
/// Integrals over a cell are evaluated on its boundary by Green's theorem, ∫_W φ = ∮_{∂W} Φ dy,
/// so a density supplies an x-antiderivative Φ with ∂Φ/∂x = φ.
pub trait Density: Send + Sync {
    /// φ(q).
    fn value(&self, q: [f64; 2]) -> f64;
    /// An x-antiderivative Φ(q): ∂Φ/∂x = φ.
    fn x_antiderivative(&self, q: [f64; 2]) -> f64;
    /// `Some(c)` when φ ≡ c, which lets areas and gradients use their closed forms.
    fn constant(&self) -> Option<f64> {
        None
    }
}

/// φ ≡ 1, the paper's choice.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Uniform;

impl Density for Uniform {
    fn value(&self, _q: [f64; 2]) -> f64 {
        1.0
    }
    fn x_antiderivative(&self, q: [f64; 2]) -> f64 {
        q[0]
    }
    fn constant(&self) -> Option<f64> {
        Some(1.0)
    }
}

/// One axis-aligned Gaussian bump `weight · exp(−(x − μx)²/(2σx²) − (y − μy)²/(2σy²))`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaussianBump {
    /// Peak height.
    pub weight: f64,
    /// Mean (μx, μy).
    pub mean: [f64; 2],
    /// Standard deviations (σx, σy), both > 0.
    pub sigma: [f64; 2],
}

/// φ(q) = base + Σ_k bump_k(q): a constant floor plus Gaussian bumps.
///
/// ```
/// use ptzcov::coverage::{Density, GaussianBump, GaussianMixture};
/// let d = GaussianMixture {
///     base: 0.5,
///     bumps: vec![GaussianBump { weight: 2.0, mean: [1.0, 1.0], sigma: [0.3, 0.2] }],
/// };
/// assert!((d.value([1.0, 1.0]) - 2.5).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct GaussianMixture {
    /// Constant floor.
    pub base: f64,
    /// The bumps.
    pub bumps: Vec<GaussianBump>,
}

impl Density for GaussianMixture {
    fn value(&self, q: [f64; 2]) -> f64 {
        self.bumps.iter().fold(self.base, |acc, g| {
            let dx = (q[0] - g.mean[0]) / g.sigma[0];
            let dy = (q[1] - g.mean[1]) / g.sigma[1];
            acc + g.weight * (-0.5 * (dx * dx + dy * dy)).exp()
        })
    }

    fn x_antiderivative(&self, q: [f64; 2]) -> f64 {
        // ∫ exp(−(x − μ)²/(2σ²)) dx = σ √(π/2) erf((x − μ)/(σ√2)).
        let c = (std::f64::consts::PI / 2.0).sqrt();
        self.bumps.iter().fold(self.base * q[0], |acc, g| {
            let dy = (q[1] - g.mean[1]) / g.sigma[1];
            let ex = libm::erf((q[0] - g.mean[0]) / (g.sigma[0] * std::f64::consts::SQRT_2));
            acc + g.weight * (-0.5 * dy * dy).exp() * g.sigma[0] * c * ex
        })
    }

    fn constant(&self) -> Option<f64> {
        self.bumps.is_empty().then_some(self.base)
    }
}
