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
struct Opening {
    /// Largest bow position allowed at the end of the step, m.
    bound_m: f64,
    /// When `(0, y)` became feasible, s (−∞ if it already was).
    free_since_s: f64,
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

/// The ships near the entrance sorted across the fairway, so that the bound
/// at a lateral position reads only the ships whose areas or level limits
/// reach it: `O(log k)` plus those few, instead of all `k`. It finds the
/// same binding ship as [`binding`], bit for bit: the smallest bound, ties to
/// the ship first in `near`.
struct NearIndex<'a> {
    near: &'a [NearShip],
    /// Indices into `near`, in order of `y` (stable: ties keep `near`'s order).
    by_y: Vec<usize>,
    /// `near[by_y[i]].area.y_m`.
    ys_m: Vec<f64>,
    /// The largest `s` of the ships and the entering ship, m.
    max_s_m: f64,
    /// `max_s_m` widened past rounding: a ship farther than this across
    /// cannot bind.
    window_m: f64,
}

impl<'a> NearIndex<'a> {
    fn new(near: &'a [NearShip], own_s_m: f64) -> Self {
        let mut by_y: Vec<usize> = (0..near.len()).collect();
        by_y.sort_by(|&a, &b| near[a].area.y_m.total_cmp(&near[b].area.y_m));
        let ys_m = by_y.iter().map(|&i| near[i].area.y_m).collect();
        let max_s_m = near.iter().map(|n| n.area.s_m).fold(own_s_m, f64::max);
        Self {
            near,
            by_y,
            ys_m,
            max_s_m,
            window_m: max_s_m * (1.0 + 1e-9) + 1e-6,
        }
    }

    /// Indices into `near` of the ships within the window of `[from_m, to_m]`.
    fn within(&self, from_m: f64, to_m: f64) -> &[usize] {
        let first = self.ys_m.partition_point(|&y| y < from_m - self.window_m);
        let last = self.ys_m.partition_point(|&y| y <= to_m + self.window_m);
        &self.by_y[first..last]
    }

    /// [`binding`] over the ships within the window of `y_m`.
    fn binding(&self, y_m: f64, own_s_m: f64) -> (f64, f64) {
        let mut bound_m = f64::INFINITY;
        let mut first = usize::MAX;
        let mut speed_mps = 0.0;
        for &i in self.within(y_m, y_m) {
            let ship = &self.near[i];
            let b = ship.area.max_follower_bow_x_m(y_m, own_s_m);
            if b < bound_m || (b == bound_m && b < f64::INFINITY && i < first) {
                bound_m = b;
                first = i;
                speed_mps = ship.speed_mps;
            }
        }
        (bound_m, speed_mps)
    }

    /// Whether one ship's area alone holds every bow in `[from_m, to_m]`
    /// behind the entrance line: its edge bound is below 0 at both ends and
    /// reaches across all of it. The computed bound only grows with `|η|`
    /// (each rounded operation is monotone), so it is below 0 between the
    /// ends too, and no position in between can enter.
    fn blocks_all(&self, from_m: f64, to_m: f64) -> bool {
        self.within(from_m, to_m).iter().any(|&i| {
            let area = &self.near[i].area;
            area.max_follower_bow_x_m(from_m, 0.0) < 0.0
                && area.max_follower_bow_x_m(to_m, 0.0) < 0.0
        })
    }
}

fn opening(near: &[NearShip], y_m: f64, own_s_m: f64, t1_s: f64) -> Opening {
    opening_from(binding(near, y_m, own_s_m), t1_s)
}

/// The opening left by a bound and the speed of the ship that sets it.
fn opening_from((bound_m, binding_speed_mps): (f64, f64), t1_s: f64) -> Opening {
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
#[derive(Debug, Clone, PartialEq)]
pub struct EntryPlanner {
    policy: EntryPolicy,
    width_m: f64,
    lanes_y_m: Vec<f64>,
    lattice: Option<LatticeSlots>,
    random_y: Option<(u64, f64)>,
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
                let (y_m, open) = self.earliest_indexed(ship, near, t1_s);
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

    /// The earliest-free position for `ship` by the end of the step at
    /// `t1_s`, through an index of `near`, with the crossings pruned.
    fn earliest_indexed(&self, ship: &Ship, near: &[NearShip], t1_s: f64) -> (f64, Opening) {
        let index = NearIndex::new(near, ship.s_m);
        let opening_at = |y_m| opening_from(index.binding(y_m, ship.s_m), t1_s);
        self.earliest(ship, &index, opening_at, true)
    }

    /// The earliest-free position: candidates are the band ends, the edges of
    /// each nearby area, and the crossings of neighbouring area boundaries,
    /// where the maximum of the bound must lie (between them the bound is a
    /// minimum of convex curves). `opening_at` is the opening at a lateral
    /// position (through the index, or, in tests, by a scan of every ship).
    /// With `prune`, a crossing is not searched for where one ship holds
    /// the whole stretch it could lie in behind the entrance line (inside
    /// the band, so that no clamping moves it out): it could not enter.
    fn earliest(
        &self,
        ship: &Ship,
        index: &NearIndex,
        opening_at: impl Fn(f64) -> Opening,
        prune: bool,
    ) -> (f64, Opening) {
        let mut best: Option<(f64, Opening)> = None;
        let mut consider = |y_m: f64| {
            let y_m = ship.clamp_y_m(y_m);
            let open = opening_at(y_m);
            if open.bound_m < 0.0 {
                return;
            }
            let better = match best {
                None => true,
                Some((best_y, best_open)) => {
                    let dt = open.free_since_s - best_open.free_since_s;
                    let same_time = dt.abs() <= 1e-9
                        || (open.free_since_s.is_infinite()
                            && best_open.free_since_s.is_infinite());
                    if same_time {
                        let bank = |y: f64| y.min(self.width_m - y);
                        let closer = bank(y_m) - bank(best_y);
                        if closer.abs() <= 1e-9 {
                            y_m < best_y
                        } else {
                            closer < 0.0
                        }
                    } else {
                        dt < 0.0
                    }
                }
            };
            if better {
                best = Some((y_m, open));
            }
        };
        consider(ship.y_min_m);
        consider(ship.y_max_m);
        for a in index.near {
            for offset in [a.area.s_m, ship.s_m] {
                consider(a.area.y_m - offset);
                consider(a.area.y_m + offset);
            }
        }
        // Pairs of areas can only cross where they overlap across the
        // fairway: in order of y, stop once they are too far apart.
        let area = |i: usize| &index.near[i].area;
        let reach_m = 2.0 * index.max_s_m;
        for (k, &i) in index.by_y.iter().enumerate() {
            let a = area(i);
            for b in index.by_y[k + 1..]
                .iter()
                .map(|&j| area(j))
                .take_while(|b| b.y_m - a.y_m < reach_m)
            {
                let blocked = |from_m: f64, to_m: f64| {
                    prune
                        && from_m >= ship.y_min_m
                        && to_m <= ship.y_max_m
                        && index.blocks_all(from_m, to_m)
                };
                for y_m in boundary_crossings(a, b, ship.s_m, blocked) {
                    consider(y_m);
                }
            }
        }
        best.unwrap_or((
            ship.y_min_m,
            Opening {
                bound_m: -1.0,
                free_since_s: f64::INFINITY,
            },
        ))
    }
}

/// Lateral positions where the entry bounds of two areas cross.
/// `blocked(from, to)` tells that no position in `[from, to]` can enter,
/// so that the crossing there is not searched for.
fn boundary_crossings(
    a: &PlacedArea,
    b: &PlacedArea,
    own_s_m: f64,
    blocked: impl Fn(f64, f64) -> bool,
) -> Vec<f64> {
    let mut out = Vec::new();
    let (lo, hi) = if a.y_m <= b.y_m { (a, b) } else { (b, a) };
    // Edge of `lo` rising to the right meets edge of `hi` falling to the left.
    let from = lo.y_m.max(hi.y_m - hi.s_m);
    let to = hi.y_m.min(lo.y_m + lo.s_m);
    // Where the edges cross, the bound is at most either edge's value at the
    // other end of the overlap; a crossing that must lie behind the entrance
    // line cannot be an entry position, so it is not searched for.
    let reachable = |from: f64, to: f64| {
        lo.max_follower_bow_x_m(to, 0.0)
            .min(hi.max_follower_bow_x_m(from, 0.0))
            >= 0.0
    };
    if from < to && reachable(from, to) && !blocked(from, to) {
        let gap = |y: f64| lo.max_follower_bow_x_m(y, 0.0) - hi.max_follower_bow_x_m(y, 0.0);
        if gap(from) <= 0.0 && gap(to) >= 0.0 {
            let (mut left, mut right) = (from, to);
            for _ in 0..60 {
                let mid = 0.5 * (left + right);
                let next = if gap(mid) < 0.0 {
                    (mid, right)
                } else {
                    (left, mid)
                };
                // Once the ends are neighbouring floats the midpoint is one
                // of them and the interval no longer changes: the remaining
                // halvings would give the same ends.
                if next == (left, right) {
                    break;
                }
                (left, right) = next;
            }
            out.push(0.5 * (left + right));
        }
    }
    // An area's edge meets the other ship's "not level with" limit, which
    // reaches `own_s_m` to each side of that bow.
    for (edge, level) in [(a, b), (b, a)] {
        let depth = edge.x_m - level.x_m;
        if depth > 0.0 && depth < edge.r_m && own_s_m > level.s_m {
            let eta = edge.s_m * (1.0 - (depth / edge.r_m).powi(2)).sqrt();
            out.push(edge.y_m - eta);
            out.push(edge.y_m + eta);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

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
        let ys = boundary_crossings(
            &area_at(300.0, 0.0),
            &area_at(300.0, 150.0),
            110.0,
            |_, _| false,
        );
        assert!((ys[0] - 75.0).abs() < 1e-9, "{ys:?}");
    }

    #[test]
    fn crossing_of_two_areas_at_different_x_is_where_their_bounds_meet() {
        // r 200, s 110; one bow at (300, 0), the other 50 m further back at
        // (250, 150). Their edges overlap across 40–110 m and cross where
        // 300 − 200 √(1 − (y/110)²) = 250 − 200 √(1 − ((y − 150)/110)²):
        // y = 60.7029 m (solved by hand, by bisection to 1e-12), the bound
        // there 133.2106 m, well off the overlap's middle (75 m).
        let (a, b) = (area_at(300.0, 0.0), area_at(250.0, 150.0));
        for (lo, hi) in [(a, b), (b, a)] {
            let ys = boundary_crossings(&lo, &hi, 110.0, |_, _| false);
            assert!((ys[0] - 60.702_902).abs() < 1e-6, "{ys:?}");
            let bound_m = a.max_follower_bow_x_m(ys[0], 0.0);
            assert!((bound_m - 133.210_603).abs() < 1e-5, "{bound_m}");
        }
    }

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

    fn entering(s_m: f64) -> Ship {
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

    fn near(x_m: f64, y_m: f64) -> NearShip {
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

    /// The same search with every bound a scan of all ships and every
    /// crossing searched for: the algorithm the index replaced, kept as its
    /// oracle.
    fn earliest_by_scan(
        planner: &EntryPlanner,
        ship: &Ship,
        near: &[NearShip],
        t1_s: f64,
    ) -> (f64, Opening) {
        let index = NearIndex::new(near, ship.s_m);
        planner.earliest(
            ship,
            &index,
            |y_m| opening(near, y_m, ship.s_m, t1_s),
            false,
        )
    }

    #[test]
    fn a_ship_within_the_window_but_beyond_both_semi_axes_sets_no_bound() {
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
        assert_eq!(index.binding(100.0, 80.0), (f64::INFINITY, 0.0));
        assert_eq!(binding(&near, 100.0, 80.0), (f64::INFINITY, 0.0));
        // 70 m across it binds, at its edge: 50 − 160 √(1 − (70/80)²).
        let (bound_m, speed_mps) = index.binding(70.0, 80.0);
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
            let sizes = [(160.0, 80.0), (200.0, 100.0), (240.0, 120.0)];
            let near: Vec<NearShip> = ships
                .iter()
                .map(|&(x, y, size, v)| NearShip {
                    area: PlacedArea {
                        x_m: x as f64 * 10.0,
                        y_m: y as f64 * 10.0,
                        r_m: sizes[size].0,
                        s_m: sizes[size].1,
                    },
                    speed_mps: v as f64,
                })
                .collect();
            let ship = entering(sizes[own].1);
            let planner = EntryPlanner::new(EntryPolicy::Earliest, 500.0, Vec::new(), None);
            let index = NearIndex::new(&near, ship.s_m);
            for y_m in [y_probe, (y_probe / 10.0).round() * 10.0] {
                let fast = index.binding(y_m, ship.s_m);
                let scan = binding(&near, y_m, ship.s_m);
                proptest::prop_assert_eq!(fast.0.to_bits(), scan.0.to_bits());
                proptest::prop_assert_eq!(fast.1.to_bits(), scan.1.to_bits());
            }
            let (y_fast, open_fast) = planner.earliest_indexed(&ship, &near, 60.0);
            let (y_scan, open_scan) = earliest_by_scan(&planner, &ship, &near, 60.0);
            proptest::prop_assert_eq!(y_fast.to_bits(), y_scan.to_bits());
            proptest::prop_assert_eq!(open_fast.bound_m.to_bits(), open_scan.bound_m.to_bits());
            proptest::prop_assert_eq!(
                open_fast.free_since_s.to_bits(),
                open_scan.free_since_s.to_bits()
            );
        }
    }

    #[test]
    fn earliest_takes_a_place_free_already_over_one_nearer_the_bank_that_frees_later() {
        // 500 m wide, band 50–450 m. A ship 205 m in at 50 m (r 200 m, at
        // 5 m/s) holds the starboard band end until its area's edge passes
        // the entrance, 5 m on, at 59 s of a step that ends at 60 s. The
        // port end, 450 m, is as near its bank and free already: it is
        // earlier, so it is taken, although the starboard end is found first.
        let planner = EntryPlanner::new(EntryPolicy::Earliest, 500.0, Vec::new(), None);
        let (y_m, open) = planner.earliest_indexed(&entering(100.0), &[near(205.0, 50.0)], 60.0);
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
        let planner = EntryPlanner::new(EntryPolicy::Earliest, 500.0, Vec::new(), None);
        let ships = [near(10.0, 330.0), near(10.0, 50.0), near(10.0, 450.0)];
        let (y_m, open) = planner.earliest_indexed(&entering(100.0), &ships, 60.0);
        assert_eq!(y_m, 150.0);
        assert_eq!(open.free_since_s, f64::NEG_INFINITY);
        // The mirror image (y → 500 − y) enters at the mirror image, 350 m:
        // now a place s below a bow.
        let mirrored = [near(10.0, 170.0), near(10.0, 450.0), near(10.0, 50.0)];
        let (y_m, _) = planner.earliest_indexed(&entering(100.0), &mirrored, 60.0);
        assert_eq!(y_m, 350.0);
        // Equally near a bank and free as long: the lower y, 150 m, though
        // 350 m is found first (s below the ship at the port clearance).
        let level = [near(10.0, 450.0), near(10.0, 250.0), near(10.0, 50.0)];
        let (y_m, _) = planner.earliest_indexed(&entering(100.0), &level, 60.0);
        assert_eq!(y_m, 150.0);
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

    #[test]
    fn an_area_edge_meets_the_level_limit_of_a_narrower_ship_behind() {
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
            let ys = boundary_crossings(&a, &b, 100.0, |_, _| false);
            assert_eq!(ys.len(), 2, "{ys:?}");
            assert!((ys[0] - (200.0 - eta)).abs() < 1e-9, "{ys:?}");
            assert!((ys[1] - (200.0 + eta)).abs() < 1e-9, "{ys:?}");
        }
        // A ship behind as wide as the entering one sets no such limit.
        assert!(
            boundary_crossings(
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
            assert!(boundary_crossings(&a, &b, 100.0, |_, _| false).is_empty());
        }
    }
}
