//! Exact univariate polynomials over ℚ (rug) and real algebraic numbers given by an isolating
//! interval: square-free decomposition (Yun), Sturm sequences, root isolation, refinement and
//! exact comparison. The decision procedure is in proofs/intersection.md ("The exact path").

use rug::Rational;
use std::cmp::Ordering;
use std::sync::Arc;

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

/// p(x).
pub(crate) fn eval(p: &[Rational], x: &Rational) -> Rational {
    let mut acc = Rational::new();
    for c in p.iter().rev() {
        acc *= x;
        acc += c;
    }
    acc
}

/// Sign of p(x): −1, 0 or 1.
pub(crate) fn sign_at(p: &[Rational], x: &Rational) -> i8 {
    match eval(p, x).cmp0() {
        Ordering::Less => -1,
        Ordering::Equal => 0,
        Ordering::Greater => 1,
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
fn divrem(a: &[Rational], b: &[Rational]) -> (Poly, Poly) {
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

/// The square-free part of non-zero `p`: p / gcd(p, p'), monic.
pub(crate) fn squarefree_part(p: &[Rational]) -> Poly {
    let g = gcd(p, &derivative(p));
    monic(divrem(p, &g).0)
}

fn sturm_sequence(p: &[Rational]) -> Vec<Poly> {
    let mut seq = vec![p.to_vec(), derivative(p)];
    while let Some(last) = seq.last().filter(|q| !q.is_empty()) {
        let prev = &seq[seq.len() - 2];
        let (_, r) = divrem(prev, last);
        if r.is_empty() {
            break;
        }
        seq.push(r.into_iter().map(|c| -c).collect());
    }
    seq
}

fn sign_variations(seq: &[Poly], x: &Rational) -> usize {
    let signs: Vec<i8> = seq
        .iter()
        .map(|q| sign_at(q, x))
        .filter(|&s| s != 0)
        .collect();
    signs.windows(2).filter(|w| w[0] != w[1]).count()
}

/// An upper bound on the absolute value of every root (Cauchy).
fn root_bound(p: &[Rational]) -> Rational {
    let lead = Rational::from(p[p.len() - 1].abs_ref());
    let max = p[..p.len() - 1]
        .iter()
        .map(|c| Rational::from(c.abs_ref()) / &lead)
        .max()
        .unwrap_or_default();
    max + 1u32
}

/// A real algebraic number: the unique root of the square-free `poly` in the closed interval
/// `[lo, hi]`. Either `lo == hi` (the root is that rational) or `poly` has opposite non-zero signs
/// at `lo` and `hi`.
#[derive(Debug, Clone)]
pub(crate) struct RealAlg {
    pub poly: Arc<Poly>,
    pub lo: Rational,
    pub hi: Rational,
}

impl RealAlg {
    /// The rational number `x`.
    pub fn rational(x: Rational) -> Self {
        let poly = Arc::new(vec![Rational::from(-&x), Rational::from(1)]);
        RealAlg {
            poly,
            lo: x.clone(),
            hi: x,
        }
    }

    /// The root of square-free `poly` in `[lo, hi]`, where the caller knows there is exactly one.
    pub fn from_isolating(poly: Arc<Poly>, lo: Rational, hi: Rational) -> Self {
        if sign_at(&poly, &lo) == 0 {
            return RealAlg::rational(lo);
        }
        if sign_at(&poly, &hi) == 0 {
            return RealAlg::rational(hi);
        }
        RealAlg { poly, lo, hi }
    }

    /// Whether the value is the rational `lo == hi`.
    pub fn is_rational(&self) -> bool {
        self.lo == self.hi
    }

    /// Halves the interval, keeping the root.
    pub fn bisect(&mut self) {
        if self.is_rational() {
            return;
        }
        let mid = Rational::from(&self.lo + &self.hi) / 2u32;
        self.restrict_at(mid);
    }

    /// Replaces the interval by the half on the root's side of `x`, or by `x` itself when it is
    /// the root; `x` must lie in `[lo, hi]`.
    fn restrict_at(&mut self, x: Rational) {
        let s = sign_at(&self.poly, &x);
        if s == 0 {
            *self = RealAlg::rational(x);
        } else if s == sign_at(&self.poly, &self.lo) {
            self.lo = x;
        } else {
            self.hi = x;
        }
    }

    /// Whether the root lies in the closed interval `[a, b]`, a subinterval of `[lo, hi]`.
    fn root_in(&self, a: &Rational, b: &Rational) -> bool {
        if self.is_rational() {
            return *a <= self.lo && self.lo <= *b;
        }
        let (sa, sb) = (sign_at(&self.poly, a), sign_at(&self.poly, b));
        sa == 0 || sb == 0 || sa != sb
    }

    /// Shrinks the interval to width at most `w`.
    pub fn refine_to(&mut self, w: &Rational) {
        while !self.is_rational() && Rational::from(&self.hi - &self.lo) > *w {
            self.bisect();
        }
    }

    /// Exact comparison of two real algebraic numbers.
    pub fn cmp(&self, other: &RealAlg) -> Ordering {
        let (mut x, mut y) = (self.clone(), other.clone());
        let mut common: Option<Poly> = None;
        loop {
            if x.hi < y.lo {
                return Ordering::Less;
            }
            if y.hi < x.lo {
                return Ordering::Greater;
            }
            if x.is_rational() && y.is_rational() {
                return x.lo.cmp(&y.lo);
            }
            // Both roots in the overlap J and a common factor vanishing in J: equal.
            let a = (&x.lo).max(&y.lo).clone();
            let b = (&x.hi).min(&y.hi).clone();
            let (xin, yin) = (x.root_in(&a, &b), y.root_in(&a, &b));
            if xin && yin {
                let g = common.get_or_insert_with(|| gcd(&x.poly, &y.poly));
                if degree(g).is_some_and(|n| n > 0) {
                    let gr = RealAlg {
                        poly: Arc::new(g.clone()),
                        lo: a.clone(),
                        hi: b.clone(),
                    };
                    if gr.root_in(&a, &b) {
                        return Ordering::Equal;
                    }
                }
                x.shrink_to(&a, &b);
                y.shrink_to(&a, &b);
                x.bisect();
                y.bisect();
            } else {
                // A root outside the closed overlap J has positive distance from it: halving
                // its interval eventually separates the two intervals.
                if !xin {
                    x.bisect();
                }
                if !yin {
                    y.bisect();
                }
            }
        }
    }

    fn shrink_to(&mut self, a: &Rational, b: &Rational) {
        if self.is_rational() {
            return;
        }
        if *a > self.lo {
            self.restrict_at(a.clone());
        }
        if !self.is_rational() && *b < self.hi {
            self.restrict_at(b.clone());
        }
    }

    /// A rational approximation: the midpoint.
    pub fn midpoint(&self) -> Rational {
        Rational::from(&self.lo + &self.hi) / 2u32
    }
}

/// The real roots of square-free non-constant `p`, increasing, each as a [`RealAlg`].
pub(crate) fn isolate_real_roots(p: &[Rational]) -> Vec<RealAlg> {
    let mut out = Vec::new();
    let mut rest = trim(p.to_vec());
    // Rational roots met at bisection points are deflated away, so the Sturm invariant
    // (no root at an interval end) holds for what remains.
    'restart: loop {
        match degree(&rest) {
            None | Some(0) => break,
            Some(1) => {
                out.push(RealAlg::rational(-Rational::from(&rest[0] / &rest[1])));
                break;
            }
            _ => {}
        }
        let shared = Arc::new(rest.clone());
        let seq = sturm_sequence(&rest);
        let bound = root_bound(&rest);
        let lo = Rational::from(-&bound);
        let mut stack = vec![(
            lo.clone(),
            bound.clone(),
            sign_variations(&seq, &lo),
            sign_variations(&seq, &bound),
        )];
        let mut found = Vec::new();
        while let Some((a, b, va, vb)) = stack.pop() {
            let n = va - vb;
            if n == 0 {
                continue;
            }
            if n == 1 {
                found.push(RealAlg {
                    poly: shared.clone(),
                    lo: a,
                    hi: b,
                });
                continue;
            }
            let m = Rational::from(&a + &b) / 2u32;
            if sign_at(&rest, &m) == 0 {
                out.push(RealAlg::rational(m.clone()));
                rest = divrem(&rest, &[Rational::from(-&m), Rational::from(1)]).0;
                continue 'restart;
            }
            let vm = sign_variations(&seq, &m);
            stack.push((m.clone(), b, vm, vb));
            stack.push((a, m, va, vm));
        }
        out.extend(found);
        break;
    }
    out.sort_by(|x, y| x.cmp(y));
    out
}

/// A refinement width relative to magnitude: max(1, |x|)·2⁻⁶⁰.
pub(crate) fn relative_width(x: &Rational) -> Rational {
    let mag = Rational::from(x.abs_ref()).max(Rational::from(1));
    mag * Rational::from_f64(f64::powi(2.0, -60)).expect("finite")
}
