//! The escape of a ship under the Nomoto dynamics (`docs/simulator.md` §3,
//! "Dynamics"): the autopilot brings the heading back to 0 while the ship
//! brakes. Its lateral sweep bounds where the ship can be at the end of any
//! later step while it escapes, so the ships around it can plan on it.
//!
//! The heading on the escape does not depend on the speed (the K–T model is
//! in time), so at a constant speed `u` the bow's lateral offsets at the
//! step ends are `u G_j`, `G_j` the sums of `dt sin ψ̄` (ψ̄ the mid-step
//! heading) over the first `j` steps. Braking, the speed falls step by
//! step; by Abel's summation, a sum `Σ u_k g_k` with `u_k` non-increasing
//! and non-negative is `u_0` times a convex combination of 0 and the
//! partial sums, so the offsets stay within `u_0 [min(0, G), max(0, G)]`.

use crate::fleet::ship::Steering;
use crate::model::manoeuvring::nomoto::FirstOrder;
use crate::model::manoeuvring::path_following::AUTOPILOT_GAIN;

/// Largest rudder angle, rad: the 35° of the standard turning circle.
pub const MAX_RUDDER_RAD: f64 =
    crate::model::manoeuvring::manoeuvre::TURNING_RUDDER_DEG.to_radians();
/// Below this heading, yaw rate times `T` and rudder (all rad), a ship
/// ordered to heading 0 is set exactly to 0: it has escaped, and its sweep
/// ends. The lateral error is below `u T` times this, under a millimetre.
pub const SETTLED_RAD: f64 = 1e-6;
/// Time constants of the closed loop, `T + 1/(K G)` (the slow root of the
/// linear autopilot loop, `G` its gain), after which an escape that has
/// not settled counts as unbounded: a linear escape settles from 0.25 rad
/// in about 13 of them; fast ships at long steps, where the rate-limited
/// rudder swings for a while, in up to about 50.
pub const ESCAPE_TIME_CONSTANTS: f64 = 200.0;
/// Steps after which an escape that has not settled counts as unbounded,
/// whatever the time constants.
pub const MAX_ESCAPE_STEPS: usize = 100_000;
/// Heading beyond which an escape counts as unbounded, rad (45°): the
/// autopilot, rate-limited, can swing into a cycle instead of settling.
pub const MAX_ESCAPE_HEADING_RAD: f64 = std::f64::consts::FRAC_PI_4;

/// Steps an escape of a ship with these K–T constants may take.
fn escape_steps(st: &Steering, dt_s: f64) -> usize {
    let tau_s = st.t_s + 1.0 / (st.k_per_s * AUTOPILOT_GAIN);
    let steps = (ESCAPE_TIME_CONSTANTS * tau_s / dt_s).ceil();
    if steps.is_finite() && steps < MAX_ESCAPE_STEPS as f64 {
        steps as usize + 1
    } else {
        MAX_ESCAPE_STEPS
    }
}

/// One step of the autopilot and the K–T response: the rudder moves towards
/// `AUTOPILOT_GAIN (ψ_ordered − ψ − T r)` (within ±35°) at the rule's gear
/// rate, and the yaw rate follows [`FirstOrder::step`] with the rudder at
/// its mid-step value. Returns the new state (escape fields unchanged) and
/// the mid-step heading, rad.
pub fn autopilot_step(st: &Steering, ordered_heading_rad: f64, dt_s: f64) -> (Steering, f64) {
    let order = (AUTOPILOT_GAIN
        * (ordered_heading_rad - st.heading_rad - st.t_s * st.yaw_rate_per_s))
        .clamp(-MAX_RUDDER_RAD, MAX_RUDDER_RAD);
    let max_turn = crate::model::manoeuvring::steering::rule_rate_deg_per_s().to_radians() * dt_s;
    let rudder_rad = st.rudder_rad + (order - st.rudder_rad).clamp(-max_turn, max_turn);
    let response = FirstOrder {
        k_per_s: st.k_per_s,
        t_s: st.t_s,
    };
    let (yaw_rate_per_s, dpsi) =
        response.step(st.yaw_rate_per_s, 0.5 * (st.rudder_rad + rudder_rad), dt_s);
    let mid_rad = st.heading_rad + 0.5 * dpsi;
    let mut next = Steering {
        heading_rad: st.heading_rad + dpsi,
        yaw_rate_per_s,
        rudder_rad,
        ..*st
    };
    if ordered_heading_rad == 0.0 && settled(&next) {
        (next.heading_rad, next.yaw_rate_per_s, next.rudder_rad) = (0.0, 0.0, 0.0);
    }
    (next, mid_rad)
}

/// The bow's move over a step at `speed_mps` along the mid-step heading
/// `mid_rad`: `(along, across)`, m.
pub fn bow_step_m(speed_mps: f64, dt_s: f64, mid_rad: f64) -> (f64, f64) {
    let step_m = speed_mps * dt_s;
    (step_m * mid_rad.cos(), step_m * mid_rad.sin())
}

fn settled(st: &Steering) -> bool {
    st.heading_rad.abs() < SETTLED_RAD
        && (st.t_s * st.yaw_rate_per_s).abs() < SETTLED_RAD
        && st.rudder_rad.abs() < SETTLED_RAD
}

/// The sweep of an escape from one state, per unit speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sweep {
    /// Least partial sum `min(0, G_j)`, s (metres of offset per m/s).
    pub lo_s: f64,
    /// Greatest partial sum `max(0, G_j)`, s.
    pub hi_s: f64,
    /// Largest `|ψ|` at the state and at every step end and mid-step of the
    /// escape, rad.
    pub heading_rad: f64,
}

impl Sweep {
    /// The sweep of a ship at rest in heading, yaw and rudder: none.
    pub const NONE: Sweep = Sweep {
        lo_s: 0.0,
        hi_s: 0.0,
        heading_rad: 0.0,
    };
}

/// The escape's sweep from state `st` at steps of `dt_s`, or `None` if it
/// has not settled within [`ESCAPE_TIME_CONSTANTS`] (and
/// [`MAX_ESCAPE_STEPS`]), or turns beyond [`MAX_ESCAPE_HEADING_RAD`].
///
/// ```
/// use fairway::fleet::ship::Steering;
/// use fairway::sim::engine::escape::{escape_sweep, Sweep};
/// // Heading, yaw and rudder all 0: nothing to escape from.
/// let st = Steering { k_per_s: 0.1, t_s: 10.0, ..Steering::default() };
/// assert_eq!(escape_sweep(&st, 1.0), Some(Sweep::NONE));
/// // Turned 0.05 rad to port: the ship swings back but first runs on to
/// // port, by more than nothing and less than it would straight on for
/// // its time constant and the settling.
/// let turned = Steering { heading_rad: 0.05, ..st };
/// let s = escape_sweep(&turned, 1.0).unwrap();
/// assert!(s.hi_s > 0.0 && s.heading_rad == 0.05);
/// ```
pub fn escape_sweep(st: &Steering, dt_s: f64) -> Option<Sweep> {
    let mut sweep = Sweep {
        heading_rad: st.heading_rad.abs(),
        ..Sweep::NONE
    };
    let mut state = *st;
    let mut g_s = 0.0;
    for _ in 0..escape_steps(st, dt_s) {
        if state.heading_rad == 0.0 && state.yaw_rate_per_s == 0.0 && state.rudder_rad == 0.0 {
            return Some(sweep);
        }
        if sweep.heading_rad > MAX_ESCAPE_HEADING_RAD {
            return None;
        }
        let (next, mid_rad) = autopilot_step(&state, 0.0, dt_s);
        g_s += dt_s * mid_rad.sin();
        sweep.lo_s = sweep.lo_s.min(g_s);
        sweep.hi_s = sweep.hi_s.max(g_s);
        sweep.heading_rad = sweep
            .heading_rad
            .max(mid_rad.abs())
            .max(next.heading_rad.abs());
        state = next;
    }
    None
}

/// One step of the autopilot towards a heading, and the escape from where
/// it ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Turn {
    /// The state at the end of the step.
    pub next: Steering,
    /// The mid-step heading, rad.
    pub mid_rad: f64,
    /// The escape's sweep from `next` (`None`: unbounded).
    pub sweep: Option<Sweep>,
}

impl Turn {
    /// Ordering `ordered_heading_rad` from `st` for a step of `dt_s`.
    pub fn new(st: &Steering, ordered_heading_rad: f64, dt_s: f64) -> Self {
        let (next, mid_rad) = autopilot_step(st, ordered_heading_rad, dt_s);
        Turn {
            next,
            mid_rad,
            sweep: escape_sweep(&next, dt_s),
        }
    }
}

/// Where a ship may be across, and how far turned, on its escape: what the
/// ships around it plan on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reach {
    /// Lowest `y` of the bow, m.
    pub lo_m: f64,
    /// Highest `y` of the bow, m.
    pub hi_m: f64,
    /// How far the turn moves any point of its area ([`turn_spread_m`]).
    ///
    /// [`turn_spread_m`]: crate::blocking::rule::turn_spread_m
    pub spread_m: f64,
    /// `cos` of its largest heading: the least share of its speed that
    /// carries it along the fairway.
    pub along: f64,
}

impl Reach {
    /// The reach a ship holds ([`Steering`]'s escape fields).
    pub fn of(ship: &crate::fleet::ship::Ship) -> Reach {
        let st = &ship.steering;
        Reach::new(
            ship.y_m + st.escape_lo_m,
            ship.y_m + st.escape_hi_m,
            ship,
            st.escape_heading_rad,
        )
    }

    /// The reach of `ship`'s area over `lo_m..=hi_m` with headings up to
    /// `heading_rad`.
    pub fn new(lo_m: f64, hi_m: f64, ship: &crate::fleet::ship::Ship, heading_rad: f64) -> Reach {
        if heading_rad == 0.0 {
            return Reach {
                lo_m,
                hi_m,
                spread_m: 0.0,
                along: 1.0,
            };
        }
        Reach {
            lo_m,
            hi_m,
            spread_m: crate::blocking::rule::turn_spread_m(ship.r_m, ship.s_m, heading_rad),
            along: heading_rad.cos(),
        }
    }

    /// Least distance across between a bow in `self` and one in `other`.
    pub fn offset_m(&self, other: &Reach) -> f64 {
        (other.lo_m - self.hi_m)
            .max(self.lo_m - other.hi_m)
            .max(0.0)
    }

    /// Whether `self` lies within `other`, spread and heading included.
    pub fn within(&self, other: &Reach) -> bool {
        self.lo_m >= other.lo_m
            && self.hi_m <= other.hi_m
            && self.spread_m <= other.spread_m
            && self.along >= other.along
    }
}

/// The largest bow `x` that `follower`, anywhere in `f`, may reach behind
/// `leader`, anywhere in `l` ([`PlacedArea::max_follower_bow_x_swept_m`]).
///
/// [`PlacedArea::max_follower_bow_x_swept_m`]: crate::blocking::rule::PlacedArea::max_follower_bow_x_swept_m
pub fn swept_edge_m(
    leader: &crate::fleet::ship::Ship,
    l: &Reach,
    follower_s_m: f64,
    f: &Reach,
) -> f64 {
    leader
        .area()
        .max_follower_bow_x_swept_m(l.offset_m(f), follower_s_m, l.spread_m, f.spread_m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fleet::ship::Ship;
    use crate::model::frame::Heading;

    fn ship(x_m: f64, y_m: f64, r_m: f64, s_m: f64) -> Ship {
        Ship {
            id: 0,
            x_m,
            y_m,
            speed_mps: 4.0,
            desired_speed_mps: 5.0,
            lpp_m: 25.0,
            loa_m: 26.0,
            breadth_m: 5.0,
            r_m,
            s_m,
            y_min_m: 0.0,
            y_max_m: 1000.0,
            bank_clearance_m: 0.0,
            merge_y_m: None,
            entered_s: 0.0,
            steering: Steering {
                k_per_s: 0.2,
                t_s: 6.0,
                decel_mps2: 0.3,
                ..Steering::default()
            },
        }
    }

    #[test]
    fn a_swept_edge_by_hand() {
        // Leader r = 200, s = 100 at y = 500, turned up to 0.1 rad anywhere
        // in 500..520: spread 2 sin(0.05) 200 = 19.9917 m. A follower in
        // 440..450 is at least 50 m across; 50 − 19.9917 = 30.0083 m, depth
        // 200 √(1 − 0.300083²) = 190.7808, edge 1000 − 190.7808 − 19.9917.
        let leader = ship(1000.0, 500.0, 200.0, 100.0);
        let l = Reach::new(500.0, 520.0, &leader, 0.1);
        let follower = ship(700.0, 445.0, 200.0, 30.0);
        let f = Reach::new(440.0, 450.0, &follower, 0.0);
        assert_eq!(l.offset_m(&f), 50.0);
        assert_eq!(f.offset_m(&l), 50.0);
        let edge = swept_edge_m(&leader, &l, follower.s_m, &f);
        let spread = 2.0 * 0.05f64.sin() * 200.0;
        let depth = 200.0 * (1.0 - ((50.0 - spread) / 100.0f64).powi(2)).sqrt();
        assert!(
            (edge - (1000.0 - depth - spread - 1e-6)).abs() < 1e-9,
            "{edge}"
        );
        assert!((edge - 789.2257).abs() < 1e-4, "{edge}");
        // Overlapping reaches: the deepest point, r + spread behind.
        let g = Reach::new(505.0, 530.0, &follower, 0.0);
        assert_eq!(l.offset_m(&g), 0.0);
        assert!((swept_edge_m(&leader, &l, 30.0, &g) - (800.0 - spread - 1e-6)).abs() < 1e-9);
    }

    #[test]
    fn an_escape_settles_when_heading_yaw_and_rudder_are_small() {
        let st = Steering {
            k_per_s: 0.1,
            t_s: 10.0,
            ..Steering::default()
        };
        // Each of the three alone above 1e-6 rad keeps the ship unsettled.
        for (psi, r, delta) in [(1e-3, 0.0, 0.0), (0.0, 1e-4, 0.0), (0.0, 0.0, 1e-3)] {
            let (next, _) = autopilot_step(
                &Steering {
                    heading_rad: psi,
                    yaw_rate_per_s: r,
                    rudder_rad: delta,
                    ..st
                },
                0.0,
                1.0,
            );
            assert!(
                next.heading_rad != 0.0 || next.yaw_rate_per_s != 0.0 || next.rudder_rad != 0.0
            );
        }
        // All three tiny: set to 0 at once, but only when ordered to 0.
        let tiny = Steering {
            heading_rad: 1e-8,
            yaw_rate_per_s: 1e-10,
            rudder_rad: 1e-8,
            ..st
        };
        let (next, _) = autopilot_step(&tiny, 0.0, 1.0);
        assert_eq!(
            (next.heading_rad, next.yaw_rate_per_s, next.rudder_rad),
            (0.0, 0.0, 0.0)
        );
        let (next, _) = autopilot_step(&tiny, 0.1, 1.0);
        assert!(next.heading_rad != 0.0);
    }

    #[test]
    fn an_escape_may_take_two_hundred_loop_time_constants() {
        // K = 0.1/s, T = 10 s, gain 2: T + 1/(K G) = 15 s, so at 1 s steps
        // ⌈200 × 15⌉ + 1 = 3001 steps, and at 3 s steps 1001.
        let st = Steering {
            k_per_s: 0.1,
            t_s: 10.0,
            ..Steering::default()
        };
        assert_eq!(escape_steps(&st, 1.0), 3001);
        assert_eq!(escape_steps(&st, 3.0), 1001);
        // No gain (K = 0): no bound from the loop; the cap.
        let stuck = Steering { k_per_s: 0.0, ..st };
        assert_eq!(escape_steps(&stuck, 1.0), MAX_ESCAPE_STEPS);
        // A heading that swings past 45° is unbounded at once.
        let swung = Steering {
            heading_rad: 0.8,
            ..st
        };
        assert_eq!(escape_sweep(&swung, 1.0), None);
    }

    #[test]
    fn a_reach_lies_within_another_only_if_all_of_it_does() {
        let s = ship(0.0, 100.0, 200.0, 100.0);
        let outer = Reach::new(90.0, 110.0, &s, 0.1);
        assert!(Reach::new(95.0, 110.0, &s, 0.05).within(&outer));
        assert!(!Reach::new(89.0, 100.0, &s, 0.05).within(&outer));
        assert!(!Reach::new(95.0, 111.0, &s, 0.05).within(&outer));
        assert!(!Reach::new(95.0, 100.0, &s, 0.11).within(&outer));
        assert!(outer.within(&outer));
    }

    #[test]
    fn full_rudder_sails_the_manoeuvre_models_turning_circle() {
        // A 100 m ship at eq. 4's 12.47 kn with Table 2's fitted K′, T′,
        // stepped the engine's way (autopilot ordering far beyond its
        // heading, so the rudder runs to 35° at the rule's rate; bow along
        // the mid-step heading) at the manoeuvre model's 0.02 s: advance and
        // transfer at 90° and the tactical diameter at 180° are the model's
        // (`fairway manoeuvre --lpp 100`: 302.89, 165.47, 289.26 m).
        use crate::model::manoeuvring::manoeuvre::{self, DT_S, ManoeuvreShip};
        let fit = manoeuvre::fit_indices(100.0);
        let speed_mps = crate::model::units::kn_to_mps(
            crate::model::traffic::speed::regression_speed_kn(100.0),
        );
        let ship = ManoeuvreShip {
            lpp_m: 100.0,
            speed_mps,
            k_prime: fit.k_prime,
            t_prime: fit.t_prime,
            rudder_rate_deg_per_s: crate::model::manoeuvring::steering::rule_rate_deg_per_s(),
        };
        let model = ship.model();
        let mut st = Steering {
            k_per_s: model.k_per_s,
            t_s: model.t_s,
            ..Steering::default()
        };
        let (mut x, mut y) = (0.0f64, 0.0f64);
        let mut at = [(f64::NAN, f64::NAN); 2];
        for (i, target) in [std::f64::consts::FRAC_PI_2, std::f64::consts::PI]
            .into_iter()
            .enumerate()
        {
            while st.heading_rad < target {
                let (before, (x0, y0)) = (st.heading_rad, (x, y));
                let (next, mid) = autopilot_step(&st, 1e3, DT_S);
                let (dx, dy) = bow_step_m(speed_mps, DT_S, mid);
                (x, y, st) = (x + dx, y + dy, next);
                if st.heading_rad >= target {
                    let f = (target - before) / (st.heading_rad - before);
                    at[i] = (x0 + f * dx, y0 + f * dy);
                }
            }
        }
        let circle = manoeuvre::turning_circle(&ship, 35.0);
        assert_eq!(st.rudder_rad, MAX_RUDDER_RAD);
        assert!(
            (at[0].0 - circle.advance_m).abs() < 1e-9,
            "{at:?} {circle:?}"
        );
        assert!((at[0].1 - circle.transfer_m).abs() < 1e-9);
        assert!((at[1].1 - circle.tactical_diameter_m).abs() < 1e-9);
        assert!((circle.advance_m - 302.89).abs() < 0.01, "{circle:?}");
        assert!((circle.transfer_m - 165.47).abs() < 0.01);
        assert!((circle.tactical_diameter_m - 289.26).abs() < 0.01);
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(2000))]
        #[test]
        fn a_bow_behind_the_swept_edge_is_in_no_turned_area(
            r_m in 20.0..400.0f64, s_m in 10.0..200.0f64, own_s_m in 10.0..200.0f64,
            ly in 0.0..1.0f64, lw in 0.0..60.0f64, fy in -1.0..1.0f64, fw in 0.0..60.0f64,
            lh in 0.0..0.3f64, fh in 0.0..0.3f64,
            at_l in 0.0..1.0f64, psi_l in -1.0..1.0f64, at_f in 0.0..1.0f64, psi_f in -1.0..1.0f64,
            back_m in 0.0..30.0f64,
        ) {
            // The leader anywhere in its reach, turned by up to lh; the
            // follower anywhere in its own, turned by up to fh, its bow at
            // the swept edge or behind: neither bow in the other's area.
            let leader = ship(1000.0, 500.0, r_m, s_m);
            let l = Reach::new(500.0 + ly * 10.0, 500.0 + ly * 10.0 + lw, &leader, lh);
            let follower = ship(0.0, 0.0, r_m * 0.8, own_s_m);
            let f_lo = 500.0 + fy * (s_m + own_s_m + 100.0);
            let f = Reach::new(f_lo, f_lo + fw, &follower, fh);
            let edge = swept_edge_m(&leader, &l, own_s_m, &f);
            let (ly_m, lpsi) = (l.lo_m + at_l * (l.hi_m - l.lo_m), psi_l * lh);
            let (fy_m, fpsi) = (f.lo_m + at_f * (f.hi_m - f.lo_m), psi_f * fh);
            // No edge: the follower may be anywhere along, ahead included.
            let fx_m = if edge.is_finite() { edge - back_m } else { 1100.0 - 20.0 * back_m };
            let lead_area = crate::blocking::rule::PlacedArea { y_m: ly_m, ..leader.area() };
            proptest::prop_assert!(!lead_area.contains_turned(fx_m, fy_m, Heading::from_rad(lpsi)));
            let own = crate::blocking::rule::PlacedArea { x_m: fx_m, y_m: fy_m, r_m: follower.r_m, s_m: own_s_m };
            proptest::prop_assert!(!own.contains_turned(1000.0, ly_m, Heading::from_rad(fpsi)));
        }

        #[test]
        fn braking_on_the_escape_keeps_the_bow_within_its_sweep(
            orders in proptest::collection::vec(-0.25..0.25f64, 0..80),
            k in 0.02..0.5f64, t in 2.0..60.0f64, dt in 0.5..3.0f64,
            u0 in 0.5..8.0f64, brakes in proptest::collection::vec(0.0..1.0f64, 1..400),
        ) {
            // From a state the autopilot reaches from rest under the given
            // heading orders, the bow's offsets on the escape at any
            // non-increasing speeds from u0 stay within u0 [lo, hi]; at u0
            // throughout they reach both ends. (A state whose escape does
            // not settle is refused by the engine; none is drawn here.)
            let mut st = Steering { k_per_s: k, t_s: t, ..Steering::default() };
            for &o in &orders {
                st = autopilot_step(&st, o, dt).0;
            }
            let sweep = escape_sweep(&st, dt);
            proptest::prop_assume!(sweep.is_some());
            let sweep = sweep.unwrap();
            let (mut state, mut y, mut u, mut y_const) = (st, 0.0f64, u0, 0.0f64);
            let (mut lo, mut hi) = (0.0f64, 0.0f64);
            for (n, b) in (0..MAX_ESCAPE_STEPS).zip(brakes.iter().cycle()) {
                if state.heading_rad == 0.0 && state.yaw_rate_per_s == 0.0 && state.rudder_rad == 0.0 {
                    break;
                }
                let (next, mid) = autopilot_step(&state, 0.0, dt);
                y += u * dt * mid.sin();
                y_const += u0 * dt * mid.sin();
                (lo, hi) = (lo.min(y_const), hi.max(y_const));
                let tol = 1e-9 * (1.0 + n as f64);
                proptest::prop_assert!(y >= u0 * sweep.lo_s - tol && y <= u0 * sweep.hi_s + tol);
                proptest::prop_assert!(mid.abs() <= sweep.heading_rad && next.heading_rad.abs() <= sweep.heading_rad);
                u *= b;
                state = next;
            }
            proptest::prop_assert!((lo - u0 * sweep.lo_s).abs() < 1e-9 && (hi - u0 * sweep.hi_s).abs() < 1e-9);
        }
    }
}
