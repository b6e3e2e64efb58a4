//! The blocking rule in the plane, on a fairway that bends
//! (`docs/simulator.md` §7.2).
//!
//! A kinematic ship sails along the track, and its area lies along the
//! track behind its bow: the engine's curvilinear test is its rule in a
//! bend too. A Nomoto ship has a heading of its own, and its area is a half
//! ellipse behind its bow in the plane, turned to the tangent of the
//! centreline there and its heading off it. Its move, planned in
//! curvilinear coordinates, is therefore checked here, both ways against
//! every neighbour, and cut back until it keeps the rule; standing still
//! always does, because the rule held at the start of the step and each
//! ship ahead that has moved kept this one's bow out of its area.

use super::grid::Grid;
use super::kinematic::MotionParams;
use super::steered::SteeredMove;
use crate::blocking::rule::PlacedArea;
use crate::fleet::ship::Ship;
use crate::geometry::waterway::Waterway;
use crate::model::frame::Heading;
use crate::scenario::Dynamics;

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
        Self::turned(waterway, x_m, y_m, r_m, s_m, 0.0)
    }

    /// The same, turned by `heading_rad` off the tangent.
    pub fn turned(
        waterway: &Waterway,
        x_m: f64,
        y_m: f64,
        r_m: f64,
        s_m: f64,
        heading_rad: f64,
    ) -> Self {
        let (p, heading) = waterway.plane_turned(x_m, y_m, heading_rad);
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

    /// Ship `ship`'s area by the rule of its `dynamics`
    /// (`docs/simulator.md` §7.2): a kinematic ship's along the track, in
    /// the engine's chainage and offset; a Nomoto ship's in the plane
    /// ([`Self::of_ship`]). Areas compare only within one frame: those of
    /// ships of one dynamics.
    pub fn by_rule(waterway: &Waterway, ship: &Ship, dynamics: Dynamics) -> Self {
        match dynamics {
            Dynamics::Kinematic => Self {
                area: ship.area(),
                heading: Heading::ALONG_X,
            },
            Dynamics::Nomoto => Self::of_ship(waterway, ship),
        }
    }

    /// Ship `ship`'s area, turned to the tangent and its own heading.
    pub fn of_ship(waterway: &Waterway, ship: &Ship) -> Self {
        Self::turned(
            waterway,
            ship.x_m,
            ship.y_m,
            ship.r_m,
            ship.s_m,
            ship.steering.heading_rad,
        )
    }
}

/// Whether ship `idx` at `(x_m, y_m)` with heading `heading_rad` off the
/// tangent keeps the rule in the plane with every neighbour (at their
/// current positions and headings): no bow in its area, its bow in no
/// area.
#[allow(clippy::too_many_arguments)]
pub fn plane_clear(
    ships: &[Ship],
    grid: &Grid,
    p: &MotionParams,
    waterway: &Waterway,
    idx: usize,
    x_m: f64,
    y_m: f64,
    heading_rad: f64,
) -> bool {
    let me = &ships[idx];
    let mine = PlaneArea::turned(waterway, x_m, y_m, me.r_m, me.s_m, heading_rad);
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
                let theirs = PlaneArea::turned(
                    waterway,
                    other.x_m,
                    other.y_m,
                    other.r_m,
                    other.s_m,
                    ships[other.index as usize].steering.heading_rad,
                );
                clear = !mine.holds(&theirs) && !theirs.holds(&mine);
            }
        },
    );
    clear
}

/// A Nomoto ship's move `chosen` if it keeps the plane rule; otherwise the
/// largest fraction `λ` of it that does (its advance, its move across, its
/// speed and its escape's sweep all times `λ`, to within
/// [`BACK_OFF_HALVINGS`] bisections), with the chosen steering, else with
/// the old one; at worst no move. The second value says whether the ship
/// then slowed by more than a step of its braking: a stop harder than it
/// can make, which the ships behind did not plan on
/// (`docs/simulator.md` §7.7).
pub fn steered_back_off(
    ships: &[Ship],
    grid: &Grid,
    p: &MotionParams,
    waterway: &Waterway,
    idx: usize,
    chosen: SteeredMove,
) -> (SteeredMove, bool) {
    let me = &ships[idx];
    let steerings = [chosen.steering, me.steering];
    let across_m = [chosen.y_m - me.y_m, 0.0];
    let clear = |lambda: f64, k: usize| {
        plane_clear(
            ships,
            grid,
            p,
            waterway,
            idx,
            me.x_m + lambda * chosen.advance_m,
            me.y_m + lambda * across_m[k],
            steerings[k].heading_rad,
        )
    };
    if clear(1.0, 0) {
        return (chosen, false);
    }
    let k = usize::from(!clear(0.0, 0));
    let lambda = if k == 1 && !clear(0.0, 1) {
        0.0
    } else {
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..BACK_OFF_HALVINGS {
            let mid = 0.5 * (lo + hi);
            if clear(mid, k) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        lo
    };
    let mut steering = steerings[k];
    steering.escape_lo_m *= lambda;
    steering.escape_hi_m *= lambda;
    let moved = SteeredMove {
        advance_m: lambda * chosen.advance_m,
        y_m: me.y_m + lambda * across_m[k],
        speed_mps: lambda * chosen.speed_mps,
        steering,
    };
    let slowest_mps = me.speed_mps - me.steering.decel_mps2 * p.dt_s;
    (moved, moved.speed_mps < slowest_mps)
}

/// Ordered pairs with a bow inside another's area, in the plane: the audit
/// on a fairway that bends. `grid` holds the current positions, and was
/// made for areas `reach_factor` times the largest.
pub fn count_plane_intrusions(grid: &Grid, ships: &[Ship], waterway: &Waterway) -> u64 {
    let areas: Vec<PlaneArea> = ships
        .iter()
        .map(|s| PlaneArea::of_ship(waterway, s))
        .collect();
    grid.sum_over_neighbour_pairs(|a, b| {
        let (a, b) = (&areas[a.index as usize], &areas[b.index as usize]);
        u64::from(a.holds(b)) + u64::from(b.holds(a))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fleet::ship::Steering;
    use crate::geometry::centreline::Centreline;
    use crate::geometry::width::WidthProfile;

    /// A 400 m fairway, 2 km east, then 90° to port on R = 1000 m.
    fn bend() -> Waterway {
        let c =
            Centreline::new(&[[0.0, 0.0], [3000.0, 0.0], [3000.0, 3000.0]], Some(1000.0)).unwrap();
        Waterway::new(c, WidthProfile::constant(400.0))
    }

    fn ship(id: u64, x_m: f64, y_m: f64, speed_mps: f64) -> Ship {
        let base = Ship::for_tests(id, x_m, speed_mps);
        Ship {
            y_m,
            y_max_m: 350.0,
            bank_clearance_m: 50.0,
            steering: Steering {
                escape_hi_m: 8.0,
                ..base.steering
            },
            ..base
        }
    }

    fn params() -> MotionParams {
        MotionParams {
            dt_s: 1.0,
            lateral_speed_mps: 0.0,
            max_r_m: 200.0,
            max_s_m: 100.0,
            max_speed_mps: 5.0,
            path: None,
            reach_factor: 1.25,
            holds: Vec::new(),
            crossing_areas: Vec::new(),
        }
    }

    fn cut(follower_speed_mps: f64, advance_m: f64) -> (Ship, SteeredMove, bool) {
        let w = bend();
        // The leader 600 m into the arc, 100 m to port (the inner side, on
        // a lane of radius 900 m); the follower behind it on the same lane,
        // its bow 230 m behind by chainage. The plane area, turned to the
        // leader's tangent, reaches about 219 m of chainage back on that
        // lane (ξ = 900 sin φ, η = 900 (1 − cos φ)), the curvilinear one
        // 200 m: a move of 15 m is clear in the engine's coordinates and
        // not in the plane.
        let ships = [
            ship(0, 2600.0, 300.0, 0.0),
            ship(1, 2370.0, 300.0, follower_speed_mps),
        ];
        let mut grid = Grid::new(6000.0, 400.0, 250.0, 125.0);
        grid.rebuild(&ships);
        let chosen = SteeredMove {
            advance_m,
            y_m: 300.0,
            speed_mps: advance_m,
            steering: ships[1].steering,
        };
        let (m, hard) = steered_back_off(&ships, &grid, &params(), &w, 1, chosen);
        (ships[1], m, hard)
    }

    #[test]
    fn a_move_into_an_area_is_cut_to_its_edge_hard_past_braking() {
        let w = bend();
        let leader = PlaneArea::of_ship(&w, &ship(0, 2600.0, 300.0, 0.0));
        let at = |x_m: f64| PlaneArea::turned(&w, x_m, 300.0, 200.0, 100.0, 0.0);
        // The follower at 2370 m is outside, at 2385 m inside.
        assert!(!leader.holds(&at(2370.0)) && leader.holds(&at(2385.0)));
        assert!(!leader.holds(&at(2600.0 - 219.5)) && leader.holds(&at(2600.0 - 218.5)));
        for (speed_mps, advance_m) in [(15.0, 15.0), (4.0, 15.0)] {
            let (me, m, hard) = cut(speed_mps, advance_m);
            let lambda = m.advance_m / advance_m;
            assert!(lambda > 0.0 && lambda < 1.0, "{m:?}");
            // On the edge, to within the 24 bisections of 15 m (1 µm).
            assert!(!leader.holds(&at(me.x_m + m.advance_m)));
            assert!(leader.holds(&at(me.x_m + m.advance_m + 2e-6)));
            assert_eq!(m.speed_mps, lambda * advance_m);
            assert_eq!(m.steering.escape_hi_m, lambda * 8.0);
            // Hard only if slower than a step of braking (0.5 m/s) allows.
            assert_eq!(hard, m.speed_mps < speed_mps - 0.5, "{speed_mps}: {m:?}");
        }
        // From 15 m/s the cut to about 11 m/s is a hard stop; from 4 m/s
        // the same cut is an acceleration held back.
        assert!(cut(15.0, 15.0).2 && !cut(4.0, 15.0).2);
    }

    #[test]
    fn a_move_that_keeps_the_plane_rule_is_not_cut() {
        let (_, m, hard) = cut(3.0, 3.0);
        assert_eq!(m.advance_m, 3.0);
        assert!(!hard);
    }
}
