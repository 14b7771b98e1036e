//! Seeded workloads for benchmarks: ellipses placed so that each overlaps about three others, and
//! swarms of any size whose guaranteed regions do the same. The generator is deterministic, so
//! every benchmark run measures the same inputs.

use crate::coverage::{Agent, AgentLimits, AgentState, CameraMode, Region, Swarm};
use crate::kernel::Ellipse;
use std::f64::consts::PI;

/// A seeded xorshift generator of uniform numbers in [0, 1).
#[derive(Debug, Clone)]
pub struct Rng(u64);

impl Rng {
    /// A generator from a seed (any value).
    pub fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    /// The next number in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A number in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
}

/// Runs `case(rng, s)` `per_scale` times at each scale s = 2^e, e in `exponents`, drawing from
/// one generator seeded `seed`: the kernel's tests that a predicate holds at every scale,
/// underflowing and overflowing ones included.
#[cfg(test)]
pub(crate) fn at_scales(
    seed: u64,
    exponents: impl Iterator<Item = i32>,
    per_scale: usize,
    mut case: impl FnMut(&mut Rng, f64),
) {
    let mut rng = Rng::new(seed);
    for e in exponents {
        let s = 2f64.powi(e);
        for _ in 0..per_scale {
            case(&mut rng, s);
        }
    }
}

/// The side of the square holding `n` ellipses of mean semi-axis 0.3 so that each overlaps
/// about three others: the expected number of centres within the overlap distance is
/// n·π·d²/L² with d ≈ 0.6 the mean sum of semi-axes, set to 3.
fn side(n: usize) -> f64 {
    (n as f64 * PI * 0.6 * 0.6 / 3.0).sqrt()
}

/// `n` random ellipses (semi-axes in [0.15, 0.45], any orientation) in a square sized so that
/// each overlaps about three others.
///
/// ```
/// let e = ptzcov::workload::random_ellipses(300, 1);
/// assert_eq!(e.len(), 300);
/// ```
pub fn random_ellipses(n: usize, seed: u64) -> Vec<Ellipse> {
    let mut rng = Rng::new(seed);
    let l = side(n);
    (0..n)
        .map(|_| {
            let c = [rng.range(0.0, l), rng.range(0.0, l)];
            let (a, b) = (rng.range(0.15, 0.45), rng.range(0.15, 0.45));
            Ellipse::from_axes(c, a, b, rng.range(0.0, PI)).expect("positive semi-axes")
        })
        .collect()
}

/// A swarm of `n` agents with the paper's limits on a square Ω sized so that each guaranteed
/// region overlaps about three others (their semi-axes are about 0.3).
pub fn random_swarm(n: usize, seed: u64) -> Swarm {
    let mut rng = Rng::new(seed);
    let l = side(n);
    let region = Region::new(vec![[0.0, 0.0], [l, 0.0], [l, l], [0.0, l]]).expect("a square");
    // The launched swarms' limits: case study II's with r = 0.05.
    let limits = launch_limits();
    let agents = (0..n)
        .map(|_| {
            let state = AgentState {
                x: rng.range(0.0, l),
                y: rng.range(0.0, l),
                z: rng.range(0.6, 1.0),
                theta: rng.range(-PI, PI),
                h: rng.range(-0.3, 0.3),
                delta: rng.range(0.3, 0.5),
            };
            Agent { state, limits }
        })
        .collect();
    Swarm::new(region, agents, CameraMode::Ptz)
}

/// The octagon Ω of the paper's case studies (data/region.json), counter-clockwise.
pub const OCTAGON: [[f64; 2]; 8] = [
    [0.0, 0.0],
    [2.125, 0.0],
    [2.9325, 1.5],
    [2.975, 1.6],
    [2.9325, 1.7],
    [2.295, 2.1],
    [0.85, 2.3],
    [0.17, 1.2],
];

/// The launch point of [`launched_swarm`]: well inside [`OCTAGON`], so every agent within
/// [`LAUNCH_RADIUS`] of it starts in Ω.
pub const LAUNCH_POINT: [f64; 2] = [1.2, 1.0];

/// How far from [`LAUNCH_POINT`] the launched agents stand.
pub const LAUNCH_RADIUS: f64 = 0.15;

/// The limits of a launched agent: case study II's (z ∈ [0.3, 1.8], h_max = 50°,
/// δ ∈ [15°, 35°]) with r = 0.05.
pub fn launch_limits() -> AgentLimits {
    let deg = PI / 180.0;
    AgentLimits {
        z_min: 0.3,
        z_max: 1.8,
        h_max: 50.0 * deg,
        delta_min: 15.0 * deg,
        delta_max: 35.0 * deg,
        r: 0.05,
    }
}

/// `n` agents launched from one spot: ground positions uniform in the disc of radius
/// [`LAUNCH_RADIUS`] about [`LAUNCH_POINT`], z ∈ [0.8, 1.6], δ ∈ [20°, 34°], pan θ ∈ [−π, π),
/// tilt h ∈ [−0.2, 0.2] for PTZ cameras (0 for downward ones), the limits of
/// [`launch_limits`], in [`OCTAGON`]. Nearly every guaranteed region meets every other. The
/// same `(n, seed, camera)` gives the same agents; the first `m` agents of a swarm do not
/// depend on `n`.
///
/// ```
/// use ptzcov::coverage::CameraMode;
/// let s = ptzcov::workload::launched_swarm(50, 1, CameraMode::Ptz);
/// assert_eq!(s.agents.len(), 50);
/// assert_eq!(s.agents[7].state, ptzcov::workload::launched_swarm(9, 1, CameraMode::Ptz).agents[7].state);
/// ```
pub fn launched_swarm(n: usize, seed: u64, camera: CameraMode) -> Swarm {
    let region = Region::new(OCTAGON.to_vec()).expect("the octagon is convex");
    let limits = launch_limits();
    let agents = launched_states(n, seed, camera)
        .into_iter()
        .map(|state| Agent { state, limits })
        .collect();
    Swarm::new(region, agents, camera)
}

/// The states of [`launched_swarm`].
pub fn launched_states(n: usize, seed: u64, camera: CameraMode) -> Vec<AgentState> {
    let mut rng = Rng::new(seed);
    let deg = PI / 180.0;
    (0..n)
        .map(|_| {
            // √u: uniform over the disc's area.
            let (rho, angle) = (LAUNCH_RADIUS * rng.next_f64().sqrt(), rng.range(-PI, PI));
            let (z, delta) = (rng.range(0.8, 1.6), rng.range(20.0 * deg, 34.0 * deg));
            let (theta, h) = (rng.range(-PI, PI), rng.range(-0.2, 0.2));
            AgentState {
                x: LAUNCH_POINT[0] + rho * angle.cos(),
                y: LAUNCH_POINT[1] + rho * angle.sin(),
                z,
                theta,
                h: match camera {
                    CameraMode::Ptz => h,
                    CameraMode::Downward => 0.0,
                },
                delta,
            }
        })
        .collect()
}
