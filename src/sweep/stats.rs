//! Means, standard deviations and Student-t confidence intervals, summed in
//! the order given (replicate order), so results are reproducible.

pub use crate::model::stats::t975;
use crate::model::stats::{mean, sample_sd};

/// Mean, SD and 95 % confidence interval of a sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// Sample size.
    pub n: u64,
    /// Mean.
    pub mean: f64,
    /// Standard deviation (n − 1); NaN for n < 2.
    pub sd: f64,
    /// Lower end of the 95 % CI of the mean; NaN for n < 2.
    pub ci95_low: f64,
    /// Upper end.
    pub ci95_high: f64,
}

/// The estimate of `values`, summed in order.
///
/// ```
/// use fairway::sweep::stats::estimate;
/// // 1, 2, 3: mean 2, SD 1, CI 2 ± 4.303/√3 = [−0.484, 4.484].
/// let e = estimate(&[1.0, 2.0, 3.0]);
/// assert_eq!(e.mean, 2.0);
/// assert_eq!(e.sd, 1.0);
/// assert!((e.ci95_low + 0.484).abs() < 1e-3);
/// ```
pub fn estimate(values: &[f64]) -> Estimate {
    let n = values.len() as u64;
    let mean = mean(values);
    let sd = sample_sd(values, mean);
    let half = t975(n.saturating_sub(1)) * sd / (n as f64).sqrt();
    Estimate {
        n,
        mean,
        sd,
        ci95_low: mean - half,
        ci95_high: mean + half,
    }
}
