//! Regression tests: geometry. Each case of `../shared/cases` (copied to `tests/regressions/cases`)
//! put Ω or an agent at large coordinates and got a wrong or negative cell area; each is now
//! compared with the exact area of its guaranteed ellipse clipped by Ω, computed independently
//! (`common::ellipse_clip`, in the ellipse's own unit-disk frame with rational arithmetic).

use crate::common::ellipse_clip::ellipse_polygon_area;
use ptzcov::coverage::{Footprint, Partition, Swarm, gradient};
use ptzcov::kernel::Kernel;
use rug::Rational;
use std::f64::consts::PI;
use std::path::Path;

fn load(name: &str) -> Swarm {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/regressions/cases")
        .join(name);
    ptzcov::io::load_scenario(&path)
        .expect("a valid scenario")
        .swarm
}

fn q(x: f64) -> Rational {
    Rational::from_f64(x).expect("finite")
}

/// The single agent's cell area against the exact |E ∩ Ω| of (a) the ellipse the partition is
/// built from, to 10⁻¹¹ of its area, and (b) the ideal ellipse, centred exactly at
/// q + w·z·(tan(h + δ) + tan(h − δ))/2, within the perimeter times the distance between the two
/// centres (moving a convex set by δ changes its intersection with Ω by at most perimeter·|δ|).
/// Returns the cell area.
fn assert_exact_cell(name: &str) -> f64 {
    let swarm = load(name);
    assert_eq!(swarm.agents.len(), 1);
    let k = Kernel::new();
    let p = Partition::new(&swarm, &k);
    let (frame, omega) = swarm.frame();
    let agent = swarm.agents[0];
    let model = agent
        .guaranteed_ellipse_in(&frame)
        .expect("a non-empty region");
    let (c, m) = (model.center(), model.matrix());
    let area = p.cell_area()[0];
    let full = PI * model.det();
    let exact = ellipse_polygon_area(&c.map(q), m, omega.vertices());
    assert!(
        (area - exact).abs() <= 1e-11 * full,
        "{name}: cell area {area}, exact {exact}"
    );
    // The ideal centre: q − o (exact here) plus the footprint's offset from q.
    let offset = Footprint::of(&ptzcov::coverage::AgentState {
        x: 0.0,
        y: 0.0,
        ..agent.state
    })
    .center;
    let local = frame.to_local([agent.state.x, agent.state.y]);
    let ideal = [q(local[0]) + q(offset[0]), q(local[1]) + q(offset[1])];
    let shift = [0, 1]
        .map(|i| (&ideal[i] - q(c[i])).to_f64().abs())
        .iter()
        .sum::<f64>();
    let sigma = m.iter().flatten().map(|v| v.abs()).sum::<f64>();
    let ideal_area = ellipse_polygon_area(&ideal, m, omega.vertices());
    assert!(
        (area - ideal_area).abs() <= 2.0 * PI * sigma * shift + 1e-11 * full,
        "{name}: cell area {area}, ideal {ideal_area} (centre moved by {shift})"
    );
    // Everything else follows: no negative area, the identity, H, one piece.
    assert!(area >= 0.0 && p.neutral_area() >= 0.0);
    assert!((area + p.neutral_area() - p.region_area()).abs() <= 1e-12 * p.region_area());
    assert_eq!(p.objective(), p.quality()[0] * area + 0.0);
    assert_eq!(p.cell_pieces(&p.loops(&k)), vec![usize::from(area > 0.0)]);
    assert_eq!(p.check(&k), Ok(()));
    assert!(gradient(&p, &swarm)[0].value.iter().all(|g| g.is_finite()));
    area
}

/// One named test per case file.
macro_rules! case {
    ($name:ident, $file:literal) => {
        #[test]
        fn $name() {
            assert_exact_cell($file);
        }
    };
}

case!(
    square_1e5_agent_near_edge_cell_is_exact,
    "square_100000_agent_near_edge.json"
);
case!(
    square_1e5_agent_on_edge_cell_is_exact,
    "square_100000_agent_on_edge.json"
);
case!(
    square_1e6_agent_in_middle_cell_is_exact,
    "square_1e+06_agent_in_middle.json"
);
case!(
    square_1e6_agent_near_edge_cell_is_exact,
    "square_1e+06_agent_near_edge.json"
);
case!(
    square_1e6_agent_on_corner_cell_is_exact,
    "square_1e+06_agent_on_corner.json"
);
case!(
    square_1e6_agent_on_edge_cell_is_exact,
    "square_1e+06_agent_on_edge.json"
);
case!(
    square_1e7_agent_near_edge_cell_is_exact,
    "square_1e+07_agent_near_edge.json"
);
case!(
    square_1e7_agent_on_edge_cell_is_exact,
    "square_1e+07_agent_on_edge.json"
);
case!(
    square_1e8_agent_in_middle_cell_is_exact,
    "square_1e+08_agent_in_middle.json"
);
case!(
    square_1e8_agent_on_corner_cell_is_exact,
    "square_1e+08_agent_on_corner.json"
);
case!(
    square_1e10_agent_in_middle_cell_is_exact,
    "square_1e+10_agent_in_middle.json"
);
case!(
    square_1e10_agent_on_corner_cell_is_exact,
    "square_1e+10_agent_on_corner.json"
);
case!(
    scaled_region_1e4_agent_on_vertex_cell_is_exact,
    "scaled_region_10000_agent_on_vertex.json"
);
case!(
    scaled_region_1e6_agent_on_vertex_cell_is_exact,
    "scaled_region_1e+06_agent_on_vertex.json"
);
case!(
    scaled_region_1e8_agent_on_vertex_cell_is_exact,
    "scaled_region_1e+08_agent_on_vertex.json"
);
case!(
    scaled_region_1e10_agent_on_vertex_cell_is_exact,
    "scaled_region_1e+10_agent_on_vertex.json"
);

#[test]
fn square_1e5_agent_on_corner_cell_is_exact_not_negative() {
    // Was −0.046 (main at 60d1cc4); the case file's own reference, from the same agent on the
    // corner of [0, 1]², is 0.0470742763.
    let area = assert_exact_cell("square_1e5_agent_on_corner.json");
    assert!((area - 0.0470742763).abs() < 1e-10, "{area}");
}

/// The shipped case study I, its region and ground positions snapped to multiples of 2⁻²⁰ so
/// that adding the offset is exact, translated to UTM-like coordinates (and to 10⁷): H, every
/// area and piece count, and every gradient component are unchanged to 10⁻¹² (H changed in the
/// 5th digit at (5·10⁵, 4.2·10⁶) before).
#[test]
fn case_study_translated_to_utm_coordinates_keeps_h_areas_and_gradient() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/case_study_I.json");
    let swarm = ptzcov::io::load_scenario(&path).unwrap().swarm;
    let snap = |x: f64| (x * 1048576.0).round() / 1048576.0;
    let moved = |s: &Swarm, by: [f64; 2]| {
        let mut t = s.clone();
        let vs: Vec<[f64; 2]> = s
            .region
            .vertices()
            .iter()
            .map(|v| [snap(v[0]) + by[0], snap(v[1]) + by[1]])
            .collect();
        t.region = ptzcov::coverage::Region::new(vs).unwrap();
        for a in t.agents.iter_mut() {
            a.state.x = snap(a.state.x) + by[0];
            a.state.y = snap(a.state.y) + by[1];
        }
        t
    };
    let k = Kernel::new();
    let base = moved(&swarm, [0.0, 0.0]);
    let p = Partition::new(&base, &k);
    let g = gradient(&p, &base);
    let gmax = g
        .iter()
        .flat_map(|a| a.value)
        .fold(0.0f64, |m, x| m.max(x.abs()));
    for by in [[5e5, 4.2e6], [1e7, -1e7]] {
        let t = moved(&swarm, by);
        let pt = Partition::new(&t, &k);
        let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 1e-12 * scale;
        assert!(
            close(pt.objective(), p.objective(), p.objective()),
            "{by:?}"
        );
        for (a, b) in pt.cell_area().iter().zip(p.cell_area()) {
            assert!(close(*a, *b, p.region_area()), "{by:?}: {a} vs {b}");
        }
        assert!(close(pt.neutral_area(), p.neutral_area(), p.region_area()));
        assert_eq!(pt.cell_pieces(&pt.loops(&k)), p.cell_pieces(&p.loops(&k)));
        for (a, b) in gradient(&pt, &t).iter().zip(&g) {
            for i in 0..6 {
                assert!(
                    close(a.value[i], b.value[i], gmax),
                    "{by:?}: {a:?} vs {b:?}"
                );
            }
        }
    }
}

/// `Partition::build` takes Ω and the ellipses in the user's own coordinates (no local frame):
/// far from the origin |Ω| and the cells stay exact (|Ω| by the plain shoelace formula about the
/// origin was off by 6·10⁻⁵ at 10⁷, and the cells by the cancellation of Green's theorem).
#[test]
fn partition_built_far_from_the_origin_keeps_exact_areas() {
    use ptzcov::coverage::{Region, Uniform};
    use ptzcov::kernel::Ellipse;
    let o = [1e7 + 0.25, -3e7];
    let omega = Region::new(vec![
        [o[0], o[1]],
        [o[0] + 4.0, o[1]],
        [o[0] + 4.0, o[1] + 4.0],
        [o[0], o[1] + 4.0],
    ])
    .unwrap();
    let corner = Ellipse::from_axes([o[0] + 3.875, o[1] + 0.125], 0.5, 0.25, 0.7).unwrap();
    let inside = Ellipse::from_axes([o[0] + 1.5, o[1] + 2.0], 0.75, 0.5, -0.3).unwrap();
    let k = Kernel::new();
    let p = Partition::build(
        &omega,
        &[Some(corner), Some(inside)],
        vec![0.6, 0.4],
        &Uniform,
        &k,
    );
    assert_eq!(p.region_area(), 16.0);
    for (i, e) in [corner, inside].iter().enumerate() {
        let exact = ellipse_polygon_area(&e.center().map(q), e.matrix(), omega.vertices());
        assert!(
            (p.cell_area()[i] - exact).abs() <= 1e-11 * PI * e.det(),
            "{i}: {} vs {exact}",
            p.cell_area()[i]
        );
    }
    assert!((p.covered_area() + p.neutral_area() - 16.0).abs() <= 1e-12 * 16.0);
    assert_eq!(p.check(&k), Ok(()));
}

/// Two copies of one tilted agent (found by the sampled duplicates of tests/gradient.rs), the
/// first raised by 2⁻²⁶ in z: the two guaranteed ellipses then cross at an angle of about 10⁻⁸,
/// where each curve's own refinement of a crossing slides along the curves by about 10⁻⁸. The
/// loops must still close (one point per vertex, proofs/partition.md "Arc end points"), so the
/// forward difference of H at that step matches the analytic right derivative. Before the fix,
/// H was off by about 10⁻⁹ there and the difference quotient by a factor of 3.
#[test]
fn near_identical_footprints_close_their_loops() {
    use ptzcov::coverage::{Agent, AgentLimits, AgentState, CameraMode};
    let limits = |r| AgentLimits {
        z_min: 0.3,
        z_max: 1.8,
        h_max: 0.8726646259971648,
        delta_min: 0.2617993877991494,
        delta_max: 0.6108652381980153,
        r,
    };
    let twin = Agent {
        state: AgentState {
            x: 1.0372100340251427,
            y: 0.5912128327364934,
            z: 1.58006546637101,
            theta: 1.2744304084860936,
            h: -0.458985569894541,
            delta: 0.287739716168759,
        },
        limits: limits(0.05187705860463626),
    };
    let third = Agent {
        state: AgentState {
            x: 1.643073354326558,
            y: 0.46474194361652005,
            z: 1.2489315111828596,
            theta: 1.1727355860223465,
            h: -0.45924211188894226,
            delta: 0.5581165741785923,
        },
        limits: limits(0.07829768710850231),
    };
    let omega = crate::common::paper_region();
    let mut swarm = Swarm::new(omega, vec![twin, twin, third], CameraMode::Ptz);
    let k = Kernel::new();
    let p0 = Partition::new(&swarm, &k);
    let (h0, right) = (p0.objective(), gradient(&p0, &swarm)[0].right[2]);
    let step = f64::powi(2.0, -26);
    swarm.agents[0].state.z += step;
    let quotient = (Partition::new(&swarm, &k).objective() - h0) / step;
    assert!(
        (quotient - right).abs() <= 1e-5 * right.abs(),
        "difference quotient {quotient:e} vs right derivative {right:e}"
    );
}
