//! Broad phase: a uniform grid over the fairway, rebuilt each step by a
//! counting sort (O(N)). Each cell holds compact copies of its ships' bows
//! and areas, so a query reads contiguous memory; a ship's copy is updated in
//! place when it moves, so ships ahead are seen where they are now. A query
//! visits only the cells that overlap a rectangle, so the cost per ship does
//! not grow with the number of ships.

use crate::blocking::rule::PlacedArea;
use crate::fleet::ship::Ship;

/// A ship as the grid holds it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GridItem {
    /// Bow x, m (current).
    pub x_m: f64,
    /// Bow y, m (current).
    pub y_m: f64,
    /// Semi-axis along the course, m.
    pub r_m: f64,
    /// Semi-axis across the course, m.
    pub s_m: f64,
    /// Index of the ship in the engine's list.
    pub index: u32,
    /// The cell the ship was bucketed in at the last rebuild.
    pub cell: u32,
}

impl GridItem {
    /// The item's blocking area.
    pub fn area(&self) -> PlacedArea {
        PlacedArea {
            x_m: self.x_m,
            y_m: self.y_m,
            r_m: self.r_m,
            s_m: self.s_m,
        }
    }
}

/// Rows of cells per largest area across (cells are one largest area long).
/// A query's rectangle is about two areas across; in rows of a third of an
/// area it covers a sixth of its width more beyond it, against half in rows
/// of a whole area, and so visits fewer ships. Measured against whole
/// cells: thirds across are as fast as halves on wide fairways and do not
/// slow the narrow Keihin canal, where halves did; cells cut along too
/// were slower.
pub const ROWS_PER_AREA: usize = 3;

/// Ships bucketed by the cell of their position at the last rebuild.
#[derive(Debug, Clone, Default)]
pub struct Grid {
    y0_m: f64,
    inv_cell_x: f64,
    inv_cell_y: f64,
    cells_x: usize,
    cells_y: usize,
    /// The last column and the last row, as `f64`: ships beyond the grid
    /// fall in them.
    last_column: f64,
    last_row: f64,
    /// `starts[c]..starts[c + 1]` indexes `items` for cell `c` (one more
    /// entry at the end serves the rebuild).
    starts: Vec<u32>,
    items: Vec<GridItem>,
    /// Slot in `items` of each ship index.
    slot_of: Vec<u32>,
    /// Cell of each ship: scratch kept between rebuilds.
    cell_of: Vec<u32>,
}

impl Grid {
    /// A grid over `[0, length_m] × [0, width_m]` for areas of at most
    /// `area_x_m × area_y_m` (clamped to at least 1 m): cells of
    /// `area_x_m` along and a [`ROWS_PER_AREA`]-th of `area_y_m` across.
    pub fn new(length_m: f64, width_m: f64, area_x_m: f64, area_y_m: f64) -> Self {
        let cell_x_m = area_x_m.max(1.0);
        let cell_y_m = area_y_m.max(1.0) / ROWS_PER_AREA as f64;
        let cells_x = (length_m / cell_x_m).ceil().max(1.0) as usize + 1;
        let cells_y = (width_m / cell_y_m).ceil().max(1.0) as usize + 1;
        Self {
            inv_cell_x: 1.0 / cell_x_m,
            inv_cell_y: 1.0 / cell_y_m,
            cells_x,
            cells_y,
            last_column: (cells_x - 1) as f64,
            last_row: (cells_y - 1) as f64,
            starts: vec![0; cells_x * cells_y + 2],
            ..Self::default()
        }
    }

    // A position past the last cell is clamped to it in `f64`, before the
    // conversion; `as u32` saturates negative values to 0, the first cell.
    // The counts of columns and of rows fit in a `u32` (the domain's
    // longest fairway is 10⁶ one-metre cells, its widest 3·10⁵ rows). A
    // position that is NaN, which no ship has, would fall in the last cell.
    fn column(&self, x_m: f64) -> usize {
        at_most(x_m * self.inv_cell_x, self.last_column) as u32 as usize
    }

    fn row(&self, y_m: f64) -> usize {
        at_most((y_m - self.y0_m) * self.inv_cell_y, self.last_row) as u32 as usize
    }

    /// The cell of a bow at `(x_m, y_m)`.
    fn cell(&self, x_m: f64, y_m: f64) -> u32 {
        (self.column(x_m) * self.cells_y + self.row(y_m)) as u32
    }

    /// The same grid over `[0, length_m] × [y0_m, y0_m + width_m]`: for a
    /// waterway whose `y` runs below 0 where it is wider than at the
    /// entrance.
    pub fn from_y_m(mut self, y0_m: f64) -> Self {
        self.y0_m = y0_m;
        self
    }

    /// Re-buckets every ship by its current position.
    pub fn rebuild(&mut self, ships: &[Ship]) {
        self.starts.fill(0);
        // The cells first, in one pass that only reads the grid's fields
        // (the list is taken out of the grid for it, and put back at the
        // end); then the counts, from the compact list.
        let mut cell_of = std::mem::take(&mut self.cell_of);
        cell_of.clear();
        cell_of.extend(ships.iter().map(|ship| self.cell(ship.x_m, ship.y_m)));
        // Disjoint borrows: the stores below cannot alias each other or the
        // grid's own fields, so nothing is reloaded per ship.
        let (starts, items, slot_of) = (&mut self.starts, &mut self.items, &mut self.slot_of);
        for &c in &cell_of {
            starts[c as usize + 2] += 1;
        }
        // A running total of the counts. Counted one cell up, the sums put
        // the start of cell `c` at `starts[c + 1]`: the cursor that fills
        // it, which ends at its end, the start of the next.
        let mut total = 0;
        for start in starts.iter_mut() {
            total += *start;
            *start = total;
        }
        items.resize(ships.len(), GridItem::default());
        slot_of.resize(ships.len(), 0);
        for (i, (ship, &cell)) in ships.iter().zip(&cell_of).enumerate() {
            let cursor = &mut starts[cell as usize + 1];
            let slot = *cursor;
            *cursor += 1;
            items[slot as usize] = GridItem {
                x_m: ship.x_m,
                y_m: ship.y_m,
                r_m: ship.r_m,
                s_m: ship.s_m,
                index: i as u32,
                cell,
            };
            slot_of[i] = slot;
        }
        self.cell_of = cell_of;
    }

    /// Moves ship `index`'s copy to its new position (its cell stays the
    /// one of the last rebuild; queries allow for the difference).
    pub fn update(&mut self, index: usize, x_m: f64, y_m: f64) {
        let item = &mut self.items[self.slot_of[index] as usize];
        item.x_m = x_m;
        item.y_m = y_m;
    }

    /// Calls `visit(item)` for every ship whose cell (at the last rebuild)
    /// overlaps `[x0, x1] × [y0, y1]`. It may visit ships outside the
    /// rectangle; callers test exactly.
    pub fn for_each_near(
        &self,
        x0: f64,
        x1: f64,
        y0: f64,
        y1: f64,
        mut visit: impl FnMut(&GridItem),
    ) {
        self.for_each_run_near(x0, x1, y0, y1, |run| run.iter().for_each(&mut visit));
    }

    /// The ships [`Grid::for_each_near`] visits, as the runs of `items`
    /// they are stored in: one per column of cells.
    #[inline(always)]
    pub fn for_each_run_near(
        &self,
        x0: f64,
        x1: f64,
        y0: f64,
        y1: f64,
        mut visit: impl FnMut(&[GridItem]),
    ) {
        let (cy0, cy1) = (self.row(y0), self.row(y1));
        for cx in self.column(x0)..self.column(x1) + 1 {
            let first = self.starts[cx * self.cells_y + cy0] as usize;
            let last = self.starts[cx * self.cells_y + cy1 + 1] as usize;
            visit(&self.items[first..last]);
        }
    }
}

/// `value`, or `limit` where `value` is not below it.
#[inline(always)]
fn at_most(value: f64, limit: f64) -> f64 {
    if value < limit { value } else { limit }
}

impl Grid {
    /// The sum of `value(a, b)` over every unordered pair of ships whose
    /// cells lie in the same or the next column and at most
    /// [`ROWS_PER_AREA`] rows apart, each pair once: with cells of an area
    /// along and that fraction of one across, every pair that could
    /// intrude is among them. The audits' counts.
    ///
    /// Each ship is paired with the ships after it in its column up to
    /// `ROWS_PER_AREA` rows above it, and with those of the next column up
    /// to that many rows either way: half the neighbourhood, so each pair
    /// is taken once. Cells are stored column by column, so both sets are
    /// one contiguous run of `items` each, and empty cells cost nothing.
    pub fn sum_over_neighbour_pairs(
        &self,
        mut value: impl FnMut(&GridItem, &GridItem) -> u64,
    ) -> u64 {
        let cells_y = self.cells_y;
        let k = ROWS_PER_AREA;
        let items = &self.items[..];
        let mut sum = 0;
        // Column by column, so that a ship's row is its cell less the
        // column's first: no division per ship. Each column's offsets
        // (with the next column's first) and the next column's are sliced
        // once; a ship's rows end at most at the slice's end.
        for cx in 0..self.cells_x {
            let base = cx * cells_y;
            let here = &self.starts[base..=base + cells_y];
            let next =
                (cx + 1 < self.cells_x).then(|| &self.starts[base + cells_y..=base + 2 * cells_y]);
            let (first, end) = (here[0] as usize, here[cells_y] as usize);
            for (slot, a) in (first..end).zip(&items[first..end]) {
                let cy = a.cell as usize - base;
                let (lo, past) = (cy.saturating_sub(k), (cy + k + 1).min(cells_y));
                // This column after `a`, up to `k` rows above it.
                for b in &items[slot + 1..here[past] as usize] {
                    sum += value(a, b);
                }
                if let Some(next) = next {
                    for b in &items[next[lo] as usize..next[past] as usize] {
                        sum += value(a, b);
                    }
                }
            }
        }
        sum
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ship_at(x_m: f64, y_m: f64) -> Ship {
        Ship {
            id: 0,
            x_m,
            y_m,
            speed_mps: 0.0,
            desired_speed_mps: 0.0,
            lpp_m: 25.0,
            loa_m: 27.8,
            breadth_m: 6.0,
            r_m: 200.0,
            s_m: 110.0,
            y_min_m: 0.0,
            y_max_m: 1000.0,
            bank_clearance_m: 0.0,
            merge_y_m: None,
            entered_s: 0.0,
            steering: Default::default(),
        }
    }

    fn found(grid: &Grid, ships: &[Ship], (x0, x1, y0, y1): (f64, f64, f64, f64)) -> Vec<usize> {
        let mut found = Vec::new();
        grid.for_each_near(x0, x1, y0, y1, |item| {
            if (x0..=x1).contains(&item.x_m) && (y0..=y1).contains(&item.y_m) {
                assert_eq!(ships[item.index as usize].x_m, item.x_m);
                found.push(item.index as usize);
            }
        });
        found.sort();
        found
    }

    #[test]
    fn neighbour_pairs_are_each_pair_of_nearby_ships_once() {
        let mut ships: Vec<Ship> = (0..250)
            .map(|k| ship_at((k * 37 % 500) as f64 * 10.0, (k * 53 % 100) as f64 * 10.0))
            .collect();
        // Two ships beyond the grid's far corner, clamped into its last cell.
        ships.extend([ship_at(6000.0, 5000.0), ship_at(6050.0, 5020.0)]);
        // Pairs at the edges of a neighbourhood (rows of 36.7 m): three
        // rows apart and 85 m across, up and down into the next column,
        // and in the same column.
        ships.extend([ship_at(2190.0, 30.0), ship_at(2210.0, 115.0)]);
        ships.extend([ship_at(2590.0, 115.0), ship_at(2610.0, 30.0)]);
        ships.extend([ship_at(3010.0, 30.0), ship_at(3020.0, 115.0)]);
        // And a pair across into the last column.
        ships.extend([ship_at(4990.0, 500.0), ship_at(5010.0, 520.0)]);
        let mut grid = Grid::new(5000.0, 1000.0, 200.0, 110.0);
        grid.rebuild(&ships);
        let mut pairs = Vec::new();
        grid.sum_over_neighbour_pairs(|a, b| {
            let (i, j) = (a.index.min(b.index), a.index.max(b.index));
            pairs.push((i, j));
            0
        });
        let n = pairs.len();
        pairs.sort();
        pairs.dedup();
        assert_eq!(pairs.len(), n, "a pair was visited twice");
        assert!(
            pairs.iter().all(|(i, j)| i != j),
            "a ship paired with itself"
        );
        // Only pairs at most a column and `ROWS_PER_AREA` rows apart are
        // visited, the cells 200 m long and a `ROWS_PER_AREA`-th of 110 m
        // across, the last row and column holding every ship beyond.
        let k = ROWS_PER_AREA as f64;
        let (cell_x_m, cell_y_m) = (200.0f64, 110.0 / k);
        let (last_x, last_y) = ((5000.0 / cell_x_m).ceil(), (1000.0 / cell_y_m).ceil());
        let cell = |s: &Ship| {
            let (cx, cy) = ((s.x_m / cell_x_m).floor(), (s.y_m / cell_y_m).floor());
            (cx.min(last_x), cy.min(last_y))
        };
        for &(i, j) in &pairs {
            let ((ax, ay), (bx, by)) = (cell(&ships[i as usize]), cell(&ships[j as usize]));
            assert!((ax - bx).abs() <= 1.0 && (ay - by).abs() <= k, "{i} {j}");
        }
        // Every pair closer than an area in each direction is among them,
        // and a sample this dense has more such pairs than ships.
        let mut close = 0;
        for i in 0..ships.len() {
            for j in i + 1..ships.len() {
                let (a, b) = (&ships[i], &ships[j]);
                if (a.x_m - b.x_m).abs() < 200.0 && (a.y_m - b.y_m).abs() < 110.0 {
                    close += 1;
                    assert!(
                        pairs.binary_search(&(i as u32, j as u32)).is_ok(),
                        "{i} {j}"
                    );
                }
            }
        }
        assert!(close > ships.len(), "{close}");
        assert!(n > close, "{n} {close}");
    }

    #[test]
    fn query_finds_exactly_the_ships_a_brute_force_scan_finds() {
        let mut ships: Vec<Ship> = (0..200)
            .map(|k| ship_at((k * 37 % 1000) as f64 * 5.0, (k * 53 % 100) as f64 * 10.0))
            .collect();
        let mut grid = Grid::new(5000.0, 1000.0, 200.0, 110.0);
        grid.rebuild(&ships);
        let rect = (1200.0, 1900.0, 250.0, 610.0);
        let brute = |ships: &[Ship]| -> Vec<usize> {
            (0..ships.len())
                .filter(|&i| {
                    (rect.0..=rect.1).contains(&ships[i].x_m)
                        && (rect.2..=rect.3).contains(&ships[i].y_m)
                })
                .collect()
        };
        assert_eq!(found(&grid, &ships, rect), brute(&ships));
        assert!(!brute(&ships).is_empty());
        // A small move is seen through `update` without a rebuild.
        let moved = brute(&ships)[0];
        ships[moved].x_m += 3.0;
        grid.update(moved, ships[moved].x_m, ships[moved].y_m);
        assert_eq!(found(&grid, &ships, rect), brute(&ships));
    }
}
