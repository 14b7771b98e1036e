//! Adaptive Gauss–Kronrod quadrature for the density integrals along arcs and segments
//! (proofs/quadrature.md): the path is first cut so that every Gaussian bump of the density is
//! resolved on its own scale wherever it matters (within ±2σ per panel), then the panel with the
//! largest error estimate is bisected until the estimates meet a tolerance relative to the
//! integral's scale, within a fixed budget of panels.

use super::density::GaussianBump;

/// Relative tolerance: the estimated error of an integral is at most `EPS` times the integral
/// of its integrand's absolute value (the largest such among the components of a vector
/// integrand).
pub const EPS: f64 = 1e-12;

/// At most this many panels (15 integrand evaluations each) per integral: the cost bound.
pub const MAX_PANELS: usize = 2048;

/// At most this many of them from the resolution cuts (the rest for error-driven bisection).
const MAX_CUT_PANELS: usize = 1024;

/// Bisection depth of the resolution cuts: panels narrower than 2⁻⁶⁰ of the path cannot be told
/// apart in `f64`.
const MAX_DEPTH: u32 = 60;

/// A bump is resolved where it matters: within `REACH` standard deviations of its mean
/// (e^{−REACH²/2} ≈ 2.6·10⁻¹⁸ of its peak beyond).
const REACH: f64 = 9.0;

/// The largest extent, in standard deviations, of a resolved panel about its middle.
const RESOLUTION: f64 = 2.0;

/// A parametrized path t ↦ p(t) with bounds on how far it strays over a parameter interval.
pub trait Path {
    /// p(t).
    fn point(&self, t: f64) -> [f64; 2];
    /// Per coordinate j, a bound on |p_j(t) − p_j(mid)| for |t − mid| ≤ half.
    fn deviation(&self, mid: f64, half: f64) -> [f64; 2];
}

/// The arc φ ↦ c + M·(cos φ, sin φ) of an ellipse.
#[derive(Debug, Clone, Copy)]
pub struct ArcPath {
    /// c.
    pub center: [f64; 2],
    /// M, row-major.
    pub matrix: [[f64; 2]; 2],
}

impl Path for ArcPath {
    fn point(&self, t: f64) -> [f64; 2] {
        let (s, c) = t.sin_cos();
        let m = &self.matrix;
        [
            self.center[0] + m[0][0] * c + m[0][1] * s,
            self.center[1] + m[1][0] * c + m[1][1] * s,
        ]
    }

    /// Taylor with remainder: |u(t) − u(m) − u'(m)(t − m)| ≤ (t − m)²/2 since |u''| = 1.
    fn deviation(&self, mid: f64, half: f64) -> [f64; 2] {
        let (s, c) = mid.sin_cos();
        let m = &self.matrix;
        std::array::from_fn(|j| {
            let speed = (-m[j][0] * s + m[j][1] * c).abs();
            speed * half + 0.5 * m[j][0].hypot(m[j][1]) * half * half
        })
    }
}

/// The segment s ↦ p + s·d.
#[derive(Debug, Clone, Copy)]
pub struct SegmentPath {
    /// p.
    pub start: [f64; 2],
    /// d.
    pub direction: [f64; 2],
}

impl Path for SegmentPath {
    fn point(&self, t: f64) -> [f64; 2] {
        std::array::from_fn(|j| self.start[j] + t * self.direction[j])
    }

    fn deviation(&self, _mid: f64, half: f64) -> [f64; 2] {
        self.direction.map(|d| d.abs() * half)
    }
}

/// Which Gaussian factor of each bump the integrand carries, which decides where it matters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Factor {
    /// φ itself: bump k contributes w·e^{−|ζ|²/2}, ζ = ((x − μx)/σx, (y − μy)/σy); it matters
    /// where |ζ| ≤ `REACH`.
    Value,
    /// The x-antiderivative Φ: w·σx√(π/2)·e^{−ζy²/2}·erf(ζx/√2); it matters where
    /// |ζy| ≤ `REACH`, and varies in x only where also |ζx| ≤ `REACH` (erf is flat beyond).
    XAntiderivative,
}

/// Whether panel [a, b] must be cut: some bump matters on it and is not resolved, i.e. the
/// path may move by more than `RESOLUTION` standard deviations from the panel's middle.
fn unresolved(path: &dyn Path, a: f64, b: f64, bumps: &[GaussianBump], factor: Factor) -> bool {
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    let p = path.point(mid);
    let dev = path.deviation(mid, half);
    bumps.iter().filter(|g| g.weight > 0.0).any(|g| {
        // Distances in standard deviations: no overflow to NaN (dev, |p − μ| finite, σ > 0).
        let extent = |j: usize| dev[j] / g.sigma[j];
        let near = |j: usize| ((p[j] - g.mean[j]).abs() - dev[j]).max(0.0) / g.sigma[j];
        let resolved = extent(1) <= RESOLUTION && (extent(0) <= RESOLUTION || near(0) > REACH);
        matters(p, dev, g, factor) && !resolved
    })
}

/// The relative accuracy of the integrand's values on panel [a, b]: ε, or ε·|p|/σ for the
/// narrowest bump that matters there, since a point of the path is placed to about ε|p| and
/// the bump varies on the scale σ.
fn noise(path: &dyn Path, a: f64, b: f64, bumps: &[GaussianBump], factor: Factor) -> f64 {
    let (mid, half) = (0.5 * (a + b), 0.5 * (b - a));
    let p = path.point(mid);
    let dev = path.deviation(mid, half);
    let size = p[0].abs().max(p[1].abs());
    bumps
        .iter()
        .filter(|g| g.weight > 0.0 && matters(p, dev, g, factor))
        .fold(f64::EPSILON, |n, g| {
            n.max(f64::EPSILON * size / g.sigma[0].min(g.sigma[1]))
        })
}

/// Whether bump `g` matters somewhere within `dev` of `p` (`REACH` standard deviations).
fn matters(p: [f64; 2], dev: [f64; 2], g: &GaussianBump, factor: Factor) -> bool {
    let near = |j: usize| ((p[j] - g.mean[j]).abs() - dev[j]).max(0.0) / g.sigma[j];
    match factor {
        Factor::Value => near(0).hypot(near(1)) <= REACH,
        Factor::XAntiderivative => near(1) <= REACH,
    }
}

/// The resolution cuts of [a, b], in order: bisect until every bump is resolved where it
/// matters (or the depth or panel budget is reached).
fn cuts(
    path: &dyn Path,
    a: f64,
    b: f64,
    bumps: &[GaussianBump],
    factor: Factor,
) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    if bumps.is_empty() {
        out.push((a, b));
        return out;
    }
    // Depth first, right half pushed first so panels come out in order.
    let mut stack = vec![(a, b, 0u32)];
    while let Some((lo, hi, depth)) = stack.pop() {
        let room = out.len() + stack.len() + 2 <= MAX_CUT_PANELS;
        let mid = 0.5 * (lo + hi);
        if depth < MAX_DEPTH
            && room
            && mid > lo
            && mid < hi
            && unresolved(path, lo, hi, bumps, factor)
        {
            stack.push((mid, hi, depth + 1));
            stack.push((lo, mid, depth + 1));
        } else {
            out.push((lo, hi));
        }
    }
    out
}

/// Kronrod nodes on [0, 1] (the rule is symmetric), odd indices being the 7-point Gauss nodes;
/// index 7 is the centre.
const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// Kronrod weights of `XGK`.
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// Gauss weights of XGK[1], XGK[3], XGK[5], XGK[7].
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// One panel: the 15-point Kronrod value, its error estimate and ∫|f|, per component.
#[derive(Debug, Clone, Copy)]
struct Panel<const N: usize> {
    a: f64,
    b: f64,
    value: [f64; N],
    error: [f64; N],
    magnitude: [f64; N],
    /// Every component's estimate is its rounding floor: bisecting cannot improve it.
    at_floor: bool,
    /// The rounding floor of the error, per component: 50·noise·∫|f|.
    floor: [f64; N],
}

impl<const N: usize> Panel<N> {
    /// The largest error estimate among the components.
    fn worst(&self) -> f64 {
        self.error.iter().fold(0.0, |m, &e| m.max(e))
    }

    /// The estimates beyond their rounding floors.
    fn excess(&self) -> [f64; N] {
        std::array::from_fn(|c| self.error[c] - self.floor[c])
    }
}

/// The Gauss–Kronrod (7, 15) pair on [a, b], with QUADPACK's error estimate: |K₁₅ − G₇|
/// scaled by (200|K₁₅ − G₇|/I_asc)^{3/2} (I_asc = ∫|f − mean f|), never below 50·`noise`·∫|f|
/// (`noise` the relative accuracy of f's values).
fn gk15<const N: usize>(f: &dyn Fn(f64) -> [f64; N], a: f64, b: f64, noise: f64) -> Panel<N> {
    let (centre, half) = (0.5 * (a + b), 0.5 * (b - a));
    let mut fv = [[0.0; N]; 15];
    fv[7] = f(centre);
    for j in 0..7 {
        let x = half * XGK[j];
        fv[j] = f(centre - x);
        fv[14 - j] = f(centre + x);
    }
    let weight_k = |i: usize| WGK[if i <= 7 { i } else { 14 - i }];
    let weight_g = |i: usize| {
        let j = if i <= 7 { i } else { 14 - i };
        if j % 2 == 1 { WG[j / 2] } else { 0.0 }
    };
    let mut p = Panel {
        a,
        b,
        value: [0.0; N],
        error: [0.0; N],
        magnitude: [0.0; N],
        at_floor: true,
        floor: [0.0; N],
    };
    for c in 0..N {
        let (mut k, mut g, mut abs) = (0.0, 0.0, 0.0);
        for (i, v) in fv.iter().enumerate() {
            k += weight_k(i) * v[c];
            g += weight_g(i) * v[c];
            abs += weight_k(i) * v[c].abs();
        }
        let mean = 0.5 * k;
        let asc: f64 = fv
            .iter()
            .enumerate()
            .map(|(i, v)| weight_k(i) * (v[c] - mean).abs())
            .sum::<f64>()
            * half.abs();
        let abs = abs * half.abs();
        let mut err = ((k - g) * half).abs();
        if asc != 0.0 && err != 0.0 {
            err = asc * (200.0 * err / asc).powf(1.5).min(1.0);
        }
        let floor = 50.0 * noise * abs;
        if abs > f64::MIN_POSITIVE / (50.0 * f64::EPSILON) && err <= floor {
            err = floor;
        } else {
            p.at_floor = false;
        }
        p.value[c] = k * half;
        p.error[c] = err;
        p.magnitude[c] = abs;
        p.floor[c] = floor;
    }
    p
}

/// ∫_a^b f(t) dt along `path` for an integrand carrying the Gaussian `factor` of `bumps`:
/// resolution cuts first, then bisection of the panel with the largest error estimate until the
/// summed estimates are at most `EPS`·max_c ∫|f_c|, or `MAX_PANELS` panels are used.
///
/// ```
/// use ptzcov::coverage::quadrature::{integrate, Factor, SegmentPath};
/// use ptzcov::coverage::GaussianBump;
/// // A Gaussian of σ = 10⁻⁴ along a segment through its mean: ∫ = σ√(2π).
/// let g = GaussianBump { weight: 1.0, mean: [0.3, 0.0], sigma: [1e-4, 1e-4] };
/// let path = SegmentPath { start: [0.0, 0.0], direction: [1.0, 0.0] };
/// let f = |t: f64| [(-0.5 * ((t - 0.3) / 1e-4).powi(2)).exp()];
/// let [v] = integrate(&path, 0.0, 1.0, &[g], Factor::Value, &f);
/// assert!((v - 1e-4 * (2.0 * std::f64::consts::PI).sqrt()).abs() < 1e-15);
/// ```
pub fn integrate<const N: usize>(
    path: &dyn Path,
    a: f64,
    b: f64,
    bumps: &[GaussianBump],
    factor: Factor,
    f: &dyn Fn(f64) -> [f64; N],
) -> [f64; N] {
    if a == b {
        return [0.0; N];
    }
    let panel = |lo: f64, hi: f64| gk15(f, lo, hi, noise(path, lo, hi, bumps, factor));
    let mut panels: Vec<Panel<N>> = cuts(path, a, b, bumps, factor)
        .into_iter()
        .map(|(lo, hi)| panel(lo, hi))
        .collect();
    let mut heap: std::collections::BinaryHeap<(Worst, usize)> = panels
        .iter()
        .enumerate()
        .filter(|(_, p)| !p.at_floor)
        .map(|(k, p)| (Worst(p.worst()), k))
        .collect();
    // Σ (estimate − rounding floor) and Σ ∫|f|, per component.
    let (mut excess, mut magnitude) = ([0.0; N], [0.0; N]);
    for p in &panels {
        add(&mut excess, &p.excess(), 1.0);
        add(&mut magnitude, &p.magnitude, 1.0);
    }
    while panels.len() < MAX_PANELS {
        // Done when the estimates exceed their rounding floors by at most the tolerance.
        let tol = EPS * magnitude.iter().fold(0.0, |m: f64, &v| m.max(v));
        if excess.iter().all(|&e| e <= tol) {
            break;
        }
        let Some((Worst(worst), k)) = heap.pop() else {
            break;
        };
        if worst == 0.0 {
            break;
        }
        let old = panels[k];
        let mid = 0.5 * (old.a + old.b);
        if !(mid > old.a && mid < old.b) {
            // Too narrow to bisect in f64: keep it as it is.
            continue;
        }
        let (left, right) = (panel(old.a, mid), panel(mid, old.b));
        add(&mut excess, &old.excess(), -1.0);
        add(&mut magnitude, &old.magnitude, -1.0);
        for p in [&left, &right] {
            add(&mut excess, &p.excess(), 1.0);
            add(&mut magnitude, &p.magnitude, 1.0);
        }
        panels[k] = left;
        panels.push(right);
        for (p, at) in [(left, k), (right, panels.len() - 1)] {
            if !p.at_floor {
                heap.push((Worst(p.worst()), at));
            }
        }
    }
    // Sum in order along the path (deterministic, independent of the heap's order).
    panels.sort_by(|p, q| p.a.total_cmp(&q.a));
    let mut out = [0.0; N];
    for p in &panels {
        add(&mut out, &p.value, 1.0);
    }
    out
}

/// acc += sign·v, component-wise.
fn add<const N: usize>(acc: &mut [f64; N], v: &[f64; N], sign: f64) {
    for (a, x) in acc.iter_mut().zip(v) {
        *a += sign * x;
    }
}

/// An error estimate ordered for the heap (never NaN for finite integrands).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Worst(f64);

impl Eq for Worst {}

impl PartialOrd for Worst {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Worst {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}
