//! What exactness costs and what it buys: each kernel's time on random pairs and on an
//! arrangement of 1000 ellipses, next to the degenerate arrangements it gets wrong (vertex or
//! face count) among the pair fixtures and the ellipse lists of `tests/data/pairs/cases/`.

use super::fixtures;
use super::median_seconds;
use crate::arrangement::Arrangement;
use crate::kernel::{ConicKernel, Ellipse};
use serde::Serialize;
use std::hint::black_box;
use std::panic::{AssertUnwindSafe, catch_unwind};

/// One kernel measured.
#[derive(Debug, Clone, Serialize)]
pub struct KernelReport {
    /// The kernel's name (`certified`, `float`).
    pub kernel: &'static str,
    /// Median time of one intersection of a random ellipse pair (ns).
    pub pair_ns: f64,
    /// Median time of the arrangement of 1000 random ellipses (s).
    pub arrangement_1000_seconds: f64,
    /// How many degenerate arrangements were built.
    pub degenerate_arrangements: usize,
    /// The names of those it got wrong: a vertex count other than the fixture's number of
    /// common points, a vertex or face count other than the certified kernel's, or a panic.
    pub wrong: Vec<String>,
}

/// A degenerate arrangement: its ellipses and, for a pair fixture, its true number of vertices.
#[derive(Debug, Clone)]
pub struct DegenerateCase {
    /// The fixture's file name without `.txt`.
    pub name: String,
    /// The ellipses.
    pub ellipses: Vec<Ellipse>,
    /// The number of distinct common points, where the fixture records it.
    pub vertices: Option<usize>,
}

/// The pair fixtures and the ellipse lists of `tests/data/pairs/cases/`.
pub fn degenerate_cases() -> Result<Vec<DegenerateCase>, String> {
    let dir = fixtures::dir();
    let mut cases: Vec<DegenerateCase> = fixtures::all_in(&dir)?
        .into_iter()
        .map(|f| DegenerateCase {
            vertices: Some(f.multiplicities.len()),
            ellipses: vec![f.a, f.b],
            name: f.name,
        })
        .collect();
    for path in fixtures::text_files(&dir.join("cases"))? {
        let ellipses = crate::io::read_ellipses(&path).map_err(|p| format!("{p:?}"))?;
        let name = path.file_stem().unwrap_or_default().to_string_lossy();
        cases.push(DegenerateCase {
            name: format!("cases/{name}"),
            ellipses,
            vertices: None,
        });
    }
    Ok(cases)
}

/// The vertex and face counts of the arrangement of `ellipses` under `kernel`, or `None` if the
/// build panicked (a plain kernel's inconsistent answers can break its combinatorics).
pub fn counts<K: ConicKernel + ?Sized>(kernel: &K, ellipses: &[Ellipse]) -> Option<[usize; 2]> {
    let input: Vec<_> = ellipses.iter().copied().zip(0..).collect();
    catch_unwind(AssertUnwindSafe(|| {
        let a = Arrangement::build(kernel, &input, None);
        [a.vertices.len(), a.face_count()]
    }))
    .ok()
}

/// The cases `kernel` gets wrong, against the fixtures' truth and `reference` (the certified
/// kernel's counts, case by case). Panic messages are silenced meanwhile.
pub fn wrong_cases<K: ConicKernel + ?Sized>(
    kernel: &K,
    cases: &[DegenerateCase],
    reference: &[Option<[usize; 2]>],
) -> Vec<String> {
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let wrong = cases
        .iter()
        .zip(reference)
        .filter(|(c, r)| {
            let got = counts(kernel, &c.ellipses);
            got.is_none()
                || got != **r
                || c.vertices.is_some_and(|v| got.is_some_and(|g| g[0] != v))
        })
        .map(|(c, _)| c.name.clone())
        .collect();
    std::panic::set_hook(hook);
    wrong
}

/// Measures `kernel` on `pairs`, on the arrangement of `input` and on `cases`.
pub fn measure<K: ConicKernel>(
    kernel: &K,
    pairs: &[(Ellipse, Ellipse)],
    input: &[(Ellipse, usize)],
    cases: &[DegenerateCase],
    reference: &[Option<[usize; 2]>],
) -> KernelReport {
    let per_batch = median_seconds(15, 0.5, || {
        for (a, b) in pairs {
            black_box(kernel.intersect_ellipses(a, b));
        }
    });
    KernelReport {
        kernel: kernel.name(),
        pair_ns: per_batch / pairs.len().max(1) as f64 * 1e9,
        arrangement_1000_seconds: median_seconds(15, 0.3, || {
            black_box(Arrangement::build(kernel, input, None));
        }),
        degenerate_arrangements: cases.len(),
        wrong: wrong_cases(kernel, cases, reference),
    }
}
