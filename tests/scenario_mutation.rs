//! A mutation test of scenarios: the shipped scenarios of `data/`, each mutated a few times at
//! random (seeded) — numbers scaled, negated, made huge, tiny, zero, NaN or infinite (written as
//! TOML, which can spell them), fields dropped or duplicated, region vertices moved, agents
//! duplicated, the whole scenario translated by up to 10⁷ or its lengths scaled by up to 10⁶ —
//! and given to `ptzcov eval --json`. Whatever the input, the binary exits with 0,
//! 1 or 2, never panics, puts every error on one `error:` line, and an exit-0 report has no
//! null or non-finite number and areas ≥ 0 adding up to |Ω| (`check_report`). About a minute
//! in debug.

mod cli;

use cli::{data, ptzcov, scratch};
use ptzcov::cli::eval::check_report;
use ptzcov::workload::Rng;
use serde_json::{Value, json};
use std::path::Path;

/// How many mutants of each shipped scenario.
const MUTANTS: usize = 1000;

/// Paths (as JSON pointers) of every number in `v`.
fn numbers(v: &Value, at: String, out: &mut Vec<String>) {
    match v {
        Value::Number(_) => out.push(at),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| numbers(x, format!("{at}/{i}"), out)),
        Value::Object(m) => m
            .iter()
            .for_each(|(k, x)| numbers(x, format!("{at}/{k}"), out)),
        _ => {}
    }
}

/// Paths of every object field in `v`.
fn fields(v: &Value, at: String, out: &mut Vec<String>) {
    match v {
        Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| fields(x, format!("{at}/{i}"), out)),
        Value::Object(m) => m.iter().for_each(|(k, x)| {
            out.push(format!("{at}/{k}"));
            fields(x, format!("{at}/{k}"), out)
        }),
        _ => {}
    }
}

/// Applies `f(key, value)` to every region coordinate (keys "0" and "1") and every number of
/// every agent (its field name); gains, times and the density are left alone.
fn for_lengths(v: &mut Value, f: impl Fn(&str, f64) -> f64) {
    if let Some(region) = v["region"].as_array_mut() {
        for p in region.iter_mut().filter_map(Value::as_array_mut) {
            for (c, x) in p.iter_mut().enumerate() {
                if let Some(n) = x.as_f64() {
                    *x = json!(f(if c == 0 { "0" } else { "1" }, n));
                }
            }
        }
    }
    if let Some(agents) = v["agents"].as_array_mut() {
        for a in agents.iter_mut().filter_map(Value::as_object_mut) {
            for (k, x) in a.iter_mut() {
                if let Some(n) = x.as_f64() {
                    *x = json!(f(k, n));
                }
            }
        }
    }
}

fn pick<'a, T>(rng: &mut Rng, items: &'a [T]) -> Option<&'a T> {
    if items.is_empty() {
        return None;
    }
    let k = ((rng.next_f64() * items.len() as f64) as usize).min(items.len() - 1);
    Some(&items[k])
}

/// A mutated scenario: its text and whether it is TOML; also what was done, for messages.
fn mutate(base: &Value, rng: &mut Rng, kinds: usize) -> (String, bool, Vec<String>) {
    let mut v = base.clone();
    let mut done = Vec::new();
    let (mut toml, mut duplicate) = (false, None);
    let rounds = 1 + (rng.next_f64() * 3.0) as usize;
    for _ in 0..rounds {
        let mut nums = Vec::new();
        numbers(&v, String::new(), &mut nums);
        let kind = (rng.next_f64() * kinds as f64) as usize;
        match kind {
            8 => {
                // The whole scenario moved (georeferenced coordinates, up to 10⁷).
                let d = [rng.range(-1e7, 1e7), rng.range(-1e7, 1e7)];
                for_lengths(&mut v, |key, x| match key {
                    "x" | "0" => x + d[0],
                    "y" | "1" => x + d[1],
                    _ => x,
                });
                done.push(format!("translate by {d:?}"));
            }
            9 => {
                // The whole scenario scaled (every length, up to 10⁶).
                let f = *pick(rng, &[1e-3, 10.0, 1e3, 1e6]).unwrap();
                for_lengths(&mut v, |key, x| match key {
                    "theta" | "h" | "delta" | "h_max" | "delta_min" | "delta_max" => x,
                    _ => x * f,
                });
                done.push(format!("scale lengths by {f:e}"));
            }
            0 | 1 => {
                if let Some(p) = pick(rng, &nums) {
                    let factors = [
                        -1.0, 0.0, 1e-300, 1e-10, 0.5, 2.0, 1e10, 1e150, 1e300, 1e308,
                    ];
                    let f = *pick(rng, &factors).unwrap();
                    let x = v.pointer(p).and_then(Value::as_f64).unwrap_or(0.0) * f;
                    *v.pointer_mut(p).unwrap() = json!(x);
                    done.push(format!("{p} ×{f:e}"));
                }
            }
            2 => {
                if let Some(p) = pick(rng, &nums) {
                    let values = [f64::MAX, -f64::MAX, 5e-324, -5e-324, 0.0, 1e-308, 1e154];
                    let x = *pick(rng, &values).unwrap();
                    *v.pointer_mut(p).unwrap() = json!(x);
                    done.push(format!("{p} = {x:e}"));
                }
            }
            3 => {
                // NaN or infinity: only TOML can say it.
                if let Some(p) = pick(rng, &nums) {
                    let x = *pick(rng, &[f64::NAN, f64::INFINITY, f64::NEG_INFINITY]).unwrap();
                    *v.pointer_mut(p).unwrap() = Value::String(format!("@{x}@"));
                    toml = true;
                    done.push(format!("{p} = {x}"));
                }
            }
            4 => {
                let mut all = Vec::new();
                fields(&v, String::new(), &mut all);
                if let Some(p) = pick(rng, &all) {
                    let (parent, key) = p.rsplit_once('/').unwrap();
                    if let Some(Value::Object(m)) = v.pointer_mut(parent) {
                        m.remove(key);
                    }
                    done.push(format!("drop {p}"));
                }
            }
            5 => {
                let mut all = Vec::new();
                fields(&v, String::new(), &mut all);
                duplicate = pick(rng, &all).cloned();
                done.push(format!("duplicate {duplicate:?}"));
            }
            6 => {
                let n = v["region"].as_array().map_or(0, Vec::len);
                if n > 0 {
                    let k = ((rng.next_f64() * n as f64) as usize).min(n - 1);
                    let d = [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)];
                    let scale = *pick(rng, &[1e-12, 1e-3, 0.3, 3.0]).unwrap();
                    for (c, dc) in d.iter().enumerate() {
                        let p = &mut v["region"][k][c];
                        *p = json!(p.as_f64().unwrap_or(0.0) + scale * dc);
                    }
                    done.push(format!("move region vertex {k} by {scale:e}"));
                }
            }
            _ => {
                if let Some(agents) = v["agents"].as_array_mut() {
                    if let Some(a) = agents.first().cloned() {
                        agents.push(a);
                        done.push("duplicate agent 0".into());
                    }
                }
            }
        }
    }
    let mut text = if toml {
        let t = toml::to_string(&v).unwrap_or_default();
        // The markers become bare TOML nan/inf.
        t.replace("\"@NaN@\"", "nan")
            .replace("\"@inf@\"", "inf")
            .replace("\"@-inf@\"", "-inf")
    } else {
        serde_json::to_string_pretty(&v).unwrap()
    };
    // A duplicated field: the key written twice in its object.
    if let Some(p) = duplicate {
        let key = p.rsplit('/').next().unwrap();
        let (quoted, sep) = if toml {
            (format!("\n{key} = "), " = ")
        } else {
            (format!("\"{key}\": "), ": ")
        };
        if let Some(at) = text.find(&quoted) {
            let line_end = text[at + 1..].find('\n').map_or(text.len(), |e| at + 1 + e);
            let line = text[at..line_end].trim_start_matches('\n').to_string();
            if line.contains(sep) && !line.ends_with(['{', '[']) {
                let copy = if toml {
                    format!("\n{line}")
                } else {
                    format!("{},", line.trim_end_matches(','))
                };
                let insert = if toml { line_end } else { at };
                text.insert_str(insert, &copy);
            }
        }
    }
    (text, toml, done)
}

fn check(file: &Path, done: &[String]) -> i32 {
    let out = ptzcov(&[Path::new("eval"), file, Path::new("--json")]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let what = format!("{} after {done:?}", file.display());
    assert!(!stderr.contains("panicked"), "{what}: {stderr}");
    match out.status.code() {
        Some(0) => {
            let stdout = String::from_utf8(out.stdout).expect("UTF-8");
            if let Err(e) = check_report(&stdout) {
                panic!("{what}: exit 0 with {e}");
            }
            0
        }
        Some(1 | 2) => {
            assert!(out.stdout.is_empty(), "{what}");
            assert!(
                !stderr.is_empty() && stderr.lines().all(|l| l.starts_with("error: ")),
                "{what}: {stderr}"
            );
            out.status.code().unwrap_or(-1)
        }
        code => panic!("{what}: exit {code:?}: {stderr}"),
    }
}

/// Mutates each shipped scenario `MUTANTS` times with the first `kinds` kinds of mutation and
/// checks every outcome; returns how many exited with 0, 1 and 2.
fn mutants(test: &str, seed: u64, kinds: usize) -> [usize; 3] {
    let dir = scratch(test);
    let mut rng = Rng::new(seed);
    let mut exits = [0usize; 3];
    for name in [
        "case_study_I.json",
        "case_study_II.json",
        "partition_shapes.json",
        "region.json",
    ] {
        let text = std::fs::read_to_string(data(name)).unwrap();
        let base: Value = serde_json::from_str(&text).unwrap();
        for k in 0..MUTANTS {
            let (text, toml, done) = mutate(&base, &mut rng, kinds);
            let file = dir.join(format!("{name}.{k}.{}", if toml { "toml" } else { "json" }));
            std::fs::write(&file, text).unwrap();
            exits[check(&file, &done) as usize] += 1;
        }
    }
    eprintln!("{test}: exit codes 0 / 1 / 2: {exits:?}");
    exits
}

#[test]
fn mutated_scenarios_exit_cleanly_with_finite_consistent_reports() {
    let exits = mutants("mutants", 20_261_214, 8);
    // Most mutants are invalid, but enough are evaluated for the report checks to mean something.
    assert!(exits[0] >= 4 * MUTANTS / 10, "{exits:?}");
}

/// The same with whole scenarios translated by up to 10⁷ and scaled by up to 10⁶ too: the model is
/// evaluated in Ω's local frame, so areas keep their digits at such offsets (issue 10, section
/// 1; it was ignored until that landed). About 1.5 minutes in debug.
#[test]
fn moved_and_scaled_mutants_too() {
    let exits = mutants("moved_mutants", 20_261_215, 10);
    assert!(exits[0] >= 4 * MUTANTS / 10, "{exits:?}");
}
