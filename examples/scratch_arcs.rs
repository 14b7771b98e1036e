use ptzcov::coverage::visible::visible_step;
use ptzcov::coverage::{CameraMode, Partition, gradient};
use ptzcov::kernel::Kernel;
use ptzcov::workload::launched_swarm;
use std::time::Instant;
fn main() {
    let n: usize = std::env::args().nth(1).map_or(1000, |a| a.parse().unwrap());
    let s = launched_swarm(n, 1, CameraMode::Ptz);
    let k = Kernel::new();
    let (mut tv, mut tp) = (f64::INFINITY, f64::INFINITY);
    let mut out = None;
    for _ in 0..5 {
        let t = Instant::now();
        let v = visible_step(&s, &k);
        tv = tv.min(t.elapsed().as_secs_f64());
        let t = Instant::now();
        let p = Partition::new(&s, &k);
        let g = gradient(&p, &s);
        tp = tp.min(t.elapsed().as_secs_f64());
        out = Some((v, p, g));
    }
    let (v, p, g) = out.unwrap();
    let v = v.expect("no fallback");
    let mut da: f64 = 0.0;
    for i in 0..n {
        da = da.max((v.cell_area[i] - p.cell_area()[i]).abs());
    }
    let mut dg: f64 = 0.0;
    let mut gmax: f64 = 0.0;
    for i in 0..n {
        for c in 0..6 {
            dg = dg.max((v.gradient[i].value[c] - g[i].value[c]).abs());
            gmax = gmax.max(g[i].value[c].abs());
        }
    }
    println!(
        "n {n}: visible step {tv:.4} s ({} pieces), Partition::new + gradient {tp:.4} s; max |area diff| {da:.2e}, max |grad diff| {dg:.2e} (max |grad| {gmax:.2e}); H {} vs {}; neutral {} vs {}",
        v.pieces,
        v.objective,
        p.objective(),
        v.neutral_area,
        p.neutral_area()
    );
}
