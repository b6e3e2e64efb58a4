//! The lattice warm start: the fairway filled row by row on the reference
//! ship's strip packing before the first step.

use super::Simulation;
use crate::fleet::ship::Ship;
use crate::scenario::{Dynamics, Scenario};
use crate::sim::engine::steered::{Around, entry_setback_m, safe_entry_speed_mps};

/// A set-back below this is rounding, m: the warm start places the ship
/// where it is and lets its speed take the difference.
const SETBACK_TOLERANCE_M: f64 = 1e-6;

/// Rows (y, m) and along-row pitch (m) of the reference ship's strip
/// packing, a hair wider than the pitch so that rounding never puts one slot
/// inside the area ahead.
pub(super) fn lattice_rows(scenario: &Scenario) -> (Vec<f64>, f64) {
    let width_m = scenario.fairway.width_m;
    let b_m = scenario.reference.bank_clearance_m;
    // The strip packing of the resolved theory: computed once, at resolve.
    let packing = &scenario.theory.strip;
    let rows_y_m = if packing.rows == 1 {
        vec![width_m / 2.0]
    } else {
        (0..packing.rows)
            .map(|m| b_m + f64::from(m) * packing.spacing_m)
            .collect()
    };
    (rows_y_m, packing.pitch_m * (1.0 + 1e-9) + 1e-5)
}

impl Simulation {
    /// Fills the fairway with ships on the strip-packing slots, front to
    /// back, skipping any slot where a drawn ship would break the rule (a
    /// larger ship of a mixed fleet) or does not fit its bank clearance.
    ///
    /// Under the Nomoto dynamics a ship must also start no faster than an
    /// entering ship may ([`safe_entry_speed_mps`]): at the reference ship's
    /// pitch, one that brakes less hard than the ship ahead could not stay
    /// out of its area once that ship braked. So that each keeps its
    /// desired speed, a ship is set back along its row until it may
    /// ([`entry_setback_m`], which also takes it out of the area ahead),
    /// and the rest of the row with it. A ship set back behind another
    /// row's next slot is placed after that slot is filled, so that every
    /// ship is placed behind all those it must keep behind.
    pub(super) fn warm_start(&mut self) {
        let (rows_y_m, pitch_m) = lattice_rows(&self.scenario);
        let length_m = self.scenario.fairway.length_m;
        let steered = self.scenario.dynamics == Dynamics::Nomoto;
        let dt_s = self.motion.dt_s;
        // Each row's next slot, with the ship drawn for it if it was set back.
        let mut next: Vec<(f64, Option<Ship>)> = (0..rows_y_m.len())
            .map(|m| {
                let phase_m = if m % 2 == 1 { pitch_m / 2.0 } else { 0.0 };
                (length_m - pitch_m / 4.0 - phase_m, None)
            })
            .collect();
        let max_r_m = self.motion.max_r_m;
        let mut around = Around::default();
        loop {
            // The frontmost slot left, the lowest row (y) first.
            let mut row = None;
            for (m, &(x_m, _)) in next.iter().enumerate() {
                if x_m > 0.0 && row.is_none_or(|k: usize| x_m > next[k].0) {
                    row = Some(m);
                }
            }
            let Some(m) = row else { break };
            let (x_m, drawn) = (next[m].0, next[m].1.take());
            next[m].0 = x_m - pitch_m;
            let y_m = rows_y_m[m];
            let mut ship =
                drawn.unwrap_or_else(|| self.queue.spawn(&self.factory, &mut self.particulars_rng));
            if !(ship.y_min_m - 1e-6..=ship.y_max_m + 1e-6).contains(&y_m) {
                continue;
            }
            ship.x_m = x_m;
            ship.y_m = ship.clamp_y_m(y_m);
            ship.entered_s = 0.0;
            if steered {
                let setback_m = entry_setback_m(&self.ships, &ship, &self.motion, &around);
                if setback_m > SETBACK_TOLERANCE_M {
                    // A hair further back than the least, so that rounding
                    // leaves it its speed when it is taken up again.
                    next[m] = (x_m - setback_m - SETBACK_TOLERANCE_M, Some(ship));
                    continue;
                }
            }
            let area = ship.area();
            let clear = self
                .ships
                .iter()
                .rev()
                .take_while(|other| other.x_m - x_m <= max_r_m)
                .all(|other| {
                    !other.area().contains(ship.x_m, ship.y_m)
                        && !area.contains(other.x_m, other.y_m)
                });
            if !clear {
                continue;
            }
            if steered {
                let Some(safe_mps) =
                    safe_entry_speed_mps(&self.ships, &ship, &self.motion, &around)
                else {
                    continue;
                };
                ship.speed_mps = ship.speed_mps.min(safe_mps);
                around.include(&ship, dt_s);
            }
            self.ships.push(ship);
            self.counters.entered += 1;
        }
        self.grid.rebuild(&self.ships);
    }
}
