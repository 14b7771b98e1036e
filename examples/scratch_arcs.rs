use ptzcov::coverage::hidden::visible_boundary;
use ptzcov::coverage::integrals::{ArcGreen, ArcSpan};
use ptzcov::coverage::{CameraMode, Partition, PartitionMethod, Region, Uniform};
use ptzcov::kernel::Kernel;
use ptzcov::workload::launched_swarm;
use std::time::Instant;
fn main() {
    let n: usize = std::env::args().nth(1).map_or(1000, |a| a.parse().unwrap());
    let s = launched_swarm(n, 1, CameraMode::Ptz);
    let q: Vec<f64> = (0..s.agents.len()).map(|i| s.quality(i)).collect();
    let el = s.guaranteed_ellipses();
    let k = Kernel::new();
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..5 {
        let t = Instant::now();
        let (h, b) = visible_boundary(&k, &el, &q);
        // Green per cell, each about its own centre.
        let mut area = vec![0.0; el.len()];
        for p in &b {
            let e = el[p.owner].unwrap();
            let g = ArcGreen::of(&e, &ArcSpan::new(p.angles[0], p.angles[1]));
            area[p.owner] += g.about(e.center());
            if let Some(r) = p.right {
                area[r] -= g.about(el[r].unwrap().center());
            }
        }
        best = best.min(t.elapsed().as_secs_f64());
        out = Some((h, b, area));
    }
    let (h, b, area) = out.unwrap();
    let big = Region::new(vec![
        [-50.0, -50.0],
        [50.0, -50.0],
        [50.0, 50.0],
        [-50.0, 50.0],
    ])
    .unwrap();
    let t = Instant::now();
    let p = Partition::build_with(&big, &el, q.clone(), &Uniform, &k, PartitionMethod::Visible);
    let tv = t.elapsed().as_secs_f64();
    let mut worst: f64 = 0.0;
    for i in 0..el.len() {
        worst = worst.max((area[i] - p.cell_area()[i]).abs());
    }
    let hv: f64 = area.iter().zip(&q).map(|(a, f)| a * f).sum();
    println!(
        "n {n}: boundary pass {best:.4} s ({} pieces, {} hidden), visible partition {tv:.4} s ({} vertices); max |cell area diff| {worst:.3e}; H {hv} vs {} (commons {})",
        b.len(),
        h.iter().filter(|&&x| x).count(),
        p.arrangement().vertices().len(),
        p.objective(),
        p.common().len()
    );
}
