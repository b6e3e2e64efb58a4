//! Blocking areas derived from manoeuvring (`docs/models.md` §1.11):
//! a Monte Carlo over leader–follower pairs sampled with the scatter of
//! Table 2, giving the distribution of the smallest safe headway for an
//! emergency turn and stop of the leader, next to eq. 14, eq. 15 and the
//! observed `r` of eq. 6.
//!
//! Both ships sail at the eq. 4 speed of their length (a lane of ships of
//! one length). The leader's `K′` and `T′` are the Table 2 fit for the
//! length ([`crate::model::manoeuvring::manoeuvre::fit_indices`]), with
//! `K′` scaled by the Table 2 median `D_p` over the leader's own sampled
//! `D_p`, so that it turns as much tighter or wider than the median ship
//! as its sample says; the follower stops along its sampled stopping
//! distance with constant deceleration.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::fleet::particulars::{Residuals, ShipParticulars};
use crate::model::manoeuvring::avoidance::{
    EncounterShip, stop_headway_m, turn_headway_m, turning_track,
};
use crate::model::manoeuvring::manoeuvre::{TURNING_RUDDER_DEG, default_indices};
use crate::model::manoeuvring::nomoto::FirstOrder;
use crate::model::regression::TURNING_RADIUS;
use crate::model::traffic::blocking::r_co_m;
use crate::model::traffic::headway::MinHeadway;
pub use crate::model::traffic::headway::{MIN_HEADWAY_LPP_M, check_length};
use crate::model::traffic::speed::regression_speed_mps;
use crate::model::units::lambda_from_lpp;

/// Quantiles reported, as fractions.
pub const QUANTILES: [f64; 3] = [0.5, 0.95, 0.977];

/// Quantiles of one headway distribution, m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Quantiles {
    /// Median.
    pub q50_m: f64,
    /// 95th percentile.
    pub q95_m: f64,
    /// 97.7th percentile (the "2 SD" level of eq. 14–15).
    pub q977_m: f64,
}

fn quantiles(mut values: Vec<f64>) -> Quantiles {
    values.sort_by(f64::total_cmp);
    let at = |q: f64| crate::sim::measure::ships::nearest_rank(&values, q);
    Quantiles {
        q50_m: at(QUANTILES[0]),
        q95_m: at(QUANTILES[1]),
        q977_m: at(QUANTILES[2]),
    }
}

/// One length of the study.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HeadwayRow {
    /// Length, m.
    pub lpp_m: f64,
    /// Pairs sampled.
    pub samples: usize,
    /// Eq. 14 (leader turns), m.
    pub eq14_turn_m: f64,
    /// Eq. 15 (leader stops), m.
    pub eq15_stop_m: f64,
    /// Simulated headway when the leader turns, m.
    pub turn: Quantiles,
    /// Headway when the leader stops, m.
    pub stop: Quantiles,
    /// The larger of the two for each pair, m.
    pub governing: Quantiles,
    /// Observed blocking-area semi-axis `r` (eq. 6), m.
    pub r_m: f64,
    /// `r` over the 97.7 % governing headway.
    pub r_over_q977: f64,
}

fn encounter(p: &ShipParticulars) -> EncounterShip {
    EncounterShip {
        loa_m: p.loa_m,
        breadth_m: p.breadth_m,
        stopping_distance_m: p.stopping_distance_m,
    }
}

/// Runs the study for one length with `samples` pairs from `seed`.
pub fn headway_row(lpp_m: f64, samples: usize, seed: u64) -> HeadwayRow {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let speed_mps = regression_speed_mps(lpp_m);
    let (fitted_k_prime, t_prime) = default_indices(lpp_m);
    let median_radius_m = TURNING_RADIUS.median(lambda_from_lpp(lpp_m));
    let residuals = Residuals::default();
    let (mut turn, mut stop, mut governing) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..samples.max(1) {
        let leader = ShipParticulars::sample(lpp_m, &residuals, &mut rng);
        let follower = ShipParticulars::sample(lpp_m, &residuals, &mut rng);
        let (l, f) = (encounter(&leader), encounter(&follower));
        let k_prime = fitted_k_prime * median_radius_m / leader.turning_radius_m;
        let model = FirstOrder::from_nondimensional(k_prime, t_prime, lpp_m, speed_mps);
        let stop_s = 2.0 * f.stopping_distance_m / speed_mps;
        let track = turning_track(&model, speed_mps, TURNING_RUDDER_DEG, stop_s + 1.0);
        let t = turn_headway_m(&track, &l, &f, speed_mps);
        let s = stop_headway_m(&l, &f);
        turn.push(t);
        stop.push(s);
        governing.push(t.max(s));
    }
    let eq = MinHeadway::eq14_15(lpp_m);
    let governing = quantiles(governing);
    let r_m = r_co_m(lpp_m);
    HeadwayRow {
        lpp_m,
        samples: samples.max(1),
        eq14_turn_m: eq.turn_m,
        eq15_stop_m: eq.stop_m,
        turn: quantiles(turn),
        stop: quantiles(stop),
        r_over_q977: r_m / governing.q977_m,
        governing,
        r_m,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_by_hand() {
        // 1..=100: median 50, 95th 95, 97.7th the 98th value.
        let q = quantiles((1..=100).map(f64::from).collect());
        assert_eq!((q.q50_m, q.q95_m, q.q977_m), (50.0, 95.0, 98.0));
    }

    #[test]
    fn same_seed_same_study_and_ordered_quantiles() {
        let a = headway_row(25.0, 200, 3);
        assert_eq!(a, headway_row(25.0, 200, 3));
        for q in [a.turn, a.stop, a.governing] {
            assert!(q.q50_m <= q.q95_m && q.q95_m <= q.q977_m);
        }
        // The governing headway is the larger of the two for each pair.
        assert!(a.governing.q977_m >= a.stop.q977_m.max(a.turn.q977_m) - 1e-9);
    }
}
