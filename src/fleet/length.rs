//! Ship-length distributions of a fleet (`docs/simulator.md` §1 "Sampling").

use rand::{Rng, RngExt};
use rand_distr::{Distribution, StandardNormal};

use crate::model::domain;
use crate::model::units::{lambda_from_lpp, lpp_from_lambda};

/// Why a length distribution cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LengthError {
    /// A length or `λ` that must be a positive finite number is not.
    #[error("{key} must be a finite number > 0, got {value}")]
    NotPositive {
        /// The key.
        key: &'static str,
        /// The value given.
        value: f64,
    },
    /// A `λ` bound is not finite.
    #[error("{key} must be a finite number, got {value}")]
    NotFinite {
        /// The key.
        key: &'static str,
        /// The value given.
        value: f64,
    },
    /// The lower end of a range is not below the upper end.
    #[error("{low_key} ({low}) must be less than {high_key} ({high})")]
    EmptyRange {
        /// Key of the lower end.
        low_key: &'static str,
        /// The lower end.
        low: f64,
        /// Key of the upper end.
        high_key: &'static str,
        /// The upper end.
        high: f64,
    },
    /// Some lengths it can draw lie outside the domain of the model.
    #[error(
        "lengths from {min_lpp_m} to {max_lpp_m} m: every length must be {}",
        domain::LPP_M
    )]
    OutOfRange {
        /// Smallest length it can draw, m.
        min_lpp_m: f64,
        /// Largest, m.
        max_lpp_m: f64,
    },
    /// Histogram bins are malformed.
    #[error("histogram: {reason}")]
    BadHistogram {
        /// The key at fault: `lpp_edges_m` or `weights`.
        key: &'static str,
        /// What is wrong, and what to change.
        reason: String,
    },
}

impl LengthError {
    /// The key of the length table at fault, if one is.
    pub fn key(&self) -> Option<&'static str> {
        match self {
            Self::NotPositive { key, .. } | Self::NotFinite { key, .. } => Some(key),
            Self::EmptyRange { high_key, .. } => Some(high_key),
            Self::BadHistogram { key, .. } => Some(key),
            Self::OutOfRange { .. } => None,
        }
    }
}

/// How ship lengths `Lpp` are drawn. Validated on construction
/// ([`LengthDistribution::validate`]) so that sampling cannot fail.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum LengthDistribution {
    /// Every ship has the same length.
    Fixed {
        /// Length between perpendiculars, m.
        lpp_m: f64,
    },
    /// `λ = log10 Lpp` uniform on `[lambda_min, lambda_max]`.
    LambdaUniform {
        /// Lower end of `λ`.
        lambda_min: f64,
        /// Upper end of `λ`.
        lambda_max: f64,
    },
    /// `λ` normal, truncated to `[lambda_min, lambda_max]`.
    LambdaNormal {
        /// Mean of `λ`.
        lambda_mean: f64,
        /// Standard deviation of `λ`.
        lambda_sd: f64,
        /// Lower cut of `λ`.
        lambda_min: f64,
        /// Upper cut of `λ`.
        lambda_max: f64,
    },
    /// A histogram of `Lpp`: bin `k` is `[edges[k], edges[k+1])` with weight
    /// `weights[k]`; within a bin, `Lpp` is uniform.
    Histogram {
        /// Bin edges, m, increasing.
        lpp_edges_m: Vec<f64>,
        /// One non-negative weight per bin, not all zero.
        weights: Vec<f64>,
    },
}

fn positive(key: &'static str, value: f64) -> Result<(), LengthError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(LengthError::NotPositive { key, value })
    }
}

fn range(
    low_key: &'static str,
    low: f64,
    high_key: &'static str,
    high: f64,
) -> Result<(), LengthError> {
    for (key, value) in [(low_key, low), (high_key, high)] {
        if !value.is_finite() {
            return Err(LengthError::NotFinite { key, value });
        }
    }
    if low < high {
        Ok(())
    } else {
        Err(LengthError::EmptyRange {
            low_key,
            low,
            high_key,
            high,
        })
    }
}

fn histogram(edges: &[f64], weights: &[f64]) -> Result<(), LengthError> {
    let bad = |key: &'static str, reason: String| Err(LengthError::BadHistogram { key, reason });
    if edges.len() < 2 {
        return bad(
            "lpp_edges_m",
            format!("lpp_edges_m needs at least 2 edges, got {}", edges.len()),
        );
    }
    if weights.len() != edges.len() - 1 {
        return bad(
            "weights",
            format!(
                "{} edges make {} bins, but {} weights are given",
                edges.len(),
                edges.len() - 1,
                weights.len()
            ),
        );
    }
    if let Some(e) = edges.iter().find(|e| !(e.is_finite() && **e > 0.0)) {
        return bad(
            "lpp_edges_m",
            format!("every edge must be a finite length > 0 m, got {e}"),
        );
    }
    if let Some(w) = edges.windows(2).find(|w| w[0] >= w[1]) {
        return bad(
            "lpp_edges_m",
            format!("edges must increase, but {} ≥ {}", w[0], w[1]),
        );
    }
    if let Some(w) = weights.iter().find(|w| !(w.is_finite() && **w >= 0.0)) {
        return bad(
            "weights",
            format!("every weight must be a finite number ≥ 0, got {w}"),
        );
    }
    let total: f64 = weights.iter().sum();
    if !total.is_finite() {
        return bad(
            "weights",
            "the weights add up to more than the largest number there is; scale them down \
             (only their ratios matter)"
                .to_string(),
        );
    }
    if total <= 0.0 {
        return bad("weights", "the weights must not all be 0".to_string());
    }
    Ok(())
}

impl LengthDistribution {
    /// Checks the parameters, naming the first bad key, and that every
    /// length it can draw lies in [`domain::LPP_M`].
    pub fn validate(&self) -> Result<(), LengthError> {
        self.validate_shape()?;
        let (lo, hi) = (self.min_lpp_m(), self.max_lpp_m());
        if !(domain::LPP_M.contains(lo) && domain::LPP_M.contains(hi)) {
            return Err(LengthError::OutOfRange {
                min_lpp_m: lo,
                max_lpp_m: hi,
            });
        }
        Ok(())
    }

    fn validate_shape(&self) -> Result<(), LengthError> {
        match self {
            Self::Fixed { lpp_m } => positive("lpp_m", *lpp_m),
            Self::LambdaUniform {
                lambda_min,
                lambda_max,
            } => range("lambda_min", *lambda_min, "lambda_max", *lambda_max),
            Self::LambdaNormal {
                lambda_mean,
                lambda_sd,
                lambda_min,
                lambda_max,
            } => {
                positive("lambda_sd", *lambda_sd)?;
                range("lambda_min", *lambda_min, "lambda_max", *lambda_max)?;
                if !(lambda_min..=lambda_max).contains(&lambda_mean) {
                    return Err(LengthError::EmptyRange {
                        low_key: "lambda_min",
                        low: *lambda_min,
                        high_key: "lambda_mean",
                        high: *lambda_mean,
                    });
                }
                Ok(())
            }
            Self::Histogram {
                lpp_edges_m,
                weights,
            } => histogram(lpp_edges_m, weights),
        }
    }

    /// Draws one length, m. Uses the generator only for non-fixed kinds.
    pub fn sample<R: Rng + ?Sized>(&self, rng: &mut R) -> f64 {
        match self {
            Self::Fixed { lpp_m } => *lpp_m,
            Self::LambdaUniform {
                lambda_min,
                lambda_max,
            } => lpp_from_lambda(rng.random_range(*lambda_min..=*lambda_max)),
            Self::LambdaNormal {
                lambda_mean,
                lambda_sd,
                lambda_min,
                lambda_max,
            } => loop {
                let z: f64 = StandardNormal.sample(rng);
                let lambda = lambda_mean + lambda_sd * z;
                if (*lambda_min..=*lambda_max).contains(&lambda) {
                    break lpp_from_lambda(lambda);
                }
            },
            Self::Histogram {
                lpp_edges_m,
                weights,
            } => {
                let total: f64 = weights.iter().sum();
                let mut pick = rng.random_range(0.0..total);
                let bin = weights
                    .iter()
                    .position(|w| {
                        pick -= w;
                        pick < 0.0
                    })
                    .unwrap_or(weights.len() - 1);
                rng.random_range(lpp_edges_m[bin]..lpp_edges_m[bin + 1])
            }
        }
    }

    /// The reference length for theory (m): the geometric mean, `10^E[λ]`,
    /// taking bin mid-points for a histogram (untruncated mean for a normal).
    pub fn reference_lpp_m(&self) -> f64 {
        match self {
            Self::Fixed { lpp_m } => *lpp_m,
            Self::LambdaUniform {
                lambda_min,
                lambda_max,
            } => lpp_from_lambda((lambda_min + lambda_max) / 2.0),
            Self::LambdaNormal { lambda_mean, .. } => lpp_from_lambda(*lambda_mean),
            Self::Histogram {
                lpp_edges_m,
                weights,
            } => {
                let total: f64 = weights.iter().sum();
                let mean_lambda: f64 = lpp_edges_m
                    .windows(2)
                    .zip(weights)
                    .map(|(e, w)| w * lambda_from_lpp((e[0] + e[1]) / 2.0))
                    .sum::<f64>()
                    / total;
                lpp_from_lambda(mean_lambda)
            }
        }
    }

    /// The smallest length the distribution can draw, m.
    pub fn min_lpp_m(&self) -> f64 {
        match self {
            Self::Fixed { lpp_m } => *lpp_m,
            Self::LambdaUniform { lambda_min, .. } | Self::LambdaNormal { lambda_min, .. } => {
                lpp_from_lambda(*lambda_min)
            }
            Self::Histogram { lpp_edges_m, .. } => lpp_edges_m[0],
        }
    }

    /// The largest length the distribution can draw, m.
    pub fn max_lpp_m(&self) -> f64 {
        match self {
            Self::Fixed { lpp_m } => *lpp_m,
            Self::LambdaUniform { lambda_max, .. } | Self::LambdaNormal { lambda_max, .. } => {
                lpp_from_lambda(*lambda_max)
            }
            Self::Histogram { lpp_edges_m, .. } => lpp_edges_m[lpp_edges_m.len() - 1],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn uniform_lambda_stays_in_range_and_centres() {
        let d = LengthDistribution::LambdaUniform {
            lambda_min: 1.2,
            lambda_max: 1.8,
        };
        d.validate().unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let lambdas: Vec<f64> = (0..10_000).map(|_| d.sample(&mut rng).log10()).collect();
        assert!(lambdas.iter().all(|l| (1.2..=1.8).contains(l)));
        // Mean 1.5, SE = 0.6/√12/√10000 = 0.0017.
        let mean = lambdas.iter().sum::<f64>() / 10_000.0;
        assert!((mean - 1.5).abs() < 4.0 * 0.0017, "{mean}");
        // Reference: 10^1.5 = 31.62 m.
        assert!((d.reference_lpp_m() - 31.623).abs() < 1e-3);
    }

    #[test]
    fn histogram_follows_its_weights() {
        let d = LengthDistribution::Histogram {
            lpp_edges_m: vec![10.0, 20.0, 40.0],
            weights: vec![3.0, 1.0],
        };
        d.validate().unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(8);
        let short = (0..20_000).filter(|_| d.sample(&mut rng) < 20.0).count() as f64;
        // p = 0.75, SE = √(0.75·0.25/20000) = 0.0031.
        assert!((short / 20_000.0 - 0.75).abs() < 4.0 * 0.0031);
        // Reference: 10^(0.75 log10 15 + 0.25 log10 30) = 17.84 m.
        assert!((d.reference_lpp_m() - 17.838).abs() < 1e-3);
    }

    #[test]
    fn bad_parameters_are_named() {
        let e = LengthDistribution::Fixed { lpp_m: -1.0 }
            .validate()
            .unwrap_err();
        assert!(e.to_string().contains("lpp_m"));
        let e = LengthDistribution::LambdaUniform {
            lambda_min: 2.0,
            lambda_max: 1.0,
        }
        .validate()
        .unwrap_err();
        assert!(
            e.to_string()
                .contains("lambda_min (2) must be less than lambda_max (1)")
        );
        let e = LengthDistribution::Histogram {
            lpp_edges_m: vec![10.0, 20.0],
            weights: vec![1.0, 2.0],
        }
        .validate()
        .unwrap_err();
        assert!(e.to_string().contains("2 edges make 1 bins"), "{e}");
    }
}
