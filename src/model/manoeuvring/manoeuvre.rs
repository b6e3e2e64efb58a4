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
mod tests;
