//! The partition drawn exactly: each cell W_i and each common region W_c^l is one SVG path made
//! of its boundary loops, elliptic arcs as SVG `A` commands and pieces of ∂Ω as `L` commands,
//! with the arrangement's vertices as their end points.

use super::arcs::ends;
use super::{PathCmd, PlotError, Style, SvgCanvas, WIDTH_PX, draw_model};
use crate::coverage::{Label, Loop, Partition, Swarm};
use crate::kernel::{Curve, Ellipse};
use std::f64::consts::PI;

/// Fill of the cells W_i.
pub const CELL_FILL: &str = "#dcdcdc";
/// Fill of the common regions W_c^l, a little darker than the cells.
pub const COMMON_FILL: &str = "#b4b4b4";

/// An arc spanning at least 2π minus this is drawn as two halves. An SVG arc is placed by its end
/// points: ends that coincide draw nothing, and ends a gap ε (radians) apart let the 0.001 px
/// rounding of the written numbers shift the arc by up to ~0.0005/ε px (0.05 px at this margin).
pub const FULL_TURN_MARGIN: f64 = 1e-2;

/// The geometric semi-axes `[σ₁, σ₂]` (σ₁ ≥ σ₂ > 0) of the ellipse c + M·(cos φ, sin φ) and the
/// angle in [0, π) of the σ₁ axis: the singular values of the row-major 2×2 matrix `m` (det > 0)
/// and the direction of its first left singular vector, in closed form.
///
/// ```
/// use ptzcov::plot::partition::semi_axes;
/// let t = 0.5f64;
/// let (s, c) = t.sin_cos();
/// // M = R(t)·diag(1, 3): the long axis is the second column, at angle t + π/2.
/// let ([big, small], angle) = semi_axes([[c, -3.0 * s], [s, 3.0 * c]]);
/// assert!((big - 3.0).abs() < 1e-15 && (small - 1.0).abs() < 1e-15);
/// assert!((angle - (t + std::f64::consts::FRAC_PI_2)).abs() < 1e-15);
/// ```
pub fn semi_axes(m: [[f64; 2]; 2]) -> ([f64; 2], f64) {
    let (axes, angle, _) = super::arcs::principal(m);
    (axes, angle)
}

/// The SVG commands drawing ellipse `e` from parameter `from` to parameter `to` (either way:
/// increasing φ is counter-clockwise), ending exactly at `end` (the point at `to`, e.g. a vertex
/// of the arrangement). One `A` command, or two halves when the span reaches
/// 2π − [`FULL_TURN_MARGIN`].
///
/// ```
/// use ptzcov::kernel::Ellipse;
/// use ptzcov::plot::{PathCmd, partition::arc};
/// let e = Ellipse::from_axes([0.0, 0.0], 2.0, 1.0, 0.0).unwrap();
/// let three_quarters = arc(&e, 0.0, 1.5 * std::f64::consts::PI, [0.0, -1.0]);
/// assert!(matches!(three_quarters[..], [PathCmd::ArcTo { large_arc: true, ccw: true, .. }]));
/// assert_eq!(arc(&e, std::f64::consts::PI, -std::f64::consts::PI, [-2.0, 0.0]).len(), 2);
/// ```
pub fn arc(e: &Ellipse, from: f64, to: f64, end: [f64; 2]) -> Vec<PathCmd> {
    let (radii, rotation) = semi_axes(e.matrix());
    let span = (to - from).abs();
    let ccw = to > from;
    let piece = |large_arc, target| PathCmd::ArcTo {
        radii,
        rotation,
        large_arc,
        ccw,
        to: target,
    };
    if span >= 2.0 * PI - FULL_TURN_MARGIN {
        vec![piece(false, e.point((from + to) / 2.0)), piece(false, end)]
    } else {
        vec![piece(span > PI, end)]
    }
}

/// One boundary loop as a closed subpath, in user coordinates.
pub fn loop_path(p: &Partition, l: &Loop) -> Vec<PathCmd> {
    let mut cmds = Vec::new();
    for (k, &h) in l.half_edges.iter().enumerate() {
        let [(t0, p0), (t1, p1)] = ends(p, h);
        if k == 0 {
            cmds.push(PathCmd::MoveTo(p0));
        }
        match p.arrangement.curves[p.arrangement.edges[h.edge].curve].curve {
            Curve::Ellipse(e) => {
                let user = Ellipse::new(p.frame.to_user(e.center()), e.matrix()).unwrap_or(e);
                cmds.extend(arc(&user, t0, t1, p1))
            }
            Curve::Segment(_) => cmds.push(PathCmd::LineTo(p1)),
        }
    }
    if !cmds.is_empty() {
        cmds.push(PathCmd::Close);
    }
    cmds
}

/// Every loop of `label` (outer boundaries and holes) as one path, in the order of `loops`.
pub fn label_path(p: &Partition, loops: &[Loop], label: Label) -> Vec<PathCmd> {
    loops
        .iter()
        .filter(|l| l.label == label)
        .flat_map(|l| loop_path(p, l))
        .collect()
}

/// The drawing of partition `p` of `swarm` with its boundary loops `loops`: the cells in
/// [`CELL_FILL`] and the common regions in [`COMMON_FILL`], each one even-odd filled path with a
/// solid black boundary, in order of agent and of common region; then Ω, the dashed red
/// guaranteed ellipses and the numbered ground positions. The frame is [`super::frame`].
///
/// ```
/// use ptzcov::coverage::{Agent, AgentLimits, AgentState, CameraMode, Partition, Region, Swarm};
/// use ptzcov::kernel::Kernel;
/// let omega = Region::new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]).unwrap();
/// let limits =
///     AgentLimits { z_min: 0.3, z_max: 2.0, h_max: 0.8, delta_min: 0.2, delta_max: 0.6, r: 0.05 };
/// let state = AgentState { x: 1.0, y: 1.0, z: 1.0, theta: 0.0, h: 0.1, delta: 0.4 };
/// let swarm = Swarm::new(omega, vec![Agent { state, limits }], CameraMode::Ptz);
/// let kernel = Kernel::new();
/// let p = Partition::new(&swarm, &kernel);
/// let svg = ptzcov::plot::partition::draw(&swarm, &p, &p.loops(&kernel)).unwrap();
/// // The cell: one ellipse meeting nothing, drawn as two half arcs, under the dashed ellipse.
/// assert_eq!(svg.matches(r##"fill="#dcdcdc""##).count(), 1);
/// assert_eq!(svg.matches(" A").count(), 4);
/// ```
pub fn draw(swarm: &Swarm, p: &Partition, loops: &[Loop]) -> Result<String, PlotError> {
    draw_with_tracks(swarm, p, loops, &[])
}

/// Colour of the ground tracks.
pub const TRACK_COLOR: &str = "blue";

/// [`draw`] with each agent's ground track over a simulation (its positions q(t), in order) as a
/// blue polyline over the cells, under Ω, the guaranteed ellipses and the ground positions.
pub fn draw_with_tracks(
    swarm: &Swarm,
    p: &Partition,
    loops: &[Loop],
    tracks: &[Vec<[f64; 2]>],
) -> Result<String, PlotError> {
    let mut canvas = SvgCanvas::new(super::frame(swarm), WIDTH_PX)?;
    let regions = (0..p.quality.len())
        .map(|i| (Label::Cell(i), CELL_FILL))
        .chain((0..p.common.len()).map(|k| (Label::Common(k), COMMON_FILL)));
    for (label, fill) in regions {
        let cmds = label_path(p, loops, label);
        if !cmds.is_empty() {
            let style = Style::stroke("black", 1.0).filled(fill).even_odd();
            canvas.path(&cmds, &style);
        }
    }
    for track in tracks {
        canvas.polyline(track, &Style::stroke(TRACK_COLOR, 1.2));
    }
    draw_model(&mut canvas, swarm);
    Ok(canvas.finish())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn semi_axes_of_rotated_diagonal_matrices() {
        for k in 0..16 {
            let t = k as f64 * 0.4 - 3.0;
            let (s, c) = t.sin_cos();
            for [a, b] in [[2.0, 0.5], [0.5, 2.0], [1.0, 1.0]] {
                let ([big, small], angle) = semi_axes([[a * c, -b * s], [a * s, b * c]]);
                assert!((big - a.max(b)).abs() < 1e-14 && (small - a.min(b)).abs() < 1e-14);
                if a != b {
                    // The long axis is column 0 (a > b) or column 1, up to a half turn.
                    let long = if a > b { t } else { t + PI / 2.0 };
                    let d = (angle - long).rem_euclid(PI);
                    assert!(d.min(PI - d) < 1e-14, "{t} {a} {b}: {angle}");
                }
            }
        }
        // A sheared matrix: σ₁σ₂ = det and σ₁² + σ₂² = ‖M‖²_F.
        let m = [[1.0, 2.0], [0.3, 1.5]];
        let ([s1, s2], _) = semi_axes(m);
        assert!((s1 * s2 - 0.9).abs() < 1e-14);
        assert!((s1 * s1 + s2 * s2 - (1.0 + 4.0 + 0.09 + 2.25)).abs() < 1e-13);
    }

    #[test]
    fn arc_flags_follow_span_and_direction() {
        let e = Ellipse::from_axes([1.0, 1.0], 2.0, 1.0, 0.3).unwrap();
        let flags = |from: f64, to: f64| -> Vec<(bool, bool)> {
            arc(&e, from, to, e.point(to))
                .iter()
                .map(|c| match *c {
                    PathCmd::ArcTo { large_arc, ccw, .. } => (large_arc, ccw),
                    _ => panic!("not an arc"),
                })
                .collect()
        };
        assert_eq!(flags(0.0, 1.0), [(false, true)]);
        assert_eq!(flags(1.0, 0.0), [(false, false)]);
        assert_eq!(flags(0.0, 4.0), [(true, true)]);
        assert_eq!(flags(4.0, 0.0), [(true, false)]);
        assert_eq!(flags(-PI, PI), [(false, true); 2]);
        assert_eq!(flags(PI, -PI), [(false, false); 2]);
    }
}
