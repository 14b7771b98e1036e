//! An independent oracle for |E ∩ P|, the area of an ellipse E = c + M·u clipped by a convex
//! polygon P: map P into E's unit-disk frame exactly (rationals), then sum, edge by edge, the
//! signed area of the unit disk ∩ the triangle (0, a, b): circular sectors where the edge runs
//! outside the disk, a triangle where it runs inside. Nothing here shares code with the
//! arrangement or the kernel, and no coordinate is ever large: every number that enters a
//! square root or an arctangent is an exact rational's rounding.

use rug::Rational;

fn q(x: f64) -> Rational {
    Rational::from_f64(x).expect("finite")
}

fn cross(p: [f64; 2], r: [f64; 2]) -> f64 {
    p[0] * r[1] - p[1] * r[0]
}

/// ½ × the signed angle from p to r: the unit-disk sector between their directions.
fn sector(p: [f64; 2], r: [f64; 2]) -> f64 {
    0.5 * cross(p, r).atan2(p[0] * r[0] + p[1] * r[1])
}

/// Signed area of the unit disk ∩ triangle (0, a, b), a and b exact.
fn disk_triangle(a: &[Rational; 2], b: &[Rational; 2]) -> f64 {
    let d = [Rational::from(&b[0] - &a[0]), Rational::from(&b[1] - &a[1])];
    let dot = |x: &[Rational; 2], y: &[Rational; 2]| {
        Rational::from(&x[0] * &y[0]) + Rational::from(&x[1] * &y[1])
    };
    let (af, bf) = (a.clone().map(|x| x.to_f64()), b.clone().map(|x| x.to_f64()));
    let aa = dot(&d, &d);
    // The foot of the perpendicular from 0: f = a + t·d with t = −(a·d)/|d|².
    let t = -dot(a, &d) / aa.clone();
    let f = [
        &a[0] + Rational::from(&d[0] * &t),
        &a[1] + Rational::from(&d[1] * &t),
    ];
    let inside = Rational::from(1) - dot(&f, &f);
    if inside <= 0 {
        return sector(af, bf);
    }
    // The chord: f ± ℓ·d/|d|, ℓ = √(1 − |f|²), at parameters t ± ℓ/|d|.
    let (len, ell) = (aa.to_f64().sqrt(), inside.to_f64().sqrt());
    let (tf, dt) = (t.to_f64(), ell / len);
    let (s1, s2) = (tf - dt, tf + dt);
    if s2 <= 0.0 || s1 >= 1.0 {
        return sector(af, bf);
    }
    let (ff, dhat) = (
        f.map(|x| x.to_f64()),
        [d[0].to_f64() / len, d[1].to_f64() / len],
    );
    let p1 = [ff[0] - ell * dhat[0], ff[1] - ell * dhat[1]];
    let p2 = [ff[0] + ell * dhat[0], ff[1] + ell * dhat[1]];
    let (start, end) = (
        if s1 <= 0.0 { af } else { p1 },
        if s2 >= 1.0 { bf } else { p2 },
    );
    let before = if s1 <= 0.0 { 0.0 } else { sector(af, p1) };
    let after = if s2 >= 1.0 { 0.0 } else { sector(p2, bf) };
    before + 0.5 * cross(start, end) + after
}

/// |E ∩ P| for the ellipse with centre `c` (exact rationals) and matrix `m`, and the convex
/// polygon `polygon` (counter-clockwise).
pub fn ellipse_polygon_area(c: &[Rational; 2], m: [[f64; 2]; 2], polygon: &[[f64; 2]]) -> f64 {
    let mm = m.map(|r| r.map(q));
    let det = Rational::from(&mm[0][0] * &mm[1][1]) - Rational::from(&mm[0][1] * &mm[1][0]);
    // u = M⁻¹(v − c) = adj(M)(v − c)/det M.
    let to_disk = |v: [f64; 2]| {
        let w = [q(v[0]) - &c[0], q(v[1]) - &c[1]];
        [
            (Rational::from(&mm[1][1] * &w[0]) - Rational::from(&mm[0][1] * &w[1])) / &det,
            (Rational::from(&mm[0][0] * &w[1]) - Rational::from(&mm[1][0] * &w[0])) / &det,
        ]
    };
    let us: Vec<[Rational; 2]> = polygon.iter().map(|&v| to_disk(v)).collect();
    let sum: f64 = (0..us.len())
        .map(|k| disk_triangle(&us[k], &us[(k + 1) % us.len()]))
        .sum();
    det.to_f64() * sum
}

/// |E ∩ P| for an ellipse given in floating point.
pub fn ellipse_polygon_area_f64(c: [f64; 2], m: [[f64; 2]; 2], polygon: &[[f64; 2]]) -> f64 {
    ellipse_polygon_area(&c.map(q), m, polygon)
}
