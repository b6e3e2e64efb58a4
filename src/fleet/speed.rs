//! Desired speeds of a fleet (`docs/simulator.md` §1 "Desired speed").

use rand::Rng;

use super::residual::{DEFAULT_TRUNCATION_SD, ResidualError, TruncatedNormal};
use crate::model::domain;
use crate::model::traffic::speed::regression_speed_kn;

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
    /// Checks the parameters.
    pub fn validate(&self) -> Result<(), SpeedError> {
        match *self {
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
            Self::Regression { residual_sd } => {
                let residual = TruncatedNormal::new(residual_sd, DEFAULT_TRUNCATION_SD)
                    .expect("validated")
                    .sample(rng);
                regression_speed_kn(lpp_m) * 10f64.powf(residual)
            }
            Self::Fixed { speed_kn } => speed_kn,
        }
    }

    /// The group speed for theory (kn), or `None` for the regression speed.
    pub fn group_speed_kn(&self) -> Option<f64> {
        match *self {
            Self::Regression { .. } => None,
            Self::Fixed { speed_kn } => Some(speed_kn),
        }
    }

    /// The slowest desired speed a ship of length `lpp_m` can draw, kn.
    pub fn min_kn(&self, lpp_m: f64) -> f64 {
        match *self {
            Self::Regression { residual_sd } => {
                regression_speed_kn(lpp_m) / 10f64.powf(DEFAULT_TRUNCATION_SD * residual_sd)
            }
            Self::Fixed { speed_kn } => speed_kn,
        }
    }

    /// The fastest desired speed a ship of length `lpp_m` can draw, kn.
    pub fn max_kn(&self, lpp_m: f64) -> f64 {
        match *self {
            Self::Regression { residual_sd } => {
                regression_speed_kn(lpp_m) * 10f64.powf(DEFAULT_TRUNCATION_SD * residual_sd)
            }
            Self::Fixed { speed_kn } => speed_kn,
        }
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
