//! The theoretical capacity of one fairway case: every yardstick that a
//! simulated flow is judged against (`docs/simulator.md` §5 "Theory alongside").
//!
//! A [`CapacityCase`] is validated and resolved into a [`CapacityTheory`]:
//! eq. 10 with its band (and eq. 11 for another group speed), eq. 8 from its
//! parts, the strip packing of Appendix III with Oler's bound, lanes
//! (Appendix IV), the hexagonal density (eq. 7) and the headways of eq. 14
//! and 15. The field names of [`CapacityTheory`] are the JSON contract of
//! `fairway capacity --json`.
//!
//! # References
//! Fujii (`docs/models.md` References 1), §1.5–1.11.

use serde::Serialize;

use crate::model::domain::{self, Bounds};
use crate::model::regression::BREADTH_WIDE;
use crate::model::traffic::blocking::{BlockingArea, BlockingParams, r_co_band_m};
use crate::model::traffic::capacity::{
    eq2_ships_per_s, eq10_ships_per_h, eq11_log10_correction, ships_per_h,
};
use crate::model::traffic::headway::{MinHeadway, check_length};
use crate::model::traffic::lanes::lane_packing;
use crate::model::traffic::packing::{HEX_PACKING_NUMBER, rho_max_per_m2};
use crate::model::traffic::speed::regression_speed_kn;
use crate::model::traffic::strip::strip_packing;
use crate::model::units::{M2_PER_KM2, kn_to_mps, lambda_from_lpp};

/// `λ` range covered by both Table 2 and eq. 6 (Keihin and Uraga data).
pub const FITTED_LAMBDA_RANGE: (f64, f64) = (1.0, 2.4);

/// One case to evaluate: a ship length in a fairway.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CapacityCase {
    /// Ship length between perpendiculars, m.
    pub lpp_m: f64,
    /// Navigable fairway width, m.
    pub width_m: f64,
    /// Bow clearance from each bank, m; `None` for the default `s/2`.
    pub bank_clearance_m: Option<f64>,
    /// Group speed, kn; `None` for the regression speed `V^co` (eq. 4).
    pub speed_kn: Option<f64>,
    /// Blocking-area parameters (speed exponent, `s/r`).
    pub blocking: BlockingParams,
}

impl CapacityCase {
    /// A case at the regression speed with the default blocking area and
    /// bank clearance.
    pub fn new(lpp_m: f64, width_m: f64) -> Self {
        Self {
            lpp_m,
            width_m,
            bank_clearance_m: None,
            speed_kn: None,
            blocking: BlockingParams::default(),
        }
    }
}

/// Why a case cannot be evaluated. Each variant carries the value and says
/// what to change.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TheoryError {
    /// A quantity lies outside its range.
    #[error("{quantity} {message}")]
    OutOfRange {
        /// Which quantity.
        quantity: &'static str,
        /// The range and the value given.
        message: String,
    },
    /// The blocking area is smaller than the ship's hull
    /// ([`BlockingArea::check_holds_hull`]).
    #[error("{0}")]
    AreaBelowHull(String),
    /// The fairway is narrower than one lane: bows cannot keep the bank
    /// clearance on both sides.
    #[error(
        "width_m {width_m} m is below a single lane for Lpp {lpp_m} m: bows must keep \
         {bank_clearance_m:.1} m from each bank, so the width must be at least {min_width_m:.1} m"
    )]
    WidthBelowOneLane {
        /// The width given, m.
        width_m: f64,
        /// The smallest width that holds one lane, `2b`, m.
        min_width_m: f64,
        /// The bank clearance in force, m.
        bank_clearance_m: f64,
        /// The ship length, m.
        lpp_m: f64,
    },
}

/// Eq. 10 (with eq. 11 when the group speed is not `V^co`), ships/h.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Eq10Capacity {
    /// Central value, ships/h.
    pub ships_per_h: f64,
    /// Low end of the `± 0.14` band, ships/h.
    pub low_ships_per_h: f64,
    /// High end of the `± 0.14` band, ships/h.
    pub high_ships_per_h: f64,
}

/// Strip packing of Appendix III, ships/h.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StripCapacity {
    /// Capacity of the densest staggered arrangement, ships/h.
    pub ships_per_h: f64,
    /// Its number of rows.
    pub rows: u32,
    /// Across-track spacing between neighbouring rows, m (0 for one row).
    pub spacing_m: f64,
    /// Along-track bow-to-bow pitch within a row, m.
    pub pitch_m: f64,
    /// Packing number `ρ r s` over the whole width.
    pub packing_rs: f64,
    /// Capacity over eq. 10.
    pub ratio_to_eq10: f64,
    /// Oler's proven upper bound for any arrangement, ships/h.
    pub upper_bound_ships_per_h: f64,
}

/// Lanes of Appendix IV, ships/h.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LanesCapacity {
    /// Capacity, ships/h.
    pub ships_per_h: f64,
    /// Number of lanes.
    pub lanes: u32,
    /// Packing number `ρ r s` over the whole width.
    pub packing_rs: f64,
    /// Capacity over eq. 10.
    pub ratio_to_eq10: f64,
}

/// The hexagonal close packing of eq. 7.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HexDensity {
    /// `ρ_max`, bows per km².
    pub density_per_km2: f64,
    /// `ρ_max r s = 2/√3`.
    pub packing_rs: f64,
}

/// A low and a high value, m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RangeM {
    /// Low end, m.
    pub low: f64,
    /// High end, m.
    pub high: f64,
}

/// Every theoretical yardstick for one case. The field names are the JSON
/// contract of `fairway capacity --json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CapacityTheory {
    /// Ship length between perpendiculars, m.
    pub lpp_m: f64,
    /// `λ = log10 Lpp`.
    pub lambda: f64,
    /// Fairway width, m.
    pub width_m: f64,
    /// Bow clearance from each bank, m.
    pub bank_clearance_m: f64,
    /// Whether the bank clearance is the default `s/2`.
    pub bank_clearance_is_default: bool,
    /// Blocking-area semi-axis along the course, m (eq. 6).
    pub r_m: f64,
    /// Blocking-area semi-axis across the course, m (eq. 5).
    pub s_m: f64,
    /// The `± 0.07` band of eq. 6 at `V^co`, m.
    pub r_band_m: RangeM,
    /// Group speed, kn.
    pub speed_kn: f64,
    /// Group speed, m/s.
    pub speed_mps: f64,
    /// Regression speed `V^co` of eq. 4, kn.
    pub regression_speed_kn: f64,
    /// Speed exponent `∂ log r / ∂σ`.
    pub speed_exponent: f64,
    /// `W / s`.
    pub width_over_s: f64,
    /// Eq. 10 (and eq. 11), with its band.
    pub eq10: Eq10Capacity,
    /// Eq. 2/8 evaluated from its parts, ships/h.
    pub eq8_ships_per_h: f64,
    /// Strip packing, Appendix III.
    pub strip: StripCapacity,
    /// Lanes, Appendix IV.
    pub lanes: LanesCapacity,
    /// Hexagonal close packing, eq. 7.
    pub hex: HexDensity,
    /// Minimum headways of eq. 14 and 15 (null below
    /// [`crate::model::traffic::headway::MIN_HEADWAY_LPP_M`], where they
    /// are shorter than the ship).
    pub min_headway: Option<MinHeadway>,
    /// Notes on extrapolation and the like; empty when none apply.
    pub warnings: Vec<String>,
}

fn within(quantity: &'static str, value: f64, bounds: Bounds) -> Result<f64, TheoryError> {
    bounds
        .check(value)
        .map_err(|message| TheoryError::OutOfRange { quantity, message })
}

impl CapacityCase {
    /// Checks every input against its range ([`crate::model::domain`]),
    /// naming the first bad one.
    fn validate(&self) -> Result<(), TheoryError> {
        within("lpp_m", self.lpp_m, domain::LPP_M)?;
        within("width_m", self.width_m, domain::WIDTH_M)?;
        within("s_over_r", self.blocking.s_over_r, domain::S_OVER_R)?;
        if let Some(speed_kn) = self.speed_kn {
            within("speed_kn", speed_kn, domain::SPEED_KN)?;
        }
        if let Some(value) = self.bank_clearance_m {
            within("bank_clearance_m", value, domain::BANK_CLEARANCE_M)?;
            let least_m = least_bank_clearance_m(self.lpp_m);
            if value < least_m {
                return Err(TheoryError::OutOfRange {
                    quantity: "bank_clearance_m",
                    message: format!(
                        "{value} m is less than half the breadth of a {} m ship ({least_m:.3} m): \
                         its hull would cross the bank; give at least {:.2} m",
                        self.lpp_m,
                        (least_m * 100.0).ceil() / 100.0
                    ),
                });
            }
        }
        within(
            "speed_exponent",
            self.blocking.speed_exponent,
            domain::SPEED_EXPONENT,
        )?;
        Ok(())
    }
}

impl CapacityTheory {
    /// Evaluates every yardstick for `case`, or says which input is wrong.
    ///
    /// ```
    /// use fairway::model::traffic::theory::{CapacityCase, CapacityTheory};
    /// let keihin = CapacityTheory::evaluate(&CapacityCase::new(25.0, 250.0)).unwrap();
    /// assert_eq!(keihin.strip.rows, 2);
    /// assert!(keihin.strip.ships_per_h < keihin.eq10.ships_per_h);
    /// ```
    pub fn evaluate(case: &CapacityCase) -> Result<Self, TheoryError> {
        case.validate()?;
        let lpp_m = case.lpp_m;
        let regression_speed_kn = regression_speed_kn(lpp_m);
        let speed_kn = case.speed_kn.unwrap_or(regression_speed_kn);
        let speed_mps = kn_to_mps(speed_kn);
        let area = BlockingArea::new(lpp_m, speed_kn, &case.blocking);
        area.check_holds_hull(lpp_m)
            .map_err(TheoryError::AreaBelowHull)?;
        let bank_clearance_m = case.bank_clearance_m.unwrap_or(area.s_m / 2.0);
        let below_one_lane = || TheoryError::WidthBelowOneLane {
            width_m: case.width_m,
            min_width_m: 2.0 * bank_clearance_m,
            bank_clearance_m,
            lpp_m,
        };
        let strip =
            strip_packing(case.width_m, bank_clearance_m, &area).ok_or_else(below_one_lane)?;
        let lanes =
            lane_packing(case.width_m, bank_clearance_m, &area).ok_or_else(below_one_lane)?;

        let correction = 10f64.powf(eq11_log10_correction(
            lpp_m,
            speed_kn,
            case.blocking.speed_exponent,
        ));
        let eq10 = eq10_ships_per_h(case.width_m, lpp_m).scaled(correction);
        let to_ships_per_h = |ships_per_m: f64| ships_per_h(ships_per_m * speed_mps);
        let strip_ships_per_h = to_ships_per_h(strip.ships_per_m);
        let lanes_ships_per_h = to_ships_per_h(lanes.ships_per_m);
        let (r_low_m, r_high_m) = r_co_band_m(lpp_m);

        Ok(Self {
            lpp_m,
            lambda: lambda_from_lpp(lpp_m),
            width_m: case.width_m,
            bank_clearance_m,
            bank_clearance_is_default: case.bank_clearance_m.is_none(),
            r_m: area.r_m,
            s_m: area.s_m,
            r_band_m: RangeM {
                low: r_low_m,
                high: r_high_m,
            },
            speed_kn,
            speed_mps,
            regression_speed_kn,
            speed_exponent: case.blocking.speed_exponent,
            width_over_s: case.width_m / area.s_m,
            eq10: Eq10Capacity {
                ships_per_h: eq10.central,
                low_ships_per_h: eq10.low,
                high_ships_per_h: eq10.high,
            },
            eq8_ships_per_h: ships_per_h(eq2_ships_per_s(case.width_m, speed_mps, &area)),
            strip: StripCapacity {
                ships_per_h: strip_ships_per_h,
                rows: strip.rows,
                spacing_m: strip.row_spacing_m,
                pitch_m: strip.pitch_m,
                packing_rs: strip.packing_rs,
                ratio_to_eq10: strip_ships_per_h / eq10.central,
                upper_bound_ships_per_h: to_ships_per_h(strip.bound_ships_per_m),
            },
            lanes: LanesCapacity {
                ships_per_h: lanes_ships_per_h,
                lanes: lanes.lanes,
                packing_rs: lanes.packing_rs,
                ratio_to_eq10: lanes_ships_per_h / eq10.central,
            },
            hex: HexDensity {
                density_per_km2: rho_max_per_m2(&area) * M2_PER_KM2,
                packing_rs: HEX_PACKING_NUMBER,
            },
            min_headway: check_length(lpp_m)
                .is_ok()
                .then(|| MinHeadway::eq14_15(lpp_m)),
            warnings: warnings(lpp_m, bank_clearance_m, area.s_m, strip.packing_rs),
        })
    }
}

fn warnings(lpp_m: f64, bank_clearance_m: f64, s_m: f64, strip_packing_rs: f64) -> Vec<String> {
    let mut warnings = Vec::new();
    let lambda = lambda_from_lpp(lpp_m);
    let (low, high) = FITTED_LAMBDA_RANGE;
    if !(low..=high).contains(&lambda) {
        warnings.push(format!(
            "Lpp {lpp_m} m (λ = {lambda:.3}) is outside the {:.0}–{:.0} m range of Fujii's fits \
             (Table 2, eq. 6); every value is extrapolated",
            10f64.powf(low),
            10f64.powf(high)
        ));
    }
    if let Err(why) = check_length(lpp_m) {
        warnings.push(format!("no minimum headway: {why}"));
    }
    if strip_packing_rs > HEX_PACKING_NUMBER {
        warnings.push(bank_overhang_warning(
            bank_clearance_m,
            s_m,
            "the strip packing",
            strip_packing_rs,
        ));
    }
    warnings
}

/// Why a packing number per unit of fairway area, `what` at `packing_rs`,
/// can exceed the open plane's hexagonal limit: with a bank clearance
/// below `s/2` the areas reach over the banks, so the bound is the strip's
/// own (Oler's), not the plane's.
pub fn bank_overhang_warning(
    bank_clearance_m: f64,
    s_m: f64,
    what: &str,
    packing_rs: f64,
) -> String {
    format!(
        "{what} ρ·r·s {packing_rs:.3} lies above the hexagonal limit {HEX_PACKING_NUMBER:.4} of the \
         open plane: with a bank clearance of {bank_clearance_m:.1} m, below s/2 = {:.1} m, the \
         blocking areas reach over the banks, so more of them fit per unit of fairway area \
         (Oler's strip bound still holds)",
        s_m / 2.0
    )
}

/// The least bank clearance of a bow, m: half the Table 2 median breadth
/// of a ship of `lpp_m`, or its hull crosses the bank.
///
/// ```
/// // log10 B = 0.751·1.39794 − 0.274 = 0.775853 → B = 5.968 m.
/// let b_m = fairway::model::traffic::theory::least_bank_clearance_m(25.0);
/// assert!((b_m - 2.984).abs() < 1e-3);
/// ```
pub fn least_bank_clearance_m(lpp_m: f64) -> f64 {
    BREADTH_WIDE.median(lambda_from_lpp(lpp_m)) / 2.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keihin_canal_by_hand() {
        // Lpp 25 m, W 250 m: V = 8.3677 kn = 4.3047 m/s; r = 201.40, s = 110.77.
        // Strip: 2 rows, 2/201.40 per m → 4.3047·3600·2/201.40 = 153.89 ships/h.
        // Lanes: ⌊139.23/110.77⌋ + 1 = 2 lanes, the same 153.89 ships/h.
        // Eq. 10: 201.94 ships/h, so strip/eq. 10 = 0.7621, and lanes/eq. 10
        // the same.
        let t = CapacityTheory::evaluate(&CapacityCase::new(25.0, 250.0)).unwrap();
        assert!((t.speed_mps - 4.3047).abs() < 1e-4);
        assert!((t.strip.ships_per_h - 153.89).abs() < 0.01);
        assert_eq!(t.lanes.lanes, 2);
        assert!((t.lanes.ships_per_h - 153.89).abs() < 0.01);
        assert!((t.eq10.ships_per_h - 201.94).abs() < 0.01);
        assert!((t.strip.ratio_to_eq10 - 0.7621).abs() < 1e-4);
        assert!((t.lanes.ratio_to_eq10 - 0.7621).abs() < 1e-4);
        assert!((t.bank_clearance_m - 55.39).abs() < 0.01);
        assert!(t.warnings.is_empty());
    }

    #[test]
    fn width_below_one_lane_is_an_error() {
        // s = 110.77 m, so the default b = s/2 needs W ≥ 110.77 m.
        let err = CapacityTheory::evaluate(&CapacityCase::new(25.0, 100.0)).unwrap_err();
        assert!(
            matches!(err, TheoryError::WidthBelowOneLane { min_width_m, .. }
            if (min_width_m - 110.77).abs() < 0.01)
        );
        assert!(err.to_string().contains("at least 110.8 m"), "{err}");
    }

    #[test]
    fn bad_numbers_are_named_with_their_range() {
        let err = CapacityTheory::evaluate(&CapacityCase::new(-5.0, 250.0)).unwrap_err();
        assert_eq!(err.to_string(), "lpp_m must be from 1 to 500 m, got -5");
        let err = CapacityTheory::evaluate(&CapacityCase::new(25.0, f64::NAN)).unwrap_err();
        assert!(matches!(
            err,
            TheoryError::OutOfRange {
                quantity: "width_m",
                ..
            }
        ));
        // A width whose strip search would not end is refused at once.
        let err = CapacityTheory::evaluate(&CapacityCase::new(25.0, 1e300)).unwrap_err();
        assert!(
            err.to_string()
                .starts_with("width_m must be above 0 and at most 100000 m")
        );
        let case = CapacityCase {
            bank_clearance_m: Some(-1.0),
            ..CapacityCase::new(25.0, 250.0)
        };
        assert_eq!(
            CapacityTheory::evaluate(&case).unwrap_err().to_string(),
            "bank_clearance_m must be from 0 to 50000 m, got -1"
        );
    }

    #[test]
    fn a_bank_clearance_below_half_the_breadth_is_refused() {
        // 25 m: B = 5.968 m, so at least 2.984 m.
        let case = |b: f64| CapacityCase {
            bank_clearance_m: Some(b),
            ..CapacityCase::new(25.0, 250.0)
        };
        assert!(CapacityTheory::evaluate(&case(2.99)).is_ok());
        let e = CapacityTheory::evaluate(&case(2.98)).unwrap_err();
        assert_eq!(
            e.to_string(),
            "bank_clearance_m 2.98 m is less than half the breadth of a 25 m ship (2.984 m): its \
             hull would cross the bank; give at least 2.99 m"
        );
    }

    #[test]
    fn a_small_clearance_lets_the_strip_beat_the_plane_saying_why() {
        // b = 30 m < s/2 = 55.4 m: the strip packs more than 2/√3 per unit of
        // fairway area; at the default b = s/2 it does not.
        let t = CapacityTheory::evaluate(&CapacityCase {
            bank_clearance_m: Some(30.0),
            ..CapacityCase::new(25.0, 250.0)
        })
        .unwrap();
        assert!(
            t.strip.packing_rs > HEX_PACKING_NUMBER,
            "{}",
            t.strip.packing_rs
        );
        assert!(t.strip.ships_per_h <= t.strip.upper_bound_ships_per_h);
        assert!(
            t.warnings
                .iter()
                .any(|w| w.contains("below s/2 = 55.4 m, the blocking areas reach over the banks")),
            "{:?}",
            t.warnings
        );
        let default = CapacityTheory::evaluate(&CapacityCase::new(25.0, 250.0)).unwrap();
        assert!(default.strip.packing_rs <= HEX_PACKING_NUMBER);
    }

    #[test]
    fn an_area_smaller_than_its_hull_is_refused() {
        // k = 1: r = 201.40 · V / 8.3677, so r = Lpp = 25 m at V = 1.0387 kn.
        let case = |speed_kn: f64, s_over_r: f64| CapacityCase {
            speed_kn: Some(speed_kn),
            blocking: BlockingParams {
                speed_exponent: 1.0,
                s_over_r,
                ..BlockingParams::default()
            },
            ..CapacityCase::new(25.0, 250.0)
        };
        let ok = CapacityTheory::evaluate(&case(1.05, 0.55)).unwrap();
        assert!((ok.r_m - 25.27).abs() < 0.01, "{}", ok.r_m);
        let short = CapacityTheory::evaluate(&case(1.03, 0.55)).unwrap_err();
        assert!(matches!(short, TheoryError::AreaBelowHull(_)), "{short}");
        assert!(short.to_string().contains("r 24.8 m"), "{short}");
        // At 1.25 kn r = 30.09 m ≥ Lpp, but s = 0.05 r = 1.50 m is below the
        // 5.97 m breadth.
        let narrow = CapacityTheory::evaluate(&case(1.25, 0.05)).unwrap_err();
        assert!(narrow.to_string().contains("s 1.5 m"), "{narrow}");
        assert!(narrow.to_string().contains("breadth 6.0 m"), "{narrow}");
        assert!(CapacityTheory::evaluate(&case(1.25, 0.55)).is_ok());
    }

    #[test]
    fn extrapolation_is_flagged() {
        let t = CapacityTheory::evaluate(&CapacityCase::new(5.0, 250.0)).unwrap();
        assert_eq!(t.warnings.len(), 2, "{:?}", t.warnings);
        assert!(t.warnings[0].contains("extrapolated"));
        // Eq. 14 is shorter than the ship below 11.7 m: no headway, said so.
        assert!(t.warnings[1].starts_with("no minimum headway: eq. 14 gives"));
        assert_eq!(t.min_headway, None);
        let t = CapacityTheory::evaluate(&CapacityCase::new(12.0, 250.0)).unwrap();
        assert!(t.min_headway.is_some());
    }

    #[test]
    fn eq11_moves_eq10_with_the_group_speed() {
        // k = 0, V = V^co/2: eq. 10 halves with its ±0.14 band, and so do
        // strip and lanes.
        let base = CapacityTheory::evaluate(&CapacityCase::new(50.0, 800.0)).unwrap();
        let slow = CapacityTheory::evaluate(&CapacityCase {
            speed_kn: Some(base.regression_speed_kn / 2.0),
            ..CapacityCase::new(50.0, 800.0)
        })
        .unwrap();
        assert!((slow.eq10.ships_per_h / base.eq10.ships_per_h - 0.5).abs() < 1e-12);
        assert!((slow.eq10.low_ships_per_h / base.eq10.low_ships_per_h - 0.5).abs() < 1e-12);
        assert!((slow.eq10.high_ships_per_h / base.eq10.high_ships_per_h - 0.5).abs() < 1e-12);
        assert!((slow.strip.ships_per_h / base.strip.ships_per_h - 0.5).abs() < 1e-12);
    }
}
