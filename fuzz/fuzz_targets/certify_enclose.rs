//! Certified enclosures (issue 11, proofs/enclosures.md): on every scenario that validates with
//! a uniform density, each binary64 enclosure of `certify::enclose` — H, every cell and common
//! region's area, |O| — contains the independent 256-bit reference (exact root isolation, no
//! sign test, no derived end point, areas about the origin), and the gradient enclosures are
//! ordered intervals.
#![no_main]

mod common;
mod scenarios;

use arbitrary::Unstructured;
use libfuzzer_sys::fuzz_target;
use ptzcov::certify::{Arith, Big, enclose, reference};
use ptzcov::scenario::DensitySpec;
use ptzcov::{Kernel, Partition};

fn contains(b: [f64; 2], x: &Big<256>) -> bool {
    b[0] <= x.lo() && x.hi() <= b[1]
}

fuzz_target!(|data: &[u8]| {
    let Ok(file) = scenarios::structured(&mut Unstructured::new(data)) else {
        return;
    };
    if file.agents.len() > 8 || file.density != DensitySpec::Uniform {
        return;
    }
    let Ok(scenario) = file.validate() else {
        return;
    };
    let swarm = &scenario.swarm;
    let p = Partition::new(swarm, &Kernel::new());
    let e = enclose(&p, swarm);
    let (a, h) = reference::<Big<256>>(&p, swarm, 300);
    let show = || file.to_json().unwrap_or_default();
    if std::env::var_os("PTZCOV_FUZZ_PRINT").is_some() {
        eprintln!(
            "enclosed: {} agents, H {:?}, paths {:?}",
            swarm.agents.len(),
            e.h,
            e.params
        );
    }
    let h = h.expect("a uniform density");
    let cells = (e.cell_area.iter().zip(&a.cells).enumerate())
        .map(|(i, (b, x))| (format!("|W_{i}|"), *b, x));
    let commons = (e.common_area.iter().zip(&a.commons).enumerate())
        .map(|(k, (b, x))| (format!("common {k}"), *b, x));
    let all = [
        ("H".to_string(), e.h.expect("certified"), &h),
        ("|O|".to_string(), e.neutral_area, &a.neutral),
    ];
    for (what, b, x) in all.into_iter().chain(cells).chain(commons) {
        assert!(
            contains(b, x),
            "{what}: {b:?} ∌ [{}, {}]\n{}",
            x.lo(),
            x.hi(),
            show()
        );
    }
    for g in e.gradient.iter().flatten() {
        for [lo, hi] in g.right.iter().chain(&g.left) {
            assert!(lo <= hi, "gradient [{lo}, {hi}]\n{}", show());
        }
    }
});
