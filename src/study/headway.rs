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
use crate::model::regression::{ADVANCE, TURNING_RADIUS};
use crate::model::traffic::blocking::r_co_m;
use crate::model::traffic::headway::{LOA_OVER_LPP, MinHeadway};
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

/// Checks that eq. 14 and 15 mean something at `lpp_m`: both give a
/// bow-to-bow headway at least the ship's own length (`LOA = 1.1 Lpp`),
/// which eq. 14 does only from 11.69 m (it is a fit to trials of 15.8–251 m,
/// λ 1.2–2.4, and turns negative below 3.04 m).
///
/// ```
/// use fairway::study::headway::check_length;
/// assert!(check_length(12.5).is_ok());
/// // 1.1·1^1.39 − 2.2·1^0.98 + 0.6·1^0.75 = −0.5 m.
/// assert_eq!(
///     check_length(1.0).unwrap_err(),
///     "eq. 14 gives a headway of -0.5 m for Lpp 1 m, shorter than the ship itself (LOA 1.1 m): \
///      the closed forms, fitted to trials of 15.8–251 m, do not reach this length; give a length \
///      of at least 11.7 m"
/// );
/// ```
pub fn check_length(lpp_m: f64) -> Result<(), String> {
    let eq = MinHeadway::eq14_15(lpp_m);
    let loa_m = LOA_OVER_LPP * lpp_m;
    let (which, headway_m) = if eq.turn_m < eq.stop_m {
        ("14", eq.turn_m)
    } else {
        ("15", eq.stop_m)
    };
    if headway_m >= loa_m {
        return Ok(());
    }
    let (low_m, high_m) = (
        10f64.powf(ADVANCE.lambda_min),
        10f64.powf(ADVANCE.lambda_max),
    );
    Err(format!(
        "eq. {which} gives a headway of {headway_m:.1} m for Lpp {lpp_m} m, shorter than the ship \
         itself (LOA {loa_m:.1} m): the closed forms, fitted to trials of {low_m:.1}–{high_m:.0} m, \
         do not reach this length; give a length of at least {MIN_HEADWAY_LPP_M} m"
    ))
}

/// The shortest length at which eq. 14 gives a headway of at least the
/// ship's LOA (the root of `1.1 L^1.39 − 2.2 L^0.98 + 0.6 L^0.75 = 1.1 L` is
/// 11.692 m), rounded up.
pub const MIN_HEADWAY_LPP_M: f64 = 11.7;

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
    fn lengths_where_eq14_is_shorter_than_the_hull_are_refused() {
        assert!(check_length(MIN_HEADWAY_LPP_M).is_ok());
        assert!(check_length(11.6).is_err());
        // At 11.6 m: 1.1·30.15 − 2.2·11.06 + 0.6·6.29 = 12.65 < 12.76 m.
        assert!(check_length(11.6).unwrap_err().contains("12.8 m"));
        assert!(check_length(500.0).is_ok());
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
