//! Standard manoeuvres with the first-order K–T model (`docs/models.md` §2.2,
//! §2.5): the turning circle and the zig-zag test, with the rudder moved at
//! the steering-gear rate. Speed is held constant (the K–T model has no
//! speed loss in a turn), which is documented and tested against the
//! analytic steady radius `V / (K δ)`.
//!
//! Default indices `K′`, `T′` for a ship of a given length are fitted to
//! Fujii's Table 2 turning regressions (`docs/models.md` §1.3): `K′` from the
//! steady turning radius `D_p` at 35° rudder (`R/L = 1/(K′ δ)`), then `T′`
//! so that the simulated advance equals the Table 2 advance `D_A`.
//! [`default_indices`] says so; the CLI reports how well transfer and
//! tactical diameter then agree.
//!
//! # References
//! Nomoto and Motora (`docs/models.md` References 2), §2.2 and §2.5; Fujii
//! (References 1), §1.3, Table 2, for the fit.

use crate::model::manoeuvring::nomoto::FirstOrder;
use crate::model::manoeuvring::steering::rule_rate_deg_per_s;
use crate::model::regression::{ADVANCE, TURNING_RADIUS};
use crate::model::traffic::speed::regression_speed_mps;
use crate::model::units::lambda_from_lpp;

/// Integration step of the manoeuvre simulations, s.
pub const DT_S: f64 = 0.02;

/// Rudder angle of the standard turning circle, degrees.
pub const TURNING_RUDDER_DEG: f64 = 35.0;

/// A ship for manoeuvre simulation.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ManoeuvreShip {
    /// Length, m.
    pub lpp_m: f64,
    /// Speed (constant), m/s.
    pub speed_mps: f64,
    /// Non-dimensional gain `K′`.
    pub k_prime: f64,
    /// Non-dimensional lag `T′`.
    pub t_prime: f64,
    /// Steering-gear rate, degrees per second.
    pub rudder_rate_deg_per_s: f64,
}

impl ManoeuvreShip {
    /// The dimensional K–T model.
    pub fn model(&self) -> FirstOrder {
        FirstOrder::from_nondimensional(self.k_prime, self.t_prime, self.lpp_m, self.speed_mps)
    }
}

/// The state of a manoeuvre.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct State {
    t_s: f64,
    x_m: f64,
    y_m: f64,
    heading_rad: f64,
    yaw_rate_per_s: f64,
    rudder_rad: f64,
}

/// One step: the rudder moves towards `order_rad` at the gear rate, the
/// yaw rate follows `T ṙ + r = K δ` exactly for δ held at its mid-step value,
/// and position advances along the mid-step heading.
fn advance(ship: &ManoeuvreShip, model: &FirstOrder, s: &mut State, order_rad: f64) {
    let max_move = ship.rudder_rate_deg_per_s.to_radians() * DT_S;
    let old_rudder = s.rudder_rad;
    s.rudder_rad += (order_rad - s.rudder_rad).clamp(-max_move, max_move);
    let rudder = 0.5 * (old_rudder + s.rudder_rad);
    let (rate, dpsi) = model.step(s.yaw_rate_per_s, rudder, DT_S);
    s.yaw_rate_per_s = rate;
    let mid = s.heading_rad + 0.5 * dpsi;
    s.heading_rad += dpsi;
    s.x_m += ship.speed_mps * DT_S * mid.cos();
    s.y_m += ship.speed_mps * DT_S * mid.sin();
    s.t_s += DT_S;
}

/// Results of a turning circle.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TurningCircle {
    /// Rudder angle, degrees.
    pub rudder_deg: f64,
    /// Distance along the original course when the heading has changed 90°, m.
    pub advance_m: f64,
    /// Distance across the original course at 90°, m.
    pub transfer_m: f64,
    /// Distance across the original course at 180°, m.
    pub tactical_diameter_m: f64,
    /// Radius of the steady circle, from the simulated track, m.
    pub steady_radius_m: f64,
    /// The analytic steady radius `V / (K δ)`, m.
    pub analytic_radius_m: f64,
}

/// Linear interpolation of `(x, y)` between two states where the heading
/// crosses `target_rad`.
fn at_heading(a: &State, b: &State, target_rad: f64) -> (f64, f64) {
    let f = (target_rad - a.heading_rad) / (b.heading_rad - a.heading_rad);
    (a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m))
}

/// Turns after which the circle is taken as steady: the yaw-rate transient
/// decays as `e^{−t/T}`, below 1e-6 after eight turns for `T′ ≤ 3`.
const STEADY_AFTER_TURNS: f64 = 8.0;

/// Simulates a turning circle with the rudder ordered to `rudder_deg` at
/// `t = 0`; the steady radius is measured over the ninth turn.
pub fn turning_circle(ship: &ManoeuvreShip, rudder_deg: f64) -> TurningCircle {
    let model = ship.model();
    let order = rudder_deg.abs().to_radians();
    let mut s = State::default();
    let (mut advance_m, mut transfer_m, mut tactical_m) = (f64::NAN, f64::NAN, f64::NAN);
    let (mut y_lo, mut y_hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let pi = std::f64::consts::PI;
    while s.heading_rad < 2.0 * pi * (STEADY_AFTER_TURNS + 1.0) {
        let before = s;
        advance(ship, &model, &mut s, order);
        if before.heading_rad < pi / 2.0 && s.heading_rad >= pi / 2.0 {
            (advance_m, transfer_m) = at_heading(&before, &s, pi / 2.0);
        }
        if before.heading_rad < pi && s.heading_rad >= pi {
            tactical_m = at_heading(&before, &s, pi).1;
        }
        if s.heading_rad >= 2.0 * pi * STEADY_AFTER_TURNS {
            y_lo = y_lo.min(s.y_m);
            y_hi = y_hi.max(s.y_m);
        }
        if s.t_s > 1e6 {
            break;
        }
    }
    TurningCircle {
        rudder_deg: rudder_deg.abs(),
        advance_m,
        transfer_m,
        tactical_diameter_m: tactical_m,
        steady_radius_m: (y_hi - y_lo) / 2.0,
        analytic_radius_m: model.steady_radius_m(ship.speed_mps, order),
    }
}

/// Results of a zig-zag test.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ZigZag {
    /// Rudder angle, degrees.
    pub rudder_deg: f64,
    /// Heading at which the rudder is reversed, degrees.
    pub switch_heading_deg: f64,
    /// First overshoot: heading beyond the switch heading after the first
    /// reversal, degrees.
    pub first_overshoot_deg: f64,
    /// Second overshoot, after the second reversal, degrees.
    pub second_overshoot_deg: f64,
    /// Time to the first reversal, s.
    pub time_to_first_switch_s: f64,
}

/// Simulates a `rudder_deg`/`switch_heading_deg` zig-zag (10°/10° is the
/// standard) until the second overshoot is known.
pub fn zigzag(ship: &ManoeuvreShip, rudder_deg: f64, switch_heading_deg: f64) -> ZigZag {
    let model = ship.model();
    let (rudder, switch) = (rudder_deg.to_radians(), switch_heading_deg.to_radians());
    let mut s = State::default();
    let mut side = 1.0;
    let mut switches = 0;
    let mut first_switch_s = f64::NAN;
    let mut peaks = [f64::NAN; 2];
    let mut peak = 0.0_f64;
    while switches <= 2 && s.t_s < 1e5 {
        advance(ship, &model, &mut s, side * rudder);
        if side * s.heading_rad >= switch {
            if switches >= 1 {
                peaks[switches - 1] = peak;
            }
            if switches == 0 {
                first_switch_s = s.t_s;
            }
            switches += 1;
            side = -side;
            peak = 0.0;
        }
        // After a reversal the heading keeps going the old way: track how far.
        peak = peak.max(-side * s.heading_rad - switch);
    }
    ZigZag {
        rudder_deg,
        switch_heading_deg,
        first_overshoot_deg: peaks[0].to_degrees(),
        second_overshoot_deg: peaks[1].to_degrees(),
        time_to_first_switch_s: first_switch_s,
    }
}

/// Default `K′` and `T′` for a ship of length `lpp_m` at the eq. 4 speed,
/// fitted to Fujii's Table 2 (see the module docs). Returns `(K′, T′)`.
pub fn default_indices(lpp_m: f64) -> (f64, f64) {
    let lambda = lambda_from_lpp(lpp_m);
    let delta = TURNING_RUDDER_DEG.to_radians();
    let k_prime = lpp_m / (TURNING_RADIUS.median(lambda) * delta);
    let target_advance_m = ADVANCE.median(lambda);
    let advance_for = |t_prime: f64| {
        let ship = ManoeuvreShip {
            lpp_m,
            speed_mps: regression_speed_mps(lpp_m),
            k_prime,
            t_prime,
            rudder_rate_deg_per_s: rule_rate_deg_per_s(),
        };
        turning_circle(&ship, TURNING_RUDDER_DEG).advance_m
    };
    let (mut lo, mut hi) = (0.01, 20.0);
    if advance_for(lo) >= target_advance_m {
        return (k_prime, lo);
    }
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if advance_for(mid) < target_advance_m {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    (k_prime, 0.5 * (lo + hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_crossing_of_a_heading_is_interpolated_by_hand() {
        // From heading 0 at (100, 10) to 1 rad at (110, 30): 0.25 rad is a
        // quarter of the way, at (102.5, 15).
        let a = State {
            x_m: 100.0,
            y_m: 10.0,
            ..State::default()
        };
        let b = State {
            x_m: 110.0,
            y_m: 30.0,
            heading_rad: 1.0,
            ..State::default()
        };
        assert_eq!(at_heading(&a, &b, 0.25), (102.5, 15.0));
        // From 1.0 to 1.5 rad: 1.2 rad is 0.4 of the way.
        let (a, b) = (
            State {
                heading_rad: 1.0,
                ..a
            },
            State {
                heading_rad: 1.5,
                ..b
            },
        );
        let (x, y) = at_heading(&a, &b, 1.2);
        assert!(
            (x - 104.0).abs() < 1e-12 && (y - 18.0).abs() < 1e-12,
            "{x} {y}"
        );
    }

    fn ship(k_prime: f64, t_prime: f64) -> ManoeuvreShip {
        ManoeuvreShip {
            lpp_m: 100.0,
            speed_mps: 6.0,
            k_prime,
            t_prime,
            rudder_rate_deg_per_s: 2.32,
        }
    }

    #[test]
    fn a_step_advances_along_the_mid_step_heading() {
        // Rudder amidships and held there, yaw rate 5 rad/s decaying with
        // T: the heading turns by dψ over the step and the ship moves
        // V·dt = 0.12 m along ψ0 + dψ/2, not along ψ0 or ψ0 + dψ.
        let ship = ship(0.2, 1.5);
        let model = ship.model();
        let mut s = State {
            heading_rad: 0.3,
            yaw_rate_per_s: 5.0,
            ..State::default()
        };
        advance(&ship, &model, &mut s, 0.0);
        let (_, dpsi) = model.step(5.0, 0.0, DT_S);
        assert!(dpsi > 0.09, "{dpsi}");
        let mid = 0.3 + 0.5 * dpsi;
        let step_m = 6.0 * DT_S;
        assert!((s.x_m - step_m * mid.cos()).abs() < 1e-12, "{}", s.x_m);
        assert!((s.y_m - step_m * mid.sin()).abs() < 1e-12, "{}", s.y_m);
        assert!((s.heading_rad - (0.3 + dpsi)).abs() < 1e-12);
        assert_eq!(s.t_s, DT_S);
    }

    #[test]
    fn steady_circle_has_the_analytic_radius() {
        // K′ = 2, δ = 35°: R = L/(K′ δ) = 100/(2·0.610865) = 81.851 m.
        for t_prime in [0.5, 1.5, 3.0] {
            let c = turning_circle(&ship(2.0, t_prime), 35.0);
            assert!((c.analytic_radius_m - 81.851).abs() < 1e-3);
            assert!(
                (c.steady_radius_m / c.analytic_radius_m - 1.0).abs() < 1e-4,
                "T′ {t_prime}: {} vs {}",
                c.steady_radius_m,
                c.analytic_radius_m
            );
            // A turning ship advances and transfers less than a tactical diameter.
            assert!(c.transfer_m < c.tactical_diameter_m && c.advance_m > c.analytic_radius_m);
        }
    }

    #[test]
    fn the_first_zigzag_switch_comes_when_the_closed_form_heading_reaches_it() {
        // K′ = 2, T′ = 1, L = 100 m, V = 6 m/s: K = 0.12 /s, T = 16.667 s;
        // the rudder reaches 10° after 10/2.32 = 4.310 s and holds. The
        // heading then follows `heading_after_ramp_rad` (first order: T2 =
        // T3 = 0); the switch is the first 0.02 s step at or past 10°.
        let sh = ship(2.0, 1.0);
        let model = sh.model().as_second_order();
        let (rudder, switch) = (10f64.to_radians(), 10f64.to_radians());
        let ramp_s = 10.0 / sh.rudder_rate_deg_per_s;
        let (mut lo, mut hi) = (ramp_s, 200.0);
        assert!(model.heading_after_ramp_rad(rudder, ramp_s, lo) < switch);
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if model.heading_after_ramp_rad(rudder, ramp_s, mid) < switch {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let z = zigzag(&sh, 10.0, 10.0);
        let t = z.time_to_first_switch_s;
        assert!(t >= lo - 1e-3 && t < lo + DT_S + 1e-3, "{t} vs {lo}");
        assert!((lo - 23.0).abs() < 3.0, "{lo}");
    }

    #[test]
    fn the_first_overshoot_follows_the_closed_form_by_superposition() {
        // The K–T model is linear: after the switch at t_w the rudder ramps
        // from +10° to −10°, i.e. a ramp of −20° over twice the time added to
        // the first. The heading is the first ramp's closed form less that of
        // a 20° ramp started at t_w; the overshoot is its largest excess over
        // 10° (found on a 0.01 s grid once the second ramp is over): 7.5007°.
        let sh = ship(2.0, 1.0);
        let model = sh.model().as_second_order();
        let (rudder, switch) = (10f64.to_radians(), 10f64.to_radians());
        let ramp_s = 10.0 / sh.rudder_rate_deg_per_s;
        let z = zigzag(&sh, 10.0, 10.0);
        let t_w = z.time_to_first_switch_s;
        let heading = |t: f64| {
            model.heading_after_ramp_rad(rudder, ramp_s, t)
                - model.heading_after_ramp_rad(2.0 * rudder, 2.0 * ramp_s, t - t_w)
        };
        let start = t_w + 2.0 * ramp_s;
        let (peak_t, peak) = (0..20_000)
            .map(|k| start + 0.01 * f64::from(k))
            .map(|t| (t, heading(t)))
            .fold((start, f64::MIN), |a, b| if b.1 > a.1 { b } else { a });
        assert!(
            peak_t > start + 1.0,
            "the peak lies inside the second ramp: {peak_t}"
        );
        let overshoot_deg = (peak - switch).to_degrees();
        assert!(
            (z.first_overshoot_deg - overshoot_deg).abs() < 1e-3,
            "{} vs {overshoot_deg}",
            z.first_overshoot_deg
        );
        assert!(overshoot_deg > 1.0, "{overshoot_deg}");
    }

    #[test]
    fn larger_lag_means_larger_advance_and_overshoot() {
        let quick = ship(2.0, 1.0);
        let slow = ship(2.0, 3.0);
        assert!(turning_circle(&slow, 35.0).advance_m > turning_circle(&quick, 35.0).advance_m);
        let (zq, zs) = (zigzag(&quick, 10.0, 10.0), zigzag(&slow, 10.0, 10.0));
        assert!(zs.first_overshoot_deg > zq.first_overshoot_deg);
        assert!(zq.first_overshoot_deg > 0.0 && zq.second_overshoot_deg > 0.0);
    }

    #[test]
    fn defaults_reproduce_table2_turning_radius_and_advance() {
        for lpp_m in [25.0, 100.0, 200.0] {
            let (k_prime, t_prime) = default_indices(lpp_m);
            let s = ManoeuvreShip {
                lpp_m,
                speed_mps: regression_speed_mps(lpp_m),
                k_prime,
                t_prime,
                rudder_rate_deg_per_s: rule_rate_deg_per_s(),
            };
            let c = turning_circle(&s, TURNING_RUDDER_DEG);
            let lambda = lambda_from_lpp(lpp_m);
            assert!((c.analytic_radius_m / TURNING_RADIUS.median(lambda) - 1.0).abs() < 1e-9);
            assert!(
                (c.advance_m / ADVANCE.median(lambda) - 1.0).abs() < 1e-6,
                "{lpp_m}"
            );
        }
    }
}
