//! A small deterministic SVG writer. Shapes are given in world coordinates (y up) and mapped to
//! pixels (y down) by one scale and offset; every number is written with three decimals of a
//! pixel, trailing zeros removed, so the same drawing gives the same bytes.

use std::fmt::{self, Write};

/// Margin around the world box, in pixels.
const MARGIN_PX: f64 = 10.0;

/// How a shape is stroked and filled. Colours and dash patterns are SVG attribute values.
#[derive(Debug, Clone, PartialEq)]
pub struct Style {
    /// Stroke colour, or `"none"`.
    pub stroke: String,
    /// Stroke width in pixels.
    pub stroke_width: f64,
    /// SVG dash array in pixels, e.g. `"6 4"`; `None` for a solid line.
    pub dash: Option<String>,
    /// Fill colour, or `"none"`.
    pub fill: String,
    /// Fill by the even-odd rule rather than SVG's default non-zero winding rule.
    pub even_odd: bool,
}

impl Style {
    /// A solid stroke of `color`, `width` pixels wide, without fill.
    pub fn stroke(color: &str, width: f64) -> Self {
        Style {
            stroke: color.into(),
            stroke_width: width,
            dash: None,
            fill: "none".into(),
            even_odd: false,
        }
    }

    /// A fill of `color` without stroke.
    pub fn fill(color: &str) -> Self {
        Style {
            stroke: "none".into(),
            stroke_width: 0.0,
            dash: None,
            fill: color.into(),
            even_odd: false,
        }
    }

    /// This style with the stroke dashed by `pattern` (an SVG dash array in pixels).
    pub fn dashed(self, pattern: &str) -> Self {
        Style {
            dash: Some(pattern.into()),
            ..self
        }
    }

    /// This style filled with `color`.
    pub fn filled(self, color: &str) -> Self {
        Style {
            fill: color.into(),
            ..self
        }
    }

    /// This style filled by the even-odd rule, so that a subpath inside another is a hole
    /// whatever the orientations.
    pub fn even_odd(self) -> Self {
        Style {
            even_odd: true,
            ..self
        }
    }
}

/// Which point of a text its position gives, along the baseline.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    /// Where the text starts.
    Start,
    /// Its middle.
    Middle,
    /// Where it ends.
    End,
}

/// One command of a path, in world coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathCmd {
    /// Start a new subpath at the point.
    MoveTo([f64; 2]),
    /// Straight line to the point.
    LineTo([f64; 2]),
    /// Elliptic arc to `to` along the ellipse with semi-axes `radii`, the first at angle `rotation`
    /// (radians, counter-clockwise); `ccw` picks the counter-clockwise arc, `large_arc` the one
    /// longer than half the ellipse.
    ArcTo {
        /// Semi-axes, world units.
        radii: [f64; 2],
        /// Angle of the first semi-axis, radians.
        rotation: f64,
        /// Take the arc longer than half the ellipse.
        large_arc: bool,
        /// Run counter-clockwise (in world coordinates, y up).
        ccw: bool,
        /// End point.
        to: [f64; 2],
    },
    /// Close the subpath.
    Close,
}

/// Why a canvas could not be set up.
#[derive(Debug, Clone, PartialEq)]
pub struct PlotError(String);

impl PlotError {
    /// An error saying `message`.
    pub(crate) fn new(message: impl Into<String>) -> Self {
        PlotError(message.into())
    }
}

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for PlotError {}

/// An SVG drawing of a world box `[xmin, ymin, xmax, ymax]`, `width_px` wide with a 10 px margin;
/// the height follows from the box's aspect ratio.
///
/// ```
/// use ptzcov::plot::{PathCmd, Style, SvgCanvas};
/// let mut c = SvgCanvas::new([0.0, 0.0, 2.0, 1.0], 220.0).unwrap();
/// assert_eq!(c.to_screen([0.0, 1.0]), [10.0, 10.0]); // y up: the top-left corner
/// let line = [PathCmd::MoveTo([0.0, 0.0]), PathCmd::LineTo([2.0, 1.0])];
/// c.path(&line, &Style::stroke("black", 1.0));
/// let svg = c.finish();
/// assert!(svg.contains(r#"<path d="M10 110 L210 10""#));
/// ```
#[derive(Debug, Clone)]
pub struct SvgCanvas {
    origin: [f64; 2],
    scale: f64,
    size: [f64; 2],
    body: String,
}

/// A number as written: three decimals, trailing zeros dropped, no `-0`.
fn num(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

/// `text` with the five XML special characters escaped.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

impl SvgCanvas {
    /// A canvas for the world box `bbox = [xmin, ymin, xmax, ymax]`; fails unless the box is
    /// finite with positive width and height and `width_px` leaves room inside the margins.
    pub fn new(bbox: [f64; 4], width_px: f64) -> Result<Self, PlotError> {
        let [xmin, ymin, xmax, ymax] = bbox;
        let (w, h) = (xmax - xmin, ymax - ymin);
        if !(w.is_finite() && h.is_finite() && w > 0.0 && h > 0.0) {
            return Err(PlotError::new(format!(
                "the world box {bbox:?} is empty or not finite"
            )));
        }
        if !(width_px.is_finite() && width_px > 2.0 * MARGIN_PX) {
            return Err(PlotError::new(format!(
                "a width of {width_px} px leaves no room to draw"
            )));
        }
        let scale = (width_px - 2.0 * MARGIN_PX) / w;
        Ok(SvgCanvas {
            origin: [xmin, ymax],
            scale,
            size: [width_px, h * scale + 2.0 * MARGIN_PX],
            body: String::new(),
        })
    }

    /// Pixels per world unit.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The pixel position of world point `p`.
    pub fn to_screen(&self, p: [f64; 2]) -> [f64; 2] {
        [
            MARGIN_PX + (p[0] - self.origin[0]) * self.scale,
            MARGIN_PX + (self.origin[1] - p[1]) * self.scale,
        ]
    }

    fn point(&self, p: [f64; 2]) -> String {
        let [x, y] = self.to_screen(p);
        format!("{} {}", num(x), num(y))
    }

    fn element(&mut self, tag: &str, geometry: &str, style: &Style) {
        let mut attrs = format!(
            r#" fill="{}" stroke="{}" stroke-width="{}""#,
            escape(&style.fill),
            escape(&style.stroke),
            num(style.stroke_width)
        );
        if let Some(dash) = &style.dash {
            let _ = write!(attrs, r#" stroke-dasharray="{}""#, escape(dash));
        }
        if style.even_odd {
            attrs.push_str(r#" fill-rule="evenodd""#);
        }
        let _ = writeln!(self.body, "<{tag} {geometry}{attrs}/>");
    }

    /// A path of world-coordinate commands. World arcs become SVG `A` commands: the reflection
    /// y ↦ −y turns the rotation to −rotation and counter-clockwise to SVG sweep-flag 0.
    pub fn path(&mut self, cmds: &[PathCmd], style: &Style) {
        let parts: Vec<String> = cmds
            .iter()
            .map(|c| match *c {
                PathCmd::MoveTo(p) => format!("M{}", self.point(p)),
                PathCmd::LineTo(p) => format!("L{}", self.point(p)),
                PathCmd::ArcTo {
                    radii,
                    rotation,
                    large_arc,
                    ccw,
                    to,
                } => format!(
                    "A{} {} {} {} {} {}",
                    num(radii[0] * self.scale),
                    num(radii[1] * self.scale),
                    num(-rotation.to_degrees()),
                    u8::from(large_arc),
                    u8::from(!ccw),
                    self.point(to)
                ),
                PathCmd::Close => "Z".into(),
            })
            .collect();
        self.element("path", &format!(r#"d="{}""#, parts.join(" ")), style);
    }

    /// A closed polygon through world points.
    pub fn polygon(&mut self, points: &[[f64; 2]], style: &Style) {
        self.element("polygon", &self.points(points), style);
    }

    /// An open polyline through world points.
    pub fn polyline(&mut self, points: &[[f64; 2]], style: &Style) {
        self.element("polyline", &self.points(points), style);
    }

    fn points(&self, points: &[[f64; 2]]) -> String {
        let list: Vec<String> = points
            .iter()
            .map(|&p| self.point(p).replace(' ', ","))
            .collect();
        format!(r#"points="{}""#, list.join(" "))
    }

    /// The ellipse with centre `center`, semi-axes `axes` (world units), the first at angle
    /// `theta`, as a path of two counter-clockwise half arcs (`A` commands).
    pub fn ellipse_path(&mut self, center: [f64; 2], axes: [f64; 2], theta: f64, style: &Style) {
        let (s, c) = theta.sin_cos();
        let end = |sign: f64| {
            [
                center[0] + sign * axes[0] * c,
                center[1] + sign * axes[0] * s,
            ]
        };
        let arc = |to| PathCmd::ArcTo {
            radii: axes,
            rotation: theta,
            large_arc: false,
            ccw: true,
            to,
        };
        let cmds = [
            PathCmd::MoveTo(end(1.0)),
            arc(end(-1.0)),
            arc(end(1.0)),
            PathCmd::Close,
        ];
        self.path(&cmds, style);
    }

    /// A circle at world point `center` with a radius in pixels (a marker: it does not scale).
    pub fn circle(&mut self, center: [f64; 2], radius_px: f64, style: &Style) {
        let [x, y] = self.to_screen(center);
        let geometry = format!(r#"cx="{}" cy="{}" r="{}""#, num(x), num(y), num(radius_px));
        self.element("circle", &geometry, style);
    }

    /// Black text with its baseline starting at world point `at`, `size_px` high.
    pub fn text(&mut self, at: [f64; 2], size_px: f64, text: &str) {
        self.text_anchored(at, size_px, text, Anchor::Start);
    }

    /// Black text `size_px` high on the baseline through world point `at`, which is where the
    /// text starts, its middle or where it ends, as `anchor` says.
    pub fn text_anchored(&mut self, at: [f64; 2], size_px: f64, text: &str, anchor: Anchor) {
        let [x, y] = self.to_screen(at);
        let anchor = match anchor {
            Anchor::Start => "",
            Anchor::Middle => r#" text-anchor="middle""#,
            Anchor::End => r#" text-anchor="end""#,
        };
        let _ = writeln!(
            self.body,
            r#"<text x="{}" y="{}" font-family="sans-serif" font-size="{}"{anchor}>{}</text>"#,
            num(x),
            num(y),
            num(size_px),
            escape(text)
        );
    }

    /// The finished SVG document, on a white background.
    pub fn finish(self) -> String {
        let [w, h] = [num(self.size[0]), num(self.size[1])];
        format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" \
             viewBox=\"0 0 {w} {h}\">\n\
             <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{}</svg>\n",
            self.body
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_have_one_spelling() {
        assert_eq!(num(100.0), "100");
        assert_eq!(num(-0.0001), "0");
        assert_eq!(num(1.23456), "1.235");
        assert_eq!(num(-2.5), "-2.5");
    }

    #[test]
    fn ellipse_arcs_are_reflected() {
        let mut c = SvgCanvas::new([0.0, 0.0, 4.0, 4.0], 420.0).unwrap();
        let theta = 30f64.to_radians();
        c.ellipse_path(
            [2.0, 2.0],
            [1.0, 0.5],
            theta,
            &Style::stroke("red", 1.0).dashed("6 4"),
        );
        let svg = c.finish();
        // Centre (2, 2) is pixel (210, 210); the axis end (2 + cos 30°, 2 + sin 30°) lies up-right.
        let start = format!(
            "M{} {}",
            num(210.0 + 100.0 * theta.cos()),
            num(210.0 - 50.0)
        );
        assert!(svg.contains(&start), "{svg}");
        assert!(svg.contains("A100 50 -30 0 0 "), "{svg}");
        assert!(
            svg.contains(r#"fill="none" stroke="red" stroke-width="1" stroke-dasharray="6 4""#)
        );
    }

    #[test]
    fn empty_boxes_are_refused() {
        assert!(SvgCanvas::new([0.0, 0.0, 0.0, 1.0], 100.0).is_err());
        assert!(SvgCanvas::new([0.0, 0.0, 1.0, f64::NAN], 100.0).is_err());
        assert!(SvgCanvas::new([0.0, 0.0, 1.0, 1.0], 20.0).is_err());
        assert_eq!(escape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
    }
}
