//! Scenario parsing, validation and `eval`: never a panic; a scenario that validates gives a
//! report with every number finite, areas ≥ 0 and adding up to |Ω| (`check_report`).
//! The input is either scenario text (JSON or TOML) or numbers that build a scenario around a
//! regular polygon, most of them within the limits they are checked against.
#![no_main]

mod common;
mod scenarios;

use arbitrary::Unstructured;
use libfuzzer_sys::fuzz_target;
use ptzcov::cli::eval::{check_report, report_json};
use ptzcov::scenario::{DensitySpec, ScenarioFile};
use ptzcov::{Kernel, Partition};

fn scenario(data: &[u8]) -> Option<ScenarioFile> {
    let (&mode, rest) = data.split_first()?;
    match mode % 4 {
        0 => ScenarioFile::from_json(std::str::from_utf8(rest).ok()?).ok(),
        1 => ScenarioFile::from_toml(std::str::from_utf8(rest).ok()?).ok(),
        _ => scenarios::structured(&mut Unstructured::new(rest)).ok(),
    }
}

fuzz_target!(|data: &[u8]| {
    let Some(file) = scenario(data) else { return };
    // Cost is not what this target is about: big swarms and Gaussian densities are for the
    // benchmarks and the density tests.
    if file.agents.len() > 12 || file.density != DensitySpec::Uniform {
        return;
    }
    let Ok(scenario) = file.validate() else {
        return;
    };
    let text = report_json(&scenario).unwrap_or_else(|e| panic!("validated but {:?}", e.messages));
    if let Err(e) = check_report(&text) {
        panic!("{e}\n{}", file.to_json().unwrap_or_default());
    }
    let kernel = Kernel::new();
    let p = Partition::new(&scenario.swarm, &kernel);
    if let Err(e) = p.check(&kernel) {
        panic!(
            "Partition::check: {e}\n{}",
            file.to_json().unwrap_or_default()
        );
    }
});
