//! Nomoto's K–T manoeuvring response (`docs/models.md` §2.2–2.3).
//!
//! First order: `T dr/dt + r = K δ`, with `K′ = K L / V`, `T′ = T V / L`.
//! Second order: `T1 T2 r̈ + (T1 + T2) ṙ + r = K (δ + T3 δ̇)`.
//!
//! # References
//! K. Nomoto, S. Motora, "Application of manoeuvrability research to ship
//! design", §2.2 (response models, ramped-rudder heading) and §2.3 (Norrbin's
//! P index, eq. 8), restated in `docs/models.md`.

/// Dimensional indices of the first-order model.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct FirstOrder {
    /// Gain `K`, 1/s (yaw rate per radian of rudder).
    pub k_per_s: f64,
    /// Time constant `T`, s.
    pub t_s: f64,
}

impl FirstOrder {
    /// From the non-dimensional `K′`, `T′` of a ship `lpp_m` long at
    /// `speed_mps`: `K = K′ V / L`, `T = T′ L / V`.
    ///
    /// ```
    /// use fairway::model::manoeuvring::nomoto::FirstOrder;
    /// // L = 100 m, V = 5 m/s, K′ = 2, T′ = 1.5: K = 0.1 /s, T = 30 s.
    /// let m = FirstOrder::from_nondimensional(2.0, 1.5, 100.0, 5.0);
    /// assert!((m.k_per_s - 0.1).abs() < 1e-12 && (m.t_s - 30.0).abs() < 1e-12);
    /// ```
    pub fn from_nondimensional(k_prime: f64, t_prime: f64, lpp_m: f64, speed_mps: f64) -> Self {
        Self {
            k_per_s: k_prime * speed_mps / lpp_m,
            t_s: t_prime * lpp_m / speed_mps,
        }
    }

    /// Yaw rate (rad/s) `t_s` after a step of the rudder to `rudder_rad`
    /// from rest: `K δ (1 − e^{−t/T})`.
    pub fn step_yaw_rate(&self, rudder_rad: f64, t_s: f64) -> f64 {
        self.k_per_s * rudder_rad * (1.0 - (-t_s / self.t_s).exp())
    }

    /// One time step of `dt_s` from yaw rate `yaw_rate_per_s` with the rudder
    /// held at `rudder_rad` (its mid-step value): the exact solution of
    /// `T ṙ + r = K δ` over the step. Returns the new yaw rate and the
    /// heading gained (the integral of the yaw rate over the step), rad.
    /// Every integrator of the crate (manoeuvres, encounters, the engine's
    /// Nomoto dynamics) steps through this.
    ///
    /// ```
    /// use fairway::model::manoeuvring::nomoto::FirstOrder;
    /// // K = 0.1 /s, T = 10 s, δ = 0.2 rad from rest, 10 s: the yaw rate is
    /// // K δ (1 − e⁻¹) = 0.012642 rad/s, the heading gained
    /// // K δ (dt − T (1 − e⁻¹)) = 0.073576 rad.
    /// let m = FirstOrder { k_per_s: 0.1, t_s: 10.0 };
    /// let (rate, dpsi) = m.step(0.0, 0.2, 10.0);
    /// assert!((rate - 0.0126424).abs() < 1e-7);
    /// assert!((dpsi - 0.0735759).abs() < 1e-7);
    /// ```
    #[inline]
    pub fn step(&self, yaw_rate_per_s: f64, rudder_rad: f64, dt_s: f64) -> (f64, f64) {
        let target = self.k_per_s * rudder_rad;
        let decay = (-dt_s / self.t_s).exp();
        let heading_change_rad =
            target * dt_s + (yaw_rate_per_s - target) * self.t_s * (1.0 - decay);
        (
            target + (yaw_rate_per_s - target) * decay,
            heading_change_rad,
        )
    }

    /// Steady turning radius (m) at `speed_mps` with rudder `rudder_rad`:
    /// `V / (K δ)`.
    pub fn steady_radius_m(&self, speed_mps: f64, rudder_rad: f64) -> f64 {
        speed_mps / (self.k_per_s * rudder_rad)
    }

    /// The first-order model as the second order with `T1 = T`,
    /// `T2 = T3 = 0`.
    pub fn as_second_order(&self) -> SecondOrder {
        SecondOrder {
            k_per_s: self.k_per_s,
            t1_s: self.t_s,
            t2_s: 0.0,
            t3_s: 0.0,
        }
    }
}

/// Dimensional indices of the second-order model.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct SecondOrder {
    /// Gain `K`, 1/s.
    pub k_per_s: f64,
    /// Time constant `T1`, s.
    pub t1_s: f64,
    /// Time constant `T2`, s.
    pub t2_s: f64,
    /// Time constant `T3` (rudder-rate lead), s.
    pub t3_s: f64,
}

impl SecondOrder {
    /// The equivalent lag `T = T1 + T2 − T3`, s.
    pub fn equivalent_lag_s(&self) -> f64 {
        self.t1_s + self.t2_s - self.t3_s
    }

    /// Heading (rad) at `t_s ≥ t1_s` after the rudder ramps linearly from 0
    /// to `rudder_rad` over the steering time `steer_s` and then holds
    /// (`docs/models.md` §2.2, closed form; needs `T1 ≠ T2`):
    ///
    /// `φ = K δ0 { t − (T1+T2−T3) − t1/2 + (T1−T3) T1²/((T1−T2) t1) (e^{t1/T1} − 1) e^{−t/T1}
    ///            − (T2−T3) T2²/((T1−T2) t1) (e^{t1/T2} − 1) e^{−t/T2} }`.
    /// A zero `T2` (the first-order model) drops the last term.
    ///
    /// ```
    /// use fairway::model::manoeuvring::nomoto::SecondOrder;
    /// // Long after the ramp the lag behind K δ0 t is T + t1/2 = 13 + 4 s.
    /// let m = SecondOrder { k_per_s: 0.1, t1_s: 12.0, t2_s: 3.0, t3_s: 2.0 };
    /// let t = 400.0;
    /// let lag = t - m.heading_after_ramp_rad(0.2, 8.0, t) / (0.1 * 0.2);
    /// assert!((lag - 17.0).abs() < 1e-9);
    /// ```
    pub fn heading_after_ramp_rad(&self, rudder_rad: f64, steer_s: f64, t_s: f64) -> f64 {
        let (t1, t2, t3, tr) = (self.t1_s, self.t2_s, self.t3_s, steer_s);
        let term = |tk: f64, sign: f64| {
            if tk <= 0.0 {
                0.0
            } else {
                sign * (tk - t3) * tk * tk / ((t1 - t2) * tr)
                    * (tr / tk).exp_m1()
                    * (-t_s / tk).exp()
            }
        };
        self.k_per_s
            * rudder_rad
            * (t_s - self.equivalent_lag_s() - tr / 2.0 + term(t1, 1.0) + term(t2, -1.0))
    }
}

/// Norrbin's P index (`docs/models.md` eq. 8): heading change per unit rudder
/// after one ship length, `P = K′ (1 − T′ + T′ e^{−1/T′})`.
///
/// ```
/// // K′ = 2, T′ = 2: 2 (1 − 2 + 2 e^{−0.5}) = 0.42612.
/// let p = fairway::model::manoeuvring::nomoto::norrbin_p(2.0, 2.0);
/// assert!((p - 0.426_123).abs() < 1e-6);
/// ```
pub fn norrbin_p(k_prime: f64, t_prime: f64) -> f64 {
    k_prime * (1.0 - t_prime + t_prime * (-1.0 / t_prime).exp())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_response_by_hand() {
        // K = 0.1 /s, δ = 0.2 rad, T = 10 s, after one T:
        // 0.1 · 0.2 · (1 − e⁻¹) = 0.012 642 411 177 rad/s.
        let m = FirstOrder {
            k_per_s: 0.1,
            t_s: 10.0,
        };
        let r = m.step_yaw_rate(0.2, 10.0);
        assert!((r - 0.012_642_411_177).abs() < 1e-12, "{r}");
        assert_eq!(m.step_yaw_rate(0.2, 0.0), 0.0);
    }

    /// RK4 on the second-order ODE with a ramped rudder, split at the end of
    /// the ramp (where `δ̇` jumps).
    fn integrate(m: &SecondOrder, rudder_rad: f64, steer_s: f64, until_s: f64) -> f64 {
        let rhs = |t: f64, s: [f64; 3]| {
            let (delta, delta_dot) = if t < steer_s {
                (rudder_rad * t / steer_s, rudder_rad / steer_s)
            } else {
                (rudder_rad, 0.0)
            };
            let [_, r, r_dot] = s;
            let r_ddot = (m.k_per_s * (delta + m.t3_s * delta_dot) - (m.t1_s + m.t2_s) * r_dot - r)
                / (m.t1_s * m.t2_s);
            [r, r_dot, r_ddot]
        };
        let mut s = [0.0; 3];
        let mut t = 0.0;
        for end in [steer_s, until_s] {
            let n = ((end - t) / 1e-3).ceil() as usize;
            let h = (end - t) / n as f64;
            for _ in 0..n {
                let add = |a: [f64; 3], k: [f64; 3], f: f64| {
                    [a[0] + f * k[0], a[1] + f * k[1], a[2] + f * k[2]]
                };
                let k1 = rhs(t, s);
                let k2 = rhs(t + h / 2.0, add(s, k1, h / 2.0));
                let k3 = rhs(t + h / 2.0, add(s, k2, h / 2.0));
                let k4 = rhs(t + h, add(s, k3, h));
                for i in 0..3 {
                    s[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
                }
                t += h;
            }
        }
        s[0]
    }

    #[test]
    fn closed_form_agrees_with_the_ode() {
        // Stated tolerance: 1e-5 of the heading (RK4 at h = 1 ms).
        let m = SecondOrder {
            k_per_s: 0.1,
            t1_s: 12.0,
            t2_s: 3.0,
            t3_s: 2.0,
        };
        for t_s in [8.0, 20.0, 50.0, 100.0] {
            let ode = integrate(&m, 0.2, 8.0, t_s);
            let closed = m.heading_after_ramp_rad(0.2, 8.0, t_s);
            assert!(
                (ode - closed).abs() <= 1e-5 * closed.abs().max(1e-3),
                "t {t_s}: {ode} vs {closed}"
            );
        }
    }

    #[test]
    fn lag_tends_to_t_plus_half_the_steering_time() {
        let m = SecondOrder {
            k_per_s: 0.05,
            t1_s: 20.0,
            t2_s: 4.0,
            t3_s: 3.0,
        };
        let (k_delta, steer_s) = (0.05 * 0.3, 15.0);
        let lag = |t: f64| t - m.heading_after_ramp_rad(0.3, steer_s, t) / k_delta;
        // T + t1/2 = 21 + 7.5 = 28.5 s. The slowest term decays as e^{−t/T1}
        // with coefficient (T1−T3)T1²/((T1−T2)t1)(e^{t1/T1} − 1) = 31.6 s, so
        // the gap is 31.6 e^{−t/20}: 0.0014 s at 200 s, 3e-12 s at 600 s.
        assert!((lag(200.0) - 28.5).abs() < 0.002);
        assert!((lag(600.0) - 28.5).abs() < 1e-9);
        assert!((lag(100.0) - 28.5).abs() > (lag(200.0) - 28.5).abs());
    }

    #[test]
    fn first_order_closed_form_by_hand() {
        // T = 10 s, K = 0.05 /s, δ0 = 0.2 ramped over 10 s: at t = 10 s,
        // φ = K δ0 (t − T − t1/2 + (T²/t1)(e − 1) e^{−1}) = 0.01 (10 − 15 + 10·0.632121)
        //   = 0.0132121 rad.
        let m = FirstOrder {
            k_per_s: 0.05,
            t_s: 10.0,
        }
        .as_second_order();
        assert!((m.heading_after_ramp_rad(0.2, 10.0, 10.0) - 0.013_212_1).abs() < 1e-7);
    }

    #[test]
    fn norrbin_tends_to_k_over_2t() {
        let p = norrbin_p(3.0, 50.0);
        assert!((p - 3.0 / 100.0).abs() < 3.0 / 100.0 * 0.01);
    }
}
