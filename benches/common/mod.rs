//! Set-ups shared by the benches.

use fairway::scenario::{DEFAULT_SCENARIO_TOML, overrides, resolve};
use fairway::sim::engine::Simulation;

/// The default scenario `width_m` × `length_m`, warm-started on the strip
/// lattice and stepped `steps` times.
pub fn lattice_started(width_m: f64, length_m: f64, steps: usize) -> Simulation {
    let text = overrides::apply(
        DEFAULT_SCENARIO_TOML,
        &[
            format!("fairway.width_m={width_m}"),
            format!("fairway.length_m={length_m:.0}"),
            "time.initial=\"lattice\"".into(),
        ],
    )
    .unwrap();
    let scenario = resolve::parse("bench", &text).unwrap();
    let mut sim = Simulation::new(&scenario);
    for _ in 0..steps {
        sim.step();
    }
    sim
}
