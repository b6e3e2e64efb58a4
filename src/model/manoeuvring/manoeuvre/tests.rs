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
