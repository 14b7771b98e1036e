//! The camera model of section II checked against independent computations: the cone–plane
//! intersection (eqs. 4–6), the hand-computed eq. (5), the quality of eqs. (12)–(13), the
//! guaranteed region of eq. (9) and the boundary velocities. proofs/camera-model.md derives what
//! these tests check.

use proptest::prelude::*;
use ptzcov::coverage::{
    AgentLimits, AgentState, BoundaryVelocity, Footprint, PaperQuality, QualityFunction,
};

/// The paper's case-study limits: z ∈ [0.3, 3.8], h_max = 50°, δ ∈ [15°, 35°], r = 0.1.
const LIMITS: AgentLimits = AgentLimits {
    z_min: 0.3,
    z_max: 3.8,
    h_max: 0.8726646259971648,
    delta_min: 0.2617993877991494,
    delta_max: 0.6108652381980153,
    r: 0.1,
};

fn state(z: f64, theta: f64, h: f64, delta: f64) -> AgentState {
    AgentState {
        x: 0.7,
        y: -0.4,
        z,
        theta,
        h,
        delta,
    }
}

/// Where the ray from the camera at (x, y, z), tilted by `angle` from the downward vertical
/// towards w = (cos θ, sin θ), meets the ground: 3-D ray–plane intersection.
fn ground_hit(s: &AgentState, angle: f64) -> [f64; 2] {
    let w = [s.theta.cos(), s.theta.sin()];
    let dir = [angle.sin() * w[0], angle.sin() * w[1], -angle.cos()];
    let t = s.z / -dir[2];
    [s.x + t * dir[0], s.y + t * dir[1]]
}

/// The true sensing pattern: the ground points of the cone of half-angle δ around the axis tilted
/// by h, as (offset from q along w, offset across w) at cone angle ψ.
fn cone_point(s: &AgentState, psi: f64) -> [f64; 2] {
    let (sh, ch) = s.h.sin_cos();
    let (sd, cd) = s.delta.sin_cos();
    // Axis d = (sin h·w, −cos h); e1 = (cos h·w, sin h) and e2 = (w⊥, 0) span its normal plane.
    let along = cd * sh + sd * psi.cos() * ch;
    let across = sd * psi.sin();
    let down = cd * ch - sd * psi.cos() * sh;
    [s.z * along / down, s.z * across / down]
}

/// Maximises a function unimodal on [lo, hi] by ternary search.
fn argmax(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..200 {
        let (m1, m2) = (lo + (hi - lo) / 3.0, hi - (hi - lo) / 3.0);
        if f(m1) < f(m2) { lo = m1 } else { hi = m2 }
    }
    0.5 * (lo + hi)
}

/// Eq. (4)–(6) against the cone: semi-axis along w and centre from the extreme ground points.
#[test]
fn a_and_center_are_half_the_span_and_midpoint_of_the_two_ground_hits() {
    for &(z, theta, h, delta) in &[
        (1.0, 0.0, 0.3, 0.3),
        (2.5, 1.1, -0.5, 0.4),
        (0.4, -2.9, 0.8, 0.5),
        (3.8, 0.3, 0.0, 0.6),
    ] {
        let s = state(z, theta, h, delta);
        let f = Footprint::of(&s);
        let (far, near) = (ground_hit(&s, h + delta), ground_hit(&s, h - delta));
        let a = 0.5 * (far[0] - near[0]).hypot(far[1] - near[1]);
        let center = [0.5 * (far[0] + near[0]), 0.5 * (far[1] + near[1])];
        let tol = 1e-12 * (1.0 + a);
        assert!((f.a - a).abs() < tol, "a = {} vs ray hits {a}", f.a);
        assert!((f.center[0] - center[0]).abs() < tol && (f.center[1] - center[1]).abs() < tol);
        // The same extremes from the whole cone: ψ = 0 and ψ = π are the rays at h ± δ.
        let (p0, p1) = (cone_point(&s, 0.0), cone_point(&s, std::f64::consts::PI));
        assert!((0.5 * (p0[0] - p1[0]) - f.a).abs() < tol);
    }
}

/// Eq. (5) by hand at z = 1.5, h = 0.3, δ = 0.4: tan 0.7 = 0.84228838, tan(−0.1) = −0.10033467,
/// m = 0.37097685, √(1 + m²) = 1.06659450, tan 0.4 = 0.42279322,
/// b = 1.5 · 0.42279322 · 1.06659450 = 0.67642338.
#[test]
fn b_matches_a_hand_computed_eq5() {
    let f = Footprint::of(&state(1.5, 0.2, 0.3, 0.4));
    assert!((f.b - 0.676_423_38).abs() < 1e-8, "b = {}", f.b);
}

/// Eq. (5) is z tan δ √(1 + m²) = |X − q_c| tan δ, not the exact minor semi-axis
/// z sin δ / √(cos(h+δ) cos(h−δ)) of the cone–plane ellipse; they agree only at h = 0.
#[test]
fn eq5_is_not_the_exact_minor_semi_axis() {
    let exact = |z: f64, h: f64, d: f64| z * d.sin() / ((h + d).cos() * (h - d).cos()).sqrt();
    for &(z, h, d) in &[
        (1.0, 0.3, 0.3),
        (1.0, 0.8, 0.5),
        (2.0, -0.4, 0.3),
        (1.0, 0.0, 0.5),
    ] {
        let s = state(z, 0.4, h, d);
        // The widest point of the true pattern across w is its minor semi-axis (it is symmetric
        // about the w line, so its axes are along w and across it).
        let psi = argmax(|psi| cone_point(&s, psi)[1], 0.0, std::f64::consts::PI);
        let numeric = cone_point(&s, psi)[1];
        assert!(
            (numeric - exact(z, h, d)).abs() < 1e-9,
            "{numeric} vs {}",
            exact(z, h, d)
        );
        // Closed form of the excess: b_eq5² = b_exact² (1 + tan²δ sin²h / (cos(h+δ) cos(h−δ))).
        let ratio = (1.0 + (d.tan() * h.sin()).powi(2) / ((h + d).cos() * (h - d).cos())).sqrt();
        assert!((Footprint::of(&s).b - exact(z, h, d) * ratio).abs() < 1e-12);
    }
    let b = |h, d| Footprint::of(&state(1.0, 0.0, h, d)).b;
    assert!((b(0.0, 0.5) - exact(1.0, 0.0, 0.5)).abs() < 1e-15);
    assert!((b(0.3, 0.3) - 0.32693).abs() < 5e-6 && (exact(1.0, 0.3, 0.3) - 0.32529).abs() < 5e-6);
    assert!((b(0.8, 0.5) - 1.19998).abs() < 5e-6 && (exact(1.0, 0.8, 0.5) - 0.94838).abs() < 5e-6);
}

#[test]
fn h_zero_gives_a_circle_centred_at_q() {
    for &(z, theta, delta) in &[(0.3, 0.0, 0.26), (1.7, 2.0, 0.4), (3.8, -1.0, 0.61)] {
        let s = state(z, theta, 0.0, delta);
        let f = Footprint::of(&s);
        assert!(
            (f.a - f.b).abs() < 1e-15 * f.a.max(1.0),
            "a = {}, b = {}",
            f.a,
            f.b
        );
        assert!((f.a - z * delta.tan()).abs() < 1e-14);
        assert_eq!(f.center, [s.x, s.y]);
    }
}

#[test]
fn quality_is_one_at_best_and_tends_to_zero_at_worst() {
    let l = LIMITS;
    assert_eq!(
        PaperQuality.quality(&state(l.z_min, 0.3, 0.0, l.delta_min), &l),
        1.0
    );
    // p(h; 0, h_max) = ((1 − ε)² − 1)² ≈ 4ε² at h = h_max (1 − ε); the other two terms are 0.
    for eps in [1e-2, 1e-4, 1e-6] {
        let f = PaperQuality.quality(&state(l.z_max, 0.3, l.h_max * (1.0 - eps), l.delta_max), &l);
        let expected = (eps * (2.0 - eps)).powi(2) / 3.0;
        assert!(f > 0.0 && (f - expected).abs() < 1e-9 * expected, "f = {f}");
    }
}

/// Least distance from the boundary of E(a − r, b − r) to the boundary of E(a, b): the clearance
/// that eq. (9) would need to be ≥ r. Dense sampling, refined by ternary search.
fn least_clearance(a: f64, b: f64, r: f64) -> f64 {
    let dist = |p: [f64; 2]| {
        let d = |psi: f64| -(p[0] - a * psi.cos()).hypot(p[1] - b * psi.sin());
        let step = std::f64::consts::TAU / 720.0;
        let best = (0..720)
            .map(|k| k as f64 * step)
            .fold(0.0, |m, t| if d(t) > d(m) { t } else { m });
        -d(argmax(d, best - step, best + step))
    };
    let inner = |phi: f64| -dist([(a - r) * phi.cos(), (b - r) * phi.sin()]);
    let step = std::f64::consts::TAU / 720.0;
    let best = (0..720)
        .map(|k| k as f64 * step)
        .fold(0.0, |m, t| if inner(t) > inner(m) { t } else { m });
    -inner(argmax(inner, best - step, best + step))
}

/// NOTES.md: eq. (9) is the exact erosion only for a circle (proofs/camera-model.md §3).
#[test]
fn eq9_is_not_the_exact_erosion_when_a_differs_from_b() {
    assert!((least_clearance(0.7, 0.7, 0.1) - 0.1).abs() < 1e-12);
    for &(a, b, r, measured) in &[
        (1.0, 0.9, 0.1, 0.09985),
        (1.0, 0.5, 0.1, 0.09337),
        (0.5, 0.2, 0.1, 0.08619),
    ] {
        let c = least_clearance(a, b, r);
        assert!(
            (c - measured).abs() < 1e-5 && c < r,
            "a = {a}, b = {b}: clearance {c}"
        );
    }
}

#[test]
fn guaranteed_ellipse_is_empty_iff_r_reaches_the_minor_semi_axis() {
    let f = Footprint::of(&state(1.0, 0.5, 0.3, 0.4));
    let min = f.a.min(f.b);
    assert!(f.guaranteed_ellipse(min).is_none());
    assert!(f.guaranteed_ellipse(min + 1e-9).is_none());
    let e = f
        .guaranteed_ellipse(min * (1.0 - 1e-9))
        .expect("r < min(a, b) gives a region");
    assert_eq!(e.center(), f.center);
    assert!(f.guaranteed_ellipse(0.0).is_some());
}

/// The guaranteed boundary point q(φ) = q_c + R(θ)·diag(a − r, b − r)·(cos φ, sin φ), eq. (9).
fn boundary_point(s: &AgentState, r: f64, phi: f64) -> [f64; 2] {
    let f = Footprint::of(s);
    let (u, v) = ((f.a - r) * phi.cos(), (f.b - r) * phi.sin());
    let (st, ct) = f.theta.sin_cos();
    [f.center[0] + ct * u - st * v, f.center[1] + st * u + ct * v]
}

fn finite_difference(f: impl Fn(f64) -> f64, x: f64) -> f64 {
    let h = 1e-6 * (1.0 + x.abs());
    (f(x + h) - f(x - h)) / (2.0 * h)
}

fn states() -> impl Strategy<Value = AgentState> {
    let l = LIMITS;
    (
        -2.0..2.0,
        -2.0..2.0,
        l.z_min..l.z_max,
        -3.2..3.2,
        -0.85..0.85,
        l.delta_min..l.delta_max,
    )
        .prop_map(|(x, y, z, theta, h, delta)| AgentState {
            x,
            y,
            z,
            theta,
            h,
            delta,
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn quality_gradient_matches_finite_differences(s in states()) {
        let l = LIMITS;
        let g = PaperQuality.gradient(&s, &l);
        let f = |z, h, delta| PaperQuality.quality(&AgentState { z, h, delta, ..s }, &l);
        let fd = [
            finite_difference(|z| f(z, s.h, s.delta), s.z),
            finite_difference(|h| f(s.z, h, s.delta), s.h),
            finite_difference(|d| f(s.z, s.h, d), s.delta),
        ];
        for k in 0..3 {
            let close = (g[k] - fd[k]).abs() < 1e-6 * (1.0 + fd[k].abs());
            prop_assert!(close, "{k}: {} vs {}", g[k], fd[k]);
        }
    }

    #[test]
    fn boundary_velocity_matches_finite_differences(s in states(), r in 0.0..0.1f64) {
        let bv = BoundaryVelocity::of(&s, r);
        for phi in [0.0f64, 0.9, 2.0, -2.5, 3.1] {
            let u = [phi.cos(), phi.sin()];
            for k in 0..6 {
                let moved = |v: f64| {
                    let mut x = s.to_array();
                    x[k] = v;
                    boundary_point(&AgentState::from_array(x), r, phi)
                };
                let x = s.to_array()[k];
                let fd = [0, 1].map(|j| finite_difference(|v| moved(v)[j], x));
                let m = bv.matrix[k];
                let analytic = [
                    bv.offset[k][0] + m[0][0] * u[0] + m[0][1] * u[1],
                    bv.offset[k][1] + m[1][0] * u[0] + m[1][1] * u[1],
                ];
                for j in 0..2 {
                    prop_assert!(
                        (analytic[j] - fd[j]).abs() < 1e-5 * (1.0 + fd[j].abs()),
                        "state {k}, φ = {phi}, component {j}: {} vs {}", analytic[j], fd[j]
                    );
                }
            }
        }
    }

    #[test]
    fn guaranteed_ellipse_exists_iff_r_is_below_both_semi_axes(s in states(), r in 0.0..3.0f64) {
        let f = Footprint::of(&s);
        prop_assert_eq!(f.guaranteed_ellipse(r).is_some(), r < f.a.min(f.b));
    }
}
