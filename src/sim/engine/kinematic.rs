//! The kinematic dynamics (`docs/simulator.md` §3): longitudinal motion and
//! lateral shifts.
//!
//! Ships are updated front to back. Each advances by the largest distance up
//! to `V0·dt` that keeps its bow out of the areas of the ships at or ahead of
//! it, which have already moved this step: a closed form
//! ([`PlacedArea::max_follower_bow_x_m`]), so no iteration is needed. A ship
//! held below `V0` may shift across by at most `v_lat·dt`, to a position where
//! it can go faster and where its own area covers no follower's bow.

use super::grid::{Grid, GridItem};
use super::motion::{HELD_TOLERANCE, MotionParams};
use super::plane;
use crate::blocking::rule::PlacedArea;
use crate::fleet::ship::Ship;
use crate::geometry::waterway::Waterway;

/// How far ahead of the place where its band runs out a ship starts to
/// merge, beyond the stretch it needs to shift across: in the fleet's
/// largest `r`, so that ships behind have room to keep out of its area at
/// the merge `y` once it is merging.
pub const MERGE_LEAD_IN_R: f64 = 2.0;

/// Ship `idx`'s move this step: on a fairway that narrows or bends, its
/// band and merge `y` first brought up to where it is; then the move
/// chosen ([`choose_move`]), and near an arc, where the plane differs from
/// the engine's coordinates, checked in the plane ([`plane::back_off`]).
pub fn next_move(ships: &mut [Ship], grid: &Grid, p: &MotionParams, idx: usize) -> Move {
    if let Some(path) = &p.path {
        update_band(&mut ships[idx], path, p);
    }
    let chosen = choose_move(ships, grid, p, idx);
    let x_m = ships[idx].x_m;
    let reach_m = p.max_r_m * p.reach_factor + 2.0 * p.max_step_m();
    match p
        .path
        .as_deref()
        .filter(|w| w.centreline().bends_within(x_m - reach_m, x_m + reach_m))
    {
        Some(path) => plane::back_off(ships, grid, p, path, idx, chosen),
        None => chosen,
    }
}

/// The band `ship` may take across, over its hull and its bow's place
/// now, and, with lateral moves, the merge `y` it steers for where its
/// band runs out ahead ([`Waterway::lookahead`]).
fn update_band(ship: &mut Ship, path: &Waterway, p: &MotionParams) {
    let (lo, hi) = path.band_y_m(ship.x_m - ship.loa_m, ship.x_m, ship.bank_clearance_m);
    // A band that holds no y, or no longer the ship's own (it cannot be
    // left by the bow), pins it laterally.
    let (mut lo, mut hi) = (lo.min(ship.y_m), hi.max(ship.y_m));
    ship.merge_y_m = None;
    if p.lateral_speed_mps > 0.0 {
        let ahead = path.lookahead(
            ship.x_m,
            ship.y_m,
            ship.bank_clearance_m,
            ship.desired_speed_mps,
            p.lateral_speed_mps,
            MERGE_LEAD_IN_R * p.max_r_m,
            ship.s_m,
        );
        ship.merge_y_m = ahead.merge_y_m;
        lo = lo.max(ahead.keep_y_m.0);
        hi = hi.min(ahead.keep_y_m.1);
    }
    ship.y_min_m = lo;
    ship.y_max_m = hi;
}

/// Largest bow position for ship `idx` at lateral position `y_m`, given every
/// other ship whose bow is at or ahead of its own (current positions).
/// A merging ship also keeps behind what it would meet at its merge `y`,
/// and on a fairway that narrows or bends no bow leaves its band.
///
/// Ships too far ahead to bind any step are left out: a ship beyond the
/// query's far end (`Query::x1_m`) bounds the bow more than two of the
/// fleet's largest steps ahead of it, which changes no move (every caller
/// caps the advance at the ship's desired step), and whether the grid
/// visited it would depend only on where the cells' boundaries fell.
pub fn forward_bound_m(ships: &[Ship], grid: &Grid, p: &MotionParams, idx: usize, y_m: f64) -> f64 {
    let mut bound = bound_at(ships, grid, p, idx, y_m, false);
    if let Some(path) = &p.path {
        let me = &ships[idx];
        if let Some(merge_y_m) = me.merge_y_m {
            // Behind the ships ahead in the order at the merge y; those
            // behind it keep out of its way instead.
            bound = lower(bound, bound_at(ships, grid, p, idx, merge_y_m, true));
        }
        // Where the bow would leave its band: a narrowing, or the inner
        // side of a bend.
        let reach_m = me.desired_speed_mps * p.dt_s;
        bound = bound.min(path.bank_bound_m(me.x_m, y_m, me.bank_clearance_m, reach_m));
    }
    bound
}

/// The bound at `y_m` from the areas of the ships ahead (with
/// `earlier_only`, of the ships earlier in the front-to-back order), and
/// from the areas merging ships earlier in the order will sweep on their
/// way to their merge `y`: a follower keeps out of all of them, so a
/// merging ship can always shift across once it is clear of the ships
/// ahead at its merge `y`; never the other way round, so that two ships
/// level with each other do not hold each other up.
fn bound_at(
    ships: &[Ship],
    grid: &Grid,
    p: &MotionParams,
    idx: usize,
    y_m: f64,
    earlier_only: bool,
) -> f64 {
    let me = &ships[idx];
    let q = Query::of(p, me, y_m);
    let mut bound = f64::INFINITY;
    grid.for_each_near(q.x0_m, q.x1_m, q.y0_m, q.y1_m, |other| {
        let counts = if earlier_only {
            (other.index as usize) < idx
        } else {
            is_ahead(other, me.x_m, idx as u32)
        };
        if !counts || other.x_m > q.x1_m {
            return;
        }
        let mut b = other.area().max_follower_bow_x_m(y_m, me.s_m);
        if p.path.is_some()
            && (other.index as usize) < idx
            && let Some(merge_y_m) = ships[other.index as usize].merge_y_m
        {
            // Its area anywhere on the way across to its merge y: the
            // nearest such area to this y binds.
            let (lo, hi) = (other.y_m.min(merge_y_m), other.y_m.max(merge_y_m));
            let swept = PlacedArea {
                y_m: y_m.clamp(lo, hi),
                ..other.area()
            };
            b = b.min(swept.max_follower_bow_x_m(y_m, me.s_m));
        }
        bound = lower(bound, b);
    });
    bound
}

/// The rectangle of the grid that holds every ship that can bound a
/// follower at `y`, m.
struct Query {
    x0_m: f64,
    x1_m: f64,
    y0_m: f64,
    y1_m: f64,
}

impl Query {
    fn of(p: &MotionParams, me: &Ship, y_m: f64) -> Query {
        let mut reach_y_m = me.s_m.max(p.max_s_m) * p.reach_factor + p.lateral_step_m();
        if let Some(path) = &p.path {
            // A merging ship's swept area reaches as far across as its merge.
            reach_y_m += path.width().max_m();
        }
        // The grid holds positions from the start of the step; ships ahead
        // have since moved forward by at most one step.
        Query {
            x0_m: me.x_m - p.max_step_m(),
            x1_m: me.x_m + p.max_r_m * p.reach_factor + 2.0 * p.max_step_m(),
            y0_m: y_m - reach_y_m,
            y1_m: y_m + reach_y_m,
        }
    }
}

/// Whether `other` counts as ahead of the follower with bow `me_x_m` and
/// index `me_index`: at or ahead of its bow, and not the follower itself.
fn is_ahead(other: &GridItem, me_x_m: f64, me_index: u32) -> bool {
    other.x_m >= me_x_m && other.index != me_index
}

/// The smaller of two bounds, the first when they are equal.
fn lower(bound_m: f64, b_m: f64) -> f64 {
    if b_m < bound_m { b_m } else { bound_m }
}

/// Whether ship `idx`, moved to `(x_m, y_m)`, keeps every ship behind it
/// out of its own area (the rule "both ways").
pub fn followers_clear(
    ships: &[Ship],
    grid: &Grid,
    p: &MotionParams,
    idx: usize,
    x_m: f64,
    y_m: f64,
) -> bool {
    let me = &ships[idx];
    let area = PlacedArea {
        x_m,
        y_m,
        r_m: me.r_m,
        s_m: me.s_m,
    };
    let mut clear = true;
    grid.for_each_near(
        x_m - me.r_m - p.max_step_m(),
        x_m + p.max_step_m(),
        y_m - me.s_m,
        y_m + me.s_m,
        |other| {
            if other.x_m < me.x_m && area.contains(other.x_m, other.y_m) {
                clear = false;
            }
        },
    );
    clear
}

/// The move chosen for one ship this step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Move {
    /// Forward advance, m (≥ 0).
    pub advance_m: f64,
    /// New lateral position, m.
    pub y_m: f64,
}

impl Move {
    /// Makes the move: `ship` at its new place, at the speed that took it
    /// there over a step of `dt_s`.
    pub fn apply(self, ship: &mut Ship, dt_s: f64) {
        ship.x_m += self.advance_m;
        ship.y_m = self.y_m;
        ship.speed_mps = self.advance_m / dt_s;
    }
}

/// Chooses ship `idx`'s move: straight ahead as far as allowed, or, when
/// held below `V0` and lateral moves are on, the better of a shift to either
/// side (ties to the lower `y`). A merging ship shifts towards its merge `y`
/// first, whenever the rule allows.
pub fn choose_move(ships: &[Ship], grid: &Grid, p: &MotionParams, idx: usize) -> Move {
    let me = &ships[idx];
    let desired_m = me.desired_speed_mps * p.dt_s;
    if let Some(m) = merge_move(ships, grid, p, idx) {
        return m;
    }
    let straight_m = (forward_bound_m(ships, grid, p, idx, me.y_m) - me.x_m).clamp(0.0, desired_m);
    let best = Move {
        advance_m: straight_m,
        y_m: me.y_m,
    };
    // "Held" means held by more than rounding: a ship sailing exactly on the
    // edge of the area ahead at the same speed must not start to wander.
    let slack_m = HELD_TOLERANCE * desired_m;
    if straight_m >= desired_m - slack_m || p.lateral_speed_mps <= 0.0 {
        return best;
    }
    shifted_move(ships, grid, p, idx, best, slack_m)
}

/// The better of `best` (straight ahead, held) and a shift to either side.
fn shifted_move(
    ships: &[Ship],
    grid: &Grid,
    p: &MotionParams,
    idx: usize,
    mut best: Move,
    slack_m: f64,
) -> Move {
    let me = &ships[idx];
    let desired_m = me.desired_speed_mps * p.dt_s;
    for side in [-1.0, 1.0] {
        let y_m = me.clamp_y_m(me.y_m + side * p.lateral_step_m());
        if y_m == me.y_m {
            continue;
        }
        let bound_m = forward_bound_m(ships, grid, p, idx, y_m);
        if bound_m < me.x_m {
            continue;
        }
        let advance_m = (bound_m - me.x_m).min(desired_m);
        if advance_m > best.advance_m + slack_m
            && followers_clear(ships, grid, p, idx, me.x_m + advance_m, y_m)
        {
            best = Move { advance_m, y_m };
        }
    }
    best
}

/// A merging ship's step towards its merge `y`, if the rule allows one:
/// it shifts across whenever it can, held or not, as far as the step takes
/// it without passing the merge `y`.
fn merge_move(ships: &[Ship], grid: &Grid, p: &MotionParams, idx: usize) -> Option<Move> {
    let me = &ships[idx];
    let merge_y_m = me.merge_y_m?;
    if p.lateral_speed_mps <= 0.0 {
        return None;
    }
    let step_m = p.lateral_step_m();
    let y_m = me.clamp_y_m(if merge_y_m > me.y_m {
        (me.y_m + step_m).min(merge_y_m)
    } else {
        (me.y_m - step_m).max(merge_y_m)
    });
    if y_m == me.y_m {
        return None;
    }
    let bound_m = forward_bound_m(ships, grid, p, idx, y_m);
    if bound_m < me.x_m {
        return None;
    }
    let advance_m = (bound_m - me.x_m).min(me.desired_speed_mps * p.dt_s);
    followers_clear(ships, grid, p, idx, me.x_m + advance_m, y_m).then_some(Move { advance_m, y_m })
}

#[cfg(test)]
mod tests {
    use super::super::motion::test_support::{grid, params, ship};
    use super::*;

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
}
