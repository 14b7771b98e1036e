//! One control step's H, cell areas, masses and gradient read off the visible boundary that the
//! stacking pass records
//! ([`super::hidden::visible_boundary`]), without building an arrangement. `None` (fall back to
//! the partition) on anything it does not describe exactly: empty regions, non-finite or tied
//! qualities, identical regions, vertices of three curves (Ω's corners included), a sample on a
//! region's boundary without a strict cover, a piece touching an edge of Ω. proofs/partition.md
//! §7b proves it equal to the partition's; tests/visible.rs checks it against the full
//! arrangement.

use super::gradient::{AgentGradient, Flux, flux_over, steepest};
use super::hidden::{End, Span, visible_boundary};
use super::integrals::{ArcGreen, ArcSpan, ellipse_arc_density, segment_area, segment_density};
use super::partition::StepInput;
use super::swarm::Swarm;
use crate::arrangement::candidates::overlap;
use crate::kernel::{ConicKernel, Curve, Ellipse, IntersectionPoint, Param, SamplePoint, Side};
use std::cmp::Ordering;
use std::f64::consts::PI;

/// What one control step needs, from the visible boundary.
#[derive(Debug, Clone)]
pub struct VisibleStep {
    /// H (eq. 17).
    pub objective: f64,
    /// |W_i| per agent.
    pub cell_area: Vec<f64>,
    /// ∫_{W_i} φ per agent.
    pub cell_mass: Vec<f64>,
    /// |O|, as |Ω| minus the cells.
    pub neutral_area: f64,
    /// ∂H/∂X_i per agent.
    pub gradient: Vec<AgentGradient>,
    /// How many boundary pieces it read.
    pub pieces: usize,
}

/// The step of `swarm` from its visible boundary; `None` where it must fall back.
///
/// ```
/// use ptzcov::coverage::visible::visible_step;
/// use ptzcov::coverage::{Agent, AgentLimits, AgentState, CameraMode, Partition, PartitionMethod, Region, Swarm};
/// use ptzcov::kernel::Kernel;
/// let omega = Region::new(vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]).unwrap();
/// let limits = AgentLimits { z_min: 0.5, z_max: 3.0, h_max: 0.8, delta_min: 0.2, delta_max: 0.7, r: 0.1 };
/// let at = |x: f64, z: f64| Agent {
///     state: AgentState { x, y: 2.0, z, theta: 0.0, h: 0.0, delta: 0.5 },
///     limits,
/// };
/// let swarm = Swarm::new(omega, vec![at(2.0, 1.0), at(2.3, 1.2), at(1.8, 1.5)], CameraMode::Ptz);
/// let k = Kernel::new();
/// let v = visible_step(&swarm, &k).expect("no ties, no degenerate contact");
/// let p = Partition::with_method(&swarm, &k, PartitionMethod::Full);
/// assert!((v.objective - p.objective()).abs() < 1e-12);
/// assert!((v.cell_area[1] - p.cell_area()[1]).abs() < 1e-12);
/// ```
pub fn visible_step<K: ConicKernel + ?Sized>(swarm: &Swarm, kernel: &K) -> Option<VisibleStep> {
    visible_step_of(swarm, &StepInput::of(swarm), kernel)
}

/// [`visible_step`] from `swarm`'s frame, ellipses and qualities computed once.
pub(crate) fn visible_step_of<K: ConicKernel + ?Sized>(
    swarm: &Swarm,
    parts: &StepInput,
    kernel: &K,
) -> Option<VisibleStep> {
    let (frame, region, ellipses) = (parts.frame, &parts.region, &parts.ellipses);
    let quality = &parts.quality;
    let n = ellipses.len();
    if ellipses.iter().any(|e| e.is_none()) || quality.iter().any(|q| !q.is_finite()) {
        return None;
    }
    let mut sorted = quality.clone();
    sorted.sort_by(f64::total_cmp);
    if sorted.windows(2).any(|w| w[0] == w[1]) {
        return None;
    }
    let (hidden, rec) = visible_boundary(kernel, ellipses, quality);
    if rec.degenerate {
        return None;
    }
    let el = |i: usize| ellipses[i].expect("checked");
    let edges = region.edges();
    let corners = region.vertices();
    // Each kept ellipse's common points with each edge of Ω.
    let mut hits: Vec<Vec<(usize, IntersectionPoint)>> = vec![Vec::new(); n];
    for i in (0..n).filter(|&i| !hidden[i]) {
        let b = el(i).bbox();
        for (k, s) in edges.iter().enumerate() {
            if overlap(&b, &s.bbox()) {
                let x = kernel.intersect_segment(&el(i), s);
                hits[i].extend(x.points.into_iter().map(|p| (k, p)));
            }
        }
    }
    let rho = swarm.density.constant();
    let local = frame.density(&*swarm.density);
    let centre = |i: usize| el(i).center();
    let mut area = vec![0.0; n];
    let mut mass = vec![0.0; n];
    let mut right = vec![[0.0; 6]; n];
    // A piece between its cuts by Ω's edges lies inside or outside Ω; a sample on an edge is a
    // tangency the pieces do not describe: `None` falls back.
    let inside_omega = |sample: &SamplePoint| {
        let mut inside = true;
        for s in &edges {
            match kernel.side_at(sample, &Curve::Segment(*s)) {
                Side::On => return None,
                Side::Outside => inside = false,
                Side::Inside => {}
            }
        }
        Some(inside)
    };
    for b in &rec.pieces {
        let e = el(b.owner);
        let cuts: Vec<End> = (hits[b.owner].iter())
            .map(|(k, p)| End {
                p: p.on_first.clone(),
                by: Curve::Segment(edges[*k]),
            })
            .collect();
        if cuts.iter().any(|c| b.span.has_end(kernel, c)) {
            return None;
        }
        let inner: Vec<End> = (cuts.into_iter())
            .filter(|c| b.span.strictly_holds(kernel, c))
            .collect();
        let (parts, triple) = super::hidden::pieces(kernel, &b.span, inner);
        if triple {
            return None;
        }
        let (vel, f_i) = (swarm.boundary_velocity(b.owner), quality[b.owner]);
        let fl = Flux::of(&e, &vel);
        let m_out = b.right.map_or(0.0, |j| quality[j].max(0.0));
        let gain = (f_i - m_out).max(0.0);
        for (span, at) in parts {
            let sample = kernel.sample_point(&Curve::Ellipse(e), &at);
            if !inside_omega(&sample)? {
                continue;
            }
            let arc = arc_span(kernel, &e, &span);
            let green = ArcGreen::of(&e, &arc);
            area[b.owner] += green.about(centre(b.owner));
            if let Some(j) = b.right {
                area[j] -= green.about(centre(j));
            }
            if rho.is_none() {
                let v = ellipse_arc_density(&e, arc.start, arc.end, &local);
                mass[b.owner] += v;
                if let Some(j) = b.right {
                    mass[j] -= v;
                }
            }
            if gain > 0.0 {
                let flux = flux_over(&e, &vel, &fl, &arc, &local, rho);
                for k in 0..6 {
                    right[b.owner][k] += gain * flux[k];
                }
            }
        }
    }
    // The pieces of ∂Ω, each with the best region strictly containing it on its left.
    let kept: Vec<usize> = (0..n).filter(|&i| !hidden[i]).collect();
    let (zero, one) = (Param::segment_point(0.0), Param::segment_point(1.0));
    for (k, s) in edges.iter().enumerate() {
        let mut cross: Vec<(usize, &IntersectionPoint)> = (kept.iter())
            .flat_map(|&i| hits[i].iter().filter(|h| h.0 == k).map(move |h| (i, &h.1)))
            .collect();
        cross.sort_by(|a, b| kernel.compare(&a.1.on_second, &b.1.on_second));
        let ends_equal = |a: &Param, b: &Param| kernel.compare(a, b) == Ordering::Equal;
        if cross
            .windows(2)
            .any(|w| ends_equal(&w[0].1.on_second, &w[1].1.on_second))
            || cross
                .iter()
                .any(|c| ends_equal(&c.1.on_second, &zero) || ends_equal(&c.1.on_second, &one))
        {
            return None;
        }
        let seg = Curve::Segment(*s);
        let first_end = cross.first().map_or(&one, |c| &c.1.on_second);
        let sample = kernel.sample_point(&seg, &kernel.sample_between(&zero, first_end));
        let sb = s.bbox();
        let mut inside: Vec<usize> = (kept.iter().copied())
            .filter(|&i| {
                overlap(&el(i).bbox(), &sb)
                    && kernel.side_at(&sample, &Curve::Ellipse(el(i))) == Side::Inside
            })
            .collect();
        // End points: Ω's corners exactly, crossings through their ellipse's refined point.
        let point = |c: Option<&(usize, &IntersectionPoint)>, corner: [f64; 2], o: [f64; 2]| match c
        {
            None => [corner[0] - o[0], corner[1] - o[1]],
            Some((i, p)) => {
                let e = el(*i);
                let cs = kernel.refine(&e, &seg, &p.on_first).cos_sin;
                let (c, m) = (e.center(), e.matrix());
                [0, 1].map(|a| (c[a] - o[a]) + (m[a][0] * cs[0] + m[a][1] * cs[1]))
            }
        };
        let (v0, v1) = (corners[k], corners[(k + 1) % corners.len()]);
        for idx in 0..=cross.len() {
            if idx > 0 {
                let (i, p) = cross[idx - 1];
                if p.multiplicity % 2 == 1 {
                    match inside.iter().position(|&j| j == i) {
                        Some(pos) => {
                            inside.swap_remove(pos);
                        }
                        None => inside.push(i),
                    }
                }
            }
            let Some(&best) = inside
                .iter()
                .max_by(|&&a, &&b| quality[a].total_cmp(&quality[b]))
            else {
                continue;
            };
            let (from, to) = (idx.checked_sub(1).map(|j| &cross[j]), cross.get(idx));
            let o = centre(best);
            area[best] += segment_area(point(from, v0, o), point(to, v1, o));
            if rho.is_none() {
                let z = [0.0, 0.0];
                mass[best] += segment_density(point(from, v0, z), point(to, v1, z), &local);
            }
        }
    }
    if let Some(c) = rho {
        mass = area.iter().map(|a| c * a).collect();
    }
    let gradient = (0..n)
        .map(|i| {
            let mut r = right[i];
            let df = swarm.quality_gradient(i);
            for (k, g) in [(2usize, df[0]), (4, df[1]), (5, df[2])] {
                r[k] += g * mass[i];
            }
            AgentGradient {
                value: steepest(&r, &r),
                right: r,
                left: r,
            }
        })
        .collect();
    let objective = 0.0 + mass.iter().zip(quality).map(|(m, f)| m * f).sum::<f64>();
    Some(VisibleStep {
        objective,
        neutral_area: region.area() - area.iter().sum::<f64>(),
        cell_area: area,
        cell_mass: mass,
        gradient,
        pieces: rec.pieces.len(),
    })
}

/// The angles and end points of `span` on `e`, each end refined on `e` against its other curve.
fn arc_span<K: ConicKernel + ?Sized>(kernel: &K, e: &Ellipse, span: &Span) -> ArcSpan {
    let refine = |end: &End| kernel.refine(e, &end.by, &end.p);
    let (a, b, turn) = match span {
        Span::Whole => {
            return ArcSpan {
                start: -PI,
                end: PI,
                start_cs: [-1.0, 0.0],
                end_cs: [-1.0, 0.0],
            };
        }
        Span::Between(a, b) => (refine(a), refine(b), 0.0),
        Span::Wrapping(last, first) => (refine(last), refine(first), 2.0 * PI),
    };
    ArcSpan {
        start: a.angle,
        end: (b.angle + turn).max(a.angle),
        start_cs: a.cos_sin,
        end_cs: b.cos_sin,
    }
}
