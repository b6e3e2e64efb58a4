//! The `earliest` entry policy's search (`docs/simulator.md` §4): the
//! lateral position at the entrance that has been free the longest by the
//! end of the step, ties to the nearer bank, then to the lower `y`.
//!
//! The bound at the entrance is a minimum of convex curves, one per ship
//! near it, so its best positions lie among a few candidates: the band
//! ends, the edges of each area, and the crossings of neighbouring area
//! boundaries. [`EarliestSearch`] finds them once per step, with the bound
//! and binding speed at each through an index sorted across the fairway
//! ([`NearIndex`]), and keeps them as ships enter in the same step: a ship
//! just placed is the last near ship, so it changes the bound at a
//! candidate only where its own bound is lower, and adds only its own
//! edges and its crossings with the ships within reach across. The
//! position chosen is the one the search from scratch finds, bit for bit
//! (the unit tests keep that search as the oracle).

use std::cmp::Ordering;

use super::entry::{NearShip, Opening, opening_from};
use crate::blocking::rule::PlacedArea;
use crate::fleet::ship::Ship;

/// The ships near the entrance sorted across the fairway, so that the bound
/// at a lateral position reads only the ships whose areas or level limits
/// reach it: `O(log k)` plus those few, instead of all `k`. It finds the
/// same binding ship as [`super::entry::binding`], bit for bit: the smallest
/// bound, ties to the ship first in `near`.
#[derive(Debug, Clone, Default)]
pub(super) struct NearIndex {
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

impl NearIndex {
    /// The index of `near` for an entering ship of semi-axis `own_s_m`.
    #[cfg(test)]
    fn new(near: &[NearShip], own_s_m: f64) -> Self {
        let mut index = Self::default();
        index.rebuild(near, own_s_m);
        index
    }

    /// Re-indexes `near`, keeping the allocations.
    fn rebuild(&mut self, near: &[NearShip], own_s_m: f64) {
        self.by_y.clear();
        self.by_y.extend(0..near.len());
        self.by_y
            .sort_by(|&a, &b| near[a].area.y_m.total_cmp(&near[b].area.y_m));
        self.ys_m.clear();
        self.ys_m
            .extend(self.by_y.iter().map(|&i| near[i].area.y_m));
        self.max_s_m = near.iter().map(|n| n.area.s_m).fold(own_s_m, f64::max);
        self.window_m = self.max_s_m * (1.0 + 1e-9) + 1e-6;
    }

    /// How many ships it holds.
    fn len(&self) -> usize {
        self.by_y.len()
    }

    /// Adds the last ship of `near` (the one just appended), as
    /// [`NearIndex::new`] would order it: after every ship of equal `y`.
    /// The caller keeps `max_s_m`: the ship is no wider. Returns its
    /// place in the order of `y`.
    fn push_last(&mut self, near: &[NearShip]) -> usize {
        let i = near.len() - 1;
        let y_m = near[i].area.y_m;
        let at = self
            .ys_m
            .partition_point(|y| y.total_cmp(&y_m) != Ordering::Greater);
        self.by_y.insert(at, i);
        self.ys_m.insert(at, y_m);
        at
    }

    /// Indices into `near` of the ships within the window of `[from_m, to_m]`.
    fn within(&self, from_m: f64, to_m: f64) -> &[usize] {
        let first = self.ys_m.partition_point(|&y| y < from_m - self.window_m);
        let last = self.ys_m.partition_point(|&y| y <= to_m + self.window_m);
        &self.by_y[first..last]
    }

    /// [`super::entry::binding`] over the ships within the window of `y_m`.
    fn binding(&self, near: &[NearShip], y_m: f64, own_s_m: f64) -> (f64, f64) {
        let mut bound_m = f64::INFINITY;
        let mut first = usize::MAX;
        let mut speed_mps = 0.0;
        for &i in self.within(y_m, y_m) {
            let ship = &near[i];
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
    fn blocks_all(&self, near: &[NearShip], from_m: f64, to_m: f64) -> bool {
        self.within(from_m, to_m).iter().any(|&i| {
            let area = &near[i].area;
            area.max_follower_bow_x_m(from_m, 0.0) < 0.0
                && area.max_follower_bow_x_m(to_m, 0.0) < 0.0
        })
    }
}

/// The best position offered so far: free the earliest (to within 1 ns),
/// then nearer a bank (to within 1 nm), then the lower `y`. Positions whose
/// bound lies behind the entrance line are not taken. The order of the
/// offers matters where the tolerances chain, so every search offers its
/// candidates in one order: band ends, areas' edges in the order of
/// `near`, crossings in the order of `y`.
struct Best {
    width_m: f64,
    best: Option<(f64, Opening)>,
}

impl Best {
    fn new(width_m: f64) -> Self {
        Self {
            width_m,
            best: None,
        }
    }

    fn offer(&mut self, y_m: f64, open: Opening) {
        if open.bound_m < 0.0 {
            return;
        }
        let better = match self.best {
            None => true,
            Some((best_y, best_open)) => {
                let dt = open.free_since_s - best_open.free_since_s;
                let same_time = dt.abs() <= 1e-9
                    || (open.free_since_s.is_infinite() && best_open.free_since_s.is_infinite());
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
            self.best = Some((y_m, open));
        }
    }

    /// The best position, or, when none can enter, the band's lower end
    /// with a bound behind the line.
    fn position(self, ship: &Ship) -> (f64, Opening) {
        self.best.unwrap_or((
            ship.y_min_m,
            Opening {
                bound_m: -1.0,
                free_since_s: f64::INFINITY,
            },
        ))
    }
}

/// A candidate position (clamped to the band) with the opening that the
/// bound there leaves.
#[derive(Debug, Clone, Copy)]
struct Candidate {
    y_m: f64,
    open: Opening,
}

impl Candidate {
    fn new(y_m: f64, binding: (f64, f64), t1_s: f64) -> Self {
        Self {
            y_m,
            open: opening_from(binding, t1_s),
        }
    }

    /// Takes in the ship just appended to `near`: it binds only where its
    /// bound is below every earlier ship's (ties go to the ship first in
    /// `near`).
    fn include(&mut self, ship: &NearShip, own_s_m: f64, t1_s: f64) {
        let b = ship.area.max_follower_bow_x_m(self.y_m, own_s_m);
        if b < self.open.bound_m {
            *self = Self::new(self.y_m, (b, ship.speed_mps), t1_s);
        }
    }
}

/// What one search was made for: the step's end, the entering ship's `s`
/// and band, as bits.
type Key = [u64; 4];

fn key_of(ship: &Ship, t1_s: f64) -> Key {
    [
        t1_s.to_bits(),
        ship.s_m.to_bits(),
        ship.y_min_m.to_bits(),
        ship.y_max_m.to_bits(),
    ]
}

/// The candidates of the last search with their bounds, kept while ships
/// enter during one step. Candidates already behind the entrance line are
/// dropped (bounds only fall as ships are added).
#[derive(Debug, Clone, Default)]
pub(super) struct EarliestSearch {
    key: Option<Key>,
    index: NearIndex,
    band: Vec<Candidate>,
    edges: Vec<Candidate>,
    /// One list per near ship in the order of `y`: the crossings of its
    /// boundary with those of the ships after it in that order, each
    /// tagged with that ship's `y`, in the order of the ships.
    crossings: Vec<Vec<(f64, Candidate)>>,
    /// Scratch lists, kept for their allocations.
    ys_m: Vec<f64>,
    found: Vec<(f64, Candidate)>,
}

impl EarliestSearch {
    /// The earliest-free position for `ship` by the end of the step at
    /// `t1_s` on a fairway `width_m` wide. Within one step (one `t1_s`)
    /// `near` may only grow, by the ships placed, appended.
    pub(super) fn find(
        &mut self,
        ship: &Ship,
        near: &[NearShip],
        t1_s: f64,
        width_m: f64,
    ) -> (f64, Opening) {
        let key = key_of(ship, t1_s);
        let extends = self.key == Some(key)
            && near.len() == self.index.len() + 1
            && near[near.len() - 1].area.s_m <= self.index.max_s_m;
        if extends {
            self.add_last(ship, near, t1_s);
        } else {
            self.search(ship, near, t1_s);
            self.key = Some(key);
        }
        let mut best = Best::new(width_m);
        let crossings = self.crossings.iter().flatten().map(|(_, c)| c);
        for c in self.band.iter().chain(&self.edges).chain(crossings) {
            best.offer(c.y_m, c.open);
        }
        best.position(ship)
    }

    /// The candidate at `y_m` (clamped) through the index, if a bow there
    /// is not behind the entrance line.
    fn candidate(&self, ship: &Ship, near: &[NearShip], y_m: f64, t1_s: f64) -> Option<Candidate> {
        let y_m = ship.clamp_y_m(y_m);
        let c = Candidate::new(y_m, self.index.binding(near, y_m, ship.s_m), t1_s);
        (c.open.bound_m >= 0.0).then_some(c)
    }

    /// Adds the four edge candidates of near ship `a` to `out`.
    fn push_edges(
        &self,
        ship: &Ship,
        near: &[NearShip],
        a: &NearShip,
        t1_s: f64,
        out: &mut Vec<Candidate>,
    ) {
        for offset in [a.area.s_m, ship.s_m] {
            for y_m in [a.area.y_m - offset, a.area.y_m + offset] {
                out.extend(self.candidate(ship, near, y_m, t1_s));
            }
        }
    }

    /// Adds the crossings of `a` and `b` (`a` first in the order of `y`)
    /// to `out`, each tagged with `b`'s `y`; a crossing is not searched for
    /// where one ship holds the whole stretch it could lie in behind the
    /// entrance line (inside the band, so that no clamping moves it out).
    /// `ys_m` is scratch.
    fn push_crossings(
        &self,
        ship: &Ship,
        near: &[NearShip],
        (a, b): (&PlacedArea, &PlacedArea),
        t1_s: f64,
        ys_m: &mut Vec<f64>,
        out: &mut Vec<(f64, Candidate)>,
    ) {
        let blocked = |from_m: f64, to_m: f64| {
            from_m >= ship.y_min_m
                && to_m <= ship.y_max_m
                && self.index.blocks_all(near, from_m, to_m)
        };
        ys_m.clear();
        boundary_crossings(a, b, ship.s_m, blocked, ys_m);
        out.extend(
            ys_m.iter()
                .filter_map(|&y_m| self.candidate(ship, near, y_m, t1_s))
                .map(|c| (b.y_m, c)),
        );
    }

    /// The search from scratch, in the lists of the last one.
    fn search(&mut self, ship: &Ship, near: &[NearShip], t1_s: f64) {
        self.index.rebuild(near, ship.s_m);
        let mut band = std::mem::take(&mut self.band);
        band.clear();
        for y_m in [ship.y_min_m, ship.y_max_m] {
            band.extend(self.candidate(ship, near, y_m, t1_s));
        }
        let mut edges = std::mem::take(&mut self.edges);
        edges.clear();
        for a in near {
            self.push_edges(ship, near, a, t1_s, &mut edges);
        }
        // Pairs of areas can only cross where they overlap across the
        // fairway: in order of y, stop once they are too far apart.
        let reach_m = 2.0 * self.index.max_s_m;
        let mut lists = std::mem::take(&mut self.crossings);
        lists.truncate(near.len());
        lists.resize_with(near.len(), Vec::new);
        let mut ys_m = std::mem::take(&mut self.ys_m);
        let by_y = &self.index.by_y;
        for (k, list) in lists.iter_mut().enumerate() {
            list.clear();
            let a = &near[by_y[k]].area;
            for b in by_y[k + 1..].iter().map(|&j| &near[j].area) {
                if b.y_m - a.y_m >= reach_m {
                    break;
                }
                self.push_crossings(ship, near, (a, b), t1_s, &mut ys_m, list);
            }
        }
        (self.band, self.edges, self.crossings, self.ys_m) = (band, edges, lists, ys_m);
    }

    /// Takes in the ship just appended to `near`.
    fn add_last(&mut self, ship: &Ship, near: &[NearShip], t1_s: f64) {
        let new = near[near.len() - 1];
        let own_s_m = ship.s_m;
        let mut keep = |c: &mut Candidate| {
            c.include(&new, own_s_m, t1_s);
            c.open.bound_m >= 0.0
        };
        self.band.retain_mut(&mut keep);
        self.edges.retain_mut(&mut keep);
        for list in &mut self.crossings {
            list.retain_mut(|(_, c)| keep(c));
        }
        let at = self.index.push_last(near);
        let mut edges = std::mem::take(&mut self.edges);
        self.push_edges(ship, near, &new, t1_s, &mut edges);
        self.edges = edges;
        let reach_m = 2.0 * self.index.max_s_m;
        let b = &new.area;
        let mut ys_m = std::mem::take(&mut self.ys_m);
        let mut found = std::mem::take(&mut self.found);
        // With each ship before it in the order of y and within reach,
        // among that ship's pairs after every ship of its y or lower.
        for k in (0..at).rev() {
            let a = &near[self.index.by_y[k]].area;
            if b.y_m - a.y_m >= reach_m {
                break;
            }
            found.clear();
            self.push_crossings(ship, near, (a, b), t1_s, &mut ys_m, &mut found);
            let list = &mut self.crossings[k];
            let place = list.partition_point(|(y, _)| y.total_cmp(&b.y_m) != Ordering::Greater);
            list.splice(place..place, found.drain(..));
        }
        // Its own pairs with the ships after it.
        let mut own = Vec::new();
        for c in self.index.by_y[at + 1..].iter().map(|&j| &near[j].area) {
            if c.y_m - b.y_m >= reach_m {
                break;
            }
            self.push_crossings(ship, near, (b, c), t1_s, &mut ys_m, &mut own);
        }
        self.crossings.insert(at, own);
        (self.ys_m, self.found) = (ys_m, found);
    }
}

/// Lateral positions where the entry bounds of two areas cross, pushed
/// onto `out`.
/// `blocked(from, to)` tells that no position in `[from, to]` can enter,
/// so that the crossing there is not searched for.
fn boundary_crossings(
    a: &PlacedArea,
    b: &PlacedArea,
    own_s_m: f64,
    blocked: impl Fn(f64, f64) -> bool,
    out: &mut Vec<f64>,
) {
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
}

#[cfg(test)]
pub(super) mod tests;
