//! `ptzcov bench --json` reports every documented field. It times workloads of up to 10 000
//! agents, so it is ignored in the default debug run: `cargo test --release -- --ignored`.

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
