//! The Runge–Kutta–Chebyshev method (Sommeijer, Shampine and Verwer, *RKC: an explicit solver for
//! parabolic PDEs*, J. Comput. Appl. Math. 88, 1998): s-stage, second order, damped (ε = 2/13),
//! stable on the negative real interval [−β(s), 0] with β(s) ≈ 0.65·s². The Jacobian of a
//! gradient flow is K^½·∇²H·K^½ up to similarity, so its eigenvalues are real and the stiff ones
//! negative: the case this method is made for. The step length follows accuracy alone and the
//! stage count s follows the spectral radius ρ: s stages cost s evaluations where an explicit
//! pair of fixed stage count needs h·ρ/β steps. The local error estimate is the method's own
//! (eq. 2.6 of the paper); the dense output is the cubic Hermite interpolant of the step's ends.

/// Damping of the Chebyshev polynomials.
const DAMPING: f64 = 2.0 / 13.0;

/// The most stages a step may take (β(200) ≈ 26 000).
pub(crate) const MAX_STAGES: usize = 200;

/// The recurrence coefficients of one stage j ≥ 1 of the method:
/// Y_j = (1 − μ_j − ν_j)·y₀ + μ_j·Y_{j−1} + ν_j·Y_{j−2} + μ̃_j·h·F(Y_{j−1}) + γ̃_j·h·F(y₀)
/// (μ₁ = 1, ν₁ = γ̃₁ = 0).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Stage {
    pub mu: f64,
    pub nu: f64,
    pub mu_tilde: f64,
    pub gamma_tilde: f64,
}

impl Stage {
    /// One component of Y_j from those of y₀, Y_{j−1}, Y_{j−2}, F(Y_{j−1}) and F(y₀).
    pub fn combine(&self, y0: f64, y1: f64, y2: f64, h: f64, f1: f64, f0: f64) -> f64 {
        (1.0 - self.mu - self.nu) * y0
            + self.mu * y1
            + self.nu * y2
            + self.mu_tilde * h * f1
            + self.gamma_tilde * h * f0
    }
}

/// The coefficients of the s-stage method.
#[derive(Debug, Clone)]
pub(crate) struct Coefficients {
    /// Stage j at index j, 1 ≤ j ≤ s (index 0 unused).
    pub stages: Vec<Stage>,
    /// The stability boundary β(s): stable for h·λ ∈ [−β, 0].
    pub beta: f64,
}

impl Coefficients {
    /// The coefficients of `s ≥ 2` stages.
    pub fn new(s: usize) -> Self {
        let sf = s as f64;
        let w0 = 1.0 + DAMPING / (sf * sf);
        // Chebyshev T_j(w0) and its first two derivatives, j = 0..=s.
        let (mut t, mut dt, mut ddt) = (vec![1.0, w0], vec![0.0, 1.0], vec![0.0, 0.0]);
        for j in 2..=s {
            t.push(2.0 * w0 * t[j - 1] - t[j - 2]);
            dt.push(2.0 * t[j - 1] + 2.0 * w0 * dt[j - 1] - dt[j - 2]);
            ddt.push(4.0 * dt[j - 1] + 2.0 * w0 * ddt[j - 1] - ddt[j - 2]);
        }
        let w1 = dt[s] / ddt[s];
        let mut b: Vec<f64> = (0..=s)
            .map(|j| {
                if j >= 2 {
                    ddt[j] / (dt[j] * dt[j])
                } else {
                    0.0
                }
            })
            .collect();
        (b[0], b[1]) = (b[2], b[2]);
        let a = |j: usize| 1.0 - b[j] * t[j];
        let mut stages = vec![Stage::default(); s + 1];
        stages[1] = Stage {
            mu: 1.0,
            mu_tilde: b[1] * w1,
            ..Stage::default()
        };
        for j in 2..=s {
            let mu_tilde = 2.0 * b[j] * w1 / b[j - 1];
            stages[j] = Stage {
                mu: 2.0 * b[j] * w0 / b[j - 1],
                nu: -b[j] / b[j - 2],
                mu_tilde,
                gamma_tilde: -a(j - 1) * mu_tilde,
            };
        }
        Coefficients {
            stages,
            beta: (1.0 + w0) / w1,
        }
    }
}

/// The fewest stages (at least 2) whose stability boundary covers `h·rho`, or `None` beyond
/// [`MAX_STAGES`].
pub(crate) fn stages_for(h_rho: f64) -> Option<usize> {
    let beta = |s: usize| Coefficients::new(s).beta;
    // RKC's estimate, then the exact boundary decides.
    let guess = (1.0 + (1.0 + 1.54 * h_rho).sqrt()).floor();
    let mut s = guess.clamp(2.0, MAX_STAGES as f64) as usize;
    while s > 2 && beta(s - 1) >= h_rho {
        s -= 1;
    }
    while beta(s) < h_rho {
        if s == MAX_STAGES {
            return None;
        }
        s += 1;
    }
    Some(s)
}

/// The largest step `s` = [`MAX_STAGES`] stages keep stable at spectral radius `rho`.
pub(crate) fn max_stable_step(rho: f64) -> f64 {
    Coefficients::new(MAX_STAGES).beta / rho
}

/// The local error estimate of a step y₀ → y₁ of length h with end slopes f₀, f₁:
/// (12·(y₀ − y₁) + 6h·(f₀ + f₁))/15.
pub(crate) fn error_estimate(y0: &[f64], y1: &[f64], f0: &[f64], f1: &[f64], h: f64) -> Vec<f64> {
    (0..y0.len())
        .map(|k| (12.0 * (y0[k] - y1[k]) + 6.0 * h * (f0[k] + f1[k])) / 15.0)
        .collect()
}

/// The cubic Hermite interpolant of a step at fraction θ ∈ [0, 1].
pub(crate) fn hermite(y0: &[f64], y1: &[f64], f0: &[f64], f1: &[f64], h: f64, th: f64) -> Vec<f64> {
    let (t2, t3) = (th * th, th * th * th);
    let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
    let h10 = t3 - 2.0 * t2 + th;
    let h01 = -2.0 * t3 + 3.0 * t2;
    let h11 = t3 - t2;
    (0..y0.len())
        .map(|k| h00 * y0[k] + h10 * h * f0[k] + h01 * y1[k] + h11 * h * f1[k])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One step of y' = λy from y = 1.
    fn step(s: usize, z: f64) -> f64 {
        let c = Coefficients::new(s);
        let (mut prev, mut cur) = (1.0, 1.0 + c.stages[1].mu_tilde * z);
        for stage in &c.stages[2..] {
            (prev, cur) = (cur, stage.combine(1.0, cur, prev, z, cur, 1.0));
        }
        cur
    }

    #[test]
    fn the_method_is_second_order_and_stable_up_to_beta() {
        for s in [2, 3, 5, 10, 40, 200] {
            let c = Coefficients::new(s);
            // R(z) = 1 + z + z²/2 + O(z³).
            let z = 1e-3;
            let r = step(s, z);
            assert!((r - (1.0 + z + z * z / 2.0)).abs() < 1e-8, "s = {s}: {r}");
            // |R| ≤ 1 on [−β, 0], and β ≈ 0.65 s².
            for k in 0..=400 {
                let z = -c.beta * k as f64 / 400.0;
                assert!(step(s, z).abs() <= 1.0 + 1e-9, "s = {s}, z = {z}");
            }
            let ratio = c.beta / (s * s) as f64;
            assert!(
                s < 5 || (0.6..0.7).contains(&ratio),
                "s = {s}: β/s² = {ratio}"
            );
        }
        assert_eq!(stages_for(0.5), Some(2));
        let s = stages_for(1000.0).unwrap();
        assert!(Coefficients::new(s).beta >= 1000.0 && Coefficients::new(s - 1).beta < 1000.0);
        assert_eq!(stages_for(1e9), None);
    }
}
