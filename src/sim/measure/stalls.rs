//! Stalls: ships in the fairway that make no progress (`docs/simulator.md`
//! §5 "Stalls"). A run whose ships lock (in a bend, at a narrowing, in a
//! wind) still lets a few ships cross the gate, and its flow would pass for
//! a capacity; a stall says instead where and when ships stood still.
//!
//! A ship has stopped when its bow has advanced less than
//! [`STALL_SPEED_FRACTION`] of its desired speed over the last
//! `stall_after_s`: less than 12.9 m in 5 minutes for a 25 m ship at its
//! median 8.37 kn. Ships stopped are a stall only while the flow has
//! stopped too: no ship crossed the gate over the same time. A queue in the
//! fairway that still discharges past the gate (ships waiting to merge at
//! a narrowing, say) is the bottleneck's flow, not a stall.
//!
//! The ships are looked at every tenth of `stall_after_s` (and at least
//! every step), so the times are known to that. At each look a ship whose
//! bow is that far ahead of where it last made progress has made progress
//! again; one that has not for `stall_after_s` has stopped. (A ship
//! creeping at less than a hundredth of its desired speed makes progress
//! every so often, and is stopped in between.) A stall lasts from when the
//! first of its ships last made progress to the last look at which one was
//! still stopped and the gate still had no crossing.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use serde::Serialize;

use crate::fleet::ship::Ship;

/// A ship whose average speed over the stall time is below this share of
/// its desired speed has stopped.
pub const STALL_SPEED_FRACTION: f64 = 0.01;

/// How many looks at the ships a stall time holds.
pub const LOOKS_PER_STALL_TIME: f64 = 10.0;

/// Ships stopped in the fairway over one stretch of time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Stall {
    /// The direction's label: `"down"`, or `"up"` on a two-way fairway.
    pub direction: &'static str,
    /// Chainage of the foremost stopped ship's bow when the most ships were
    /// stopped, m (in a run's summary, along the fairway from its down
    /// entrance, for the up ships too).
    pub chainage_m: f64,
    /// When the first of its ships last made progress, s.
    pub from_s: f64,
    /// The last look at which a ship was still stopped, s.
    pub to_s: f64,
    /// The most ships stopped at once.
    pub ships: u64,
}

impl Stall {
    /// Whether the stall and the window `[start_s, end_s]` overlap.
    pub fn overlaps(&self, start_s: f64, end_s: f64) -> bool {
        self.from_s <= end_s && self.to_s >= start_s
    }
}

/// Where a ship last made progress: its bow then, and the time.
#[derive(Debug, Clone, Copy)]
struct Progress {
    x_m: f64,
    t_s: f64,
}

/// Watches the ships of one simulation for stalls.
#[derive(Debug, Clone)]
pub struct StallWatch {
    after_s: f64,
    first_reach_s: f64,
    look_every_s: f64,
    next_look_s: f64,
    /// By ship id; a ship not looked at in the last look has left.
    progress: HashMap<u64, (Progress, f64), BuildHasherDefault<IdHasher>>,
    current: Option<Stall>,
    stalls: Vec<Stall>,
}

/// The ships' ids are distinct integers handed out in order: they are
/// their own hash.
#[derive(Debug, Clone, Copy, Default)]
struct IdHasher(u64);

impl Hasher for IdHasher {
    fn finish(&self) -> u64 {
        self.0
    }

    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 << 8) | u64::from(b);
        }
    }

    fn write_u64(&mut self, id: u64) {
        self.0 = id;
    }
}

impl StallWatch {
    /// A watch for ships that make no progress for `after_s`, looked at
    /// every tenth of it and at least every step of `dt_s`, on a fairway
    /// whose gate the first ship can reach at `first_reach_s`.
    pub fn new(after_s: f64, dt_s: f64, first_reach_s: f64) -> Self {
        let look_every_s = (after_s / LOOKS_PER_STALL_TIME).max(dt_s);
        Self {
            after_s,
            first_reach_s,
            look_every_s,
            next_look_s: look_every_s,
            progress: HashMap::default(),
            current: None,
            stalls: Vec::new(),
        }
    }

    /// Looks at `ships` at time `t_s`, if a look is due; the last ship
    /// crossed the gate at `last_crossing_s` (`None` if none has: the flow
    /// is then taken to have stopped from when the first ship could have
    /// crossed).
    pub fn observe(&mut self, t_s: f64, ships: &[Ship], last_crossing_s: Option<f64>) {
        if t_s < self.next_look_s {
            return;
        }
        self.next_look_s = t_s + self.look_every_s;
        let last_crossing_s = last_crossing_s.unwrap_or(self.first_reach_s);
        let (mut stopped, mut foremost_m, mut since_s) = (0, f64::NEG_INFINITY, f64::INFINITY);
        for ship in ships {
            let least_m = STALL_SPEED_FRACTION * ship.desired_speed_mps * self.after_s;
            let now = Progress { x_m: ship.x_m, t_s };
            let (last, looked_s) = self.progress.entry(ship.id).or_insert((now, t_s));
            *looked_s = t_s;
            if ship.x_m - last.x_m >= least_m {
                *last = now;
            } else if t_s - last.t_s >= self.after_s {
                stopped += 1;
                foremost_m = foremost_m.max(ship.x_m);
                since_s = since_s.min(last.t_s);
            }
        }
        // The ships that have left were not looked at now.
        self.progress.retain(|_, (_, looked_s)| *looked_s == t_s);
        if stopped == 0 || t_s - last_crossing_s < self.after_s {
            self.stalls.extend(self.current.take());
            return;
        }
        let stall = self.current.get_or_insert(Stall {
            direction: "down",
            chainage_m: foremost_m,
            from_s: since_s,
            to_s: t_s,
            ships: stopped,
        });
        stall.to_s = t_s;
        stall.from_s = stall.from_s.min(since_s);
        if stopped >= stall.ships {
            stall.ships = stopped;
            stall.chainage_m = foremost_m;
        }
    }

    /// Every stall seen, in time order, the one still going on included,
    /// labelled with the simulation's `direction`.
    /// A stall interrupted (by a look at which the flow had not stopped
    /// long enough, such as ships let go at a one-way section) and taken
    /// up again by the same stopped ships is one stall: stalls that overlap
    /// are merged.
    pub fn stalls(&self, direction: &'static str) -> Vec<Stall> {
        let mut merged: Vec<Stall> = Vec::new();
        for s in self.stalls.iter().chain(&self.current) {
            match merged.last_mut() {
                Some(last) if s.from_s <= last.to_s => {
                    last.to_s = last.to_s.max(s.to_s);
                    if s.ships > last.ships {
                        (last.ships, last.chainage_m) = (s.ships, s.chainage_m);
                    }
                }
                _ => merged.push(Stall { direction, ..*s }),
            }
        }
        merged
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The stalls a watch with a stall time of 100 s (looks every 10 s,
    /// steps of 1 s, the gate first reachable at `first_reach_s`) sees at
    /// the looks 10 s, 20 s, … `end_s` of ships (ids 0, 1, …, all at
    /// 5 m/s desired, so that progress is 5 m) whose bows are at
    /// `bows_m(t)`, the last crossing of the gate at `crossing_s(t)`.
    fn seen(
        first_reach_s: f64,
        end_s: f64,
        bows_m: impl Fn(f64) -> Vec<f64>,
        crossing_s: impl Fn(f64) -> Option<f64>,
    ) -> Vec<Stall> {
        let mut watch = StallWatch::new(100.0, 1.0, first_reach_s);
        for k in 1..=(end_s / 10.0) as u32 {
            let t = f64::from(k) * 10.0;
            let ships: Vec<Ship> = bows_m(t)
                .iter()
                .enumerate()
                .map(|(i, &x)| Ship::for_tests(i as u64, x, 5.0))
                .collect();
            watch.observe(t, &ships, crossing_s(t));
        }
        watch.stalls("down")
    }

    fn never(_: f64) -> Option<f64> {
        None
    }

    fn spans(stalls: &[Stall]) -> Vec<(f64, f64, u64)> {
        stalls.iter().map(|s| (s.from_s, s.to_s, s.ships)).collect()
    }

    #[test]
    fn ships_that_keep_moving_never_stall() {
        let stalls = seen(
            0.0,
            1000.0,
            |t| vec![1000.0 + 5.0 * t, 500.0 + 5.0 * t],
            never,
        );
        assert!(stalls.is_empty());
    }

    #[test]
    fn a_ship_standing_still_stalls_from_its_last_progress() {
        // Ship 0 moves until 200 s and then stands at 2000 m; ship 1 keeps
        // going. Last progress at 200 s; stopped from the look at 300 s to
        // the end.
        let bows = |t: f64| vec![if t <= 200.0 { 1000.0 + 5.0 * t } else { 2000.0 }, 5.0 * t];
        let stalls = seen(0.0, 600.0, bows, never);
        assert_eq!(spans(&stalls), [(200.0, 600.0, 1)]);
        let s = stalls[0];
        assert_eq!((s.chainage_m, s.direction), (2000.0, "down"));
        assert!(s.overlaps(550.0, 700.0) && s.overlaps(0.0, 200.0));
        assert!(!s.overlaps(601.0, 700.0) && !s.overlaps(0.0, 199.0));
    }

    #[test]
    fn a_stall_ends_when_its_ships_move_again_and_counts_the_most() {
        // Both stand still at 800 m and 600 m until 200 s; then ship 0
        // moves on, ship 1 stays until 300 s; then both move. Stopped from
        // the look at 110 s; both until 200 s, ship 1 alone until 300 s.
        let bows = |t: f64| match t {
            t if t <= 200.0 => vec![800.0, 600.0],
            t if t <= 300.0 => vec![800.0 + 5.0 * (t - 200.0), 600.0],
            t => vec![800.0 + 5.0 * (t - 200.0), 600.0 + 5.0 * (t - 300.0)],
        };
        let stalls = seen(0.0, 400.0, bows, never);
        assert_eq!(spans(&stalls), [(10.0, 300.0, 2)]);
        assert_eq!(stalls[0].chainage_m, 800.0);
    }

    #[test]
    fn a_stall_taken_up_again_by_the_same_ships_is_one_stall() {
        let mut watch = StallWatch::new(100.0, 1.0, 0.0);
        watch.stalls = vec![
            Stall {
                direction: "down",
                chainage_m: 500.0,
                from_s: 50.0,
                to_s: 160.0,
                ships: 3,
            },
            Stall {
                direction: "down",
                chainage_m: 520.0,
                from_s: 50.0,
                to_s: 400.0,
                ships: 5,
            },
            Stall {
                direction: "down",
                chainage_m: 900.0,
                from_s: 700.0,
                to_s: 900.0,
                ships: 2,
            },
        ];
        let spans: Vec<(f64, f64, u64, f64)> = watch
            .stalls("up")
            .iter()
            .map(|s| (s.from_s, s.to_s, s.ships, s.chainage_m))
            .collect();
        assert_eq!(
            spans,
            vec![(50.0, 400.0, 5, 520.0), (700.0, 900.0, 2, 900.0)]
        );
    }

    #[test]
    fn a_stall_is_labelled_with_its_direction() {
        let mut watch = StallWatch::new(100.0, 1.0, 0.0);
        for k in 1..=20 {
            watch.observe(f64::from(k) * 10.0, &[Ship::for_tests(0, 500.0, 5.0)], None);
        }
        assert_eq!(watch.stalls("up")[0].direction, "up");
        assert_eq!(watch.stalls("down")[0].direction, "down");
    }

    #[test]
    fn ships_stopped_while_the_gate_still_counts_are_a_queue() {
        // A ship stands at 2000 m from the start. A ship crosses the gate
        // every 60 s until 400 s: a stall only once the gate has had no
        // crossing for 100 s, but stopped since its first look (10 s).
        let until_400 = |t: f64| Some((t.min(400.0) / 60.0).floor() * 60.0);
        let stalls = seen(0.0, 800.0, |_| vec![2000.0], until_400);
        assert_eq!(spans(&stalls), [(10.0, 800.0, 1)]);
        // Crossings to the end: none.
        let always = |t: f64| Some((t / 60.0).floor() * 60.0);
        assert!(seen(0.0, 800.0, |_| vec![2000.0], always).is_empty());
        // Before any crossing, from when the first ship could cross.
        let stalls = seen(600.0, 800.0, |_| vec![2000.0], never);
        assert_eq!(spans(&stalls), [(10.0, 800.0, 1)]);
        assert!(seen(750.0, 800.0, |_| vec![2000.0], never).is_empty());
    }

    #[test]
    fn a_creeping_ship_is_stopped_between_its_progress() {
        // 0.04 m/s: 5 m of progress takes 125 s, more than the stall time
        // of 100 s. From its first look (10 s) it is stopped at the looks
        // of 110–130 s, makes progress at 140 s, is stopped again from 240 s
        // to 260 s.
        let stalls = seen(0.0, 300.0, |t| vec![1000.0 + 0.04 * t], never);
        assert_eq!(spans(&stalls), [(10.0, 130.0, 1), (140.0, 260.0, 1)]);
        // 0.06 m/s: 5 m in under 100 s, always progress.
        assert!(seen(0.0, 300.0, |t| vec![1000.0 + 0.06 * t], never).is_empty());
    }

    #[test]
    fn ids_hash_to_themselves() {
        let mut h = IdHasher::default();
        h.write_u64(123_456);
        assert_eq!(h.finish(), 123_456);
        let mut h = IdHasher::default();
        h.write(&[1, 2]);
        assert_eq!(h.finish(), 0x0102);
    }

    #[test]
    fn looks_are_a_tenth_of_the_stall_time_or_a_step() {
        assert_eq!(StallWatch::new(300.0, 1.0, 0.0).look_every_s, 30.0);
        assert_eq!(StallWatch::new(300.0, 60.0, 0.0).look_every_s, 60.0);
    }
}
