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
