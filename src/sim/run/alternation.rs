//! One-way sections of a two-way fairway (`docs/simulator.md` §7.8): each
//! section's controller gives the directions their turns, holding the
//! other direction's ships at its near end, and the section's flows,
//! greens, clearances and delays measured beside eq. A1 and A2 of
//! `docs/models.md` §6.

use serde::Serialize;

use crate::model::traffic::alternation::{alternating_flow_per_h, webster_delay_s};
use crate::model::units::SECONDS_PER_HOUR;
use crate::scenario::{Controller, DemandModel, Direction, OneWaySection, Scenario};
use crate::sim::engine::kinematic::Hold;
use crate::sim::measure::encounters::StepPath;
use crate::sim::measure::gate::crossing_time_s;
use crate::sim::measure::sections::QUEUED_SPEED_FRACTION;
use crate::sim::measure::stalls::Stall;

/// Which direction a section serves: 0 down, 1 up.
type Side = usize;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Phase {
    /// The side's ships may enter.
    Green(Side),
    /// Nobody may enter until the side's ships have left.
    Clearing(Side),
}

/// One section's controller and what it measured.
#[derive(Debug, Clone)]
pub(super) struct Alternation {
    section: OneWaySection,
    /// The near and far ends of the section in each side's own chainage.
    ends_m: [(f64, f64); 2],
    phase: Phase,
    since_s: f64,
    /// Each green and each clearance that ended: side, start, end, s.
    greens: Vec<(Side, f64, f64)>,
    clearances: Vec<(Side, f64, f64)>,
    /// Each side's bows crossing the far end: time, s, and the delay
    /// against sailing from where the ship was first seen at its desired
    /// speed, s.
    exits: [Vec<(f64, f64)>; 2],
    /// Each side's ships seen: id → (time, chainage) first seen.
    first_seen: [std::collections::HashMap<u64, (f64, f64)>; 2],
    /// Step ends at which ships of both sides were inside at once.
    both_inside_steps: u64,
    /// How long ships may make no progress before they are stalled, s.
    stall_after_s: f64,
    /// When the clearance going on should be over, s: when the slowest
    /// ship in the section at its start would have left it sailing freely.
    clear_by_s: f64,
    /// Clearances that did not end: the ships in the section did not
    /// leave it (a lock, not a turn).
    stalls: Vec<Stall>,
}

impl Alternation {
    pub(super) fn new(section: OneWaySection, length_m: f64, stall_after_s: f64) -> Self {
        Self {
            section,
            ends_m: [
                (section.from_m, section.to_m),
                (length_m - section.to_m, length_m - section.from_m),
            ],
            phase: Phase::Green(0),
            since_s: 0.0,
            greens: Vec::new(),
            clearances: Vec::new(),
            exits: [Vec::new(), Vec::new()],
            first_seen: [Default::default(), Default::default()],
            both_inside_steps: 0,
            stall_after_s,
            clear_by_s: 0.0,
            stalls: Vec::new(),
        }
    }

    /// The ships of side `side` in the section left whole at their desired
    /// speeds by, s from `t_s`.
    fn clear_in_s(&self, side: Side, paths: &[StepPath]) -> f64 {
        let far_m = self.ends_m[side].1;
        paths
            .iter()
            .filter(|p| self.inside(side, p))
            .map(|p| (far_m - p.x1_m + p.loa_m) / p.desired_speed_mps)
            .fold(0.0, f64::max)
    }

    /// The clearances that did not end: in the fairway's chainage, at the
    /// section's far end for the direction that was clearing.
    pub(super) fn stalls(&self) -> &[Stall] {
        &self.stalls
    }

    /// The line side `side` is held at now, if it is.
    pub(super) fn hold(&self, side: Side) -> Option<Hold> {
        (self.phase != Phase::Green(side)).then_some(Hold {
            line_m: self.ends_m[side].0,
            min_lpp_m: self.section.min_lpp_m,
        })
    }

    fn counts(&self, p: &StepPath) -> bool {
        p.lpp_m >= self.section.min_lpp_m
    }

    /// Whether `p`'s hull lies partly in the section, on side `side`.
    fn inside(&self, side: Side, p: &StepPath) -> bool {
        let (near_m, far_m) = self.ends_m[side];
        self.counts(p) && p.x1_m > near_m && p.x1_m - p.loa_m < far_m
    }

    /// Side `side`'s ships that want the section: before its near end by
    /// at most the section's length (those that would reach it sooner than
    /// the other side's ships could be let through and cleared), or further
    /// back and queued (slower than half their desired speed).
    fn queue(&self, side: Side, paths: &[StepPath]) -> usize {
        let (near_m, far_m) = self.ends_m[side];
        let detect_m = near_m - (far_m - near_m);
        paths
            .iter()
            .filter(|p| {
                self.counts(p)
                    && p.x1_m <= near_m
                    && (p.x1_m >= detect_m
                        || p.speed_mps < QUEUED_SPEED_FRACTION * p.desired_speed_mps)
            })
            .count()
    }

    /// After the step from `t0_s` (`dt_s` long) that moved both sides'
    /// ships along `paths` (each in its own frame): the exits and delays
    /// measured, then the phase brought up to date at the step's end.
    pub(super) fn observe(&mut self, (t0_s, dt_s): (f64, f64), paths: [&[StepPath]; 2]) {
        let t1_s = t0_s + dt_s;
        for (side, side_paths) in paths.iter().enumerate() {
            let far_m = self.ends_m[side].1;
            for p in side_paths.iter() {
                let (seen_s, seen_m) = *self.first_seen[side].entry(p.id).or_insert((t0_s, p.x0_m));
                if let Some(t_s) = crossing_time_s(p.x0_m, p.x1_m, far_m, t0_s, dt_s) {
                    let free_s = (far_m - seen_m) / p.desired_speed_mps;
                    self.exits[side].push((t_s, (t_s - seen_s - free_s).max(0.0)));
                    self.first_seen[side].remove(&p.id);
                }
            }
        }
        let inside = [0, 1].map(|side| paths[side].iter().any(|p| self.inside(side, p)));
        self.both_inside_steps += u64::from(inside[0] && inside[1]);
        let elapsed_s = t1_s - self.since_s;
        let next = match self.phase {
            Phase::Green(side) => {
                let other = 1 - side;
                let turn = match self.section.controller {
                    Controller::Fixed { green_s } => elapsed_s >= green_s,
                    Controller::Demand {
                        min_green_s,
                        max_green_s,
                    } => {
                        let (own, theirs) = (
                            self.queue(side, paths[side]),
                            self.queue(other, paths[other]),
                        );
                        // Its own queue served, or the most green
                        // given: the turn goes over if ships wait there.
                        theirs > 0
                            && elapsed_s >= min_green_s
                            && (own == 0 || elapsed_s >= max_green_s)
                    }
                };
                turn.then(|| {
                    self.greens.push((side, self.since_s, t1_s));
                    self.clear_by_s = t1_s + self.clear_in_s(side, paths[side]);
                    Phase::Clearing(side)
                })
            }
            Phase::Clearing(side) => {
                if inside[side] && t1_s - self.clear_by_s > self.stall_after_s {
                    self.stalled(side, paths[side], t1_s);
                }
                (!inside[side]).then(|| {
                    self.clearances.push((side, self.since_s, t1_s));
                    Phase::Green(1 - side)
                })
            }
        };
        if let Some(phase) = next {
            self.phase = phase;
            self.since_s = t1_s;
        }
    }

    /// A clearance of side `side` at `t_s` that has lasted a stall's time
    /// longer than its ships needed: the stall it is, begun when they
    /// should have left, extended while it lasts.
    fn stalled(&mut self, side: Side, paths: &[StepPath], t_s: f64) {
        let ships = paths.iter().filter(|p| self.inside(side, p)).count() as u64;
        let chainage_m = if side == 0 {
            self.section.to_m
        } else {
            self.section.from_m
        };
        let direction = ["down", "up"][side];
        match self.stalls.last_mut() {
            Some(s) if s.direction == direction && s.from_s == self.clear_by_s => {
                s.to_s = t_s;
                s.ships = s.ships.max(ships);
            }
            _ => self.stalls.push(Stall {
                direction,
                chainage_m,
                from_s: self.clear_by_s,
                to_s: t_s,
                ships,
            }),
        }
    }

    /// Side `side`'s flow out of the section over the whole cycles in
    /// `window_s`, per hour: its exits between the first and the last end
    /// of its clearances there (every ship of a green has left by the end
    /// of the clearance after it), so that a window that cuts a green in
    /// two does not count a part of it. Over the whole window when fewer
    /// than two clearances end in it.
    fn flow_per_h(&self, side: Side, window_s: (f64, f64)) -> (f64, u64) {
        let ends: Vec<f64> = self
            .clearances
            .iter()
            .filter(|c| c.0 == side && (window_s.0..=window_s.1).contains(&c.2))
            .map(|c| c.2)
            .collect();
        let (from_s, to_s) = match (ends.first(), ends.last()) {
            (Some(&a), Some(&b)) if b > a => (a, b),
            _ => window_s,
        };
        let n = self.exits[side]
            .iter()
            .filter(|e| e.0 > from_s && e.0 <= to_s)
            .count();
        (
            n as f64 * SECONDS_PER_HOUR / (to_s - from_s),
            ends.len().saturating_sub(1) as u64,
        )
    }

    /// Every green and clearance of section number `section` in time
    /// order, the one going on at `end_s` included.
    pub(super) fn turns(&self, section: usize, end_s: f64) -> Vec<Turn> {
        let direction = |side: Side| [Direction::Down, Direction::Up][side];
        let mut turns: Vec<Turn> = self
            .greens
            .iter()
            .map(|&(side, from_s, to_s)| (Some(direction(side)), from_s, to_s))
            .chain(
                self.clearances
                    .iter()
                    .map(|&(_, from_s, to_s)| (None, from_s, to_s)),
            )
            .chain(std::iter::once(match self.phase {
                Phase::Green(side) => (Some(direction(side)), self.since_s, end_s),
                Phase::Clearing(_) => (None, self.since_s, end_s),
            }))
            .map(|(green, from_s, to_s)| Turn {
                section,
                green,
                from_s,
                to_s,
            })
            .collect();
        turns.sort_by(|a, b| a.from_s.total_cmp(&b.from_s));
        turns
    }

    /// The section's summary over `scenario`'s window, beside eq. A1 with
    /// each direction's saturated one-way flow `saturated_per_h`
    /// (ships/h, down and up).
    pub(super) fn summary(&self, scenario: &Scenario, saturated_per_h: [f64; 2]) -> OneWaySummary {
        let spec = scenario.measure;
        let window = spec.window_start_s..=spec.window_end_s;
        let mean_of = |spans: &[(Side, f64, f64)], side: Side| {
            let d: Vec<f64> = spans
                .iter()
                .filter(|s| s.0 == side)
                .map(|s| s.2 - s.1)
                .collect();
            (!d.is_empty()).then(|| d.iter().sum::<f64>() / d.len() as f64)
        };
        let greens = [0, 1].map(|side| match self.section.controller {
            Controller::Fixed { green_s } => Some(green_s),
            Controller::Demand { .. } => mean_of(&self.greens, side),
        });
        let clearances = [0, 1].map(|side| mean_of(&self.clearances, side));
        let measured =
            [0, 1].map(|side| self.flow_per_h(side, (spec.window_start_s, spec.window_end_s)));
        let flows = measured.map(|m| m.0);
        let cycles = measured.map(|m| m.1);
        let delays: Vec<f64> = self
            .exits
            .iter()
            .flatten()
            .filter(|e| window.contains(&e.0))
            .map(|e| e.1)
            .collect();
        let cycle = match (greens, clearances) {
            ([Some(g0), Some(g1)], [Some(c0), Some(c1)]) => Some(((g0, g1), (c0, c1))),
            _ => None,
        };
        let theory = [0, 1].map(|side| {
            cycle.map(|(g, c)| {
                let own = if side == 0 { g.0 } else { g.1 };
                alternating_flow_per_h(saturated_per_h[side], own, g, c)
            })
        });
        // Webster's delay for each direction's Poisson arrivals, on the
        // cycle measured, with the saturated flow as the saturation flow.
        let webster = match (&scenario.demand, cycle) {
            (DemandModel::Poisson { ships_per_h }, Some((g, c))) => {
                let cycle_s = g.0 + g.1 + c.0 + c.1;
                let rates = [*ships_per_h, ships_per_h * scenario.traffic.up_demand_ratio];
                let d: Option<Vec<f64>> = (0..2)
                    .map(|side| {
                        webster_delay_s(
                            cycle_s,
                            if side == 0 { g.0 } else { g.1 },
                            rates[side] / SECONDS_PER_HOUR,
                            saturated_per_h[side] / SECONDS_PER_HOUR,
                        )
                        .map(|d| d * rates[side])
                    })
                    .collect();
                d.map(|d| (d[0] + d[1]) / (rates[0] + rates[1]))
            }
            _ => None,
        };
        OneWaySummary {
            from_m: self.section.from_m,
            to_m: self.section.to_m,
            controller: self.section.controller,
            min_lpp_m: self.section.min_lpp_m,
            green_s: greens,
            clearance_s: clearances,
            flow_down_ships_per_h: flows[0],
            flow_up_ships_per_h: flows[1],
            theory_ships_per_h: theory,
            wait_mean_s: (!delays.is_empty())
                .then(|| delays.iter().sum::<f64>() / delays.len() as f64),
            theory_wait_webster_s: webster,
            both_inside_steps: self.both_inside_steps,
            cycles,
        }
    }
}

/// Who had a one-way section from when to when: a green of a direction,
/// or a clearance (for the replay).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Turn {
    /// The section, by its index in `traffic.one_way`.
    pub section: usize,
    /// `Some(direction)` for its green, `None` while it clears.
    pub green: Option<Direction>,
    /// From, s.
    pub from_s: f64,
    /// To, s.
    pub to_s: f64,
}

/// A one-way section's turns and flows over the window: one entry of
/// `one_way` in `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OneWaySummary {
    /// Where it starts, m.
    pub from_m: f64,
    /// Where it ends, m.
    pub to_m: f64,
    /// Its controller, as given.
    pub controller: Controller,
    /// The length from which ships may not meet in it, m.
    pub min_lpp_m: f64,
    /// Each direction's green, s (down, up): the given one, or for the
    /// demand controller the mean of the greens that ended (`null`: none).
    pub green_s: [Option<f64>; 2],
    /// Each direction's mean clearance, s: from the end of its green until
    /// its last ship in the section had left.
    pub clearance_s: [Option<f64>; 2],
    /// Down bows leaving the section per hour, over the whole cycles in
    /// the window (from the end of one down clearance to the end of the
    /// last).
    pub flow_down_ships_per_h: f64,
    /// Up bows leaving it, per hour.
    pub flow_up_ships_per_h: f64,
    /// Eq. A1 for each direction (down, up), with the greens and
    /// clearances above and each direction's saturated one-way flow.
    pub theory_ships_per_h: [Option<f64>; 2],
    /// The mean delay of the ships that left the section in the window, s:
    /// from where each was first seen in the fairway to the section's far
    /// end, against sailing it at its desired speed.
    pub wait_mean_s: Option<f64>,
    /// Webster's delay (eq. A2) under Poisson demand, both directions
    /// weighted by their arrivals, s (`null` otherwise, or when a direction
    /// arrives faster than its greens serve).
    pub theory_wait_webster_s: Option<f64>,
    /// Step ends at which opposing ships were in the section at once (0:
    /// the rule held).
    pub both_inside_steps: u64,
    /// The whole cycles each direction's flow was measured over (down,
    /// up); with none, over the window, which then cuts greens.
    pub cycles: [u64; 2],
}

#[cfg(test)]
mod tests {
    use super::*;

    const LENGTH_M: f64 = 5000.0;

    /// A fixed 100 s section over 1–2 km of a 5 km fairway, holding ships
    /// from `min_lpp_m`.
    fn section(min_lpp_m: f64) -> Alternation {
        Alternation::new(
            OneWaySection {
                from_m: 1000.0,
                to_m: 2000.0,
                controller: Controller::Fixed { green_s: 100.0 },
                min_lpp_m,
            },
            LENGTH_M,
            300.0,
        )
    }

    /// Ship `id` moved from `x0_m` to `x1_m` in a 10 s step, 25 m long
    /// (LOA 27.8 m), desired 5 m/s.
    fn path(id: u64, x0_m: f64, x1_m: f64) -> StepPath {
        StepPath {
            id,
            x0_m,
            x1_m,
            offset_m: 0.0,
            lpp_m: 25.0,
            breadth_m: 5.0,
            speed_mps: (x1_m - x0_m) / 10.0,
            loa_m: 27.8,
            desired_speed_mps: 5.0,
        }
    }

    #[test]
    fn a_hull_is_inside_from_its_bow_past_the_near_end_to_its_stern_past_the_far_end() {
        let a = section(0.0);
        // Down: 1000–2000 m; up, in its own chainage: 3000–4000 m.
        assert!(!a.inside(0, &path(0, 990.0, 1000.0)), "bow on the line");
        assert!(a.inside(0, &path(0, 990.0, 1000.1)));
        assert!(a.inside(0, &path(0, 2000.0, 2027.7)), "stern 0.1 m inside");
        assert!(
            !a.inside(0, &path(0, 2000.0, 2027.8)),
            "stern on the far end"
        );
        assert!(a.inside(1, &path(0, 2990.0, 3000.1)));
        assert!(!a.inside(1, &path(0, 990.0, 1000.1)), "up's own chainage");
        // Small ships are let through and not counted.
        let big_only = section(30.0);
        assert!(!big_only.inside(0, &path(0, 990.0, 1500.0)));
        assert_eq!(big_only.hold(1).unwrap().min_lpp_m, 30.0);
    }

    #[test]
    fn a_ship_wants_the_section_within_its_length_of_the_near_end_or_queued_further_back() {
        let a = section(0.0);
        let paths = [
            path(0, 950.0, 1000.0),  // at the line, sailing up to it
            path(1, 0.0, 0.0),       // 1 000 m before it, stopped
            path(2, -60.0, -10.0),   // further back, sailing: not yet
            path(3, -20.0, -20.0),   // further back, stopped: queued
            path(4, 1000.0, 1050.0), // inside: not waiting
        ];
        assert_eq!(a.queue(0, &paths), 3);
        // Read as up ships, in their own chainage, all lie more than the
        // section's length before their near end at 3 km: only the two
        // stopped ones count.
        assert_eq!(a.queue(1, &paths), 2);
    }

    #[test]
    fn a_fixed_green_ends_after_its_time_and_the_next_begins_when_the_section_is_clear() {
        let mut a = section(0.0);
        assert_eq!(
            (a.hold(0), a.hold(1).map(|h| h.line_m)),
            (None, Some(3000.0))
        );
        let inside = [path(7, 1100.0, 1150.0)];
        for k in 0..10 {
            a.observe((10.0 * k as f64, 10.0), [&inside, &[]]);
        }
        // 100 s of green: both held while the down ship clears.
        assert_eq!(a.phase, Phase::Clearing(0));
        assert_eq!(a.hold(0).map(|h| h.line_m), Some(1000.0));
        assert!(a.hold(1).is_some());
        // It needed (2000 − 1150 + 27.8)/5 = 175.56 s to leave.
        assert!((a.clear_by_s - 275.56).abs() < 1e-9, "{}", a.clear_by_s);
        a.observe((100.0, 10.0), [&inside, &[]]);
        assert_eq!(a.phase, Phase::Clearing(0));
        a.observe((110.0, 10.0), [&[], &[]]);
        assert_eq!(a.phase, Phase::Green(1));
        assert_eq!(a.hold(1), None);
        assert_eq!(a.clearances, vec![(0, 100.0, 120.0)]);
        assert_eq!(a.greens, vec![(0, 0.0, 100.0)]);
        let turns = a.turns(0, 500.0);
        let spans: Vec<(Option<Direction>, f64, f64)> =
            turns.iter().map(|t| (t.green, t.from_s, t.to_s)).collect();
        assert_eq!(
            spans,
            vec![
                (Some(Direction::Down), 0.0, 100.0),
                (None, 100.0, 120.0),
                (Some(Direction::Up), 120.0, 500.0)
            ]
        );
        assert_eq!(a.both_inside_steps, 0);
    }

    #[test]
    fn a_clearance_that_outlasts_its_ships_by_a_stall_time_is_a_stall() {
        let mut a = section(0.0);
        let stuck = [path(7, 1100.0, 1100.0), path(8, 1200.0, 1200.0)];
        for k in 0..80 {
            a.observe((10.0 * k as f64, 10.0), [&stuck, &[]]);
        }
        // Clearing from 100 s; the ships should have left by 100 +
        // (2000 − 1100 + 27.8)/5 = 285.56 s; a stall 300 s after that.
        let stalls = a.stalls();
        assert_eq!(stalls.len(), 1, "{stalls:?}");
        let s = stalls[0];
        assert!((s.from_s - 285.56).abs() < 1e-9, "{s:?}");
        assert_eq!(
            (s.to_s, s.ships, s.chainage_m, s.direction),
            (800.0, 2, 2000.0, "down")
        );
    }

    #[test]
    fn the_demand_controller_hands_over_once_its_own_ships_are_served_or_at_its_most() {
        let mut a = Alternation::new(
            OneWaySection {
                from_m: 1000.0,
                to_m: 2000.0,
                controller: Controller::Demand {
                    min_green_s: 50.0,
                    max_green_s: 200.0,
                },
                min_lpp_m: 0.0,
            },
            LENGTH_M,
            300.0,
        );
        // An up ship waits (stopped 500 m before its near end at 3 km) and
        // a down ship approaches (within the section's length of 1 km).
        let up_waiting = [path(1, 2500.0, 2500.0)];
        let down_coming = [path(2, 200.0, 250.0)];
        for k in 0..10 {
            a.observe((10.0 * k as f64, 10.0), [&down_coming, &up_waiting]);
        }
        // Its own ship still coming: green stays past the least 50 s.
        assert_eq!(a.phase, Phase::Green(0));
        // Nobody of its own wants it: the turn goes at once.
        a.observe((100.0, 10.0), [&[], &up_waiting]);
        assert_eq!(a.phase, Phase::Clearing(0));
        assert_eq!(a.greens, vec![(0, 0.0, 110.0)]);
        // Cleared: up's turn. Both sides wanting it, up keeps it to its
        // most, 200 s, then hands over.
        a.observe((110.0, 10.0), [&down_coming, &up_waiting]);
        assert_eq!(a.phase, Phase::Green(1));
        for k in 12..31 {
            a.observe((10.0 * k as f64, 10.0), [&down_coming, &up_waiting]);
        }
        assert_eq!(a.phase, Phase::Green(1), "at 310 s, after 190 s of green");
        a.observe((310.0, 10.0), [&down_coming, &up_waiting]);
        assert_eq!(a.phase, Phase::Clearing(1));
        // Nobody waiting at all: a green never ends.
        let mut idle = section(0.0);
        idle.section.controller = Controller::Demand {
            min_green_s: 10.0,
            max_green_s: 20.0,
        };
        for k in 0..100 {
            idle.observe((10.0 * k as f64, 10.0), [&[], &[]]);
        }
        assert_eq!(idle.phase, Phase::Green(0));
    }

    #[test]
    fn a_ship_s_delay_is_its_time_to_the_far_end_over_a_free_sail_from_where_it_was_first_seen() {
        let mut a = section(0.0);
        // First seen at 900 m at 0 s; its bow reaches the far end at
        // 2000 m at 295 s, a free sail at 5 m/s taking 220 s.
        a.observe((0.0, 10.0), [&[path(4, 900.0, 950.0)], &[]]);
        a.observe((290.0, 10.0), [&[path(4, 1990.0, 2010.0)], &[]]);
        assert_eq!(a.exits[0].len(), 1);
        let (t_s, delay_s) = a.exits[0][0];
        assert!((t_s - 295.0).abs() < 1e-9, "{t_s}");
        assert!((delay_s - 75.0).abs() < 1e-9, "{delay_s}");
    }

    #[test]
    fn flows_are_counted_over_the_whole_cycles_in_the_window() {
        let mut a = section(0.0);
        // Down's clearances end at 400, 1400 and 2400 s; its exits at
        // 150, 500, 600, 1500, 1600, 1700 and 2500 s.
        a.clearances = vec![(0, 300.0, 400.0), (0, 1300.0, 1400.0), (0, 2300.0, 2400.0)];
        a.exits[0] = [150.0, 500.0, 600.0, 1500.0, 1600.0, 1700.0, 2500.0]
            .iter()
            .map(|&t| (t, 0.0))
            .collect();
        // Window 0–3000 s: cycles 400–2400 s, 5 exits in 2 000 s.
        let (flow, cycles) = a.flow_per_h(0, (0.0, 3000.0));
        assert!((flow - 9.0).abs() < 1e-12, "{flow}");
        assert_eq!(cycles, 2);
        // A window with one clearance end: the whole window, no cycle.
        let (flow, cycles) = a.flow_per_h(0, (1000.0, 1800.0));
        assert!((flow - 3.0 * 3600.0 / 800.0).abs() < 1e-9, "{flow}");
        assert_eq!(cycles, 0);
    }
}
