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
pub(super) mod tests {
    use super::*;
    use crate::blocking::rule::BOUNDARY_MARGIN_M;
    use crate::sim::engine::entry::{binding, opening};

    /// The search from scratch as written before its candidates were kept
    /// across a step, with every bound a scan of all ships and every
    /// crossing searched for: the oracle of [`EarliestSearch`].
    fn earliest_by_scan(ship: &Ship, near: &[NearShip], t1_s: f64, width_m: f64) -> (f64, Opening) {
        let index = NearIndex::new(near, ship.s_m);
        let mut best = Best::new(width_m);
        let mut consider = |y_m: f64| {
            let y_m = ship.clamp_y_m(y_m);
            best.offer(y_m, opening(near, y_m, ship.s_m, t1_s));
        };
        consider(ship.y_min_m);
        consider(ship.y_max_m);
        for a in near {
            for offset in [a.area.s_m, ship.s_m] {
                consider(a.area.y_m - offset);
                consider(a.area.y_m + offset);
            }
        }
        let reach_m = 2.0 * index.max_s_m;
        for (k, &i) in index.by_y.iter().enumerate() {
            let a = &near[i].area;
            for b in index.by_y[k + 1..]
                .iter()
                .map(|&j| &near[j].area)
                .take_while(|b| b.y_m - a.y_m < reach_m)
            {
                for y_m in crossings(a, b, ship.s_m, |_, _| false) {
                    consider(y_m);
                }
            }
        }
        best.position(ship)
    }

    /// [`boundary_crossings`] as a list.
    fn crossings(
        a: &PlacedArea,
        b: &PlacedArea,
        own_s_m: f64,
        blocked: impl Fn(f64, f64) -> bool,
    ) -> Vec<f64> {
        let mut out = Vec::new();
        boundary_crossings(a, b, own_s_m, blocked, &mut out);
        out
    }

    /// The search from scratch on a 500 m fairway at the step's end 60 s.
    fn earliest(ship: &Ship, near: &[NearShip]) -> (f64, Opening) {
        EarliestSearch::default().find(ship, near, 60.0, 500.0)
    }

    /// Sizes `(r, s)` the proptests draw from.
    const SIZES: [(f64, f64); 3] = [(160.0, 80.0), (200.0, 100.0), (240.0, 120.0)];

    fn drawn(x: u32, y: u32, size: usize, v: u32) -> NearShip {
        NearShip {
            area: PlacedArea {
                x_m: x as f64 * 10.0,
                y_m: y as f64 * 10.0,
                r_m: SIZES[size].0,
                s_m: SIZES[size].1,
            },
            speed_mps: v as f64,
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(512))]
        /// Ships enter one after another within a step, each appended to
        /// the near ships, all within an area's length of the entrance and
        /// moving (so that the bounds bind and the times differ): at every
        /// attempt the search kept across the step
        /// places the ship where the search from scratch does, bit for bit.
        /// Most attempts are for a ship of the same size and band (the
        /// search is then updated); some for another size or band, at
        /// another step's end, or after a wider ship entered (then it starts
        /// again).
        #[test]
        fn the_kept_search_places_as_the_search_from_scratch(
            ships in proptest::collection::vec((0u32..26, 0u32..50, 0usize..3, 1u32..6), 0..30),
            attempts in proptest::collection::vec(
                (0usize..8, 0usize..5, (0u32..3, 0u32..50, 0usize..3, 1u32..6), proptest::bool::ANY),
                1..10,
            ),
        ) {
            let mut near: Vec<NearShip> = ships
                .iter()
                .map(|&(x, y, size, v)| drawn(x, y, size, v))
                .collect();
            let mut search = EarliestSearch::default();
            for (own, step, (x, y, size, v), at_found) in attempts {
                // Five in eight the usual ship, s = 100 m, band 50–450 m.
                let ship = match own {
                    5 => entering(80.0),
                    6 => entering(120.0),
                    7 => Ship { y_min_m: 60.0, y_max_m: 440.0, ..entering(100.0) },
                    _ => entering(100.0),
                };
                let t1_s = if step == 4 { 62.0 } else { 60.0 };
                let (y_kept, open_kept) = search.find(&ship, &near, t1_s, 500.0);
                let (y_scan, open_scan) = earliest_by_scan(&ship, &near, t1_s, 500.0);
                proptest::prop_assert_eq!(y_kept.to_bits(), y_scan.to_bits());
                proptest::prop_assert_eq!(open_kept.bound_m.to_bits(), open_scan.bound_m.to_bits());
                proptest::prop_assert_eq!(
                    open_kept.free_since_s.to_bits(),
                    open_scan.free_since_s.to_bits()
                );
                // The next near ship: where the search put this one, or
                // drawn.
                let mut next = drawn(x, y, size, v);
                if at_found {
                    next.area.y_m = y_kept;
                }
                near.push(next);
            }
        }
    }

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
        let ys = crossings(
            &area_at(300.0, 0.0),
            &area_at(300.0, 150.0),
            110.0,
            |_, _| false,
        );
        assert!((ys[0] - 75.0).abs() < 1e-9, "{ys:?}");
    }

    #[test]
    fn two_areas_at_different_x_cross_where_their_bounds_meet() {
        // r 200, s 110; one bow at (300, 0), the other 50 m further back at
        // (250, 150). Their edges overlap across 40–110 m and cross where
        // 300 − 200 √(1 − (y/110)²) = 250 − 200 √(1 − ((y − 150)/110)²):
        // y = 60.7029 m (solved by hand, by bisection to 1e-12), the bound
        // there 133.2106 m, well off the overlap's middle (75 m).
        let (a, b) = (area_at(300.0, 0.0), area_at(250.0, 150.0));
        for (lo, hi) in [(a, b), (b, a)] {
            let ys = crossings(&lo, &hi, 110.0, |_, _| false);
            assert!((ys[0] - 60.702_902).abs() < 1e-6, "{ys:?}");
            let bound_m = a.max_follower_bow_x_m(ys[0], 0.0);
            assert!((bound_m - 133.210_603).abs() < 1e-5, "{bound_m}");
        }
    }

    pub(in crate::sim::engine) fn entering(s_m: f64) -> Ship {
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

    pub(in crate::sim::engine) fn near(x_m: f64, y_m: f64) -> NearShip {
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

    #[test]
    fn a_ship_beyond_both_semi_axes_sets_no_bound() {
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
        assert_eq!(index.binding(&near, 100.0, 80.0), (f64::INFINITY, 0.0));
        assert_eq!(binding(&near, 100.0, 80.0), (f64::INFINITY, 0.0));
        // 70 m across it binds, at its edge: 50 − 160 √(1 − (70/80)²).
        let (bound_m, speed_mps) = index.binding(&near, 70.0, 80.0);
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
            let near: Vec<NearShip> = ships
                .iter()
                .map(|&(x, y, size, v)| drawn(x, y, size, v))
                .collect();
            let ship = entering(SIZES[own].1);
            let index = NearIndex::new(&near, ship.s_m);
            for y_m in [y_probe, (y_probe / 10.0).round() * 10.0] {
                let fast = index.binding(&near, y_m, ship.s_m);
                let scan = binding(&near, y_m, ship.s_m);
                proptest::prop_assert_eq!(fast.0.to_bits(), scan.0.to_bits());
                proptest::prop_assert_eq!(fast.1.to_bits(), scan.1.to_bits());
            }
            let (y_fast, open_fast) = EarliestSearch::default().find(&ship, &near, 60.0, 500.0);
            let (y_scan, open_scan) = earliest_by_scan(&ship, &near, 60.0, 500.0);
            proptest::prop_assert_eq!(y_fast.to_bits(), y_scan.to_bits());
            proptest::prop_assert_eq!(open_fast.bound_m.to_bits(), open_scan.bound_m.to_bits());
            proptest::prop_assert_eq!(
                open_fast.free_since_s.to_bits(),
                open_scan.free_since_s.to_bits()
            );
        }
    }

    #[test]
    fn a_ship_placed_level_with_a_binding_one_keeps_its_speed() {
        // A band of one y, 50 m. One ship 205 m in at 50 m, at 5 m/s, holds
        // it until its edge passes the entrance, at 59 s of a step that
        // ends at 60 s. Then one is placed at the same place at 1 m/s: the
        // bound is the same, and ties go to the ship first in `near`, so
        // the position stays free from 59 s (not 55 s) for the search kept
        // across the step as for the one from scratch.
        let ship = Ship {
            y_max_m: 50.0,
            ..entering(100.0)
        };
        let mut near = vec![near(205.0, 50.0)];
        let mut search = EarliestSearch::default();
        let first = search.find(&ship, &near, 60.0, 500.0);
        assert!((first.1.free_since_s - 59.0).abs() < 1e-6, "{first:?}");
        near.push(NearShip {
            speed_mps: 1.0,
            ..near[0]
        });
        let kept = search.find(&ship, &near, 60.0, 500.0);
        assert_eq!(kept, first);
        assert_eq!(earliest_by_scan(&ship, &near, 60.0, 500.0), first);
    }

    #[test]
    fn a_place_whose_bound_is_the_entrance_line_itself_is_taken() {
        // A band of one y, 250 m, for a ship of s 200 m. A ship with its bow
        // at the margin, 1e-6 m in, 150 m across (beyond its own s, 100 m,
        // within the entering ship's): the entering bow may not draw level,
        // so its bound is 1e-6 − 1e-6 = 0 exactly, the entrance line. That
        // place is taken, on the line, free from the step's end.
        let ship = Ship {
            y_min_m: 250.0,
            y_max_m: 250.0,
            ..entering(200.0)
        };
        let near = [NearShip {
            area: PlacedArea {
                x_m: BOUNDARY_MARGIN_M,
                y_m: 400.0,
                r_m: 200.0,
                s_m: 100.0,
            },
            speed_mps: 5.0,
        }];
        let (y_m, open) = earliest(&ship, &near);
        assert_eq!((y_m, open.bound_m, open.free_since_s), (250.0, 0.0, 60.0));
        assert_eq!(earliest_by_scan(&ship, &near, 60.0, 500.0), (y_m, open));
    }

    #[test]
    fn where_no_place_is_free_the_bound_lies_behind_the_line() {
        // A band of one y, 50 m, held by a ship 10 m in there: the search
        // reports the band's lower end with a bound behind the line, so
        // that the ship waits (it is not placed on the line).
        let ship = Ship {
            y_max_m: 50.0,
            ..entering(100.0)
        };
        let (y_m, open) = earliest(&ship, &[near(10.0, 50.0)]);
        assert_eq!((y_m, open.free_since_s), (50.0, f64::INFINITY));
        assert!(open.bound_m < 0.0, "{open:?}");
    }

    #[test]
    fn the_search_restarts_when_more_or_wider_ships_come_near() {
        // Two ships 10 m in at the band's ends: 150 m (s from the lower
        // one) is free already and nearest a bank.
        let ship = entering(100.0);
        let mut search = EarliestSearch::default();
        search.find(&ship, &[], 60.0, 500.0);
        let two = [near(10.0, 50.0), near(10.0, 450.0)];
        let found = search.find(&ship, &two, 60.0, 500.0);
        assert_eq!((found.0, found.1.free_since_s), (150.0, f64::NEG_INFINITY));
        assert_eq!(found, earliest_by_scan(&ship, &two, 60.0, 500.0));
        // One ship wider than any before, 10 m in mid-fairway (s 300 m,
        // r 600 m): it holds the whole band, and nothing is free.
        let mut search = EarliestSearch::default();
        search.find(&ship, &[], 60.0, 500.0);
        let wide = [NearShip {
            area: PlacedArea {
                x_m: 10.0,
                y_m: 250.0,
                r_m: 600.0,
                s_m: 300.0,
            },
            speed_mps: 5.0,
        }];
        let found = search.find(&ship, &wide, 60.0, 500.0);
        assert!(found.1.bound_m < 0.0, "{found:?}");
        assert_eq!(found, earliest_by_scan(&ship, &wide, 60.0, 500.0));
    }

    #[test]
    fn a_crossing_with_a_ship_at_y_zero_is_kept_across_the_step() {
        // Equal areas (r 200, s 100 m) 300 m in at y 0 and 150 m, the
        // second placed after the first; band 60–90 m. The best place is
        // their crossing, midway at 75 m: bound 300 − 200 √(1 − 0.75²) =
        // 167.7124 m, free since 60 − 167.7124 / 5 = 26.4575 s.
        let ship = Ship {
            y_min_m: 60.0,
            y_max_m: 90.0,
            ..entering(100.0)
        };
        let a = NearShip {
            area: PlacedArea {
                x_m: 300.0,
                y_m: 0.0,
                r_m: 200.0,
                s_m: 100.0,
            },
            speed_mps: 5.0,
        };
        let b = NearShip {
            area: PlacedArea {
                y_m: 150.0,
                ..a.area
            },
            ..a
        };
        let mut search = EarliestSearch::default();
        search.find(&ship, &[a], 60.0, 500.0);
        let (y_m, open) = search.find(&ship, &[a, b], 60.0, 500.0);
        assert!((y_m - 75.0).abs() < 1e-9, "{y_m}");
        assert!((open.bound_m - 167.712_43).abs() < 1e-5, "{open:?}");
        assert!((open.free_since_s - 26.457_51).abs() < 1e-5, "{open:?}");
        assert_eq!((y_m, open), earliest_by_scan(&ship, &[a, b], 60.0, 500.0));
    }

    #[test]
    fn a_crossing_next_to_the_lower_centre_is_found() {
        // r 200, s 100 m; bows at (300, 0) and (273.49, 50): the edges
        // cross where 300 − 200 √(1 − (y/100)²) = 273.49 − 200 √(1 −
        // ((y − 50)/100)²), at y = 0.2470 m (both sides 100.0006 m), just
        // above the lower centre.
        let lo = PlacedArea {
            s_m: 100.0,
            ..area_at(300.0, 0.0)
        };
        let hi = PlacedArea {
            s_m: 100.0,
            ..area_at(273.49, 50.0)
        };
        let ys = crossings(&lo, &hi, 100.0, |_, _| false);
        assert_eq!(ys.len(), 1, "{ys:?}");
        assert!((ys[0] - 0.247_031).abs() < 1e-5, "{ys:?}");
    }

    #[test]
    fn earliest_takes_a_free_place_over_one_that_frees_later() {
        // 500 m wide, band 50–450 m. A ship 205 m in at 50 m (r 200 m, at
        // 5 m/s) holds the starboard band end until its area's edge passes
        // the entrance, 5 m on, at 59 s of a step that ends at 60 s. The
        // port end, 450 m, is as near its bank and free already: it is
        // earlier, so it is taken, although the starboard end is found first.
        let (y_m, open) = earliest(&entering(100.0), &[near(205.0, 50.0)]);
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
        let ships = [near(10.0, 330.0), near(10.0, 50.0), near(10.0, 450.0)];
        let (y_m, open) = earliest(&entering(100.0), &ships);
        assert_eq!(y_m, 150.0);
        assert_eq!(open.free_since_s, f64::NEG_INFINITY);
        // The mirror image (y → 500 − y) enters at the mirror image, 350 m:
        // now a place s below a bow.
        let mirrored = [near(10.0, 170.0), near(10.0, 450.0), near(10.0, 50.0)];
        let (y_m, _) = earliest(&entering(100.0), &mirrored);
        assert_eq!(y_m, 350.0);
        // Equally near a bank and free as long: the lower y, 150 m, though
        // 350 m is found first (s below the ship at the port clearance).
        let level = [near(10.0, 450.0), near(10.0, 250.0), near(10.0, 50.0)];
        let (y_m, _) = earliest(&entering(100.0), &level);
        assert_eq!(y_m, 150.0);
    }

    #[test]
    fn an_area_edge_meets_a_narrower_ships_level_limit() {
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
            let ys = crossings(&a, &b, 100.0, |_, _| false);
            assert_eq!(ys.len(), 2, "{ys:?}");
            assert!((ys[0] - (200.0 - eta)).abs() < 1e-9, "{ys:?}");
            assert!((ys[1] - (200.0 + eta)).abs() < 1e-9, "{ys:?}");
        }
        // A ship behind as wide as the entering one sets no such limit.
        assert!(
            crossings(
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
            assert!(crossings(&a, &b, 100.0, |_, _| false).is_empty());
        }
    }
}
