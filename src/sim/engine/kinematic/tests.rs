use super::*;

pub(crate) fn ship(id: u64, x_m: f64, speed_mps: f64) -> Ship {
    Ship::for_tests(id, x_m, speed_mps)
}

#[test]
fn a_merging_ship_shifts_one_lateral_step_to_its_merge_y() {
    use crate::geometry::waterway::Waterway;
    // A straight fairway 200 m wide (y from 0 to 200) that narrows
    // far ahead, so that nothing but the merge moves the ship across.
    let w = Waterway::new(
        crate::geometry::centreline::Centreline::straight(10_000.0),
        crate::geometry::width::WidthProfile::new(
            &[[0.0, 200.0], [8000.0, 200.0], [9000.0, 100.0]],
            10_000.0,
        )
        .unwrap(),
    );
    let p = MotionParams {
        path: Some(std::sync::Arc::new(w)),
        ..params(0.5)
    };
    for (merge_y_m, expected_y_m) in [(120.0, 100.5), (80.0, 99.5), (100.2, 100.2)] {
        let mut me = ship(0, 1000.0, 5.0);
        me.merge_y_m = Some(merge_y_m);
        let ships = [me];
        let m = choose_move(&ships, &grid(&ships), &p, 0);
        assert_eq!(m.y_m, expected_y_m, "towards {merge_y_m}");
        // Shifting does not cost it its way: nothing is ahead.
        assert_eq!(m.advance_m, 5.0);
    }
}

pub(crate) fn params(lateral_speed_mps: f64) -> MotionParams {
    MotionParams {
        dt_s: 1.0,
        lateral_speed_mps,
        max_r_m: 200.0,
        max_s_m: 100.0,
        max_speed_mps: 5.0,
        path: None,
        reach_factor: 1.0,
        holds: Vec::new(),
        crossing_areas: Vec::new(),
    }
}

pub(crate) fn grid(ships: &[Ship]) -> Grid {
    let mut g = Grid::new(2000.0, 200.0, 200.0, 100.0);
    g.rebuild(ships);
    g
}

#[test]
fn a_held_ship_with_equal_sides_shifts_to_the_lower_y() {
    // Stopped leader straight ahead at the same y: a shift either way
    // gains the same, and the tie goes to the lower y.
    // 3 m short of the area's edge, it wants 5 m: held.
    let ships = [ship(0, 1000.0, 0.0), ship(1, 797.0, 3.5)];
    let m = choose_move(&ships, &grid(&ships), &params(0.5), 1);
    assert_eq!(m.y_m, 99.5);
    // The gain: the edge of the area 0.5 m off its axis lies further
    // back by only 200 √(1 − (0.5/100)²) = 199.9975 m, so the ship
    // advances 3 m less the margin plus 0.0025 m.
    let depth_gain_m = 200.0 * (1.0 - (1.0 - 0.005f64 * 0.005).sqrt());
    assert!(
        (m.advance_m - (3.0 - 1e-6 + depth_gain_m)).abs() < 1e-9,
        "{}",
        m.advance_m
    );
}

#[test]
fn a_follower_behind_a_shift_is_found_at_short_steps() {
    // dt = 0.1 s: shifting to y = 150 with the bow at 1000.5 m would put
    // the ship at 900 m, 100 m behind on that line, inside its area.
    let p = MotionParams {
        dt_s: 0.1,
        ..params(0.5)
    };
    let mut behind = ship(1, 900.0, 5.0);
    behind.y_m = 150.0;
    let ships = [ship(0, 1000.0, 5.0), behind];
    let g = grid(&ships);
    assert!(!followers_clear(&ships, &g, &p, 0, 1000.5, 150.0));
    // To y = 40 it would be 110 m across, more than s = 100 m: clear.
    assert!(followers_clear(&ships, &g, &p, 0, 1000.5, 40.0));
    // A follower on the bank itself (y = 0), 50 m across from y = 50.
    let mut on_bank = ship(1, 900.0, 5.0);
    on_bank.y_m = 0.0;
    let ships = [ship(0, 1000.0, 5.0), on_bank];
    assert!(!followers_clear(&ships, &grid(&ships), &p, 0, 1000.5, 50.0));
}

#[test]
fn ships_are_sorted_front_to_back_even_when_one_passes_several() {
    // The last ship has passed both others (in one long step).
    let mut ships = [
        ship(0, 100.0, 0.0),
        ship(1, 200.0, 0.0),
        ship(2, 300.0, 0.0),
    ];
    sort_front_to_back(&mut ships);
    assert_eq!(ships.map(|s| s.id), [2, 1, 0]);
    let mut ships = [
        ship(0, 300.0, 0.0),
        ship(1, 200.0, 0.0),
        ship(2, 400.0, 0.0),
    ];
    sort_front_to_back(&mut ships);
    assert_eq!(ships.map(|s| s.id), [2, 0, 1]);
}

/// The forward bound at steps of `dt_s` (5 m/s) of a follower at
/// `follower_x_m` behind a leader at `leader_x_m`, both at y = 100 m.
fn bound_behind_leader(dt_s: f64, leader_x_m: f64, follower_x_m: f64) -> f64 {
    let p = MotionParams {
        dt_s,
        ..params(0.0)
    };
    let ships = [ship(0, leader_x_m, 5.0), ship(1, follower_x_m, 5.0)];
    forward_bound_m(&ships, &grid(&ships), &p, 1, 100.0)
}

#[test]
fn the_leader_ahead_is_found_at_two_second_steps() {
    // dt = 2 s at 5 m/s: a step is 10 m, so a leader whose area ends 8 m
    // ahead (its bow 208 m ahead) is within reach and must be found.
    let bound = bound_behind_leader(2.0, 1000.0, 792.0);
    assert!((bound - 800.0).abs() < 1e-5, "{bound}");
}

#[test]
fn the_leader_is_found_at_ten_second_steps_across_cells() {
    // dt = 10 s at 5 m/s: a step is 50 m. The leader's bow is 240 m
    // ahead, in the next 200 m grid cell (at 1005 m, the follower at
    // 765 m): the search must reach r + 2·50 m ahead, past 1000 m, to
    // find the area that ends at 805 m, 40 m into the follower's step.
    let bound = bound_behind_leader(10.0, 1005.0, 765.0);
    assert!((bound - 805.0).abs() < 1e-5, "{bound}");
}

#[test]
fn a_follower_just_inside_across_a_cell_edge_is_found() {
    // The ship moves to 1195 m, so its area (r 200 m) reaches back to
    // 995 m; a follower on its line at 998 m, in the 200 m grid cell
    // below 1000 m, is inside it. The search must reach r and a step
    // behind the new bow, into that cell.
    let ships = [ship(0, 1190.0, 5.0), ship(1, 998.0, 5.0)];
    let p = params(0.0);
    assert!(!followers_clear(
        &ships,
        &grid(&ships),
        &p,
        0,
        1195.0,
        100.0
    ));
    // Two metres further back it is clear.
    let ships = [ship(0, 1190.0, 5.0), ship(1, 994.0, 5.0)];
    assert!(followers_clear(&ships, &grid(&ships), &p, 0, 1195.0, 100.0));
}

#[test]
fn the_leader_ahead_is_found_at_steps_shorter_than_a_metre() {
    // dt = 0.1 s at 5 m/s: a step is 0.5 m and the search runs from
    // 0.5 m behind the bow to r + 1 m ahead. The leader's area ends at
    // 800 m; the bow 0.2 m short of it may go to the edge, no further.
    let bound = bound_behind_leader(0.1, 1000.0, 799.8);
    assert!((bound - 800.0).abs() < 1e-5, "{bound}");
}
