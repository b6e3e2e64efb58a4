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
/// ships in neighbouring cells ([`Grid::for_each_neighbour_pair`]) is
/// tested once. Areas turn with the ships' headings when any ship has one
/// (the Nomoto dynamics); kinematic ships never turn, and their headings
/// are not read.
pub fn count_intrusions(grid: &Grid, ships: &[Ship], dynamics: Dynamics) -> u64 {
    let mut count = 0;
    if dynamics == Dynamics::Kinematic || ships.iter().all(|s| s.steering.heading_rad == 0.0) {
        grid.for_each_neighbour_pair(|a, b| count += pair_intrudes(a, b));
    } else {
        let headings: Vec<Heading> = ships.iter().map(Ship::heading).collect();
        grid.for_each_neighbour_pair(|a, b| count += pair_intrudes_turned(a, b, &headings));
    }
    count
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
