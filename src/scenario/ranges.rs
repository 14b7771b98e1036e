//! The supported ranges: what validation accepts so that, for every state within an agent's
//! limits (not only the initial one), the footprint's axes and centre, the areas, H, every
//! gradient component and a simulation step stay finite in floating point. proofs/model-ranges.md
//! derives each bound; every check names the field to change and how far.
//!
//! Notation: L = max |coordinate of Ω|; per agent, A = h_max + δ_max (< π/2) and T = tan A, which
//! bounds |tan(h ± δ)| and tan δ for every state, so 1 + T² bounds sec²(h ± δ). Then
//! - reach R = z_max·T·(1 + √(1 + T²)) bounds the distance from q of any footprint point;
//! - speed V = 4·max(1, z_max)·(1 + T²)^{3/2} bounds every boundary velocity ∂q(φ)/∂X_k;
//! - Φ = base + Σ weight bounds φ, and M = base·|Ω| + Σ weight·min(2πσxσy, |Ω|) bounds ∫_Ω φ,
//!   hence H (quality ≤ 1) and every cell's mass;
//! - |∂f/∂X_k| ≤ 1.54/(3w) for a state range of width w (z_max − z_min, h_max, δ_max − δ_min), so
//!   |∂H/∂X_k| ≤ G_k = 16π·Φ·V·R + 0.52·M/w (boundary terms, then the quality term).

use super::{DensitySpec, Problem, ScenarioFile};
use crate::coverage::Region;
use std::f64::consts::{FRAC_PI_2, PI};

/// The largest |x| or |y| of a vertex of Ω: areas and arc integrals multiply two coordinates.
pub const COORD_MAX: f64 = 1e150;
/// The largest reach of a footprint from its ground position, over the agent's limits.
pub const REACH_MAX: f64 = 1e150;
/// The largest value H, ∫_Ω φ and each gradient component may reach; the factor 10⁸ below
/// f64::MAX is headroom for sums over arcs, cells and agents.
pub const VALUE_MAX: f64 = 1e300;
/// The largest move of one state in one step, dt·K·G: it keeps a candidate position where the
/// projection onto Ω computes finitely.
pub const STEP_MAX: f64 = 1e150;

/// Whether `v` is not finite or above `max`.
fn beyond(v: f64, max: f64) -> bool {
    !v.is_finite() || v > max
}

/// The largest tan(h ± δ) of any state within the limits (tan of the f64 next to π/2 when
/// h_max + δ_max rounds to π/2).
fn tan_bound(h_max: f64, delta_max: f64) -> f64 {
    let angle = h_max + delta_max;
    if angle < FRAC_PI_2 {
        angle.tan() * (1.0 + 1e-12)
    } else {
        FRAC_PI_2.tan()
    }
}

/// One agent's bounds over its limits.
struct AgentBounds {
    /// R, the reach.
    reach: f64,
    /// V, the largest boundary velocity.
    speed: f64,
}

impl AgentBounds {
    fn new(z_max: f64, h_max: f64, delta_max: f64) -> Self {
        let t = tan_bound(h_max, delta_max);
        let sec2 = 1.0 + t * t;
        AgentBounds {
            reach: z_max * t * (1.0 + sec2.sqrt()),
            speed: 4.0 * z_max.max(1.0) * sec2 * sec2.sqrt(),
        }
    }
}

/// Bounds of φ: its supremum Φ and its mass M over Ω.
fn density_bounds(file: &ScenarioFile, area: f64) -> (f64, f64) {
    let d = match &file.density {
        DensitySpec::Uniform => return (1.0, area),
        DensitySpec::GaussianMixture(g) => g,
    };
    let base = d.base.unwrap_or(0.0);
    let sup = base + d.components.iter().map(|c| c.weight).sum::<f64>();
    let bumps: f64 = d
        .components
        .iter()
        .map(|c| c.weight * (2.0 * PI * c.sigma[0] * c.sigma[1]).min(area))
        .sum();
    (sup, base * area + bumps)
}

/// The density field to name when φ is too large: the base or the heaviest component's weight.
fn heaviest(file: &ScenarioFile, area: f64) -> String {
    let DensitySpec::GaussianMixture(d) = &file.density else {
        return "density".into();
    };
    let base = d.base.unwrap_or(0.0) * area;
    let best = d
        .components
        .iter()
        .enumerate()
        .map(|(k, c)| (k, c.weight * (2.0 * PI * c.sigma[0] * c.sigma[1]).min(area)))
        .fold(None, |b: Option<(usize, f64)>, x| match b {
            Some(b) if b.1 >= x.1 => Some(b),
            _ => Some(x),
        });
    match best {
        Some((k, m)) if m >= base => format!("density.components[{k}].weight"),
        _ => "density.base".into(),
    }
}

/// One problem per coordinate of Ω beyond [`COORD_MAX`].
pub(super) fn region_coordinates(file: &ScenarioFile) -> Vec<Problem> {
    let mut out = Vec::new();
    for (i, v) in file.region.iter().enumerate() {
        for (j, c) in v.iter().enumerate() {
            if c.abs() > COORD_MAX {
                out.push(Problem::new(
                    format!("region[{i}][{j}]"),
                    format!(
                        "{c:e} is outside the supported range |x|, |y| ≤ {COORD_MAX:e} (areas \
                         multiply two coordinates and must stay finite)"
                    ),
                ));
            }
        }
    }
    out
}

/// The problems of a scenario whose fields are otherwise valid, with Ω `region`: footprints
/// that reach too far, a density too heavy, quality ranges too narrow for a finite gradient, and
/// gains too large for a finite step.
pub(super) fn model(file: &ScenarioFile, region: &Region) -> Vec<Problem> {
    let mut out = Vec::new();
    let area = region.area();
    let (sup, mass) = density_bounds(file, area);
    if !sup.is_finite() || beyond(mass, VALUE_MAX) {
        out.push(Problem::new(
            heaviest(file, area),
            format!(
                "∫_Ω φ may reach {mass:.2e} (φ up to {sup:.2e}); supported: ∫_Ω φ ≤ {VALUE_MAX:e}, \
                 since H and each cell's mass are at most ∫_Ω φ"
            ),
        ));
        return out;
    }
    let s = &file.simulation;
    let gains = [
        ("q", s.gains.q),
        ("z", s.gains.z),
        ("theta", s.gains.theta),
        ("h", s.gains.h),
        ("delta", s.gains.delta),
    ];
    let mut step_blamed = [false; 5];
    for (i, a) in file.agents.iter().enumerate() {
        let field = |name: &str| format!("agents[{i}].{name}");
        let b = AgentBounds::new(a.limits.z_max, a.limits.h_max, a.limits.delta_max);
        if beyond(b.reach, REACH_MAX) {
            let per_z = AgentBounds::new(1.0, a.limits.h_max, a.limits.delta_max).reach;
            out.push(Problem::new(
                field("z_max"),
                format!(
                    "{:e} lets the footprint reach {:.2e} from q (at z = z_max, |h| → h_max, δ = \
                     delta_max); supported reach ≤ {REACH_MAX:e}, i.e. z_max ≤ {:.3e} with these \
                     angles",
                    a.limits.z_max,
                    b.reach,
                    REACH_MAX / per_z
                ),
            ));
            continue;
        }
        let flux = 16.0 * PI * sup * b.speed * b.reach;
        if beyond(flux, VALUE_MAX) {
            out.push(Problem::new(
                field("z_max"),
                format!(
                    "the boundary terms of ∂H may reach {flux:.2e} (φ up to {sup:.2e}, footprint \
                     reach {:.2e}, boundary speed {:.2e}); supported: ≤ {VALUE_MAX:e}: lower z_max, \
                     h_max + delta_max or the density",
                    b.reach, b.speed
                ),
            ));
            continue;
        }
        // (state, gain index, width, the field to name)
        let widths = [
            ("z", 1, a.limits.z_max - a.limits.z_min, "z_max"),
            ("h", 3, a.limits.h_max, "h_max"),
            (
                "delta",
                4,
                a.limits.delta_max - a.limits.delta_min,
                "delta_max",
            ),
        ];
        let mut bounds = [flux; 5];
        let mut narrow = false;
        for (state, g, w, name) in widths {
            if w == 0.0 {
                continue;
            }
            let quality = 0.52 * mass / w;
            let total = flux + quality;
            if beyond(total, VALUE_MAX) {
                let min_w = 0.52 * mass / (VALUE_MAX - flux);
                let fixed = if state == "h" {
                    ""
                } else {
                    " or = 0 (a fixed value)"
                };
                let range = if state == "h" {
                    "h_max".to_string()
                } else {
                    format!("{state}_max − {state}_min")
                };
                out.push(Problem::new(
                    field(name),
                    format!(
                        "{range} = {w:e} makes ∂f/∂{state} up to {:.2e} and ∂H/∂{state} up to \
                         {total:.2e}; supported: ∂H/∂{state} ≤ {VALUE_MAX:e}, so here {range} ≥ \
                         {min_w:.2e}{fixed}",
                        0.52 / w
                    ),
                ));
                narrow = true;
            }
            bounds[g] = total;
        }
        if narrow {
            continue;
        }
        for (g, (name, k)) in gains.iter().enumerate() {
            let step = s.dt * k * bounds[g];
            if beyond(step, STEP_MAX) && !step_blamed[g] {
                step_blamed[g] = true;
                out.push(Problem::new(
                    format!("simulation.gains.{name}"),
                    format!(
                        "{k:e} with dt = {:e} may move a state by {step:.2e} in one step (agent \
                         {i}'s gradient is bounded by {:.2e}); supported: dt·K·∂H ≤ {STEP_MAX:e}, \
                         i.e. this gain ≤ {:.2e}",
                        s.dt,
                        bounds[g],
                        STEP_MAX / (s.dt * bounds[g])
                    ),
                ));
            }
        }
    }
    out
}
