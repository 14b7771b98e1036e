//! The inputs of the arrangement fuzz target's reports (a timeout and a crash), decoded with
//! `PTZCOV_FUZZ_PRINT=1`; shared by tests/regressions/kernel.rs and benches/arrangement.rs (each
//! includes this file with `#[path]`). Both have the square [−2, 2]² as Ω half the time.
#![allow(dead_code)]

use ptzcov::kernel::Ellipse;

/// A near-circle of radius 4.
const CIRCLE_4: [[f64; 2]; 2] = [
    [-2.6145744834544478, -3.027209981231713],
    [3.027209981231713, -2.6145744834544478],
];
/// An ellipse of semi-axes 4 and 0.62 sharing `CIRCLE_4`'s first column, its second column
/// nearly parallel to `CIRCLE_4`'s: the two cross in clusters at φ = 0 and φ = π.
const NEEDLE_4: [[f64; 2]; 2] = [
    [-2.6145744834544478, -0.47288898519627803],
    [3.027209981231713, -0.408430033551154],
];

fn copies(n: usize, c: [f64; 2], m: [[f64; 2]; 2]) -> Vec<Ellipse> {
    vec![Ellipse::new(c, m).expect("a valid ellipse"); n]
}

/// The timeout: two copies of `NEEDLE_4` and four of `CIRCLE_4`, all about (−4, −4).
pub fn concentric_copies() -> Vec<Ellipse> {
    let mut es = copies(2, [-4.0, -4.0], NEEDLE_4);
    es.extend(copies(4, [-4.0, -4.0], CIRCLE_4));
    es
}

/// The crash: two copies of `CIRCLE_4` about (6.7·10⁻³²², −4) and four about (−4, −4).
pub fn centre_6_7e_322() -> Vec<Ellipse> {
    let mut es = copies(2, [6.7e-322, -4.0], CIRCLE_4);
    es.extend(copies(4, [-4.0, -4.0], CIRCLE_4));
    es
}
