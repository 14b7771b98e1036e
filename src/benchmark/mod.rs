//! Quick timings for scripts (`ptzcov bench --json`): medians of repeated runs of the kernel, the
//! arrangement, the full control step, and the paper's polygon-clipping method on the same
//! scenarios; and the plain floating-point kernel next to the certified one ([`kernels`]). The
//! criterion benchmarks in `benches/` measure the same workloads more carefully.

pub mod fixtures;
pub mod kernels;
pub mod launched;

use crate::arrangement::Arrangement;
use crate::arrangement::candidates::overlapping_pairs;
use crate::certify;
use crate::coverage::baseline::polygon_partition;
use crate::coverage::{Partition, Swarm, gradient};
use crate::kernel::{ConicKernel, Ellipse, FloatKernel, Kernel, Predicate};
use crate::workload::{random_ellipses, random_swarm};
use kernels::KernelReport;
use launched::{ArrangementBytes, LaunchedTiming};
use serde::Serialize;
use std::hint::black_box;
use std::time::Instant;

/// One timing of a size-`n` workload.
#[derive(Debug, Clone, Serialize)]
pub struct Timing {
    /// Number of ellipses or agents.
    pub n: usize,
    /// Median wall time of one run (s).
    pub seconds: f64,
}

/// The certified step against the plain one on one workload, timed alternately in the same run
/// ([`median_seconds_alternated`]).
#[derive(Debug, Clone, Serialize)]
pub struct CertifiedTiming {
    /// Number of agents.
    pub n: usize,
    /// Median time of the certified step: the plain step plus the enclosures of H, the areas
    /// and the gradient ([`certified_step`]) (s).
    pub seconds: f64,
    /// Median time of the plain step ([`step`]) (s).
    pub plain_seconds: f64,
}

/// The polygon method against the exact one on one scenario, timed in the same run.
#[derive(Debug, Clone, Serialize)]
pub struct Baseline {
    /// Scenario name.
    pub scenario: String,
    /// Vertices per ellipse polygon.
    pub vertices: usize,
    /// Median time of H by polygon clipping (s).
    pub seconds: f64,
    /// Median time of the exact step (arrangement, partition, H and gradient) (s).
    pub exact_seconds: f64,
    /// |H_polygon − H_exact| / H_exact.
    pub rel_error: f64,
}

/// The report of `ptzcov bench --json`.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    /// Median time of one intersection of a random ellipse pair (ns).
    pub kernel_pair_ns: f64,
    /// Arrangement construction for n = 10, 100, 300, 1000, 10000 ellipses.
    pub arrangement: Vec<Timing>,
    /// The full control step for n = 100, 1000, 10000 agents (n = 6 is case study II).
    pub step: Vec<Timing>,
    /// The polygon method on the case studies with 120 and 1000 vertices per ellipse.
    pub polygon_baseline: Vec<Baseline>,
    /// Fraction of random ellipse pairs that needed the exact path.
    pub exact_fallback_fraction: f64,
    /// The certified and the plain floating-point kernel on the same random pairs, the same
    /// 1000-ellipse arrangement and the degenerate arrangements.
    pub kernels: Vec<KernelReport>,
    /// The certified step against the plain one: the case studies, then n = 100 and 1000.
    pub certified_step: Vec<CertifiedTiming>,
    /// Swarms launched from one spot, n = 100, 1000, 5000, each measured in a child process
    /// ([`launched::measure_all`]; empty until the caller adds them).
    pub launched: Vec<LaunchedTiming>,
    /// The full arrangement's records per vertex and per sub-arc (launched swarm of 100).
    pub arrangement_bytes: ArrangementBytes,
}

/// The median of `reps` timings of `f` (at least one run, and at least `min_seconds` in all).
pub fn median_seconds(reps: usize, min_seconds: f64, mut f: impl FnMut()) -> f64 {
    let [m] = medians(reps, min_seconds, [&mut f]);
    m
}

/// The medians of `reps` timings each of `f` and `g`, run alternately (at least once each and
/// `min_seconds` in all) so that a drifting load weighs on both alike.
pub fn median_seconds_alternated(
    reps: usize,
    min_seconds: f64,
    mut f: impl FnMut(),
    mut g: impl FnMut(),
) -> [f64; 2] {
    medians(reps, min_seconds, [&mut f, &mut g])
}

/// The median time of each of `runs`, run in turn `reps` times (at least once, and for at least
/// `min_seconds` in all, at most 10 000 rounds).
fn medians<const N: usize>(
    reps: usize,
    min_seconds: f64,
    mut runs: [&mut dyn FnMut(); N],
) -> [f64; N] {
    let mut times: [Vec<f64>; N] = std::array::from_fn(|_| Vec::new());
    let start = Instant::now();
    while times[0].len() < reps.max(1) || start.elapsed().as_secs_f64() < min_seconds {
        for (run, t) in runs.iter_mut().zip(&mut times) {
            let s = Instant::now();
            run();
            t.push(s.elapsed().as_secs_f64());
        }
        if times[0].len() >= 10_000 {
            break;
        }
    }
    times.map(|mut t| {
        t.sort_by(f64::total_cmp);
        t[t.len() / 2]
    })
}

/// One control step as the simulator takes it (`sim::View`: the visible step on crowded swarms
/// under the exact law, proofs/partition.md §7b, else the partition), H and the gradient.
pub fn step(swarm: &Swarm) -> f64 {
    let view = crate::sim::View::of(swarm, &Kernel::new(), crate::coverage::Law::Exact);
    black_box(view.gradient(swarm, crate::coverage::Law::Exact));
    view.objective()
}

/// One certified control step: [`step`], then the enclosures of H, the areas and the gradient
/// ([`certify::enclose`]); returns H's enclosure (`[0, 0]` if not certified).
pub fn certified_step(swarm: &Swarm) -> [f64; 2] {
    let p = Partition::new(swarm, &Kernel::new());
    black_box(gradient(&p, swarm));
    certify::enclose(&p, swarm).h.unwrap_or([0.0; 2])
}

/// The certified step against the plain one on the case studies and random swarms of 100 and
/// 1000 agents.
pub fn certified_steps(case_studies: &[(String, Swarm)]) -> Vec<CertifiedTiming> {
    let swarms: Vec<Swarm> = case_studies
        .iter()
        .map(|(_, s)| s.clone())
        .chain([100usize, 1000].map(|n| random_swarm(n, 1)))
        .collect();
    swarms
        .iter()
        .map(|s| {
            let reps = if s.agents.len() >= 1000 { 5 } else { 15 };
            let [plain_seconds, seconds] = median_seconds_alternated(
                reps,
                0.6,
                || {
                    black_box(step(s));
                },
                || {
                    black_box(certified_step(s));
                },
            );
            CertifiedTiming {
                n: s.agents.len(),
                seconds,
                plain_seconds,
            }
        })
        .collect()
}

/// Random ellipse pairs as the arrangement meets them: the pairs of the benchmark generator's
/// ellipses whose bounding boxes overlap (most of them cross, some are disjoint or nested).
pub fn random_pairs(ellipses: usize, seed: u64) -> Vec<(Ellipse, Ellipse)> {
    let e = random_ellipses(ellipses, seed);
    let boxes: Vec<_> = e.iter().map(Ellipse::bbox).collect();
    overlapping_pairs(&boxes)
        .into_iter()
        .map(|(i, j)| (e[i], e[j]))
        .collect()
}

/// Runs the quick benchmarks on `case_studies` (name and swarm); about 25 s in release. An error
/// if the degenerate fixtures cannot be read.
pub fn quick(case_studies: &[(String, Swarm)]) -> Result<Report, String> {
    let pairs = random_pairs(1000, 7);
    let k = Kernel::new();
    let per_batch = median_seconds(15, 0.5, || {
        for (a, b) in &pairs {
            black_box(k.intersect_ellipses(a, b));
        }
    });
    let c = k.counters();
    let kernel_pair_ns = per_batch / pairs.len() as f64 * 1e9;
    let exact_fallback_fraction = c.exact(Predicate::Pair) as f64
        / (c.exact(Predicate::Pair) + c.filter(Predicate::Pair)).max(1) as f64;
    let arrangement = [10usize, 100, 300, 1000, 10000]
        .iter()
        .map(|&n| {
            let input: Vec<_> = random_ellipses(n, 1)
                .into_iter()
                .enumerate()
                .map(|(i, e)| (e, i))
                .collect();
            let reps = if n >= 10000 { 5 } else { 15 };
            let seconds = median_seconds(reps, 0.3, || {
                black_box(Arrangement::build(&Kernel::new(), &input, None));
            });
            Timing { n, seconds }
        })
        .collect();
    let mut step_timings: Vec<Timing> = case_studies
        .iter()
        .map(|(_, s)| Timing {
            n: s.agents.len(),
            seconds: median_seconds(50, 0.3, || {
                black_box(step(s));
            }),
        })
        .collect();
    step_timings.extend([100usize, 1000, 10000].iter().map(|&n| {
        let s = random_swarm(n, 1);
        let reps = if n >= 10000 { 5 } else { 15 };
        Timing {
            n,
            seconds: median_seconds(reps, 0.3, || {
                black_box(step(&s));
            }),
        }
    }));
    let mut polygon_baseline = Vec::new();
    for (name, s) in case_studies {
        let exact = step(s);
        for vertices in [120usize, 1000] {
            let seconds = median_seconds(5, 0.3, || {
                black_box(polygon_partition(s, vertices));
            });
            let exact_seconds = median_seconds(50, 0.3, || {
                black_box(step(s));
            });
            let h = polygon_partition(s, vertices).h;
            polygon_baseline.push(Baseline {
                scenario: name.clone(),
                vertices,
                seconds,
                exact_seconds,
                rel_error: (h - exact).abs() / exact.abs().max(f64::MIN_POSITIVE),
            });
        }
    }
    let cases = kernels::degenerate_cases()?;
    let reference: Vec<_> = cases
        .iter()
        .map(|c| kernels::counts(&Kernel::new(), &c.ellipses))
        .collect();
    let input: Vec<_> = random_ellipses(1000, 1).into_iter().zip(0..).collect();
    let kernels = vec![
        kernels::measure(&Kernel::new(), &pairs, &input, &cases, &reference),
        kernels::measure(&FloatKernel::new(), &pairs, &input, &cases, &reference),
    ];
    Ok(Report {
        kernel_pair_ns,
        arrangement,
        step: step_timings,
        polygon_baseline,
        exact_fallback_fraction,
        kernels,
        certified_step: certified_steps(case_studies),
        launched: Vec::new(),
        arrangement_bytes: ArrangementBytes::measure(),
    })
}
