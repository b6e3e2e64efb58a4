//! A K–T ship's autopilot following a lane through a bend
//! (`docs/models.md` §2.7): how far the ship strays from the lane while
//! its yaw rate lags the lane's curvature, and the width it sweeps.
//!
//! The lane is a straight leg, an arc of radius `ρ` turning by `δ`, and a
//! straight leg. In the lane's Frenet frame (`s` along, `e` off it to port,
//! `ψ` the heading off its tangent, `κ(s)` its curvature, positive to port)
//! the ship moves by
//! `ṡ = u cos ψ / (1 − κ e)`, `ė = u sin ψ`, `ψ̇ = r − κ ṡ`, with the yaw
//! rate `r` of the first-order K–T model (`T ṙ + r = K δ_r`). The autopilot
//! orders the rudder
//! `δ_r = κ(s + u τ) u / K + G (ψ_c − ψ − T (r − κ(s) u))`:
//! the steady rudder of the curvature `u τ` ahead (the wheel-over point,
//! `τ = T` by default), plus the heading autopilot of the engine about the
//! line-of-sight course `ψ_c = −atan(e / Δ)`. The rudder moves towards that
//! order at the steering gear's rate, within ±35°.
//!
//! # References
//! K. Nomoto and S. Motora (`docs/models.md`, References 2): the K–T
//! model; the steering-gear rate of the rule (§2.5).

use super::manoeuvre::TURNING_RUDDER_DEG;
use super::nomoto::FirstOrder;

/// Gain of the heading autopilot, rudder per radian of heading error
/// (the engine's autopilot, and the path-following one).
pub const AUTOPILOT_GAIN: f64 = 2.0;
/// Line-of-sight look-ahead `Δ` in the closed heading loop's time constant
/// `T + 1/(K G)` sailed at the ship's speed: slow enough that the
/// cross-track loop settles without overshooting the lane by much.
pub const LOOKAHEAD_IN_LOOP: f64 = 3.0;
/// Integration steps per lag `T`.
pub const STEPS_PER_LAG: f64 = 40.0;
/// Longest integration step, s.
pub const MAX_STEP_S: f64 = 0.5;
/// Loop time constants sailed after the arc's end (and its wheel-over
/// point) before the tracking is taken as settled.
pub const SETTLE_LOOPS: f64 = 30.0;
/// Most integration steps of one bend.
pub const MAX_STEPS: usize = 2_000_000;

/// A bend of a lane: an arc of radius `radius_m` between straight legs,
/// turning by `turn_rad` (positive to port).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Bend {
    /// Radius of the lane's arc, m.
    pub radius_m: f64,
    /// Turn, rad, positive to port.
    pub turn_rad: f64,
}

impl Bend {
    /// Mean curvature over `[from_m, to_m]` (`from_m < to_m`), 1/m: what a
    /// step of the integration sees, so that the arc's ends fall inside
    /// steps without a step's delay.
    pub fn mean_curvature_per_m(&self, from_m: f64, to_m: f64) -> f64 {
        let inside_m = (to_m.min(self.arc_length_m()) - from_m.max(0.0)).max(0.0);
        self.turn_rad.signum() / self.radius_m * inside_m / (to_m - from_m)
    }

    /// Length of the arc, m.
    pub fn arc_length_m(&self) -> f64 {
        self.radius_m * self.turn_rad.abs()
    }
}

/// The path-following autopilot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Autopilot {
    /// Heading gain `G`, rad of rudder per rad.
    pub gain: f64,
    /// Anticipation `τ` of the curvature (the wheel-over point `u τ`
    /// ahead), s; `None` for the ship's lag `T`.
    pub anticipation_s: Option<f64>,
    /// Line-of-sight look-ahead `Δ`, m; `None` for
    /// [`LOOKAHEAD_IN_LOOP`] loop time constants sailed; infinite for no
    /// cross-track correction.
    pub lookahead_m: Option<f64>,
    /// Steering-gear rate, rad/s.
    pub rudder_rate_per_s: f64,
    /// Largest rudder angle, rad.
    pub max_rudder_rad: f64,
}

impl Autopilot {
    /// The engine's autopilot: gain [`AUTOPILOT_GAIN`], anticipation `T`,
    /// the default look-ahead, the rule's gear rate (§2.5) and 35°.
    pub fn standard() -> Self {
        Self {
            gain: AUTOPILOT_GAIN,
            anticipation_s: None,
            lookahead_m: None,
            rudder_rate_per_s: super::steering::rule_rate_deg_per_s().to_radians(),
            max_rudder_rad: TURNING_RUDDER_DEG.to_radians(),
        }
    }
}

/// How a ship tracked a bend.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct Tracking {
    /// Farthest the bow strayed to port of the lane, m (≥ 0).
    pub port_m: f64,
    /// Farthest it strayed to starboard, m (≥ 0).
    pub starboard_m: f64,
    /// Largest heading off the lane's tangent, rad.
    pub max_heading_rad: f64,
    /// Largest rudder angle, rad.
    pub max_rudder_rad: f64,
    /// Rudder angle at the middle of the arc, rad (signed, positive to
    /// port): the steady rudder once a long arc's transient has passed.
    pub mid_arc_rudder_rad: f64,
    /// Whether the rudder went hard over (to the largest angle, within
    /// 1e-9 rad) somewhere in the bend: the ship had no rudder in reserve.
    pub hard_over: bool,
    /// Whether the ship came back onto the lane (within a millimetre, its
    /// heading and yaw rate error within 1e-5) before the step limit.
    pub settled: bool,
}

impl Tracking {
    /// No bend: on the lane throughout.
    pub const NONE: Tracking = Tracking {
        port_m: 0.0,
        starboard_m: 0.0,
        max_heading_rad: 0.0,
        max_rudder_rad: 0.0,
        mid_arc_rudder_rad: 0.0,
        hard_over: false,
        settled: true,
    };

    /// The width the bow's track sweeps about the lane, m:
    /// `port + starboard`.
    pub fn swept_m(&self) -> f64 {
        self.port_m + self.starboard_m
    }

    /// The farthest the bow strays to either side, m.
    pub fn max_offset_m(&self) -> f64 {
        self.port_m.max(self.starboard_m)
    }

    /// The larger of two trackings, side by side.
    pub fn worst(self, other: Tracking) -> Tracking {
        Tracking {
            port_m: self.port_m.max(other.port_m),
            starboard_m: self.starboard_m.max(other.starboard_m),
            max_heading_rad: self.max_heading_rad.max(other.max_heading_rad),
            max_rudder_rad: self.max_rudder_rad.max(other.max_rudder_rad),
            mid_arc_rudder_rad: if self.mid_arc_rudder_rad.abs() >= other.mid_arc_rudder_rad.abs() {
                self.mid_arc_rudder_rad
            } else {
                other.mid_arc_rudder_rad
            },
            hard_over: self.hard_over || other.hard_over,
            settled: self.settled && other.settled,
        }
    }
}

/// The steady rudder of a turn of radius `radius_m` at `speed_mps`,
/// `u / (K ρ)`, rad; for nondimensional `K′` this is `L / (K′ ρ)`.
///
/// ```
/// use fairway::model::manoeuvring::{nomoto::FirstOrder, path_following::steady_rudder_rad};
/// // L = 100 m, K′ = 1.75, 5 m/s: K = 0.0875 /s; ρ = 1000 m needs
/// // 100 / (1.75 · 1000) = 0.05714 rad (3.27°).
/// let m = FirstOrder::from_nondimensional(1.75, 3.0, 100.0, 5.0);
/// assert!((steady_rudder_rad(&m, 5.0, 1000.0) - 0.057_142_9).abs() < 1e-7);
/// ```
pub fn steady_rudder_rad(response: &FirstOrder, speed_mps: f64, radius_m: f64) -> f64 {
    speed_mps / (response.k_per_s * radius_m)
}

/// The bow of a ship with K–T `response` at a constant `speed_mps`, on the
/// lane at rest in its frame, through `bend` under `pilot` (module docs).
/// Integrated by [`FirstOrder::step`] at steps of `T /`
/// [`STEPS_PER_LAG`] (at most [`MAX_STEP_S`]), from the wheel-over point
/// until [`SETTLE_LOOPS`] loop time constants after the arc's end.
pub fn track_bend(
    response: &FirstOrder,
    speed_mps: f64,
    bend: &Bend,
    pilot: &Autopilot,
) -> Tracking {
    let (k, t) = (response.k_per_s, response.t_s);
    let u = speed_mps;
    let dt = (t / STEPS_PER_LAG).min(MAX_STEP_S);
    // The closed heading loop's slow time constant; an open loop (gain 0)
    // is followed for as many lags.
    let loop_s = t + if pilot.gain > 0.0 {
        1.0 / (k * pilot.gain)
    } else {
        0.0
    };
    let tau = pilot.anticipation_s.unwrap_or(t);
    let lookahead_m = pilot.lookahead_m.unwrap_or(LOOKAHEAD_IN_LOOP * u * loop_s);
    let max_turn = pilot.rudder_rate_per_s * dt;
    // From just before the wheel-over point to well after the arc.
    let mut s = -u * tau - u * dt;
    let end_m = bend.arc_length_m() + u * SETTLE_LOOPS * loop_s;
    let (mut e, mut psi, mut r, mut rudder) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
    let mut out = Tracking::default();
    let mut steps = 0;
    while s < end_m && steps < MAX_STEPS {
        steps += 1;
        let step_m = u * dt;
        let kappa = bend.mean_curvature_per_m(s, s + step_m);
        let ahead = bend.mean_curvature_per_m(s + u * tau, s + u * tau + step_m);
        let course = -(e / lookahead_m).atan();
        let order = ahead * u / k + pilot.gain * (course - psi - t * (r - kappa * u));
        let order = order.clamp(-pilot.max_rudder_rad, pilot.max_rudder_rad);
        let next_rudder = rudder + (order - rudder).clamp(-max_turn, max_turn);
        let (next_r, dpsi) = response.step(r, 0.5 * (rudder + next_rudder), dt);
        let mid = psi + 0.5 * (dpsi - kappa * u * dt);
        let ds = u * mid.cos() / (1.0 - kappa * e) * dt;
        let half_arc_m = 0.5 * bend.arc_length_m();
        if s < half_arc_m && s + ds >= half_arc_m {
            out.mid_arc_rudder_rad = next_rudder;
        }
        e += u * mid.sin() * dt;
        psi += dpsi - kappa * ds;
        s += ds;
        (r, rudder) = (next_r, next_rudder);
        out.port_m = out.port_m.max(e);
        out.starboard_m = out.starboard_m.max(-e);
        out.max_heading_rad = out.max_heading_rad.max(psi.abs());
        out.max_rudder_rad = out.max_rudder_rad.max(rudder.abs());
    }
    out.hard_over = out.max_rudder_rad >= pilot.max_rudder_rad - 1e-9;
    out.settled = e.abs() < 1e-3 && psi.abs() < 1e-5 && (t * r).abs() < 1e-5;
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ship(t_prime: f64) -> (FirstOrder, f64) {
        // L = 100 m at 5 m/s, K′ = 1.75.
        (
            FirstOrder::from_nondimensional(1.75, t_prime, 100.0, 5.0),
            5.0,
        )
    }

    fn open_loop(rate: f64) -> Autopilot {
        Autopilot {
            gain: 0.0,
            lookahead_m: Some(f64::INFINITY),
            rudder_rate_per_s: rate,
            ..Autopilot::standard()
        }
    }

    #[test]
    fn wheel_over_a_lag_early_cuts_inside_by_lag_squared_over_2r() {
        // Feed-forward only, rudder at once: r = uκ(1 − e^{−(t+T)/T}) from
        // t = −T, so the heading error vanishes in the integral and the
        // bow settles (u T)² κ / 2 inside the lane: T = 60 s, u = 5 m/s,
        // R = 100 km: 300² / 200 000 = 0.45 m. The arc (3 km, 0.03 rad)
        // is ten lag distances long, so the offset is reached before the
        // wheel-over at its end takes it back.
        let (m, u) = ship(3.0);
        let bend = Bend {
            radius_m: 100_000.0,
            turn_rad: 0.03,
        };
        // The rudder, moved at a step's start, acts at its mid-step value,
        // half a step (0.25 s) late: the wheel-over is put that much earlier.
        let pilot = Autopilot {
            anticipation_s: Some(60.0 + 0.5 * MAX_STEP_S),
            ..open_loop(1e6)
        };
        let tr = track_bend(&m, u, &bend, &pilot);
        assert!((tr.port_m - 0.45).abs() < 0.45 * 0.01, "{tr:?}");
        assert!(tr.starboard_m < 0.01, "{tr:?}");
    }

    #[test]
    fn without_the_wheel_over_the_open_loop_drifts_out_of_the_bend() {
        // No anticipation: the heading lags by u κ T and the bow drifts
        // to starboard (outside a port bend) at u · uκT: over the 20 km arc
        // (4000 s) at least 5 · 5 · 60 / 1e5 · 3900 = 58.5 m.
        let (m, u) = ship(3.0);
        let bend = Bend {
            radius_m: 100_000.0,
            turn_rad: 0.2,
        };
        let pilot = Autopilot {
            anticipation_s: Some(0.0),
            ..open_loop(1e6)
        };
        let tr = track_bend(&m, u, &bend, &pilot);
        assert!(tr.starboard_m > 58.5, "{tr:?}");
    }

    #[test]
    fn the_autopilot_regains_the_lane_with_the_arcs_steady_rudder() {
        let (m, u) = ship(3.0);
        let bend = Bend {
            radius_m: 2000.0,
            turn_rad: 3.0,
        };
        let tr = track_bend(&m, u, &bend, &Autopilot::standard());
        assert!(tr.settled, "{tr:?}");
        assert!(!tr.hard_over);
        // The steady rudder, 100 / (1.75 · 2000) = 0.02857 rad, is what the
        // rudder holds in the middle of the 6 km arc.
        let steady = steady_rudder_rad(&m, u, bend.radius_m);
        assert!((steady - 0.028_571_4).abs() < 1e-6);
        assert!(
            (tr.mid_arc_rudder_rad - steady).abs() < 1e-3 * steady,
            "{tr:?}"
        );
        assert!(tr.max_rudder_rad > steady);
    }

    #[test]
    fn a_bend_to_starboard_is_the_mirror_of_one_to_port() {
        let (m, u) = ship(2.0);
        let port = Bend {
            radius_m: 800.0,
            turn_rad: 0.6,
        };
        let starboard = Bend {
            turn_rad: -0.6,
            ..port
        };
        let a = track_bend(&m, u, &port, &Autopilot::standard());
        let b = track_bend(&m, u, &starboard, &Autopilot::standard());
        assert_eq!((a.port_m, a.starboard_m), (b.starboard_m, b.port_m));
        assert_eq!(a.max_rudder_rad, b.max_rudder_rad);
        assert!(a.swept_m() > 0.1);
    }

    #[test]
    fn a_ship_that_turns_worse_sweeps_wider() {
        let bend = Bend {
            radius_m: 1000.0,
            turn_rad: 0.5,
        };
        let swept: Vec<f64> = [1.0, 2.0, 4.0]
            .map(|t_prime| {
                let (m, u) = ship(t_prime);
                track_bend(&m, u, &bend, &Autopilot::standard()).swept_m()
            })
            .to_vec();
        assert!(swept[0] < swept[1] && swept[1] < swept[2], "{swept:?}");
        // Roughly as the lag distance squared: doubling T′ at least
        // doubles the sweep.
        assert!(
            swept[2] > 2.0 * swept[1] && swept[1] > 2.0 * swept[0],
            "{swept:?}"
        );
    }

    #[test]
    fn the_track_is_the_same_at_any_speed_if_the_rudder_keeps_pace() {
        // K = K′u/L and T = T′L/u: at twice the speed with a gear twice as
        // fast, the bow sails the same track (the step scales with T).
        let bend = Bend {
            radius_m: 700.0,
            turn_rad: -0.8,
        };
        let rate = Autopilot::standard().rudder_rate_per_s;
        let a = track_bend(
            &FirstOrder::from_nondimensional(1.4, 0.8, 50.0, 3.0),
            3.0,
            &bend,
            &Autopilot::standard(),
        );
        let b = track_bend(
            &FirstOrder::from_nondimensional(1.4, 0.8, 50.0, 6.0),
            6.0,
            &bend,
            &Autopilot {
                rudder_rate_per_s: 2.0 * rate,
                ..Autopilot::standard()
            },
        );
        for (x, y) in [(a.port_m, b.port_m), (a.starboard_m, b.starboard_m)] {
            assert!((x - y).abs() < 1e-6, "{a:?} {b:?}");
        }
    }

    #[test]
    fn a_bend_too_tight_for_the_rudder_puts_it_hard_over() {
        // Steady rudder 100 / (1.75 · 90) = 0.635 rad, past 35° (0.611).
        let (m, u) = ship(3.0);
        let bend = Bend {
            radius_m: 90.0,
            turn_rad: 1.0,
        };
        let tr = track_bend(&m, u, &bend, &Autopilot::standard());
        assert!(tr.hard_over);
        assert!(steady_rudder_rad(&m, u, 90.0) > Autopilot::standard().max_rudder_rad);
    }
}
