//! Standard manoeuvres with the first-order K–T model (`docs/models.md` §2.2,
//! §2.5): the turning circle and the zig-zag test, with the rudder moved at
//! the steering-gear rate. Speed is held constant (the K–T model has no
//! speed loss in a turn), which is documented and tested against the
//! analytic steady radius `V / (K δ)`.
//!
//! Default indices `K′`, `T′` for a ship of a given length are fitted to
//! Fujii's Table 2 turning regressions (`docs/models.md` §1.3, §2.6): the
//! simulated advance, transfer and tactical diameter at 35° rudder to
//! `D_A`, `D_t` and `D_T`, the largest log error made least
//! ([`fit_indices`]). The
//! steady radius `D_p` is not fitted: it exceeds `D_T/2`, which no turn of
//! growing curvature allows; the CLI reports its mismatch.
//!
//! # References
//! Nomoto and Motora (`docs/models.md` References 2), §2.2 and §2.5; Fujii
//! (References 1), §1.3, Table 2, for the fit.

use crate::model::manoeuvring::nomoto::FirstOrder;
use crate::model::manoeuvring::steering::rule_rate_deg_per_s;
use crate::model::regression::{ADVANCE, TACTICAL_DIAMETER, TRANSFER, TURNING_RADIUS};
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
/// decays as `e^{−t/T}`, below 1e-6 after eight turns for `T′ ≤ 3` (about
/// 2e-4 for the `T′` 4.6 fitted at 200 m).
const STEADY_AFTER_TURNS: f64 = 8.0;

/// The first `end_rad` of a turn with the rudder ordered to `rudder_deg`
/// at `t = 0`: advance and transfer at 90°, the tactical diameter at 180°
/// (NaN where the turn ends before), and the range of `y` over the last
/// turn before `end_rad` once past `steady_from_rad`.
fn turn(
    ship: &ManoeuvreShip,
    rudder_deg: f64,
    end_rad: f64,
    steady_from_rad: f64,
) -> TurningCircle {
    let model = ship.model();
    let order = rudder_deg.abs().to_radians();
    let mut s = State::default();
    let (mut advance_m, mut transfer_m, mut tactical_m) = (f64::NAN, f64::NAN, f64::NAN);
    let (mut y_lo, mut y_hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let pi = std::f64::consts::PI;
    while s.heading_rad < end_rad {
        let before = s;
        advance(ship, &model, &mut s, order);
        if before.heading_rad < pi / 2.0 && s.heading_rad >= pi / 2.0 {
            (advance_m, transfer_m) = at_heading(&before, &s, pi / 2.0);
        }
        if before.heading_rad < pi && s.heading_rad >= pi {
            tactical_m = at_heading(&before, &s, pi).1;
        }
        if s.heading_rad >= steady_from_rad {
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

/// Simulates a turning circle with the rudder ordered to `rudder_deg` at
/// `t = 0`; the steady radius is measured over the ninth turn.
pub fn turning_circle(ship: &ManoeuvreShip, rudder_deg: f64) -> TurningCircle {
    let turn_rad = 2.0 * std::f64::consts::PI;
    turn(
        ship,
        rudder_deg,
        turn_rad * (STEADY_AFTER_TURNS + 1.0),
        turn_rad * STEADY_AFTER_TURNS,
    )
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

/// How well a pair of indices reproduces the three Table 2 turning rows
/// they are fitted to.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct IndexFit {
    /// Non-dimensional gain `K′`.
    pub k_prime: f64,
    /// Non-dimensional lag `T′`.
    pub t_prime: f64,
    /// Simulated advance over Table 2's `D_A`.
    pub advance_ratio: f64,
    /// Simulated transfer over Table 2's `D_t`.
    pub transfer_ratio: f64,
    /// Simulated tactical diameter over Table 2's `D_T`.
    pub tactical_ratio: f64,
    /// Steady radius `L/(K′ δ)` over Table 2's `D_p`: not fitted, because
    /// `D_p` contradicts the other rows (it exceeds `D_T/2`).
    pub radius_ratio: f64,
}

/// Iterations of the Levenberg–Marquardt fit of [`fit_indices`]; it
/// settles in about ten.
const FIT_ITERATIONS: usize = 60;

/// `K′` and `T′` for a ship of length `lpp_m` at the eq. 4 speed, fitted
/// to Fujii's Table 2 (`docs/models.md` §2.6): the simulated advance,
/// transfer and tactical diameter at 35° rudder (the rudder moved at the
/// rule's gear rate) against `D_A`, `D_t` and `D_T`, the largest of the
/// three log errors made as small as it goes (minimax). First the
/// least-squares fit in logs, by Levenberg–Marquardt on `(ln K′, ln T′)`
/// from the circle of diameter `D_T` and `T′ = 1`; then Newton steps to
/// the indices where the three errors are equal in size
/// (`equal_errors`), kept if that lowers the largest (from 25 m up; at
/// 12.5 m the least-squares fit stays).
pub fn fit_indices(lpp_m: f64) -> IndexFit {
    let lambda = lambda_from_lpp(lpp_m);
    let delta = TURNING_RUDDER_DEG.to_radians();
    let targets = [ADVANCE, TRANSFER, TACTICAL_DIAMETER].map(|row| row.median(lambda));
    let ship = |p: [f64; 2]| ManoeuvreShip {
        lpp_m,
        speed_mps: regression_speed_mps(lpp_m),
        k_prime: p[0].exp(),
        t_prime: p[1].exp(),
        rudder_rate_deg_per_s: rule_rate_deg_per_s(),
    };
    // Log ratios of the simulated to the Table 2 values (to 180° only).
    let residuals = |p: [f64; 2]| {
        let c = turn(
            &ship(p),
            TURNING_RUDDER_DEG,
            std::f64::consts::PI,
            f64::INFINITY,
        );
        let simulated = [c.advance_m, c.transfer_m, c.tactical_diameter_m];
        let r: [f64; 3] = std::array::from_fn(|i| (simulated[i] / targets[i]).ln());
        r.iter().all(|x| x.is_finite()).then_some(r)
    };
    let cost = |r: &[f64; 3]| r.iter().map(|x| x * x).sum::<f64>();
    let mut p = [(lpp_m / (0.5 * targets[2] * delta)).ln(), 0.0];
    let mut r = residuals(p).expect("the starting indices complete a turn");
    let mut damping = 1e-3;
    for _ in 0..FIT_ITERATIONS {
        // Forward-difference Jacobian, then the damped normal equations.
        let h = 1e-6;
        let mut jac = [[0.0; 2]; 3];
        for k in 0..2 {
            let mut q = p;
            q[k] += h;
            let rq = residuals(q).expect("a nearby pair of indices completes a turn");
            for i in 0..3 {
                jac[i][k] = (rq[i] - r[i]) / h;
            }
        }
        let mut a = [[0.0; 2]; 2];
        let mut g = [0.0; 2];
        for i in 0..3 {
            for k in 0..2 {
                g[k] += jac[i][k] * r[i];
                for l in 0..2 {
                    a[k][l] += jac[i][k] * jac[i][l];
                }
            }
        }
        let (a00, a11) = (a[0][0] * (1.0 + damping), a[1][1] * (1.0 + damping));
        let det = a00 * a11 - a[0][1] * a[1][0];
        let step = [
            -(a11 * g[0] - a[0][1] * g[1]) / det,
            -(a00 * g[1] - a[1][0] * g[0]) / det,
        ];
        let q = [p[0] + step[0], p[1] + step[1]];
        match residuals(q) {
            Some(rq) if cost(&rq) <= cost(&r) => {
                (p, r) = (q, rq);
                damping *= 0.1;
                if step[0].abs().max(step[1].abs()) < 1e-9 {
                    break;
                }
            }
            _ => damping *= 10.0,
        }
    }
    // The least-squares fit leaves its largest error on one row; the
    // minimax fit equalises the three in size, with the signs they have
    // there (advance and tactical diameter short, transfer long: the
    // alternation of a Chebyshev fit of three rows by two indices).
    if let Some((q, rq)) = equal_errors(p, &r, &residuals) {
        (p, r) = (q, rq);
    }
    let [k_prime, t_prime] = p.map(f64::exp);
    IndexFit {
        k_prime,
        t_prime,
        advance_ratio: r[0].exp(),
        transfer_ratio: r[1].exp(),
        tactical_ratio: r[2].exp(),
        radius_ratio: ship(p)
            .model()
            .steady_radius_m(regression_speed_mps(lpp_m), delta)
            / TURNING_RADIUS.median(lambda),
    }
}

/// Newton steps on `(ln K′, ln T′)` from `p` (errors `r`) towards the
/// indices whose three log errors are equal in size with the signs of `r`
/// (`r_A = σ_A e`, `r_t = σ_t e`, `r_T = σ_T e`): the minimax fit when all
/// three rows are active. `None` if the signs are not those of an
/// alternation (one of them differs from the other two), the steps do not
/// converge, or the result is no better in its largest error.
fn equal_errors(
    p: [f64; 2],
    r: &[f64; 3],
    residuals: &dyn Fn([f64; 2]) -> Option<[f64; 3]>,
) -> Option<([f64; 2], [f64; 3])> {
    let sign = r.map(f64::signum);
    if sign[0] != sign[2] || sign[1] == sign[0] {
        return None;
    }
    // F(p) = (σ_A r_A − σ_T r_T, σ_t r_t − σ_T r_T) = 0.
    let f = |r: &[f64; 3]| {
        [
            sign[0] * r[0] - sign[2] * r[2],
            sign[1] * r[1] - sign[2] * r[2],
        ]
    };
    let worst = |r: &[f64; 3]| r.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let (mut q, mut rq) = (p, *r);
    for _ in 0..FIT_ITERATIONS {
        let fq = f(&rq);
        if fq[0].abs().max(fq[1].abs()) < 1e-12 {
            break;
        }
        let h = 1e-6;
        let mut jac = [[0.0; 2]; 2];
        for k in 0..2 {
            let mut e = q;
            e[k] += h;
            let fe = f(&residuals(e)?);
            for i in 0..2 {
                jac[i][k] = (fe[i] - fq[i]) / h;
            }
        }
        let det = jac[0][0] * jac[1][1] - jac[0][1] * jac[1][0];
        let step = [
            -(jac[1][1] * fq[0] - jac[0][1] * fq[1]) / det,
            -(jac[0][0] * fq[1] - jac[1][0] * fq[0]) / det,
        ];
        if !(step[0].is_finite() && step[1].is_finite()) {
            return None;
        }
        q = [q[0] + step[0], q[1] + step[1]];
        rq = residuals(q)?;
    }
    let fq = f(&rq);
    (fq[0].abs().max(fq[1].abs()) < 1e-9 && worst(&rq) < worst(r)).then_some((q, rq))
}

/// Default `K′` and `T′` for a ship of length `lpp_m`: [`fit_indices`].
/// Returns `(K′, T′)`.
pub fn default_indices(lpp_m: f64) -> (f64, f64) {
    let fit = fit_indices(lpp_m);
    (fit.k_prime, fit.t_prime)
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
    fn the_first_zigzag_switch_is_when_the_closed_form_reaches_it() {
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
    fn the_first_overshoot_is_the_closed_form_by_superposition() {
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
    fn the_fit_minimises_the_largest_log_ratio_of_the_three_rows() {
        // At 100 m the three log ratios are equal in size (advance and
        // tactical diameter short, transfer long), and any nearby pair of
        // indices makes the largest of them larger; the least-squares fit
        // it starts from leaves a larger one (transfer +12.35 %).
        let lpp_m = 100.0;
        let fit = fit_indices(lpp_m);
        let logs = |k_prime: f64, t_prime: f64| {
            let s = ManoeuvreShip {
                lpp_m,
                speed_mps: regression_speed_mps(lpp_m),
                k_prime,
                t_prime,
                rudder_rate_deg_per_s: rule_rate_deg_per_s(),
            };
            let c = turning_circle(&s, TURNING_RUDDER_DEG);
            let lambda = lambda_from_lpp(lpp_m);
            [
                c.advance_m / ADVANCE.median(lambda),
                c.transfer_m / TRANSFER.median(lambda),
                c.tactical_diameter_m / TACTICAL_DIAMETER.median(lambda),
            ]
            .map(f64::ln)
        };
        let worst = |l: [f64; 3]| l.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let at = logs(fit.k_prime, fit.t_prime);
        assert!(
            (at[0] + at[1]).abs() < 1e-9 && (at[2] + at[1]).abs() < 1e-9,
            "{at:?}"
        );
        assert!(at[1] > 0.0);
        let ratios = [fit.advance_ratio, fit.transfer_ratio, fit.tactical_ratio];
        assert!((worst(at) - worst(ratios.map(f64::ln))).abs() < 1e-12);
        for (dk, dt) in [
            (1.01, 1.0),
            (0.99, 1.0),
            (1.0, 1.01),
            (1.0, 0.99),
            (1.01, 1.01),
            (0.99, 0.99),
        ] {
            assert!(
                worst(logs(fit.k_prime * dk, fit.t_prime * dt)) > worst(at),
                "{dk} {dt}"
            );
        }
        assert!(worst(logs(1.7522, 3.0061)) > 1.12_f64.ln());
    }

    #[test]
    fn the_fitted_turn_reproduces_table2_as_documented() {
        // docs/models.md §2.6: (Lpp, K′, T′, D_A, D_t, D_T ratios) of the fit.
        let expected = [
            (25.0, 1.3311, 0.4788, 0.8582, 1.1652, 0.8582),
            (100.0, 1.6321, 2.4352, 0.9147, 1.0932, 0.9147),
            (200.0, 1.9487, 3.8225, 0.9445, 1.0588, 0.9445),
        ];
        for (lpp_m, k_prime, t_prime, advance, transfer, tactical) in expected {
            let f = fit_indices(lpp_m);
            let got = [
                f.k_prime,
                f.t_prime,
                f.advance_ratio,
                f.transfer_ratio,
                f.tactical_ratio,
            ];
            let want = [k_prime, t_prime, advance, transfer, tactical];
            for (g, w) in got.iter().zip(want) {
                assert!((g - w).abs() < 1e-4, "{lpp_m} m: {got:?}");
            }
            assert_eq!(default_indices(lpp_m), (f.k_prime, f.t_prime));
            // The target: each row within 10 % of Table 2, met from 100 m up.
            let within = [advance, transfer, tactical]
                .iter()
                .all(|r| (r - 1.0).abs() < 0.1);
            assert_eq!(within, lpp_m >= 100.0, "{lpp_m} m");
        }
    }

    #[test]
    fn a_tightening_turn_transfers_at_least_half_its_diameter() {
        // Curvature that never falls gives D_t ≥ D_T / 2 (docs/models.md
        // §2.6), so Table 2's D_t / D_T = 32.49 / 80.16 = 0.405 at 25 m is
        // out of reach: the transfer ratio over the tactical-diameter ratio
        // must be at least 80.16 / (2 · 32.49) = 1.234, more than
        // 1.1 / 0.9 = 1.222 (both within 10 %) allows.
        for (k_prime, t_prime) in [(0.5, 0.1), (1.35, 0.82), (2.0, 3.0), (3.0, 8.0)] {
            let c = turning_circle(&ship(k_prime, t_prime), TURNING_RUDDER_DEG);
            assert!(
                c.transfer_m >= 0.5 * c.tactical_diameter_m,
                "{k_prime} {t_prime}: {c:?}"
            );
        }
        let f = fit_indices(25.0);
        assert!(f.transfer_ratio / f.tactical_ratio >= 1.2337);
        // And D_p exceeds D_T / 2 = 40.08 m (46.76 m): the fitted steady
        // radius cannot match it.
        assert!((f.radius_ratio - 25.0 / (f.k_prime * 35f64.to_radians()) / 46.76).abs() < 1e-3);
        assert!(f.radius_ratio < 0.5 * 80.16 / 46.76 + 1e-9);
    }
}
