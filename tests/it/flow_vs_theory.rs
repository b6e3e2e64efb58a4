//! Measured flow against theory where theory is exact .
//!
//! Counting tolerance: a flow counted over a window of `T` hours is off by at
//! most one crossing per row or lane at each end of the window, so
//! `|measured − theory| ≤ (rows + 1)/T` ships/h is the stated tolerance for
//! the arrangements that should reproduce theory exactly.

use crate::common::Case;
use fairway::sim::run::{RunSummary, run};

fn summary(case: &Case) -> RunSummary {
    run(&case.scenario(), &mut |_, _| {}).summary
}

fn counting_tolerance(rows: u32, case: &Case) -> f64 {
    f64::from(rows + 1) / case.measure_h
}

#[test]
fn lanes_on_a_wide_fairway_give_the_lanes_capacity() {
    // 1 km wide, 25 m ships: 9 lanes, 9/201.40 m at 4.3047 m/s = 692.5 ships/h.
    let case = Case {
        length_m: 8000.0,
        ..Case::fixed(1000.0, "lanes")
    };
    let s = summary(&case);
    let tol = counting_tolerance(s.theory.lanes, &case);
    assert_eq!(s.theory.lanes, 9);
    assert!(
        (s.flow_ships_per_h - s.theory.lanes_ships_per_h).abs() <= tol,
        "lanes: {} vs {} ± {tol}",
        s.flow_ships_per_h,
        s.theory.lanes_ships_per_h
    );
    assert!(s.saturated);
    assert_eq!(s.intrusions, 0);
}

/// The densest staggered packing worked out apart from the code: 25 m ships,
/// r = 201.402 m, s = 110.771 m, V = 4.30472 m/s, bows kept s/2 from each
/// bank. Stretched by r/s, the bows lie in a band h = (W − s) r/s wide, as
/// discs of diameter d = r; k rows g = h/(k − 1) apart need a pitch
/// p = max(d, 2 √(d² − g²)) and rows two apart 2g ≥ d. The best k:
/// - W 250 m: h = 253.14 m, k = 2, p = d: 2/d · V · 3600 = 153.891 ships/h;
/// - W 400 m: h = 525.87 m, k = 4 (g = 175.29 m, p = d): 307.783 ships/h;
/// - W 1000 m: h = 1616.78 m, k = 10 (g = 179.64 m, p = d): 769.457 ships/h.
const STRIP_BY_HAND: [(f64, u32, f64); 3] = [
    (250.0, 2, 153.891),
    (400.0, 4, 307.783),
    (1000.0, 10, 769.457),
];

#[test]
fn lattice_reproduces_the_strip_packing_worked_out_by_hand() {
    for (width_m, rows, ships_per_h) in STRIP_BY_HAND {
        let case = Case {
            length_m: 8000.0,
            ..Case::fixed(width_m, "lattice")
        };
        let s = summary(&case);
        assert_eq!(s.theory.strip_rows, rows, "W = {width_m}");
        assert!(
            (s.theory.strip_ships_per_h - ships_per_h).abs() < 1e-3,
            "W = {width_m}"
        );
        let tol = counting_tolerance(rows, &case);
        assert!(
            (s.flow_ships_per_h - ships_per_h).abs() <= tol,
            "W = {width_m}: lattice {} vs {ships_per_h} by hand ± {tol}",
            s.flow_ships_per_h
        );
        assert!(s.flow_ships_per_h <= s.theory.strip_upper_bound_ships_per_h);
    }
}

#[test]
fn earliest_stays_below_the_strip_and_comes_close() {
    // A claim, not a fit: `earliest` reaches at least 90 % of the densest
    // staggered packing (measured 96.5 % at 250 m, 91.4 % at 1000 m).
    for width_m in [250.0, 1000.0] {
        let case = Case {
            length_m: 8000.0,
            ..Case::fixed(width_m, "earliest")
        };
        let s = summary(&case);
        let tol = counting_tolerance(s.theory.strip_rows, &case);
        assert!(
            s.flow_ships_per_h <= s.theory.strip_ships_per_h + tol,
            "W = {width_m}: earliest {} above strip {}",
            s.flow_ships_per_h,
            s.theory.strip_ships_per_h
        );
        assert!(
            s.ratio_to_strip >= 0.9,
            "W = {width_m}: earliest only {} of strip",
            s.ratio_to_strip
        );
    }
}

#[test]
fn random_entry_comes_out_lower() {
    for width_m in [250.0, 1000.0] {
        let earliest = summary(&Case::fixed(width_m, "earliest"));
        let random = summary(&Case::fixed(width_m, "random"));
        assert!(
            random.flow_ships_per_h < 0.8 * earliest.flow_ships_per_h,
            "W = {width_m}: random {} vs earliest {}",
            random.flow_ships_per_h,
            earliest.flow_ships_per_h
        );
    }
}

#[test]
fn results_do_not_depend_on_the_time_step() {
    // Stated tolerance: the counting tolerance of the window, (rows + 1)/T.
    for policy in ["earliest", "lanes", "lattice", "random"] {
        let fine = Case {
            dt_s: 0.5,
            ..Case::fixed(400.0, policy)
        };
        let coarse = Case {
            dt_s: 2.0,
            ..Case::fixed(400.0, policy)
        };
        let (a, b) = (summary(&fine), summary(&coarse));
        let tol = counting_tolerance(a.theory.strip_rows, &fine);
        assert!(
            (a.flow_ships_per_h - b.flow_ships_per_h).abs() <= tol,
            "{policy}: dt 0.5 → {} but dt 2 → {}",
            a.flow_ships_per_h,
            b.flow_ships_per_h
        );
        assert!(
            (a.packing_rs - b.packing_rs).abs() <= 0.02 * a.packing_rs,
            "{policy}"
        );
    }
}

#[test]
fn same_seed_same_result_other_seed_other_result() {
    let case = Case {
        lateral_speed_mps: 0.3,
        speed: r#"{ kind = "regression", residual_sd = 0.063 }"#.into(),
        ..Case::fixed(600.0, "random")
    };
    let strip_wall = |mut s: RunSummary| {
        s.wall_s = 0.0;
        s
    };
    let a = strip_wall(summary(&case));
    let b = strip_wall(summary(&case));
    assert_eq!(
        serde_json::to_string(&a).unwrap(),
        serde_json::to_string(&b).unwrap()
    );
    let other = strip_wall(summary(&Case { seed: 2, ..case }));
    assert_ne!(a.flow_ships_per_h, other.flow_ships_per_h);
}

#[test]
fn unsaturated_demand_is_flagged() {
    // 20 ships/h offered to a fairway that carries about 150: the queue
    // empties, and the run must say that its flow is not a capacity.
    let case = Case {
        demand: "kind = \"poisson\"\nships_per_h = 20".into(),
        ..Case::fixed(250.0, "earliest")
    };
    let s = summary(&case);
    assert!(!s.saturated);
    // Poisson at 20/h over 2 h: 40 expected, SD √40 ≈ 6.3.
    assert!(
        (s.flow_ships_per_h - 20.0).abs() < 4.0 * 40f64.sqrt() / 2.0,
        "{}",
        s.flow_ships_per_h
    );
}
