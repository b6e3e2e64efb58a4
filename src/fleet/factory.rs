//! Drawing whole ships from the fleet description (`docs/simulator.md` §1).

use rand::Rng;

use crate::fleet::length::LengthDistribution;
use crate::fleet::particulars::{Residuals, ShipParticulars};
use crate::fleet::ship::{Ship, Steering};
use crate::fleet::speed::SpeedModel;
use crate::geometry::bend::hull_sagitta_m;
use crate::model::manoeuvring::nomoto::FirstOrder;
use crate::model::manoeuvring::path_following::{Autopilot, Bend, Tracking, track_bend};
use crate::model::traffic::blocking::{BlockingArea, BlockingParams};
use crate::model::units::kn_to_mps;
use crate::model::wind::drift::{SteadyWind, wind_effect};

/// Everything needed to draw a ship: the fleet and the fairway's banks.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ShipFactory {
    /// Length distribution.
    pub length: LengthDistribution,
    /// Desired-speed model.
    pub speed: SpeedModel,
    /// Scatter of the other particulars (breadth, LOA, …).
    pub particulars: Residuals,
    /// Blocking-area parameters.
    pub blocking: BlockingParams,
    /// Bow clearance from each bank, m; `None` for each ship's own `s/2`.
    pub bank_clearance_m: Option<f64>,
    /// Fairway width at the entrance, m.
    pub width_m: f64,
    /// The inner bank's radius in the fairway's bends, m (`None`: no
    /// bends): every ship's clearance then also holds the sagitta its hull
    /// sweeps on that radius (`docs/simulator.md` §7.3).
    pub bend_radius_m: Option<f64>,
    /// Non-dimensional `(K′, T′)` given to every ship (Nomoto dynamics).
    pub nomoto: (f64, f64),
    /// The bends each ship's autopilot steers through, on the inner bank's
    /// radius (Nomoto dynamics on a fairway that bends; empty otherwise):
    /// every ship's area and clearance then also hold its track's sweep
    /// (`docs/simulator.md` §7.7).
    pub steered_bends: Vec<Bend>,
    /// A steady wind, if any.
    pub wind: Option<SteadyWind>,
}

impl ShipFactory {
    /// Draws ship `id`: length, then desired speed, then the other
    /// particulars, all from `rng`, in that order.
    ///
    /// The blocking area is scaled by the ship's *desired* speed (speed
    /// exponent of `docs/simulator.md` §2), so that it does not change while the
    /// ship is held up. Its bow band keeps the bank clearance and, at
    /// least, half its breadth from each bank, so the hull stays inside.
    pub fn spawn<R: Rng + ?Sized>(&self, id: u64, rng: &mut R) -> Ship {
        let lpp_m = self.length.sample(rng);
        self.spawn_as(id, lpp_m, None, rng)
    }

    /// Ship `id` of length `lpp_m` (a schedule's): its desired speed
    /// `speed_kn`, or drawn from `rng` when `None`, then the other
    /// particulars from `rng`, as [`ShipFactory::spawn`] does.
    pub fn spawn_as<R: Rng + ?Sized>(
        &self,
        id: u64,
        lpp_m: f64,
        speed_kn: Option<f64>,
        rng: &mut R,
    ) -> Ship {
        let speed_kn = speed_kn.unwrap_or_else(|| self.speed.sample_kn(lpp_m, rng));
        let particulars = ShipParticulars::sample(lpp_m, &self.particulars, rng);
        let mut area = BlockingArea::new(lpp_m, speed_kn, &self.blocking);
        let desired_speed_mps = kn_to_mps(speed_kn);
        let response = self.response(lpp_m, desired_speed_mps);
        let extra_m = self
            .wind
            .map(|w| wind_effect(&w, &particulars.hull(), desired_speed_mps).extra_width_m)
            .unwrap_or(0.0);
        let track = self.tracking(&response, desired_speed_mps);
        area.s_m += extra_m;
        let clearance_m = self
            .bank_clearance_m
            .map(|b| b + extra_m / 2.0)
            .unwrap_or(area.s_m / 2.0)
            .max((particulars.breadth_m + extra_m) / 2.0)
            + self
                .bend_radius_m
                .map_or(0.0, |r| hull_sagitta_m(particulars.loa_m, r).unwrap_or(r))
            + track.max_offset_m();
        // The track's sweep widens the area after the clearance, which holds
        // the farthest stray to each side instead.
        area.s_m += track.swept_m();
        let (y_min_m, y_max_m) = if 2.0 * clearance_m <= self.width_m {
            (clearance_m, self.width_m - clearance_m)
        } else {
            // Validation makes the reference ship fit; a larger ship of a
            // mixed fleet whose clearances overlap sails on the centre line.
            (self.width_m / 2.0, self.width_m / 2.0)
        };
        Ship {
            id,
            x_m: 0.0,
            y_m: y_min_m,
            speed_mps: desired_speed_mps,
            desired_speed_mps,
            lpp_m,
            loa_m: particulars.loa_m,
            breadth_m: particulars.breadth_m,
            r_m: area.r_m,
            s_m: area.s_m,
            y_min_m,
            y_max_m,
            bank_clearance_m: clearance_m,
            merge_y_m: None,
            entered_s: f64::NAN,
            steering: Steering {
                k_per_s: response.k_per_s,
                t_s: response.t_s,
                decel_mps2: desired_speed_mps * desired_speed_mps
                    / (2.0 * particulars.stopping_distance_m),
                ..Steering::default()
            },
        }
    }

    /// The K–T response of a ship of length `lpp_m` at `speed_mps`:
    /// `K = K′ V / L`, `T = T′ L / V`.
    pub fn response(&self, lpp_m: f64, speed_mps: f64) -> FirstOrder {
        FirstOrder::from_nondimensional(self.nomoto.0, self.nomoto.1, lpp_m, speed_mps)
    }

    /// How a ship of `response` at `speed_mps` tracks the worst of the
    /// steered bends under [`Autopilot::standard`], side by side; no
    /// offset without steered bends.
    pub fn tracking(&self, response: &FirstOrder, speed_mps: f64) -> Tracking {
        self.steered_bends
            .iter()
            .fold(Tracking::NONE, |worst, bend| {
                worst.worst(track_bend(
                    response,
                    speed_mps,
                    bend,
                    &Autopilot::standard(),
                ))
            })
    }

    /// The tracking of the fleet's ships at the corners of the (length,
    /// speed) box, worst side by side: its sweep bounds every ship's, which
    /// grows with the length and the speed.
    pub fn worst_tracking(&self) -> Tracking {
        let mut worst = Tracking::NONE;
        if self.steered_bends.is_empty() {
            return worst;
        }
        for lpp_m in [self.length.min_lpp_m(), self.length.max_lpp_m()] {
            for v_kn in [self.speed.min_kn(lpp_m), self.speed.max_kn(lpp_m)] {
                let v_mps = kn_to_mps(v_kn);
                worst = worst.worst(self.tracking(&self.response(lpp_m, v_mps), v_mps));
            }
        }
        worst
    }

    /// The largest `r` (m), `s` (m) and desired speed (m/s) any ship can
    /// have, for the reach of neighbour queries.
    pub fn extremes(&self) -> (f64, f64, f64) {
        // r is monotone in length and in speed, so its largest value sits at
        // a corner of the (length, speed) box.
        let mut r_m: f64 = 0.0;
        let mut speed_kn: f64 = 0.0;
        for lpp_m in [self.length.min_lpp_m(), self.length.max_lpp_m()] {
            let (slow_kn, fast_kn) = (self.speed.min_kn(lpp_m), self.speed.max_kn(lpp_m));
            speed_kn = speed_kn.max(fast_kn);
            for v_kn in [slow_kn, fast_kn] {
                r_m = r_m.max(BlockingArea::new(lpp_m, v_kn, &self.blocking).r_m);
            }
        }
        let swept_m = self.worst_tracking().swept_m();
        (
            r_m,
            r_m * self.blocking.s_over_r + swept_m,
            kn_to_mps(speed_kn),
        )
    }
}
