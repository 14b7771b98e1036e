//! Shared generators for the integration tests: the paper's region and limits, and seeded
//! random swarms in it.
#![allow(dead_code)]

use ptzcov::coverage::Partition;
use ptzcov::coverage::{
    Agent, AgentLimits, AgentState, CameraMode, GaussianMixture, Region, Swarm,
};
use ptzcov::kernel::{Ellipse, Kernel};
use std::f64::consts::PI;

/// The paper's region Ω (NOTES.md), area 5.080875.
pub fn paper_region() -> Region {
    Region::new(ptzcov::workload::OCTAGON.to_vec()).expect("the paper's region is valid")
}

/// The paper's limits with z ∈ [0.3, 1.8] (case study II) and uncertainty `r`.
pub fn paper_limits(r: f64) -> AgentLimits {
    AgentLimits {
        r,
        ..ptzcov::workload::launch_limits()
    }
}

pub use ptzcov::workload::Rng;

/// A random state inside the paper's limits with ground position in Ω.
pub fn random_agent(rng: &mut Rng, region: &Region) -> Agent {
    let limits = paper_limits(rng.range(0.02, 0.15));
    loop {
        let q = [rng.range(0.0, 3.0), rng.range(0.0, 2.3)];
        if region.contains(q) {
            let state = AgentState {
                x: q[0],
                y: q[1],
                z: rng.range(0.4, 1.6),
                theta: rng.range(-PI, PI),
                h: rng.range(-0.6, 0.6),
                delta: rng.range(limits.delta_min, limits.delta_max),
            };
            return Agent { state, limits };
        }
    }
}

/// `n` random agents in the paper's region.
pub fn random_swarm(seed: u64, n: usize) -> Swarm {
    let mut rng = Rng::new(seed);
    let region = paper_region();
    let agents = (0..n).map(|_| random_agent(&mut rng, &region)).collect();
    Swarm::new(region, agents, CameraMode::Ptz)
}

/// Two downward-looking agents (circles) whose guaranteed discs are `gap` apart (negative:
/// overlapping by |gap|), plus `extra` random agents.
pub fn near_tangent_swarm(seed: u64, gap: f64, extra: usize) -> Swarm {
    let mut rng = Rng::new(seed);
    let region = paper_region();
    let limits = paper_limits(0.05);
    let (z1, z2) = (rng.range(0.6, 1.2), rng.range(0.6, 1.2));
    let delta = 0.45;
    let r1 = z1 * f64::tan(delta) - limits.r;
    let r2 = z2 * f64::tan(delta) - limits.r;
    let angle = rng.range(-0.5, 0.5);
    let c1 = [1.2, 1.1];
    let d = r1 + r2 + gap;
    let c2 = [c1[0] + d * angle.cos(), c1[1] + d * angle.sin()];
    let circle = |c: [f64; 2], z: f64| Agent {
        state: AgentState {
            x: c[0],
            y: c[1],
            z,
            theta: 0.0,
            h: 0.0,
            delta,
        },
        limits,
    };
    let mut agents = vec![circle(c1, z1), circle(c2, z2)];
    agents.extend((0..extra).map(|_| random_agent(&mut rng, &region)));
    Swarm::new(region, agents, CameraMode::Ptz)
}
pub mod ellipse_clip;

/// Three agents in the paper's region: agent 0 is better than agents 1 and 2, which tie over a
/// common region that agent 0 overlaps, so arcs of ∂W_0 border that common region.
pub fn common_region_swarm() -> Swarm {
    let limits = paper_limits(0.05);
    let j = AgentState {
        x: 1.0,
        y: 1.0,
        z: 1.2,
        theta: 0.0,
        h: 0.0,
        delta: 0.45,
    };
    let k = AgentState { x: 1.4, ..j };
    let i = AgentState {
        x: 1.2,
        y: 1.35,
        z: 0.6,
        theta: 0.5,
        h: 0.1,
        delta: 0.4,
    };
    let agents = [i, j, k].map(|state| Agent { state, limits });
    Swarm::new(paper_region(), agents.to_vec(), CameraMode::Ptz)
}

/// The exact H of a swarm.
pub fn objective(s: &Swarm) -> f64 {
    Partition::new(s, &Kernel::new()).objective()
}

/// H as a function of an offset of agent i's state component k.
pub fn along(s: &Swarm, i: usize, k: usize) -> impl Fn(f64) -> f64 + '_ {
    move |eps| {
        let mut t = s.clone();
        let mut x = t.agents[i].state.to_array();
        x[k] += eps;
        t.agents[i].state = AgentState::from_array(x);
        objective(&t)
    }
}

/// One panel of [`adaptive_simpson`]: its ends, the integrand at the ends and the middle, and
/// Simpson's value.
#[derive(Clone, Copy)]
struct Simpson {
    a: f64,
    b: f64,
    fa: f64,
    fm: f64,
    fb: f64,
    whole: f64,
}

impl Simpson {
    fn new(f: &dyn Fn(f64) -> f64, a: f64, fa: f64, b: f64, fb: f64) -> Self {
        let fm = f(0.5 * (a + b));
        let whole = (b - a) / 6.0 * (fa + 4.0 * fm + fb);
        Simpson {
            a,
            b,
            fa,
            fm,
            fb,
            whole,
        }
    }

    fn refine(self, f: &dyn Fn(f64) -> f64, tol: f64, depth: u32) -> f64 {
        let m = 0.5 * (self.a + self.b);
        let left = Simpson::new(f, self.a, self.fa, m, self.fm);
        let right = Simpson::new(f, m, self.fm, self.b, self.fb);
        let delta = left.whole + right.whole - self.whole;
        if depth == 0 || delta.abs() <= 15.0 * tol {
            return left.whole + right.whole + delta / 15.0;
        }
        left.refine(f, 0.5 * tol, depth - 1) + right.refine(f, 0.5 * tol, depth - 1)
    }
}

/// Adaptive Simpson's rule on [a, b] to absolute tolerance `tol` (with the Richardson
/// correction), depth at most 40: an independent reference for the quadrature.
pub fn adaptive_simpson(f: &dyn Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> f64 {
    Simpson::new(f, a, f(a), b, f(b)).refine(f, tol, 40)
}

/// A brute-force reference for densities: ∫ φ over the ellipse `e`, by slices x = const whose
/// y-integral is in closed form (erf of each bump along y), and the x-integral by
/// [`adaptive_simpson`] in t with x = c_x + X sin t (smooth at the ends), from 64 pieces and a
/// cut at every bump's μx.
pub fn reference_ellipse_mass(e: &Ellipse, d: &GaussianMixture) -> f64 {
    let (c, m) = (e.center(), e.matrix());
    // Q = M⁻ᵀM⁻¹: (q − c)ᵀQ(q − c) ≤ 1 inside.
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let inv = [
        [m[1][1] / det, -m[0][1] / det],
        [-m[1][0] / det, m[0][0] / det],
    ];
    let q = |i: usize, j: usize| inv[0][i] * inv[0][j] + inv[1][i] * inv[1][j];
    let (q11, q12, q22) = (q(0, 0), q(0, 1), q(1, 1));
    let half_x = (m[0][0] * m[0][0] + m[0][1] * m[0][1]).sqrt();
    let slice = |t: f64| {
        let dx = half_x * t.sin();
        let disc = (q12 * q12 * dx * dx - q22 * (q11 * dx * dx - 1.0))
            .max(0.0)
            .sqrt();
        let (y1, y2) = (
            c[1] + (-q12 * dx - disc) / q22,
            c[1] + (-q12 * dx + disc) / q22,
        );
        let x = c[0] + dx;
        let bumps: f64 = d
            .bumps
            .iter()
            .map(|g| {
                let s = g.sigma[1] * std::f64::consts::SQRT_2;
                let ey = libm::erf((y2 - g.mean[1]) / s) - libm::erf((y1 - g.mean[1]) / s);
                let ex = (-0.5 * ((x - g.mean[0]) / g.sigma[0]).powi(2)).exp();
                g.weight * ex * g.sigma[1] * (PI / 2.0).sqrt() * ey
            })
            .sum();
        (d.base * (y2 - y1) + bumps) * half_x * t.cos()
    };
    let mut cuts: Vec<f64> = (0..=64).map(|k| -0.5 * PI + PI * k as f64 / 64.0).collect();
    for g in &d.bumps {
        let u = (g.mean[0] - c[0]) / half_x;
        if u.abs() < 1.0 {
            cuts.push(u.asin());
        }
    }
    cuts.sort_by(f64::total_cmp);
    let scale = d.base.abs() + d.bumps.iter().map(|g| g.weight.abs()).sum::<f64>();
    let tol = 1e-14 * scale * e.area() / cuts.len() as f64;
    cuts.windows(2)
        .map(|w| adaptive_simpson(&slice, w[0], w[1], tol))
        .sum()
}
