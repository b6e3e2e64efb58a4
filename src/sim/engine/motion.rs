//! Longitudinal motion and lateral shifts (`docs/simulator.md` §3, kinematic).
//!
//! Ships are updated front to back. Each advances by the largest distance up
//! to `V0·dt` that keeps its bow out of the areas of the ships at or ahead of
//! it, which have already moved this step: a closed form
//! ([`PlacedArea::max_follower_bow_x_m`]), so no iteration is needed. A ship
//! held below `V0` may shift across by at most `v_lat·dt`, to a position where
//! it can go faster and where its own area covers no follower's bow.

use std::sync::Arc;

use super::escape::{Reach, Sweep, Turn, bow_step_m, swept_edge_m};
use super::grid::{Grid, GridItem};
use crate::blocking::rule::{PlacedArea, turn_spread_m};
use crate::fleet::ship::{Ship, Steering};
use crate::geometry::waterway::Waterway;
use crate::model::manoeuvring::safe_speed::Pursuit;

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
}

impl MotionParams {
    fn max_step_m(&self) -> f64 {
        self.max_speed_mps * self.dt_s
    }

    fn lateral_step_m(&self) -> f64 {
        self.lateral_speed_mps * self.dt_s
    }
}

/// Largest bow position for ship `idx` at lateral position `y_m`, given every
/// other ship whose bow is at or ahead of its own (current positions).
/// A merging ship also keeps behind what it would meet at its merge `y`.
/// Ships too far ahead to bind any step may be left out: the bound is
/// exact wherever it lies more than the boundary margin short of two of
/// the fleet's largest steps ahead of the bow.
pub fn forward_bound_m(ships: &[Ship], grid: &Grid, p: &MotionParams, idx: usize, y_m: f64) -> f64 {
    forward_bound_inlined_m(ships, grid, p, idx, y_m)
}

/// [`forward_bound_m`], inlined into the caller: the move choice's first
/// call, made for every ship-update, so that it costs no frame of its own
/// (3.5 % of a step's instructions); the shifts to either side call
/// [`forward_bound_m`].
#[inline(always)]
fn forward_bound_inlined_m(
    ships: &[Ship],
    grid: &Grid,
    p: &MotionParams,
    idx: usize,
    y_m: f64,
) -> f64 {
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
    bound
}

/// The bound at `y_m` from the areas of the ships ahead, and from the
/// areas merging ships ahead will sweep on their way to their merge `y`:
/// a follower keeps out of all of them, so a merging ship can always shift
/// across once it is clear of the ships ahead at its merge `y`.
///
/// The query of a straight fairway is inlined into its caller with the
/// grid's run loop (the calls cost about 9 % of a step's instructions);
/// every other query is [`general_bound_at`], called.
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
                least = lower(
                    least,
                    other.area().max_follower_bow_x_unscreened_m(y_m, me_s_m),
                );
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
        // The wider of the fleet's largest area and the follower's own, by
        // a comparison (`f64::max` also handles NaN, which no `s` is: six
        // instructions for one).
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
            // the later ones keep out of; never the other way round, so
            // that two ships level with each other do not hold each
            // other up.
            if p.path.is_some()
                && (other.index as usize) < idx
                && let Some(merge_y_m) = ships[other.index as usize].merge_y_m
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
///
/// Inlined into the move loop, with the shifts and the merge step called:
/// the loop then keeps its values in registers across the straight query,
/// which a call would make it save and reload (5 % of a step's
/// instructions). The shifts stay out of line: inlined too, the loop is
/// slower (`docs/performance.md`, "Inlining more").
#[inline(always)]
pub fn choose_move(ships: &[Ship], grid: &Grid, p: &MotionParams, idx: usize) -> Move {
    let me = &ships[idx];
    let desired_m = me.desired_speed_mps * p.dt_s;
    // `merge_move` reads the merge `y` again; tested here too, its call
    // stays off the path of the ships that do not merge (passing the `y`
    // in instead made the step 1 % more instructions).
    if me.merge_y_m.is_some()
        && let Some(m) = merge_move(ships, grid, p, idx)
    {
        return m;
    }
    let straight_m =
        (forward_bound_inlined_m(ships, grid, p, idx, me.y_m) - me.x_m).clamp(0.0, desired_m);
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
/// Called, not inlined: most updates are not held, and their path through
/// [`choose_move`] stays small enough to inline.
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

/// Largest heading the autopilot orders for a lateral move, rad (about 14°).
pub const MAX_ORDERED_HEADING_RAD: f64 = 0.25;

/// A ship's move under the Nomoto dynamics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteeredMove {
    /// Forward advance, m.
    pub advance_m: f64,
    /// New lateral position, m.
    pub y_m: f64,
    /// New speed, m/s.
    pub speed_mps: f64,
    /// New steering state, with the sweep of the escape from it.
    pub steering: Steering,
}

/// How far the ships' escapes reach beyond their areas this step: what the
/// neighbour queries of the Nomoto dynamics add to their ranges.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Around {
    /// Largest distance across that a bow's escape runs from it, plus the
    /// largest spread of a turned area ([`turn_spread_m`]), m.
    pub margin_m: f64,
    /// Largest distance ahead of its bow at which an area edge can limit a
    /// ship's speed ([`stopping_reach_m`]), m.
    pub stop_m: f64,
}

impl Around {
    /// Over `ships` at steps of `dt_s`.
    pub fn of(ships: &[Ship], dt_s: f64) -> Around {
        let mut around = Around::default();
        for ship in ships {
            around.include(ship, dt_s);
        }
        around
    }

    /// Widens the reach to cover `ship`.
    pub fn include(&mut self, ship: &Ship, dt_s: f64) {
        let st = &ship.steering;
        let margin_m = (-st.escape_lo_m).max(st.escape_hi_m)
            + turn_spread_m(ship.r_m, ship.s_m, st.escape_heading_rad);
        self.margin_m = self.margin_m.max(margin_m);
        self.stop_m = self.stop_m.max(stopping_reach_m(ship, dt_s));
    }
}

/// The largest speed ship `idx`, anywhere in `mine` on its escape, may hold
/// over this step such that, braking from the next, it stays behind the
/// swept area edge ([`swept_edge_m`]) of every ship ahead that constrains
/// it, whichever of them brakes as hard as it can ([`Pursuit::no_overrun_mps`]
/// against each; the ships ahead have already moved this step). `None` if
/// its bow is already past such an edge.
pub fn safe_speed_ahead_mps(
    ships: &[Ship],
    grid: &Grid,
    p: &MotionParams,
    idx: usize,
    mine: &Reach,
    around: &Around,
) -> Option<f64> {
    let me = &ships[idx];
    let dt = p.dt_s;
    let stop_m = stopping_reach_m(me, dt);
    let reach_y_m = p.max_s_m.max(me.s_m) * p.reach_factor
        + p.lateral_step_m()
        + p.max_step_m()
        + 2.0 * around.margin_m;
    let mut safe = f64::INFINITY;
    let mut past = false;
    grid.for_each_near(
        me.x_m - p.max_step_m(),
        me.x_m + p.max_r_m * p.reach_factor + 2.0 * p.max_step_m() + stop_m + around.margin_m,
        mine.lo_m - reach_y_m,
        mine.hi_m + reach_y_m,
        |other| {
            if other.x_m >= me.x_m
                && other.index as usize != idx
                && let Some(q) = pursuit(me, mine, &ships[other.index as usize], dt)
            {
                past |= q.gap_m < 0.0;
                safe = safe.min(q.no_overrun_mps());
            }
        },
    );
    (!past).then_some(safe)
}

/// Whether every ship behind `moved` (ship `idx` after its step, not yet
/// moved itself) can still brake behind its swept area: its bow behind the
/// edge and its speed, less a step of braking, no more than
/// [`Pursuit::no_overrun_mps`] allows.
fn followers_can_brake(
    ships: &[Ship],
    grid: &Grid,
    p: &MotionParams,
    idx: usize,
    moved: &Ship,
    around: &Around,
) -> bool {
    let mine = Reach::of(moved);
    let reach_y_m = p.max_s_m.max(moved.s_m) * p.reach_factor
        + p.lateral_step_m()
        + p.max_step_m()
        + 2.0 * around.margin_m;
    let mut clear = true;
    grid.for_each_near(
        moved.x_m - p.max_r_m * p.reach_factor - p.max_step_m() - around.stop_m - around.margin_m,
        moved.x_m + around.margin_m + p.max_step_m(),
        mine.lo_m - reach_y_m,
        mine.hi_m + reach_y_m,
        |other| {
            let j = other.index as usize;
            if j > idx {
                let f = &ships[j];
                if let Some(q) = pursuit(f, &Reach::of(f), moved, p.dt_s) {
                    let slowest = (f.speed_mps - f.steering.decel_mps2 * p.dt_s).max(0.0);
                    clear &= q.gap_m >= 0.0 && slowest <= q.no_overrun_mps();
                }
            }
        },
    );
    clear
}

/// How far ahead of its bow an area edge can limit `ship`'s speed: where
/// it could stop from the fastest speed it can reach this step, holding it
/// over the step. An edge beyond does not limit it.
fn stopping_reach_m(ship: &Ship, dt_s: f64) -> f64 {
    let fastest_mps = ship.speed_mps + ship.steering.decel_mps2 * dt_s;
    fastest_mps * dt_s + fastest_mps * fastest_mps / (2.0 * ship.steering.decel_mps2)
}

/// `me`, anywhere in `mine`, behind `leader`'s swept area edge, both
/// braking at their own rates (the leader's along the fairway: its speed
/// and deceleration times the `cos` of its largest heading); `None` where
/// the leader's area does not limit `me`.
fn pursuit(me: &Ship, mine: &Reach, leader: &Ship, dt_s: f64) -> Option<Pursuit> {
    let theirs = Reach::of(leader);
    let b = swept_edge_m(leader, &theirs, me.s_m, mine);
    b.is_finite().then_some(Pursuit {
        gap_m: b - me.x_m,
        leader_speed_mps: leader.speed_mps * theirs.along,
        leader_decel_mps2: leader.steering.decel_mps2 * theirs.along,
        decel_mps2: me.steering.decel_mps2,
        dt_s,
    })
}

/// The largest speed a ship entering at `entering.x_m, entering.y_m` (at
/// the end of its step, heading 0) may have under the Nomoto dynamics: the
/// least of [`Pursuit::moved_safe_mps`] against every ship in `ships` (front
/// to back, the ships entered this step included) whose swept area limits
/// it and whose edge it could reach before it stops. `None` if its bow
/// would lie past such an edge: it cannot enter this step.
pub fn safe_entry_speed_mps(
    ships: &[Ship],
    entering: &Ship,
    p: &MotionParams,
    around: &Around,
) -> Option<f64> {
    let reach_m = entering.x_m
        + p.max_r_m * p.reach_factor
        + stopping_reach_m(entering, p.dt_s)
        + around.margin_m;
    let mine = Reach::of(entering);
    let mut safe = f64::INFINITY;
    for s in ships.iter().rev().take_while(|s| s.x_m <= reach_m) {
        if s.x_m >= entering.x_m
            && let Some(q) = pursuit(entering, &mine, s, p.dt_s)
        {
            if q.gap_m < 0.0 {
                return None;
            }
            safe = safe.min(q.moved_safe_mps());
        }
    }
    Some(safe)
}

/// How far back from `entering.x_m` a ship placed as in
/// [`safe_entry_speed_mps`] must lie, at the least, for that speed to reach
/// its speed now: the most that any ship in `ships` whose swept area limits
/// it asks ([`Pursuit::moved_safe_gap_m`]), 0 if none. Further back, the
/// same ships limit it, and no others.
pub fn entry_setback_m(ships: &[Ship], entering: &Ship, p: &MotionParams, around: &Around) -> f64 {
    let reach_m = entering.x_m
        + p.max_r_m * p.reach_factor
        + stopping_reach_m(entering, p.dt_s)
        + around.margin_m;
    let mine = Reach::of(entering);
    let mut setback_m: f64 = 0.0;
    for s in ships.iter().rev().take_while(|s| s.x_m <= reach_m) {
        if s.x_m >= entering.x_m
            && let Some(q) = pursuit(entering, &mine, s, p.dt_s)
        {
            setback_m = setback_m.max(q.moved_safe_gap_m(entering.speed_mps) - q.gap_m);
        }
    }
    setback_m
}

/// One way ship `idx` may sail this step under the Nomoto dynamics, and
/// the speed it aims at (before the bounds on its change).
struct Choice {
    target_mps: f64,
    chosen: SteeredMove,
}

/// Ship `idx`'s move this step with its rudder ordered by `next` (the state
/// after [`autopilot_step`], and its mid-step heading): the speed aims at the
/// safe speed ahead over everywhere the bow may be, this step and on its
/// escape after it, at speeds up to `speed_cap_mps`, and changes by at
/// most `a dt`. With `strict`, `None` if that place leaves the band, the
/// safe speed cannot be reached by braking, or a ship behind could no
/// longer brake behind its area; otherwise the move is made regardless.
#[allow(clippy::too_many_arguments)]
fn steer_option(
    ships: &[Ship],
    grid: &Grid,
    p: &MotionParams,
    idx: usize,
    around: &Around,
    turn: &Turn,
    within_rule_mps: f64,
    speed_cap_mps: f64,
    strict: bool,
) -> Option<Choice> {
    let me = &ships[idx];
    let dt = p.dt_s;
    let a = me.steering.decel_mps2;
    let (next, mid_rad) = (turn.next, turn.mid_rad);
    if strict && turn.sweep.is_none() {
        return None;
    }
    let sweep = turn.sweep.unwrap_or(Sweep::NONE);
    let g0_s = dt * mid_rad.sin();
    let lo_m = me.y_m + (speed_cap_mps * (g0_s + sweep.lo_s)).min(0.0);
    let hi_m = me.y_m + (speed_cap_mps * (g0_s + sweep.hi_s)).max(0.0);
    if strict && (lo_m < me.y_min_m || hi_m > me.y_max_m) {
        return None;
    }
    let heading_rad = sweep.heading_rad.max(mid_rad.abs());
    let mine = Reach::new(lo_m, hi_m, me, heading_rad);
    let slowest = (me.speed_mps - a * dt).max(0.0);
    let safe = match safe_speed_ahead_mps(ships, grid, p, idx, &mine, around) {
        Some(u) if !strict || u >= slowest => u,
        None if !strict => 0.0,
        _ => return None,
    };
    let target_mps = safe
        .min(within_rule_mps)
        .min(me.desired_speed_mps)
        .min(speed_cap_mps);
    let speed_mps = target_mps
        .clamp(me.speed_mps - a * dt, me.speed_mps + a * dt)
        .max(0.0);
    // The new speed holds over the step, so the rule's cap on it is a cap on
    // the advance.
    let (advance_m, across_m) = bow_step_m(speed_mps, dt, mid_rad);
    let chosen = SteeredMove {
        advance_m,
        y_m: me.clamp_y_m(me.y_m + across_m),
        speed_mps,
        steering: Steering {
            escape_lo_m: speed_mps * sweep.lo_s,
            escape_hi_m: speed_mps * sweep.hi_s,
            escape_heading_rad: sweep.heading_rad,
            ..next
        },
    };
    if strict {
        let moved = Ship {
            x_m: me.x_m + chosen.advance_m,
            y_m: chosen.y_m,
            speed_mps,
            steering: chosen.steering,
            ..*me
        };
        if !Reach::of(&moved).within(&Reach::of(me))
            && !followers_can_brake(ships, grid, p, idx, &moved, around)
        {
            return None;
        }
    }
    Some(Choice { target_mps, chosen })
}

/// Ship `idx`'s move under the Nomoto dynamics (`docs/simulator.md` §3
/// "Dynamics"). Each step a ship keeps an escape open: braking as hard as
/// it can while the autopilot brings its heading back to 0, it stays
/// behind every swept area ahead whatever those ships do short of braking
/// harder than they can, and the ships behind it can do the same. A held
/// ship that the kinematic rule would shift across steers that way
/// (heading autopilot, the rule's rudder rate, the K–T response) if the
/// escape from where that takes it is open; otherwise, and when not held,
/// it steers for heading 0 at the speed the escape allows, and, if even
/// that would close another ship's escape, no faster than now, which the
/// escape it kept open allows.
pub fn steered_move(
    ships: &[Ship],
    grid: &Grid,
    p: &MotionParams,
    idx: usize,
    around: &Around,
) -> SteeredMove {
    let me = &ships[idx];
    let st = me.steering;
    let dt = p.dt_s;
    let bound_m = forward_bound_m(ships, grid, p, idx, me.y_m);
    // Gipps' safe speed plans for the stop; the rule itself also caps the
    // step at the area edge ahead.
    let within_rule = ((bound_m - me.x_m) / dt).max(0.0);
    let fastest = me.speed_mps + st.decel_mps2 * dt;
    let option = |turn: &Turn, speed_cap_mps, strict| {
        steer_option(
            ships,
            grid,
            p,
            idx,
            around,
            turn,
            within_rule,
            speed_cap_mps,
            strict,
        )
    };
    let straight = Turn::new(&st, 0.0, dt);
    let escape = option(&straight, fastest, true);
    let held = escape
        .as_ref()
        .is_none_or(|o| o.target_mps < me.desired_speed_mps * (1.0 - HELD_TOLERANCE));
    if held && p.lateral_speed_mps > 0.0 {
        // Towards the side the kinematic rule would shift to; none when it
        // would not shift (`signum` of 0 is 1, which would send every held
        // ship to port).
        let shift_m = choose_move(ships, grid, p, idx).y_m - me.y_m;
        if shift_m != 0.0 {
            let sin =
                (p.lateral_speed_mps / me.desired_speed_mps).min(MAX_ORDERED_HEADING_RAD.sin());
            let ordered = shift_m.signum() * sin.asin();
            if let Some(o) = option(&Turn::new(&st, ordered, dt), fastest, true) {
                return o.chosen;
            }
        }
    }
    match escape {
        Some(o) => o.chosen,
        None => {
            option(&straight, me.speed_mps, false)
                .expect("a move that is not strict is always made")
                .chosen
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ship(id: u64, x_m: f64, speed_mps: f64) -> Ship {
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

    fn params(lateral_speed_mps: f64) -> MotionParams {
        MotionParams {
            dt_s: 1.0,
            lateral_speed_mps,
            max_r_m: 200.0,
            max_s_m: 100.0,
            max_speed_mps: 5.0,
            path: None,
            reach_factor: 1.0,
        }
    }

    fn steer(ships: &[Ship], p: &MotionParams, idx: usize) -> SteeredMove {
        steered_move(ships, &grid(ships), p, idx, &Around::of(ships, p.dt_s))
    }

    fn grid(ships: &[Ship]) -> Grid {
        let mut g = Grid::new(2000.0, 200.0, 200.0, 100.0);
        g.rebuild(ships);
        g
    }

    #[test]
    fn a_follower_brakes_to_gipps_speed_behind_a_stopped_ship() {
        // Leader stopped with its bow at 1000 m: its area ends at 800 m on its
        // centre line. The follower's bow at 790 m, 10 m short, at 3 m/s,
        // braking at 0.5 m/s²: Gipps with the 1 s step as reaction time gives
        // u = a (−dt + √(dt² + 2 gap/a)) = 0.5 (√41 − 1) = 2.7016 m/s, within
        // the ±0.5 m/s a step allows, so the ship sails 2.7016 m (less the
        // rule's 1e-6 m margin on the gap).
        let ships = [ship(0, 1000.0, 0.0), ship(1, 790.0, 3.0)];
        let m = steer(&ships, &params(0.0), 1);
        let gipps = 0.5 * (41f64.sqrt() - 1.0);
        assert!((m.speed_mps - gipps).abs() < 1e-6, "{}", m.speed_mps);
        assert!((m.advance_m - m.speed_mps).abs() < 1e-15);
        assert_eq!(m.y_m, 100.0);
        // Faster, it may shed only a dt of deceleration: 4.5 → 4.0 m/s.
        let ships = [ship(0, 1000.0, 0.0), ship(1, 790.0, 4.5)];
        let m = steer(&ships, &params(0.0), 1);
        assert!((m.speed_mps - 4.0).abs() < 1e-12, "{}", m.speed_mps);
    }

    #[test]
    fn a_crash_stop_runs_its_stopping_distance_in_steps() {
        // V0 = 5 m/s, a = 0.5 m/s² (D_stop = V0²/(2a) = 25 m, eq. 13's
        // distance for this ship), dt = 1 s, 22.501 m short of a stopped
        // leader's area edge (800 m): the ship must brake as hard as it can
        // at once, 4.5, 4, …, 0.5 m/s, running 22.5 m = D_stop − V0 dt/2 in
        // steps to a stop. It then creeps up to the edge, never past it.
        let start_m = 800.0 - 22.501;
        let mut ships = [ship(0, 1000.0, 0.0), ship(1, start_m, 5.0)];
        for k in 1..=60 {
            let m = steer(&ships, &params(0.0), 1);
            if k < 10 {
                assert!(
                    (m.speed_mps - (5.0 - 0.5 * k as f64)).abs() < 1e-12,
                    "step {k}"
                );
            }
            ships[1].x_m += m.advance_m;
            ships[1].speed_mps = m.speed_mps;
            assert!(
                ships[1].x_m <= 800.0 - 1e-6,
                "past the edge at step {k}: {}",
                ships[1].x_m
            );
            if k == 9 {
                assert!((ships[1].x_m - start_m - 22.5).abs() < 1e-9);
            }
        }
        assert!(800.0 - ships[1].x_m < 0.01, "{}", ships[1].x_m);
    }

    #[test]
    fn a_free_ship_accelerates_by_its_bounded_rate_only() {
        // Alone at 2 m/s below its desired 5 m/s: +0.5 m/s in one step.
        let ships = [ship(0, 500.0, 2.0)];
        let m = steer(&ships, &params(0.0), 0);
        assert!((m.speed_mps - 2.5).abs() < 1e-12);
        assert_eq!(m.steering.rudder_rad, 0.0);
        assert_eq!(m.steering.heading_rad, 0.0);
    }

    #[test]
    fn a_held_ship_steers_through_the_k_t_response() {
        // Held by a stopped ship 10 m ahead and 99.9 m to port (within
        // s = 100 m, its area's edge 8.94 m behind its bow), with lateral
        // moves allowed: 0.5 m to starboard it is free, so the ship orders
        // a heading of −asin(0.5/5) = −0.1002 rad; the autopilot asks 2 × 0.1002 rad of rudder, more than the
        // gear's 2.3214°/s (0.040517 rad) allows in 1 s, so δ = 0.040517 rad
        // and its mid-step value is 0.020258 rad. Over the step,
        // T ṙ + r = K δ from rest gives r = K δ (1 − e^{−0.1}) = 1.92783e-4
        // rad/s and a heading of K δ (dt − T (1 − e^{−0.1})) = 9.7998e-5 rad.
        // At 1 m/s it can still stop in the 1.06 m to that edge (braking to
        // 0.5 m/s, then 0), so the turn leaves it an escape.
        let mut leader = ship(0, 800.0, 0.0);
        leader.y_m = 199.9;
        let ships = [leader, ship(1, 790.0, 1.0)];
        assert_eq!(
            choose_move(&ships, &grid(&ships), &params(0.5), 1).y_m,
            99.5
        );
        let m = steer(&ships, &params(0.5), 1);
        assert!(m.steering.rudder_rad < 0.0);
        let gear_rad = crate::model::manoeuvring::steering::rule_rate_deg_per_s().to_radians();
        assert!((gear_rad - 0.040_517).abs() < 1e-6, "{gear_rad}");
        assert!((m.steering.rudder_rad.abs() - gear_rad).abs() < 1e-12);
        let mid = 0.5 * gear_rad;
        let decay = (-0.1f64).exp();
        assert!((m.steering.yaw_rate_per_s.abs() - 0.1 * mid * (1.0 - decay)).abs() < 1e-15);
        assert!((m.steering.yaw_rate_per_s.abs() - 1.927_83e-4).abs() < 1e-9);
        assert!((m.steering.heading_rad.abs() - 9.799_8e-5).abs() < 1e-9);
        // The ship turns the way its rudder points.
        assert_eq!(
            m.steering.yaw_rate_per_s.signum(),
            m.steering.rudder_rad.signum()
        );
        assert_eq!(
            m.steering.heading_rad.signum(),
            m.steering.rudder_rad.signum()
        );
    }

    #[test]
    fn a_ship_unable_to_stop_short_brakes_and_does_not_steer() {
        // The state of the test above at 3.5 m/s: braking at 0.5 m/s², the
        // ship needs more than 1.06 m to stop, so no escape stays behind the
        // edge wherever the turn takes it, and it only brakes, rudder
        // amidships (a turn could sweep its area onto others on top).
        let mut leader = ship(0, 800.0, 0.0);
        leader.y_m = 199.9;
        let ships = [leader, ship(1, 790.0, 3.5)];
        let m = steer(&ships, &params(0.5), 1);
        assert_eq!(m.speed_mps, 3.0);
        assert_eq!(m.steering.rudder_rad, 0.0);
        assert_eq!(m.y_m, 100.0);
    }

    #[test]
    fn a_follower_a_cell_across_brakes_behind_a_swept_area() {
        // A stopped ship at y = 94 whose escape may take its bow to y = 99
        // turned by up to 0.05 rad (spread 2 sin(0.025) 200 = 10.0 m). A
        // follower 85 m behind at y = 202, in the grid's next row of cells
        // (rows of 100 m: the query must reach 103 m across from 99 m, past
        // s + a lateral step), is 103 m across from that reach: 93 m less
        // the spread, where the area reaches 200 √(1 − 0.93²) = 73.5 m
        // back, so its bow must stay 83.5 m behind; it is 1.5 m short of
        // that at 5 m/s and cannot stop. Without the sweep (no turn,
        // y = 94 only) it is 108 m across, beyond both s: clear.
        let mut ahead = ship(0, 1000.0, 0.0);
        ahead.y_m = 94.0;
        let mut behind = ship(1, 915.0, 5.0);
        (behind.y_m, behind.y_max_m) = (202.0, 250.0);
        let ships = [ahead, behind];
        let p = params(0.5);
        let g = grid(&ships);
        let around = Around::of(&ships, p.dt_s);
        let mut moved = ships[0];
        moved.steering.escape_hi_m = 5.0;
        moved.steering.escape_heading_rad = 0.05;
        assert!(!followers_can_brake(&ships, &g, &p, 0, &moved, &around));
        assert!(followers_can_brake(&ships, &g, &p, 0, &ships[0], &around));
    }

    #[test]
    fn a_held_ship_with_no_side_keeps_its_rudder_amidships() {
        // Held behind the stopped leader, lateral moves allowed, but pinned
        // to y = 100 by its band: the kinematic rule would not shift it, so
        // no heading is ordered (not a turn to port).
        let mut held = ship(1, 790.0, 3.5);
        (held.y_min_m, held.y_max_m) = (100.0, 100.0);
        let ships = [ship(0, 1000.0, 0.0), held];
        assert_eq!(
            choose_move(&ships, &grid(&ships), &params(0.5), 1).y_m,
            100.0
        );
        let m = steer(&ships, &params(0.5), 1);
        assert!(m.speed_mps < 3.5);
        assert_eq!(m.steering.rudder_rad, 0.0);
        assert_eq!(m.steering.heading_rad, 0.0);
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
    fn a_held_ship_steers_to_the_lower_y_at_half_second_steps() {
        // 1 m short of the area's edge with dt = 0.5 s, so that the
        // kinematic rule itself is held and would shift to the lower y: the
        // rudder goes to starboard (negative) by the gear's 0.040517 rad/s ×
        // 0.5 s; mid-step it is half that. Over the step
        // r = K δ̄ (1 − e^{−0.05}), ψ = K δ̄ (0.5 − 10 (1 − e^{−0.05})), and
        // the bow moves by u dt along the mid-step heading ψ/2. At 1 m/s it
        // can still stop in that metre (0.75, 0.5, 0.25 m/s: 0.75 m).
        let ships = [ship(0, 1000.0, 0.0), ship(1, 799.0, 1.0)];
        let p = MotionParams {
            dt_s: 0.5,
            ..params(0.5)
        };
        let m = steer(&ships, &p, 1);
        let gear_rad = crate::model::manoeuvring::steering::rule_rate_deg_per_s().to_radians();
        assert!(
            (m.steering.rudder_rad + 0.5 * gear_rad).abs() < 1e-15,
            "{}",
            m.steering.rudder_rad
        );
        let mid = -0.25 * gear_rad;
        let decay = 1.0 - (-0.05f64).exp();
        assert!((m.steering.yaw_rate_per_s - 0.1 * mid * decay).abs() < 1e-15);
        let psi = 0.1 * mid * (0.5 - 10.0 * decay);
        assert!((m.steering.heading_rad - psi).abs() < 1e-15);
        let step_m = m.speed_mps * 0.5;
        assert!((m.advance_m - step_m * (0.5 * psi).cos()).abs() < 1e-12);
        assert!((m.y_m - (100.0 + step_m * (0.5 * psi).sin())).abs() < 1e-12);
        assert!(m.y_m < 100.0);
    }

    #[test]
    fn a_free_ship_at_its_desired_speed_does_not_steer() {
        // Alone at its desired 5 m/s, lateral moves allowed: not held, so no
        // heading is ordered and the rudder stays amidships.
        let ships = [ship(0, 500.0, 5.0)];
        let m = steer(&ships, &params(0.5), 0);
        assert_eq!(m.steering.rudder_rad, 0.0);
        assert_eq!(m.steering.heading_rad, 0.0);
        assert_eq!(m.speed_mps, 5.0);
    }

    #[test]
    fn half_second_steps_cap_the_step_and_braking_sheds_a_dt() {
        // The leader at 4 m/s, its area's edge at 800 m; the follower 1 m
        // short at 2 m/s, dt = 0.5 s. Gipps in steps allows
        // 0.5 (−0.5 + √(0.25 + 4 (1 − 1 + 16))) = 3.758 m/s, the rule only
        // (1 m − 1e-6)/0.5 s = 2 m/s, within the ±0.25 m/s a step allows:
        // the step ends on the edge.
        let p = MotionParams {
            dt_s: 0.5,
            ..params(0.0)
        };
        let ships = [ship(0, 1000.0, 4.0), ship(1, 799.0, 2.0)];
        let m = steer(&ships, &p, 1);
        assert!((m.speed_mps - (2.0 - 2e-6)).abs() < 1e-9, "{}", m.speed_mps);
        assert!((m.advance_m - (1.0 - 1e-6)).abs() < 1e-9);
        // Half a metre short of a stopped leader's edge at 4 m/s: it would
        // stop, but sheds only 0.5 m/s² × 0.5 s.
        let ships = [ship(0, 1000.0, 0.0), ship(1, 799.5, 4.0)];
        let m = steer(&ships, &p, 1);
        assert!((m.speed_mps - 3.75).abs() < 1e-12, "{}", m.speed_mps);
        assert!((m.advance_m - 1.875).abs() < 1e-12);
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

    #[test]
    fn the_speed_changes_by_a_dt_of_acceleration_at_any_step() {
        // dt = 0.5 s at 0.5 m/s²: from 2 m/s to 2.25 m/s, not 2.5 or 3.
        let ships = [ship(0, 500.0, 2.0)];
        let p = MotionParams {
            dt_s: 0.5,
            ..params(0.0)
        };
        let m = steer(&ships, &p, 0);
        assert!((m.speed_mps - 2.25).abs() < 1e-12, "{}", m.speed_mps);
        assert!((m.advance_m - 1.125).abs() < 1e-12);
    }
}
