use super::*;
use crate::sim::engine::kinematic::tests::{grid, params, ship};

fn steer(ships: &[Ship], p: &MotionParams, idx: usize) -> SteeredMove {
    steered_move(ships, &grid(ships), p, idx, &Around::of(ships, p.dt_s))
}

#[test]
fn a_follower_brakes_to_gipps_speed_behind_a_stopped_ship() {
    // Leader stopped with its bow at 1000 m: its area ends at 800 m on its
    // centre line. The follower's bow at 790 m, 10 m short, at 3 m/s,
    // braking at 0.5 m/s²: Gipps with the 1 s step as reaction time gives
    // u = a (−dt + √(dt² + 2 gap/a)) = 0.5 (√41 − 1) = 2.7016 m/s, within
    // the ±0.5 m/s a step allows, so the ship sails 2.7016 m (less the
    // rule's 1e-6 m margin on the gap).
    let ships = [ship(0, 1000.0, 0.0), ship(1, 790.0, 3.0)];
    let m = steer(&ships, &params(0.0), 1);
    let gipps = 0.5 * (41f64.sqrt() - 1.0);
    assert!((m.speed_mps - gipps).abs() < 1e-6, "{}", m.speed_mps);
    assert!((m.advance_m - m.speed_mps).abs() < 1e-15);
    assert_eq!(m.y_m, 100.0);
    // Faster, it may shed only a dt of deceleration: 4.5 → 4.0 m/s.
    let ships = [ship(0, 1000.0, 0.0), ship(1, 790.0, 4.5)];
    let m = steer(&ships, &params(0.0), 1);
    assert!((m.speed_mps - 4.0).abs() < 1e-12, "{}", m.speed_mps);
}

#[test]
fn a_crash_stop_runs_its_stopping_distance_in_steps() {
    // V0 = 5 m/s, a = 0.5 m/s² (D_stop = V0²/(2a) = 25 m, eq. 13's
    // distance for this ship), dt = 1 s, 22.501 m short of a stopped
    // leader's area edge (800 m): the ship must brake as hard as it can
    // at once, 4.5, 4, …, 0.5 m/s, running 22.5 m = D_stop − V0 dt/2 in
    // steps to a stop. It then creeps up to the edge, never past it.
    let start_m = 800.0 - 22.501;
    let mut ships = [ship(0, 1000.0, 0.0), ship(1, start_m, 5.0)];
    for k in 1..=60 {
        let m = steer(&ships, &params(0.0), 1);
        if k < 10 {
            assert!(
                (m.speed_mps - (5.0 - 0.5 * k as f64)).abs() < 1e-12,
                "step {k}"
            );
        }
        ships[1].x_m += m.advance_m;
        ships[1].speed_mps = m.speed_mps;
        assert!(
            ships[1].x_m <= 800.0 - 1e-6,
            "past the edge at step {k}: {}",
            ships[1].x_m
        );
        if k == 9 {
            assert!((ships[1].x_m - start_m - 22.5).abs() < 1e-9);
        }
    }
    assert!(800.0 - ships[1].x_m < 0.01, "{}", ships[1].x_m);
}

#[test]
fn a_free_ship_accelerates_by_its_bounded_rate_only() {
    // Alone at 2 m/s below its desired 5 m/s: +0.5 m/s in one step.
    let ships = [ship(0, 500.0, 2.0)];
    let m = steer(&ships, &params(0.0), 0);
    assert!((m.speed_mps - 2.5).abs() < 1e-12);
    assert_eq!(m.steering.rudder_rad, 0.0);
    assert_eq!(m.steering.heading_rad, 0.0);
}

#[test]
fn a_held_ship_steers_through_the_k_t_response() {
    // Held by a stopped ship 10 m ahead and 99.9 m to port (within
    // s = 100 m, its area's edge 8.94 m behind its bow), with lateral
    // moves allowed: 0.5 m to starboard it is free, so the ship orders
    // a heading of −asin(0.5/5) = −0.1002 rad; the autopilot asks 2 × 0.1002 rad of rudder, more than the
    // gear's 2.3214°/s (0.040517 rad) allows in 1 s, so δ = 0.040517 rad
    // and its mid-step value is 0.020258 rad. Over the step,
    // T ṙ + r = K δ from rest gives r = K δ (1 − e^{−0.1}) = 1.92783e-4
    // rad/s and a heading of K δ (dt − T (1 − e^{−0.1})) = 9.7998e-5 rad.
    // At 1 m/s it can still stop in the 1.06 m to that edge (braking to
    // 0.5 m/s, then 0), so the turn leaves it an escape.
    let mut leader = ship(0, 800.0, 0.0);
    leader.y_m = 199.9;
    let ships = [leader, ship(1, 790.0, 1.0)];
    assert_eq!(
        choose_move(&ships, &grid(&ships), &params(0.5), 1).y_m,
        99.5
    );
    let m = steer(&ships, &params(0.5), 1);
    assert!(m.steering.rudder_rad < 0.0);
    let gear_rad = crate::model::manoeuvring::steering::rule_rate_deg_per_s().to_radians();
    assert!((gear_rad - 0.040_517).abs() < 1e-6, "{gear_rad}");
    assert!((m.steering.rudder_rad.abs() - gear_rad).abs() < 1e-12);
    let mid = 0.5 * gear_rad;
    let decay = (-0.1f64).exp();
    assert!((m.steering.yaw_rate_per_s.abs() - 0.1 * mid * (1.0 - decay)).abs() < 1e-15);
    assert!((m.steering.yaw_rate_per_s.abs() - 1.927_83e-4).abs() < 1e-9);
    assert!((m.steering.heading_rad.abs() - 9.799_8e-5).abs() < 1e-9);
    // The ship turns the way its rudder points.
    assert_eq!(
        m.steering.yaw_rate_per_s.signum(),
        m.steering.rudder_rad.signum()
    );
    assert_eq!(
        m.steering.heading_rad.signum(),
        m.steering.rudder_rad.signum()
    );
}

#[test]
fn a_ship_unable_to_stop_short_brakes_and_does_not_steer() {
    // The state of the test above at 3.5 m/s: braking at 0.5 m/s², the
    // ship needs more than 1.06 m to stop, so no escape stays behind the
    // edge wherever the turn takes it, and it only brakes, rudder
    // amidships (a turn could sweep its area onto others on top).
    let mut leader = ship(0, 800.0, 0.0);
    leader.y_m = 199.9;
    let ships = [leader, ship(1, 790.0, 3.5)];
    let m = steer(&ships, &params(0.5), 1);
    assert_eq!(m.speed_mps, 3.0);
    assert_eq!(m.steering.rudder_rad, 0.0);
    assert_eq!(m.y_m, 100.0);
}

#[test]
fn a_held_ship_with_no_side_keeps_its_rudder_amidships() {
    // Held behind the stopped leader, lateral moves allowed, but pinned
    // to y = 100 by its band: the kinematic rule would not shift it, so
    // no heading is ordered (not a turn to port).
    let mut held = ship(1, 790.0, 3.5);
    (held.y_min_m, held.y_max_m) = (100.0, 100.0);
    let ships = [ship(0, 1000.0, 0.0), held];
    assert_eq!(
        choose_move(&ships, &grid(&ships), &params(0.5), 1).y_m,
        100.0
    );
    let m = steer(&ships, &params(0.5), 1);
    assert!(m.speed_mps < 3.5);
    assert_eq!(m.steering.rudder_rad, 0.0);
    assert_eq!(m.steering.heading_rad, 0.0);
}

#[test]
fn a_held_ship_steers_to_the_lower_y_at_half_second_steps() {
    // 1 m short of the area's edge with dt = 0.5 s, so that the
    // kinematic rule itself is held and would shift to the lower y: the
    // rudder goes to starboard (negative) by the gear's 0.040517 rad/s ×
    // 0.5 s; mid-step it is half that. Over the step
    // r = K δ̄ (1 − e^{−0.05}), ψ = K δ̄ (0.5 − 10 (1 − e^{−0.05})), and
    // the bow moves by u dt along the mid-step heading ψ/2. At 1 m/s it
    // can still stop in that metre (0.75, 0.5, 0.25 m/s: 0.75 m).
    let ships = [ship(0, 1000.0, 0.0), ship(1, 799.0, 1.0)];
    let p = MotionParams {
        dt_s: 0.5,
        ..params(0.5)
    };
    let m = steer(&ships, &p, 1);
    let gear_rad = crate::model::manoeuvring::steering::rule_rate_deg_per_s().to_radians();
    assert!(
        (m.steering.rudder_rad + 0.5 * gear_rad).abs() < 1e-15,
        "{}",
        m.steering.rudder_rad
    );
    let mid = -0.25 * gear_rad;
    let decay = 1.0 - (-0.05f64).exp();
    assert!((m.steering.yaw_rate_per_s - 0.1 * mid * decay).abs() < 1e-15);
    let psi = 0.1 * mid * (0.5 - 10.0 * decay);
    assert!((m.steering.heading_rad - psi).abs() < 1e-15);
    let step_m = m.speed_mps * 0.5;
    assert!((m.advance_m - step_m * (0.5 * psi).cos()).abs() < 1e-12);
    assert!((m.y_m - (100.0 + step_m * (0.5 * psi).sin())).abs() < 1e-12);
    assert!(m.y_m < 100.0);
}

#[test]
fn a_free_ship_at_its_desired_speed_does_not_steer() {
    // Alone at its desired 5 m/s, lateral moves allowed: not held, so no
    // heading is ordered and the rudder stays amidships.
    let ships = [ship(0, 500.0, 5.0)];
    let m = steer(&ships, &params(0.5), 0);
    assert_eq!(m.steering.rudder_rad, 0.0);
    assert_eq!(m.steering.heading_rad, 0.0);
    assert_eq!(m.speed_mps, 5.0);
}

#[test]
fn half_second_steps_cap_the_step_and_braking_sheds_a_dt() {
    // The leader at 4 m/s, its area's edge at 800 m; the follower 1 m
    // short at 2 m/s, dt = 0.5 s. Gipps in steps allows
    // 0.5 (−0.5 + √(0.25 + 4 (1 − 1 + 16))) = 3.758 m/s, the rule only
    // (1 m − 1e-6)/0.5 s = 2 m/s, within the ±0.25 m/s a step allows:
    // the step ends on the edge.
    let p = MotionParams {
        dt_s: 0.5,
        ..params(0.0)
    };
    let ships = [ship(0, 1000.0, 4.0), ship(1, 799.0, 2.0)];
    let m = steer(&ships, &p, 1);
    assert!((m.speed_mps - (2.0 - 2e-6)).abs() < 1e-9, "{}", m.speed_mps);
    assert!((m.advance_m - (1.0 - 1e-6)).abs() < 1e-9);
    // Half a metre short of a stopped leader's edge at 4 m/s: it would
    // stop, but sheds only 0.5 m/s² × 0.5 s.
    let ships = [ship(0, 1000.0, 0.0), ship(1, 799.5, 4.0)];
    let m = steer(&ships, &p, 1);
    assert!((m.speed_mps - 3.75).abs() < 1e-12, "{}", m.speed_mps);
    assert!((m.advance_m - 1.875).abs() < 1e-12);
}

#[test]
fn the_speed_changes_by_a_dt_of_acceleration_at_any_step() {
    // dt = 0.5 s at 0.5 m/s²: from 2 m/s to 2.25 m/s, not 2.5 or 3.
    let ships = [ship(0, 500.0, 2.0)];
    let p = MotionParams {
        dt_s: 0.5,
        ..params(0.0)
    };
    let m = steer(&ships, &p, 0);
    assert!((m.speed_mps - 2.25).abs() < 1e-12, "{}", m.speed_mps);
    assert!((m.advance_m - 1.125).abs() < 1e-12);
}

#[test]
fn a_follower_a_cell_across_brakes_behind_a_swept_area() {
    // A stopped ship at y = 94 whose escape may take its bow to y = 99
    // turned by up to 0.05 rad (spread 2 sin(0.025) 200 = 10.0 m). A
    // follower 85 m behind at y = 202, in the grid's next row of cells
    // (rows of 100 m: the query must reach 103 m across from 99 m, past
    // s + a lateral step), is 103 m across from that reach: 93 m less
    // the spread, where the area reaches 200 √(1 − 0.93²) = 73.5 m
    // back, so its bow must stay 83.5 m behind; it is 1.5 m short of
    // that at 5 m/s and cannot stop. Without the sweep (no turn,
    // y = 94 only) it is 108 m across, beyond both s: clear.
    let mut ahead = ship(0, 1000.0, 0.0);
    ahead.y_m = 94.0;
    let mut behind = ship(1, 915.0, 5.0);
    (behind.y_m, behind.y_max_m) = (202.0, 250.0);
    let ships = [ahead, behind];
    let p = params(0.5);
    let g = grid(&ships);
    let around = Around::of(&ships, p.dt_s);
    let mut moved = ships[0];
    moved.steering.escape_hi_m = 5.0;
    moved.steering.escape_heading_rad = 0.05;
    assert!(!followers_can_brake(&ships, &g, &p, 0, &moved, &around));
    assert!(followers_can_brake(&ships, &g, &p, 0, &ships[0], &around));
}
