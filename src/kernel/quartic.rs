//! The filter's quartic solver: approximate all four complex roots in floating point, then certify
//! them with Gershgorin discs of the Weierstrass matrix (proofs/intersection.md, "Certifying the
//! roots"). Certification succeeds only when every root is simple and well separated; anything
//! else goes to the exact path.

use super::fe::Fe;

/// Minimal complex arithmetic for the solver.
#[derive(Debug, Clone, Copy, PartialEq)]
struct C {
    re: f64,
    im: f64,
}

impl C {
    const fn real(re: f64) -> C {
        C { re, im: 0.0 }
    }
    fn add(self, o: C) -> C {
        C {
            re: self.re + o.re,
            im: self.im + o.im,
        }
    }
    fn sub(self, o: C) -> C {
        C {
            re: self.re - o.re,
            im: self.im - o.im,
        }
    }
    fn mul(self, o: C) -> C {
        C {
            re: self.re * o.re - self.im * o.im,
            im: self.re * o.im + self.im * o.re,
        }
    }
    fn scale(self, k: f64) -> C {
        C {
            re: self.re * k,
            im: self.im * k,
        }
    }
    fn div(self, o: C) -> C {
        let d = o.re * o.re + o.im * o.im;
        C {
            re: (self.re * o.re + self.im * o.im) / d,
            im: (self.im * o.re - self.re * o.im) / d,
        }
    }
    fn abs(self) -> f64 {
        // Not hypot: 2 ulp is enough here and hypot dominates the filter's cost.
        (self.re * self.re + self.im * self.im).sqrt()
    }
    fn sqrt(self) -> C {
        let r = self.abs();
        let re = ((r + self.re) * 0.5).max(0.0).sqrt();
        let im = ((r - self.re) * 0.5).max(0.0).sqrt();
        C {
            re,
            im: if self.im < 0.0 { -im } else { im },
        }
    }
}

/// Up to four certified roots, increasing, without allocating.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Roots {
    roots: [Isolated; 4],
    len: usize,
}

impl Roots {
    /// The roots as a slice.
    pub fn as_slice(&self) -> &[Isolated] {
        &self.roots[..self.len]
    }
}

/// A certified simple real root: exactly one root of every polynomial in the coefficient box lies
/// in `[t − rad, t + rad]`, and it is real.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Isolated {
    pub t: f64,
    pub rad: f64,
}

/// Largest real root of the monic cubic x³ + a x² + b x + c.
pub(crate) fn cubic_largest_root(a: f64, b: f64, c: f64) -> f64 {
    let p = b - a * a / 3.0;
    let q = 2.0 * a * a * a / 27.0 - a * b / 3.0 + c;
    let disc = 0.25 * q * q + p * p * p / 27.0;
    let y = if disc > 0.0 {
        let s = disc.sqrt();
        let u = (-0.5 * q - q.signum() * s).cbrt();
        if u == 0.0 { 0.0 } else { u - p / (3.0 * u) }
    } else if p < 0.0 {
        let r = (-p / 3.0).sqrt();
        let arg = (-0.5 * q / (r * r * r)).clamp(-1.0, 1.0);
        2.0 * r * (arg.acos() / 3.0).cos()
    } else {
        0.0
    };
    let mut x = y - a / 3.0;
    for _ in 0..2 {
        let f = ((x + a) * x + b) * x + c;
        let df = (3.0 * x + 2.0 * a) * x + b;
        if df == 0.0 {
            break;
        }
        x -= f / df;
    }
    x
}

/// Roots of z² + b z + c (complex).
fn quadratic_roots(b: C, c: C) -> [C; 2] {
    let s = b.mul(b).sub(c.scale(4.0)).sqrt();
    // Avoid cancellation: q = −(b + sign·s)/2, roots q and c/q.
    let q = if b.re * s.re + b.im * s.im >= 0.0 {
        b.add(s)
    } else {
        b.sub(s)
    }
    .scale(-0.5);
    if q.abs() == 0.0 {
        [C::real(0.0), C::real(0.0)]
    } else {
        [q, c.div(q)]
    }
}

/// Approximate roots of c4 t⁴ + … + c0 (c4 ≠ 0) by Ferrari's method.
fn approximate_roots(c: [f64; 5]) -> [C; 4] {
    let (a, b, cc, d) = (c[3] / c[4], c[2] / c[4], c[1] / c[4], c[0] / c[4]);
    let a2 = a * a;
    let p = b - 0.375 * a2;
    let q = cc - 0.5 * a * b + 0.125 * a2 * a;
    let r = d - 0.25 * a * cc + a2 * b / 16.0 - 3.0 * a2 * a2 / 256.0;
    let shift = C::real(-0.25 * a);
    let m = cubic_largest_root(p, 0.25 * p * p - r, -0.125 * q * q);
    let ys = if m > 0.0 && q != 0.0 {
        let s = (2.0 * m).sqrt();
        let k = q / (2.0 * s);
        let [y1, y2] = quadratic_roots(C::real(-s), C::real(0.5 * p + m + k));
        let [y3, y4] = quadratic_roots(C::real(s), C::real(0.5 * p + m - k));
        [y1, y2, y3, y4]
    } else {
        // Biquadratic: y⁴ + p y² + r.
        let [w1, w2] = quadratic_roots(C::real(p), C::real(r));
        let (s1, s2) = (w1.sqrt(), w2.sqrt());
        [s1, s1.scale(-1.0), s2, s2.scale(-1.0)]
    };
    ys.map(|y| y.add(shift))
}

fn horner(c: &[f64; 5], z: C) -> (C, C) {
    let mut p = C::real(c[4]);
    let mut dp = C::real(0.0);
    for k in (0..4).rev() {
        dp = dp.mul(z).add(p);
        p = p.mul(z).add(C::real(c[k]));
    }
    (p, dp)
}

/// Newton polishing of a complex root (at most two steps; Ferrari is already close).
fn polish(c: &[f64; 5], mut z: C) -> C {
    for _ in 0..2 {
        let (p, dp) = horner(c, z);
        if dp.re == 0.0 && dp.im == 0.0 {
            break;
        }
        let step = p.div(dp);
        let next = z.sub(step);
        if !(next.re.is_finite() && next.im.is_finite()) {
            break;
        }
        z = next;
        if step.abs() <= 4.0 * U * z.abs() {
            break;
        }
    }
    z
}

/// Newton polishing of a real root, in real arithmetic.
fn polish_real(c: &[f64; 5], mut x: f64) -> f64 {
    for _ in 0..2 {
        let (mut p, mut dp) = (c[4], 0.0);
        for k in (0..4).rev() {
            dp = dp * x + p;
            p = p * x + c[k];
        }
        if dp == 0.0 {
            break;
        }
        let step = p / dp;
        let next = x - step;
        if !next.is_finite() {
            break;
        }
        x = next;
        if step.abs() <= 4.0 * U * x.abs() {
            break;
        }
    }
    x
}

/// Ferrari's roots of c4 t⁴ + … + c0 (c4 ≠ 0), those real up to noise (|Im| ≤ 10⁻⁷·max(1, |z|))
/// snapped onto the axis and Newton-polished in real arithmetic.
fn snapped_roots(v: &[f64; 5]) -> [C; 4] {
    approximate_roots(*v).map(|w| {
        if w.im.abs() <= 1e-7 * w.abs().max(1.0) {
            C::real(polish_real(v, w.re))
        } else {
            w
        }
    })
}

/// The real roots of a quartic with `f64` coefficients (c4 ≠ 0), with no error bound: the
/// snapped roots of [`certified_real_roots`]'s first step, increasing. For the plain
/// floating-point kernel.
pub(crate) fn float_real_roots(v: &[f64; 5]) -> Vec<f64> {
    let mut out: Vec<f64> = snapped_roots(v)
        .iter()
        .filter(|w| w.im == 0.0 && w.re.is_finite())
        .map(|w| w.re)
        .collect();
    out.sort_by(f64::total_cmp);
    out
}

/// Unit roundoff, and the relative slack applied to the final radii and separations.
const U: f64 = 1.0 / 9_007_199_254_740_992.0;
const SLACK: f64 = 1.0 / 1_099_511_627_776.0; // 2^-40

/// Certifies the real roots of the quartic whose exact coefficients lie in the boxes `c`
/// (`c[k]` multiplies t^k). Returns them increasing, or `None` when the filter cannot decide
/// (a multiple or clustered root, a leading coefficient not certified non-zero, overflow).
pub(crate) fn certified_real_roots(c: &[Fe; 5]) -> Option<Roots> {
    let lead = c[4].mig();
    if !(lead > 0.0) {
        return None;
    }
    let v = c.map(|x| x.v);
    let mut z = snapped_roots(&v);
    // Polish one root of each conjugate pair, whose partner is set to its conjugate.
    let (mut upper, mut lower) = ([usize::MAX; 4], [usize::MAX; 4]);
    let (mut n_upper, mut n_lower) = (0, 0);
    for (k, w) in z.iter().enumerate() {
        if w.im > 0.0 {
            upper[n_upper] = k;
            n_upper += 1;
        } else if w.im < 0.0 {
            lower[n_lower] = k;
            n_lower += 1;
        }
    }
    if n_upper != n_lower {
        return None;
    }
    for &i in &upper[..n_upper] {
        let zi = polish(&v, z[i]);
        let conj = C {
            re: zi.re,
            im: -zi.im,
        };
        let pos = (0..n_lower).min_by(|&x, &y| {
            z[lower[x]]
                .sub(conj)
                .abs()
                .total_cmp(&z[lower[y]].sub(conj).abs())
        })?;
        let j = lower[pos];
        lower[pos] = lower[n_lower - 1];
        n_lower -= 1;
        z[i] = zi;
        z[j] = conj;
    }
    if z.iter().any(|w| !(w.re.is_finite() && w.im.is_finite())) {
        return None;
    }
    // Gershgorin discs of diag(z) − 1·Wᵀ: D(z_i − W_i, 3|W_i|) ⊂ D(z_i, 4|W_i|), where
    // W_i = P(z_i) / (c4 Π_{j≠i}(z_i − z_j)).
    let mut rad = [0.0f64; 4];
    for i in 0..4 {
        if z[i].im < 0.0 {
            continue;
        }
        let r = z[i].abs();
        let (p, _) = horner(&v, z[i]);
        let (mut abs_poly, mut err_poly, mut pow) = (0.0, 0.0, 1.0);
        for k in 0..5 {
            abs_poly += v[k].abs() * pow;
            err_poly += c[k].e * pow;
            pow *= r;
        }
        let num = p.abs() + 128.0 * U * abs_poly + err_poly;
        let mut den = lead;
        for j in 0..4 {
            if j != i {
                den *= z[i].sub(z[j]).abs();
            }
        }
        if !(den > 0.0) {
            return None;
        }
        rad[i] = 4.0 * num / den * (1.0 + SLACK);
        if !rad[i].is_finite() {
            return None;
        }
    }
    // A conjugate root's disc is the mirror image of its partner's.
    for i in 0..4 {
        if z[i].im < 0.0 {
            let j = (0..4).find(|&j| z[j].im == -z[i].im && z[j].re == z[i].re)?;
            rad[i] = rad[j];
        }
    }
    for i in 0..4 {
        for j in i + 1..4 {
            if !(z[i].sub(z[j]).abs() * (1.0 - SLACK) > rad[i] + rad[j]) {
                return None;
            }
        }
    }
    let mut out = Roots {
        roots: [Isolated { t: 0.0, rad: 0.0 }; 4],
        len: 0,
    };
    for i in 0..4 {
        if z[i].im == 0.0 {
            out.roots[out.len] = Isolated {
                t: z[i].re,
                rad: rad[i],
            };
            out.len += 1;
        } else if !(z[i].im.abs() * (1.0 - SLACK) > rad[i]) {
            return None;
        }
    }
    out.roots[..out.len].sort_unstable_by(|a, b| a.t.total_cmp(&b.t));
    Some(out)
}
