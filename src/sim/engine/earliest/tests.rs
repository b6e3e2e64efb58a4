use super::*;
use crate::blocking::rule::BOUNDARY_MARGIN_M;
use crate::sim::engine::entry::{binding, opening};

/// The search from scratch as written before its candidates were kept
/// across a step, with every bound a scan of all ships and every
/// crossing searched for: the oracle of [`EarliestSearch`].
fn earliest_by_scan(ship: &Ship, near: &[NearShip], t1_s: f64, width_m: f64) -> (f64, Opening) {
    let index = NearIndex::new(near, ship.s_m);
    let mut best = Best::new(width_m);
    let mut consider = |y_m: f64| {
        let y_m = ship.clamp_y_m(y_m);
        best.offer(y_m, opening(near, y_m, ship.s_m, t1_s));
    };
    consider(ship.y_min_m);
    consider(ship.y_max_m);
    for a in near {
        for offset in [a.area.s_m, ship.s_m] {
            consider(a.area.y_m - offset);
            consider(a.area.y_m + offset);
        }
    }
    let reach_m = 2.0 * index.max_s_m;
    for (k, &i) in index.by_y.iter().enumerate() {
        let a = &near[i].area;
        for b in index.by_y[k + 1..]
            .iter()
            .map(|&j| &near[j].area)
            .take_while(|b| b.y_m - a.y_m < reach_m)
        {
            for y_m in crossings(a, b, ship.s_m, |_, _| false) {
                consider(y_m);
            }
        }
    }
    best.position(ship)
}

/// [`boundary_crossings`] as a list.
fn crossings(
    a: &PlacedArea,
    b: &PlacedArea,
    own_s_m: f64,
    blocked: impl Fn(f64, f64) -> bool,
) -> Vec<f64> {
    let mut out = Vec::new();
    boundary_crossings(a, b, own_s_m, blocked, &mut out);
    out
}

/// The search from scratch on a 500 m fairway at the step's end 60 s.
fn earliest(ship: &Ship, near: &[NearShip]) -> (f64, Opening) {
    EarliestSearch::default().find(ship, near, 60.0, 500.0)
}

/// Sizes `(r, s)` the proptests draw from.
const SIZES: [(f64, f64); 3] = [(160.0, 80.0), (200.0, 100.0), (240.0, 120.0)];

fn drawn(x: u32, y: u32, size: usize, v: u32) -> NearShip {
    NearShip {
        area: PlacedArea {
            x_m: x as f64 * 10.0,
            y_m: y as f64 * 10.0,
            r_m: SIZES[size].0,
            s_m: SIZES[size].1,
        },
        speed_mps: v as f64,
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(512))]
    /// Ships enter one after another within a step, each appended to
    /// the near ships, all within an area's length of the entrance and
    /// moving (so that the bounds bind and the times differ): at every
    /// attempt the search kept across the step
    /// places the ship where the search from scratch does, bit for bit.
    /// Most attempts are for a ship of the same size and band (the
    /// search is then updated); some for another size or band, at
    /// another step's end, or after a wider ship entered (then it starts
    /// again).
    #[test]
    fn the_kept_search_places_as_the_search_from_scratch(
        ships in proptest::collection::vec((0u32..26, 0u32..50, 0usize..3, 1u32..6), 0..30),
        attempts in proptest::collection::vec(
            (0usize..8, 0usize..5, (0u32..3, 0u32..50, 0usize..3, 1u32..6), proptest::bool::ANY),
            1..10,
        ),
    ) {
        let mut near: Vec<NearShip> = ships
            .iter()
            .map(|&(x, y, size, v)| drawn(x, y, size, v))
            .collect();
        let mut search = EarliestSearch::default();
        for (own, step, (x, y, size, v), at_found) in attempts {
            // Five in eight the usual ship, s = 100 m, band 50–450 m.
            let ship = match own {
                5 => entering(80.0),
                6 => entering(120.0),
                7 => Ship { y_min_m: 60.0, y_max_m: 440.0, ..entering(100.0) },
                _ => entering(100.0),
            };
            let t1_s = if step == 4 { 62.0 } else { 60.0 };
            let (y_kept, open_kept) = search.find(&ship, &near, t1_s, 500.0);
            let (y_scan, open_scan) = earliest_by_scan(&ship, &near, t1_s, 500.0);
            proptest::prop_assert_eq!(y_kept.to_bits(), y_scan.to_bits());
            proptest::prop_assert_eq!(open_kept.bound_m.to_bits(), open_scan.bound_m.to_bits());
            proptest::prop_assert_eq!(
                open_kept.free_since_s.to_bits(),
                open_scan.free_since_s.to_bits()
            );
            // The next near ship: where the search put this one, or
            // drawn.
            let mut next = drawn(x, y, size, v);
            if at_found {
                next.area.y_m = y_kept;
            }
            near.push(next);
        }
    }
}

/// An area of r 200 m and s 110 m with its bow at `(x_m, y_m)`.
fn area_at(x_m: f64, y_m: f64) -> PlacedArea {
    PlacedArea {
        x_m,
        y_m,
        r_m: 200.0,
        s_m: 110.0,
    }
}

#[test]
fn crossing_of_two_equal_areas_is_midway() {
    // Two areas at the same x, 150 m apart across: the crossing is at 75 m.
    let ys = crossings(
        &area_at(300.0, 0.0),
        &area_at(300.0, 150.0),
        110.0,
        |_, _| false,
    );
    assert!((ys[0] - 75.0).abs() < 1e-9, "{ys:?}");
}

#[test]
fn two_areas_at_different_x_cross_where_their_bounds_meet() {
    // r 200, s 110; one bow at (300, 0), the other 50 m further back at
    // (250, 150). Their edges overlap across 40–110 m and cross where
    // 300 − 200 √(1 − (y/110)²) = 250 − 200 √(1 − ((y − 150)/110)²):
    // y = 60.7029 m (solved by hand, by bisection to 1e-12), the bound
    // there 133.2106 m, well off the overlap's middle (75 m).
    let (a, b) = (area_at(300.0, 0.0), area_at(250.0, 150.0));
    for (lo, hi) in [(a, b), (b, a)] {
        let ys = crossings(&lo, &hi, 110.0, |_, _| false);
        assert!((ys[0] - 60.702_902).abs() < 1e-6, "{ys:?}");
        let bound_m = a.max_follower_bow_x_m(ys[0], 0.0);
        assert!((bound_m - 133.210_603).abs() < 1e-5, "{bound_m}");
    }
}

pub(in crate::sim::engine) fn entering(s_m: f64) -> Ship {
    Ship {
        id: 9,
        x_m: 0.0,
        y_m: 50.0,
        speed_mps: 5.0,
        desired_speed_mps: 5.0,
        lpp_m: 25.0,
        loa_m: 26.0,
        breadth_m: 5.0,
        r_m: 200.0,
        s_m,
        y_min_m: 50.0,
        y_max_m: 450.0,
        bank_clearance_m: 50.0,
        merge_y_m: None,
        entered_s: 0.0,
        steering: crate::fleet::ship::Steering::default(),
    }
}

pub(in crate::sim::engine) fn near(x_m: f64, y_m: f64) -> NearShip {
    NearShip {
        area: PlacedArea {
            x_m,
            y_m,
            r_m: 200.0,
            s_m: 100.0,
        },
        speed_mps: 5.0,
    }
}

#[test]
fn a_ship_beyond_both_semi_axes_sets_no_bound() {
    // The ship at y = 400 (s = 120 m) widens the window to 120 m, so
    // the ship at y = 0 (s = 80 m) is read for a bow at 100 m, 100 m
    // across: beyond its own s and the entering ship's (80 m). It binds
    // nothing, so no speed is reported, as with the scan of every ship.
    let area = |y_m: f64, s_m: f64| PlacedArea {
        x_m: 50.0,
        y_m,
        r_m: 2.0 * s_m,
        s_m,
    };
    let near = [
        NearShip {
            area: area(0.0, 80.0),
            speed_mps: 3.0,
        },
        NearShip {
            area: area(400.0, 120.0),
            speed_mps: 4.0,
        },
    ];
    let index = NearIndex::new(&near, 80.0);
    assert_eq!(index.binding(&near, 100.0, 80.0), (f64::INFINITY, 0.0));
    assert_eq!(binding(&near, 100.0, 80.0), (f64::INFINITY, 0.0));
    // 70 m across it binds, at its edge: 50 − 160 √(1 − (70/80)²).
    let (bound_m, speed_mps) = index.binding(&near, 70.0, 80.0);
    let edge_m = 50.0 - 160.0 * (1.0f64 - (70.0f64 / 80.0).powi(2)).sqrt();
    assert!((bound_m - edge_m).abs() < 1e-5, "{bound_m}");
    assert_eq!(speed_mps, 3.0);
}

proptest::proptest! {
    // Many cases: ties and windows that bind nothing are what it is for.
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(1024))]
    /// The index finds, at every lateral position, the same bound and
    /// binding speed as a scan of every ship, so the earliest search
    /// places a ship at the same position, free since the same time, bit
    /// for bit. Mixed sizes (so the level limits and the window's reach
    /// differ), equal y and equal bounds (ties to the first ship) and
    /// ships at exactly `s` apart are all drawn.
    #[test]
    fn indexed_entry_search_equals_the_scan_of_every_ship(
        ships in proptest::collection::vec(
            (0u32..40, 0u32..50, 0usize..3, 0u32..6),
            0..40,
        ),
        own in 0usize..3,
        y_probe in 0.0f64..500.0,
    ) {
        let near: Vec<NearShip> = ships
            .iter()
            .map(|&(x, y, size, v)| drawn(x, y, size, v))
            .collect();
        let ship = entering(SIZES[own].1);
        let index = NearIndex::new(&near, ship.s_m);
        for y_m in [y_probe, (y_probe / 10.0).round() * 10.0] {
            let fast = index.binding(&near, y_m, ship.s_m);
            let scan = binding(&near, y_m, ship.s_m);
            proptest::prop_assert_eq!(fast.0.to_bits(), scan.0.to_bits());
            proptest::prop_assert_eq!(fast.1.to_bits(), scan.1.to_bits());
        }
        let (y_fast, open_fast) = EarliestSearch::default().find(&ship, &near, 60.0, 500.0);
        let (y_scan, open_scan) = earliest_by_scan(&ship, &near, 60.0, 500.0);
        proptest::prop_assert_eq!(y_fast.to_bits(), y_scan.to_bits());
        proptest::prop_assert_eq!(open_fast.bound_m.to_bits(), open_scan.bound_m.to_bits());
        proptest::prop_assert_eq!(
            open_fast.free_since_s.to_bits(),
            open_scan.free_since_s.to_bits()
        );
    }
}

#[test]
fn a_ship_placed_level_with_a_binding_one_keeps_its_speed() {
    // A band of one y, 50 m. One ship 205 m in at 50 m, at 5 m/s, holds
    // it until its edge passes the entrance, at 59 s of a step that
    // ends at 60 s. Then one is placed at the same place at 1 m/s: the
    // bound is the same, and ties go to the ship first in `near`, so
    // the position stays free from 59 s (not 55 s) for the search kept
    // across the step as for the one from scratch.
    let ship = Ship {
        y_max_m: 50.0,
        ..entering(100.0)
    };
    let mut near = vec![near(205.0, 50.0)];
    let mut search = EarliestSearch::default();
    let first = search.find(&ship, &near, 60.0, 500.0);
    assert!((first.1.free_since_s - 59.0).abs() < 1e-6, "{first:?}");
    near.push(NearShip {
        speed_mps: 1.0,
        ..near[0]
    });
    let kept = search.find(&ship, &near, 60.0, 500.0);
    assert_eq!(kept, first);
    assert_eq!(earliest_by_scan(&ship, &near, 60.0, 500.0), first);
}

#[test]
fn a_place_whose_bound_is_the_entrance_line_itself_is_taken() {
    // A band of one y, 250 m, for a ship of s 200 m. A ship with its bow
    // at the margin, 1e-6 m in, 150 m across (beyond its own s, 100 m,
    // within the entering ship's): the entering bow may not draw level,
    // so its bound is 1e-6 − 1e-6 = 0 exactly, the entrance line. That
    // place is taken, on the line, free from the step's end.
    let ship = Ship {
        y_min_m: 250.0,
        y_max_m: 250.0,
        ..entering(200.0)
    };
    let near = [NearShip {
        area: PlacedArea {
            x_m: BOUNDARY_MARGIN_M,
            y_m: 400.0,
            r_m: 200.0,
            s_m: 100.0,
        },
        speed_mps: 5.0,
    }];
    let (y_m, open) = earliest(&ship, &near);
    assert_eq!((y_m, open.bound_m, open.free_since_s), (250.0, 0.0, 60.0));
    assert_eq!(earliest_by_scan(&ship, &near, 60.0, 500.0), (y_m, open));
}

#[test]
fn where_no_place_is_free_the_bound_lies_behind_the_line() {
    // A band of one y, 50 m, held by a ship 10 m in there: the search
    // reports the band's lower end with a bound behind the line, so
    // that the ship waits (it is not placed on the line).
    let ship = Ship {
        y_max_m: 50.0,
        ..entering(100.0)
    };
    let (y_m, open) = earliest(&ship, &[near(10.0, 50.0)]);
    assert_eq!((y_m, open.free_since_s), (50.0, f64::INFINITY));
    assert!(open.bound_m < 0.0, "{open:?}");
}

#[test]
fn the_search_restarts_when_more_or_wider_ships_come_near() {
    // Two ships 10 m in at the band's ends: 150 m (s from the lower
    // one) is free already and nearest a bank.
    let ship = entering(100.0);
    let mut search = EarliestSearch::default();
    search.find(&ship, &[], 60.0, 500.0);
    let two = [near(10.0, 50.0), near(10.0, 450.0)];
    let found = search.find(&ship, &two, 60.0, 500.0);
    assert_eq!((found.0, found.1.free_since_s), (150.0, f64::NEG_INFINITY));
    assert_eq!(found, earliest_by_scan(&ship, &two, 60.0, 500.0));
    // One ship wider than any before, 10 m in mid-fairway (s 300 m,
    // r 600 m): it holds the whole band, and nothing is free.
    let mut search = EarliestSearch::default();
    search.find(&ship, &[], 60.0, 500.0);
    let wide = [NearShip {
        area: PlacedArea {
            x_m: 10.0,
            y_m: 250.0,
            r_m: 600.0,
            s_m: 300.0,
        },
        speed_mps: 5.0,
    }];
    let found = search.find(&ship, &wide, 60.0, 500.0);
    assert!(found.1.bound_m < 0.0, "{found:?}");
    assert_eq!(found, earliest_by_scan(&ship, &wide, 60.0, 500.0));
}

#[test]
fn a_crossing_with_a_ship_at_y_zero_is_kept_across_the_step() {
    // Equal areas (r 200, s 100 m) 300 m in at y 0 and 150 m, the
    // second placed after the first; band 60–90 m. The best place is
    // their crossing, midway at 75 m: bound 300 − 200 √(1 − 0.75²) =
    // 167.7124 m, free since 60 − 167.7124 / 5 = 26.4575 s.
    let ship = Ship {
        y_min_m: 60.0,
        y_max_m: 90.0,
        ..entering(100.0)
    };
    let a = NearShip {
        area: PlacedArea {
            x_m: 300.0,
            y_m: 0.0,
            r_m: 200.0,
            s_m: 100.0,
        },
        speed_mps: 5.0,
    };
    let b = NearShip {
        area: PlacedArea {
            y_m: 150.0,
            ..a.area
        },
        ..a
    };
    let mut search = EarliestSearch::default();
    search.find(&ship, &[a], 60.0, 500.0);
    let (y_m, open) = search.find(&ship, &[a, b], 60.0, 500.0);
    assert!((y_m - 75.0).abs() < 1e-9, "{y_m}");
    assert!((open.bound_m - 167.712_43).abs() < 1e-5, "{open:?}");
    assert!((open.free_since_s - 26.457_51).abs() < 1e-5, "{open:?}");
    assert_eq!((y_m, open), earliest_by_scan(&ship, &[a, b], 60.0, 500.0));
}

#[test]
fn a_crossing_next_to_the_lower_centre_is_found() {
    // r 200, s 100 m; bows at (300, 0) and (273.49, 50): the edges
    // cross where 300 − 200 √(1 − (y/100)²) = 273.49 − 200 √(1 −
    // ((y − 50)/100)²), at y = 0.2470 m (both sides 100.0006 m), just
    // above the lower centre.
    let lo = PlacedArea {
        s_m: 100.0,
        ..area_at(300.0, 0.0)
    };
    let hi = PlacedArea {
        s_m: 100.0,
        ..area_at(273.49, 50.0)
    };
    let ys = crossings(&lo, &hi, 100.0, |_, _| false);
    assert_eq!(ys.len(), 1, "{ys:?}");
    assert!((ys[0] - 0.247_031).abs() < 1e-5, "{ys:?}");
}

#[test]
fn earliest_takes_a_free_place_over_one_that_frees_later() {
    // 500 m wide, band 50–450 m. A ship 205 m in at 50 m (r 200 m, at
    // 5 m/s) holds the starboard band end until its area's edge passes
    // the entrance, 5 m on, at 59 s of a step that ends at 60 s. The
    // port end, 450 m, is as near its bank and free already: it is
    // earlier, so it is taken, although the starboard end is found first.
    let (y_m, open) = earliest(&entering(100.0), &[near(205.0, 50.0)]);
    assert_eq!(y_m, 450.0);
    assert_eq!(open.free_since_s, f64::NEG_INFINITY);
}

#[test]
fn earliest_breaks_a_tie_in_time_towards_the_nearer_bank() {
    // 500 m wide, bands 50–450 m, s = 100 m. Three ships 10 m in, at
    // 5 m/s: at the starboard clearance (50), at 330 and at the port
    // clearance (450), so both band edges are taken. 150 m and 230 m,
    // exactly s from a bow (on its area's edge, which does not hold a
    // bow abreast), are both free already, a tie; 150 m lies nearer a
    // bank (150 against 230 m), although 230 m is found first.
    let ships = [near(10.0, 330.0), near(10.0, 50.0), near(10.0, 450.0)];
    let (y_m, open) = earliest(&entering(100.0), &ships);
    assert_eq!(y_m, 150.0);
    assert_eq!(open.free_since_s, f64::NEG_INFINITY);
    // The mirror image (y → 500 − y) enters at the mirror image, 350 m:
    // now a place s below a bow.
    let mirrored = [near(10.0, 170.0), near(10.0, 450.0), near(10.0, 50.0)];
    let (y_m, _) = earliest(&entering(100.0), &mirrored);
    assert_eq!(y_m, 350.0);
    // Equally near a bank and free as long: the lower y, 150 m, though
    // 350 m is found first (s below the ship at the port clearance).
    let level = [near(10.0, 450.0), near(10.0, 250.0), near(10.0, 50.0)];
    let (y_m, _) = earliest(&entering(100.0), &level);
    assert_eq!(y_m, 150.0);
}

#[test]
fn an_area_edge_meets_a_narrower_ships_level_limit() {
    // Edge area at x = 100 (r 200, s 100), a ship of s 80 50 m behind
    // it: 50 m into the area its edge is s √(1 − (50/200)²) = 96.825 m
    // to each side of its centre line, where the entering ship (s 100)
    // meets the other's "not level with" limit.
    let edge = PlacedArea {
        x_m: 100.0,
        y_m: 200.0,
        r_m: 200.0,
        s_m: 100.0,
    };
    let level = PlacedArea {
        x_m: 50.0,
        y_m: 400.0,
        r_m: 160.0,
        s_m: 80.0,
    };
    let eta = 100.0 * (1.0f64 - 0.0625).sqrt();
    for (a, b) in [(edge, level), (level, edge)] {
        let ys = crossings(&a, &b, 100.0, |_, _| false);
        assert_eq!(ys.len(), 2, "{ys:?}");
        assert!((ys[0] - (200.0 - eta)).abs() < 1e-9, "{ys:?}");
        assert!((ys[1] - (200.0 + eta)).abs() < 1e-9, "{ys:?}");
    }
    // A ship behind as wide as the entering one sets no such limit.
    assert!(
        crossings(
            &edge,
            &PlacedArea {
                s_m: 100.0,
                ..level
            },
            100.0,
            |_, _| false
        )
        .is_empty()
    );
    // Nor does one more than r (200 m) behind the edge's bow, beyond the
    // end of its area: a bow at 205 m and one on the entrance line give
    // no crossing (and no NaN).
    let ahead = PlacedArea { x_m: 205.0, ..edge };
    let on_line = PlacedArea { x_m: 0.0, ..level };
    for (a, b) in [(ahead, on_line), (on_line, ahead)] {
        assert!(crossings(&a, &b, 100.0, |_, _| false).is_empty());
    }
}
