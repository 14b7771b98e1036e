//! Builds the partition of the paper's case study II and reads its cells, common regions, the
//! neutral region and H (eq. 17), then the gradient ∂H/∂X_i of each agent (eqs. 18–22).
//!
//! `cargo run --example partition [SCENARIO.json]`

use ptzcov::coverage::Label;
use ptzcov::kernel::Predicate;
use ptzcov::{ConicKernel, Kernel, Partition, gradient};
use std::path::PathBuf;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/case_study_II.json")
        });
    let scenario = ptzcov::io::load_scenario(&path)?;
    let swarm = &scenario.swarm;
    let kernel = Kernel::new();
    let p = Partition::new(swarm, &kernel);
    p.check(&kernel)?;

    println!(
        "{}: {} agents, |Ω| = {:.6}",
        path.display(),
        swarm.agents.len(),
        p.region_area()
    );
    for (i, (area, q)) in p.cell_area().iter().zip(p.quality()).enumerate() {
        println!("  cell W_{i}: area {area:.6}, quality f = {q:.6}");
    }
    for (l, (c, area)) in p.common().iter().zip(p.common_area()).enumerate() {
        println!(
            "  common region {l}: agents {:?} tied at f = {:.6}, area {area:.6}",
            c.agents, c.quality
        );
    }
    println!("  neutral region O: area {:.6}", p.neutral_area());
    // Every sub-arc knows the labels of its two sides: count the arcs bounding each cell.
    let arcs_of = |i: usize| {
        p.sides()
            .iter()
            .filter(|s| s.contains(&Label::Cell(i)))
            .count()
    };
    println!("  cell 0 is bounded by {} sub-arcs", arcs_of(0));
    println!("H = {:.9}", p.objective());

    for g in gradient(&p, swarm).iter().take(3) {
        println!(
            "  ∂H/∂X = {:?} (differentiable: {})",
            g.value,
            g.differentiable()
        );
    }
    let c = kernel.counters();
    let (filtered, exact) = (c.filter(Predicate::Pair), c.exact(Predicate::Pair));
    println!("kernel: {filtered} pairs decided by the filter, {exact} by the exact path");
    Ok(())
}
