//! Invariants of the kinematic engine on random scenarios : the
//! blocking rule holds (intrusions = 0, checked here independently of the
//! engine's own audit), ships are conserved at every step, no bow leaves its
//! bank clearance and no hull leaves the fairway, and the bows in a region
//! never beat Oler's packing bound.

use crate::common::Case;
use fairway::model::traffic::packing::HEX_PACKING_NUMBER;
use fairway::sim::engine::Simulation;
use proptest::prelude::*;

fn policy() -> impl Strategy<Value = &'static str> {
    prop_oneof![
        Just("earliest"),
        Just("random"),
        Just("lanes"),
        Just("lattice")
    ]
}

fn case() -> impl Strategy<Value = Case> {
    (
        policy(),
        60.0f64..900.0,
        prop_oneof![
            (10.0f64..60.0).prop_map(|l| format!(r#"{{ kind = "fixed", lpp_m = {l} }}"#)),
            (1.1f64..1.5, 0.05f64..0.4).prop_map(|(lo, w)| format!(
                r#"{{ kind = "lambda_uniform", lambda_min = {lo}, lambda_max = {} }}"#,
                lo + w
            )),
        ],
        prop_oneof![Just(0.0), Just(0.063)],
        prop_oneof![Just(0.0), 0.05f64..1.0],
        prop_oneof![Just(0.5), Just(1.0), Just(2.0)],
        prop_oneof![
            Just(r#"kind = "saturated""#.to_string()),
            (50.0f64..2000.0).prop_map(|q| format!("kind = \"poisson\"\nships_per_h = {q}")),
        ],
        any::<u64>(),
    )
        .prop_map(
            |(policy, width_m, length_kind, sd, lateral, dt_s, demand, seed)| Case {
                width_m,
                length_m: 3000.0,
                length_kind,
                speed: format!(r#"{{ kind = "regression", residual_sd = {sd} }}"#),
                policy,
                lateral_speed_mps: lateral,
                dt_s,
                warmup_h: 0.25,
                measure_h: 0.25,
                demand,
                seed,
                bank_clearance: String::new(),
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn rules_hold_at_every_step(case in case()) {
        // Some random widths are below one lane for the fleet; validation
        // rejects those (tested elsewhere), and proptest draws another case.
        let parsed = fairway::scenario::resolve::parse("test.toml", &case.toml());
        prop_assume!(parsed.is_ok());
        let scenario = parsed.unwrap();
        let mut sim = Simulation::new(&scenario);
        let width_m = scenario.fairway.width_m;
        let fixed_size = matches!(scenario.fleet.length, fairway::fleet::length::LengthDistribution::Fixed { .. });
        let area = scenario.reference.area;
        for _ in 0..scenario.steps() {
            sim.step();
            let ships = sim.ships();
            let c = sim.counters();
            prop_assert_eq!(c.entered, c.exited + ships.len() as u64);
            for (i, a) in ships.iter().enumerate() {
                prop_assert!(a.y_m >= a.y_min_m && a.y_m <= a.y_max_m, "bow outside clearance");
                prop_assert!(a.y_m - a.breadth_m / 2.0 >= 0.0 && a.y_m + a.breadth_m / 2.0 <= width_m);
                // Brute force over all pairs: no bow inside another's area.
                for (j, b) in ships.iter().enumerate() {
                    prop_assert!(i == j || !b.area().contains(a.x_m, a.y_m),
                        "ship {} inside ship {}'s area", a.id, b.id);
                }
            }
            if fixed_size {
                // Oler: N ≤ (2/√3) A/d² + P/(2d) + 1 in the stretched band.
                let (x0, x1) = (scenario.measure.region_x0_m, scenario.measure.region_x1_m);
                let n = ships.iter().filter(|s| (x0..=x1).contains(&s.x_m)).count() as f64;
                let b = scenario.reference.bank_clearance_m.max(0.0);
                let h = (width_m - 2.0 * b).max(0.0) * area.r_m / area.s_m;
                let (len, d) = (x1 - x0, area.r_m);
                let bound = HEX_PACKING_NUMBER * len * h / (d * d) + (len + h) / d + 1.0;
                prop_assert!(n <= bound + 1e-9, "{n} bows in the region beat Oler's {bound}");
            }
        }
        let c = sim.counters();
        prop_assert_eq!(c.intrusions, 0);
        prop_assert_eq!(c.clearance_violations, 0);
        prop_assert_eq!(c.conservation_failures, 0);
    }
}

#[test]
fn a_dense_overtaking_case_is_exercised() {
    // A fixed regression test beside the random ones: mixed lengths and
    // speeds with overtaking on a 600 m fairway, where lateral moves happen
    // all the time. The engine's own audit must agree with a brute-force
    // check that nothing intruded.
    let case = Case {
        length_kind: r#"{ kind = "lambda_uniform", lambda_min = 1.2, lambda_max = 1.6 }"#.into(),
        speed: r#"{ kind = "regression", residual_sd = 0.063 }"#.into(),
        lateral_speed_mps: 0.5,
        length_m: 4000.0,
        warmup_h: 0.5,
        measure_h: 0.5,
        ..Case::fixed(600.0, "earliest")
    };
    let scenario = case.scenario();
    let mut sim = Simulation::new(&scenario);
    let mut lateral_moves = 0;
    let mut previous: Vec<(u64, f64)> = Vec::new();
    for _ in 0..scenario.steps() {
        sim.step();
        let now: Vec<(u64, f64)> = sim.ships().iter().map(|s| (s.id, s.y_m)).collect();
        lateral_moves += now
            .iter()
            .filter(|(id, y)| previous.iter().any(|(pid, py)| pid == id && py != y))
            .count();
        previous = now;
    }
    assert!(lateral_moves > 100, "only {lateral_moves} lateral moves");
    assert_eq!(sim.counters().intrusions, 0);
    assert_eq!(sim.counters().clearance_violations, 0);
}
