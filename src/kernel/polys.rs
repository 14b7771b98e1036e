//! The polynomials the kernel decides everything with, written once over a [`Ring`]. Their
//! derivation is in proofs/intersection.md ("The pair polynomials").
//!
//! For an ellipse E = c + M·u with N = adj M and D = det M, the implicit form is
//! G_E(p) = |N(p − c)|² − D², negative inside. For a segment S from P with direction F = Q − P,
//! the line form is L_S(p) = F × (p − P), positive on the left (inside Ω).
//!
//! The *pair polynomial* of `(on, other)` is the implicit form of `other` pulled back to the
//! parameter of `on`, cleared of denominators:
//! - ellipse on ellipse: P(t) = G_B(p_A(t))·(1 + t²)², degree ≤ 4 (the quartic resultant);
//! - segment on ellipse: L_S(p_A(t))·(1 + t²), degree ≤ 2;
//! - ellipse on segment: G_A(P + sF), degree 2;
//! - segment on segment: L_T(P + sF), degree ≤ 1.
//!
//! Coefficients are listed from the constant term up.

use super::curve::{Curve, Ellipse, Segment};
use super::ring::Ring;

/// An ellipse's data in ring `R`: centre, matrix, adjugate and determinant.
struct EllipseR<R> {
    c: [R; 2],
    m: [[R; 2]; 2],
    n: [[R; 2]; 2],
    d: R,
}

fn lift<R: Ring>(e: &Ellipse) -> EllipseR<R> {
    let c = e.center().map(R::from_f64);
    let mm = e.matrix();
    let m = mm.map(|row| row.map(R::from_f64));
    let n = [
        [R::from_f64(mm[1][1]), R::from_f64(-mm[0][1])],
        [R::from_f64(-mm[1][0]), R::from_f64(mm[0][0])],
    ];
    let d = m[0][0].mul(&m[1][1]).sub(&m[0][1].mul(&m[1][0]));
    EllipseR { c, m, n, d }
}

fn matvec<R: Ring>(m: &[[R; 2]; 2], v: &[R; 2]) -> [R; 2] {
    [
        m[0][0].mul(&v[0]).add(&m[0][1].mul(&v[1])),
        m[1][0].mul(&v[0]).add(&m[1][1].mul(&v[1])),
    ]
}

fn dot<R: Ring>(a: &[R; 2], b: &[R; 2]) -> R {
    a[0].mul(&b[0]).add(&a[1].mul(&b[1]))
}

fn cross<R: Ring>(a: &[R; 2], b: &[R; 2]) -> R {
    a[0].mul(&b[1]).sub(&a[1].mul(&b[0]))
}

fn sub2<R: Ring>(a: &[R; 2], b: &[R; 2]) -> [R; 2] {
    [a[0].sub(&b[0]), a[1].sub(&b[1])]
}

fn add2<R: Ring>(a: &[R; 2], b: &[R; 2]) -> [R; 2] {
    [a[0].add(&b[0]), a[1].add(&b[1])]
}

/// G_E(p) = |N(p − c)|² − D².
pub(crate) fn implicit<R: Ring>(e: &Ellipse, p: &[R; 2]) -> R {
    let e = lift::<R>(e);
    let y = matvec(&e.n, &sub2(p, &e.c));
    dot(&y, &y).sub(&e.d.square())
}

/// L_S(p) = F × (p − P).
pub(crate) fn line<R: Ring>(s: &Segment, p: &[R; 2]) -> R {
    let pp = s.start().map(R::from_f64);
    let f = sub2(&s.end().map(R::from_f64), &pp);
    cross(&f, &sub2(p, &pp))
}

/// The quartic P_AB(t) = G_B(p_A(t))·(1 + t²)².
///
/// With g = N_B(c_A − c_B) and K = N_B·M_A (columns k₁, k₂), N_B(p_A(t) − c_B)·(1 + t²) =
/// V₀ + V₁t + V₂t² where V₀ = g + k₁, V₁ = 2k₂, V₂ = g − k₁, so
/// P = |V₀ + V₁t + V₂t²|² − D_B²(1 + t²)².
pub(crate) fn quartic<R: Ring>(a: &Ellipse, b: &Ellipse) -> [R; 5] {
    let ea = lift::<R>(a);
    let eb = lift::<R>(b);
    let g = matvec(&eb.n, &sub2(&ea.c, &eb.c));
    let k1 = matvec(&eb.n, &[ea.m[0][0].clone(), ea.m[1][0].clone()]);
    let k2 = matvec(&eb.n, &[ea.m[0][1].clone(), ea.m[1][1].clone()]);
    let v0 = add2(&g, &k1);
    let v1 = [k2[0].double(), k2[1].double()];
    let v2 = sub2(&g, &k1);
    let d2 = eb.d.square();
    [
        dot(&v0, &v0).sub(&d2),
        dot(&v0, &v1).double(),
        dot(&v1, &v1).add(&dot(&v0, &v2).double()).sub(&d2.double()),
        dot(&v1, &v2).double(),
        dot(&v2, &v2).sub(&d2),
    ]
}

/// L_S(p_A(t))·(1 + t²) = [F×d + F×m₁] + 2(F×m₂)t + [F×d − F×m₁]t², d = c_A − P.
pub(crate) fn line_on_ellipse<R: Ring>(a: &Ellipse, s: &Segment) -> [R; 3] {
    let ea = lift::<R>(a);
    let pp = s.start().map(R::from_f64);
    let f = sub2(&s.end().map(R::from_f64), &pp);
    let fd = cross(&f, &sub2(&ea.c, &pp));
    let f1 = cross(&f, &[ea.m[0][0].clone(), ea.m[1][0].clone()]);
    let f2 = cross(&f, &[ea.m[0][1].clone(), ea.m[1][1].clone()]);
    [fd.add(&f1), f2.double(), fd.sub(&f1)]
}

/// G_A(P + sF) = |h + s·NF|² − D², h = N(P − c).
pub(crate) fn ellipse_on_line<R: Ring>(s: &Segment, a: &Ellipse) -> [R; 3] {
    let ea = lift::<R>(a);
    let pp = s.start().map(R::from_f64);
    let f = sub2(&s.end().map(R::from_f64), &pp);
    let h = matvec(&ea.n, &sub2(&pp, &ea.c));
    let nf = matvec(&ea.n, &f);
    [
        dot(&h, &h).sub(&ea.d.square()),
        dot(&h, &nf).double(),
        dot(&nf, &nf),
    ]
}

/// L_T(P + sF) = T_F × (P − T_P) + s·(T_F × F).
pub(crate) fn line_on_line<R: Ring>(s: &Segment, t: &Segment) -> [R; 2] {
    let pp = s.start().map(R::from_f64);
    let f = sub2(&s.end().map(R::from_f64), &pp);
    let tp = t.start().map(R::from_f64);
    let tf = sub2(&t.end().map(R::from_f64), &tp);
    [cross(&tf, &sub2(&pp, &tp)), cross(&tf, &f)]
}

/// The pair polynomial of `(on, other)` in `on`'s parameter (see the module documentation).
pub(crate) fn pair_poly<R: Ring>(on: &Curve, other: &Curve) -> Vec<R> {
    match (on, other) {
        (Curve::Ellipse(a), Curve::Ellipse(b)) => quartic(a, b).to_vec(),
        (Curve::Ellipse(a), Curve::Segment(s)) => line_on_ellipse(a, s).to_vec(),
        (Curve::Segment(s), Curve::Ellipse(a)) => ellipse_on_line(s, a).to_vec(),
        (Curve::Segment(s), Curve::Segment(t)) => line_on_line(s, t).to_vec(),
    }
}

/// Horner evaluation.
pub(crate) fn eval<R: Ring>(coeffs: &[R], x: &R) -> R {
    let mut it = coeffs.iter().rev();
    let first = it.next().cloned().unwrap_or_else(|| R::from_f64(0.0));
    it.fold(first, |acc, c| acc.mul(x).add(c))
}

/// Evaluation of the reversed polynomial, Σ c_k s^(d − k) with d = len − 1: the pair polynomial
/// of an ellipse in the chart s = 1/t, multiplied by s^d.
pub(crate) fn eval_reversed<R: Ring>(coeffs: &[R], s: &R) -> R {
    let mut it = coeffs.iter();
    let first = it.next().cloned().unwrap_or_else(|| R::from_f64(0.0));
    it.fold(first, |acc, c| acc.mul(s).add(c))
}
