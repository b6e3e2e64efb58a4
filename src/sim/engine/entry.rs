//! Entry policies (`docs/simulator.md` §4): where and when the head of the queue
//! enters at `x = 0`.
//!
//! A position `y` is feasible when a bow at `(0, y)` keeps the blocking rule
//! both ways with every ship near the entrance. Ships cross the entrance
//! line within a step, not only at its end: a ship that became free to enter
//! at `t_f` is placed where it would be at the end of the step, no further
//! than `V0 (t1 − t_f)` and no further than the ships ahead allow. This
//! keeps flows independent of `dt`.

use rand::{Rng, RngExt};

use super::earliest::EarliestSearch;
use crate::blocking::rule::PlacedArea;
use crate::fleet::ship::Ship;
use crate::scenario::EntryPolicy;

/// A ship near the entrance, as entry sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NearShip {
    /// Its blocking area.
    pub area: PlacedArea,
    /// Its current speed, m/s.
    pub speed_mps: f64,
}

/// Where the entering ship may be at the end of the step, and since when.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Opening {
    /// Largest bow position allowed at the end of the step, m.
    pub(super) bound_m: f64,
    /// When `(0, y)` became feasible, s (−∞ if it already was).
    pub(super) free_since_s: f64,
}

/// The bound at `(·, y_m)` set by the ships in `near`, and the speed of the
/// ship that sets it (0 when none does).
pub fn binding(near: &[NearShip], y_m: f64, own_s_m: f64) -> (f64, f64) {
    let mut bound_m = f64::INFINITY;
    let mut speed_mps = 0.0;
    for ship in near {
        let b = ship.area.max_follower_bow_x_m(y_m, own_s_m);
        if b < bound_m {
            bound_m = b;
            speed_mps = ship.speed_mps;
        }
    }
    (bound_m, speed_mps)
}

/// The opening at `y_m` by a scan of every ship in `near`.
pub(super) fn opening(near: &[NearShip], y_m: f64, own_s_m: f64, t1_s: f64) -> Opening {
    opening_from(binding(near, y_m, own_s_m), t1_s)
}

/// The opening left by a bound and the speed of the ship that sets it.
pub(super) fn opening_from((bound_m, binding_speed_mps): (f64, f64), t1_s: f64) -> Opening {
    let free_since_s = if bound_m.is_finite() && binding_speed_mps > 0.0 {
        t1_s - bound_m / binding_speed_mps
    } else {
        f64::NEG_INFINITY
    };
    Opening {
        bound_m,
        free_since_s,
    }
}

/// A ship placed at entry.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    /// Lateral position, m.
    pub y_m: f64,
    /// Bow position at the end of the step, m.
    pub x_m: f64,
    /// When the bow crossed `x = 0`, s.
    pub crossed_s: f64,
}

/// A lane or slot position for `ship`: the position itself when it lies in
/// the ship's band, else the nearest position of the band (positions
/// computed as `b + k·v` may also miss the band edge by rounding). A ship
/// larger than the design ship of the lanes or slots (in a mixed fleet) so
/// takes the nearest position it can use instead of blocking the queue.
fn in_band(ship: &Ship, y_m: f64) -> Option<f64> {
    Some(ship.clamp_y_m(y_m))
}

fn place(ship: &Ship, y_m: f64, open: Opening, start_s: f64, t1_s: f64) -> Option<Placement> {
    if open.bound_m < 0.0 {
        return None;
    }
    let start_s = start_s.max(open.free_since_s).min(t1_s);
    let x_m = open
        .bound_m
        .min(ship.desired_speed_mps * (t1_s - start_s))
        .max(0.0);
    Some(Placement {
        y_m,
        x_m,
        crossed_s: t1_s - x_m / ship.desired_speed_mps,
    })
}

/// Lattice slots: rows at fixed `y`, one slot per row every `period_s`,
/// neighbouring rows offset by half a period.
#[derive(Debug, Clone, PartialEq)]
pub struct LatticeSlots {
    rows_y_m: Vec<f64>,
    period_s: f64,
    next_index: Vec<u64>,
}

impl LatticeSlots {
    /// Slots for rows at `rows_y_m`, one per row every `period_s`.
    pub fn new(rows_y_m: Vec<f64>, period_s: f64) -> Self {
        let next_index = vec![0; rows_y_m.len()];
        Self {
            rows_y_m,
            period_s,
            next_index,
        }
    }

    fn slot_time_s(&self, row: usize) -> f64 {
        let phase = if row % 2 == 1 { 0.5 } else { 0.0 };
        (self.next_index[row] as f64 + phase) * self.period_s
    }

    /// The earliest pending slot (row, time), ties to the lower row.
    fn next(&self) -> (usize, f64) {
        (0..self.rows_y_m.len())
            .map(|row| (row, self.slot_time_s(row)))
            .fold((0, f64::INFINITY), |best, cand| {
                if cand.1 < best.1 { cand } else { best }
            })
    }
}

/// The entry policy with its state.
#[derive(Debug, Clone)]
pub struct EntryPlanner {
    policy: EntryPolicy,
    width_m: f64,
    lanes_y_m: Vec<f64>,
    lattice: Option<LatticeSlots>,
    random_y: Option<(u64, f64)>,
    search: EarliestSearch,
}

impl EntryPlanner {
    /// A planner for `policy`. `lanes_y_m` are the lane centres (for
    /// `lanes`); `lattice` the slots (for `lattice`).
    pub fn new(
        policy: EntryPolicy,
        width_m: f64,
        lanes_y_m: Vec<f64>,
        lattice: Option<LatticeSlots>,
    ) -> Self {
        Self {
            policy,
            width_m,
            lanes_y_m,
            lattice,
            random_y: None,
            search: EarliestSearch::default(),
        }
    }

    /// Tries to enter `ship`, the head of the queue, available from
    /// `available_s`, during the step `(t0_s, t1_s]`. `near` holds every ship
    /// that could constrain a bow at the entrance. `rng` is the behaviour
    /// stream (used by `random`).
    pub fn try_enter<R: Rng + ?Sized>(
        &mut self,
        ship: &Ship,
        near: &[NearShip],
        available_s: f64,
        (t0_s, t1_s): (f64, f64),
        rng: &mut R,
    ) -> Option<Placement> {
        let start_s = available_s.max(t0_s);
        match self.policy {
            EntryPolicy::Earliest => {
                let (y_m, open) = self.search.find(ship, near, t1_s, self.width_m);
                place(ship, y_m, open, start_s, t1_s)
            }
            EntryPolicy::Random => {
                let y_m = match self.random_y {
                    Some((id, y_m)) if id == ship.id => y_m,
                    _ => {
                        let y_m = if ship.y_max_m > ship.y_min_m {
                            rng.random_range(ship.y_min_m..=ship.y_max_m)
                        } else {
                            ship.y_min_m
                        };
                        self.random_y = Some((ship.id, y_m));
                        y_m
                    }
                };
                place(ship, y_m, opening(near, y_m, ship.s_m, t1_s), start_s, t1_s)
            }
            EntryPolicy::Lanes => self
                .lanes_y_m
                .iter()
                .filter_map(|&y_m| in_band(ship, y_m))
                .map(|y_m| (y_m, opening(near, y_m, ship.s_m, t1_s)))
                .filter(|(_, open)| open.bound_m >= 0.0)
                .fold(None::<(f64, Opening)>, |best, cand| match best {
                    Some(b) if b.1.free_since_s <= cand.1.free_since_s => Some(b),
                    _ => Some(cand),
                })
                .and_then(|(y_m, open)| place(ship, y_m, open, start_s, t1_s)),
            EntryPolicy::Lattice => self.lattice_slot(ship, near, available_s, t1_s),
        }
    }

    fn lattice_slot(
        &mut self,
        ship: &Ship,
        near: &[NearShip],
        available_s: f64,
        t1_s: f64,
    ) -> Option<Placement> {
        let slots = self.lattice.as_mut().expect("lattice policy has slots");
        loop {
            let (row, slot_s) = slots.next();
            if slot_s > t1_s {
                return None;
            }
            slots.next_index[row] += 1;
            let Some(y_m) = in_band(ship, slots.rows_y_m[row]) else {
                continue;
            };
            if slot_s < available_s {
                continue;
            }
            let open = opening(near, y_m, ship.s_m, t1_s);
            if let Some(p) = place(ship, y_m, open, slot_s, t1_s) {
                return Some(p);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::earliest::tests::{entering, near};
    use super::*;

    #[test]
    fn a_lattice_slot_at_the_end_of_a_step_is_taken_in_that_step() {
        // One row, a slot every 10 s: the first at 0 s enters 1 s in (V0 = 5
        // m/s, so at 5 m); the next, at exactly 10 s, in the step that ends
        // then, on the entrance line, not a step later.
        let slots = LatticeSlots::new(vec![250.0], 10.0);
        let mut planner = EntryPlanner::new(EntryPolicy::Lattice, 500.0, Vec::new(), Some(slots));
        let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(1);
        let mut placed = Vec::new();
        for step in 0..10 {
            let t0_s = step as f64;
            let ship = Ship {
                id: placed.len() as u64,
                ..entering(100.0)
            };
            if let Some(p) = planner.try_enter(&ship, &[], 0.0, (t0_s, t0_s + 1.0), &mut rng) {
                placed.push((step, p));
            }
        }
        assert_eq!(placed.len(), 2, "{placed:?}");
        assert_eq!(placed[0].0, 0);
        assert!((placed[0].1.x_m - 5.0).abs() < 1e-12);
        assert_eq!(placed[1].0, 9);
        assert_eq!(placed[1].1.x_m, 0.0);
        assert_eq!(placed[1].1.crossed_s, 10.0);
    }

    #[test]
    fn a_lattice_slot_before_the_ship_is_available_is_passed_over() {
        // One row, a slot every 10 s; the ship is there from 15 s: the slots
        // at 0 and 10 s go empty and it takes the one at 20 s, entering on
        // the entrance line at the end of the step (19, 20].
        let slots = LatticeSlots::new(vec![250.0], 10.0);
        let mut planner = EntryPlanner::new(EntryPolicy::Lattice, 500.0, Vec::new(), Some(slots));
        let mut rng = <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(1);
        let placed = planner.try_enter(&entering(100.0), &[], 15.0, (19.0, 20.0), &mut rng);
        let p = placed.expect("the slot at 20 s");
        assert_eq!((p.x_m, p.crossed_s), (0.0, 20.0));
        // A ship there from exactly 20 s takes that slot too.
        let slots = LatticeSlots::new(vec![250.0], 10.0);
        let mut planner = EntryPlanner::new(EntryPolicy::Lattice, 500.0, Vec::new(), Some(slots));
        let placed = planner.try_enter(&entering(100.0), &[], 20.0, (19.0, 20.0), &mut rng);
        assert_eq!(placed.map(|p| p.crossed_s), Some(20.0));
    }

    #[test]
    fn lanes_take_the_lane_free_longest_not_the_lowest_open_one() {
        // Lanes at 100 and 300 m. The ship in the lower lane, bow at 201 m,
        // has its area's edge 1 m past the entrance (free for 0.2 s at
        // 5 m/s); the one in the upper lane at 240 m, 40 m past (free for
        // 8 s). Both lanes are open; the upper has been free longer.
        use rand::SeedableRng;
        let mut planner = EntryPlanner::new(EntryPolicy::Lanes, 500.0, vec![100.0, 300.0], None);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        let near = [near(201.0, 100.0), near(240.0, 300.0)];
        let placed = planner
            .try_enter(&entering(100.0), &near, 0.0, (19.0, 20.0), &mut rng)
            .expect("both lanes are open");
        assert_eq!(placed.y_m, 300.0);
        assert_eq!(placed.crossed_s, 19.0);
    }

    #[test]
    fn random_entry_draws_only_where_the_band_leaves_a_choice() {
        // A band of one y (a ship as wide as the fairway allows) enters
        // there without a draw; a band with room draws once.
        use rand::{RngExt, SeedableRng};
        let mut planner = EntryPlanner::new(EntryPolicy::Random, 500.0, Vec::new(), None);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let mut untouched = rng.clone();
        let one_y = Ship {
            y_min_m: 250.0,
            y_max_m: 250.0,
            ..entering(100.0)
        };
        let placed = planner.try_enter(&one_y, &[], 0.0, (0.0, 1.0), &mut rng);
        assert_eq!(placed.map(|p| p.y_m), Some(250.0));
        assert_eq!(rng.random::<u64>(), untouched.random::<u64>());
        let roomy = Ship {
            id: 10,
            ..entering(100.0)
        };
        let placed = planner
            .try_enter(&roomy, &[], 0.0, (1.0, 2.0), &mut rng)
            .expect("an empty entrance");
        assert!((50.0..=450.0).contains(&placed.y_m));
        assert_ne!(rng.random::<u64>(), untouched.random::<u64>());
    }

    #[test]
    fn lattice_slots_come_in_time_order_ties_to_the_lower_row() {
        // Three rows, a slot every 10 s, odd rows half a period later: rows
        // 0 and 2 tie at 0 s, then row 1 at 5 s.
        let mut slots = LatticeSlots::new(vec![50.0, 150.0, 250.0], 10.0);
        let mut order = Vec::new();
        for _ in 0..6 {
            let (row, t_s) = slots.next();
            order.push((row, t_s));
            slots.next_index[row] += 1;
        }
        assert_eq!(
            order,
            [
                (0, 0.0),
                (2, 0.0),
                (1, 5.0),
                (0, 10.0),
                (2, 10.0),
                (1, 15.0)
            ]
        );
    }
}
