//! The rear blocking area (`docs/models.md` §1.5, Fujii eq. 5 and 6).
//!
//! A half ellipse centred on the leader's bow, lying behind it, with
//! semi-axis `r` along the course and `s` across it. No other bow may enter
//! it. Eq. 6 holds at the regression speed `V^co`; how `r` depends on speed
//! is unknown (§1.5), so it is a parameter here: `r = r^co (V / V^co)^k`
//! with speed exponent `k = ∂ log r / ∂σ`, default 0.
//!
//! # References
//! Fujii (`docs/models.md` References 1), §1.5, eq. 5 and 6.

use crate::model::regression::BREADTH_WIDE;
use crate::model::traffic::speed::regression_speed_kn;
use crate::model::units::lambda_from_lpp;

/// `s / r`, Fujii eq. 5.
pub const S_OVER_R: f64 = 0.55;
/// Intercept of eq. 6: `log10 r = 0.99 + 0.94 λ`.
pub const R_LOG10_INTERCEPT: f64 = 0.99;
/// Slope of eq. 6.
pub const R_LOG10_SLOPE: f64 = 0.94;
/// Half-width of the band of eq. 6, in log10 units (`± 0.07`).
pub const R_LOG10_BAND: f64 = 0.07;

/// `r^co` (m) at the regression speed, Fujii eq. 6:
/// `log10 r = 0.99 + 0.94 λ`.
///
/// ```
/// // Lpp = 25 m: log10 r = 0.99 + 0.94·1.39794 = 2.304064, r = 201.40 m.
/// let r_m = fairway::model::traffic::blocking::r_co_m(25.0);
/// assert!((r_m - 201.40).abs() < 0.01);
/// ```
pub fn r_co_m(lpp_m: f64) -> f64 {
    10f64.powf(R_LOG10_INTERCEPT + R_LOG10_SLOPE * lambda_from_lpp(lpp_m))
}

/// The `± 0.07` band of eq. 6: `(r_low_m, r_high_m)`.
pub fn r_co_band_m(lpp_m: f64) -> (f64, f64) {
    let r_m = r_co_m(lpp_m);
    let factor = 10f64.powf(R_LOG10_BAND);
    (r_m / factor, r_m * factor)
}

/// Parameters that turn eq. 5 and 6 into a blocking area for one ship.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BlockingParams {
    /// Speed exponent `k = ∂ log r / ∂σ` (eq. 11): `r = r^co (V/V^co)^k`.
    /// Default 0: `r` does not depend on speed.
    pub speed_exponent: f64,
    /// `s / r`. Default 0.55 (eq. 5).
    pub s_over_r: f64,
    /// Offset added to `log10 r`, to evaluate inside the `± 0.07` band of
    /// eq. 6. Default 0.
    pub r_log10_offset: f64,
    /// Factor on `r` (and so on `s`), for closed-loop tests of estimating
    /// the area back from tracks. Default 1.
    pub r_scale: f64,
}

impl Default for BlockingParams {
    fn default() -> Self {
        Self {
            speed_exponent: 0.0,
            s_over_r: S_OVER_R,
            r_log10_offset: 0.0,
            r_scale: 1.0,
        }
    }
}

/// Semi-axes of one ship's rear blocking area.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BlockingArea {
    /// Semi-axis along the course, m.
    pub r_m: f64,
    /// Semi-axis across the course, m.
    pub s_m: f64,
}

impl BlockingArea {
    /// The area of a ship of length `lpp_m` sailing at `speed_kn`
    /// (eq. 5, 6, with the speed exponent of `params`).
    ///
    /// ```
    /// use fairway::model::traffic::blocking::{BlockingArea, BlockingParams};
    /// use fairway::model::traffic::speed::regression_speed_kn;
    /// let area = BlockingArea::new(25.0, regression_speed_kn(25.0), &BlockingParams::default());
    /// // s = 0.55 r = 0.55 · 201.40 = 110.77 m.
    /// assert!((area.s_m - 110.77).abs() < 0.01);
    /// ```
    pub fn new(lpp_m: f64, speed_kn: f64, params: &BlockingParams) -> Self {
        let speed_ratio = speed_kn / regression_speed_kn(lpp_m);
        let r_m = r_co_m(lpp_m)
            * 10f64.powf(params.r_log10_offset)
            * params.r_scale
            * speed_ratio.powf(params.speed_exponent);
        Self {
            r_m,
            s_m: params.s_over_r * r_m,
        }
    }

    /// Fujii's area at the regression speed, eq. 5 and 6.
    pub fn fujii(lpp_m: f64) -> Self {
        Self::new(
            lpp_m,
            regression_speed_kn(lpp_m),
            &BlockingParams::default(),
        )
    }

    /// `r · s` (m²), the scale of every density in §1.6.
    pub fn r_s_m2(&self) -> f64 {
        self.r_m * self.s_m
    }

    /// Checks that the area holds the hull of the ship it belongs to: `r`
    /// at least `Lpp` and `s` at least the Table 2 median breadth. An area
    /// smaller than its own hull lets a follower's bow into the leader's
    /// hull, and its capacities are not those of ships (`docs/models.md`
    /// §1.5). Enough parameters make that happen (a speed exponent of 5 at
    /// a tenth of `V^co`, a tiny `r_scale`); they are refused.
    ///
    /// ```
    /// use fairway::model::traffic::blocking::{BlockingArea, BlockingParams};
    /// assert!(BlockingArea::fujii(25.0).check_holds_hull(25.0).is_ok());
    /// // k = 5 at 0.5 kn: r = 201.40 · (0.5 / 8.3677)^5 = 1.534e-4 m, s = 0.55 r.
    /// let params = BlockingParams { speed_exponent: 5.0, ..BlockingParams::default() };
    /// let tiny = BlockingArea::new(25.0, 0.5, &params);
    /// assert_eq!(
    ///     tiny.check_holds_hull(25.0).unwrap_err(),
    ///     "the blocking area (r 1.5e-4 m, s 8.4e-5 m) is smaller than the ship's own hull \
    ///      (Lpp 25.0 m, breadth 6.0 m): r must be at least Lpp and s at least the breadth"
    /// );
    /// ```
    pub fn check_holds_hull(&self, lpp_m: f64) -> Result<(), String> {
        let breadth_m = BREADTH_WIDE.median(lambda_from_lpp(lpp_m));
        if self.r_m >= lpp_m && self.s_m >= breadth_m {
            return Ok(());
        }
        let short = |v: f64| {
            if v >= 0.1 {
                format!("{v:.1}")
            } else {
                format!("{v:.1e}")
            }
        };
        Err(format!(
            "the blocking area (r {} m, s {} m) is smaller than the ship's own hull \
             (Lpp {lpp_m:.1} m, breadth {breadth_m:.1} m): r must be at least Lpp and s at least \
             the breadth",
            short(self.r_m),
            short(self.s_m)
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq6_by_hand_for_100_m() {
        // λ = 2: log10 r = 0.99 + 1.88 = 2.87 → r = 741.31 m; s = 407.72 m.
        let area = BlockingArea::fujii(100.0);
        assert!((area.r_m - 741.31).abs() < 0.01);
        assert!((area.s_m - 407.72).abs() < 0.01);
    }

    #[test]
    fn band_is_plus_minus_0_07_in_log10() {
        // 10^0.07 = 1.174898: 201.402 / 1.174898 = 171.42, 201.402 · 1.174898 = 236.63.
        let (low_m, high_m) = r_co_band_m(25.0);
        assert!((low_m - 171.42).abs() < 0.01);
        assert!((high_m - 236.63).abs() < 0.01);
    }

    #[test]
    fn speed_exponent_scales_r_and_s() {
        // k = 1, V = V^co / 2 → r halves.
        let lpp_m = 50.0;
        let params = BlockingParams {
            speed_exponent: 1.0,
            ..BlockingParams::default()
        };
        let slow = BlockingArea::new(lpp_m, regression_speed_kn(lpp_m) / 2.0, &params);
        assert!((slow.r_m - r_co_m(lpp_m) / 2.0).abs() < 1e-9);
        assert!((slow.s_m / slow.r_m - 0.55).abs() < 1e-12);
        // k = 0: speed does not matter.
        let fixed = BlockingArea::new(lpp_m, 3.0, &BlockingParams::default());
        assert!((fixed.r_m - r_co_m(lpp_m)).abs() < 1e-9);
    }
}
