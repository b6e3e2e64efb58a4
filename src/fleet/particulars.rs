//! A ship's particulars, from its length through Fujii's regressions
//! (`docs/models.md` §1.2–1.4).
//!
//! Rows used: full-load speed (eq. 4); the register-plus-wooden rows for
//! gross tonnage, breadth and depth, because they reach down to `λ = 1.2`;
//! the trial rows for turning and stopping; Table 3 for LOA.

use rand::Rng;

use super::residual::{DEFAULT_TRUNCATION_SD, ResidualError, TruncatedNormal};
use crate::model::regression::{
    ADVANCE, BREADTH_WIDE, DEPTH_WIDE, FULL_LOAD_SPEED, GROSS_TONNAGE_WIDE, Regression,
    STOPPING_DISTANCE, TACTICAL_DIAMETER, TRANSFER, TURNING_RADIUS,
};
use crate::model::traffic::loa::loa_from_lpp;
use crate::model::traffic::speed::SPEED_RESIDUAL_SD_LOG10;
use crate::model::units::lambda_from_lpp;

/// The Table 2 rows a ship is sampled from, in sampling order.
pub const SAMPLED_ROWS: [Regression; 9] = [
    FULL_LOAD_SPEED,
    GROSS_TONNAGE_WIDE,
    BREADTH_WIDE,
    DEPTH_WIDE,
    ADVANCE,
    TRANSFER,
    TACTICAL_DIAMETER,
    TURNING_RADIUS,
    STOPPING_DISTANCE,
];

/// How the particulars scatter about the Table 2 medians.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Residuals {
    /// Speed residual; SD 0.063 by default (eq. 4), or 0 for the median.
    speed: TruncatedNormal,
    /// Whether the other rows scatter with their own Table 2 SD.
    other_rows: bool,
}

impl Residuals {
    /// Every quantity at its Table 2 median.
    pub fn none() -> Self {
        Self {
            speed: TruncatedNormal::new(0.0, DEFAULT_TRUNCATION_SD).expect("0 is a valid SD"),
            other_rows: false,
        }
    }

    /// Every quantity with its Table 2 SD, speed with `speed_sd_log10`; all
    /// truncated at `± 3 SD`.
    ///
    /// ```
    /// use fairway::fleet::particulars::Residuals;
    /// assert!(Residuals::table2(0.063).is_ok());
    /// assert!(Residuals::table2(f64::NAN).is_err());
    /// ```
    pub fn table2(speed_sd_log10: f64) -> Result<Self, ResidualError> {
        Ok(Self {
            speed: TruncatedNormal::new(speed_sd_log10, DEFAULT_TRUNCATION_SD)?,
            other_rows: true,
        })
    }
}

impl Default for Residuals {
    /// Table 2 SDs, with the speed SD of eq. 4 (0.063).
    fn default() -> Self {
        Self::table2(SPEED_RESIDUAL_SD_LOG10).expect("0.063 is a valid SD")
    }
}

/// One ship's particulars (m, kn, t).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ShipParticulars {
    /// Length between perpendiculars, m.
    pub lpp_m: f64,
    /// Length overall (Table 3), m.
    pub loa_m: f64,
    /// Moulded breadth, m.
    pub breadth_m: f64,
    /// Moulded depth, m.
    pub depth_m: f64,
    /// Gross tonnage, t.
    pub gross_tonnage_t: f64,
    /// Desired (full-load) speed, kn.
    pub speed_kn: f64,
    /// Advance in a turn, m.
    pub advance_m: f64,
    /// Transfer in a turn, m.
    pub transfer_m: f64,
    /// Tactical diameter, m.
    pub tactical_diameter_m: f64,
    /// Steady turning radius, m.
    pub turning_radius_m: f64,
    /// Crash-stop distance, m.
    pub stopping_distance_m: f64,
}

impl ShipParticulars {
    /// The main dimensions, for the drift model.
    pub fn hull(&self) -> crate::model::wind::drift::HullDimensions {
        crate::model::wind::drift::HullDimensions {
            lpp_m: self.lpp_m,
            loa_m: self.loa_m,
            breadth_m: self.breadth_m,
            depth_m: self.depth_m,
        }
    }

    /// The Table 2 medians for a ship of length `lpp_m`.
    ///
    /// ```
    /// use fairway::fleet::particulars::ShipParticulars;
    /// let ship = ShipParticulars::median(25.0);
    /// // log10 B = 0.751·1.39794 − 0.274 = 0.775853 → 5.968 m.
    /// assert!((ship.breadth_m - 5.968).abs() < 1e-3);
    /// ```
    pub fn median(lpp_m: f64) -> Self {
        Self::from_values(
            lpp_m,
            SAMPLED_ROWS.map(|row| row.median(lambda_from_lpp(lpp_m))),
        )
    }

    /// Samples a ship of length `lpp_m`. Draws come from `rng` in the order
    /// of [`SAMPLED_ROWS`], one per row, so a seed gives the same ship on
    /// any machine.
    pub fn sample<R: Rng + ?Sized>(lpp_m: f64, residuals: &Residuals, rng: &mut R) -> Self {
        let lambda = lambda_from_lpp(lpp_m);
        let mut values = [0.0; SAMPLED_ROWS.len()];
        for (i, (value, row)) in values.iter_mut().zip(SAMPLED_ROWS).enumerate() {
            let epsilon = if i == 0 {
                residuals.speed.sample(rng)
            } else if residuals.other_rows {
                TruncatedNormal::new(row.sd_log10, DEFAULT_TRUNCATION_SD)
                    .expect("Table 2 SDs are valid")
                    .sample(rng)
            } else {
                0.0
            };
            *value = 10f64.powf(row.log10_median(lambda) + epsilon);
        }
        Self::from_values(lpp_m, values)
    }

    fn from_values(lpp_m: f64, values: [f64; SAMPLED_ROWS.len()]) -> Self {
        let [
            speed_kn,
            gross_tonnage_t,
            breadth_m,
            depth_m,
            advance_m,
            transfer_m,
            tactical_diameter_m,
            turning_radius_m,
            stopping_distance_m,
        ] = values;
        Self {
            lpp_m,
            loa_m: loa_from_lpp(lpp_m),
            breadth_m,
            depth_m,
            gross_tonnage_t,
            speed_kn,
            advance_m,
            transfer_m,
            tactical_diameter_m,
            turning_radius_m,
            stopping_distance_m,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn medians_by_hand_for_100_m() {
        // λ = 2: V = 10^1.096 = 12.474 kn; GT = 10^3.60 = 3981 t;
        // D_T = 10^2.50 = 316.2 m; LOA = 100/0.93 = 107.53 m.
        let ship = ShipParticulars::median(100.0);
        assert!((ship.speed_kn - 12.474).abs() < 1e-3);
        assert!((ship.gross_tonnage_t - 3981.07).abs() < 0.01);
        assert!((ship.tactical_diameter_m - 316.23).abs() < 0.01);
        assert!((ship.loa_m - 107.527).abs() < 1e-3);
    }

    #[test]
    fn no_residuals_gives_the_median() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let ship = ShipParticulars::sample(40.0, &Residuals::none(), &mut rng);
        assert_eq!(ship, ShipParticulars::median(40.0));
    }

    #[test]
    fn same_seed_same_ship() {
        let residuals = Residuals::default();
        let a = ShipParticulars::sample(40.0, &residuals, &mut ChaCha8Rng::seed_from_u64(9));
        let b = ShipParticulars::sample(40.0, &residuals, &mut ChaCha8Rng::seed_from_u64(9));
        assert_eq!(a, b);
    }

    #[test]
    fn breadth_scatter_is_the_table2_sd() {
        // log10(B / median) should have SD 0.18·0.986579 = 0.17758 (truncated at 3 SD);
        // standard error at n = 20 000 is 0.18/√40 000 = 0.0009.
        let residuals = Residuals::default();
        let median = ShipParticulars::median(60.0).breadth_m;
        let mut rng = ChaCha8Rng::seed_from_u64(21);
        let logs: Vec<f64> = (0..20_000)
            .map(|_| {
                (ShipParticulars::sample(60.0, &residuals, &mut rng).breadth_m / median).log10()
            })
            .collect();
        let n = logs.len() as f64;
        let mean = crate::model::stats::mean(&logs);
        let sd = crate::model::stats::sample_sd(&logs, mean);
        assert!((sd - 0.177_58).abs() < 4.0 * 0.0009, "sd {sd}");
        assert!(mean.abs() < 4.0 * 0.18 / n.sqrt(), "mean {mean}");
    }
}
