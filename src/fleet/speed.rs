//! Desired speeds of a fleet (`docs/simulator.md` §1 "Desired speed").

use rand::Rng;

use super::residual::{DEFAULT_TRUNCATION_SD, ResidualError, TruncatedNormal};
use crate::model::domain;
use crate::model::traffic::speed::regression_speed_kn;
use crate::model::units::lambda_from_lpp;

/// How each ship's desired speed `V0` is set.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SpeedModel {
    /// Eq. 4 plus a log10 residual, normal with SD `residual_sd`, truncated
    /// at ±3 SD (0 gives the regression speed itself).
    Regression {
        /// Residual SD in log10 units; 0.063 in Fujii's data.
        residual_sd: f64,
    },
    /// Every ship sails at one group speed.
    Fixed {
        /// The group speed, kn.
        speed_kn: f64,
    },
    /// A speed–length law fitted to a user's own traffic (`fairway fit`):
    /// `log10 V[kn] = intercept + slope λ`, with a log10 residual as for
    /// the regression kind.
    Fitted {
        /// `log10 V` at `λ = 0`.
        intercept: f64,
        /// `∂ log10 V / ∂λ`.
        slope: f64,
        /// Residual SD in log10 units.
        residual_sd: f64,
    },
}

/// Why a speed model cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SpeedError {
    /// The residual is malformed.
    #[error(transparent)]
    Residual(#[from] ResidualError),
    /// The fixed speed lies outside the domain.
    #[error("speed_kn {0}")]
    BadSpeed(String),
    /// The residual SD lies outside the domain.
    #[error("residual_sd {0}")]
    BadResidualSd(String),
}

impl SpeedModel {
    /// The median desired speed of a ship of length `lpp_m`, kn.
    pub fn median_kn(&self, lpp_m: f64) -> f64 {
        match *self {
            Self::Regression { .. } => regression_speed_kn(lpp_m),
            Self::Fixed { speed_kn } => speed_kn,
            Self::Fitted {
                intercept, slope, ..
            } => 10f64.powf(intercept + slope * lambda_from_lpp(lpp_m)),
        }
    }

    /// The log10 residual's SD (0 for the fixed kind).
    fn residual_sd(&self) -> f64 {
        match *self {
            Self::Regression { residual_sd } | Self::Fitted { residual_sd, .. } => residual_sd,
            Self::Fixed { .. } => 0.0,
        }
    }

    /// The speed theory takes for the reference ship of length `lpp_m`
    /// (kn), or `None` for eq. 4's own.
    pub fn theory_speed_kn(&self, lpp_m: f64) -> Option<f64> {
        match *self {
            Self::Regression { .. } => None,
            _ => Some(self.median_kn(lpp_m)),
        }
    }

    /// Checks the parameters.
    pub fn validate(&self) -> Result<(), SpeedError> {
        match *self {
            Self::Fitted {
                intercept,
                slope,
                residual_sd,
            } => {
                if !(intercept.is_finite() && slope.is_finite()) {
                    return Err(SpeedError::BadSpeed(format!(
                        "law: intercept {intercept} and slope {slope} must be finite"
                    )));
                }
                domain::SPEED_RESIDUAL_SD
                    .check(residual_sd)
                    .map_err(SpeedError::BadResidualSd)?;
                TruncatedNormal::new(residual_sd, DEFAULT_TRUNCATION_SD)?;
                Ok(())
            }
            Self::Regression { residual_sd } => {
                domain::SPEED_RESIDUAL_SD
                    .check(residual_sd)
                    .map_err(SpeedError::BadResidualSd)?;
                TruncatedNormal::new(residual_sd, DEFAULT_TRUNCATION_SD)?;
                Ok(())
            }
            Self::Fixed { speed_kn } => domain::SPEED_KN
                .check(speed_kn)
                .map(|_| ())
                .map_err(SpeedError::BadSpeed),
        }
    }

    /// Draws a desired speed (kn) for a ship of length `lpp_m`. Draws once
    /// from `rng` for the regression kind, never for the fixed kind.
    pub fn sample_kn<R: Rng + ?Sized>(&self, lpp_m: f64, rng: &mut R) -> f64 {
        match *self {
            Self::Regression { residual_sd } | Self::Fitted { residual_sd, .. } => {
                let residual = TruncatedNormal::new(residual_sd, DEFAULT_TRUNCATION_SD)
                    .expect("validated")
                    .sample(rng);
                self.median_kn(lpp_m) * 10f64.powf(residual)
            }
            Self::Fixed { speed_kn } => speed_kn,
        }
    }

    /// The group speed for theory (kn), or `None` for a speed that depends
    /// on the length.
    pub fn group_speed_kn(&self) -> Option<f64> {
        match *self {
            Self::Fixed { speed_kn } => Some(speed_kn),
            _ => None,
        }
    }

    /// The slowest desired speed a ship of length `lpp_m` can draw, kn.
    pub fn min_kn(&self, lpp_m: f64) -> f64 {
        self.median_kn(lpp_m) / 10f64.powf(DEFAULT_TRUNCATION_SD * self.residual_sd())
    }

    /// The fastest desired speed a ship of length `lpp_m` can draw, kn.
    pub fn max_kn(&self, lpp_m: f64) -> f64 {
        self.median_kn(lpp_m) * 10f64.powf(DEFAULT_TRUNCATION_SD * self.residual_sd())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn zero_residual_is_the_regression_speed() {
        let m = SpeedModel::Regression { residual_sd: 0.0 };
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        assert_eq!(m.sample_kn(25.0, &mut rng), regression_speed_kn(25.0));
    }

    #[test]
    fn max_speed_is_three_sd_up() {
        // 10^(3·0.063) = 1.5453 × V^co.
        let m = SpeedModel::Regression { residual_sd: 0.063 };
        assert!((m.max_kn(100.0) / regression_speed_kn(100.0) - 1.5453).abs() < 1e-4);
        assert!(SpeedModel::Fixed { speed_kn: 0.0 }.validate().is_err());
    }
}
