//! What both dynamics share (`docs/simulator.md` §3): the reach of the
//! neighbour queries, fixed for a run; the choice between the kinematic
//! ([`kinematic`](super::kinematic)) and the Nomoto
//! ([`steered`](super::steered)) move of each ship; and the front-to-back
//! order the ships are moved in.

use std::sync::Arc;

use super::grid::Grid;
use super::kinematic;
use super::steered::{self, Around};
use crate::fleet::ship::Ship;
use crate::geometry::waterway::Waterway;
use crate::scenario::Dynamics;

/// Fraction of a step by which a ship must be held, and a lateral shift
/// must gain, before it shifts across.
pub const HELD_TOLERANCE: f64 = 1e-6;

/// Reach of the neighbour queries, fixed for a run.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionParams {
    /// Time step, s.
    pub dt_s: f64,
    /// Largest lateral speed, m/s (0: no lateral moves).
    pub lateral_speed_mps: f64,
    /// Largest `r` in the fleet, m.
    pub max_r_m: f64,
    /// Largest `s` in the fleet, m.
    pub max_s_m: f64,
    /// Largest desired speed in the fleet, m/s.
    pub max_speed_mps: f64,
    /// The waterway, when it narrows or bends (`None`: a straight fairway
    /// of one width, where nothing varies along it).
    pub path: Option<Arc<Waterway>>,
    /// How much further than in the plane a neighbour may lie in chainage
    /// and offset: 1 on straight fairways, `R / (R − W/2)` (and a little)
    /// in a bend of radius `R`, where the inner side is shorter.
    pub reach_factor: f64,
}

impl MotionParams {
    pub(super) fn max_step_m(&self) -> f64 {
        self.max_speed_mps * self.dt_s
    }

    pub(super) fn lateral_step_m(&self) -> f64 {
        self.lateral_speed_mps * self.dt_s
    }
}

/// The dynamics of one step, with what its moves carry from ship to ship.
#[derive(Debug, Clone, Copy)]
pub enum Mover {
    /// The kinematic rule: each ship as far ahead as the areas allow.
    Kinematic,
    /// The Nomoto dynamics, with the reach of the ships' escapes, widened
    /// as each ship moves.
    Steered(Around),
}

/// Where one ship's move took it, and what the check in the plane did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moved {
    /// The bow's new position along and across, m.
    pub x_m: f64,
    /// See `x_m`.
    pub y_m: f64,
    /// Whether a Nomoto move was cut back in the plane.
    pub cut_back: bool,
    /// Whether that needed a stop harder than the ship's own braking.
    pub hard_stop: bool,
}

impl Mover {
    /// The mover of a step under `dynamics`, over the ships present.
    pub fn new(dynamics: Dynamics, ships: &[Ship], dt_s: f64) -> Self {
        match dynamics {
            Dynamics::Kinematic => Self::Kinematic,
            Dynamics::Nomoto => Self::Steered(Around::of(ships, dt_s)),
        }
    }

    /// Moves ship `idx` (every ship before it has moved this step).
    pub fn move_ship(
        &mut self,
        ships: &mut [Ship],
        grid: &Grid,
        p: &MotionParams,
        idx: usize,
    ) -> Moved {
        match self {
            Self::Kinematic => {
                let m = kinematic::next_move(ships, grid, p, idx);
                let ship = &mut ships[idx];
                m.apply(ship, p.dt_s);
                Moved {
                    x_m: ship.x_m,
                    y_m: ship.y_m,
                    cut_back: false,
                    hard_stop: false,
                }
            }
            Self::Steered(around) => {
                let checked = steered::next_move(ships, grid, p, idx, around);
                let ship = &mut ships[idx];
                checked.chosen.apply(ship);
                around.include(ship, p.dt_s);
                Moved {
                    x_m: ship.x_m,
                    y_m: ship.y_m,
                    cut_back: checked.cut_back,
                    hard_stop: checked.hard_stop,
                }
            }
        }
    }
}

/// Restores front-to-back order (x descending) after a step. Ships rarely
/// change order, so insertion sort is linear in practice; it is stable, so
/// ties keep their previous order and the run stays deterministic.
pub fn sort_front_to_back(ships: &mut [Ship]) {
    for i in 1..ships.len() {
        let mut j = i;
        while j > 0 && ships[j - 1].x_m < ships[j].x_m {
            ships.swap(j - 1, j);
            j -= 1;
        }
    }
}

/// Ships, parameters and grids for the dynamics' unit tests.
#[cfg(test)]
pub(super) mod test_support {
    use super::*;

    /// A ship of the tests' fleet, its bow at `x_m` (y = 100 m).
    pub(in crate::sim::engine) fn ship(id: u64, x_m: f64, speed_mps: f64) -> Ship {
        Ship::for_tests(id, x_m, speed_mps)
    }

    /// A straight fairway's parameters at 1 s steps (r 200 m, s 100 m, 5 m/s).
    pub(in crate::sim::engine) fn params(lateral_speed_mps: f64) -> MotionParams {
        MotionParams {
            dt_s: 1.0,
            lateral_speed_mps,
            max_r_m: 200.0,
            max_s_m: 100.0,
            max_speed_mps: 5.0,
            path: None,
            reach_factor: 1.0,
        }
    }

    /// The grid of a 2 km × 200 m fairway holding `ships`.
    pub(in crate::sim::engine) fn grid(ships: &[Ship]) -> Grid {
        let mut g = Grid::new(2000.0, 200.0, 200.0, 100.0);
        g.rebuild(ships);
        g
    }
}

#[cfg(test)]
mod tests {
    use super::test_support::ship;
    use super::*;

    #[test]
    fn ships_are_sorted_front_to_back_even_when_one_passes_several() {
        // The last ship has passed both others (in one long step).
        let mut ships = [
            ship(0, 100.0, 0.0),
            ship(1, 200.0, 0.0),
            ship(2, 300.0, 0.0),
        ];
        sort_front_to_back(&mut ships);
        assert_eq!(ships.map(|s| s.id), [2, 1, 0]);
        let mut ships = [
            ship(0, 300.0, 0.0),
            ship(1, 200.0, 0.0),
            ship(2, 400.0, 0.0),
        ];
        sort_front_to_back(&mut ships);
        assert_eq!(ships.map(|s| s.id), [2, 0, 1]);
    }
}
