//! Sample statistics, each written once: the mean and standard deviation
//! of a sample (summed in the order given, so that results are
//! reproducible), and Student's t quantiles for confidence intervals of
//! sweep means and of regression slopes fitted to observed traffic; and
//! the standard normal distribution function.

/// The mean of `values`, summed in order; NaN when there are none.
///
/// ```
/// use fairway::model::stats::mean;
/// assert_eq!(mean(&[1.0, 2.0, 6.0]), 3.0);
/// assert!(mean(&[]).is_nan());
/// ```
pub fn mean(values: &[f64]) -> f64 {
    values.iter().sum::<f64>() / values.len() as f64
}

/// The sample standard deviation (divisor `n − 1`) of `values` about their
/// `mean`, summed in order; NaN for fewer than two values.
///
/// ```
/// use fairway::model::stats::{mean, sample_sd};
/// // 2, 4, 9: mean 5, squares 9 + 1 + 16 = 26, SD √(26/2) = 3.6056.
/// let v = [2.0, 4.0, 9.0];
/// assert!((sample_sd(&v, mean(&v)) - 3.605_551).abs() < 1e-6);
/// assert!(sample_sd(&[1.0], 1.0).is_nan());
/// ```
pub fn sample_sd(values: &[f64], mean: f64) -> f64 {
    if values.len() < 2 {
        return f64::NAN;
    }
    (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (values.len() - 1) as f64).sqrt()
}

/// Two-sided 95 % Student-t quantiles `t_{0.975, df}` for df = 1…30.
const T975: [f64; 30] = [
    12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
    2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
    2.052, 2.048, 2.045, 2.042,
];

/// `t_{0.975, df}`: tabulated to df = 30, then interpolated in `1/df`
/// between 30 (2.042), 60 (2.000), 120 (1.980) and ∞ (1.960).
///
/// ```
/// use fairway::model::stats::t975;
/// assert_eq!(t975(7), 2.365);
/// assert!((t975(1_000_000) - 1.960).abs() < 1e-3);
/// ```
pub fn t975(df: u64) -> f64 {
    match df {
        0 => f64::NAN,
        1..=30 => T975[(df - 1) as usize],
        _ => {
            let knots = [
                (30.0, 2.042),
                (60.0, 2.000),
                (120.0, 1.980),
                (f64::INFINITY, 1.960),
            ];
            let x = 1.0 / df as f64;
            let (mut hi, mut lo) = (knots[0], knots[1]);
            for pair in knots.windows(2) {
                if x <= 1.0 / pair[0].0 && x >= 1.0 / pair[1].0 {
                    (hi, lo) = (pair[0], pair[1]);
                }
            }
            let (x0, x1) = (1.0 / hi.0, 1.0 / lo.0);
            lo.1 + (hi.1 - lo.1) * (x - x1) / (x0 - x1)
        }
    }
}

/// The standard normal distribution function, by Abramowitz and Stegun
/// 7.1.26 (absolute error below 1.5e-7).
///
/// ```
/// use fairway::model::stats::normal_cdf;
/// assert!((normal_cdf(0.0) - 0.5).abs() < 1e-7);
/// assert!((normal_cdf(1.959964) - 0.975).abs() < 1e-6);
/// assert!((normal_cdf(-1.0) - 0.158655).abs() < 1e-6);
/// ```
pub fn normal_cdf(z: f64) -> f64 {
    normal_cdf_and_pdf(z).0
}

/// `Φ(z)` ([`normal_cdf`]) and the density `φ(z)`, which share one
/// exponential.
pub fn normal_cdf_and_pdf(z: f64) -> (f64, f64) {
    let x = z.abs() / std::f64::consts::SQRT_2;
    let t = 1.0 / (1.0 + 0.327_591_1 * x);
    let poly = t
        * (0.254_829_592
            + t * (-0.284_496_736
                + t * (1.421_413_741 + t * (-1.453_152_027 + t * 1.061_405_429))));
    let gauss = (-x * x).exp();
    let erfc = poly * gauss;
    let cdf = if z >= 0.0 {
        1.0 - 0.5 * erfc
    } else {
        0.5 * erfc
    };
    (cdf, gauss / (2.0 * std::f64::consts::PI).sqrt())
}
