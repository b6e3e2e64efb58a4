//! Numbers in text reports: a value that was not measured (NaN) or is
//! unbounded (infinite) is written as words, never as `NaN` or `inf`.

/// `value` with `decimals` decimals, or `n/a` when it is not finite.
///
/// ```
/// use fairway::report::number::fixed;
/// assert_eq!(fixed(148.54, 1), "148.5");
/// assert_eq!(fixed(f64::NAN, 1), "n/a");
/// assert_eq!(fixed(f64::INFINITY, 2), "n/a");
/// ```
pub fn fixed(value: f64, decimals: usize) -> String {
    if value.is_finite() {
        format!("{value:.decimals$}")
    } else {
        "n/a".to_string()
    }
}
