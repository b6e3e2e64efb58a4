//! Longitudinal motion and lateral shifts (`docs/simulator.md` §3, kinematic).
//!
//! Ships are updated front to back. Each advances by the largest distance up
//! to `V0·dt` that keeps its bow out of the areas of the ships at or ahead of
//! it, which have already moved this step: a closed form
//! ([`PlacedArea::max_follower_bow_x_m`]), so no iteration is needed. A ship
//! held below `V0` may shift across by at most `v_lat·dt`, to a position where
//! it can go faster and where its own area covers no follower's bow.

use std::sync::Arc;

use super::grid::{Grid, GridItem};
use crate::blocking::rule::{CrosswiseArea, PlacedArea};
use crate::fleet::ship::Ship;
use crate::geometry::waterway::Waterway;

/// Fraction of a step by which a ship must be held, and a lateral shift
/// must gain, before it shifts across.
pub const HELD_TOLERANCE: f64 = 1e-6;

/// Reach of the neighbour queries, fixed for a run.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionParams {
    /// Time step, s.
    pub dt_s: f64,
    /// Largest lateral speed, m/s (0: no lateral moves).
    pub lateral_speed_mps: f64,
    /// Largest `r` in the fleet, m.
    pub max_r_m: f64,
    /// Largest `s` in the fleet, m.
    pub max_s_m: f64,
    /// Largest desired speed in the fleet, m/s.
    pub max_speed_mps: f64,
    /// The waterway, when it narrows or bends (`None`: a straight fairway
    /// of one width, where nothing varies along it).
    pub path: Option<Arc<Waterway>>,
    /// How much further than in the plane a neighbour may lie in chainage
    /// and offset: 1 on straight fairways, `R / (R − W/2)` (and a little)
    /// in a bend of radius `R`, where the inner side is shorter.
    pub reach_factor: f64,
    /// The lines ships may not pass now: the near ends of one-way sections
    /// the other direction has (empty on most fairways).
    pub holds: Vec<Hold>,
    /// The areas of the ferries crossing now, in this stream's frame
    /// (empty on most fairways).
    pub crossing_areas: Vec<CrosswiseArea>,
}

/// A line across the fairway that bows behind it may not pass, for ships
/// of at least a length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hold {
    /// Its chainage, m.
    pub line_m: f64,
    /// Ships shorter than this, m, are not held.
    pub min_lpp_m: f64,
}

impl MotionParams {
    /// The fleet's largest step forward, m.
    pub(super) fn max_step_m(&self) -> f64 {
        self.max_speed_mps * self.dt_s
    }

    /// The largest step across, m.
    pub(super) fn lateral_step_m(&self) -> f64 {
        self.lateral_speed_mps * self.dt_s
    }
}

/// How far ahead of the place where its band runs out a ship starts to
/// merge, beyond the stretch it needs to shift across: in the fleet's
/// largest `r`, so that ships behind have room to keep out of its area at
/// the merge `y` once it is merging.
pub const MERGE_LEAD_IN_R: f64 = 2.0;

/// Ship `idx`'s kinematic move this step (`docs/simulator.md` §3): its band
/// and merge `y` brought up to date where the waterway narrows or bends,
/// then [`choose_move`]. A kinematic ship sails along the track, and so
/// does its area: in a bend too, the rule is the curvilinear one
/// (`docs/simulator.md` §7.2).
#[inline(always)]
pub fn next_move(ships: &mut [Ship], grid: &Grid, p: &MotionParams, idx: usize) -> Move {
    if let Some(path) = &p.path {
        refresh_band(&mut ships[idx], path, p);
    }
    choose_move(ships, grid, p, idx)
}

/// The band `ship` may move in over its hull now, and, with lateral moves
/// on, the merge `y` and the lateral limits the width ahead asks of it.
fn refresh_band(ship: &mut Ship, path: &Waterway, p: &MotionParams) {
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
/// A merging ship also keeps behind what it would meet at its merge `y`.
/// Ships too far ahead to bind any step may be left out: the bound is
/// exact wherever it lies more than the boundary margin short of two of
/// the fleet's largest steps ahead of the bow.
#[inline(always)]
pub fn forward_bound_m(ships: &[Ship], grid: &Grid, p: &MotionParams, idx: usize, y_m: f64) -> f64 {
    let mut bound = bound_at(ships, grid, p, idx, y_m, false);
    if let Some(path) = &p.path {
        let me = &ships[idx];
        if let Some(merge_y_m) = me.merge_y_m {
            // Behind the ships ahead in the order at the merge y; those
            // behind it keep out of its way instead.
            let b = bound_at(ships, grid, p, idx, merge_y_m, true);
            if b < bound {
                bound = b;
            }
        }
        // Where the bow would leave its band: a narrowing, or the inner
        // side of a bend.
        let reach_m = me.desired_speed_mps * p.dt_s;
        bound = bound.min(path.bank_bound_m(me.x_m, y_m, me.bank_clearance_m, reach_m));
    }
    if p.holds.is_empty() && p.crossing_areas.is_empty() {
        bound
    } else {
        held_at(&ships[idx], p, y_m, bound)
    }
}

/// `bound_m` for `me` at `y_m`, no further than the first line of
/// `p.holds` its bow has not passed, nor into a crossing ferry's area. Out
/// of line: most runs hold no ship anywhere.
#[cold]
#[inline(never)]
fn held_at(me: &Ship, p: &MotionParams, y_m: f64, mut bound_m: f64) -> f64 {
    for h in &p.holds {
        if me.x_m <= h.line_m && me.lpp_m >= h.min_lpp_m && h.line_m < bound_m {
            bound_m = h.line_m;
        }
    }
    for a in &p.crossing_areas {
        bound_m = bound_m.min(a.max_bow_x_m(me.x_m, y_m, me.s_m));
    }
    bound_m
}

/// The bound at `y_m` from the areas of the ships ahead, and from the
/// areas merging ships ahead will sweep on their way to their merge `y`:
/// a follower keeps out of all of them, so a merging ship can always shift
/// across once it is clear of the ships ahead at its merge `y`.
///
/// A straight fairway of one width has a query of its own, over the grid's
/// runs of ships; every other query is [`general_bound_at`]
/// (`docs/performance.md`, "The forward bound on a straight fairway").
#[inline(always)]
fn bound_at(
    ships: &[Ship],
    grid: &Grid,
    p: &MotionParams,
    idx: usize,
    y_m: f64,
    earlier_only: bool,
) -> f64 {
    let me = &ships[idx];
    if p.path.is_some() || earlier_only {
        return general_bound_at(ships, grid, p, idx, &Query::of(p, me, y_m, earlier_only));
    }
    // A straight fairway of one width: the ships ahead and their areas.
    // The follower's values by copy: read through a reference, they would
    // be loaded again for each ship.
    let (me_x_m, me_s_m, me_index) = (me.x_m, me.s_m, idx as u32);
    let q = Query::of(p, me, y_m, earlier_only);
    // Ships beyond the rectangle's far end are skipped, before their
    // division and root: their bound, above `x1 − r − margin`, is more than
    // two largest steps ahead of the follower, so it changes no move (every
    // caller caps the advance at the ship's desired step), and which of
    // them a query met depended only on where the cells' boundaries fell.
    let x1_m = q.x1_m;
    let mut least = f64::INFINITY;
    grid.for_each_run_near(q.x0_m, q.x1_m, q.y0_m, q.y1_m, |run| {
        for other in run {
            if is_ahead(other, me_x_m, me_index) && other.x_m <= x1_m {
                least = lower(least, other.area().max_follower_bow_x_m(y_m, me_s_m));
            }
        }
    });
    least
}

/// A query of [`bound_at`]: the follower's `y_m`, whether only the ships
/// earlier in the order count, and the rectangle of the grid that holds
/// every ship that can bound it, m.
struct Query {
    y_m: f64,
    earlier_only: bool,
    x0_m: f64,
    x1_m: f64,
    y0_m: f64,
    y1_m: f64,
}

impl Query {
    #[inline(always)]
    fn of(p: &MotionParams, me: &Ship, y_m: f64, earlier_only: bool) -> Query {
        // The wider of the fleet's largest area and the follower's own (no
        // `s` is NaN, so a comparison is enough).
        let widest_s_m = if me.s_m > p.max_s_m {
            me.s_m
        } else {
            p.max_s_m
        };
        let mut reach_y_m = widest_s_m * p.reach_factor + p.lateral_step_m();
        if let Some(path) = &p.path {
            // A merging ship's swept area reaches as far across as its merge.
            reach_y_m += path.width().max_m();
        }
        // The grid holds positions from the start of the step; ships ahead
        // have since moved forward by at most one step.
        Query {
            y_m,
            earlier_only,
            x0_m: me.x_m - p.max_step_m(),
            x1_m: me.x_m + p.max_r_m * p.reach_factor + 2.0 * p.max_step_m(),
            y0_m: y_m - reach_y_m,
            y1_m: y_m + reach_y_m,
        }
    }
}

/// [`bound_at`] on any waterway, at any time in the step.
#[inline(never)]
fn general_bound_at(ships: &[Ship], grid: &Grid, p: &MotionParams, idx: usize, q: &Query) -> f64 {
    let (me, y_m) = (&ships[idx], q.y_m);
    let mut bound = f64::INFINITY;
    grid.for_each_near(q.x0_m, q.x1_m, q.y0_m, q.y1_m, |other| {
        let counts = if q.earlier_only {
            (other.index as usize) < idx
        } else {
            is_ahead(other, me.x_m, idx as u32)
        };
        if counts {
            let mut b = other.area().max_follower_bow_x_m(y_m, me.s_m);
            // Ships earlier in the front-to-back order (ahead, or level
            // and first) sweep an area on the way to their merge y that
            // the later ones keep out of, once they are near it; never
            // the other way round, so that two ships level with each
            // other do not hold each other up.
            if p.path.is_some()
                && (other.index as usize) < idx
                && let Some(merge_y_m) = ships[other.index as usize].merge_y_m
                && claims_its_way(&ships[other.index as usize], merge_y_m)
            {
                // Its area anywhere on the way across to its merge y:
                // the nearest such area to this y binds.
                let (lo, hi) = (other.y_m.min(merge_y_m), other.y_m.max(merge_y_m));
                let swept = PlacedArea {
                    y_m: y_m.clamp(lo, hi),
                    ..other.area()
                };
                b = b.min(swept.max_follower_bow_x_m(y_m, me.s_m));
            }
            bound = lower(bound, b);
        }
    });
    bound
}

/// How near its merge `y` a merging ship must be, in its own `s`, before
/// the ships behind it keep out of the water it will cross: further out,
/// it shifts across where the ships around it leave it room, behind those
/// nearer the row, which go first (a zipper, `docs/simulator.md` §7.4).
pub const MERGE_CLAIM_IN_S: f64 = 2.0;

/// Whether merging ship `ship` (making for `merge_y_m`) is near enough its
/// merge `y` to claim its way across ([`MERGE_CLAIM_IN_S`]).
#[inline(always)]
fn claims_its_way(ship: &Ship, merge_y_m: f64) -> bool {
    (merge_y_m - ship.y_m).abs() <= MERGE_CLAIM_IN_S * ship.s_m
}

/// Whether `other` counts as ahead of the follower with bow `me_x_m` and
/// index `me_index`: at or ahead of its bow, and not the follower itself.
#[inline(always)]
fn is_ahead(other: &GridItem, me_x_m: f64, me_index: u32) -> bool {
    other.x_m >= me_x_m && other.index != me_index
}

/// The smaller of two bounds, the first when they are equal.
#[inline(always)]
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

/// Chooses ship `idx`'s move: straight ahead as far as allowed, or, when
/// held below `V0` and lateral moves are on, the better of a shift to either
/// side (ties to the lower `y`).
/// Most ships are not held and take the straight move; the shifts and the
/// merge step are calls of their own (`docs/performance.md`, "The move
/// loop").
#[inline(always)]
pub fn choose_move(ships: &[Ship], grid: &Grid, p: &MotionParams, idx: usize) -> Move {
    let me = &ships[idx];
    let desired_m = me.desired_speed_mps * p.dt_s;
    // Only a ship with a merge `y` makes the call.
    if me.merge_y_m.is_some()
        && let Some(m) = merge_move(ships, grid, p, idx)
    {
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
#[inline(never)]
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
#[inline(never)]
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

/// Restores front-to-back order (x descending) after a step. Ships rarely
/// change order, so insertion sort is linear in practice; it is stable, so
/// ties keep their previous order and the run stays deterministic.
pub fn sort_front_to_back(ships: &mut [Ship]) {
    for i in 1..ships.len() {
        let mut j = i;
        while j > 0 && ships[j - 1].x_m < ships[j].x_m {
            ships.swap(j - 1, j);
            j -= 1;
        }
    }
}

#[cfg(test)]
pub(crate) mod tests;
