//! Line charts, e.g. H(t) of the paper's Figures 3 and 5: curves over a framed plot area with
//! ticks at round numbers, axis labels and a legend above the plot. Deterministic like every
//! drawing of [`super::svg`].

use super::{Anchor, PlotError, Style, SvgCanvas};

/// Size of a chart, in pixels.
pub const SIZE_PX: [f64; 2] = [600.0, 400.0];
/// The plot area inside the chart, in pixels from the chart's lower-left corner (y up):
/// `[left, bottom, right, top]`. Room is left for tick labels, axis labels and the legend.
const PLOT: [f64; 4] = [80.0, 50.0, 580.0, 350.0];
/// Tick marks stick out this far, in pixels.
const TICK_PX: f64 = 5.0;
/// Text height, in pixels.
const FONT_PX: f64 = 12.0;

/// One curve: its legend label, its points `[x, y]` and how it is stroked.
#[derive(Debug, Clone, PartialEq)]
pub struct Series<'a> {
    /// The legend's text.
    pub label: &'a str,
    /// The points, joined in order.
    pub points: &'a [[f64; 2]],
    /// Stroke (and dash pattern) of the curve.
    pub style: Style,
}

/// Tick positions covering `[lo, hi]` with their labels: a round step of 1, 2 or 5 times a power
/// of ten giving about five intervals, the range widened to whole steps. A flat range is widened
/// around its value. Where no round step exists in floating point (a range of a few subnormal
/// numbers, or one too wide to subtract) the ticks are the two ends.
fn ticks(lo: f64, hi: f64) -> Vec<(f64, String)> {
    let (lo, hi) = if hi > lo {
        (lo, hi)
    } else {
        // A flat curve: a range around it (|lo| itself where a tenth of it underflows).
        let pad = match 0.1 * lo.abs() {
            _ if lo == 0.0 => 1.0,
            p if p > 0.0 => p,
            _ => lo.abs(),
        };
        (lo - pad, hi + pad)
    };
    let raw = (hi - lo) / 5.0;
    let power = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * power)
        .find(|&s| s >= raw)
        .unwrap_or(10.0 * power);
    let (first, last) = ((lo / step).floor(), (hi / step).ceil());
    let round = power.is_normal() && step.is_finite() && (last - first) <= 20.0;
    if !round {
        return vec![(lo, exponent_label(lo)), (hi, exponent_label(hi))];
    }
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    let at = |k: f64| k * step;
    let tick = |v: f64| {
        let text = if decimals > 6 || v.abs() >= 1e9 {
            exponent_label(v)
        } else {
            label(v, decimals)
        };
        (v, text)
    };
    (first as i64..=last as i64)
        .map(|k| tick(at(k as f64)))
        .collect()
}

/// `v` in exponent form with at most four significant digits, e.g. `2.5e-7`.
fn exponent_label(v: f64) -> String {
    let s = format!("{v:.3e}");
    match s.split_once('e') {
        Some((m, e)) if m.contains('.') => {
            let m = m.trim_end_matches('0').trim_end_matches('.');
            format!("{m}e{e}")
        }
        _ => s,
    }
}

/// `v` with `decimals` decimals, never `-0`.
fn label(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    if s.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        s.trim_start_matches('-').into()
    } else {
        s
    }
}

/// The smallest and largest of `values`, or an error if there are none or one is not finite.
fn range(values: impl Iterator<Item = f64>) -> Result<[f64; 2], PlotError> {
    let mut r = [f64::INFINITY, f64::NEG_INFINITY];
    for v in values {
        if !v.is_finite() {
            return Err(PlotError::new(format!("cannot plot the value {v}")));
        }
        r = [r[0].min(v), r[1].max(v)];
    }
    if r[0] > r[1] {
        return Err(PlotError::new("no points to plot"));
    }
    Ok(r)
}

/// A chart of `series` with axis labels `x_label` and `y_label`: a framed plot area, ticks with
/// numbers on both axes, and the legend (a sample of each curve's stroke and its label) above the
/// plot, right-aligned. Fails if there is no point or a coordinate is not finite.
///
/// ```
/// use ptzcov::plot::{Style, chart::{Series, line_chart}};
/// let h = [[0.0, 0.5], [30.0, 1.2], [60.0, 1.3]];
/// let curve = Series { label: "PTZ", points: &h, style: Style::stroke("black", 1.5) };
/// let svg = line_chart(&[curve], "t (s)", "H").unwrap();
/// assert!(svg.contains(">t (s)</text>") && svg.contains(">PTZ</text>"));
/// assert!(svg.contains(">60</text>") && svg.contains(">1.2</text>")); // round ticks
/// ```
pub fn line_chart(series: &[Series], x_label: &str, y_label: &str) -> Result<String, PlotError> {
    let points = || series.iter().flat_map(|s| s.points.iter());
    let xs = {
        let [lo, hi] = range(points().map(|p| p[0]))?;
        ticks(lo, hi)
    };
    let ys = {
        let [lo, hi] = range(points().map(|p| p[1]))?;
        ticks(lo, hi)
    };
    let [x0, x1] = [xs[0].0, xs[xs.len() - 1].0];
    let [left, bottom, right, top] = PLOT;
    let px = |x: f64| left + fraction(x, x0, x1) * (right - left);
    let py = y_scale(&ys);
    let mut c = framed()?;
    let axis = Style::stroke("black", 1.0);
    for (x, text) in &xs {
        let at = px(*x);
        c.polyline(&[[at, bottom], [at, bottom - TICK_PX]], &axis);
        let base = [at, bottom - TICK_PX - FONT_PX];
        c.text_anchored(base, FONT_PX, text, Anchor::Middle);
    }
    y_axis(&mut c, &ys, &py, y_label);
    let x_axis_label = [(left + right) / 2.0, bottom - TICK_PX - 2.5 * FONT_PX];
    c.text_anchored(x_axis_label, FONT_PX, x_label, Anchor::Middle);

    for s in series {
        let line: Vec<[f64; 2]> = s.points.iter().map(|p| [px(p[0]), py(p[1])]).collect();
        c.polyline(&line, &s.style);
    }
    // The legend, right to left: each label ends where the next sample begins.
    let (baseline, mut end) = (top + 15.0, right);
    for s in series.iter().rev() {
        let sample_end = legend_label(&mut c, [end, baseline], s.label);
        let middle = baseline + FONT_PX / 3.0;
        c.polyline(
            &[[sample_end - 30.0, middle], [sample_end, middle]],
            &s.style,
        );
        end = sample_end - 30.0 - 20.0;
    }
    Ok(c.finish())
}

/// `(v − a)/(b − a)`, halved first so that neither difference overflows, whatever the range.
fn fraction(v: f64, a: f64, b: f64) -> f64 {
    (0.5 * v - 0.5 * a) / (0.5 * b - 0.5 * a)
}

/// The pixel height of `y` on an axis with ticks `ys`.
fn y_scale(ys: &[(f64, String)]) -> impl Fn(f64) -> f64 {
    let [y0, y1] = [ys[0].0, ys[ys.len() - 1].0];
    let [_, bottom, _, top] = PLOT;
    move |y| bottom + fraction(y, y0, y1) * (top - bottom)
}

/// A chart's canvas with the plot area framed: a world box in pixels (y up) 20 px smaller than
/// the chart, since the canvas adds a 10 px margin.
fn framed() -> Result<SvgCanvas, PlotError> {
    let mut c = SvgCanvas::new([0.0, 0.0, SIZE_PX[0] - 20.0, SIZE_PX[1] - 20.0], SIZE_PX[0])?;
    let [left, bottom, right, top] = PLOT;
    let frame = [[left, bottom], [right, bottom], [right, top], [left, top]];
    c.polygon(&frame, &Style::stroke("black", 1.0));
    Ok(c)
}

/// The y axis: ticks `ys` at heights `py`, their numbers and the axis label.
fn y_axis(c: &mut SvgCanvas, ys: &[(f64, String)], py: &dyn Fn(f64) -> f64, y_label: &str) {
    let [left, bottom, _, top] = PLOT;
    let axis = Style::stroke("black", 1.0);
    for (y, text) in ys {
        let at = py(*y);
        c.polyline(&[[left, at], [left - TICK_PX, at]], &axis);
        let base = [left - TICK_PX - 3.0, at - FONT_PX / 3.0];
        c.text_anchored(base, FONT_PX, text, Anchor::End);
    }
    let y_axis_label = [left - 60.0, (bottom + top) / 2.0 - FONT_PX / 3.0];
    c.text_anchored(y_axis_label, FONT_PX, y_label, Anchor::Middle);
}

/// A legend entry's label ending at `at`; returns where its 30 px sample ends, 6 px before it
/// (about 0.6 em per character of a sans-serif font).
fn legend_label(c: &mut SvgCanvas, at: [f64; 2], label: &str) -> f64 {
    c.text_anchored(at, FONT_PX, label, Anchor::End);
    at[0] - 0.6 * FONT_PX * label.chars().count() as f64 - 6.0
}

/// One series of bars: its legend label, one value per group, and its fill.
#[derive(Debug, Clone, PartialEq)]
pub struct Bars<'a> {
    /// The legend's text.
    pub label: &'a str,
    /// One value per group, in the groups' order.
    pub values: &'a [f64],
    /// Fill (and stroke) of the bars.
    pub style: Style,
}

/// A grouped bar chart: for each of `groups` (named under the x axis), one bar per series side
/// by side, rising from 0 (or falling, for a negative value); ticks and `y_label` on the y axis
/// and the legend, one entry per line, in the plot's upper-left corner. Fails if there is no
/// value, one is not finite, or a series has not one value per group.
///
/// ```
/// use ptzcov::plot::{Style, chart::{Bars, bar_chart}};
/// let (a, b) = ([0.6, 0.9], [0.5, 0.7]);
/// let series = [
///     Bars { label: "paper", values: &a, style: Style::fill("grey") },
///     Bars { label: "exact", values: &b, style: Style::fill("black") },
/// ];
/// let svg = bar_chart(&["I", "II"], &series, "area").unwrap();
/// assert_eq!(svg.matches("<polygon").count(), 1 + 4 + 2); // frame, bars, legend swatches
/// assert!(svg.contains(">II</text>") && svg.contains(">exact</text>"));
/// ```
pub fn bar_chart(groups: &[&str], series: &[Bars], y_label: &str) -> Result<String, PlotError> {
    if let Some(s) = series.iter().find(|s| s.values.len() != groups.len()) {
        return Err(PlotError::new(format!(
            "the series {} has {} values for {} groups",
            s.label,
            s.values.len(),
            groups.len()
        )));
    }
    let values = series.iter().flat_map(|s| s.values.iter().copied());
    let [lo, hi] = range(values.chain([0.0]))?;
    if series.is_empty() || groups.is_empty() {
        return Err(PlotError::new("no bars to plot"));
    }
    // Headroom above the bars for the legend's lines.
    let ys = ticks(lo, hi + 0.09 * series.len() as f64 * hi.abs());
    let py = y_scale(&ys);
    let mut c = framed()?;
    y_axis(&mut c, &ys, &py, y_label);
    let [left, bottom, right, top] = PLOT;
    let group_px = (right - left) / groups.len() as f64;
    let bar_px = 0.8 * group_px / series.len() as f64;
    for (g, name) in groups.iter().enumerate() {
        let start = left + (g as f64 + 0.1) * group_px;
        for (k, s) in series.iter().enumerate() {
            let (x0, x1) = (start + k as f64 * bar_px, start + (k as f64 + 0.9) * bar_px);
            let (y0, y1) = (py(0.0), py(s.values[g]));
            c.polygon(&[[x0, y0], [x1, y0], [x1, y1], [x0, y1]], &s.style);
        }
        let label = [
            left + (g as f64 + 0.5) * group_px,
            bottom - TICK_PX - FONT_PX,
        ];
        c.text_anchored(label, FONT_PX, name, Anchor::Middle);
    }
    for (k, s) in series.iter().enumerate() {
        let baseline = top - (k as f64 + 1.5) * (FONT_PX + 4.0);
        let swatch = [left + 10.0, left + 22.0];
        let [y0, y1] = [baseline, baseline + FONT_PX * 0.8];
        let corners = [
            [swatch[0], y0],
            [swatch[1], y0],
            [swatch[1], y1],
            [swatch[0], y1],
        ];
        c.polygon(&corners, &s.style);
        c.text_anchored([swatch[1] + 6.0, baseline], FONT_PX, s.label, Anchor::Start);
    }
    Ok(c.finish())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn positions(t: &[(f64, String)]) -> Vec<f64> {
        t.iter().map(|(v, _)| *v).collect()
    }

    #[test]
    fn ticks_are_round_and_cover_the_range() {
        assert_eq!(positions(&ticks(0.0, 60.0)), [0.0, 20.0, 40.0, 60.0]);
        assert_eq!(positions(&ticks(0.0, 2.0)), [0.0, 0.5, 1.0, 1.5, 2.0]);
        let t = ticks(0.31, 1.47);
        assert_eq!(t[1].1, "0.5");
        assert!(t[0].0 <= 0.31 && t.last().unwrap().0 >= 1.47 && t.len() <= 8);
        let flat = positions(&ticks(2.0, 2.0));
        assert!(flat[0] < 2.0 && *flat.last().unwrap() > 2.0);
        assert_eq!(label(-0.0001, 2), "0.00");
        assert_eq!(label(-1.5, 1), "-1.5");
    }

    #[test]
    fn ticks_of_extreme_ranges_are_finite_and_labelled() {
        for (lo, hi) in [
            (1e-323, 1e-323),
            (0.0, 5e-324),
            (1e-310, 3e-310),
            (-1.7e308, 1.7e308),
            (1e300, 1e300),
            (0.0, 1e-7),
        ] {
            let t = ticks(lo, hi);
            assert!(t.len() >= 2 && t[0].0 <= lo && t.last().unwrap().0 >= hi);
            assert!(t.iter().all(|(v, s)| v.is_finite() && !s.is_empty()));
            assert!(t.windows(2).all(|w| w[0].0 < w[1].0), "{lo} {hi}: {t:?}");
        }
        assert_eq!(ticks(0.0, 1e-7)[1].1, "2e-8");
        assert_eq!(exponent_label(2.5e-324), "4.941e-324");
    }

    #[test]
    fn nothing_to_plot_is_an_error() {
        assert!(line_chart(&[], "t", "H").is_err());
        let bad = [[0.0, f64::NAN]];
        let s = Series {
            label: "x",
            points: &bad,
            style: Style::stroke("black", 1.0),
        };
        assert!(line_chart(&[s], "t", "H").is_err());
    }
}
