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
    implicit_h(e, p, &R::from_f64(1.0))
}

/// G_E(X/w)·w² = |N(X − c·w)|² − D²w²: the implicit form at a point in homogeneous coordinates,
/// whose sign is that of G_E at X/w.
pub(crate) fn implicit_h<R: Ring>(e: &Ellipse, x: &[R; 2], w: &R) -> R {
    let e = lift::<R>(e);
    let y = matvec(&e.n, &sub2(x, &[e.c[0].mul(w), e.c[1].mul(w)]));
    dot(&y, &y).sub(&e.d.mul(w).square())
}

/// L_S(p) = F × (p − P).
pub(crate) fn line<R: Ring>(s: &Segment, p: &[R; 2]) -> R {
    line_h(s, p, &R::from_f64(1.0))
}

/// L_S(X/w)·w = F × (X − P·w).
pub(crate) fn line_h<R: Ring>(s: &Segment, x: &[R; 2], w: &R) -> R {
    let pp = s.start().map(R::from_f64);
    let f = sub2(&s.end().map(R::from_f64), &pp);
    cross(&f, &sub2(x, &[pp[0].mul(w), pp[1].mul(w)]))
}

/// The point of ellipse `e` at chart parameter `w` in homogeneous coordinates `(X, 1 + w²)`:
/// X = c(1 + w²) + M(±(1 − w²), 2w), `+` in the chart t (|t| ≤ 1), `−` in the chart s = 1/t.
pub(crate) fn ellipse_point_h<R: Ring>(e: &Ellipse, w: &R, chart_t: bool) -> ([R; 2], R) {
    let one = R::from_f64(1.0);
    let w2 = w.square();
    let den = one.add(&w2);
    let cos = if chart_t { one.sub(&w2) } else { w2.sub(&one) };
    let sin = w.double();
    let e = lift::<R>(e);
    let x = [0, 1].map(|k| {
        e.c[k]
            .mul(&den)
            .add(&e.m[k][0].mul(&cos))
            .add(&e.m[k][1].mul(&sin))
    });
    (x, den)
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

/// At most five coefficients, from the constant term up, without allocating.
#[derive(Debug, Clone)]
pub(crate) struct Coeffs<R> {
    c: [R; 5],
    len: usize,
}

impl<R: Ring> Coeffs<R> {
    fn from_slice(v: &[R]) -> Self {
        let zero = R::from_f64(0.0);
        Coeffs {
            c: std::array::from_fn(|k| v.get(k).cloned().unwrap_or_else(|| zero.clone())),
            len: v.len(),
        }
    }

    /// The coefficients, the nominal degree's included even if zero.
    pub fn as_slice(&self) -> &[R] {
        &self.c[..self.len]
    }
}

/// The pair polynomial of `(on, other)` in `on`'s parameter (see the module documentation).
pub(crate) fn pair_poly<R: Ring>(on: &Curve, other: &Curve) -> Coeffs<R> {
    match (on, other) {
        (Curve::Ellipse(a), Curve::Ellipse(b)) => Coeffs::from_slice(&quartic(a, b)),
        (Curve::Ellipse(a), Curve::Segment(s)) => Coeffs::from_slice(&line_on_ellipse(a, s)),
        (Curve::Segment(s), Curve::Ellipse(a)) => Coeffs::from_slice(&ellipse_on_line(s, a)),
        (Curve::Segment(s), Curve::Segment(t)) => Coeffs::from_slice(&line_on_line(s, t)),
    }
}
