//! A density of one's own: φ(x, y) = 1 + s·x, a linear ramp, implemented as a type. The
//! partition needs φ and an x-antiderivative Φ (∂Φ/∂x = φ): areas and masses are integrals of
//! Φ along the cells' boundary arcs (Green's theorem), so no interior quadrature grid is
//! needed. The masses are checked against the ramp's closed form on Ω.
//!
//! `cargo run --example custom_density`

use ptzcov::{Density, Kernel, Partition};
use std::sync::Arc;

/// φ(x, y) = 1 + slope·x, positive on Ω for a small slope.
struct Ramp {
    slope: f64,
}

impl Density for Ramp {
    fn value(&self, q: [f64; 2]) -> f64 {
        1.0 + self.slope * q[0]
    }
    fn x_antiderivative(&self, q: [f64; 2]) -> f64 {
        q[0] + 0.5 * self.slope * q[0] * q[0]
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/case_study_I.json");
    let mut swarm = ptzcov::io::load_scenario(&path)?.swarm;
    let slope = 0.05;
    swarm.density = Arc::new(Ramp { slope });
    let kernel = Kernel::new();
    let p = Partition::new(&swarm, &kernel);

    for (i, (mass, area)) in p.cell_mass().iter().zip(p.cell_area()).enumerate() {
        println!("cell W_{i}: ∫φ = {mass:.9} over an area of {area:.9}");
    }
    // ∫_Ω φ is every region's mass together; for a ramp it is |Ω|(1 + s·x̄), x̄ Ω's centroid.
    let cells: f64 = p.cell_mass().iter().chain(p.common_mass()).sum();
    let (area, centroid_x) = polygon_area_and_centroid_x(swarm.region.vertices());
    let whole = area * (1.0 + slope * centroid_x);
    let covered_share = cells / whole;
    println!(
        "H = {:.9}; the cells hold {:.3} % of ∫_Ω φ = {whole:.9}",
        p.objective(),
        100.0 * covered_share
    );
    assert!(covered_share > 0.0 && covered_share <= 1.0 + 1e-12);
    Ok(())
}

/// The shoelace area and x-centroid of a counter-clockwise polygon.
fn polygon_area_and_centroid_x(v: &[[f64; 2]]) -> (f64, f64) {
    let (mut a, mut cx) = (0.0, 0.0);
    for (p, q) in v.iter().zip(v.iter().cycle().skip(1)) {
        let cross = p[0] * q[1] - q[0] * p[1];
        a += cross;
        cx += (p[0] + q[0]) * cross;
    }
    (0.5 * a, cx / (3.0 * a))
}
