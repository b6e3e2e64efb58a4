//! Ferries crossing the fairway: a give-way ferry's waits follow Tanner's
//! eq. G2 in a one-lane Poisson flow, with the critical gap the geometry
//! gives by hand; stand-on ferries cost the Keihin flow what eq. G3 says
//! and never wait; give-way ferries leave a saturated flow alone; the rule
//! and the banks hold under proptest; bad crossings are refused by key.

use fairway::scenario::Scenario;
use fairway::scenario::resolve::parse;
use fairway::sim::run::{RunOutput, run};
use proptest::prelude::*;

/// A one-lane fairway (`W = s`) of 25 m ships at `ships_per_h` Poisson,
/// 6 km long, crossed at 3 km by 30 m ferries at 10 kn that give way, one
/// every 20 minutes, for `measure_h` hours.
fn one_lane(ships_per_h: f64, seed: u64, measure_h: f64) -> Scenario {
    let text = format!(
        r#"name = "one-lane-crossing"
seed = {seed}

[fairway]
width_over_s = 1.0
length_m = 6000.0

[fleet]
length = {{ kind = "fixed", lpp_m = 25.0 }}
speed = {{ kind = "regression", residual_sd = 0.0 }}

[blocking]
speed_exponent = 0.0

[demand]
kind = "poisson"
ships_per_h = {ships_per_h}

[behaviour]
lateral_speed_mps = 0.0

[time]
dt_s = 1.0
warmup_h = 1.0
measure_h = {measure_h}

[[traffic.crossing]]
chainage_m = 3000.0
lpp_m = 30.0
speed_kn = 10.0
headway_s = 1200.0
"#
    );
    parse("one-lane", &text).unwrap_or_else(|e| panic!("{e}"))
}

const KEIHIN: &str = "scenarios/keihin-canal.toml";

/// The Keihin fairway with `crossing` (a `[[traffic.crossing]]` body)
/// appended, and `sets` applied.
fn keihin_with(crossing: &str, sets: &[&str]) -> Scenario {
    let mut text = std::fs::read_to_string(KEIHIN).unwrap();
    if !crossing.is_empty() {
        text.push_str("\n[[traffic.crossing]]\n");
        text.push_str(crossing);
    }
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let text = fairway::scenario::overrides::apply(&text, &sets).unwrap();
    parse(KEIHIN, &text).unwrap_or_else(|e| panic!("{e}"))
}

fn ferry(out: &RunOutput) -> &fairway::sim::run::crossing::FerrySummary {
    &out.summary.ferries[0]
}

#[test]
fn give_way_waits_follow_tanner_in_a_one_lane_poisson_flow() {
    // C = 76.9 ships/h (one row of 25 m ships): utilisations 0.2, 0.4, 0.6.
    for (q, seed) in [(15.4, 1), (30.8, 2), (46.1, 3)] {
        let out = run(&one_lane(q, seed, 300.0), &mut |_, _| {});
        let f = ferry(&out);
        assert_eq!(f.intrusions, 0);
        assert_eq!(out.summary.intrusions, 0);
        assert!(f.departures >= 890, "{f:?}");
        let wait = f.wait_mean_s.unwrap();
        let tanner = f.theory_wait_tanner_s.unwrap();
        let adams = f.theory_wait_adams_s.unwrap();
        assert!(
            (wait / tanner - 1.0).abs() <= 0.15,
            "q {q}: wait {wait:.1} s against Tanner's {tanner:.1} s (Adams {adams:.1} s)"
        );
        // The main ships queue for the line 46.8 s apart (3600/76.9):
        // Tanner's bunching makes gaps rarer than Adams' Poisson stream.
        assert!(
            (f.min_headway_s - 3600.0 / 76.9).abs() < 0.1,
            "{}",
            f.min_headway_s
        );
        assert!(tanner > adams, "{tanner} {adams}");
        // By hand (docs/simulator.md §7.9): the ship before must be a whole
        // r = 201.40 m past the line at 4.3047 m/s, 46.79 s, as it might stop
        // there; the ship after may reach the ferry's area (s = 131.48 m)
        // at the earliest when the ferry, 29 s after leaving, has its hull
        // clear: 57.36 s. τ = 104.15 s: no ferry crosses in less, and where
        // headways near it are common (at 0.6) one crosses within a step
        // of 1 s of it. (At lower flows the shortest headway taken lies
        // further above τ: headways near it are rare.)
        let tau = f.critical_gap_s.unwrap();
        assert!(tau >= 104.14, "τ {tau}");
        if q > 40.0 {
            assert!(tau <= 105.2, "τ {tau}");
        }
        // Give way: the main flow is the same as without the crossing.
        assert_eq!(
            f.main_flow_without_ships_per_h,
            Some(out.summary.flow_ships_per_h)
        );
    }
}

#[test]
fn stand_on_ferries_cost_the_keihin_flow_what_eq_g3_says_and_never_wait() {
    let out = run(
        &keihin_with(
            "chainage_m = 2500.0\nlpp_m = 30.0\nspeed_kn = 10.0\nheadway_s = 900.0\npriority = \"stand_on\"\n",
            &[],
        ),
        &mut |_, _| {},
    );
    let f = ferry(&out);
    assert_eq!(f.departures, 8, "{f:?}");
    assert_eq!(f.wait_max_s, Some(0.0));
    assert_eq!(out.summary.intrusions, 0);
    let without = f.main_flow_without_ships_per_h.unwrap();
    let plain = run(&keihin_with("", &[]), &mut |_, _| {});
    assert_eq!(without, plain.summary.flow_ships_per_h);
    // Eq. G3 by hand from the closures measured: 4 an hour.
    let closed_s = f.line_closed_s_mean.unwrap();
    let g3 = without * (1.0 - 4.0 * closed_s / 3600.0);
    assert!((f.theory_main_flow_ships_per_h.unwrap() - g3).abs() < 1e-9);
    let ratio = out.summary.flow_ships_per_h / g3;
    assert!(
        (0.95..=1.05).contains(&ratio),
        "{} ships/h against C (1 − n t_b) = {g3:.1} ({ratio:.3})",
        out.summary.flow_ships_per_h
    );
    // The line closes the lead a ship past it needs to clear the ferry's
    // path, (s + max(s, r))/V = (131.48 + 201.40)/4.3047 = 77.3 s, before
    // the ferry leaves, and opens when its hull has left the fairway,
    // (250 + 33.33)/5.1444 = 55.1 s after: 132 s at 1 s steps.
    assert!((131.0..=134.0).contains(&closed_s), "{closed_s}");
}

#[test]
fn give_way_ferries_leave_a_saturated_flow_alone() {
    let crossing = "chainage_m = 2500.0\nlpp_m = 30.0\nspeed_kn = 10.0\nships_per_h = 4.0\n";
    let flows: Vec<(f64, f64)> = (1..=3)
        .map(|seed| {
            let seed = format!("seed={seed}");
            let with = run(&keihin_with(crossing, &[&seed]), &mut |_, _| {});
            let plain = run(&keihin_with("", &[&seed]), &mut |_, _| {});
            assert_eq!(with.summary.intrusions, 0);
            (
                with.summary.flow_ships_per_h,
                plain.summary.flow_ships_per_h,
            )
        })
        .collect();
    let plain: Vec<f64> = flows.iter().map(|f| f.1).collect();
    let noise = plain.iter().cloned().fold(f64::MIN, f64::max)
        - plain.iter().cloned().fold(f64::MAX, f64::min);
    for (with, without) in flows {
        assert!(
            (with - without).abs() <= noise,
            "{with} against {without} (seeds spread {noise})"
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 10, ..ProptestConfig::default() })]

    /// Wherever the crossing lies, one way or two, whatever the ferry,
    /// its priority, its bank, the traffic and the dynamics: no intrusion between ferries
    /// and main ships, every ship inside its banks, ships conserved.
    #[test]
    fn ferries_keep_the_rule_and_the_banks(
        two_way in proptest::bool::ANY,
        stand_on in proptest::bool::ANY,
        chainage_m in 1500.0f64..3500.0,
        lpp_m in 15.0f64..60.0,
        speed_kn in 6.0f64..16.0,
        headway_s in 120.0f64..900.0,
        ships_per_h in 10.0f64..120.0,
        lateral in proptest::bool::ANY,
        from in 0usize..3,
        nomoto in proptest::bool::ANY,
    ) {
        let text = format!(
            r#"name = "crossing-prop"
seed = 5

[fairway]
width_m = 500.0
length_m = 5000.0

[traffic]
directions = "{}"

[[traffic.crossing]]
chainage_m = {chainage_m}
lpp_m = {lpp_m}
speed_kn = {speed_kn}
headway_s = {headway_s}
from = "{}"
priority = "{}"

[fleet]
length = {{ kind = "lambda_uniform", lambda_min = 1.2, lambda_max = 1.6 }}

[demand]
kind = "poisson"
ships_per_h = {ships_per_h}

[behaviour]
lateral_speed_mps = {}
dynamics = "{}"

[time]
dt_s = 1.0
warmup_h = 0.2
measure_h = 0.8
"#,
            if two_way { "two-way" } else { "one-way" },
            ["port", "starboard", "alternate"][from],
            if stand_on { "stand_on" } else { "give_way" },
            if lateral { 0.5 } else { 0.0 },
            if nomoto { "nomoto" } else { "kinematic" },
        );
        let scenario = match parse("prop", &text) {
            Ok(s) => s,
            // A crossing too near an end for the ferry's area is refused.
            Err(e) => {
                prop_assert_eq!(e.key.as_str(), "traffic.crossing.chainage_m", "{}", e);
                return Ok(());
            }
        };
        let out = run(&scenario, &mut |_, _| {});
        prop_assert_eq!(out.summary.intrusions, 0);
        prop_assert_eq!(out.summary.ferries[0].intrusions, 0);
        prop_assert_eq!(out.summary.clearance_violations, 0);
        prop_assert_eq!(out.summary.conservation_failures, 0);
    }
}

#[test]
fn bad_crossings_are_refused_by_key() {
    let base = "chainage_m = 2500.0\nlpp_m = 30.0\nspeed_kn = 10.0\n";
    let text = std::fs::read_to_string(KEIHIN).unwrap();
    for (body, sets, key, fault) in [
        (base, "", "traffic.crossing", "give the departures one way"),
        (
            "chainage_m = 2500.0\nlpp_m = 30.0\nspeed_kn = 10.0\nheadway_s = 900.0\nships_per_h = 4.0\n",
            "",
            "traffic.crossing",
            "headway_s, ships_per_h",
        ),
        (
            "chainage_m = 2500.0\nlpp_m = 30.0\nspeed_kn = 10.0\nheadway_s = 1.0\n",
            "",
            "traffic.crossing.headway_s",
            "10",
        ),
        (
            "chainage_m = 300.0\nlpp_m = 30.0\nspeed_kn = 10.0\nheadway_s = 900.0\n",
            "",
            "traffic.crossing.chainage_m",
            "to wait in",
        ),
        (
            "chainage_m = 2500.0\nlpp_m = 30.0\nspeed_kn = 100.0\nheadway_s = 900.0\n",
            "",
            "traffic.crossing.speed_kn",
            "60",
        ),
        (
            "chainage_m = 2500.0\nlpp_m = 30.0\nspeed_kn = 10.0\nheadway_s = 900.0\npriority = \"first\"\n",
            "",
            "traffic.crossing.priority",
            "",
        ),
        (
            "chainage_m = 2500.0\nlpp_m = 30.0\nspeed_kn = 10.0\nfile = \"nowhere.csv\"\n",
            "",
            "traffic.crossing.file",
            "reads no files",
        ),
    ] {
        let mut t = text.clone();
        t.push_str("\n[[traffic.crossing]]\n");
        t.push_str(body);
        let sets: Vec<String> = if sets.is_empty() {
            vec![]
        } else {
            vec![sets.to_string()]
        };
        let t = fairway::scenario::overrides::apply(&t, &sets).unwrap();
        let e = parse(KEIHIN, &t).unwrap_err();
        assert_eq!(e.key, key, "{body}: {e}");
        assert!(e.message.contains(fault), "{fault:?} not in {e}");
    }
}

#[test]
fn a_timetable_beside_the_scenario_sets_the_departures() {
    let dir = tempfile::tempdir().unwrap();
    let mut text = std::fs::read_to_string(KEIHIN).unwrap();
    text.push_str(
        "\n[[traffic.crossing]]\nchainage_m = 2500.0\nlpp_m = 30.0\nspeed_kn = 10.0\nfile = \"ferries.csv\"\npriority = \"stand_on\"\nfrom = \"port\"\n",
    );
    let path = dir.path().join("strait.toml");
    std::fs::write(&path, &text).unwrap();
    std::fs::write(dir.path().join("ferries.csv"), "t_s\n4000\n5000\n9000\n").unwrap();
    let (scenario, _) = fairway::scenario::load::load(Some(&path), &[]).unwrap();
    let out = run(&scenario, &mut |_, _| {});
    let departed: Vec<f64> = out.ferry_crossings.iter().map(|r| r.departed_s).collect();
    assert_eq!(departed, [4000.0, 5000.0, 9000.0]);
    assert!(
        out.ferry_crossings
            .iter()
            .all(|r| r.from == fairway::sim::run::crossing::Bank::Port)
    );
    // A timetable out of order is refused with its line.
    std::fs::write(dir.path().join("ferries.csv"), "t_s\n4000\n3000\n").unwrap();
    let e = fairway::scenario::load::load(Some(&path), &[]).unwrap_err();
    assert!(e.to_string().contains("ferries.csv:3"), "{e}");
}

#[test]
fn a_wind_widens_the_ferrys_area_on_its_course_across() {
    let crossing = "chainage_m = 2500.0\nlpp_m = 30.0\nspeed_kn = 10.0\nheadway_s = 900.0\n";
    let wind = |from_deg: f64| {
        keihin_with(
            crossing,
            &[&format!(
                "wind={{speed_mps=15.0,from_deg={from_deg},ship_type=\"cargo-midship-loaded\",method=\"ueda-absmax\"}}"
            )],
        )
    };
    let calm = keihin_with(crossing, &[]);
    let s_m = |s: &Scenario| {
        fairway::scenario::resolve::ferry_dimensions(&s.crossings[0], s)
            .0
            .s_m
    };
    // Across the fairway the wind is ahead or astern of the ferry: no drift.
    assert_eq!(s_m(&wind(90.0)), s_m(&calm));
    // Along it, on the ferry's beam: its swept width less its breadth.
    let along = wind(0.0);
    let beam = fairway::model::wind::drift::SteadyWind {
        from_deg: 90.0,
        ..along.wind.unwrap()
    };
    let hull = fairway::fleet::particulars::ShipParticulars::median(30.0).hull();
    let extra_m = fairway::model::wind::drift::wind_effect(&beam, &hull, 10.0 * 1852.0 / 3600.0)
        .extra_width_m;
    assert!(extra_m > 0.1, "{extra_m}");
    assert!((s_m(&along) - (s_m(&calm) + extra_m)).abs() < 1e-9);
}

#[test]
fn the_snapshot_shows_a_ferry_crossing_at_the_end() {
    // Ferries leave every 15 minutes and cross in 55 s: the run ends some
    // 20 s into the crossing that left at 9 900 s.
    let s = keihin_with(
        "chainage_m = 2500.0\nlpp_m = 30.0\nspeed_kn = 10.0\nheadway_s = 900.0\npriority = \"stand_on\"\nfrom = \"starboard\"\n",
        &["time.measure_h=1.7556"],
    );
    let out = run(&s, &mut |_, _| {});
    assert_eq!(out.final_ferries.len(), 1);
    let f = out.final_ferries[0];
    // From the starboard bank (125 m to starboard of the centreline) at
    // 10 kn, a step at its departure's step end and one at every one after.
    let end_s = s.steps() as f64 * s.time.dt_s;
    let n_m = -125.0 + 10.0 * 1852.0 / 3600.0 * (end_s - 9900.0 + 1.0);
    assert!((f.xy_m[0] - 2500.0).abs() < 1e-9);
    assert!((f.xy_m[1] - n_m).abs() < 1e-9, "{:?} against {n_m}", f.xy_m);
    assert!((f.heading_rad - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    let (x0_m, x1_m) = fairway::report::snapshot_svg::snapshot_window_m(&s);
    let svg = fairway::report::snapshot_svg::render_snapshot(
        &s,
        &out.final_ships,
        &out.final_ferries,
        x0_m,
        x1_m,
    );
    assert_eq!(svg.matches("fill=\"#58d68d\"").count(), 1);
    assert!(svg.contains("a crossing ferry and its area in green"));
}
