//! A simulation of case study I driven from code: monotone steps of the control law
//! u = K·∇H (eqs. 18–22) for two seconds, with a callback that reports progress, then H along
//! the run.
//!
//! `cargo run --release --example simulate`

use ptzcov::sim::{Mode, Settings, Stop};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/case_study_I.json");
    let scenario = ptzcov::io::load_scenario(&path)?;
    let settings = Settings {
        t_final: 2.0,
        ..Settings::from_scenario(&scenario.simulation, Mode::Monotone)
    };
    let mut calls = 0;
    let run = ptzcov::simulate(&scenario.swarm, &settings, &mut |t| {
        calls += 1;
        if calls % 5 == 0 {
            println!("  t = {t:.2} s");
        }
    });
    for s in run.steps.iter().step_by(5) {
        println!(
            "t = {:5.2}  H = {:.9}  covered {:.6}",
            s.time, s.objective, s.covered_area
        );
    }
    let (first, last) = (
        &run.steps[0],
        run.steps.last().expect("the initial instant"),
    );
    println!(
        "{} steps ({:?}); H from {:.9} to {:.9}",
        run.steps.len() - 1,
        run.stop,
        first.objective,
        last.objective
    );
    assert!(
        last.objective >= first.objective,
        "monotone steps never decrease H"
    );
    assert!(matches!(
        run.stop,
        Stop::FinalTime | Stop::Converged | Stop::NoAscent
    ));
    Ok(())
}
