//! Launched swarms ([`launched_swarm`]): one control step, one `eval` and the full arrangement
//! of today's path, each size measured in a child process of its own so that its peak memory is
//! its own; and the bytes the full arrangement keeps per vertex and per sub-arc.

use super::{median_seconds, step};
use crate::arrangement::Arrangement;
use crate::arrangement::candidates::overlap;
use crate::cli::eval::EvalReport;
use crate::coverage::{CameraMode, Partition, Swarm};
use crate::kernel::{Ellipse, Kernel};
use crate::workload::launched_swarm;
use serde::{Deserialize, Serialize};
use std::hint::black_box;
use std::mem::{size_of, size_of_val};
use std::time::Instant;

/// The sizes `bench` measures.
pub const SIZES: [usize; 3] = [100, 1000, 5000];

/// The full arrangement is built only if its estimated size stays below this (bytes): the
/// machine's memory is shared.
pub const FULL_ARRANGEMENT_BUDGET: f64 = 2e9;

/// One launched swarm of `n` agents (seed 1, PTZ cameras).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct LaunchedTiming {
    /// Number of agents.
    pub n: usize,
    /// Median time of one control step ([`step`]: partition, H and gradient) (s).
    pub step_seconds: f64,
    /// Time of one `eval --json` report: the partition, its loops, the gradients and every
    /// agent's local view ([`EvalReport::new`]), serialised (s).
    pub eval_seconds: f64,
    /// The peak resident set (`VmHWM` of /proc/self/status) of the child process that built
    /// the swarm and ran the steps and the eval, before any full arrangement (bytes).
    pub peak_bytes: u64,
    /// Vertices of the partition's arrangement.
    pub partition_vertices: usize,
    /// Cells with area > 0.
    pub cells: usize,
    /// The full arrangement's estimated size from its P candidate pairs (meeting bounding
    /// boxes), decided before building it: at most four crossings per pair, each a vertex and
    /// two sub-arcs at the bytes of [`ArrangementBytes`], each sub-arc's containment list as
    /// long as the mean number of other boxes a box meets, 2P/n (bytes).
    pub full_arrangement_estimate_bytes: f64,
    /// Time of building the full arrangement of today's path, every crossing of every pair;
    /// `None` where the estimate exceeds [`FULL_ARRANGEMENT_BUDGET`] (s).
    pub full_arrangement_seconds: Option<f64>,
    /// Vertices of the full arrangement, where built.
    pub full_arrangement_vertices: Option<usize>,
}

/// The bytes an arrangement's records occupy, per vertex and per sub-arc: the structs, the
/// small vectors that spilled to the heap and each curve's list of its sub-arcs; apart from
/// them, each sub-arc's containment list (the curves strictly containing it), which grows with
/// the depth of the arrangement. The kernel's exact points and parameters are not counted.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct ArrangementBytes {
    /// Bytes per vertex.
    pub per_vertex: f64,
    /// Bytes per sub-arc, its containment list apart.
    pub per_edge: f64,
    /// Bytes per entry of a containment list.
    pub per_containment_entry: f64,
    /// Mean entries of a sub-arc's containment list in the arrangement measured.
    pub containment_per_edge: f64,
}

impl ArrangementBytes {
    /// The records of `arr`, counted.
    pub fn of(arr: &Arrangement) -> Self {
        use crate::arrangement::{Contact, Edge, Passage, Vertex};
        let vertices = arr.vertices();
        let heap =
            |len: usize, inline: usize, item: usize| if len > inline { len * item } else { 0 };
        let vertex_bytes: usize = vertices
            .iter()
            .map(|v| {
                size_of::<Vertex>()
                    + heap(v.passages().len(), 2, size_of::<Passage>())
                    + heap(v.contacts().len(), 1, size_of::<Contact>())
            })
            .sum();
        let edges = arr.edges().len().max(1) as f64;
        let lists = (0..arr.edges().len()).map(|e| arr.inside(e));
        let (entries, bytes) = lists.fold((0, 0), |(n, b), l| (n + l.len(), b + size_of_val(l)));
        ArrangementBytes {
            per_vertex: vertex_bytes as f64 / vertices.len().max(1) as f64,
            per_edge: (size_of::<Edge>() + size_of::<usize>()) as f64,
            per_containment_entry: bytes as f64 / entries.max(1) as f64,
            containment_per_edge: entries as f64 / edges,
        }
    }

    /// Measured on the full arrangement of a launched swarm of 100 agents.
    pub fn measure() -> Self {
        ArrangementBytes::of(&full_arrangement(&launched_swarm(100, 1, CameraMode::Ptz)))
    }
}

/// The guaranteed ellipses (local frame) of `swarm`, with their agents.
fn owned_ellipses(swarm: &Swarm) -> Vec<(Ellipse, usize)> {
    (swarm
        .guaranteed_ellipses_in(&swarm.frame().0)
        .into_iter()
        .enumerate())
    .filter_map(|(i, e)| e.map(|e| (e, i)))
    .collect()
}

/// What `eval --json` computes: the partition, its loops, the gradients and every agent's local
/// view ([`EvalReport::new`]), serialised; returns the partition.
pub fn eval(swarm: &Swarm) -> Partition {
    let kernel = Kernel::new();
    let p = Partition::new(swarm, &kernel);
    let loops = p.loops(&kernel);
    let report = EvalReport::new(swarm, &p, &loops, &kernel);
    black_box(serde_json::to_string(&report).expect("a report serialises"));
    p
}

/// Today's path: the arrangement of every guaranteed ellipse and ∂Ω, every crossing built.
pub fn full_arrangement(swarm: &Swarm) -> Arrangement {
    let region = swarm.frame().1;
    let edges = region.edges();
    Arrangement::build_unchecked(&Kernel::new(), &owned_ellipses(swarm), Some(&edges))
}

/// The full arrangement's size, estimated before it is built (see
/// [`LaunchedTiming::full_arrangement_estimate_bytes`]).
fn full_estimate(swarm: &Swarm, bytes: ArrangementBytes) -> f64 {
    let boxes: Vec<_> = owned_ellipses(swarm)
        .iter()
        .map(|(e, _)| e.bbox())
        .collect();
    let pairs: usize = (0..boxes.len())
        .map(|i| {
            (i + 1..boxes.len())
                .filter(|&j| overlap(&boxes[i], &boxes[j]))
                .count()
        })
        .sum();
    let (pairs, n) = (pairs as f64, boxes.len().max(1) as f64);
    let per_edge = bytes.per_edge + bytes.per_containment_entry * 2.0 * pairs / n;
    4.0 * pairs * (bytes.per_vertex + 2.0 * per_edge)
}

/// The peak resident set of this process (`VmHWM`), bytes; 0 where /proc is not available.
fn peak_resident() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    let field = |name: &str| {
        status
            .lines()
            .find_map(|l| l.strip_prefix(name))
            .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok())
            .map_or(0, |kb| kb * 1024)
    };
    field("VmHWM:")
}

/// Measures a launched swarm of `n` agents in this process (`ptzcov bench --launched-one N`).
pub fn measure_one(n: usize, bytes: ArrangementBytes) -> LaunchedTiming {
    let swarm = launched_swarm(n, 1, CameraMode::Ptz);
    let reps = if n >= 1000 { 3 } else { 10 };
    let step_seconds = median_seconds(reps, 0.3, || {
        black_box(step(&swarm));
    });
    let start = Instant::now();
    let p = eval(&swarm);
    let eval_seconds = start.elapsed().as_secs_f64();
    let partition_vertices = p.arrangement().vertices().len();
    let cells = p.cell_area().iter().filter(|&&a| a > 0.0).count();
    drop(p);
    let peak_bytes = peak_resident();
    let estimate = full_estimate(&swarm, bytes);
    let (mut seconds, mut vertices) = (None, None);
    if estimate <= FULL_ARRANGEMENT_BUDGET {
        let t = Instant::now();
        let arr = full_arrangement(&swarm);
        seconds = Some(t.elapsed().as_secs_f64());
        vertices = Some(arr.vertices().len());
    }
    LaunchedTiming {
        n,
        step_seconds,
        eval_seconds,
        peak_bytes,
        partition_vertices,
        cells,
        full_arrangement_estimate_bytes: estimate,
        full_arrangement_seconds: seconds,
        full_arrangement_vertices: vertices,
    }
}

/// Whether the full arrangement of `swarm` is estimated within [`FULL_ARRANGEMENT_BUDGET`].
pub fn full_fits(swarm: &Swarm, bytes: ArrangementBytes) -> bool {
    full_estimate(swarm, bytes) <= FULL_ARRANGEMENT_BUDGET
}

/// Every size of [`SIZES`], each measured by `exe bench --launched-one N` in a child process
/// (`exe`: the `ptzcov` binary), one after another (the partition leaves hidden regions out,
/// so every size fits; only the full arrangement is estimated first).
pub fn measure_all(exe: &std::path::Path) -> Result<Vec<LaunchedTiming>, String> {
    SIZES
        .iter()
        .map(|n| {
            let out = std::process::Command::new(exe)
                .args(["bench", "--launched-one", &n.to_string()])
                .output()
                .map_err(|e| format!("cannot run {}: {e}", exe.display()))?;
            if !out.status.success() {
                return Err(format!(
                    "the launched benchmark of {n} agents failed: {}",
                    String::from_utf8_lossy(&out.stderr)
                ));
            }
            serde_json::from_slice(&out.stdout)
                .map_err(|e| format!("the launched benchmark of {n} agents: {e}"))
        })
        .collect()
}
