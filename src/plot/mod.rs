//! Drawings of a swarm in the paper's style (section V): Ω in black, the boundaries of the
//! guaranteed sensed regions dashed red, the agents' ground positions as black dots.

pub mod svg;

pub use svg::{PathCmd, PlotError, Style, SvgCanvas};

use crate::coverage::Swarm;

/// Width of a configuration drawing, in pixels.
pub const WIDTH_PX: f64 = 600.0;

/// The configuration of `swarm`: Ω, each guaranteed ellipse of eq. (9) (none where it is empty)
/// and each ground position q_i. The frame holds Ω and every guaranteed ellipse.
///
/// ```
/// use ptzcov::coverage::{Agent, AgentLimits, AgentState, CameraMode, Region, Swarm};
/// let omega = Region::new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]).unwrap();
/// let limits =
///     AgentLimits { z_min: 0.3, z_max: 2.0, h_max: 0.8, delta_min: 0.2, delta_max: 0.6, r: 0.05 };
/// let state = AgentState { x: 1.0, y: 1.0, z: 1.0, theta: 0.0, h: 0.1, delta: 0.4 };
/// let swarm = Swarm::new(omega, vec![Agent { state, limits }], CameraMode::Ptz);
/// let svg = ptzcov::plot::configuration(&swarm).unwrap();
/// assert_eq!(svg.matches(" A").count(), 2); // one ellipse, two half arcs
/// ```
pub fn configuration(swarm: &Swarm) -> Result<String, PlotError> {
    // Each non-empty guaranteed region with the footprint it is drawn from.
    let regions: Vec<_> = swarm
        .agents
        .iter()
        .filter_map(|a| {
            a.guaranteed_ellipse()
                .map(|e| (e, a.footprint(), a.limits.r))
        })
        .collect();
    let frame = regions.iter().fold(swarm.region.bbox(), |b, (e, _, _)| {
        let [x0, y0, x1, y1] = e.bbox();
        [b[0].min(x0), b[1].min(y0), b[2].max(x1), b[3].max(y1)]
    });
    let mut canvas = SvgCanvas::new(frame, WIDTH_PX)?;
    canvas.polygon(swarm.region.vertices(), &Style::stroke("black", 1.5));
    let dashed_red = Style::stroke("red", 1.2).dashed("6 4");
    for (_, f, r) in &regions {
        canvas.ellipse_path(f.center, f.guaranteed_axes(*r), f.theta, &dashed_red);
    }
    for a in &swarm.agents {
        canvas.circle([a.state.x, a.state.y], 2.5, &Style::fill("black"));
    }
    Ok(canvas.finish())
}
