//! Log-normal residuals about the Table 2 medians (`docs/models.md` §1.2–1.3,
//! `docs/simulator.md` §1).
//!
//! A sampled quantity is `Y = 10^(a λ + b + ε)` with `ε` normal, mean 0 and
//! the row's SD in log10 units, truncated at `± 3 SD`. Fujii notes that the
//! real speed residuals are heavier-tailed than this (75.1 % within 1 SD
//! rather than 68.3 %); the truncated normal is our documented choice.

use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

/// Where a residual distribution is cut, in standard deviations.
pub const DEFAULT_TRUNCATION_SD: f64 = 3.0;

/// Why a residual distribution cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ResidualError {
    /// The standard deviation is negative or not finite.
    #[error("residual SD must be a finite number ≥ 0 (log10 units), got {sd_log10}")]
    BadSd {
        /// The value given.
        sd_log10: f64,
    },
    /// The truncation point is not positive.
    #[error("residual truncation must be a finite number > 0 (in SDs), got {limit_sd}")]
    BadTruncation {
        /// The value given.
        limit_sd: f64,
    },
}

/// A normal distribution with mean 0, cut at `± limit_sd` standard
/// deviations and renormalised. Validated on construction, so sampling
/// cannot fail.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TruncatedNormal {
    sd_log10: f64,
    limit_sd: f64,
}

impl TruncatedNormal {
    /// Builds the distribution, or says why it cannot.
    ///
    /// ```
    /// use fairway::fleet::residual::TruncatedNormal;
    /// assert!(TruncatedNormal::new(0.063, 3.0).is_ok());
    /// assert!(TruncatedNormal::new(-0.1, 3.0).is_err());
    /// ```
    pub fn new(sd_log10: f64, limit_sd: f64) -> Result<Self, ResidualError> {
        if !(sd_log10.is_finite() && sd_log10 >= 0.0) {
            return Err(ResidualError::BadSd { sd_log10 });
        }
        if !(limit_sd.is_finite() && limit_sd > 0.0) {
            return Err(ResidualError::BadTruncation { limit_sd });
        }
        Ok(Self { sd_log10, limit_sd })
    }

    /// The standard deviation before truncation, log10 units.
    pub fn sd_log10(&self) -> f64 {
        self.sd_log10
    }

    /// Draws one residual (log10 units). Rejection sampling: at `± 3 SD` only
    /// 0.27 % of draws are rejected, so the expected cost is one normal draw.
    pub fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> f64 {
        loop {
            let z: f64 = StandardNormal.sample(rng);
            if z.abs() <= self.limit_sd {
                return z * self.sd_log10;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn draws_stay_inside_the_cut() {
        let dist = TruncatedNormal::new(0.2, 1.5).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        assert!((0..10_000).all(|_| dist.sample(&mut rng).abs() <= 0.3 + 1e-15));
    }

    #[test]
    fn spread_matches_the_truncated_normal() {
        // Cut at ±3: variance factor 1 − 2·3·φ(3)/(2Φ(3) − 1)
        // = 1 − 6·0.0044318/0.9973002 = 0.973337, so SD = 0.986579·σ.
        // With n = 40 000 the SD's standard error is σ/√(2n) ≈ 0.0035σ.
        let dist = TruncatedNormal::new(1.0, 3.0).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let draws: Vec<f64> = (0..40_000).map(|_| dist.sample(&mut rng)).collect();
        let n = draws.len() as f64;
        let mean = crate::model::stats::mean(&draws);
        let sd = crate::model::stats::sample_sd(&draws, mean);
        assert!(mean.abs() < 4.0 * 0.986_579 / n.sqrt(), "mean {mean}");
        assert!((sd - 0.986_579).abs() < 4.0 * 0.0035, "sd {sd}");
    }

    #[test]
    fn zero_sd_gives_zero() {
        let dist = TruncatedNormal::new(0.0, 3.0).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        assert_eq!(dist.sample(&mut rng), 0.0);
    }
}
