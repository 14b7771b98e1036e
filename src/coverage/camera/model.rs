//! The model a swarm's footprints and guaranteed regions follow: the scenario's
//! `"model": {"footprint": …, "guaranteed": …}`, and the boundary Jacobians it implies.

use super::inscribed::inscribed;
use super::{AgentState, Footprint, FootprintModel};
use crate::kernel::Ellipse;

/// Which guaranteed region a swarm uses: `"paper"` (eq. 9, the default) or `"inscribed"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum GuaranteedModel {
    /// Eq. (9) as printed: E(a − r, b − r), not truly guaranteed when a ≠ b.
    #[default]
    Paper,
    /// The largest concentric, aligned ellipse E′ with E′ ⊕ D_r ⊆ E
    /// ([`super::inscribed::inscribed`]): every point is seen from every position in the disk.
    Inscribed,
}

impl GuaranteedModel {
    /// The scenario-file spelling, `"paper"` or `"inscribed"`.
    pub fn name(&self) -> &'static str {
        match self {
            GuaranteedModel::Paper => "paper",
            GuaranteedModel::Inscribed => "inscribed",
        }
    }

    /// The semi-axes (along w, across w) of the region for footprint semi-axes (a, b) and
    /// radius r, with their Jacobian; `None` when the inscribed region is empty. The paper's
    /// axes a − r, b − r may be ≤ 0 (empty region; the gradient's appearing segment uses them
    /// at 0).
    pub fn axes(&self, a: f64, b: f64, r: f64) -> Option<GuaranteedAxes> {
        match self {
            GuaranteedModel::Paper => Some(GuaranteedAxes {
                axes: [a - r, b - r],
                jacobian: None,
            }),
            GuaranteedModel::Inscribed => inscribed(a, b, r).map(|e| GuaranteedAxes {
                axes: e.axes,
                jacobian: Some(e.jacobian),
            }),
        }
    }
}

/// A guaranteed region's semi-axes (a′, b′) with ∂(a′, b′)/∂(a, b).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GuaranteedAxes {
    /// (a′, b′), along w and across w.
    pub axes: [f64; 2],
    /// Row-major ∂(a′, b′)/∂(a, b); `None`: the identity (eq. 9).
    pub jacobian: Option<[[f64; 2]; 2]>,
}

/// A footprint model and a guaranteed-region model; the default is the paper's pair.
///
/// ```
/// use ptzcov::coverage::{AgentState, FootprintModel, GuaranteedModel, Model};
/// let s = AgentState { x: 0.0, y: 0.0, z: 1.0, theta: 0.0, h: 0.5, delta: 0.4 };
/// let paper = Model::default().guaranteed_axes(&s, 0.1).unwrap();
/// let truly = Model { footprint: FootprintModel::Exact, guaranteed: GuaranteedModel::Inscribed };
/// let [a2, b2] = truly.guaranteed_axes(&s, 0.1).unwrap();
/// assert!(a2 < paper[0] && b2 < paper[1]);
/// assert_eq!(truly.name(), "exact+inscribed");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Model {
    /// The sensing ellipse.
    pub footprint: FootprintModel,
    /// The guaranteed region inside it.
    pub guaranteed: GuaranteedModel,
}

impl Model {
    /// `"<footprint>+<guaranteed>"`, e.g. `"paper+paper"`.
    pub fn name(&self) -> String {
        format!("{}+{}", self.footprint.name(), self.guaranteed.name())
    }

    /// Whether this is the paper's model (both parts as printed).
    pub fn is_paper(&self) -> bool {
        *self == Model::default()
    }

    /// The sensing ellipse of `s`.
    pub fn footprint(&self, s: &AgentState) -> Footprint {
        self.footprint.footprint(s)
    }

    /// The guaranteed semi-axes of `s` with radius r; `None` (or an axis ≤ 0) when empty.
    pub fn guaranteed_axes(&self, s: &AgentState, r: f64) -> Option<[f64; 2]> {
        let f = self.footprint(s);
        self.guaranteed.axes(f.a, f.b, r).map(|g| g.axes)
    }

    /// The guaranteed region of `s` with radius r as the kernel's ellipse; `None` when empty.
    pub fn guaranteed_ellipse(&self, s: &AgentState, r: f64) -> Option<Ellipse> {
        let f = self.footprint(s);
        f.ellipse_with_axes(self.guaranteed.axes(f.a, f.b, r)?.axes)
    }
}

/// The derivative of the guaranteed ellipse's boundary point with respect to each state, as an
/// affine function of u(φ) = (cos φ, sin φ): ∂q(φ)/∂X_k = `offset[k] + matrix[k]·u(φ)`, where
/// q(φ) = q_c + R(θ)·diag(a′, b′)·u(φ) and (a′, b′) are the guaranteed semi-axes. These are the
/// Jacobians u, v, τ, σ, μ of the paper's theorem (eqs. 23–27) evaluated on ∂C_i^gs;
/// proofs/gradient.md derives them for the paper's model, proofs/guaranteed-region.md §5 for
/// the others.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryVelocity {
    /// Constant part of ∂q/∂X_k, k in `[x, y, z, θ, h, δ]` order.
    pub offset: [[f64; 2]; 6],
    /// Row-major matrix multiplying u(φ), same order.
    pub matrix: [[[f64; 2]; 2]; 6],
}

impl BoundaryVelocity {
    /// The boundary velocities of the paper's guaranteed ellipse (eq. 9) of state `s` with
    /// uncertainty `r`; note ∂(a − r)/∂z = a/z.
    pub fn of(s: &AgentState, r: f64) -> Self {
        Self::with_model(s, r, &Model::default())
    }

    /// The boundary velocities of `model`'s guaranteed ellipse of `s` with uncertainty `r`
    /// (zero for an empty inscribed region).
    pub fn with_model(s: &AgentState, r: f64, model: &Model) -> Self {
        let j = model.footprint.jet(s);
        let Some(GuaranteedAxes {
            axes: [ga, gb],
            jacobian: jac,
        }) = model.guaranteed.axes(j.a, j.b, r)
        else {
            return BoundaryVelocity {
                offset: [[0.0; 2]; 6],
                matrix: [[[0.0; 2]; 2]; 6],
            };
        };
        // Derivatives per state of (a′, b′, m) in [x, y, z, θ, h, δ] order.
        let lift = |d: [f64; 3]| [0.0, 0.0, d[0], 0.0, d[1], d[2]];
        let (mut da, mut db) = (lift(j.da), lift(j.db));
        if let Some(m) = jac {
            for k in 2..6 {
                (da[k], db[k]) = (
                    m[0][0] * da[k] + m[0][1] * db[k],
                    m[1][0] * da[k] + m[1][1] * db[k],
                );
            }
        }
        let dm = lift(j.doffset);
        let (sin, cos) = s.theta.sin_cos();
        let w = [cos, sin];
        let wp = [-sin, cos];
        let mut offset = [[0.0; 2]; 6];
        let mut matrix = [[[0.0; 2]; 2]; 6];
        for k in 0..6 {
            offset[k] = [w[0] * dm[k], w[1] * dm[k]];
            // R(θ)·diag(da, db): columns w·da and w⊥·db.
            matrix[k] = [[w[0] * da[k], wp[0] * db[k]], [w[1] * da[k], wp[1] * db[k]]];
        }
        offset[0] = [1.0, 0.0];
        offset[1] = [0.0, 1.0];
        // θ: the centre offset turns with w, and R(θ) turns: ∂R/∂θ·diag(a′, b′).
        offset[3] = [wp[0] * j.offset, wp[1] * j.offset];
        matrix[3] = [[wp[0] * ga, -w[0] * gb], [wp[1] * ga, -w[1] * gb]];
        BoundaryVelocity { offset, matrix }
    }
}
