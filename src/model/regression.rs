//! Fujii's size regressions (`docs/models.md` §1.2–1.3, Table 2), held as data.
//!
//! Each row has the form `log10 Y = a λ + b`, with `λ = log10(Lpp / 1 m)`,
//! a residual standard deviation `SD` in log10 units, the number of ships and
//! the `λ` range the fit covers. The rows are transcribed exactly; nothing is
//! refitted.
//!
//! # References
//! Y. Fujii, "Navigational traffic phenomena on narrow straits, B-I",
//! Table 2 and eq. 4 (restated in `docs/models.md` §1.2–1.3).

/// What a Table 2 row predicts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// Full-load (service) speed `V`, kn.
    FullLoadSpeed,
    /// Speed observed by radar in the Uraga Suido, kn.
    ObservedSpeedUraga,
    /// Speed observed by radar in the Keihin canal (tugs excluded), kn.
    ObservedSpeedKeihin,
    /// Gross tonnage `GT`, t.
    GrossTonnage,
    /// Moulded breadth `B`, m.
    Breadth,
    /// Moulded depth `D`, m.
    Depth,
    /// Advance `D_A` in a turning trial, m.
    Advance,
    /// Transfer `D_t` in a turning trial, m.
    Transfer,
    /// Tactical diameter `D_T`, m.
    TacticalDiameter,
    /// Steady turning radius `D_p`, m.
    TurningRadius,
    /// Stopping distance `D_stop` in a crash-stop trial, m.
    StoppingDistance,
}

/// The data set a Table 2 row was fitted to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DataSource {
    /// The ship register (steel ships of at least 100 GT).
    Register,
    /// The register plus wooden ships, which reaches shorter lengths.
    RegisterAndWooden,
    /// Radar observations of traffic.
    Radar,
    /// Sea trials.
    Trials,
}

/// One row of Table 2: `log10 Y = slope · λ + intercept`, residual SD in log10.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Regression {
    /// What the row predicts.
    pub quantity: Quantity,
    /// Unit of `Y`.
    pub unit: &'static str,
    /// Slope `a` of `log10 Y` on `λ`.
    pub slope: f64,
    /// Intercept `b`.
    pub intercept: f64,
    /// Residual standard deviation, in log10 units.
    pub sd_log10: f64,
    /// The same spread as the paper prints it, in percent.
    pub sd_percent: f64,
    /// Number of ships in the fit.
    pub ships_n: u32,
    /// Lower end of the `λ` range the fit covers.
    pub lambda_min: f64,
    /// Upper end of the `λ` range the fit covers.
    pub lambda_max: f64,
    /// Data the row was fitted to.
    pub source: DataSource,
}

impl Regression {
    /// `a λ + b`: the median of `log10 Y` at length `λ`.
    pub fn log10_median(&self, lambda: f64) -> f64 {
        self.slope * lambda + self.intercept
    }

    /// The median `Y = 10^(a λ + b)` at length `λ`.
    ///
    /// ```
    /// use fairway::model::regression::FULL_LOAD_SPEED;
    /// // λ = 2 (Lpp = 100 m): log10 V = 0.288·2 + 0.520 = 1.096, V = 12.47 kn.
    /// let speed_kn = FULL_LOAD_SPEED.median(2.0);
    /// assert!((speed_kn - 12.473).abs() < 1e-3);
    /// ```
    pub fn median(&self, lambda: f64) -> f64 {
        10f64.powf(self.log10_median(lambda))
    }

    /// `Y` moved by `sd_units` residual standard deviations in log10:
    /// `10^(a λ + b + sd_units · SD)`. Fujii's "max"/"min" values in
    /// Appendix IV are `sd_units = ±2`.
    pub fn shifted(&self, lambda: f64, sd_units: f64) -> f64 {
        10f64.powf(self.log10_median(lambda) + sd_units * self.sd_log10)
    }

    /// Whether `λ` lies inside the range the row was fitted on.
    pub fn covers(&self, lambda: f64) -> bool {
        (self.lambda_min..=self.lambda_max).contains(&lambda)
    }
}

/// Builds a row; keeps the table below one line per row.
#[allow(clippy::too_many_arguments)] // mirrors the columns of Table 2 one to one
const fn row(
    quantity: Quantity,
    unit: &'static str,
    slope: f64,
    intercept: f64,
    sd_log10: f64,
    sd_percent: f64,
    ships_n: u32,
    lambda_range: (f64, f64),
    source: DataSource,
) -> Regression {
    Regression {
        quantity,
        unit,
        slope,
        intercept,
        sd_log10,
        sd_percent,
        ships_n,
        lambda_min: lambda_range.0,
        lambda_max: lambda_range.1,
        source,
    }
}

use DataSource::{Radar, Register, RegisterAndWooden, Trials};
use Quantity::*;

/// Full-load speed, eq. 4: `log10 V[kn] = 0.288 λ + 0.520`, SD 0.063.
pub const FULL_LOAD_SPEED: Regression = row(
    FullLoadSpeed,
    "kn",
    0.288,
    0.520,
    0.063,
    16.0,
    1510,
    (1.4, 2.4),
    Register,
);
/// Observed speed in the Uraga Suido (radar).
pub const OBSERVED_SPEED_URAGA: Regression = row(
    ObservedSpeedUraga,
    "kn",
    0.205,
    0.607,
    0.094,
    24.0,
    120,
    (1.7, 2.3),
    Radar,
);
/// Observed speed in the Keihin canal (radar, tugs excluded).
pub const OBSERVED_SPEED_KEIHIN: Regression = row(
    ObservedSpeedKeihin,
    "kn",
    0.271,
    0.505,
    0.085,
    22.0,
    513,
    (1.0, 1.6),
    Radar,
);
/// Gross tonnage, register plus wooden ships.
pub const GROSS_TONNAGE_WIDE: Regression = row(
    GrossTonnage,
    "t",
    2.65,
    -1.70,
    0.080,
    20.0,
    167,
    (1.2, 2.4),
    RegisterAndWooden,
);
/// Gross tonnage, register only.
pub const GROSS_TONNAGE_REGISTER: Regression = row(
    GrossTonnage,
    "t",
    2.73,
    -1.85,
    0.057,
    14.0,
    92,
    (1.6, 2.4),
    Register,
);
/// Moulded breadth, register plus wooden ships.
pub const BREADTH_WIDE: Regression = row(
    Breadth,
    "m",
    0.751,
    -0.274,
    0.18,
    51.0,
    167,
    (1.2, 2.4),
    RegisterAndWooden,
);
/// Moulded breadth, register only.
pub const BREADTH_REGISTER: Regression = row(
    Breadth,
    "m",
    0.855,
    -0.532,
    0.14,
    38.0,
    92,
    (1.6, 2.4),
    Register,
);
/// Moulded depth, register plus wooden ships.
pub const DEPTH_WIDE: Regression = row(
    Depth,
    "m",
    0.844,
    -0.767,
    0.19,
    55.0,
    167,
    (1.2, 2.4),
    RegisterAndWooden,
);
/// Moulded depth, register only.
pub const DEPTH_REGISTER: Regression = row(
    Depth,
    "m",
    0.928,
    -0.930,
    0.15,
    41.0,
    92,
    (1.6, 2.4),
    Register,
);
/// Advance in a turning trial.
pub const ADVANCE: Regression = row(
    Advance,
    "m",
    0.98,
    0.56,
    0.11,
    29.0,
    100,
    (1.2, 2.4),
    Trials,
);
/// Transfer in a turning trial.
pub const TRANSFER: Regression = row(
    Transfer,
    "m",
    1.11,
    -0.04,
    0.15,
    41.0,
    91,
    (1.2, 2.4),
    Trials,
);
/// Tactical diameter.
pub const TACTICAL_DIAMETER: Regression = row(
    TacticalDiameter,
    "m",
    0.99,
    0.52,
    0.12,
    29.0,
    54,
    (1.2, 2.4),
    Trials,
);
/// Steady turning radius.
pub const TURNING_RADIUS: Regression = row(
    TurningRadius,
    "m",
    1.03,
    0.23,
    0.18,
    51.0,
    49,
    (1.2, 2.4),
    Trials,
);
/// Stopping distance.
pub const STOPPING_DISTANCE: Regression = row(
    StoppingDistance,
    "m",
    1.39,
    0.04,
    0.17,
    48.0,
    28,
    (1.2, 2.4),
    Trials,
);

/// All fourteen rows of Table 2, in the paper's order.
pub const TABLE_2: [Regression; 14] = [
    FULL_LOAD_SPEED,
    OBSERVED_SPEED_URAGA,
    OBSERVED_SPEED_KEIHIN,
    GROSS_TONNAGE_WIDE,
    GROSS_TONNAGE_REGISTER,
    BREADTH_WIDE,
    BREADTH_REGISTER,
    DEPTH_WIDE,
    DEPTH_REGISTER,
    ADVANCE,
    TRANSFER,
    TACTICAL_DIAMETER,
    TURNING_RADIUS,
    STOPPING_DISTANCE,
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_has_every_row_once() {
        assert_eq!(TABLE_2.len(), 14);
        let total_ships: u32 = TABLE_2.iter().map(|r| r.ships_n).sum();
        // 1510+120+513+167+92+167+92+167+92+100+91+54+49+28, added by hand.
        assert_eq!(total_ships, 3242);
    }

    #[test]
    fn sd_percent_matches_sd_log10_except_one_misprint() {
        // The paper's percentage is (10^SD − 1)·100, rounded: 10^0.063 = 1.156 → 16 %.
        // One row disagrees: tactical diameter prints SD 0.12 with 29 %, but
        // 10^0.12 = 1.318 → 32 %. We keep the log10 SD (what the model uses)
        // and record the disagreement here rather than hide it.
        let mismatched: Vec<Quantity> = TABLE_2
            .iter()
            .filter(|r| ((10f64.powf(r.sd_log10) - 1.0) * 100.0 - r.sd_percent).abs() >= 1.0)
            .map(|r| r.quantity)
            .collect();
        assert_eq!(mismatched, vec![Quantity::TacticalDiameter]);
    }

    #[test]
    fn every_row_at_100_m_by_hand() {
        // λ = 2: log10 Y = 2a + b, read off docs/models.md Table 2 and
        // raised by hand (e.g. GT register: 2·2.73 − 1.85 = 3.61 → 4073.8 t).
        let expected = [
            (FULL_LOAD_SPEED, 12.4738),
            (OBSERVED_SPEED_URAGA, 10.3992),
            (OBSERVED_SPEED_KEIHIN, 11.1429),
            (GROSS_TONNAGE_WIDE, 3981.07),
            (GROSS_TONNAGE_REGISTER, 4073.80),
            (BREADTH_WIDE, 16.9044),
            (BREADTH_REGISTER, 15.0661),
            (DEPTH_WIDE, 8.33681),
            (DEPTH_REGISTER, 8.43335),
            (ADVANCE, 331.131),
            (TRANSFER, 151.356),
            (TACTICAL_DIAMETER, 316.228),
            (TURNING_RADIUS, 194.984),
            (STOPPING_DISTANCE, 660.693),
        ];
        for (row, value) in expected {
            let got = row.median(2.0);
            assert!(
                (got / value - 1.0).abs() < 1e-5,
                "{:?}: {got} vs {value}",
                row.quantity
            );
        }
    }

    #[test]
    fn breadth_of_a_25_m_ship_by_hand() {
        // λ = log10 25 = 1.39794; log10 B = 0.751·1.39794 − 0.274 = 0.775853;
        // B = 10^0.775853 = 5.9683 m.
        let lambda = 25f64.log10();
        assert!((BREADTH_WIDE.median(lambda) - 5.9683).abs() < 1e-3);
        // +2 SD: 10^(0.775853 + 0.36) = 13.673 m.
        assert!((BREADTH_WIDE.shifted(lambda, 2.0) - 13.673).abs() < 1e-2);
    }

    #[test]
    fn stopping_distance_of_a_100_m_ship_by_hand() {
        // log10 D_stop = 1.39·2 + 0.04 = 2.82 → 660.69 m.
        assert!((STOPPING_DISTANCE.median(2.0) - 660.693).abs() < 1e-2);
    }

    #[test]
    fn coverage_follows_the_lambda_range() {
        assert!(OBSERVED_SPEED_KEIHIN.covers(1.3));
        assert!(!OBSERVED_SPEED_KEIHIN.covers(1.7));
        assert!(FULL_LOAD_SPEED.covers(2.4));
    }
}
