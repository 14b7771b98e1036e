//! The paper's partition (eqs. 14–16 and the remarks after eq. 17): cells W_i, common regions
//! W_c^l, the neutral region O, each as labelled sub-arcs of the arrangement; exact areas by
//! Green's theorem, each label's taken about a point of its own, and the objective H (eq. 17).
//! Its boundary loops are in [`super::loops`], its invariants in [`Partition::check`].
//! proofs/partition.md derives the classification rule and the area identity.

use super::density::Density;
use super::frame::Frame;
use super::integrals::{
    ArcGreen, ArcSpan, ellipse_arc_area, ellipse_arc_density, segment_area, segment_density,
};
use super::region::Region;
use super::swarm::Swarm;
use crate::arrangement::{Arrangement, Edge, Passage, Placement};
use crate::kernel::{ConicKernel, Counters, Curve, Ellipse};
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

/// How a partition is built; all give the same labels, areas, masses, pieces, common regions
/// and gradient (proofs/partition.md, tests/visible.rs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PartitionMethod {
    /// The arrangement of every guaranteed ellipse and ∂Ω: the oracle.
    Full,
    /// The arrangement of the regions not hidden by strictly better ones
    /// ([`Partition::hidden`]): its cost follows the regions that show, not all crossings.
    Visible,
    /// `Visible` when the regions are crowded (their bounding boxes cover their common box
    /// [`CROWDED`] times over or more), else `Full`: looking for hidden regions costs about one
    /// more kernel call per overlapping pair, repaid only where many regions hide.
    #[default]
    Auto,
}

/// The mean cover of the regions' common bounding box by their own boxes from which
/// [`PartitionMethod::Auto`] looks for hidden regions.
pub const CROWDED: f64 = 6.0;

impl PartitionMethod {
    /// The method used for `ellipses`: `Auto` resolved to `Visible` or `Full`.
    fn resolve(self, ellipses: &[Option<Ellipse>]) -> PartitionMethod {
        if self != PartitionMethod::Auto {
            return self;
        }
        let boxes: Vec<_> = ellipses.iter().flatten().map(|e| e.bbox()).collect();
        let span = crate::arrangement::candidates::enclosing(boxes.iter().copied());
        let area = |b: &[f64; 4]| (b[2] - b[0]) * (b[3] - b[1]);
        let cover: f64 = boxes.iter().map(area).sum();
        if boxes.len() > 1 && cover >= CROWDED * area(&span) {
            PartitionMethod::Visible
        } else {
            PartitionMethod::Full
        }
    }
}

/// The partition of Ω for one swarm configuration.
#[derive(Debug, Clone)]
pub struct Partition {
    /// The frame its geometry is in: the arrangement's coordinates are local
    /// ([`Frame::to_user`] maps them back).
    pub(crate) frame: Frame,
    /// The arrangement of the guaranteed ellipses and ∂Ω, in local coordinates.
    pub(crate) arrangement: Arrangement,
    /// For each agent, the arrangement curve of its guaranteed ellipse (`None`: empty region).
    pub(crate) curve_of_agent: Vec<Option<usize>>,
    /// For every sub-arc, the labels `[left, right]` of its two sides.
    pub(crate) sides: Vec<[Label; 2]>,
    /// Common regions, sorted by their agent lists.
    pub(crate) common: Vec<CommonRegion>,
    /// f_i per agent.
    pub(crate) quality: Vec<f64>,
    /// |W_i| per agent.
    pub(crate) cell_area: Vec<f64>,
    /// |W_c^l| per common region.
    pub(crate) common_area: Vec<f64>,
    /// |O|.
    pub(crate) neutral_area: f64,
    /// |Ω| ([`Region::area`]).
    pub(crate) region_area: f64,
    /// ∫_{W_i} φ per agent (equal to `cell_area` for φ = 1).
    pub(crate) cell_mass: Vec<f64>,
    /// ∫_{W_c^l} φ per common region.
    pub(crate) common_mass: Vec<f64>,
    /// The kernel's counters for building this partition.
    pub(crate) counters: Counters,
    /// Ω's first vertex (local): the point the neutral region's area is taken about.
    anchor: [f64; 2],
    /// How it was built.
    method: PartitionMethod,
    /// The agents whose region is hidden, increasing, with their guaranteed ellipses (local).
    pub(crate) hidden: Vec<(usize, Ellipse)>,
}

impl Partition {
    /// The frame its geometry is in: the arrangement's coordinates are local
    /// ([`Frame::to_user`] maps them back).
    pub fn frame(&self) -> Frame {
        self.frame
    }

    /// The arrangement of the guaranteed ellipses and ∂Ω, in local coordinates.
    pub fn arrangement(&self) -> &Arrangement {
        &self.arrangement
    }

    /// For each agent, the arrangement curve of its guaranteed ellipse (`None`: empty region).
    pub fn curve_of_agent(&self) -> &[Option<usize>] {
        &self.curve_of_agent
    }

    /// For every sub-arc, the labels `[left, right]` of its two sides.
    pub fn sides(&self) -> &[[Label; 2]] {
        &self.sides
    }

    /// Common regions, sorted by their agent lists.
    pub fn common(&self) -> &[CommonRegion] {
        &self.common
    }

    /// f_i per agent.
    pub fn quality(&self) -> &[f64] {
        &self.quality
    }

    /// |W_i| per agent.
    pub fn cell_area(&self) -> &[f64] {
        &self.cell_area
    }

    /// |W_c^l| per common region.
    pub fn common_area(&self) -> &[f64] {
        &self.common_area
    }

    /// |O|.
    pub fn neutral_area(&self) -> f64 {
        self.neutral_area
    }

    /// |Ω| ([`Region::area`]).
    pub fn region_area(&self) -> f64 {
        self.region_area
    }

    /// ∫_{W_i} φ per agent (equal to `cell_area` for φ = 1).
    pub fn cell_mass(&self) -> &[f64] {
        &self.cell_mass
    }

    /// ∫_{W_c^l} φ per common region.
    pub fn common_mass(&self) -> &[f64] {
        &self.common_mass
    }

    /// The kernel's counters for building this partition.
    pub fn counters(&self) -> Counters {
        self.counters
    }

    /// How it was built (`Full` or `Visible`).
    pub fn method(&self) -> PartitionMethod {
        self.method
    }

    /// The agents whose non-empty guaranteed region lies in the closure of the union of
    /// strictly better ones, increasing ([`PartitionMethod::Visible`]; empty on the full path):
    /// they are not in the arrangement (`curve_of_agent` is `None`), and their cells, common
    /// regions, masses and gradients are zero, as on the full path.
    pub fn hidden(&self) -> impl Iterator<Item = usize> + '_ {
        self.hidden.iter().map(|&(i, _)| i)
    }
}

// The arrangement knows nothing of the integrals (it is below `coverage`): the bridge from a
// sub-arc to an arc span lives here.
impl Edge {
    /// The parameter range with the cosines and sines at its ends (meaningful on an ellipse).
    pub fn span(&self) -> ArcSpan {
        ArcSpan {
            start: self.start,
            end: self.end,
            start_cs: self.cos_sin[0],
            end_cs: self.cos_sin[1],
        }
    }
}

/// A boundary integral summed per label ([`Partition::integrate`]).
struct ByLabel {
    /// Per cell W_i.
    cells: Vec<f64>,
    /// Per common region.
    commons: Vec<f64>,
    /// The neutral region.
    neutral: f64,
}

/// Every label's reference point ([`Partition::reference`]), looked up once.
struct References {
    cells: Vec<[f64; 2]>,
    commons: Vec<[f64; 2]>,
    neutral: [f64; 2],
}

impl References {
    fn new(p: &Partition) -> Self {
        References {
            cells: (0..p.quality.len())
                .map(|i| p.reference(Label::Cell(i)))
                .collect(),
            commons: (0..p.common.len())
                .map(|k| p.reference(Label::Common(k)))
                .collect(),
            neutral: p.reference(Label::Neutral),
        }
    }

    fn of(&self, label: Label) -> [f64; 2] {
        match label {
            Label::Cell(i) => self.cells[i],
            Label::Common(k) => self.commons[k],
            Label::Neutral | Label::Outside => self.neutral,
        }
    }
}

/// What a partition is built from, in one frame: `region` and `ellipses` in its local
/// coordinates, `quality` one per agent, `density` the user's (evaluated at user points).
struct Input<'a> {
    frame: Frame,
    region: &'a Region,
    ellipses: &'a [Option<Ellipse>],
    quality: Vec<f64>,
    density: &'a dyn Density,
}

/// Labels the sides of sub-arcs from the agents covering them (eqs. 14–16).
struct Labeller<'a> {
    arr: &'a Arrangement,
    quality: &'a [f64],
    /// Per curve, the best quality among its owners and how many attain it.
    tops: Vec<Top>,
    /// Whether the ellipse curves come in decreasing order of their best quality, each with an
    /// owner of a quality that is a number ([`by_quality`]).
    by_quality: bool,
    common: BTreeMap<Vec<usize>, usize>,
}

/// The best quality among some agents, how many attain it, and the first of them met.
#[derive(Debug, Clone, Copy)]
struct Top {
    best: f64,
    count: usize,
    first: usize,
}

impl Top {
    const NONE: Top = Top {
        best: f64::NEG_INFINITY,
        count: 0,
        first: 0,
    };

    /// `self` with the agents of `other` added (a quality that is not a number is never best).
    fn with(self, other: Top) -> Top {
        if other.count == 0 {
            self
        } else if other.best > self.best || (self.count == 0 && other.best == self.best) {
            other
        } else if other.best == self.best {
            Top {
                count: self.count + other.count,
                ..self
            }
        } else {
            self
        }
    }

    /// The best of `agents` with qualities `quality`.
    fn of(agents: &[usize], quality: &[f64]) -> Top {
        (agents.iter()).fold(Top::NONE, |t, &i| {
            t.with(Top {
                best: quality[i],
                count: usize::from(!quality[i].is_nan()),
                first: i,
            })
        })
    }
}

/// Whether `tops` (each curve's best quality, `None`: no owner with a quality that is a number)
/// are all numbers, in non-increasing order: then the first curve of an increasing containment
/// list carries its best quality, and the curves tied with it follow at once.
fn by_quality(mut tops: impl Iterator<Item = Option<f64>>) -> bool {
    let mut prev = f64::INFINITY;
    tops.all(|t| t.is_some_and(|f| !f.is_nan() && f <= std::mem::replace(&mut prev, f)))
}

impl Labeller<'_> {
    /// The labels `[left, right]` of every sub-arc of `arr`, and the common regions, numbered in
    /// order of their agent lists.
    fn label(arr: &Arrangement, quality: &[f64]) -> (Vec<[Label; 2]>, Vec<CommonRegion>) {
        let tops: Vec<Top> = (arr.curves.iter())
            .map(|c| Top::of(&c.owners, quality))
            .collect();
        let ellipses = arr
            .curves
            .iter()
            .filter(|c| c.region_edge.is_none())
            .count();
        let by_quality = by_quality(
            tops[..ellipses]
                .iter()
                .map(|t| (t.count > 0).then_some(t.best)),
        );
        let mut lab = Labeller {
            arr,
            quality,
            by_quality,
            tops,
            common: BTreeMap::new(),
        };
        let mut sides: Vec<[Label; 2]> = (0..arr.edges.len()).map(|e| lab.sides(e)).collect();
        let remap: BTreeMap<usize, usize> = (lab.common.values().enumerate())
            .map(|(k, &old)| (old, k))
            .collect();
        for l in sides.iter_mut().flatten() {
            if let Label::Common(k) = l {
                *k = remap[k];
            }
        }
        let common = (lab.common.into_keys())
            .map(|agents| CommonRegion {
                quality: quality[agents[0]],
                agents,
            })
            .collect();
        (sides, common)
    }

    /// The labels of the two sides of sub-arc `e`.
    fn sides(&mut self, e: usize) -> [Label; 2] {
        let arr = self.arr;
        let ed = &arr.edges[e];
        let inside = arr.inside(e);
        let top = |tops: &[Top]| {
            let tops = inside.iter().map(|&c| tops[c as usize]);
            if self.by_quality {
                // Containment lists are increasing, so their best curves come first.
                let first = tops.clone().next().map_or(f64::NAN, |t| t.best);
                (tops.take_while(|t| t.best == first)).fold(Top::NONE, Top::with)
            } else {
                tops.fold(Top::NONE, Top::with)
            }
        };
        match (ed.placement, arr.curves[ed.curve].curve) {
            (Placement::Outside, _) => [Label::Outside, Label::Outside],
            (Placement::Boundary, _) => [self.of(top(&self.tops), inside, None), Label::Outside],
            (Placement::Inside, Curve::Ellipse(_)) => {
                let right = top(&self.tops);
                let left = right.with(self.tops[ed.curve]);
                [
                    self.of(left, inside, Some(ed.curve)),
                    self.of(right, inside, None),
                ]
            }
            (Placement::Inside, Curve::Segment(_)) => unreachable!("segments lie on ∂Ω"),
        }
    }

    /// The label of the points inside exactly the curves `inside` (and `extra`), whose owners'
    /// best quality is `top`: the tied agents are collected only for a common region (rare).
    fn of(&mut self, top: Top, inside: &[u32], extra: Option<usize>) -> Label {
        match top.count {
            0 => Label::Neutral,
            1 => Label::Cell(top.first),
            _ => {
                let curves = inside.iter().map(|&c| c as usize).chain(extra);
                let mut tied: Vec<usize> = (curves.flat_map(|c| self.arr.curves[c].owners.iter()))
                    .copied()
                    .filter(|&i| self.quality[i] == top.best)
                    .collect();
                tied.sort_unstable();
                let n = self.common.len();
                Label::Common(*self.common.entry(tied).or_insert(n))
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
    /// assert!((p.cell_area()[0] - std::f64::consts::PI * r * r).abs() < 1e-12);
    /// ```
    pub fn new<K: ConicKernel + ?Sized>(swarm: &Swarm, kernel: &K) -> Partition {
        Partition::with_method(swarm, kernel, PartitionMethod::default())
    }

    /// [`Partition::new`] by the given method.
    pub fn with_method<K: ConicKernel + ?Sized>(
        swarm: &Swarm,
        kernel: &K,
        method: PartitionMethod,
    ) -> Partition {
        let (frame, region) = swarm.frame();
        let input = Input {
            frame,
            region: &region,
            ellipses: &swarm.guaranteed_ellipses_in(&frame),
            quality: (0..swarm.agents.len()).map(|i| swarm.quality(i)).collect(),
            density: &*swarm.density,
        };
        Partition::assemble(input, kernel, method)
    }

    /// The partition of `region` by the guaranteed ellipses `ellipses` (`None`: empty) with
    /// qualities `quality`, one per agent, all in the user's coordinates.
    pub fn build<K: ConicKernel + ?Sized>(
        region: &Region,
        ellipses: &[Option<Ellipse>],
        quality: Vec<f64>,
        density: &dyn Density,
        kernel: &K,
    ) -> Partition {
        let method = PartitionMethod::default();
        Partition::build_with(region, ellipses, quality, density, kernel, method)
    }

    /// [`Partition::build`] by the given method.
    pub fn build_with<K: ConicKernel + ?Sized>(
        region: &Region,
        ellipses: &[Option<Ellipse>],
        quality: Vec<f64>,
        density: &dyn Density,
        kernel: &K,
        method: PartitionMethod,
    ) -> Partition {
        let frame = Frame::identity();
        let input = Input {
            frame,
            region,
            ellipses,
            quality,
            density,
        };
        Partition::assemble(input, kernel, method)
    }

    /// Builds the partition in three steps: the arrangement of the ellipses (the hidden ones
    /// left out on the visible path) and ∂Ω, the labels of every sub-arc's sides (eqs. 14–16),
    /// the areas and masses by Green's theorem. In debug builds with a certified kernel, its
    /// invariants are checked ([`Partition::check`]).
    fn assemble<K: ConicKernel + ?Sized>(
        input: Input,
        kernel: &K,
        method: PartitionMethod,
    ) -> Partition {
        let before = kernel.counters();
        let method = method.resolve(input.ellipses);
        let hidden = match method {
            PartitionMethod::Visible => {
                super::hidden::hidden(kernel, input.ellipses, &input.quality)
            }
            _ => vec![false; input.ellipses.len()],
        };
        let mut owned: Vec<_> = (input.ellipses.iter().enumerate())
            .filter(|&(i, _)| !hidden[i])
            .filter_map(|(i, e)| e.map(|e| (e, i)))
            .collect();
        if method == PartitionMethod::Visible {
            // Curves in decreasing quality: a sub-arc's best containing curve is then the first
            // of its containment list (the Labeller and the gradient read no further).
            let q = &input.quality;
            owned.sort_by(|a, b| q[b.1].total_cmp(&q[a.1]).then(a.1.cmp(&b.1)));
        }
        let hidden = (input.ellipses.iter().enumerate())
            .filter(|&(i, _)| hidden[i])
            .filter_map(|(i, e)| e.map(|e| (i, e)))
            .collect();
        let edges = input.region.edges();
        let arrangement = Arrangement::build_unchecked(kernel, &owned, Some(&edges));
        let (sides, common) = Labeller::label(&arrangement, &input.quality);
        let mut curve_of_agent = vec![None; input.ellipses.len()];
        for (k, &(_, agent)) in owned.iter().enumerate() {
            curve_of_agent[agent] = Some(arrangement.curve_of_input[k]);
        }
        let n = input.ellipses.len();
        let mut p = Partition {
            frame: input.frame,
            arrangement,
            curve_of_agent,
            sides,
            common_area: vec![0.0; common.len()],
            common,
            quality: input.quality,
            cell_area: vec![0.0; n],
            neutral_area: 0.0,
            region_area: input.region.area(),
            cell_mass: Vec::new(),
            common_mass: Vec::new(),
            counters: Counters::default(),
            anchor: input.region.vertices()[0],
            method,
            hidden,
        };
        p.measure_areas();
        p.measure_masses(input.density);
        p.counters = kernel.counters().since(&before);
        #[cfg(debug_assertions)]
        if kernel.is_certified() {
            // A fresh kernel, so the checks are not counted as the build's work.
            if let Err(e) = p.check(&crate::kernel::Kernel::new()) {
                panic!("partition invariant violated: {e}");
            }
        }
        p
    }

    /// |W_i|, |W_c^l| and |O| by Green's theorem, each label's about its own point.
    fn measure_areas(&mut self) {
        let refs = References::new(self);
        let p = &*self;
        let area = p.integrate(&mut |e, sides| {
            let ed = &p.arrangement.edges[e];
            match &p.arrangement.curves[ed.curve].curve {
                Curve::Ellipse(el) => {
                    let green = ArcGreen::of(el, &ed.span());
                    sides.map(|label| green.about(refs.of(label)))
                }
                // The right side of a piece of ∂Ω is outside.
                Curve::Segment(_) => [p.edge_area(e, refs.of(sides[0])), 0.0],
            }
        });
        (self.cell_area, self.common_area, self.neutral_area) =
            (area.cells, area.commons, area.neutral);
    }

    /// ∫φ over each cell and common region: the areas scaled for a constant density, else
    /// boundary integrals of its x-antiderivative (in user coordinates).
    fn measure_masses(&mut self, density: &dyn Density) {
        if let Some(c) = density.constant() {
            self.cell_mass = self.cell_area.iter().map(|a| c * a).collect();
            self.common_mass = self.common_area.iter().map(|a| c * a).collect();
            return;
        }
        let local = self.frame.density(density);
        let mass = self.integrate(&mut |e, _| {
            let v = self.edge_density(e, &local);
            [v, v]
        });
        (self.cell_mass, self.common_mass) = (mass.cells, mass.commons);
    }

    /// Agent `i`'s guaranteed ellipse as the arrangement holds it (local coordinates); `None`
    /// for an empty or hidden region.
    pub fn ellipse_of_agent(&self, i: usize) -> Option<Ellipse> {
        self.curve_of_agent[i].map(|c| match self.arrangement.curves[c].curve {
            Curve::Ellipse(e) => e,
            Curve::Segment(_) => unreachable!("agents own ellipses"),
        })
    }

    /// The point the area of `label` is taken about: the centre of the ellipse of its agent (of
    /// its first tied agent for a common region), which contains it; Ω's first vertex for the
    /// neutral region.
    pub fn reference(&self, label: Label) -> [f64; 2] {
        let centre = |i: usize| self.ellipse_of_agent(i).map(|e| e.center());
        match label {
            Label::Cell(i) => centre(i),
            Label::Common(k) => centre(self.common[k].agents[0]),
            Label::Neutral | Label::Outside => None,
        }
        .unwrap_or(self.anchor)
    }

    /// ½∫((x − o) × dx) along sub-arc `e` in its direction, about o = `about`.
    pub fn edge_area(&self, e: usize, about: [f64; 2]) -> f64 {
        let ed = &self.arrangement.edges[e];
        match &self.arrangement.curves[ed.curve].curve {
            Curve::Ellipse(el) => ellipse_arc_area(el, &ed.span(), about),
            Curve::Segment(_) => {
                let [a, b] = self.end_points(e, about);
                segment_area(a, b)
            }
        }
    }

    /// The end points of sub-arc `e` (a piece of ∂Ω) relative to `about`.
    fn end_points(&self, e: usize, about: [f64; 2]) -> [[f64; 2]; 2] {
        let ed = &self.arrangement.edges[e];
        [ed.from, ed.to].map(|v| self.vertex_offset(v.expect("edges of Ω have vertices"), about))
    }

    /// Vertex `v` relative to `about`, to f64 precision: through an ellipse passing through it
    /// ([`Partition::passage_offset`]); a vertex of Ω only (no ellipse) is an exact point.
    pub fn vertex_offset(&self, v: usize, about: [f64; 2]) -> [f64; 2] {
        let vertex = &self.arrangement.vertices[v];
        vertex
            .passages
            .iter()
            .find_map(|p| self.passage_offset(v, p, about))
            .unwrap_or([vertex.point[0] - about[0], vertex.point[1] - about[1]])
    }

    /// Vertex `v` relative to `about` as seen from the ellipse of passage `pass`:
    /// (c − o) + M·u(φ) with its refined parameter there, every term as small as the ellipse
    /// when o is near it; `None` for an edge of Ω.
    pub fn passage_offset(&self, v: usize, pass: &Passage, about: [f64; 2]) -> Option<[f64; 2]> {
        let arr = &self.arrangement;
        let Curve::Ellipse(el) = &arr.curves[pass.curve].curve else {
            return None;
        };
        let cs = match (pass.leaving, pass.arriving) {
            (Some(e), _) => arr.edges[e].cos_sin[0],
            (None, Some(e)) => arr.edges[e].cos_sin[1],
            (None, None) => unreachable!("vertex {v}: a passage with no sub-arc"),
        };
        let (c, m) = (el.center(), el.matrix());
        Some([0, 1].map(|k| (c[k] - about[k]) + (m[k][0] * cs[0] + m[k][1] * cs[1])))
    }

    /// ∮ Φ dy along sub-arc `e` for density `d` (a function of local points).
    fn edge_density(&self, e: usize, d: &dyn Density) -> f64 {
        let ed = &self.arrangement.edges[e];
        match &self.arrangement.curves[ed.curve].curve {
            Curve::Ellipse(el) => ellipse_arc_density(el, ed.start, ed.end, d),
            Curve::Segment(_) => {
                let [a, b] = self.end_points(e, [0.0, 0.0]);
                segment_density(a, b, d)
            }
        }
    }

    /// Sums a boundary integral over each label: `f(e, [left, right])` gives sub-arc `e`'s
    /// integral for its left and its right label; the first is added to the left label, the
    /// second subtracted from the right one.
    fn integrate(&self, f: &mut dyn FnMut(usize, [Label; 2]) -> [f64; 2]) -> ByLabel {
        let mut sum = ByLabel {
            cells: vec![0.0; self.quality.len()],
            commons: vec![0.0; self.common.len()],
            neutral: 0.0,
        };
        for (e, &[l, r]) in self.sides.iter().enumerate() {
            if l == r {
                continue;
            }
            let v = f(e, [l, r]);
            for (label, v) in [(l, v[0]), (r, -v[1])] {
                match label {
                    Label::Cell(i) => sum.cells[i] += v,
                    Label::Common(k) => sum.commons[k] += v,
                    Label::Neutral => sum.neutral += v,
                    Label::Outside => {}
                }
            }
        }
        sum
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
    /// another region, or two agents share one footprint. Tangent regions do not overlap; a
    /// hidden region overlaps the better ones that hide it.
    pub fn regions_overlap(&self) -> bool {
        let arr = &self.arrangement;
        !self.hidden.is_empty()
            || arr.curves.iter().any(|c| c.owners.len() > 1)
            || (0..arr.edges.len()).any(|e| {
                arr.curves[arr.edges[e].curve].region_edge.is_none() && !arr.inside(e).is_empty()
            })
    }

    /// Whether every guaranteed region lies in Ω (touching ∂Ω from inside allowed).
    pub fn regions_inside(&self) -> bool {
        let arr = &self.arrangement;
        arr.edges.iter().all(|e| e.placement != Placement::Outside)
    }
}
