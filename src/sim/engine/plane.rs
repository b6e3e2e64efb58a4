//! The blocking rule in the plane, on a fairway that bends
//! (`docs/simulator.md` §7.2).
//!
//! In a bend the engine's curvilinear test is no longer the rule: each
//! ship's area is a half ellipse behind its bow in the plane, turned to the
//! tangent of the centreline there. A move chosen in curvilinear
//! coordinates is therefore checked here, both ways against every
//! neighbour, and cut back until it keeps the rule; standing still always
//! does, because the rule held at the start of the step and each ship ahead
//! that has moved kept this one's bow out of its area.

use super::grid::Grid;
use super::motion::{MotionParams, Move};
use crate::blocking::rule::PlacedArea;
use crate::fleet::ship::Ship;
use crate::geometry::waterway::Waterway;
use crate::model::frame::Heading;

/// Relative margin inside the ellipse below which the plane test counts a
/// bow as inside. Ships that touch (abreast exactly `s` apart, as entry
/// places them) would otherwise fall inside by the rounding of the
/// transform to plane coordinates and back (about 1e-15); 1e-9 of `s` is
/// 0.1 µm for a 100 m area.
pub const PLANE_ROUNDING: f64 = 1e-9;

/// Halvings of a rejected advance tried before a ship stays where it is.
pub const BACK_OFF_HALVINGS: u32 = 24;

/// A ship's area placed in the plane, with its heading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlaneArea {
    /// The area, its bow in plane coordinates.
    pub area: PlacedArea,
    /// The tangent heading it is turned to.
    pub heading: Heading,
}

impl PlaneArea {
    /// The area of a ship with semi-axes `r_m`, `s_m` at the engine's
    /// `(x_m, y_m)`.
    pub fn at(waterway: &Waterway, x_m: f64, y_m: f64, r_m: f64, s_m: f64) -> Self {
        let (p, heading) = waterway.plane(x_m, y_m);
        Self {
            area: PlacedArea {
                x_m: p[0],
                y_m: p[1],
                r_m,
                s_m,
            },
            heading,
        }
    }

    /// Whether `other`'s bow lies inside this area, by more than the
    /// rounding of the plane transform ([`PLANE_ROUNDING`]).
    pub fn holds(&self, other: &PlaneArea) -> bool {
        let a = &self.area;
        let (xi, eta) = self
            .heading
            .to_bow_frame(other.area.x_m - a.x_m, other.area.y_m - a.y_m);
        xi <= 0.0 && (xi / a.r_m).powi(2) + (eta / a.s_m).powi(2) < 1.0 - PLANE_ROUNDING
    }
}

/// Whether ship `idx` at `(x_m, y_m)` keeps the rule in the plane with
/// every neighbour (at their current positions): no bow in its area, its
/// bow in no area.
pub fn plane_clear(
    ships: &[Ship],
    grid: &Grid,
    p: &MotionParams,
    waterway: &Waterway,
    idx: usize,
    x_m: f64,
    y_m: f64,
) -> bool {
    let me = &ships[idx];
    let mine = PlaneArea::at(waterway, x_m, y_m, me.r_m, me.s_m);
    let step_m = p.max_speed_mps * p.dt_s;
    let reach_x_m = p.max_r_m.max(me.r_m) * p.reach_factor + 2.0 * step_m;
    let reach_y_m = p.max_s_m.max(me.s_m) * p.reach_factor + 2.0 * step_m;
    let mut clear = true;
    grid.for_each_near(
        x_m - reach_x_m,
        x_m + reach_x_m,
        y_m - reach_y_m,
        y_m + reach_y_m,
        |other| {
            if clear && other.index as usize != idx {
                let theirs = PlaneArea::at(waterway, other.x_m, other.y_m, other.r_m, other.s_m);
                clear = !mine.holds(&theirs) && !theirs.holds(&mine);
            }
        },
    );
    clear
}

/// The chosen move if it keeps the plane rule; otherwise the largest of
/// its halvings that does, at the chosen and then at the old `y`; at
/// worst, no move.
pub fn back_off(
    ships: &[Ship],
    grid: &Grid,
    p: &MotionParams,
    waterway: &Waterway,
    idx: usize,
    chosen: Move,
) -> Move {
    let me = &ships[idx];
    let ok = |m: &Move| plane_clear(ships, grid, p, waterway, idx, me.x_m + m.advance_m, m.y_m);
    if ok(&chosen) {
        return chosen;
    }
    for y_m in [chosen.y_m, me.y_m] {
        let mut advance_m = chosen.advance_m;
        for _ in 0..BACK_OFF_HALVINGS {
            advance_m *= 0.5;
            let m = Move { advance_m, y_m };
            if ok(&m) {
                return m;
            }
        }
    }
    Move {
        advance_m: 0.0,
        y_m: me.y_m,
    }
}

/// Ordered pairs with a bow inside another's area, in the plane: the audit
/// on a fairway that bends. `grid` holds the current positions, with cells
/// at least `reach_factor` times the largest area.
pub fn count_plane_intrusions(grid: &Grid, ships: &[Ship], waterway: &Waterway) -> u64 {
    let areas: Vec<PlaneArea> = ships
        .iter()
        .map(|s| PlaneArea::at(waterway, s.x_m, s.y_m, s.r_m, s.s_m))
        .collect();
    let mut count = 0;
    grid.for_each_neighbour_pair(|a, b| {
        let (a, b) = (&areas[a.index as usize], &areas[b.index as usize]);
        count += u64::from(a.holds(b)) + u64::from(b.holds(a));
    });
    count
}
