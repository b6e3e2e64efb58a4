//! Checks of the rules after each step: intrusions and bank clearance
//! (`docs/simulator.md` §2). In the kinematic model both counts must stay 0; they
//! are measured, never assumed.

use super::grid::{Grid, GridItem};
use crate::fleet::ship::Ship;
use crate::geometry::waterway::Waterway;
use crate::model::frame::Heading;
use crate::scenario::Dynamics;

/// How many of the two bows lie inside the other's area, for aligned areas
/// (the kinematic model): only the ship behind can be inside the other's,
/// and either when they are level. Inlined into the pair loop, with the
/// order of the two bows tested once.
#[inline(always)]
fn pair_intrudes(a: &GridItem, b: &GridItem) -> u64 {
    let inside =
        |bow: &GridItem, area: &GridItem| u64::from(area.area().contains(bow.x_m, bow.y_m));
    if a.x_m < b.x_m {
        inside(a, b)
    } else if b.x_m < a.x_m {
        inside(b, a)
    } else {
        inside(a, b) + inside(b, a)
    }
}

/// The same with each area turned by its ship's heading (`headings[i]` is
/// `(cos, sin)` of ship `i`).
fn pair_intrudes_turned(a: &GridItem, b: &GridItem, headings: &[Heading]) -> u64 {
    let turned = |item: &GridItem, x: f64, y: f64| {
        item.area()
            .contains_turned(x, y, headings[item.index as usize])
    };
    u64::from(turned(b, a.x_m, a.y_m)) + u64::from(turned(a, b.x_m, b.y_m))
}

/// Number of ordered pairs `(i, j)` with ship `i`'s bow inside ship `j`'s
/// area. `grid` must have been rebuilt from the current positions, and
/// made for areas at least as large as every area. Each unordered pair of
/// ships in neighbouring cells ([`Grid::sum_over_neighbour_pairs`]) is
/// tested once. Areas turn with the ships' headings when any ship has one
/// (the Nomoto dynamics); kinematic ships never turn, and their headings
/// are not read.
pub fn count_intrusions(grid: &Grid, ships: &[Ship], dynamics: Dynamics) -> u64 {
    if dynamics == Dynamics::Kinematic || ships.iter().all(|s| s.steering.heading_rad == 0.0) {
        grid.sum_over_neighbour_pairs(pair_intrudes)
    } else {
        let headings: Vec<Heading> = ships.iter().map(Ship::heading).collect();
        grid.sum_over_neighbour_pairs(|a, b| pair_intrudes_turned(a, b, &headings))
    }
}

/// Ships whose bow is outside their allowed band (bank clearance).
pub fn count_clearance_violations(ships: &[Ship]) -> u64 {
    ships
        .iter()
        .filter(|s| s.y_m < s.y_min_m || s.y_m > s.y_max_m)
        .count() as u64
}

/// How far outside its band a bow may lie by the rounding of the band's
/// arithmetic (`w(0)/2 − (w/2 − c)` is not `c` to the bit), m.
pub const BAND_ROUNDING_M: f64 = 1e-7;

/// Ships whose bow is outside its band where it is now, on a fairway that
/// narrows or bends: the band of the bow's own place.
pub fn count_band_violations(ships: &[Ship], waterway: &Waterway) -> u64 {
    ships
        .iter()
        .filter(|s| {
            let (lo, hi) = waterway.band_y_m(s.x_m, s.x_m, s.bank_clearance_m);
            s.y_m < lo - BAND_ROUNDING_M || s.y_m > hi + BAND_ROUNDING_M
        })
        .count() as u64
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ship_at(id: u64, x_m: f64, y_m: f64, r_m: f64, s_m: f64) -> Ship {
        Ship {
            y_m,
            r_m,
            s_m,
            ..Ship::for_tests(id, x_m, 0.0)
        }
    }

    fn counted(ships: &[Ship], dynamics: Dynamics) -> u64 {
        let mut grid = Grid::new(2000.0, 400.0, 200.0, 100.0);
        grid.rebuild(ships);
        count_intrusions(&grid, ships, dynamics)
    }

    #[test]
    fn level_bows_intrude_both_ways_a_bow_behind_into_each() {
        // Areas 50 m long and 20 m across. A and B level, 10 m apart: each
        // bow is in the other's area, (0/50)² + (10/20)² = 0.25 < 1. C 40 m
        // behind: in A's, (40/50)² = 0.64, and in B's, 0.64 + 0.25 = 0.89.
        // D 40 m behind and 16 m off A: in A's (0.64 + 0.64 = 1.28) no, in
        // B's (0.64 + 0.09 = 0.73) yes. C and D are level and 16 m apart:
        // each in the other's, (16/20)² = 0.64. A and B, ahead, are in
        // neither of theirs: 2 + 2 + 1 + 2 = 7.
        let mut ships = [
            ship_at(0, 100.0, 200.0, 50.0, 20.0),
            ship_at(1, 100.0, 210.0, 50.0, 20.0),
            ship_at(2, 60.0, 200.0, 50.0, 20.0),
            ship_at(3, 60.0, 216.0, 50.0, 20.0),
            ship_at(4, 1900.0, 50.0, 50.0, 20.0),
        ];
        assert_eq!(counted(&ships, Dynamics::Kinematic), 7);
        // A heading on a ship far from the others: the Nomoto audit turns
        // every area, and counts the same.
        ships[4].steering.heading_rad = 0.1;
        assert_eq!(counted(&ships, Dynamics::Nomoto), 7);
    }

    #[test]
    fn intrusions_are_counted_as_a_scan_of_every_pair() {
        // A dense tangle on a coarse raster, so that many bows are level
        // and many lie in other areas, with areas of three sizes.
        let ships: Vec<Ship> = (0..400)
            .map(|k| {
                let (x_m, y_m) = ((k * 37 % 80) as f64 * 25.0, (k * 53 % 40) as f64 * 10.0);
                let (r_m, s_m) = [(200.0, 100.0), (120.0, 60.0), (60.0, 25.0)][k as usize % 3];
                ship_at(k, x_m, y_m, r_m, s_m)
            })
            .collect();
        let mut scan = 0;
        let mut level = 0;
        for (i, a) in ships.iter().enumerate() {
            for (j, b) in ships.iter().enumerate() {
                if i != j && b.area().contains(a.x_m, a.y_m) {
                    scan += 1;
                    level += u64::from(a.x_m == b.x_m);
                }
            }
        }
        assert!(scan > 1000 && level > 100, "{scan} {level}");
        assert_eq!(counted(&ships, Dynamics::Kinematic), scan);
    }
}
