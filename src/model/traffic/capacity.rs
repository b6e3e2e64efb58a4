//! Basic capacity of a wide fairway (`docs/models.md` §1.7–1.8, Fujii eq. 2,
//! 8–11).
//!
//! Eq. 2 and 8 are built from their parts (speed, blocking area, eq. 7).
//! Eq. 9 and 10 are the paper's closed forms in `λ`, with the `± 0.14`
//! band; they agree with eq. 8 to the rounding of their coefficients
//! (at most 0.006 in log10 for `λ ≤ 2.4`, tested below).
//!
//! # References
//! Fujii (`docs/models.md` References 1), §1.7–1.8, eq. 2 and 8–11.

use crate::model::traffic::blocking::BlockingArea;
use crate::model::traffic::packing::rho_max_per_m2;
use crate::model::traffic::speed::{regression_speed_kn, sigma_from_speed_kn};
use crate::model::units::{SECONDS_PER_HOUR, lambda_from_lpp};

/// Constant of eq. 10 (ships/h): `log10 C = log10 W + 2.13 − 1.59 λ`.
pub const EQ10_CONSTANT: f64 = 2.13;
/// Constant of eq. 9 (ships/s): `log10 C = log10 W − 1.59 λ − 1.43`.
pub const EQ9_CONSTANT: f64 = -1.43;
/// Slope of eq. 9 and 10 in `λ`. The scan prints `+1.59` in eq. 9; `−1.59`
/// is the reconstructed sign (`docs/models.md` §1.7).
pub const EQ10_LAMBDA_SLOPE: f64 = -1.59;
/// Half-width of the uncertainty band of eq. 9 and 10, log10 units.
pub const EQ10_LOG10_BAND: f64 = 0.14;

/// A central value with a low and a high end.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Band {
    /// The central value.
    pub central: f64,
    /// The low end of the band.
    pub low: f64,
    /// The high end of the band.
    pub high: f64,
}

impl Band {
    /// A band `central · 10^(± half_width_log10)`.
    pub fn log10_symmetric(central: f64, half_width_log10: f64) -> Self {
        let factor = 10f64.powf(half_width_log10);
        Self {
            central,
            low: central / factor,
            high: central * factor,
        }
    }

    /// The band with every value multiplied by `factor`.
    pub fn scaled(self, factor: f64) -> Self {
        Self {
            central: self.central * factor,
            low: self.low * factor,
            high: self.high * factor,
        }
    }
}

/// Capacity (ships/s) of a wide fairway at group speed `speed_mps` with
/// every bow at the close-packing density, Fujii eq. 2 with eq. 7:
/// `C = W · V · ρ_max`. At `V = V^co` and Fujii's area this is eq. 8.
///
/// ```
/// use fairway::model::traffic::blocking::BlockingArea;
/// use fairway::model::traffic::capacity::eq2_ships_per_s;
/// // W = 1000 m, V = 5 m/s, r s = 20000 m²: 1000 · 5 · 1.1547/20000 = 0.28868 ships/s.
/// let area = BlockingArea { r_m: 200.0, s_m: 100.0 };
/// assert!((eq2_ships_per_s(1000.0, 5.0, &area) - 0.288_675).abs() < 1e-6);
/// ```
pub fn eq2_ships_per_s(width_m: f64, speed_mps: f64, area: &BlockingArea) -> f64 {
    width_m * speed_mps * rho_max_per_m2(area)
}

/// `log10 C_basic^co` (ships/h), Fujii eq. 10: `log10 W + 2.13 − 1.59 λ`.
pub fn eq10_log10_ships_per_h(width_m: f64, lpp_m: f64) -> f64 {
    width_m.log10() + EQ10_CONSTANT + EQ10_LAMBDA_SLOPE * lambda_from_lpp(lpp_m)
}

/// Basic capacity `C_basic^co` (ships/h) with its `± 0.14` band, Fujii
/// eq. 10.
///
/// ```
/// // Keihin canal: W = 250 m, Lpp = 25 m.
/// // log10 C = 2.39794 + 2.13 − 1.59·1.39794 = 2.305215 → 201.94 ships/h.
/// let c = fairway::model::traffic::capacity::eq10_ships_per_h(250.0, 25.0);
/// assert!((c.central - 201.94).abs() < 0.01);
/// ```
pub fn eq10_ships_per_h(width_m: f64, lpp_m: f64) -> Band {
    Band::log10_symmetric(
        10f64.powf(eq10_log10_ships_per_h(width_m, lpp_m)),
        EQ10_LOG10_BAND,
    )
}

/// Basic capacity `C_basic^co` (ships/s), Fujii eq. 9:
/// `log10 C = log10 W − 1.59 λ − 1.43`.
pub fn eq9_ships_per_s(width_m: f64, lpp_m: f64) -> f64 {
    10f64.powf(width_m.log10() + EQ10_LAMBDA_SLOPE * lambda_from_lpp(lpp_m) + EQ9_CONSTANT)
}

/// Speed correction of Fujii eq. 11, in log10 units:
/// `(1 − 2 ∂log r/∂σ)(σ − σ^co)`, for group speed `speed_kn`.
///
/// ```
/// use fairway::model::traffic::capacity::eq11_log10_correction;
/// use fairway::model::traffic::speed::regression_speed_kn;
/// // k = 0 and V = V^co/2: the correction is log10(1/2) = −0.30103.
/// let v_kn = regression_speed_kn(25.0) / 2.0;
/// assert!((eq11_log10_correction(25.0, v_kn, 0.0) + 0.301_03).abs() < 1e-5);
/// ```
pub fn eq11_log10_correction(lpp_m: f64, speed_kn: f64, speed_exponent: f64) -> f64 {
    let sigma_co = sigma_from_speed_kn(regression_speed_kn(lpp_m));
    (1.0 - 2.0 * speed_exponent) * (sigma_from_speed_kn(speed_kn) - sigma_co)
}

/// Converts a flow from ships/s to ships/h.
pub fn ships_per_h(ships_per_s: f64) -> f64 {
    ships_per_s * SECONDS_PER_HOUR
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::traffic::blocking::BlockingParams;
    use crate::model::traffic::speed::regression_speed_mps;
    use crate::model::units::kn_to_mps;

    #[test]
    fn eq10_by_hand_for_100_m_in_1_km() {
        // log10 C = 3 + 2.13 − 3.18 = 1.95 → 89.125 ships/h;
        // band: 10^1.81 = 64.565, 10^2.09 = 123.03.
        let c = eq10_ships_per_h(1000.0, 100.0);
        assert!((c.central - 89.125).abs() < 1e-3);
        assert!((c.low - 64.565).abs() < 1e-3);
        assert!((c.high - 123.027).abs() < 1e-3);
    }

    #[test]
    fn eq9_is_eq10_in_other_units() {
        // 2.13 vs −1.43 + log10 3600 = 2.126: they differ by 0.0037 in log10.
        let diff = (ships_per_h(eq9_ships_per_s(500.0, 40.0))
            / eq10_ships_per_h(500.0, 40.0).central)
            .log10();
        assert!((diff - (-1.43 + 3600f64.log10() - 2.13)).abs() < 1e-12);
        assert!(diff.abs() < 0.004);
    }

    #[test]
    fn eq8_from_parts_matches_eq10_to_its_rounding() {
        // By hand, eq. 8 in ships/h is log10 W + c − 1.592 λ with
        // c = log10 3600 + (0.520 + log10 0.514444) + log10(2/√3) − 0.99 − 0.99 − log10 0.55
        //   = 3.556303 + 0.231338 + 0.062469 − 1.98 + 0.259637 = 2.129747.
        // So eq. 8 − eq. 10 = −0.000253 − 0.002 λ: at most 0.0051 for λ ≤ 2.4.
        for lpp_m in [10.0, 25.0, 63.0, 100.0, 251.0] {
            let area = BlockingArea::fujii(lpp_m);
            let eq8 = ships_per_h(eq2_ships_per_s(250.0, regression_speed_mps(lpp_m), &area));
            let diff = (eq8 / eq10_ships_per_h(250.0, lpp_m).central).log10();
            let by_hand = -0.000_253 - 0.002 * lambda_from_lpp(lpp_m);
            assert!(
                (diff - by_hand).abs() < 2e-6,
                "{lpp_m}: {diff} vs {by_hand}"
            );
        }
    }

    #[test]
    fn eq11_matches_eq2_with_a_speed_dependent_area() {
        // With r ∝ V^k, eq. 2 scales as V · V^(−2k): exactly eq. 11.
        let (lpp_m, width_m, k) = (40.0, 600.0, 0.3);
        let speed_kn = 0.8 * regression_speed_kn(lpp_m);
        let params = BlockingParams {
            speed_exponent: k,
            ..BlockingParams::default()
        };
        let area_co = BlockingArea::fujii(lpp_m);
        let area = BlockingArea::new(lpp_m, speed_kn, &params);
        let c_co = eq2_ships_per_s(width_m, regression_speed_mps(lpp_m), &area_co);
        let c = eq2_ships_per_s(width_m, kn_to_mps(speed_kn), &area);
        let diff = (c / c_co).log10();
        assert!((diff - eq11_log10_correction(lpp_m, speed_kn, k)).abs() < 1e-12);
    }
}
