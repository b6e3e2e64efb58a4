//! Set-ups shared by the benches.

use fairway::scenario::{DEFAULT_SCENARIO_TOML, Scenario, overrides, resolve};
use fairway::sim::engine::Simulation;

/// The default scenario `width_m` × `length_m`, warm-started on the strip
/// lattice and stepped `steps` times. Its measurement window opens only
/// after 1 000 h, so that a bench of its steps measures the same work
/// however many steps criterion takes (the window's samples are measured
/// by the full runs).
pub fn lattice_started(width_m: f64, length_m: f64, steps: usize) -> Simulation {
    let scenario = lattice_scenario(width_m, length_m, &["time.warmup_h=1000".into()]);
    let mut sim = Simulation::new(&scenario);
    for _ in 0..steps {
        sim.step();
    }
    sim
}

/// The default scenario `width_m` × `length_m`, warm-started on the strip
/// lattice, with further overrides.
pub fn lattice_scenario(width_m: f64, length_m: f64, sets: &[String]) -> Scenario {
    let mut all = vec![
        format!("fairway.width_m={width_m}"),
        format!("fairway.length_m={length_m:.0}"),
        "time.initial=\"lattice\"".into(),
    ];
    all.extend_from_slice(sets);
    let text = overrides::apply(DEFAULT_SCENARIO_TOML, &all).unwrap();
    resolve::parse("bench", &text).unwrap()
}
