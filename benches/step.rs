//! The full control step (arrangement, partition, H and gradient) for the case studies and for
//! seeded random swarms of 100, 1000 and 10000 agents; and the paper's polygon-clipping H on
//! the case studies with 120 and 1000 vertices per ellipse; the certified step (plus the
//! enclosures of H, the areas and the gradient) on the case studies and 100 and 1000 agents. `cargo bench --bench step`.

use criterion::{Criterion, criterion_group, criterion_main};
use ptzcov::benchmark::{certified_step, step};
use ptzcov::coverage::Swarm;
use ptzcov::coverage::baseline::polygon_partition;
use ptzcov::workload::random_swarm;
use std::hint::black_box;

fn case(name: &str) -> Swarm {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("data")
        .join(name);
    ptzcov::io::load_scenario(&path)
        .expect("shipped scenario")
        .swarm
}

/// The case studies, then seeded random swarms of `sizes` agents.
fn swarms(sizes: &[usize]) -> Vec<(String, Swarm)> {
    let mut all = vec![
        ("case_I".to_string(), case("case_study_I.json")),
        ("case_II".to_string(), case("case_study_II.json")),
    ];
    all.extend(sizes.iter().map(|&n| (n.to_string(), random_swarm(n, 1))));
    all
}

/// Group `name`: `run` on each of [`swarms`]`(sizes)` (criterion's 100 samples for the case
/// studies, 30 for a random swarm, 10 from 1000 agents on).
fn group<T>(c: &mut Criterion, name: &str, sizes: &[usize], run: fn(&Swarm) -> T) {
    let mut g = c.benchmark_group(name);
    for (label, s) in swarms(sizes) {
        g.sample_size(match s.agents.len() {
            n if n >= 1000 => 10,
            n if n >= 100 => 30,
            _ => 100,
        });
        g.bench_function(label, |b| b.iter(|| black_box(run(&s))));
    }
    g.finish();
}

fn steps(c: &mut Criterion) {
    group(c, "step", &[100, 1000, 10000], step);
    group(c, "certified_step", &[100, 1000], certified_step);
    let mut g = c.benchmark_group("polygon_baseline");
    g.sample_size(10);
    for (name, s) in swarms(&[]) {
        for vertices in [120usize, 1000] {
            g.bench_function(format!("{name}/{vertices}"), |b| {
                b.iter(|| black_box(polygon_partition(&s, vertices)))
            });
        }
    }
    g.finish();
}

criterion_group!(benches, steps);
criterion_main!(benches);
