//! The smallest safe headway from manoeuvring (`docs/models.md` §1.11, the open
//! question of Appendix IV): a leader signals an emergency turn or stop, the
//! follower in the same lane stops at once (reaction time neglected, as in
//! eq. 12–13), and the headway must keep the follower's bow out of the
//! leader's hull.
//!
//! - **Leader stops** (eq. 13): both brake from the same speed with constant
//!   decelerations `V²/(2 D_stop)`. The gap shrinks while the follower is the
//!   weaker brake and is smallest when both have stopped, so the headway is
//!   `max(LOA, D_stop,f − D_stop,l + LOA)`: eq. 13 exactly.
//! - **Leader turns** (eq. 12): the leader turns at full rudder with the K–T
//!   model (rudder at the gear rate) while the follower brakes; the leader's
//!   hull is a rectangle `LOA × B` behind its bow. The smallest headway with
//!   no contact is found by bisection on a simulated track.
//!
//! # References
//! Fujii (`docs/models.md` References 1), §1.11; Nomoto and Motora
//! (References 2), §2.2 and §2.5.

use crate::model::frame::Heading;
use crate::model::manoeuvring::nomoto::FirstOrder;
use crate::model::manoeuvring::steering::rule_rate_deg_per_s;

/// Time step of the turning-leader simulation, s.
pub const DT_S: f64 = 0.05;

/// Particulars of one ship in an avoidance encounter.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct EncounterShip {
    /// Length overall, m.
    pub loa_m: f64,
    /// Breadth, m.
    pub breadth_m: f64,
    /// Crash-stop distance, m.
    pub stopping_distance_m: f64,
}

/// Smallest headway (bow to bow, m) when the leader stops: eq. 13.
///
/// ```
/// use fairway::model::manoeuvring::avoidance::{EncounterShip, stop_headway_m};
/// let leader = EncounterShip { loa_m: 27.5, breadth_m: 6.0, stopping_distance_m: 60.0 };
/// let follower = EncounterShip { loa_m: 27.5, breadth_m: 6.0, stopping_distance_m: 100.0 };
/// // 100 − 60 + 27.5 = 67.5 m.
/// assert_eq!(stop_headway_m(&leader, &follower), 67.5);
/// ```
pub fn stop_headway_m(leader: &EncounterShip, follower: &EncounterShip) -> f64 {
    leader
        .loa_m
        .max(follower.stopping_distance_m - leader.stopping_distance_m + leader.loa_m)
}

/// The leader's bow track in a full-rudder turn: `(x, y, heading)` every
/// [`DT_S`] from the start, for `duration_s`.
pub fn turning_track(
    model: &FirstOrder,
    speed_mps: f64,
    rudder_deg: f64,
    duration_s: f64,
) -> Vec<(f64, f64, f64)> {
    let rate = rule_rate_deg_per_s().to_radians();
    let order = rudder_deg.to_radians();
    let (mut x, mut y, mut psi, mut r, mut delta) = (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let steps = (duration_s / DT_S).ceil() as usize + 1;
    let mut track = Vec::with_capacity(steps);
    for _ in 0..steps {
        track.push((x, y, psi));
        let old = delta;
        delta = (delta + rate * DT_S).min(order);
        let (rate, dpsi) = model.step(r, 0.5 * (old + delta), DT_S);
        r = rate;
        let mid = psi + 0.5 * dpsi;
        psi += dpsi;
        x += speed_mps * DT_S * mid.cos();
        y += speed_mps * DT_S * mid.sin();
    }
    track
}

/// Whether the point `(px, py)` lies inside a hull `loa × breadth` whose bow
/// is at `(bx, by)` heading `psi`.
fn in_hull(px: f64, py: f64, (bx, by, psi): (f64, f64, f64), loa_m: f64, breadth_m: f64) -> bool {
    let (xi, eta) = Heading::from_rad(psi).to_bow_frame(px - bx, py - by);
    (-loa_m..=0.0).contains(&xi) && eta.abs() <= breadth_m / 2.0
}

/// Smallest headway (m) at which a follower braking from `speed_mps` with
/// constant deceleration never touches a leader that turns along `track`
/// (from [`turning_track`], long enough to cover the follower's stop).
pub fn turn_headway_m(
    track: &[(f64, f64, f64)],
    leader: &EncounterShip,
    follower: &EncounterShip,
    speed_mps: f64,
) -> f64 {
    let decel = speed_mps * speed_mps / (2.0 * follower.stopping_distance_m);
    let stop_s = speed_mps / decel;
    let touches = |headway_m: f64| {
        track.iter().enumerate().any(|(k, &(x, y, psi))| {
            let t = (k as f64 * DT_S).min(stop_s);
            let bow_x = speed_mps * t - 0.5 * decel * t * t;
            in_hull(
                bow_x,
                0.0,
                (x + headway_m, y, psi),
                leader.loa_m,
                leader.breadth_m,
            )
        })
    };
    let (mut lo, mut hi) = (0.0, follower.stopping_distance_m + leader.loa_m);
    if !touches(lo) {
        return lo;
    }
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if touches(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_turning_track_is_the_integral_of_its_heading() {
        // Independently of the stepper: Simpson's rule over the track's own
        // headings, x = V ∫ cos ψ dt and y = V ∫ sin ψ dt, after 60 s of a
        // 35° turn (K = 0.1 /s, T = 10 s, 5 m/s). A heading taken half a
        // step late would put the bow about 0.1 m off.
        let model = FirstOrder {
            k_per_s: 0.1,
            t_s: 10.0,
        };
        let track = turning_track(&model, 5.0, 35.0, 60.0);
        let n = (60.0 / DT_S).round() as usize;
        assert_eq!(n % 2, 0);
        let simpson = |f: &dyn Fn(f64) -> f64| {
            let w = |k: usize| {
                if k == 0 || k == n {
                    1.0
                } else if k % 2 == 1 {
                    4.0
                } else {
                    2.0
                }
            };
            (0..=n).map(|k| w(k) * f(track[k].2)).sum::<f64>() * DT_S / 3.0 * 5.0
        };
        let (x, y) = (simpson(&|p| p.cos()), simpson(&|p| p.sin()));
        assert!(track[n].2 > 1.5, "turned {} rad", track[n].2);
        assert!((track[n].0 - x).abs() < 1e-3, "{} vs {x}", track[n].0);
        assert!((track[n].1 - y).abs() < 1e-3, "{} vs {y}", track[n].1);
    }

    #[test]
    fn the_turning_track_follows_the_ramped_rudder_in_closed_form() {
        // K = 0.05 /s, T = 10 s, 10° of rudder ramped at the gear rate
        // (t1 = 10 / 2.3214 = 4.308 s): at 60 s the heading is the closed
        // form of docs/models.md §2.2, K δ0 (t − T − t1/2 + T²/t1 (e^{t1/T} − 1) e^{−t/T}).
        let model = FirstOrder {
            k_per_s: 0.05,
            t_s: 10.0,
        };
        let track = turning_track(&model, 5.0, 10.0, 60.0);
        let steer_s = 10.0 / crate::model::manoeuvring::steering::rule_rate_deg_per_s();
        let expected =
            model
                .as_second_order()
                .heading_after_ramp_rad(10f64.to_radians(), steer_s, 60.0);
        let at_60 = track[(60.0 / DT_S).round() as usize].2;
        assert!(
            (at_60 / expected - 1.0).abs() < 1e-4,
            "{at_60} vs {expected}"
        );
        // It starts at rest, heading along x.
        assert_eq!(track[0], (0.0, 0.0, 0.0));
    }

    #[test]
    fn a_leader_lying_across_needs_stopping_distance_and_half_beam() {
        // The leader has swung to 90° at once and lies still across the
        // follower's lane, its bow 5 m to port of the lane's centre line:
        // its hull spans x ∈ [h − B/2, h + B/2] on the line. The follower
        // stops within D_stop = 80 m, so the smallest safe headway is
        // D_stop + B/2 = 83 m (eq. 12's geometry, without the advance).
        let track = vec![(0.0, 5.0, std::f64::consts::FRAC_PI_2); 1000];
        let leader = EncounterShip {
            loa_m: 27.5,
            breadth_m: 6.0,
            stopping_distance_m: 50.0,
        };
        let follower = EncounterShip {
            stopping_distance_m: 80.0,
            ..leader
        };
        let h = turn_headway_m(&track, &leader, &follower, 5.0);
        assert!((h - 83.0).abs() < 1e-6, "{h}");
        let wide = EncounterShip {
            breadth_m: 20.0,
            ..leader
        };
        assert!((turn_headway_m(&track, &wide, &follower, 5.0) - 90.0).abs() < 1e-6);
    }

    #[test]
    fn stop_headway_is_at_least_one_length() {
        let strong = EncounterShip {
            loa_m: 30.0,
            breadth_m: 6.0,
            stopping_distance_m: 50.0,
        };
        let weak = EncounterShip {
            loa_m: 30.0,
            breadth_m: 6.0,
            stopping_distance_m: 120.0,
        };
        assert_eq!(stop_headway_m(&weak, &strong), 30.0);
        assert_eq!(stop_headway_m(&strong, &weak), 100.0);
    }

    #[test]
    fn a_leader_that_never_turns_needs_the_follower_to_stop_behind() {
        // K = 0: the leader sails straight on at V while the follower brakes,
        // so any headway above LOA is safe; the search finds LOA.
        let model = FirstOrder {
            k_per_s: 0.0,
            t_s: 10.0,
        };
        let track = turning_track(&model, 5.0, 35.0, 60.0);
        let ship = EncounterShip {
            loa_m: 27.5,
            breadth_m: 6.0,
            stopping_distance_m: 80.0,
        };
        let h = turn_headway_m(&track, &ship, &ship, 5.0);
        assert!((h - 27.5).abs() < 0.01, "{h}");
    }

    #[test]
    fn a_quicker_turn_needs_more_headway() {
        // Eq. 12: D_s > D_stop − D_A + B/2. A leader that turns sharply
        // (short advance) stops making way along the lane and lies across it,
        // so the follower needs more room; a leader that hardly turns keeps
        // sailing away and one LOA is enough.
        let ship = EncounterShip {
            loa_m: 27.5,
            breadth_m: 6.0,
            stopping_distance_m: 80.0,
        };
        let headway = |k_per_s: f64| {
            let track = turning_track(&FirstOrder { k_per_s, t_s: 5.0 }, 4.3, 35.0, 60.0);
            turn_headway_m(&track, &ship, &ship, 4.3)
        };
        assert!(
            headway(0.3) > headway(0.1),
            "{} vs {}",
            headway(0.3),
            headway(0.1)
        );
        assert!((headway(0.01) - 27.5).abs() < 0.01);
    }
}
