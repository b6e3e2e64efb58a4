//! Speed against length (`docs/models.md` §1.2, Fujii eq. 4 and 4').
//!
//! # References
//! Fujii (`docs/models.md` References 1), §1.2, eq. 4 and 4′.

use crate::model::regression::FULL_LOAD_SPEED;
use crate::model::units::{MPS_PER_KN, lambda_from_lpp};

/// Residual standard deviation `ε_r` of eq. 4, in log10 units (§1.2).
pub const SPEED_RESIDUAL_SD_LOG10: f64 = 0.063;

/// Intercept of eq. 4' (speed in m/s): `σ_m^co = 0.288 λ + 0.231`.
pub const EQ4_PRIME_INTERCEPT: f64 = 0.231;

/// Regression speed `V^co` in knots, Fujii eq. 4: `log10 V = 0.288 λ + 0.520`.
///
/// ```
/// // Lpp = 25 m: λ = 1.39794, log10 V = 0.288·1.39794 + 0.520 = 0.922607,
/// // V = 8.3677 kn.
/// let speed_kn = fairway::model::traffic::speed::regression_speed_kn(25.0);
/// assert!((speed_kn - 8.3677).abs() < 1e-3);
/// ```
pub fn regression_speed_kn(lpp_m: f64) -> f64 {
    FULL_LOAD_SPEED.median(lambda_from_lpp(lpp_m))
}

/// Regression speed `V^co` in m/s, from eq. 4 and the exact knot
/// (1852 m/h). This is the speed the crate uses everywhere.
pub fn regression_speed_mps(lpp_m: f64) -> f64 {
    regression_speed_kn(lpp_m) * MPS_PER_KN
}

/// Regression speed in m/s as the paper prints it, Fujii eq. 4':
/// `log10 V[m/s] = 0.288 λ + 0.231`. It differs from
/// [`regression_speed_mps`] only by the rounding of `log10 0.5144`.
pub fn eq4_prime_speed_mps(lpp_m: f64) -> f64 {
    10f64.powf(FULL_LOAD_SPEED.slope * lambda_from_lpp(lpp_m) + EQ4_PRIME_INTERCEPT)
}

/// `σ = log10(V / 1 kn)`, the speed variable of eq. 11.
pub fn sigma_from_speed_kn(speed_kn: f64) -> f64 {
    speed_kn.log10()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq4_by_hand_for_100_m() {
        // λ = 2: log10 V = 0.576 + 0.520 = 1.096 → V = 12.4738 kn = 6.4171 m/s.
        assert!((regression_speed_kn(100.0) - 12.4738).abs() < 1e-3);
        assert!((regression_speed_mps(100.0) - 6.4171).abs() < 1e-3);
    }

    #[test]
    fn eq4_prime_agrees_with_eq4_to_its_rounding() {
        // log10(1852/3600) = −0.288662, so 0.520 − 0.288662 = 0.231338 vs 0.231.
        for lpp_m in [10.0, 25.0, 100.0, 250.0] {
            let diff = (eq4_prime_speed_mps(lpp_m) / regression_speed_mps(lpp_m)).log10();
            assert!((diff + 0.000_338).abs() < 1e-6, "{lpp_m}: {diff}");
        }
    }
}
