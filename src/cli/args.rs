//! Numbers from the command line, checked as clap parses them.

/// A finite number.
pub fn finite(text: &str) -> Result<f64, String> {
    fairway::model::units::parse_finite(text)
}

/// A finite number above 0.
pub fn positive(text: &str) -> Result<f64, String> {
    let value = finite(text)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(format!("`{text}` must be greater than 0"))
    }
}

/// A finite number of 0 or more.
pub fn non_negative(text: &str) -> Result<f64, String> {
    let value = finite(text)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        Err(format!("`{text}` must be 0 or more"))
    }
}

/// A finite number within `bounds`, for a command-line option.
pub fn within(text: &str, bounds: fairway::model::domain::Bounds) -> Result<f64, String> {
    bounds.check(finite(text)?)
}
