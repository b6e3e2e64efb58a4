//! Moves under the Nomoto dynamics (`docs/simulator.md` §3 "Dynamics"):
//! speeds that keep an escape open ahead (Gipps' safe speed against every
//! swept area) and behind, and rudder orders through the K–T response.

use super::escape::{Reach, Sweep, Turn, bow_step_m, swept_edge_m};
use super::grid::Grid;
use super::kinematic::{HELD_TOLERANCE, MotionParams, choose_move, forward_bound_m};
use super::plane;
use crate::blocking::rule::turn_spread_m;
use crate::fleet::ship::{Ship, Steering};
use crate::model::manoeuvring::safe_speed::Pursuit;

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
    if !p.holds.is_empty() || !p.crossing_areas.is_empty() {
        safe = safe.min(held_speed_mps(me, p, mine));
    }
    (!past).then_some(safe)
}

/// The largest speed `me`, anywhere in `mine`, may hold over this step and
/// still stop, braking from the next, behind the lines it is held at and
/// the crossing ferries' areas (edges that stand still along the fairway).
/// A line it can no longer stop for does not hold it: it sails on past it
/// (as through an amber light), and the line's controller sees it there.
#[cold]
#[inline(never)]
fn held_speed_mps(me: &Ship, p: &MotionParams, mine: &Reach) -> f64 {
    let stop_behind = |edge_m: f64| {
        let q = Pursuit {
            gap_m: edge_m - me.x_m,
            leader_speed_mps: 0.0,
            leader_decel_mps2: me.steering.decel_mps2,
            decel_mps2: me.steering.decel_mps2,
            dt_s: p.dt_s,
        };
        let slowest = (me.speed_mps - me.steering.decel_mps2 * p.dt_s).max(0.0);
        let u = q.no_overrun_mps();
        // Too near to stop for: not held by it.
        if q.gap_m < 0.0 || u < slowest {
            f64::INFINITY
        } else {
            u
        }
    };
    let mut safe = f64::INFINITY;
    for h in &p.holds {
        if me.x_m <= h.line_m && me.lpp_m >= h.min_lpp_m {
            safe = safe.min(stop_behind(h.line_m));
        }
    }
    for a in &p.crossing_areas {
        let edge_m = [mine.lo_m, me.y_m, mine.hi_m]
            .map(|y_m| a.max_bow_x_m(me.x_m, y_m, me.s_m))
            .into_iter()
            .fold(f64::INFINITY, f64::min);
        if edge_m.is_finite() {
            safe = safe.min(stop_behind(edge_m));
        }
    }
    safe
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

/// A steered move, with what the check in the plane made of it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Checked {
    /// The move made.
    pub chosen: SteeredMove,
    /// Whether the check in the plane cut the planned move back.
    pub cut_back: bool,
    /// Whether it stopped the ship harder than it can brake.
    pub hard_stop: bool,
}

/// Ship `idx`'s move this step under the Nomoto dynamics: [`steered_move`],
/// and, on a fairway that bends, checked in the plane
/// ([`plane::steered_back_off`]) at every move: near an arc the curvilinear
/// plan is not the rule, and a ship cut back there stops harder than the
/// ships behind planned on, which may cut them back in turn, on a straight
/// leg too.
pub fn next_move(
    ships: &[Ship],
    grid: &Grid,
    p: &MotionParams,
    idx: usize,
    around: &Around,
) -> Checked {
    let planned = steered_move(ships, grid, p, idx, around);
    match p.path.as_deref().filter(|w| w.has_bends()) {
        Some(path) => {
            let (chosen, hard_stop) = plane::steered_back_off(ships, grid, p, path, idx, planned);
            Checked {
                chosen,
                cut_back: chosen != planned,
                hard_stop,
            }
        }
        None => Checked {
            chosen: planned,
            cut_back: false,
            hard_stop: false,
        },
    }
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
mod tests;
