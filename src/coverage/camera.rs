//! The paper's camera model (section II): agent state, limits, the sensing ellipse of eqs. (2)–(6)
//! and the guaranteed sensed region of eq. (9), with the derivatives of its boundary that the
//! control law (eqs. 18–22) needs.

use crate::kernel::Ellipse;

/// Agent state X_i = (x, y, z, θ, h, δ): ground position q = (x, y), altitude z, pan θ, tilt h and
/// half view angle δ (radians).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AgentState {
    /// Ground position, x.
    pub x: f64,
    /// Ground position, y.
    pub y: f64,
    /// Altitude z.
    pub z: f64,
    /// Pan θ: the direction w = (cos θ, sin θ) of the tilt (eq. 6).
    pub theta: f64,
    /// Tilt h, |h| < h_max.
    pub h: f64,
    /// Half view angle δ (zoom).
    pub delta: f64,
}

impl AgentState {
    /// The state as the array `[x, y, z, θ, h, δ]`, in the order of [`STATE_NAMES`].
    pub fn to_array(&self) -> [f64; 6] {
        [self.x, self.y, self.z, self.theta, self.h, self.delta]
    }

    /// The state from `[x, y, z, θ, h, δ]`.
    pub fn from_array(v: [f64; 6]) -> Self {
        AgentState {
            x: v[0],
            y: v[1],
            z: v[2],
            theta: v[3],
            h: v[4],
            delta: v[5],
        }
    }
}

/// Names of the six state components, in array order.
pub const STATE_NAMES: [&str; 6] = ["x", "y", "z", "theta", "h", "delta"];

/// Per-agent limits: z ∈ [z_min, z_max], |h| < h_max, δ ∈ [δ_min, δ_max], with
/// 0 < δ_min ≤ δ_max < π/2 and 0 < h_max ≤ π/2 − δ_max; positioning uncertainty radius r ≥ 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AgentLimits {
    /// Lowest altitude.
    pub z_min: f64,
    /// Highest altitude.
    pub z_max: f64,
    /// Tilt bound: |h| < h_max.
    pub h_max: f64,
    /// Smallest half view angle.
    pub delta_min: f64,
    /// Largest half view angle.
    pub delta_max: f64,
    /// Positioning uncertainty radius r (eq. 7).
    pub r: f64,
}

/// How a camera may move: the paper's pan-tilt-zoom camera, or its comparison baseline, a
/// downward-facing camera that cannot pan, tilt or zoom (h = 0 and δ fixed; only q and z move).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CameraMode {
    /// All six states move.
    #[default]
    Ptz,
    /// Only x, y and z move; h = 0 and δ stays at its initial value.
    Downward,
}

impl CameraMode {
    /// Which of the six states `[x, y, z, θ, h, δ]` the control law moves.
    pub fn active(&self) -> [bool; 6] {
        match self {
            CameraMode::Ptz => [true; 6],
            CameraMode::Downward => [true, true, true, false, false, false],
        }
    }

    /// The scenario-file spelling, `"ptz"` or `"downward"`.
    pub fn name(&self) -> &'static str {
        match self {
            CameraMode::Ptz => "ptz",
            CameraMode::Downward => "downward",
        }
    }
}

/// The sensing ellipse C_i^s of eqs. (2)–(6): semi-axes `a` (along w) and `b`, centre q_c, pan θ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Footprint {
    /// Semi-axis along w, eq. (4): a = z/2 [tan(h + δ) − tan(h − δ)].
    pub a: f64,
    /// Semi-axis across w, eq. (5): b = z tan δ √(1 + ((tan(h + δ) + tan(h − δ))/2)²).
    pub b: f64,
    /// Centre, eq. (6): q_c = q + w z (tan(h + δ) + tan(h − δ))/2.
    pub center: [f64; 2],
    /// Orientation θ of the a-axis: w = (cos θ, sin θ).
    pub theta: f64,
}

/// Tangent sums of eqs. (4)–(6) and their derivatives in h and δ.
struct Tilt {
    /// (tan(h+δ) − tan(h−δ))/2, so a = z·half_diff.
    half_diff: f64,
    /// (tan(h+δ) + tan(h−δ))/2, so q_c − q = w·z·half_sum.
    half_sum: f64,
    /// (sec²(h+δ) − sec²(h−δ))/2 = ∂half_diff/∂h = ∂half_sum/∂δ.
    dsec: f64,
    /// (sec²(h+δ) + sec²(h−δ))/2 = ∂half_diff/∂δ = ∂half_sum/∂h.
    ssec: f64,
}

impl Tilt {
    fn new(h: f64, delta: f64) -> Self {
        let tp = (h + delta).tan();
        let tm = (h - delta).tan();
        let sp = 1.0 + tp * tp;
        let sm = 1.0 + tm * tm;
        Tilt {
            half_diff: 0.5 * (tp - tm),
            half_sum: 0.5 * (tp + tm),
            dsec: 0.5 * (sp - sm),
            ssec: 0.5 * (sp + sm),
        }
    }
}

impl Footprint {
    /// The sensing ellipse of a state, eqs. (2)–(6).
    ///
    /// ```
    /// use ptzcov::coverage::{AgentState, Footprint};
    /// let s = AgentState { x: 1.0, y: 1.0, z: 2.0, theta: 0.3, h: 0.0, delta: 0.4 };
    /// let f = Footprint::of(&s);
    /// // h = 0: a circle of radius z·tan δ centred at q.
    /// assert!((f.a - 2.0 * 0.4f64.tan()).abs() < 1e-15 && (f.b - f.a).abs() < 1e-15);
    /// assert_eq!(f.center, [1.0, 1.0]);
    /// ```
    pub fn of(s: &AgentState) -> Self {
        let t = Tilt::new(s.h, s.delta);
        let (sin, cos) = s.theta.sin_cos();
        let off = s.z * t.half_sum;
        Footprint {
            a: s.z * t.half_diff,
            b: s.z * s.delta.tan() * (1.0 + t.half_sum * t.half_sum).sqrt(),
            center: [s.x + cos * off, s.y + sin * off],
            theta: s.theta,
        }
    }

    /// Semi-axes of the guaranteed sensed region, eq. (9): (a − r, b − r).
    pub fn guaranteed_axes(&self, r: f64) -> [f64; 2] {
        [self.a - r, self.b - r]
    }

    /// The guaranteed sensed region C_i^gs of eq. (9): the ellipse with semi-axes a − r, b − r,
    /// the same centre and orientation; `None` when r ≥ min(a, b) (empty region).
    ///
    /// The returned [`Ellipse`] is what every later stage sees: its `f64` entries are the exact
    /// curve. Eq. (9) is not the exact erosion of C_i^s by the uncertainty disk when a ≠ b
    /// (proofs/camera-model.md).
    pub fn guaranteed_ellipse(&self, r: f64) -> Option<Ellipse> {
        let [ga, gb] = self.guaranteed_axes(r);
        if !(ga > 0.0 && gb > 0.0) {
            return None;
        }
        Ellipse::from_axes(self.center, ga, gb, self.theta).ok()
    }
}

/// The derivative of the guaranteed ellipse's boundary point with respect to each state, as an
/// affine function of u(φ) = (cos φ, sin φ): ∂q(φ)/∂X_k = `offset[k] + matrix[k]·u(φ)`, where
/// q(φ) = q_c + R(θ)·diag(a − r, b − r)·u(φ). These are the Jacobians u, v, τ, σ, μ of the
/// paper's theorem (eqs. 23–27) evaluated on ∂C_i^gs; proofs/gradient.md derives them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundaryVelocity {
    /// Constant part of ∂q/∂X_k, k in `[x, y, z, θ, h, δ]` order.
    pub offset: [[f64; 2]; 6],
    /// Row-major matrix multiplying u(φ), same order.
    pub matrix: [[[f64; 2]; 2]; 6],
}

impl BoundaryVelocity {
    /// The boundary velocities of the guaranteed ellipse of state `s` with uncertainty `r`.
    pub fn of(s: &AgentState, r: f64) -> Self {
        let t = Tilt::new(s.h, s.delta);
        let (sin, cos) = s.theta.sin_cos();
        let w = [cos, sin];
        let wp = [-sin, cos];
        let tan_d = s.delta.tan();
        let root = (1.0 + t.half_sum * t.half_sum).sqrt();
        let a = s.z * t.half_diff;
        let b = s.z * tan_d * root;
        // Derivatives of (a, b, centre offset along w) per state; note ∂(a − r)/∂z = a/z.
        let da = [0.0, 0.0, t.half_diff, 0.0, s.z * t.dsec, s.z * t.ssec];
        let dm = [0.0, 0.0, t.half_sum, 0.0, s.z * t.ssec, s.z * t.dsec]; // ∂(z·half_sum)
        let db = [
            0.0,
            0.0,
            tan_d * root,
            0.0,
            s.z * tan_d * t.half_sum * t.ssec / root,
            s.z * ((1.0 + tan_d * tan_d) * root + tan_d * t.half_sum * t.dsec / root),
        ];
        let (ga, gb) = (a - r, b - r);
        let mut offset = [[0.0; 2]; 6];
        let mut matrix = [[[0.0; 2]; 2]; 6];
        for k in 0..6 {
            offset[k] = [w[0] * dm[k], w[1] * dm[k]];
            // R(θ)·diag(da, db): columns w·da and w⊥·db.
            matrix[k] = [[w[0] * da[k], wp[0] * db[k]], [w[1] * da[k], wp[1] * db[k]]];
        }
        offset[0] = [1.0, 0.0];
        offset[1] = [0.0, 1.0];
        // θ: the centre offset turns with w, and R(θ) turns: ∂R/∂θ·diag(a − r, b − r).
        let off = s.z * t.half_sum;
        offset[3] = [wp[0] * off, wp[1] * off];
        matrix[3] = [[wp[0] * ga, -w[0] * gb], [wp[1] * ga, -w[1] * gb]];
        BoundaryVelocity { offset, matrix }
    }
}
