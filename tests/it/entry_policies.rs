//! Where each entry policy puts the ships it lets in.

use crate::common::Case;
use fairway::scenario::resolve::parse;
use fairway::sim::engine::Simulation;

#[test]
fn lanes_fill_from_the_lowest_and_then_the_lane_free_longest() {
    // 500 m, 25 m ships (s = 110.8 m, clearance s/2), lanes 120 m apart, so
    // that no lane lies in the area of a ship in the next: ⌊(500 − s)/120⌋
    // + 1 = 4 lanes, centred between the clearances at
    // s/2 + (500 − s − 360)/2 + 120 k = 70, 190, 310 and 430 m.
    let text = Case::fixed(500.0, "lanes").toml().replace(
        "policy = \"lanes\"",
        "policy = \"lanes\"\nlane_spacing_m = 120.0",
    );
    let scenario = parse("lanes.toml", &text).unwrap_or_else(|e| panic!("{e}"));
    let lanes = [70.0, 190.0, 310.0, 430.0];
    let mut sim = Simulation::new(&scenario);
    let mut y_by_id = std::collections::BTreeMap::new();
    for _ in 0..600 {
        sim.step();
        for ship in sim.ships() {
            y_by_id.entry(ship.id).or_insert(ship.y_m);
        }
        if y_by_id.len() > 8 {
            break;
        }
    }
    let taken: Vec<usize> = y_by_id
        .values()
        .map(|&y| {
            lanes
                .iter()
                .position(|&l| (l - y).abs() < 1e-6)
                .unwrap_or_else(|| panic!("{y} is on no lane of {lanes:?}"))
        })
        .collect();
    // All free at the start: ties go to the lower lane, so they fill from
    // the lowest up; then each lane as it frees, the one taken first first.
    assert_eq!(taken[..8], [0, 1, 2, 3, 0, 1, 2, 3], "{taken:?}");
}

#[test]
fn a_ship_enters_at_its_desired_speed_wherever_in_the_step() {
    // Half-second steps, so ships become free to enter part-way through a
    // step: each is placed where it would be at the step's end, V0 times the
    // time since it crossed x = 0, and sails on at V0 (4.30 m/s for 25 m
    // ships), not at the distance over some other time.
    let text = Case {
        dt_s: 0.5,
        ..Case::fixed(500.0, "earliest")
    }
    .toml();
    let scenario = parse("earliest.toml", &text).unwrap_or_else(|e| panic!("{e}"));
    let mut sim = Simulation::new(&scenario);
    let mut seen = std::collections::BTreeSet::new();
    let mut checked = 0;
    for _ in 0..400 {
        sim.step();
        for ship in sim.ships() {
            if seen.insert(ship.id) && ship.x_m > 0.0 {
                assert!(ship.x_m <= ship.desired_speed_mps * 0.5 + 1e-9, "{ship:?}");
                let rel = (ship.speed_mps - ship.desired_speed_mps).abs() / ship.desired_speed_mps;
                assert!(rel < 1e-9, "entered at {} m/s: {ship:?}", ship.speed_mps);
                checked += 1;
            }
        }
    }
    assert!(checked > 20, "only {checked} entries");
}
