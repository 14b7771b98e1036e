//! Every agent's local view computed with shared work (one partition per connected component of
//! the neighbour graph, `local_views`) against each agent's own computation from its neighbours
//! alone (`local_view`) and against the centralised partition, on swarms launched from one spot
//! (every region meets nearly every other) and on separated groups; the neighbour test's
//! shortcut against the kernel; and data/launch_50.json against its generator.

mod common;

use ptzcov::coverage::local::{local_view, local_views, local_views_given, neighbor_lists};
use ptzcov::coverage::{CameraMode, Partition, Swarm, gradient};
use ptzcov::kernel::{ConicKernel, EllipseRelation, Kernel};
use ptzcov::workload::{OCTAGON, launch_limits, launched_states, launched_swarm};

/// `local_views` equals `local_view` agent by agent, to the bit, and the centralised result to
/// 1e-12; the shares add up to H.
fn assert_views_match(s: &Swarm, what: &str) {
    let k = Kernel::new();
    let p = Partition::new(s, &k);
    let central = gradient(&p, s);
    let views = local_views(s, &k);
    // What `eval` calls, the central partition read where one component holds every agent.
    assert_eq!(views, local_views_given(s, &k, (&p, &central)), "{what}");
    let shares: f64 = views.iter().map(|v| v.share).sum();
    let h = p.objective();
    assert!(
        (shares - h).abs() <= 1e-12 * h.max(1.0),
        "{what}: {shares} vs H = {h}"
    );
    for (i, view) in views.iter().enumerate() {
        assert_eq!(view, &local_view(s, i, &k), "{what}: agent {i}");
        assert!(
            (view.cell_area - p.cell_area()[i]).abs() <= 1e-12,
            "{what}: agent {i}"
        );
        for c in 0..6 {
            let (a, b) = (view.gradient.value[c], central[i].value[c]);
            assert!(
                (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1.0),
                "{what}: agent {i} state {c}: {a} vs {b}"
            );
        }
    }
}

#[test]
fn local_views_of_launched_swarms_equal_each_agents_own_and_the_central_result() {
    for seed in 1..4 {
        for camera in [CameraMode::Ptz, CameraMode::Downward] {
            let s = launched_swarm(12, seed, camera);
            assert_views_match(&s, &format!("seed {seed} {}", camera.name()));
        }
    }
}

#[test]
fn separated_groups_are_computed_apart_and_still_match() {
    // Two launched groups of discs at z = 0.6 (radii 0.6·tan δ − r in [0.168, 0.355]), the
    // second moved 1.2 to the right: within a group (centres at most 0.3 apart) every pair
    // meets, across them (at least 0.9 apart) none does.
    let mut s = launched_swarm(16, 5, CameraMode::Downward);
    for (i, a) in s.agents.iter_mut().enumerate() {
        a.state.z = 0.6;
        if i >= 8 {
            a.state.x += 1.2;
        }
    }
    let lists = neighbor_lists(&s, &Kernel::new());
    for (i, n) in lists.iter().enumerate() {
        let group: Vec<usize> = (0..16).filter(|&j| j != i && (j < 8) == (i < 8)).collect();
        assert_eq!(n, &group, "agent {i}");
    }
    assert_views_match(&s, "two groups");
    assert_views_match(&common::random_swarm(11, 9), "random");
}

#[test]
fn neighbour_lists_agree_with_the_kernel_on_every_pair() {
    for (seed, camera) in [(1, CameraMode::Ptz), (2, CameraMode::Downward)] {
        let s = launched_swarm(30, seed, camera);
        let k = Kernel::new();
        let e = s.guaranteed_ellipses_in(&s.frame().0);
        let lists = neighbor_lists(&s, &k);
        for i in 0..e.len() {
            let expected: Vec<usize> = (0..e.len())
                .filter(|&j| j != i)
                .filter(|&j| match (e[i], e[j]) {
                    (Some(a), Some(b)) => {
                        k.intersect_ellipses(&a, &b).relation != EllipseRelation::Disjoint
                    }
                    _ => false,
                })
                .collect();
            assert_eq!(lists[i], expected, "seed {seed} agent {i}");
        }
    }
}

#[test]
fn launch_50_is_the_seeded_launched_swarm() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/launch_50.json");
    let scenario = ptzcov::io::load_scenario(&path).expect("data/launch_50.json loads");
    let s = &scenario.swarm;
    assert_eq!(s.region.vertices(), OCTAGON);
    assert_eq!(s.camera, CameraMode::Ptz);
    let states: Vec<_> = s.agents.iter().map(|a| a.state).collect();
    assert_eq!(states, launched_states(50, 1, CameraMode::Ptz));
    assert!(s.agents.iter().all(|a| a.limits == launch_limits()));
}
