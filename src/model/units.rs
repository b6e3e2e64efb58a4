//! Unit conversions and the length variable `λ` used by every regression.
//!
//! SI units are used inside the crate; knots and hours appear only at the
//! input/output boundary, and always with the unit in the name.

/// Metres in one nautical mile (`docs/models.md` notation table: 1 kn = 1852 m/h).
pub const METRES_PER_NAUTICAL_MILE: f64 = 1852.0;

/// Seconds in one hour.
pub const SECONDS_PER_HOUR: f64 = 3600.0;

/// Metres per second in one knot: 1852 / 3600 ≈ 0.5144.
pub const MPS_PER_KN: f64 = METRES_PER_NAUTICAL_MILE / SECONDS_PER_HOUR;

/// Square metres in one square kilometre.
pub const M2_PER_KM2: f64 = 1.0e6;

/// Converts a speed from knots to metres per second.
///
/// ```
/// let speed_mps = fairway::model::units::kn_to_mps(10.0);
/// assert!((speed_mps - 5.144_444).abs() < 1e-6);
/// ```
pub fn kn_to_mps(speed_kn: f64) -> f64 {
    speed_kn * MPS_PER_KN
}

/// Converts a speed from metres per second to knots.
pub fn mps_to_kn(speed_mps: f64) -> f64 {
    speed_mps / MPS_PER_KN
}

/// `λ = log10(Lpp / 1 m)`, the length variable of Fujii's regressions
/// (`docs/models.md` notation table).
///
/// ```
/// let lambda = fairway::model::units::lambda_from_lpp(100.0);
/// assert!((lambda - 2.0).abs() < 1e-12);
/// ```
pub fn lambda_from_lpp(lpp_m: f64) -> f64 {
    lpp_m.log10()
}

/// `Lpp = 10^λ` metres, the inverse of [`lambda_from_lpp`].
pub fn lpp_from_lambda(lambda: f64) -> f64 {
    10f64.powf(lambda)
}

/// A finite number written as text (command-line values, `MIN:MAX` and
/// angle lists), with a message naming the text when it is not one.
///
/// ```
/// use fairway::model::units::parse_finite;
/// assert_eq!(parse_finite(" 2.5 "), Ok(2.5));
/// assert_eq!(parse_finite("x"), Err("`x` is not a number".to_string()));
/// assert_eq!(parse_finite("inf"), Err("`inf` is not a finite number".to_string()));
/// ```
pub fn parse_finite(text: &str) -> Result<f64, String> {
    let value: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("`{text}` is not a number"))?;
    if value.is_finite() {
        Ok(value)
    } else {
        Err(format!("`{text}` is not a finite number"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn knot_is_1852_metres_per_hour() {
        // 1 kn = 1852 m / 3600 s = 0.514444… m/s.
        assert!((kn_to_mps(1.0) - 0.514_444_444).abs() < 1e-9);
        assert!((mps_to_kn(kn_to_mps(7.3)) - 7.3).abs() < 1e-12);
    }

    #[test]
    fn lambda_round_trips() {
        // log10(25) = 1.397940…
        assert!((lambda_from_lpp(25.0) - 1.397_940_009).abs() < 1e-9);
        assert!((lpp_from_lambda(lambda_from_lpp(37.5)) - 37.5).abs() < 1e-12);
    }
}
