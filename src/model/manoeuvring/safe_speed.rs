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

/// A follower `gap_m` behind the area edge of a leader, both able to brake
/// at bounded rates, in the engine's steps of `dt_s` (or with `dt_s` as a
/// reaction time): the situation every safe speed below is computed for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pursuit {
    /// From the follower's bow to the leader's area edge, m.
    pub gap_m: f64,
    /// The leader's speed, m/s.
    pub leader_speed_mps: f64,
    /// The leader's largest deceleration, m/s².
    pub leader_decel_mps2: f64,
    /// The follower's largest deceleration, m/s².
    pub decel_mps2: f64,
    /// The step (the follower's reaction time), s.
    pub dt_s: f64,
}

impl Pursuit {
    /// The largest speed from which the follower can still stop behind the
    /// edge when the leader brakes from its speed at its rate, braking
    /// itself after `dt_s`: `u dt + u²/(2a) = gap + u_l²/(2 a_l)` (Gipps'
    /// safe speed).
    ///
    /// ```
    /// use fairway::model::manoeuvring::safe_speed::Pursuit;
    /// // Gap 100 m to a stopped leader, a = 0.5 m/s², dt = 0: u = √(2 a gap)
    /// // = 10 m/s. With dt = 2 s: u = a (−dt + √(dt² + 2 gap/a)) = 9.0499 m/s.
    /// let p = Pursuit { gap_m: 100.0, leader_speed_mps: 0.0, leader_decel_mps2: 1.0, decel_mps2: 0.5, dt_s: 0.0 };
    /// assert!((p.gipps_mps() - 10.0).abs() < 1e-12);
    /// assert!((Pursuit { dt_s: 2.0, ..p }.gipps_mps() - 9.049876).abs() < 1e-6);
    /// // A leader at 4 m/s braking at 0.5 m/s² adds 16 m of reserve.
    /// let moving = Pursuit { leader_speed_mps: 4.0, leader_decel_mps2: 0.5, ..p };
    /// assert!((moving.gipps_mps() - 116f64.sqrt()).abs() < 1e-12);
    /// ```
    pub fn gipps_mps(&self) -> f64 {
        let u_l = self.leader_speed_mps;
        let reserve = self.gap_m + u_l * u_l / (2.0 * self.leader_decel_mps2);
        if reserve <= 0.0 {
            return 0.0;
        }
        let (a, dt) = (self.decel_mps2, self.dt_s);
        a * (-dt + (dt * dt + 2.0 * reserve / a).sqrt())
    }

    /// [`Pursuit::gipps_mps`] in steps: the follower's new speed holds over
    /// the step (the reaction time is the step), and the leader, which has
    /// already moved this step, brakes from the next in steps of `a_l dt`,
    /// holding each speed for a step; it then runs on for at least
    /// `u_l²/(2 a_l) − u_l dt/2` (the sum `dt Σ (u_l − k a_l dt)` over the
    /// steps until it stops), so the gap is shortened by `u_l dt/2`.
    ///
    /// ```
    /// use fairway::model::manoeuvring::safe_speed::Pursuit;
    /// // Gap 100 m, leader at 4 m/s, dt = 1 s: as a gap of 98 m.
    /// let p = Pursuit { gap_m: 100.0, leader_speed_mps: 4.0, leader_decel_mps2: 0.5, decel_mps2: 0.5, dt_s: 1.0 };
    /// assert_eq!(p.stepped_gipps_mps(), Pursuit { gap_m: 98.0, ..p }.gipps_mps());
    /// ```
    pub fn stepped_gipps_mps(&self) -> f64 {
        Pursuit {
            gap_m: self.gap_m - 0.5 * self.leader_speed_mps * self.dt_s,
            ..*self
        }
        .gipps_mps()
    }

    /// The rate at which the gap closes between the follower's and the
    /// leader's braking, per step, where the follower brakes harder
    /// (`c = (a − a_l) dt`); `None` otherwise.
    fn closing_mps(&self) -> Option<f64> {
        (self.decel_mps2 > self.leader_decel_mps2)
            .then_some((self.decel_mps2 - self.leader_decel_mps2) * self.dt_s)
    }

    /// The largest speed the follower may hold over the next step such that
    /// braking from the step after (by `a dt` a step) keeps it behind the
    /// edge at the end of every step, however the leader, which has already
    /// moved this step, moves short of braking harder than it can
    /// (`docs/simulator.md` §3 "Dynamics"). The least of:
    ///
    /// 1. the edge this step: `u dt ≤ gap`;
    /// 2. the stops: [`Pursuit::stepped_gipps_mps`];
    /// 3. the closing in between, where the follower brakes harder than the
    ///    leader (`a > a_l`): with both braking, the gap after `n` more
    ///    steps is `gap − u dt + dt (n Δ + c n(n+1)/2)`, `Δ = u_l − u`,
    ///    `c = (a − a_l) dt`, whose least value over `n` is at least
    ///    `gap − u dt − dt (u − u_l − c/2)²/(2c)`; it is `≥ 0` for
    ///    `u ≤ u_l + c/2 + c(√(1 + 2h/c) − 1)`, `h = gap/dt − u_l − c/2`
    ///    (when `h < 0`, a speed above `u_l + c/2` already fails 1).
    ///
    /// ```
    /// use fairway::model::manoeuvring::safe_speed::Pursuit;
    /// // Gap 10 m behind a leader at 4 m/s, dt = 1 s, a = 0.3, a_l = 0.05 m/s²:
    /// // 1 allows 10 m/s, 2 (Gipps) 0.3 (−1 + √(1 + 2 (10 − 2 + 160)/0.3)) =
    /// // 9.7444 m/s, but the closing limits it: c = 0.25, h = 10 − 4 − 0.125 =
    /// // 5.875, u = 4.125 + 0.25 (√48 − 1) = 5.6071 m/s.
    /// let p = Pursuit { gap_m: 10.0, leader_speed_mps: 4.0, leader_decel_mps2: 0.05, decel_mps2: 0.3, dt_s: 1.0 };
    /// assert!((p.stepped_gipps_mps() - 9.7444).abs() < 1e-4);
    /// assert!((p.no_overrun_mps() - 5.6071).abs() < 1e-4);
    /// // A follower braking no harder than its leader: only 1 and 2 apply.
    /// let even = Pursuit { leader_decel_mps2: 0.3, ..p };
    /// assert_eq!(even.no_overrun_mps(), even.stepped_gipps_mps().min(10.0));
    /// ```
    pub fn no_overrun_mps(&self) -> f64 {
        let u_l = self.leader_speed_mps;
        let within_edge = self.gap_m / self.dt_s;
        let mut u = within_edge.min(self.stepped_gipps_mps());
        if let Some(c) = self.closing_mps() {
            let h = within_edge - u_l - 0.5 * c;
            if h >= 0.0 {
                u = u.min(u_l + 0.5 * c + c * ((1.0 + 2.0 * h / c).sqrt() - 1.0));
            }
        }
        u.max(0.0)
    }

    /// The largest speed a follower that has just moved (an entering ship,
    /// placed at the end of its step) may have such that braking from the
    /// next step (its speed falling by `a dt` a step) keeps it behind the
    /// edge at the end of every step, however the leader moves short of
    /// braking harder than it can. The least of:
    ///
    /// 1. the stops: braking in steps it runs on at most `(u − a dt/2)²/(2a)`,
    ///    the leader at least `u_l²/(2 a_l) − u_l dt/2`, so
    ///    `u ≤ a dt/2 + √(2 a R)` with `R = gap + u_l²/(2 a_l) − u_l dt/2`
    ///    (0 when `R < 0`);
    /// 2. the closing in between, where `a > a_l`: the gap after `n` steps,
    ///    `gap + dt (n Δ + c n(n+1)/2)` (as in [`Pursuit::no_overrun_mps`]),
    ///    stays `≥ 0` for `u ≤ u_l + c/2 + √(2 c gap/dt)`.
    ///
    /// ```
    /// use fairway::model::manoeuvring::safe_speed::Pursuit;
    /// // Gap 0 behind a leader at 4 m/s, a = a_l = 0.1 m/s², dt = 1 s:
    /// // R = 80 − 2 = 78 m, u = 0.05 + √15.6 = 3.9997 m/s.
    /// let p = Pursuit { gap_m: 0.0, leader_speed_mps: 4.0, leader_decel_mps2: 0.1, decel_mps2: 0.1, dt_s: 1.0 };
    /// assert!((p.moved_safe_mps() - 3.9997).abs() < 1e-4);
    /// // Braking harder (a = 0.3): c = 0.2, the closing allows only 4.1 m/s.
    /// assert!((Pursuit { decel_mps2: 0.3, ..p }.moved_safe_mps() - 4.1).abs() < 1e-12);
    /// ```
    pub fn moved_safe_mps(&self) -> f64 {
        let (u_l, a, dt) = (self.leader_speed_mps, self.decel_mps2, self.dt_s);
        let reserve_m = self.gap_m + u_l * u_l / (2.0 * self.leader_decel_mps2) - 0.5 * u_l * dt;
        if reserve_m < 0.0 || self.gap_m < 0.0 {
            return 0.0;
        }
        let mut u = 0.5 * a * dt + (2.0 * a * reserve_m).sqrt();
        if let Some(c) = self.closing_mps() {
            u = u.min(u_l + 0.5 * c + (2.0 * c * self.gap_m / dt).sqrt());
        }
        u
    }

    /// The least gap (ignoring `gap_m`) at which a follower that has just
    /// moved may have `speed_mps`, by [`Pursuit::moved_safe_mps`]: the
    /// largest of 0, the stops' `(u − a dt/2)²/(2a) − u_l²/(2 a_l) + u_l dt/2`
    /// (`u − a dt/2` taken as 0 below 0) and, where the follower brakes
    /// harder, the closing's `dt (u − u_l − c/2)²/(2c)` (likewise).
    ///
    /// ```
    /// use fairway::model::manoeuvring::safe_speed::Pursuit;
    /// // Behind a leader at 4 m/s braking at 0.1 m/s², dt = 1 s, to hold
    /// // 4 m/s itself braking at 0.05 m/s²: (3.975²/0.1) − 80 + 2 = 80.006 m.
    /// let p = Pursuit { gap_m: 0.0, leader_speed_mps: 4.0, leader_decel_mps2: 0.1, decel_mps2: 0.05, dt_s: 1.0 };
    /// let gap_m = p.moved_safe_gap_m(4.0);
    /// assert!((gap_m - 80.00625).abs() < 1e-9);
    /// assert!((Pursuit { gap_m, ..p }.moved_safe_mps() - 4.0).abs() < 1e-12);
    /// ```
    pub fn moved_safe_gap_m(&self, speed_mps: f64) -> f64 {
        let (u, u_l, a, dt) = (speed_mps, self.leader_speed_mps, self.decel_mps2, self.dt_s);
        let braked = (u - 0.5 * a * dt).max(0.0);
        let mut gap_m = braked * braked / (2.0 * a) - u_l * u_l / (2.0 * self.leader_decel_mps2)
            + 0.5 * u_l * dt;
        if let Some(c) = self.closing_mps() {
            let over = (u - u_l - 0.5 * c).max(0.0);
            gap_m = gap_m.max(dt * over * over / (2.0 * c));
        }
        let mut gap_m = gap_m.max(0.0);
        // Where the follower stops within its first step (`u ≤ a dt/2`),
        // this gap leaves `moved_safe_mps`'s reserve exactly 0, which
        // rounding may put a few units in the last place below: up to them.
        for _ in 0..16 {
            if (Pursuit { gap_m, ..*self }).moved_safe_mps() >= u * (1.0 - 1e-12) {
                break;
            }
            gap_m = gap_m.next_up();
        }
        gap_m
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pursuit(gap_m: f64, u_l: f64, a_l: f64, a: f64, dt: f64) -> Pursuit {
        Pursuit {
            gap_m,
            leader_speed_mps: u_l,
            leader_decel_mps2: a_l,
            decel_mps2: a,
            dt_s: dt,
        }
    }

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
        fn a_ship_moving_at_its_safe_speed_never_passes_the_edge(
            gap_m in 0.0..300.0f64,
            u_l in 0.0..8.0f64,
            a_l in 0.02..1.0f64,
            a in 0.02..1.0f64,
            dt in 0.2..5.0f64,
        ) {
            // As a ship one step back about to hold u: the gap with u dt added.
            let u = pursuit(gap_m, u_l, a_l, a, dt).moved_safe_mps();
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
            let u = pursuit(gap_m, u_l, a_l, a, dt).no_overrun_mps();
            proptest::prop_assert!(least_gap_m(gap_m, u_l, a_l, u, a, dt) >= -1e-9 * (1.0 + gap_m));
        }

        #[test]
        fn the_moved_safe_gap_is_the_least_that_allows_the_speed(
            u in 0.01..8.0f64,
            u_l in 0.0..8.0f64,
            a_l in 0.02..1.0f64,
            a in 0.02..1.0f64,
            dt in 0.2..5.0f64,
        ) {
            let p = pursuit(0.0, u_l, a_l, a, dt);
            let gap_m = p.moved_safe_gap_m(u);
            proptest::prop_assert!(gap_m >= 0.0);
            let at = Pursuit { gap_m, ..p }.moved_safe_mps();
            proptest::prop_assert!(at >= u * (1.0 - 1e-12), "{at} < {u} at {gap_m} m");
            if gap_m > 0.0 {
                let short = Pursuit { gap_m: gap_m - 1e-6 * (1.0 + gap_m), ..p }.moved_safe_mps();
                proptest::prop_assert!(short < u, "{short} ≥ {u} short of {gap_m} m");
            }
        }
    }

    #[test]
    fn the_moved_safe_gap_allows_a_crawl_that_stops_in_one_step() {
        // u = 0.01 m/s ≤ a dt/2 = 0.045 m/s: the gap is u_l dt/2 − u_l²/(2 a_l)
        // = 3.5267 − 1.4583 = 2.0683 m, where the reserve is 0 and the safe
        // speed a dt/2 = 0.0454 m/s; rounding once left it just below 0.
        let p = pursuit(
            0.0,
            1.553767991683988,
            0.8277209711327588,
            0.02,
            4.539519214194201,
        );
        let gap_m = p.moved_safe_gap_m(0.01);
        assert!((gap_m - 2.068341).abs() < 1e-6, "{gap_m}");
        let at = Pursuit { gap_m, ..p }.moved_safe_mps();
        assert!(at >= 0.01, "{at}");
        // a dt/2, plus √(2 a R) of the reserve R left: at most the 16 units
        // in the last place the gap may be stepped up by, of u_l dt/2.
        let ulps_m = 16.0 * f64::EPSILON * (0.5 * 1.553767991683988 * 4.539519214194201);
        let most = (2.0 * 0.02 * ulps_m).sqrt();
        let over = at - 0.5 * 0.02 * 4.539519214194201;
        assert!((0.0..=most).contains(&over), "{over} beyond {most}");
    }

    #[test]
    fn the_speed_of_a_ship_that_has_just_moved_by_hand() {
        // Leader at 4 m/s, dt = 1 s. Gap 0, a = a_l = 0.1 m/s²: R = 80 − 2
        // = 78 m, u = 0.05 + √15.6 = 3.99975 m/s; braking harder (a = 0.3)
        // the closing allows 4 + 0.1 + 0 = 4.1 m/s.
        let p = pursuit(0.0, 4.0, 0.1, 0.1, 1.0);
        assert!((p.moved_safe_mps() - (0.05 + 15.6f64.sqrt())).abs() < 1e-12);
        assert!(
            (Pursuit {
                decel_mps2: 0.3,
                ..p
            }
            .moved_safe_mps()
                - 4.1)
                .abs()
                < 1e-12
        );
        // Equal decelerations and a gap of 10 m: no closing limit, so faster
        // than the leader, 0.05 + √(0.2 · 88) = 4.245 24 m/s.
        let v = Pursuit { gap_m: 10.0, ..p }.moved_safe_mps();
        assert!((v - (0.05 + 17.6f64.sqrt())).abs() < 1e-12, "{v}");
        // A leader that stops within half a step of speed (R < 0), or a bow
        // already past the edge: stop.
        assert_eq!(pursuit(0.0, 4.0, 100.0, 0.1, 1.0).moved_safe_mps(), 0.0);
        assert_eq!(pursuit(-1.0, 4.0, 0.1, 0.3, 1.0).moved_safe_mps(), 0.0);
    }

    #[test]
    fn a_moving_leader_adds_its_stopping_distance_by_hand() {
        // Gap 50 m, leader at 5 m/s braking at 1 m/s² (12.5 m to stop),
        // own braking 0.25 m/s², no reaction time: v = √(2 · 0.25 · 62.5)
        // = 5.590 17 m/s.
        let v = pursuit(50.0, 5.0, 1.0, 0.25, 0.0).gipps_mps();
        assert!((v - 5.590_17).abs() < 1e-5, "{v}");
        // With a reaction time of 1 s: a (−τ + √(τ² + 2R/a)) =
        // 0.25 (−1 + √501) = 5.345 76 m/s.
        let v = pursuit(50.0, 5.0, 1.0, 0.25, 1.0).gipps_mps();
        assert!((v - 5.345_76).abs() < 1e-5, "{v}");
    }
}
