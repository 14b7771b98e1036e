//! `ptzcov bench --json` reports every documented field. It times workloads of up to 10 000
//! agents, so it is ignored in the default debug run: `cargo test --release -- --ignored`. One
//! small launched swarm (`bench --launched-one`) runs in the default run.

use std::process::Command;

#[test]
#[ignore = "times large workloads; run with cargo test --release -- --ignored"]
fn bench_json_has_every_field() {
    let out = Command::new(env!("CARGO_BIN_EXE_ptzcov"))
        .args(["bench", "--json"])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert!(v["kernel_pair_ns"].as_f64().is_some_and(|x| x > 0.0));
    assert!(
        v["exact_fallback_fraction"]
            .as_f64()
            .is_some_and(|x| (0.0..=1.0).contains(&x))
    );
    let ns = |k: &str| {
        v[k].as_array()
            .expect(k)
            .iter()
            .map(|t| t["n"].as_u64().unwrap())
            .collect::<Vec<_>>()
    };
    assert_eq!(ns("arrangement"), [10, 100, 300, 1000, 10000]);
    assert_eq!(ns("step"), [3, 6, 100, 1000, 10000]);
    assert_eq!(ns("launched"), [100, 1000, 5000]);
    for l in v["launched"].as_array().unwrap() {
        for k in ["step_seconds", "eval_seconds", "peak_bytes"] {
            assert!(l[k].as_f64().is_some_and(|x| x > 0.0), "{k}");
        }
    }
    assert!(
        v["launched"][0]["full_arrangement_seconds"]
            .as_f64()
            .is_some()
    );
    assert!(v["launched"][2]["full_arrangement_seconds"].is_null());
    for k in ["per_vertex", "per_edge", "per_containment_entry"] {
        assert!(
            v["arrangement_bytes"][k].as_f64().is_some_and(|x| x > 0.0),
            "{k}"
        );
    }
    let kernels = v["kernels"].as_array().expect("kernels");
    let names: Vec<_> = kernels
        .iter()
        .map(|k| k["kernel"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["certified", "float"]);
    for k in kernels {
        assert!(k["pair_ns"].as_f64().is_some_and(|x| x > 0.0));
        assert!(
            k["arrangement_1000_seconds"]
                .as_f64()
                .is_some_and(|x| x > 0.0)
        );
        assert!(
            k["degenerate_arrangements"]
                .as_u64()
                .is_some_and(|n| n > 20)
        );
    }
    assert_eq!(kernels[0]["wrong"].as_array().unwrap().len(), 0);
    assert!(!kernels[1]["wrong"].as_array().unwrap().is_empty());
    for b in v["polygon_baseline"].as_array().expect("baseline") {
        for k in [
            "scenario",
            "vertices",
            "seconds",
            "exact_seconds",
            "rel_error",
        ] {
            assert!(!b[k].is_null(), "{k}");
        }
        assert!(
            b["rel_error"].as_f64().unwrap() > 0.0,
            "polygons are not exact"
        );
    }
}

/// One launched size measured in this process, as `bench` runs it in a child per size: every
/// field present, the full arrangement built where it is small, and the partition's arrangement
/// no larger than the full one.
#[test]
fn bench_launched_one_reports_a_small_launched_swarm() {
    let out = Command::new(env!("CARGO_BIN_EXE_ptzcov"))
        .args(["bench", "--launched-one", "20"])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(v["n"], 20);
    for k in [
        "step_seconds",
        "eval_seconds",
        "peak_bytes",
        "full_arrangement_seconds",
    ] {
        assert!(v[k].as_f64().is_some_and(|x| x > 0.0), "{k}");
    }
    let (part, full) = (
        v["partition_vertices"].as_u64().unwrap(),
        v["full_arrangement_vertices"].as_u64().unwrap(),
    );
    assert!(part > 0 && part <= full, "{part} vs {full}");
    assert!(v["cells"].as_u64().is_some_and(|c| (1..=20).contains(&c)));
}
