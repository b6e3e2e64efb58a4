//! The safe speed of a follower that must be able to stop behind a braking
//! leader: Gipps' criterion with bounded decelerations, the look-ahead of
//! the engine's Nomoto dynamics (`docs/simulator.md` §3 "Dynamics"). The
//! decelerations come from the crash-stop distances of Table 2
//! (`docs/models.md` §1.3, §1.11: `a = V²/(2 D_stop)`).
//!
//! # References
//! P. G. Gipps, "A behavioural car-following model for computer
//! simulation", Transportation Research B 15 (1981) 105–111, eq. 6 with the
//! reaction time as the step.

/// The largest speed from which a ship can still stop behind a constraint
/// `gap_m` ahead whose ship brakes from `leader_speed_mps` at
/// `leader_decel_mps2`, braking itself at `decel_mps2` after one step:
/// `u dt + u²/(2a) = gap + u_l²/(2 a_l)` (Gipps' safe speed).
///
/// ```
/// use fairway::model::manoeuvring::safe_speed::safe_speed_mps;
/// // Gap 100 m to a stopped leader, a = 0.5 m/s², dt = 0: u = √(2 a gap)
/// // = 10 m/s. With dt = 2 s: u = a (−dt + √(dt² + 2 gap/a)) = 9.0499 m/s.
/// assert!((safe_speed_mps(100.0, 0.0, 1.0, 0.5, 0.0) - 10.0).abs() < 1e-12);
/// assert!((safe_speed_mps(100.0, 0.0, 1.0, 0.5, 2.0) - 9.049876).abs() < 1e-6);
/// // A leader at 4 m/s braking at 0.5 m/s² adds 16 m of reserve.
/// assert!((safe_speed_mps(100.0, 4.0, 0.5, 0.5, 0.0) - 116f64.sqrt()).abs() < 1e-12);
/// ```
pub fn safe_speed_mps(
    gap_m: f64,
    leader_speed_mps: f64,
    leader_decel_mps2: f64,
    decel_mps2: f64,
    dt_s: f64,
) -> f64 {
    let reserve = gap_m + leader_speed_mps * leader_speed_mps / (2.0 * leader_decel_mps2);
    if reserve <= 0.0 {
        return 0.0;
    }
    decel_mps2 * (-dt_s + (dt_s * dt_s + 2.0 * reserve / decel_mps2).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_moving_leader_adds_its_stopping_distance_by_hand() {
        // Gap 50 m, leader at 5 m/s braking at 1 m/s² (12.5 m to stop),
        // own braking 0.25 m/s², no reaction time: v = √(2 · 0.25 · 62.5)
        // = 5.590 17 m/s.
        let v = safe_speed_mps(50.0, 5.0, 1.0, 0.25, 0.0);
        assert!((v - 5.590_17).abs() < 1e-5, "{v}");
        // With a reaction time of 1 s: a (−τ + √(τ² + 2R/a)) =
        // 0.25 (−1 + √501) = 5.345 76 m/s.
        let v = safe_speed_mps(50.0, 5.0, 1.0, 0.25, 1.0);
        assert!((v - 5.345_76).abs() < 1e-5, "{v}");
    }
}
