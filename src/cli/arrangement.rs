//! `ptzcov arrangement`: the arrangement of a list of full ellipses (no Ω), its size and the
//! time taken to build it.

use super::Failure;
use crate::arrangement::Arrangement;
use crate::io;
use crate::kernel::Kernel;
use clap::Args;
use serde::Serialize;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `ptzcov arrangement`.
#[derive(Debug, Args)]
pub struct ArrangementArgs {
    /// Ellipse list: one ellipse `cx cy a b theta` per line (centre, semi-axis a along the
    /// direction theta in radians, semi-axis b across it); blank lines and lines starting with
    /// `#` are skipped.
    pub file: PathBuf,
}

/// The size of an arrangement.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct ArrangementSize {
    /// Distinct intersection and tangency points.
    pub vertices: usize,
    /// Sub-arcs.
    pub edges: usize,
    /// Faces, the unbounded one included.
    pub faces: usize,
}

impl ArrangementSize {
    /// The size of `arr`.
    pub fn of(arr: &Arrangement) -> Self {
        ArrangementSize {
            vertices: arr.vertices.len(),
            edges: arr.edges.len(),
            faces: arr.face_count(),
        }
    }
}

/// The JSON report of `arrangement`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ArrangementReport {
    /// Vertices, edges and faces.
    #[serde(flatten)]
    pub size: ArrangementSize,
    /// Wall time of [`Arrangement::build`] alone, in seconds.
    pub seconds: f64,
}

/// Runs `arrangement`: reads the list (reporting every bad line), builds the arrangement of the
/// ellipses and prints its report.
pub fn run(args: &ArrangementArgs) -> Result<(), Failure> {
    let ellipses = io::read_ellipses(&args.file)
        .map_err(|ps| Failure::bad_input(ps.iter().map(ToString::to_string).collect()))?;
    let input: Vec<_> = ellipses.into_iter().zip(0..).collect();
    let kernel = Kernel::new();
    let start = Instant::now();
    let arr = Arrangement::build(&kernel, &input, None);
    let seconds = start.elapsed().as_secs_f64();
    let report = ArrangementReport {
        size: ArrangementSize::of(&arr),
        seconds,
    };
    super::print(&super::to_json(&report)?)
}
