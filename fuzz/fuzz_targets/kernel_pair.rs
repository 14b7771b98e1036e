//! The kernel's pair intersection on arbitrary finite doubles: the filtered kernel must agree
//! with `Kernel::exact_only()` on the relation and on the number and multiplicities of the
//! common points (in one argument order, chosen by the input).
#![no_main]

mod common;

use arbitrary::Unstructured;
use libfuzzer_sys::fuzz_target;
use ptzcov::kernel::{ConicKernel, Ellipse, EllipseIntersection, Kernel};

fn ellipse(u: &mut Unstructured) -> arbitrary::Result<Option<Ellipse>> {
    let [cx, cy, m11, m12, m21, m22] = common::doubles::<6>(u)?;
    Ok(Ellipse::new([cx, cy], [[m11, m12], [m21, m22]]).ok())
}

fn multiplicities(x: &EllipseIntersection) -> Vec<u8> {
    x.points.iter().map(|p| p.multiplicity).collect()
}

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let (Ok(Some(a)), Ok(Some(b))) = (ellipse(&mut u), ellipse(&mut u)) else {
        return;
    };
    if std::env::var_os("PTZCOV_FUZZ_PRINT").is_some() {
        eprintln!("{a:?}\n{b:?}");
    }
    let (p, q) = if u.ratio(1u8, 2).unwrap_or(false) {
        (&b, &a)
    } else {
        (&a, &b)
    };
    let f = Kernel::new().intersect_ellipses(p, q);
    if !f.filtered {
        // The filter declined and the exact path answered: the very computation below.
        return;
    }
    let e = Kernel::exact_only().intersect_ellipses(p, q);
    assert_eq!(f.relation, e.relation, "{p:?} {q:?}");
    assert_eq!(multiplicities(&f), multiplicities(&e), "{p:?} {q:?}");
});
