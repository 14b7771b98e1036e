//! The sensing ellipse C_i^s of a state: the paper's eqs. (4)–(6), or the exact section of the
//! camera's view cone by the ground plane (proofs/camera-model.md §1–2, §5). Both share the
//! semi-axis a along w and the centre q_c, which eqs. (4) and (6) give exactly; they differ in b.

use super::AgentState;
use crate::kernel::Ellipse;

/// Which footprint a swarm uses: the scenario spelling `"paper"` (eq. 5, the default) or
/// `"exact"` (the cone–ground section).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FootprintModel {
    /// Eqs. (4)–(6) as printed: b = z tan δ √(1 + S²).
    #[default]
    Paper,
    /// The exact cone–plane ellipse: b = z sin δ / √(cos(h + δ) cos(h − δ)).
    Exact,
}

impl FootprintModel {
    /// The scenario-file spelling, `"paper"` or `"exact"`.
    pub fn name(&self) -> &'static str {
        match self {
            FootprintModel::Paper => "paper",
            FootprintModel::Exact => "exact",
        }
    }

    /// The footprint of `s`.
    ///
    /// ```
    /// use ptzcov::coverage::{AgentState, FootprintModel};
    /// let s = AgentState { x: 0.0, y: 0.0, z: 1.0, theta: 0.0, h: 0.8, delta: 0.5 };
    /// let (paper, exact) = (FootprintModel::Paper.footprint(&s), FootprintModel::Exact.footprint(&s));
    /// assert_eq!((paper.a, paper.center), (exact.a, exact.center));
    /// assert!((exact.b - 0.94838).abs() < 1e-5 && (paper.b - 1.19998).abs() < 1e-5);
    /// ```
    pub fn footprint(&self, s: &AgentState) -> Footprint {
        let j = self.jet(s);
        let (sin, cos) = s.theta.sin_cos();
        Footprint {
            a: j.a,
            b: j.b,
            center: [s.x + cos * j.offset, s.y + sin * j.offset],
            theta: s.theta,
        }
    }

    /// The semi-axes and the centre's offset along w, with their derivatives in (z, h, δ).
    pub fn jet(&self, s: &AgentState) -> FootprintJet {
        let t = Tilt::new(s.h, s.delta);
        let z = s.z;
        let a = z * t.half_diff;
        let offset = z * t.half_sum;
        let da = [t.half_diff, z * t.dsec, z * t.ssec];
        let doffset = [t.half_sum, z * t.ssec, z * t.dsec];
        let (b, db) = match self {
            FootprintModel::Paper => {
                let tan_d = s.delta.tan();
                let root = (1.0 + t.half_sum * t.half_sum).sqrt();
                let db = [
                    tan_d * root,
                    z * tan_d * t.half_sum * t.ssec / root,
                    z * ((1.0 + tan_d * tan_d) * root + tan_d * t.half_sum * t.dsec / root),
                ];
                (z * tan_d * root, db)
            }
            FootprintModel::Exact => {
                // A = cos(h+δ)cos(h−δ); ∂ln b/∂h = S and ∂ln b/∂δ = cot δ + D (§5).
                let root = ((s.h + s.delta).cos() * (s.h - s.delta).cos()).sqrt();
                let (sin_d, cos_d) = s.delta.sin_cos();
                let b = z * sin_d / root;
                let db = [
                    sin_d / root,
                    b * t.half_sum,
                    z * cos_d / root + b * t.half_diff,
                ];
                (b, db)
            }
        };
        FootprintJet {
            a,
            b,
            offset,
            da,
            db,
            doffset,
        }
    }
}

/// A footprint's semi-axes a (along w) and b, and the offset m of its centre along w
/// (q_c = q + m·w), with their derivatives with respect to (z, h, δ); x, y and θ move the
/// footprint rigidly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FootprintJet {
    /// Semi-axis along w.
    pub a: f64,
    /// Semi-axis across w.
    pub b: f64,
    /// Centre offset m along w.
    pub offset: f64,
    /// (∂a/∂z, ∂a/∂h, ∂a/∂δ).
    pub da: [f64; 3],
    /// (∂b/∂z, ∂b/∂h, ∂b/∂δ).
    pub db: [f64; 3],
    /// (∂m/∂z, ∂m/∂h, ∂m/∂δ).
    pub doffset: [f64; 3],
}

/// The sensing ellipse C_i^s: semi-axes `a` (along w) and `b`, centre q_c, pan θ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Footprint {
    /// Semi-axis along w, eq. (4): a = z/2 [tan(h + δ) − tan(h − δ)].
    pub a: f64,
    /// Semi-axis across w: eq. (5), b = z tan δ √(1 + ((tan(h + δ) + tan(h − δ))/2)²), in the
    /// paper's model.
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
    /// The paper's sensing ellipse of a state, eqs. (2)–(6) ([`FootprintModel::Paper`]).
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
        FootprintModel::Paper.footprint(s)
    }

    /// Semi-axes of the paper's guaranteed sensed region, eq. (9): (a − r, b − r).
    pub fn guaranteed_axes(&self, r: f64) -> [f64; 2] {
        [self.a - r, self.b - r]
    }

    /// The guaranteed sensed region C_i^gs of eq. (9): the ellipse with semi-axes a − r, b − r,
    /// the same centre and orientation; `None` when r ≥ min(a, b) (empty region).
    ///
    /// The returned [`Ellipse`] is what every later stage sees: its `f64` entries are the exact
    /// curve. Eq. (9) is not the exact erosion of C_i^s by the uncertainty disk when a ≠ b
    /// (proofs/camera-model.md); [`super::GuaranteedModel::Inscribed`] is.
    pub fn guaranteed_ellipse(&self, r: f64) -> Option<Ellipse> {
        self.ellipse_with_axes(self.guaranteed_axes(r))
    }

    /// The ellipse with this footprint's centre and orientation and semi-axes `axes` (along w,
    /// across w); `None` unless both are positive.
    pub fn ellipse_with_axes(&self, [ga, gb]: [f64; 2]) -> Option<Ellipse> {
        if !(ga > 0.0 && gb > 0.0) {
            return None;
        }
        Ellipse::from_axes(self.center, ga, gb, self.theta).ok()
    }
}
