//! The paper's partition (eqs. 14–16 and the remarks after eq. 17): cells W_i, common regions
//! W_c^l, the neutral region O, each as labelled sub-arcs of the arrangement and as closed,
//! oriented boundary loops; exact areas by Green's theorem and the objective H (eq. 17).
//! proofs/partition.md derives the classification rule and the area identity.

use super::density::Density;
use super::integrals::{ellipse_arc_area, ellipse_arc_density, segment_area, segment_density};
use super::region::Region;
use super::swarm::Swarm;
use crate::arrangement::{Arrangement, HalfEdge, Placement};
use crate::kernel::{Counters, Curve, Ellipse, Kernel};
use std::collections::BTreeMap;

/// What lies on one side of a sub-arc.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Label {
    /// Outside Ω.
    Outside,
    /// The neutral region O (eq. 18): in Ω, in no guaranteed region.
    Neutral,
    /// The cell W_i of agent i (eq. 14): its quality is strictly the highest among the covering
    /// agents.
    Cell(usize),
    /// Common region `l` (eq. 16): the highest quality is shared by two or more covering agents.
    Common(usize),
}

/// A common region W_c^l: the agents tied at the highest quality, and that quality.
#[derive(Debug, Clone, PartialEq)]
pub struct CommonRegion {
    /// The tied agents, increasing.
    pub agents: Vec<usize>,
    /// Their common quality f^l.
    pub quality: f64,
}

/// A closed boundary loop of one label, traversed with the label on its left.
#[derive(Debug, Clone, PartialEq)]
pub struct Loop {
    /// The region it bounds.
    pub label: Label,
    /// Its half-edges in order.
    pub half_edges: Vec<HalfEdge>,
    /// Outer boundary (counter-clockwise) or hole (clockwise), decided by its turning number.
    pub outer: bool,
    /// Signed area (positive for outer boundaries).
    pub area: f64,
}

/// The partition of Ω for one swarm configuration.
#[derive(Debug, Clone)]
pub struct Partition {
    /// The arrangement of the guaranteed ellipses and ∂Ω.
    pub arrangement: Arrangement,
    /// For each agent, the arrangement curve of its guaranteed ellipse (`None`: empty region).
    pub curve_of_agent: Vec<Option<usize>>,
    /// For every sub-arc, the labels `[left, right]` of its two sides.
    pub sides: Vec<[Label; 2]>,
    /// Common regions, sorted by their agent lists.
    pub common: Vec<CommonRegion>,
    /// f_i per agent.
    pub quality: Vec<f64>,
    /// |W_i| per agent.
    pub cell_area: Vec<f64>,
    /// |W_c^l| per common region.
    pub common_area: Vec<f64>,
    /// |O|.
    pub neutral_area: f64,
    /// |Ω| by the shoelace formula.
    pub region_area: f64,
    /// ∫_{W_i} φ per agent (equal to `cell_area` for φ = 1).
    pub cell_mass: Vec<f64>,
    /// ∫_{W_c^l} φ per common region.
    pub common_mass: Vec<f64>,
    /// The kernel's counters for building this partition.
    pub counters: Counters,
}

/// Labels the sides of sub-arcs from the agents covering them (eqs. 14–16).
struct Labeller<'a> {
    arr: &'a Arrangement,
    quality: &'a [f64],
    common: BTreeMap<Vec<usize>, usize>,
}

impl Labeller<'_> {
    fn label(&mut self, curves: impl Iterator<Item = usize>) -> Label {
        let mut best = f64::NEG_INFINITY;
        // Ties are rare: keep up to four agents inline.
        let mut tied: smallvec::SmallVec<[usize; 4]> = smallvec::SmallVec::new();
        for c in curves {
            for &i in &self.arr.curves[c].owners {
                let f = self.quality[i];
                if f > best {
                    best = f;
                    tied.clear();
                }
                if f == best {
                    tied.push(i);
                }
            }
        }
        match tied.len() {
            0 => Label::Neutral,
            1 => Label::Cell(tied[0]),
            _ => {
                tied.sort_unstable();
                let n = self.common.len();
                Label::Common(*self.common.entry(tied.to_vec()).or_insert(n))
            }
        }
    }
}

impl Partition {
    /// Computes the partition of `swarm`'s region with `kernel`.
    ///
    /// ```
    /// use ptzcov::coverage::{Agent, AgentLimits, AgentState, CameraMode, Partition, Region, Swarm};
    /// use ptzcov::kernel::Kernel;
    /// let omega = Region::new(vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]).unwrap();
    /// let limits = AgentLimits { z_min: 0.5, z_max: 3.0, h_max: 0.8, delta_min: 0.2, delta_max: 0.7, r: 0.1 };
    /// let state = AgentState { x: 2.0, y: 2.0, z: 1.0, theta: 0.0, h: 0.0, delta: 0.5 };
    /// let swarm = Swarm::new(omega, vec![Agent { state, limits }], CameraMode::Ptz);
    /// let p = Partition::new(&swarm, &Kernel::new());
    /// let r = 0.5f64.tan() - 0.1; // a disk of radius z·tan δ − r
    /// assert!((p.cell_area[0] - std::f64::consts::PI * r * r).abs() < 1e-12);
    /// ```
    pub fn new(swarm: &Swarm, kernel: &Kernel) -> Partition {
        let quality: Vec<f64> = (0..swarm.agents.len()).map(|i| swarm.quality(i)).collect();
        Partition::build(
            &swarm.region,
            &swarm.guaranteed_ellipses(),
            quality,
            &*swarm.density,
            kernel,
        )
    }

    /// The partition of `region` by the guaranteed ellipses `ellipses` (`None`: empty) with
    /// qualities `quality`, one per agent.
    pub fn build(
        region: &Region,
        ellipses: &[Option<Ellipse>],
        quality: Vec<f64>,
        density: &dyn Density,
        kernel: &Kernel,
    ) -> Partition {
        let before = kernel.counters();
        let input: Vec<_> = ellipses
            .iter()
            .enumerate()
            .filter_map(|(i, e)| e.map(|e| (e, i)))
            .collect();
        let edges = region.edges();
        let arrangement = Arrangement::build(kernel, &input, Some(&edges));
        let mut lab = Labeller {
            arr: &arrangement,
            quality: &quality,
            common: BTreeMap::new(),
        };
        let mut sides = Vec::with_capacity(arrangement.edges.len());
        for (k, e) in arrangement.edges.iter().enumerate() {
            let inside = arrangement.inside(k).iter().copied();
            let s = match (e.placement, arrangement.curves[e.curve].curve) {
                (Placement::Outside, _) => [Label::Outside, Label::Outside],
                (Placement::Boundary, _) => [lab.label(inside), Label::Outside],
                (Placement::Inside, Curve::Ellipse(_)) => [
                    lab.label(inside.clone().chain(std::iter::once(e.curve))),
                    lab.label(inside),
                ],
                (Placement::Inside, Curve::Segment(_)) => unreachable!("segments lie on ∂Ω"),
            };
            sides.push(s);
        }
        // Number the common regions in order of their agent lists.
        let remap: BTreeMap<usize, usize> = lab
            .common
            .values()
            .enumerate()
            .map(|(k, &old)| (old, k))
            .collect();
        let common: Vec<CommonRegion> = lab
            .common
            .keys()
            .map(|a| CommonRegion {
                agents: a.clone(),
                quality: quality[a[0]],
            })
            .collect();
        for s in sides.iter_mut() {
            for l in s.iter_mut() {
                if let Label::Common(k) = l {
                    *k = remap[k];
                }
            }
        }
        let n = ellipses.len();
        let mut curve_of_agent = vec![None; n];
        for (k, &(_, agent)) in input.iter().enumerate() {
            curve_of_agent[agent] = Some(arrangement.curve_of_input[k]);
        }
        let mut p = Partition {
            arrangement,
            curve_of_agent,
            sides,
            common,
            quality,
            cell_area: vec![0.0; n],
            common_area: Vec::new(),
            neutral_area: 0.0,
            region_area: region.area(),
            cell_mass: Vec::new(),
            common_mass: Vec::new(),
            counters: Counters::default(),
        };
        p.common_area = vec![0.0; p.common.len()];
        let area = p.integrate(&|e| p.edge_area(e));
        (p.cell_area, p.common_area, p.neutral_area) = area;
        match density.constant() {
            Some(c) => {
                p.cell_mass = p.cell_area.iter().map(|a| c * a).collect();
                p.common_mass = p.common_area.iter().map(|a| c * a).collect();
            }
            None => {
                let (cells, commons, _) = p.integrate(&|e| p.edge_density(e, density));
                (p.cell_mass, p.common_mass) = (cells, commons);
            }
        }
        p.counters = kernel.counters().since(&before);
        p
    }

    /// ½∮(x dy − y dx) along sub-arc `e`, in its direction.
    pub fn edge_area(&self, e: usize) -> f64 {
        let ed = &self.arrangement.edges[e];
        match &self.arrangement.curves[ed.curve].curve {
            Curve::Ellipse(el) => ellipse_arc_area(el, &ed.span()),
            Curve::Segment(s) => segment_area(s.point(ed.start), s.point(ed.end)),
        }
    }

    /// ∮ Φ dy along sub-arc `e` for density `d`.
    fn edge_density(&self, e: usize, d: &dyn Density) -> f64 {
        let ed = &self.arrangement.edges[e];
        match &self.arrangement.curves[ed.curve].curve {
            Curve::Ellipse(el) => ellipse_arc_density(el, ed.start, ed.end, d),
            Curve::Segment(s) => segment_density(s.point(ed.start), s.point(ed.end), d),
        }
    }

    /// Sums a boundary integral over each label: +I on a sub-arc's left, −I on its right.
    fn integrate(&self, f: &dyn Fn(usize) -> f64) -> (Vec<f64>, Vec<f64>, f64) {
        let mut cells = vec![0.0; self.quality.len()];
        let mut commons = vec![0.0; self.common.len()];
        let mut neutral = 0.0;
        for (e, [l, r]) in self.sides.iter().enumerate() {
            if l == r {
                continue;
            }
            let v = f(e);
            for (label, sign) in [(l, 1.0), (r, -1.0)] {
                match label {
                    Label::Cell(i) => cells[*i] += sign * v,
                    Label::Common(k) => commons[*k] += sign * v,
                    Label::Neutral => neutral += sign * v,
                    Label::Outside => {}
                }
            }
        }
        (cells, commons, neutral)
    }

    /// The coverage–quality objective H = Σ f_i ∫_{W_i} φ + Σ f^l ∫_{W_c^l} φ (eq. 17).
    pub fn objective(&self) -> f64 {
        let cells: f64 = self
            .cell_mass
            .iter()
            .zip(&self.quality)
            .map(|(m, f)| m * f)
            .sum();
        let commons: f64 = self
            .common_mass
            .iter()
            .zip(&self.common)
            .map(|(m, c)| m * c.quality)
            .sum();
        0.0 + cells + commons
    }

    /// |Ω \ O|: the area covered by some guaranteed region inside Ω.
    pub fn covered_area(&self) -> f64 {
        // 0.0 + …: an empty f64 sum is −0.0.
        0.0 + self.cell_area.iter().sum::<f64>() + self.common_area.iter().sum::<f64>()
    }

    /// Whether the interiors of two guaranteed regions overlap: some sub-arc lies strictly inside
    /// another region, or two agents share one footprint. Tangent regions do not overlap.
    pub fn regions_overlap(&self) -> bool {
        let arr = &self.arrangement;
        arr.curves.iter().any(|c| c.owners.len() > 1)
            || (0..arr.edges.len()).any(|e| {
                arr.curves[arr.edges[e].curve].region_edge.is_none() && !arr.inside(e).is_empty()
            })
    }

    /// Whether every guaranteed region lies in Ω (touching ∂Ω from inside allowed).
    pub fn regions_inside(&self) -> bool {
        let arr = &self.arrangement;
        arr.edges.iter().all(|e| e.placement != Placement::Outside)
    }

    /// The label on the left of a half-edge.
    pub fn left_of(&self, h: HalfEdge) -> Label {
        self.sides[h.edge][if h.forward { 0 } else { 1 }]
    }

    fn is_boundary(&self, e: usize) -> bool {
        self.sides[e][0] != self.sides[e][1]
    }

    fn target(&self, h: HalfEdge) -> Option<usize> {
        let e = &self.arrangement.edges[h.edge];
        if h.forward { e.to } else { e.from }
    }

    fn leaving(&self, v: usize) -> impl Iterator<Item = HalfEdge> + '_ {
        self.arrangement.vertices[v].passages.iter().flat_map(|p| {
            let out = p.leaving.map(|e| HalfEdge {
                edge: e,
                forward: true,
            });
            let back = p.arriving.map(|e| HalfEdge {
                edge: e,
                forward: false,
            });
            out.into_iter().chain(back)
        })
    }

    /// The boundary loops of every label inside Ω, each traversed with its label on the left.
    /// Where a region touches itself at a vertex, the next sub-arc is the first clockwise from
    /// the arrival direction in the exact order around the vertex.
    pub fn loops(&self, kernel: &Kernel) -> Vec<Loop> {
        let mut seen = vec![[false; 2]; self.sides.len()];
        let mut out = Vec::new();
        for e in 0..self.sides.len() {
            for forward in [true, false] {
                let start = HalfEdge { edge: e, forward };
                let label = self.left_of(start);
                if !self.is_boundary(e) || label == Label::Outside || seen[e][(!forward) as usize] {
                    continue;
                }
                let mut hes = Vec::new();
                let mut cur = start;
                loop {
                    seen[cur.edge][(!cur.forward) as usize] = true;
                    hes.push(cur);
                    let Some(v) = self.target(cur) else { break };
                    let next = self.next_on_boundary(kernel, v, cur, label);
                    if next == start || seen[next.edge][(!next.forward) as usize] {
                        break;
                    }
                    cur = next;
                }
                let area = hes
                    .iter()
                    .map(|h| if h.forward { 1.0 } else { -1.0 } * self.edge_area(h.edge))
                    .sum();
                let outer = self.turning(kernel, &hes) > 0.0;
                out.push(Loop {
                    label,
                    half_edges: hes,
                    outer,
                    area,
                });
            }
        }
        out
    }

    fn next_on_boundary(&self, kernel: &Kernel, v: usize, cur: HalfEdge, label: Label) -> HalfEdge {
        let ok = |h: &HalfEdge| self.is_boundary(h.edge) && self.left_of(*h) == label;
        let candidates: Vec<HalfEdge> = self.leaving(v).filter(ok).collect();
        if candidates.len() == 1 {
            return candidates[0];
        }
        let rot = self.arrangement.rotation(kernel, v);
        let i = rot
            .iter()
            .position(|h| *h == cur.twin())
            .expect("arrival is around its vertex");
        (1..rot.len())
            .map(|k| rot[(i + rot.len() - k) % rot.len()])
            .find(ok)
            .expect("a boundary continues")
    }

    /// Tangent direction of a half-edge at its start (`at_end = false`) or end.
    fn tangent(&self, h: HalfEdge, at_end: bool) -> [f64; 2] {
        let ed = &self.arrangement.edges[h.edge];
        let sign = if h.forward { 1.0 } else { -1.0 };
        match &self.arrangement.curves[ed.curve].curve {
            Curve::Ellipse(el) => {
                let phi = if at_end == h.forward {
                    ed.end
                } else {
                    ed.start
                };
                let (s, c) = phi.sin_cos();
                let m = el.matrix();
                [
                    sign * (-m[0][0] * s + m[0][1] * c),
                    sign * (-m[1][0] * s + m[1][1] * c),
                ]
            }
            Curve::Segment(sg) => {
                let (p, q) = (sg.start(), sg.end());
                [sign * (q[0] - p[0]), sign * (q[1] - p[1])]
            }
        }
    }

    /// Total turning of a closed loop: ±2π for a simple one. Arc turning is exact up to
    /// rounding; at a vertex whose turn is near ±π the sign comes from the exact vertex order.
    fn turning(&self, kernel: &Kernel, hes: &[HalfEdge]) -> f64 {
        let tau = 2.0 * std::f64::consts::PI;
        let mut total = 0.0;
        for (k, &h) in hes.iter().enumerate() {
            let ed = &self.arrangement.edges[h.edge];
            if let Curve::Ellipse(_) = self.arrangement.curves[ed.curve].curve {
                let (a, b) = (
                    self.tangent(HalfEdge { forward: true, ..h }, false),
                    self.tangent(HalfEdge { forward: true, ..h }, true),
                );
                let mut d = b[1].atan2(b[0]) - a[1].atan2(a[0]);
                let span = ed.end - ed.start;
                d += tau * ((span - d) / tau).round();
                total += if h.forward { d } else { -d };
            }
            let Some(v) = self.target(h) else { continue };
            let next = hes[(k + 1) % hes.len()];
            let (din, dout) = (self.tangent(h, true), self.tangent(next, false));
            let theta =
                (din[0] * dout[1] - din[1] * dout[0]).atan2(din[0] * dout[0] + din[1] * dout[1]);
            total += if theta.abs() <= std::f64::consts::FRAC_PI_2 {
                theta
            } else if self.arrangement.lies_below(kernel, v, h.twin(), next) {
                theta.abs()
            } else {
                -theta.abs()
            };
        }
        total
    }

    /// The number of connected pieces of each cell W_i: its outer boundary loops.
    pub fn cell_pieces(&self, loops: &[Loop]) -> Vec<usize> {
        let mut pieces = vec![0; self.quality.len()];
        for l in loops {
            if let (Label::Cell(i), true) = (l.label, l.outer) {
                pieces[i] += 1;
            }
        }
        pieces
    }
}
