//! Drawings of a swarm in the paper's style (section V): Ω in black, the boundaries of the
//! guaranteed sensed regions dashed red, the agents' ground positions as black dots; and, in
//! [`partition`], the cells and common regions drawn exactly from their boundary loops; in
//! [`arcs`], those loops as exact arc records for other drawing back ends; in [`chart`], line
//! charts such as H(t).

pub mod arcs;
pub mod chart;
pub mod partition;
pub mod svg;

pub use svg::{Anchor, PathCmd, PlotError, Style, SvgCanvas};

use crate::coverage::Swarm;

/// Width of a configuration drawing, in pixels.
pub const WIDTH_PX: f64 = 600.0;

/// The world box of a drawing of `swarm`: Ω and every non-empty guaranteed ellipse.
pub fn frame(swarm: &Swarm) -> [f64; 4] {
    swarm
        .guaranteed_ellipses()
        .iter()
        .flatten()
        .fold(swarm.region.bbox(), |b, e| {
            let [x0, y0, x1, y1] = e.bbox();
            [b[0].min(x0), b[1].min(y0), b[2].max(x1), b[3].max(y1)]
        })
}

/// The configuration of `swarm`: Ω, each guaranteed ellipse of eq. (9) (none where it is empty)
/// and each ground position q_i with its index. The frame is [`frame`].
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
    let mut canvas = SvgCanvas::new(frame(swarm), WIDTH_PX)?;
    draw_model(&mut canvas, swarm);
    Ok(canvas.finish())
}

/// Draws Ω, the dashed red guaranteed ellipses and the numbered ground positions: the layer on
/// top of every drawing.
fn draw_model(canvas: &mut SvgCanvas, swarm: &Swarm) {
    canvas.polygon(swarm.region.vertices(), &Style::stroke("black", 1.5));
    let dashed_red = Style::stroke("red", 1.2).dashed("6 4");
    for i in 0..swarm.agents.len() {
        if let (Some(axes), Some(_)) = (swarm.guaranteed_axes(i), swarm.guaranteed_ellipse(i)) {
            let f = swarm.footprint(i);
            canvas.ellipse_path(f.center, axes, f.theta, &dashed_red);
        }
    }
    // Labels sit 4 px right of and above their dot.
    let offset = 4.0 / canvas.scale();
    for (i, a) in swarm.agents.iter().enumerate() {
        let q = [a.state.x, a.state.y];
        canvas.circle(q, 2.5, &Style::fill("black"));
        canvas.text([q[0] + offset, q[1] + offset], 10.0, &i.to_string());
    }
}
