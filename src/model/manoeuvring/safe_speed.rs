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

/// [`safe_speed_mps`] in the engine's steps of `dt_s`: the follower's new
/// speed holds over the step (the reaction time is the step), and the
/// leader, which has already moved this step at `leader_speed_mps`, brakes
/// from the next in steps of `a_l dt`, holding each speed for a step; it
/// then runs on for at least `u_l²/(2 a_l) − u_l dt/2` (the sum
/// `dt Σ (u_l − k a_l dt)` over the steps until it stops), so the gap is
/// shortened by `u_l dt/2`.
///
/// ```
/// use fairway::model::manoeuvring::safe_speed::{safe_speed_mps, stepped_safe_speed_mps};
/// // Gap 100 m, leader at 4 m/s, dt = 1 s: as a gap of 98 m.
/// let v = stepped_safe_speed_mps(100.0, 4.0, 0.5, 0.5, 1.0);
/// assert_eq!(v, safe_speed_mps(98.0, 4.0, 0.5, 0.5, 1.0));
/// ```
pub fn stepped_safe_speed_mps(
    gap_m: f64,
    leader_speed_mps: f64,
    leader_decel_mps2: f64,
    decel_mps2: f64,
    dt_s: f64,
) -> f64 {
    safe_speed_mps(
        gap_m - 0.5 * leader_speed_mps * dt_s,
        leader_speed_mps,
        leader_decel_mps2,
        decel_mps2,
        dt_s,
    )
}

/// The largest speed a follower may hold over the next step, `gap_m`
/// behind the area edge of a leader that has already moved this step at
/// `leader_speed_mps`, such that braking from the step after (by
/// `decel_mps2 · dt` a step) keeps it behind that edge at the end of every
/// step, however the leader moves short of braking harder than
/// `leader_decel_mps2` (`docs/simulator.md` §3 "Dynamics"). The least of:
///
/// 1. the edge this step: `u dt ≤ gap`;
/// 2. the stops: [`stepped_safe_speed_mps`];
/// 3. the closing in between, where the follower brakes harder than the
///    leader (`a > a_l`): with both braking, the gap after `n` more steps is
///    `gap − u dt + dt (n Δ + c n(n+1)/2)`, `Δ = u_l − u`, `c = (a − a_l) dt`,
///    whose least value over `n` is at least `gap − u dt − dt (u − u_l −
///    c/2)²/(2c)`; it is `≥ 0` for `u ≤ u_l + c/2 + c(√(1 + 2h/c) − 1)`,
///    `h = gap/dt − u_l − c/2` (when `h < 0`, a speed above `u_l + c/2`
///    already fails 1).
///
/// ```
/// use fairway::model::manoeuvring::safe_speed::{no_overrun_speed_mps, stepped_safe_speed_mps};
/// // Gap 10 m behind a leader at 4 m/s, dt = 1 s, a = 0.3, a_l = 0.05 m/s²:
/// // 1 allows 10 m/s, 2 (Gipps) 0.3 (−1 + √(1 + 2 (10 − 2 + 160)/0.3)) =
/// // 9.7444 m/s, but the closing limits it: c = 0.25, h = 10 − 4 − 0.125 =
/// // 5.875, u = 4.125 + 0.25 (√48 − 1) = 5.6071 m/s.
/// assert!((stepped_safe_speed_mps(10.0, 4.0, 0.05, 0.3, 1.0) - 9.7444).abs() < 1e-4);
/// assert!((no_overrun_speed_mps(10.0, 4.0, 0.05, 0.3, 1.0) - 5.6071).abs() < 1e-4);
/// // A follower braking no harder than its leader: only 1 and 2 apply.
/// assert_eq!(
///     no_overrun_speed_mps(10.0, 4.0, 0.3, 0.3, 1.0),
///     stepped_safe_speed_mps(10.0, 4.0, 0.3, 0.3, 1.0).min(10.0)
/// );
/// ```
pub fn no_overrun_speed_mps(
    gap_m: f64,
    leader_speed_mps: f64,
    leader_decel_mps2: f64,
    decel_mps2: f64,
    dt_s: f64,
) -> f64 {
    let within_edge = gap_m / dt_s;
    let mut u = within_edge.min(stepped_safe_speed_mps(
        gap_m,
        leader_speed_mps,
        leader_decel_mps2,
        decel_mps2,
        dt_s,
    ));
    if decel_mps2 > leader_decel_mps2 {
        let c = (decel_mps2 - leader_decel_mps2) * dt_s;
        let h = within_edge - leader_speed_mps - 0.5 * c;
        if h >= 0.0 {
            u = u.min(leader_speed_mps + 0.5 * c + c * ((1.0 + 2.0 * h / c).sqrt() - 1.0));
        }
    }
    u.max(0.0)
}

/// The largest speed a ship that has just moved (an entering ship, placed
/// at the end of its step) may have, `gap_m` behind the area edge of a
/// leader that has also moved, such that braking from the next step (its
/// speed falling by `decel_mps2 · dt` a step) keeps it behind that edge at
/// the end of every step, however the leader moves short of braking harder
/// than `leader_decel_mps2`. The least of:
///
/// 1. the stops: braking in steps it runs on at most `(u − a dt/2)²/(2a)`,
///    the leader at least `u_l²/(2 a_l) − u_l dt/2`, so
///    `u ≤ a dt/2 + √(2 a R)` with `R = gap + u_l²/(2 a_l) − u_l dt/2`
///    (0 when `R < 0`);
/// 2. the closing in between, where `a > a_l`: the gap after `n` steps,
///    `gap + dt (n Δ + c n(n+1)/2)` (as in [`no_overrun_speed_mps`]), stays
///    `≥ 0` for `u ≤ u_l + c/2 + √(2 c gap/dt)`.
///
/// ```
/// use fairway::model::manoeuvring::safe_speed::moved_safe_speed_mps;
/// // Gap 0 behind a leader at 4 m/s, a = a_l = 0.1 m/s², dt = 1 s:
/// // R = 80 − 2 = 78 m, u = 0.05 + √15.6 = 3.9997 m/s.
/// assert!((moved_safe_speed_mps(0.0, 4.0, 0.1, 0.1, 1.0) - 3.9997).abs() < 1e-4);
/// // Braking harder (a = 0.3): c = 0.2, the closing allows only 4.1 m/s.
/// assert!((moved_safe_speed_mps(0.0, 4.0, 0.1, 0.3, 1.0) - 4.1).abs() < 1e-12);
/// ```
pub fn moved_safe_speed_mps(
    gap_m: f64,
    leader_speed_mps: f64,
    leader_decel_mps2: f64,
    decel_mps2: f64,
    dt_s: f64,
) -> f64 {
    let reserve_m = gap_m + leader_speed_mps * leader_speed_mps / (2.0 * leader_decel_mps2)
        - 0.5 * leader_speed_mps * dt_s;
    if reserve_m < 0.0 || gap_m < 0.0 {
        return 0.0;
    }
    let mut u = 0.5 * decel_mps2 * dt_s + (2.0 * decel_mps2 * reserve_m).sqrt();
    if decel_mps2 > leader_decel_mps2 {
        let c = (decel_mps2 - leader_decel_mps2) * dt_s;
        u = u.min(leader_speed_mps + 0.5 * c + (2.0 * c * gap_m / dt_s).sqrt());
    }
    u
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The least gap over the steps until both have stopped, the follower
    /// holding `u` for the next step and both then braking by `a dt` a step.
    fn least_gap_m(gap_m: f64, u_l: f64, a_l: f64, u: f64, a: f64, dt: f64) -> f64 {
        let mut gap = gap_m - u * dt;
        let mut least = gap;
        for k in 1.. {
            let (vl, vf) = (
                (u_l - k as f64 * a_l * dt).max(0.0),
                (u - k as f64 * a * dt).max(0.0),
            );
            gap += (vl - vf) * dt;
            least = least.min(gap);
            if vl == 0.0 && vf == 0.0 {
                break;
            }
        }
        least
    }

    proptest::proptest! {
        #[test]
        fn a_ship_that_has_moved_at_its_safe_speed_never_passes_the_edge(
            gap_m in 0.0..300.0f64,
            u_l in 0.0..8.0f64,
            a_l in 0.02..1.0f64,
            a in 0.02..1.0f64,
            dt in 0.2..5.0f64,
        ) {
            // As a ship one step back about to hold u: the gap with u dt added.
            let u = moved_safe_speed_mps(gap_m, u_l, a_l, a, dt);
            let least = least_gap_m(gap_m + u * dt, u_l, a_l, u, a, dt);
            proptest::prop_assert!(least >= -1e-9 * (1.0 + gap_m), "{least}");
        }

        #[test]
        fn a_follower_at_the_no_overrun_speed_never_passes_the_edge(
            gap_m in 0.0..300.0f64,
            u_l in 0.0..8.0f64,
            a_l in 0.02..1.0f64,
            a in 0.02..1.0f64,
            dt in 0.2..5.0f64,
        ) {
            let u = no_overrun_speed_mps(gap_m, u_l, a_l, a, dt);
            proptest::prop_assert!(least_gap_m(gap_m, u_l, a_l, u, a, dt) >= -1e-9 * (1.0 + gap_m));
        }
    }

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
