//! Each region's boundary as exact arc records in user coordinates, for drawing back ends other
//! than [`super::partition`]'s SVG (the Python bindings' matplotlib paths): an elliptic arc as
//! centre, geometric semi-axes, axis angle and the parameters of its ends; a piece of ∂Ω as its
//! end points.

use crate::arrangement::HalfEdge;
use crate::coverage::{Label, Loop, Partition};
use crate::kernel::Curve;
use serde::Serialize;
use std::f64::consts::PI;

/// What a boundary arc lies on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ArcKind {
    /// A guaranteed ellipse: the point at parameter t is
    /// `center + R(angle)·(axes[0]·cos t, axes[1]·sin t)`.
    Ellipse,
    /// An edge of Ω: the point at parameter t ∈ [−1, 1] is `center + R(angle)·(axes[0]·t, 0)`
    /// (`axes[1]` is 0).
    Segment,
}

/// One sub-arc of a region's boundary, traversed with the region on its left.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BoundaryArc {
    /// Ellipse or edge of Ω.
    pub kind: ArcKind,
    /// Centre of the ellipse, or midpoint of the edge of Ω.
    pub center: [f64; 2],
    /// Geometric semi-axes σ₁ ≥ σ₂ > 0, or (half the edge's length, 0).
    pub axes: [f64; 2],
    /// Direction of the first axis, radians in [0, π).
    pub angle: f64,
    /// Parameter of the first end; an arc runs counter-clockwise on its ellipse when
    /// `end > start`, clockwise otherwise.
    pub start: f64,
    /// Parameter of the second end.
    pub end: f64,
    /// The first end point: the arrangement's vertex (to `f64` precision).
    pub from: [f64; 2],
    /// The second end point.
    pub to: [f64; 2],
}

/// One closed boundary loop of a region.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BoundaryLoop {
    /// Outer boundary (counter-clockwise) or hole (clockwise).
    pub outer: bool,
    /// Its arcs in order, each ending where the next starts.
    pub arcs: Vec<BoundaryArc>,
}

/// The boundaries of every region: each cell's and each common region's loops.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Boundaries {
    /// The loops of W_i, agent by agent (none for an empty cell).
    pub cells: Vec<Vec<BoundaryLoop>>,
    /// The loops of W_c^l, in the order of [`Partition::common`].
    pub common: Vec<Vec<BoundaryLoop>>,
}

/// The principal form of the ellipse c + M·(cos φ, sin φ): semi-axes `[σ₁, σ₂]` (σ₁ ≥ σ₂ > 0),
/// the angle in [0, π) of the σ₁ axis, and the shift β with which its point at φ is
/// c + R(angle)·diag(σ₁, σ₂)·(cos(φ + β), sin(φ + β)). `m` is row-major with det > 0; the
/// closed-form SVD M = R(α)·diag(σ₁, σ₂)·R(β') with σ₁,₂ = Q ± R, α, β' = (atan2(H, E) ±
/// atan2(G, F))/2, α then reduced to [0, π) (a half turn moves into β).
///
/// ```
/// use ptzcov::plot::arcs::principal;
/// // M = R(0.5)·diag(2, 1)·R(0.3): the point at φ is c + R(0.5)·diag(2, 1)·u(φ + 0.3).
/// let ((s, c), (s5, c5)) = (0.3f64.sin_cos(), 0.5f64.sin_cos());
/// let m = [
///     [c5 * 2.0 * c - s5 * s, -c5 * 2.0 * s - s5 * c],
///     [s5 * 2.0 * c + c5 * s, -s5 * 2.0 * s + c5 * c],
/// ];
/// let ([big, small], angle, shift) = principal(m);
/// assert!((big - 2.0).abs() < 1e-15 && (small - 1.0).abs() < 1e-15);
/// assert!((angle - 0.5).abs() < 1e-15 && (shift - 0.3).abs() < 1e-15);
/// ```
pub fn principal(m: [[f64; 2]; 2]) -> ([f64; 2], f64, f64) {
    let [[a, b], [c, d]] = m;
    let (e, f, g, h) = ((a + d) / 2.0, (a - d) / 2.0, (c + b) / 2.0, (c - b) / 2.0);
    let (q, r) = (e.hypot(h), f.hypot(g));
    let (sum, diff) = (h.atan2(e), g.atan2(f));
    let alpha = (sum + diff) / 2.0;
    let angle = alpha.rem_euclid(PI);
    let half_turns = ((alpha - angle) / PI).round();
    ([q + r, q - r], angle, (sum - diff) / 2.0 + half_turns * PI)
}

/// The parameters and points (in user coordinates) where half-edge `h` starts and ends, in its
/// direction: the arrangement's vertices, or the curve's own points for a closed curve that
/// meets nothing.
pub fn ends(p: &Partition, h: HalfEdge) -> [(f64, [f64; 2]); 2] {
    let arr = &p.arrangement;
    let ed = &arr.edges[h.edge];
    let curve = arr.curves[ed.curve].curve;
    let at = |v: Option<usize>, t: f64| {
        let local = match v {
            Some(v) => p.vertex_offset(v, [0.0, 0.0]),
            None => match curve {
                Curve::Ellipse(e) => e.point(t),
                Curve::Segment(s) => s.point(t),
            },
        };
        (t, p.frame.to_user(local))
    };
    let (a, b) = (at(ed.from, ed.start), at(ed.to, ed.end));
    if h.forward { [a, b] } else { [b, a] }
}

/// Half-edge `h` of `p` as an arc record in user coordinates.
pub fn arc_of(p: &Partition, h: HalfEdge) -> BoundaryArc {
    let [(t0, from), (t1, to)] = ends(p, h);
    match p.arrangement.curves[p.arrangement.edges[h.edge].curve].curve {
        Curve::Ellipse(e) => {
            let (axes, angle, shift) = principal(e.matrix());
            BoundaryArc {
                kind: ArcKind::Ellipse,
                center: p.frame.to_user(e.center()),
                axes,
                angle,
                start: t0 + shift,
                end: t1 + shift,
                from,
                to,
            }
        }
        Curve::Segment(s) => {
            let (p0, p1) = (p.frame.to_user(s.start()), p.frame.to_user(s.end()));
            let (dx, dy) = (p1[0] - p0[0], p1[1] - p0[1]);
            let direction = dy.atan2(dx);
            let angle = direction.rem_euclid(PI);
            // Parameter ±1 at the segment's ends, its sign flipped if the axis points back.
            let sign = if angle == direction { 1.0 } else { -1.0 };
            let along = |t: f64| sign * (2.0 * t - 1.0);
            BoundaryArc {
                kind: ArcKind::Segment,
                center: [(p0[0] + p1[0]) / 2.0, (p0[1] + p1[1]) / 2.0],
                axes: [dx.hypot(dy) / 2.0, 0.0],
                angle,
                start: along(t0),
                end: along(t1),
                from,
                to,
            }
        }
    }
}

/// The loops of `label` among `loops` as arc records.
fn loops_of(p: &Partition, loops: &[Loop], label: Label) -> Vec<BoundaryLoop> {
    loops
        .iter()
        .filter(|l| l.label == label)
        .map(|l| BoundaryLoop {
            outer: l.outer,
            arcs: l.half_edges.iter().map(|&h| arc_of(p, h)).collect(),
        })
        .collect()
}

/// Every cell's and common region's boundary loops of partition `p` ([`Partition::loops`]).
pub fn boundaries(p: &Partition, loops: &[Loop]) -> Boundaries {
    Boundaries {
        cells: (0..p.quality.len())
            .map(|i| loops_of(p, loops, Label::Cell(i)))
            .collect(),
        common: (0..p.common.len())
            .map(|k| loops_of(p, loops, Label::Common(k)))
            .collect(),
    }
}

/// A point of an arc record at parameter `t`.
pub fn point(arc: &BoundaryArc, t: f64) -> [f64; 2] {
    let (s, c) = arc.angle.sin_cos();
    let (u, v) = match arc.kind {
        ArcKind::Ellipse => (arc.axes[0] * t.cos(), arc.axes[1] * t.sin()),
        ArcKind::Segment => (arc.axes[0] * t, 0.0),
    };
    [arc.center[0] + c * u - s * v, arc.center[1] + s * u + c * v]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coverage::{Agent, AgentLimits, AgentState, CameraMode, Region, Swarm};
    use crate::kernel::{Ellipse, Kernel};

    /// Whether `e` is the ellipse of a record (for tests of the parameter shift).
    fn same_points(e: &Ellipse, arc: &BoundaryArc, shift: f64) -> f64 {
        (0..16)
            .map(|k| {
                let phi = k as f64 * 0.4 - 3.0;
                let [x, y] = e.point(phi);
                let [u, v] = point(arc, phi + shift);
                (x - u).hypot(y - v)
            })
            .fold(0.0, f64::max)
    }

    #[test]
    fn principal_form_gives_the_same_points_for_sheared_and_rotated_matrices() {
        for m in [
            [[1.0, 2.0], [0.3, 1.5]],
            [[2.0, 0.0], [0.0, 0.5]],
            [[-2.0, 0.0], [0.0, -0.5]],
            [[0.0, -1.0], [3.0, 0.0]],
            [[1.0, 0.0], [0.0, 1.0]],
            [[-0.7, 0.2], [-0.4, -1.1]],
        ] {
            let e = Ellipse::new([0.5, -1.0], m).unwrap();
            let (axes, angle, shift) = principal(m);
            assert!(axes[0] >= axes[1] && axes[1] > 0.0 && (0.0..PI).contains(&angle));
            let arc = BoundaryArc {
                kind: ArcKind::Ellipse,
                center: e.center(),
                axes,
                angle,
                start: 0.0,
                end: 1.0,
                from: [0.0; 2],
                to: [0.0; 2],
            };
            assert!(same_points(&e, &arc, shift) < 1e-14, "{m:?}");
        }
    }

    #[test]
    fn every_arc_runs_from_its_start_point_to_its_end_point_and_loops_close() {
        let omega = Region::new(vec![[1.0, 1.0], [3.0, 1.0], [3.0, 3.0], [1.0, 3.0]]).unwrap();
        let limits = AgentLimits {
            z_min: 0.3,
            z_max: 2.0,
            h_max: 0.8,
            delta_min: 0.2,
            delta_max: 0.6,
            r: 0.05,
        };
        let at = |x, y, theta| Agent {
            state: AgentState {
                x,
                y,
                z: 1.2,
                theta,
                h: 0.3,
                delta: 0.5,
            },
            limits,
        };
        let agents = vec![at(1.4, 1.5, 0.3), at(2.0, 1.8, 2.0), at(2.9, 2.9, -1.0)];
        let swarm = Swarm::new(omega, agents, CameraMode::Ptz);
        let kernel = Kernel::new();
        let p = Partition::new(&swarm, &kernel);
        let b = boundaries(&p, &p.loops(&kernel));
        let mut arcs = 0;
        for lp in b.cells.iter().chain(&b.common).flatten() {
            for (k, arc) in lp.arcs.iter().enumerate() {
                for (t, q) in [(arc.start, arc.from), (arc.end, arc.to)] {
                    let [x, y] = point(arc, t);
                    assert!((x - q[0]).hypot(y - q[1]) < 1e-12, "{arc:?}");
                }
                let next = lp.arcs[(k + 1) % lp.arcs.len()].from;
                assert!((arc.to[0] - next[0]).hypot(arc.to[1] - next[1]) < 1e-12);
                arcs += 1;
            }
        }
        assert!(b.cells.iter().all(|c| !c.is_empty()) && arcs > 6, "{b:?}");
        assert!(
            b.cells[2]
                .iter()
                .flat_map(|l| &l.arcs)
                .any(|a| a.kind == ArcKind::Segment)
        );
    }
}
