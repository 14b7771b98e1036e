//! Exact univariate polynomials: algebra over ℚ (rug's `Rational`: square-free decomposition by
//! Yun, gcd, Sturm sequences) and sign evaluation over ℤ ([`ZPoly`]), which needs no fraction
//! normalisation and so keeps the cost of each evaluation linear in the bit sizes involved. The
//! decision procedure is in proofs/intersection.md ("The exact path").

use rug::{Integer, Rational};
use std::cmp::Ordering;

/// Coefficients from the constant term up, without trailing zeros (the zero polynomial is empty).
pub(crate) type Poly = Vec<Rational>;

/// Drops trailing zero coefficients.
pub(crate) fn trim(mut p: Poly) -> Poly {
    while p.last().is_some_and(|c| *c == 0) {
        p.pop();
    }
    p
}

/// Degree, or `None` for the zero polynomial.
pub(crate) fn degree(p: &[Rational]) -> Option<usize> {
    p.len().checked_sub(1)
}

fn sign_of(o: Ordering) -> i8 {
    match o {
        Ordering::Less => -1,
        Ordering::Equal => 0,
        Ordering::Greater => 1,
    }
}

/// Sign of p(x): −1, 0 or 1.
pub(crate) fn sign_at(p: &[Rational], x: &Rational) -> i8 {
    match trim(p.to_vec()) {
        q if q.is_empty() => 0,
        q => ZPoly::primitive(&q).sign_at(x),
    }
}

fn derivative(p: &[Rational]) -> Poly {
    trim(
        p.iter()
            .enumerate()
            .skip(1)
            .map(|(k, c)| Rational::from(c * k as u32))
            .collect(),
    )
}

/// Quotient and remainder of `a` by non-zero `b`.
pub(crate) fn divrem(a: &[Rational], b: &[Rational]) -> (Poly, Poly) {
    let db = b.len() - 1;
    let mut r: Poly = a.to_vec();
    if r.len() <= db {
        return (Vec::new(), trim(r));
    }
    let mut q = vec![Rational::new(); r.len() - db];
    let lead = &b[db];
    for k in (0..q.len()).rev() {
        let coef = Rational::from(&r[k + db] / lead);
        for (j, bj) in b.iter().enumerate() {
            r[k + j] -= Rational::from(&coef * bj);
        }
        q[k] = coef;
    }
    r.truncate(db);
    (trim(q), trim(r))
}

fn monic(p: Poly) -> Poly {
    match p.last().cloned() {
        Some(lead) => p.into_iter().map(|c| c / &lead).collect(),
        None => p,
    }
}

/// Monic greatest common divisor (the zero polynomial when both are zero).
pub(crate) fn gcd(a: &[Rational], b: &[Rational]) -> Poly {
    let (mut x, mut y) = (trim(a.to_vec()), trim(b.to_vec()));
    while !y.is_empty() {
        let (_, r) = divrem(&x, &y);
        x = y;
        y = r;
    }
    monic(x)
}

fn sub(a: &[Rational], b: &[Rational]) -> Poly {
    let n = a.len().max(b.len());
    (0..n)
        .map(|i| {
            let x = a.get(i).cloned().unwrap_or_default();
            match b.get(i) {
                Some(y) => x - y,
                None => x,
            }
        })
        .collect()
}

/// Yun's square-free decomposition of non-constant `p`: factors f_k (monic, square-free,
/// pairwise coprime) with p = lead · Π f_k^k, returned as `(f_k, k)` for non-constant f_k.
pub(crate) fn squarefree_decomposition(p: &[Rational]) -> Vec<(Poly, usize)> {
    let dp = derivative(p);
    let a0 = gcd(p, &dp);
    let mut b = divrem(p, &a0).0;
    let mut c = divrem(&dp, &a0).0;
    let mut d = trim(sub(&c, &derivative(&b)));
    let mut out = Vec::new();
    let mut k = 1;
    while degree(&b).is_some_and(|n| n > 0) {
        let f = gcd(&b, &d);
        b = divrem(&b, &f).0;
        c = divrem(&d, &f).0;
        d = trim(sub(&c, &derivative(&b)));
        if degree(&f).is_some_and(|n| n > 0) {
            out.push((f, k));
        }
        k += 1;
    }
    out
}

/// The square-free part of non-zero `p`: p / gcd(p, p'), monic.
pub(crate) fn squarefree_part(p: &[Rational]) -> Poly {
    let g = gcd(p, &derivative(p));
    monic(divrem(p, &g).0)
}

/// The Sturm sequence of square-free `p`, each member as a positive multiple over ℤ.
pub(crate) fn sturm_sequence(p: &[Rational]) -> Vec<ZPoly> {
    let mut seq = vec![p.to_vec(), derivative(p)];
    while let Some(last) = seq.last().filter(|q| !q.is_empty()) {
        let prev = &seq[seq.len() - 2];
        let (_, r) = divrem(prev, last);
        if r.is_empty() {
            break;
        }
        seq.push(r.into_iter().map(|c| -c).collect());
    }
    seq.iter()
        .filter(|q| !q.is_empty())
        .map(|q| ZPoly::primitive(q))
        .collect()
}

/// Sign changes of a Sturm sequence at `x`.
pub(crate) fn sign_variations(seq: &[ZPoly], x: &Rational) -> usize {
    let mut last = 0i8;
    let mut n = 0;
    for q in seq {
        let s = q.sign_at(x);
        if s != 0 {
            if last != 0 && s != last {
                n += 1;
            }
            last = s;
        }
    }
    n
}

/// A power of two 2^k ≥ every |root| of `p` (Cauchy's bound 1 + max|a_i/a_n|, rounded up), so
/// bisection from ±2^k only meets dyadic points.
pub(crate) fn root_bound(p: &[Rational]) -> Rational {
    let lead = Rational::from(p[p.len() - 1].abs_ref());
    let max = p[..p.len() - 1]
        .iter()
        .map(|c| Rational::from(c.abs_ref()) / &lead)
        .max()
        .unwrap_or_default();
    let cauchy = max + 1u32;
    // n/d < 2^bits(n) / 2^(bits(d) − 1), and n ≥ d since the bound is at least 1.
    let bits = cauchy.numer().significant_bits() + 1 - cauchy.denom().significant_bits();
    Rational::from(Integer::from(1) << bits)
}

/// A polynomial with integer coefficients, constant term first, non-zero. Its sign at a rational
/// n/d (d > 0) is that of the integer d^deg·p(n/d), computed without any gcd.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct ZPoly(Vec<Integer>);

impl ZPoly {
    /// The primitive positive multiple of non-zero `p` (trailing zeros removed): the same sign as
    /// `p` everywhere, with coprime integer coefficients.
    pub fn primitive(p: &[Rational]) -> ZPoly {
        let p = trim(p.to_vec());
        let mut l = Integer::from(1);
        for c in &p {
            l.lcm_mut(c.denom());
        }
        let mut z: Vec<Integer> = p
            .iter()
            .map(|c| c.numer() * Integer::from(&l / c.denom()))
            .collect();
        let mut g = Integer::new();
        for c in &z {
            g.gcd_mut(c);
        }
        if g > 1 {
            z.iter_mut().for_each(|c| c.div_exact_mut(&g));
        }
        ZPoly(z)
    }

    /// Degree.
    pub fn degree(&self) -> usize {
        self.0.len() - 1
    }

    /// The coefficients over ℚ.
    pub fn to_rational(&self) -> Poly {
        self.0.iter().map(|c| Rational::from(c.clone())).collect()
    }

    /// d^deg·p(n/d) for x = n/d in lowest terms: an integer with the sign of p(x).
    pub fn value_at(&self, x: &Rational) -> Integer {
        let (n, d) = (x.numer(), x.denom());
        let deg = self.degree();
        let mut acc = self.0[deg].clone();
        // Dyadic points (bisection, keys) scale by shifts; other denominators by powers of d.
        let shift = d.is_power_of_two().then(|| d.significant_bits() - 1);
        let mut dpow = Integer::from(1);
        for (j, c) in self.0[..deg].iter().rev().enumerate() {
            acc *= n;
            match shift {
                Some(s) => acc += Integer::from(c << (s * (j as u32 + 1))),
                None => {
                    dpow *= d;
                    acc += Integer::from(c * &dpow);
                }
            }
        }
        acc
    }

    /// Sign of p(x).
    pub fn sign_at(&self, x: &Rational) -> i8 {
        sign_of(self.value_at(x).cmp0())
    }
}
