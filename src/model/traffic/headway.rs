//! Minimum headway from stopping and turning (`docs/models.md` §1.11, Fujii
//! Appendix IV, eq. 12–15).
//!
//! The leader signals a turn or a stop; the follower in the same lane stops.
//! Reaction time is neglected. "max"/"min" values are the Table 2 medians
//! moved by 2 SD in log10, and `LOA = 1.1 Lpp`.
//!
//! Eq. 12 and 13 are evaluated here from the Table 2 rows; eq. 14 and 15 are
//! the paper's rounded closed forms. They agree to within 1 % (tested).
//!
//! # References
//! Fujii (`docs/models.md` References 1), §1.11, Appendix IV, eq. 12–15.

use crate::model::regression::{ADVANCE, BREADTH_WIDE, STOPPING_DISTANCE};
use crate::model::units::lambda_from_lpp;

/// `LOA / Lpp` assumed in Appendix IV.
pub const LOA_OVER_LPP: f64 = 1.1;

/// Standard deviations that make a Table 2 value "max" or "min".
pub const EXTREME_SD_UNITS: f64 = 2.0;

/// Minimum bow-to-bow headways in one lane (m).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct MinHeadway {
    /// Headway so that the follower can stop when the leader turns, m.
    pub turn_m: f64,
    /// Headway so that the follower can stop when the leader stops, m.
    pub stop_m: f64,
}

impl MinHeadway {
    /// The headways of eq. 14 and 15 for a ship of length `lpp_m`.
    ///
    /// ```
    /// let h = fairway::model::traffic::headway::MinHeadway::eq14_15(25.0);
    /// // 25^1.39 = 87.728, 25^0.98 = 23.441, 25^0.75 = 11.180:
    /// // turn = 96.500 − 51.571 + 6.708 = 51.638 m;
    /// // stop = 96.500 − 43.864 + 27.5 = 80.137 m.
    /// assert!((h.turn_m - 51.638).abs() < 1e-3);
    /// assert!((h.stop_m - 80.137).abs() < 1e-3);
    /// ```
    pub fn eq14_15(lpp_m: f64) -> Self {
        Self {
            turn_m: eq14_turn_m(lpp_m),
            stop_m: eq15_stop_m(lpp_m),
        }
    }

    /// The larger of the two headways, m.
    pub fn governing_m(&self) -> f64 {
        self.turn_m.max(self.stop_m)
    }
}

/// Checks that eq. 14 and 15 mean something at `lpp_m`: both give a
/// bow-to-bow headway at least the ship's own length (`LOA = 1.1 Lpp`),
/// which eq. 14 does only from 11.69 m (it is a fit to trials of 15.8–251 m,
/// λ 1.2–2.4, and turns negative below 3.04 m).
///
/// ```
/// use fairway::model::traffic::headway::check_length;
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

/// Eq. 14: `D_s > 1.1 Lpp^1.39 − 2.2 Lpp^0.98 + 0.6 Lpp^0.75` (leader turns).
pub fn eq14_turn_m(lpp_m: f64) -> f64 {
    1.1 * lpp_m.powf(1.39) - 2.2 * lpp_m.powf(0.98) + 0.6 * lpp_m.powf(0.75)
}

/// Eq. 15: `D_s > 1.1 Lpp^1.39 − 0.5 Lpp^1.39 + 1.1 Lpp` (leader stops).
/// The scan prints the second exponent as 1.36; Table 2 gives 1.39
/// (reconstructed, `docs/models.md` §1.11).
pub fn eq15_stop_m(lpp_m: f64) -> f64 {
    1.1 * lpp_m.powf(1.39) - 0.5 * lpp_m.powf(1.39) + LOA_OVER_LPP * lpp_m
}

/// Eq. 12 from Table 2: `D_stop − D_A^min + B^max / 2` (leader turns).
pub fn eq12_turn_m(lpp_m: f64) -> f64 {
    let lambda = lambda_from_lpp(lpp_m);
    STOPPING_DISTANCE.median(lambda) - ADVANCE.shifted(lambda, -EXTREME_SD_UNITS)
        + BREADTH_WIDE.shifted(lambda, EXTREME_SD_UNITS) / 2.0
}

/// Eq. 13 from Table 2: `D_stop − D_stop^min + LOA` (leader stops).
pub fn eq13_stop_m(lpp_m: f64) -> f64 {
    let lambda = lambda_from_lpp(lpp_m);
    STOPPING_DISTANCE.median(lambda) - STOPPING_DISTANCE.shifted(lambda, -EXTREME_SD_UNITS)
        + LOA_OVER_LPP * lpp_m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lengths_where_eq14_is_shorter_than_the_hull_are_refused() {
        assert!(check_length(MIN_HEADWAY_LPP_M).is_ok());
        assert!(check_length(11.6).is_err());
        // At 11.6 m: 1.1·30.15 − 2.2·11.06 + 0.6·6.29 = 12.65 < 12.76 m.
        assert!(check_length(11.6).unwrap_err().contains("12.8 m"));
        assert!(check_length(500.0).is_ok());
    }

    #[test]
    fn eq14_15_by_hand_for_100_m() {
        // 100^1.39 = 602.56, 100^0.98 = 91.201, 100^0.75 = 31.623.
        // turn = 662.81 − 200.64 + 18.97 = 481.15 m; stop = 662.81 − 301.28 + 110 = 471.53 m.
        let h = MinHeadway::eq14_15(100.0);
        assert!((h.turn_m - 481.15).abs() < 0.05);
        assert!((h.stop_m - 471.53).abs() < 0.05);
        assert!((h.governing_m() - h.turn_m).abs() < 1e-12);
    }

    #[test]
    fn table2_coefficients_round_to_the_printed_ones() {
        // D_stop = 10^0.04 = 1.0965 ≈ 1.1; D_A^min = 10^(0.56−0.22) = 2.1878 ≈ 2.2;
        // B^max/2 = 10^(−0.274+0.36)/2 = 0.6095 ≈ 0.6; D_stop^min = 10^(0.04−0.34) = 0.5012 ≈ 0.5.
        assert!((STOPPING_DISTANCE.median(0.0) - 1.0965).abs() < 1e-4);
        assert!((ADVANCE.shifted(0.0, -2.0) - 2.1878).abs() < 1e-4);
        assert!((BREADTH_WIDE.shifted(0.0, 2.0) / 2.0 - 0.6095).abs() < 1e-4);
        assert!((STOPPING_DISTANCE.shifted(0.0, -2.0) - 0.5012).abs() < 1e-4);
    }

    #[test]
    fn closed_forms_agree_with_table2_within_their_rounding() {
        // The rounded coefficients (1.1 vs 1.0965 etc.) move each term by under
        // 1 %. Worked out by hand at 25 m: eq. 12 = 51.74 m vs eq. 14 = 51.64 m,
        // eq. 13 = 79.72 m vs eq. 15 = 80.14 m. Over 16–250 m both stay within 1 %.
        for lpp_m in [16.0, 25.0, 50.0, 100.0, 250.0] {
            let turn = eq14_turn_m(lpp_m) / eq12_turn_m(lpp_m) - 1.0;
            let stop = eq15_stop_m(lpp_m) / eq13_stop_m(lpp_m) - 1.0;
            assert!(turn.abs() < 0.01, "{lpp_m}: turn {turn}");
            assert!(stop.abs() < 0.01, "{lpp_m}: stop {stop}");
        }
    }
}
