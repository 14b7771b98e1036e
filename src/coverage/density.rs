//! Space density φ: Ω → ℝ₊ (section II, eq. 14): a trait with the paper's φ = 1 as the default and
//! one non-uniform density shipped, an axis-aligned Gaussian mixture.

/// A density φ(q) ≥ 0 over the plane.
///
/// Integrals over a cell are evaluated on its boundary by Green's theorem, ∫_W φ = ∮_{∂W} Φ dy,
/// so a density supplies an x-antiderivative Φ with ∂Φ/∂x = φ. The quadrature integrates the
/// scaled φ/S and Φ/S (S = [`Density::scale`]), so no weight overflows or underflows inside
/// it, and resolves each of [`Density::bumps`] on its own scale (proofs/quadrature.md). The
/// density code sees only points: it works in whatever frame they are given.
pub trait Density: Send + Sync {
    /// φ(q).
    fn value(&self, q: [f64; 2]) -> f64;
    /// An x-antiderivative Φ(q): ∂Φ/∂x = φ.
    fn x_antiderivative(&self, q: [f64; 2]) -> f64;
    /// `Some(c)` when φ ≡ c, which lets areas and gradients use their closed forms.
    fn constant(&self) -> Option<f64> {
        None
    }
    /// A scale S > 0 of φ's values (the largest weight of a mixture): integrals are computed
    /// for φ/S, to a tolerance relative to S, and multiplied by S at the end.
    fn scale(&self) -> f64 {
        1.0
    }
    /// φ(q)/S, without forming φ(q) (which may overflow where φ/S does not).
    fn scaled_value(&self, q: [f64; 2]) -> f64 {
        self.value(q) / self.scale()
    }
    /// Φ(q)/S.
    fn scaled_x_antiderivative(&self, q: [f64; 2]) -> f64 {
        self.x_antiderivative(q) / self.scale()
    }
    /// The Gaussian features the quadrature must resolve (none for a smooth density). A density
    /// defined in another frame stores its bumps in the frame of the points it is given.
    fn bumps(&self) -> &[GaussianBump] {
        &[]
    }
    /// This density seen from a frame with origin `o`, ψ(p) = φ(p + o), computed without forming
    /// p + o (whose rounding at the size of `o` would cost digits at georeferenced coordinates),
    /// with its own x-antiderivative about the new origin. `None` (the default) when the density
    /// cannot: it is then evaluated at the user point p + o.
    fn translated(&self, o: [f64; 2]) -> Option<Box<dyn Density>> {
        let _ = o;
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
    fn translated(&self, _o: [f64; 2]) -> Option<Box<dyn Density>> {
        Some(Box::new(Uniform))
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

/// The supported range of a Gaussian mixture (checked by [`GaussianMixture::problems`]).
pub mod range {
    /// Every standard deviation lies in [`SIGMA_MIN`, `SIGMA_MAX`]: Φ = w·σx√(π/2)·… stays
    /// finite, and the quadrature can resolve a bump (proofs/quadrature.md).
    pub const SIGMA_MIN: f64 = 1e-150;
    /// See [`SIGMA_MIN`].
    pub const SIGMA_MAX: f64 = 1e150;
    /// base + Σ weights, the largest value φ can take, is at most this (the largest `f64`), so φ
    /// is finite everywhere. Integrals are computed for φ/S (S the largest weight) and are
    /// finite unless their true value exceeds the `f64` range.
    pub const PEAK_MAX: f64 = f64::MAX;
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
/// assert_eq!(d.scale(), 2.0);
/// assert!(d.problems().is_empty());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct GaussianMixture {
    /// Constant floor.
    pub base: f64,
    /// The bumps.
    pub bumps: Vec<GaussianBump>,
}

impl GaussianMixture {
    /// What lies outside the supported range ([`range`]), as (field, message) pairs with
    /// fields `base`, `components[k].sigma[j]` and `components[k].weight` (the largest weight
    /// when the peak is too high). Negative or non-finite numbers are the caller's to report.
    pub fn problems(&self) -> Vec<(String, String)> {
        let mut out = Vec::new();
        for (k, g) in self.bumps.iter().enumerate() {
            for (j, &s) in g.sigma.iter().enumerate() {
                if s > 0.0 && !(range::SIGMA_MIN..=range::SIGMA_MAX).contains(&s) {
                    out.push((
                        format!("components[{k}].sigma[{j}]"),
                        format!(
                            "{s:e} is outside the supported range [{:e}, {:e}]",
                            range::SIGMA_MIN,
                            range::SIGMA_MAX
                        ),
                    ));
                }
            }
        }
        // The sum of non-negative terms, each ≤ f64::MAX, scaled so it cannot overflow.
        let s = self.scale();
        let peak = s * (self.base / s + self.bumps.iter().map(|g| g.weight / s).sum::<f64>());
        if peak.is_finite() && peak <= range::PEAK_MAX {
            return out;
        }
        let largest = (0..self.bumps.len())
            .max_by(|&a, &b| self.bumps[a].weight.total_cmp(&self.bumps[b].weight))
            .filter(|&k| self.bumps[k].weight >= self.base);
        let field = largest.map_or("base".into(), |k| format!("components[{k}].weight"));
        out.push((
            field,
            format!(
                "base + the sum of the weights exceeds {:e}, the largest f64: φ would overflow",
                range::PEAK_MAX
            ),
        ));
        out
    }

    /// Σ_k (w_k/S)·term_k(q): the bumps' part of φ/S or Φ/S.
    fn scaled_sum(
        &self,
        q: [f64; 2],
        s: f64,
        term: impl Fn(&GaussianBump, [f64; 2]) -> f64,
    ) -> f64 {
        self.bumps
            .iter()
            .fold(0.0, |acc, g| acc + (g.weight / s) * term(g, q))
    }
}

/// exp(−(x − μx)²/(2σx²) − (y − μy)²/(2σy²)).
fn gaussian(g: &GaussianBump, q: [f64; 2]) -> f64 {
    let dx = (q[0] - g.mean[0]) / g.sigma[0];
    let dy = (q[1] - g.mean[1]) / g.sigma[1];
    (-0.5 * (dx * dx + dy * dy)).exp()
}

/// ∫ gaussian dx = σx √(π/2) erf((x − μx)/(σx√2)) · exp(−(y − μy)²/(2σy²)).
fn gaussian_x_antiderivative(g: &GaussianBump, q: [f64; 2]) -> f64 {
    let c = (std::f64::consts::PI / 2.0).sqrt();
    let dy = (q[1] - g.mean[1]) / g.sigma[1];
    let ex = libm::erf((q[0] - g.mean[0]) / (g.sigma[0] * std::f64::consts::SQRT_2));
    (-0.5 * dy * dy).exp() * g.sigma[0] * c * ex
}

impl Density for GaussianMixture {
    fn value(&self, q: [f64; 2]) -> f64 {
        self.bumps
            .iter()
            .fold(self.base, |acc, g| acc + g.weight * gaussian(g, q))
    }

    fn x_antiderivative(&self, q: [f64; 2]) -> f64 {
        self.bumps.iter().fold(self.base * q[0], |acc, g| {
            acc + g.weight * gaussian_x_antiderivative(g, q)
        })
    }

    fn constant(&self) -> Option<f64> {
        self.bumps.is_empty().then_some(self.base)
    }

    /// The largest of the base and the weights (1 if all vanish).
    fn scale(&self) -> f64 {
        let s = self.bumps.iter().fold(self.base, |m, g| m.max(g.weight));
        if s > 0.0 { s } else { 1.0 }
    }

    fn scaled_value(&self, q: [f64; 2]) -> f64 {
        let s = self.scale();
        self.base / s + self.scaled_sum(q, s, gaussian)
    }

    fn scaled_x_antiderivative(&self, q: [f64; 2]) -> f64 {
        let s = self.scale();
        (self.base / s) * q[0] + self.scaled_sum(q, s, gaussian_x_antiderivative)
    }

    fn bumps(&self) -> &[GaussianBump] {
        &self.bumps
    }

    /// The means shifted by −o: exact whenever μ − o is a double (the frame's origin is chosen
    /// so region vertices shift exactly; means near them shift exactly too), else rounded once,
    /// a move of the mean by half an ulp of μ − o. Φ's floor term becomes base·(x − oₓ), which
    /// differs from the user's Φ by a constant: Green's theorem is blind to it.
    fn translated(&self, o: [f64; 2]) -> Option<Box<dyn Density>> {
        let bumps = self
            .bumps
            .iter()
            .map(|g| GaussianBump {
                mean: [g.mean[0] - o[0], g.mean[1] - o[1]],
                ..*g
            })
            .collect();
        Some(Box::new(GaussianMixture {
            base: self.base,
            bumps,
        }))
    }
}
