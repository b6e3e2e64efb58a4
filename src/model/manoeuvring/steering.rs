//! Steering speed (`docs/models.md` §2.5).
//!
//! # References
//! Nomoto and Motora (`docs/models.md` References 2), §2.5.

/// Rudder swing of the classification rule: 35° on one side to 30° on the
/// other, degrees.
pub const RULE_SWING_DEG: f64 = 65.0;
/// Time the rule allows for that swing, s.
pub const RULE_TIME_S: f64 = 28.0;

/// Steering-gear rate of the rule, degrees per second: 65° in 28 s.
///
/// ```
/// let rate = fairway::model::manoeuvring::steering::rule_rate_deg_per_s();
/// assert!((rate - 2.321_43).abs() < 1e-5);
/// ```
pub fn rule_rate_deg_per_s() -> f64 {
    RULE_SWING_DEG / RULE_TIME_S
}

/// Time (s) to put the rudder from amidships to `rudder_deg` at `rate`.
pub fn steering_time_s(rudder_deg: f64, rate_deg_per_s: f64) -> f64 {
    rudder_deg.abs() / rate_deg_per_s
}

/// Yamamoto's standard steering time, `0.96 T` (s), for a ship of lag `T`.
///
/// ```
/// assert!((fairway::model::manoeuvring::steering::yamamoto_steering_time_s(25.0) - 24.0).abs() < 1e-12);
/// ```
pub fn yamamoto_steering_time_s(lag_t_s: f64) -> f64 {
    0.96 * lag_t_s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steering_times_by_hand() {
        // 35° at the rule's 65/28 °/s: 35 · 28/65 = 15.0769 s; either side.
        let rate = rule_rate_deg_per_s();
        assert!((steering_time_s(35.0, rate) - 15.076_923).abs() < 1e-6);
        assert_eq!(steering_time_s(-35.0, rate), steering_time_s(35.0, rate));
        // Yamamoto: 0.96 T, 24 s for T = 25 s.
        assert!((yamamoto_steering_time_s(25.0) - 24.0).abs() < 1e-12);
    }
}
