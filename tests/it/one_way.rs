//! One-way sections: each direction carries eq. A1's share of its
//! saturated flow, opposing ships are never in the section at once (under
//! proptest), the demand controller delays ships less than the fixed one
//! at unequal demand, and bad sections are refused by key.

use fairway::scenario::Scenario;
use fairway::scenario::resolve::parse;
use fairway::sim::measure::encounters::EncounterKind;
use fairway::sim::run::{RunOutput, run};
use proptest::prelude::*;

const CANAL: &str = "scenarios/one-way-canal.toml";

fn canal(overrides: &[&str]) -> Scenario {
    let text = std::fs::read_to_string(CANAL).unwrap();
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let text = fairway::scenario::overrides::apply(&text, &overrides).unwrap();
    parse(CANAL, &text).unwrap_or_else(|e| panic!("{e}"))
}

/// No meeting with its chainage inside a section: two bows abeam there
/// would be two opposing ships in it. A ship that waits has its bow on the
/// end line, where ships leaving meet it; the up ships' line, mirrored from
/// their own chainage, lies within rounding of it.
fn no_meeting_inside(out: &RunOutput) {
    for o in &out.summary.one_way {
        let inside = out
            .encounters
            .iter()
            .filter(|e| e.kind == EncounterKind::Meeting)
            .filter(|e| o.from_m + 1e-6 < e.chainage_m && e.chainage_m < o.to_m - 1e-6)
            .count();
        assert_eq!(inside, 0, "meetings inside {}–{} m", o.from_m, o.to_m);
        assert_eq!(o.both_inside_steps, 0, "{o:?}");
    }
}

#[test]
fn a_fixed_cycle_carries_eq_a1_each_way_and_opposing_ships_never_share_the_section() {
    let out = run(&canal(&[]), &mut |_, _| {});
    let o = &out.summary.one_way[0];
    for (flow, theory) in [
        (o.flow_down_ships_per_h, o.theory_ships_per_h[0].unwrap()),
        (o.flow_up_ships_per_h, o.theory_ships_per_h[1].unwrap()),
    ] {
        let ratio = flow / theory;
        assert!(
            (0.95..=1.05).contains(&ratio),
            "{flow} ships/h against eq. A1's {theory} ({ratio}): {o:?}"
        );
    }
    // The clearance is what the last ship needs to sail the 2 km and its
    // length out at 4.30 m/s: about 465 s, less for a last ship already
    // inside when the green ends.
    for c in o.clearance_s {
        let c = c.unwrap();
        assert!((300.0..=480.0).contains(&c), "{c}");
    }
    assert_eq!(out.summary.intrusions, 0);
    assert!(out.summary.stalls.is_empty(), "{:?}", out.summary.stalls);
    no_meeting_inside(&out);
    // Ships still meet outside it.
    assert!(out.summary.meetings.count > 1000);
}

#[test]
fn the_demand_controller_delays_ships_less_than_the_fixed_one_at_unequal_demand() {
    let poisson = [
        "demand={kind=\"poisson\",ships_per_h=30.0}",
        "traffic.up_demand_ratio=0.33",
    ];
    let (mut fixed_s, mut demand_s) = (0.0, 0.0);
    for seed in 1..=3 {
        let seed = format!("seed={seed}");
        let mut with = poisson.to_vec();
        with.push(&seed);
        let fixed = run(&canal(&with), &mut |_, _| {});
        with.extend([
            "traffic.one_way.0={from_m=3000.0,to_m=5000.0,controller=\"demand\",min_green_s=120.0,max_green_s=900.0}",
        ]);
        let demand = run(&canal(&with), &mut |_, _| {});
        for out in [&fixed, &demand] {
            no_meeting_inside(out);
            assert_eq!(out.summary.intrusions, 0);
        }
        fixed_s += fixed.summary.one_way[0].wait_mean_s.unwrap();
        demand_s += demand.summary.one_way[0].wait_mean_s.unwrap();
    }
    assert!(
        demand_s < fixed_s,
        "mean delay {demand_s:.0} s (demand) against {fixed_s:.0} s (fixed), summed over seeds"
    );
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

    /// Wherever the section lies, however long the greens, under either
    /// controller and with small ships let through: no two opposing ships
    /// of the length it holds are ever in it at once, and the rule holds.
    #[test]
    fn opposing_ships_are_never_in_a_one_way_section_at_once(
        from_m in 1000.0f64..3500.0,
        length_m in 200.0f64..3000.0,
        green_s in 60.0f64..1200.0,
        demand in proptest::bool::ANY,
        mixed in proptest::bool::ANY,
    ) {
        let controller = if demand {
            format!("controller=\"demand\",min_green_s={green_s},max_green_s={}", 2.0 * green_s)
        } else {
            format!("controller=\"fixed\",green_s={green_s}")
        };
        let section = format!(
            "traffic.one_way.0={{from_m={from_m},to_m={},{controller}{}}}",
            from_m + length_m,
            if mixed { ",min_lpp_m=30.0" } else { "" }
        );
        let mut with = vec![section.as_str(), "time.warmup_h=0.2", "time.measure_h=0.5"];
        if mixed {
            with.push("fleet.length={kind=\"lambda_uniform\",lambda_min=1.2,lambda_max=1.6}");
        }
        let out = run(&canal(&with), &mut |_, _| {});
        prop_assert_eq!(out.summary.intrusions, 0);
        prop_assert_eq!(out.summary.clearance_violations, 0);
        prop_assert_eq!(out.summary.conservation_failures, 0);
        prop_assert_eq!(out.summary.one_way[0].both_inside_steps, 0);
        if !mixed {
            no_meeting_inside(&out);
        }
    }
}

#[test]
fn bad_one_way_sections_are_refused_by_key() {
    let text = std::fs::read_to_string(CANAL).unwrap();
    for (set, key, fault) in [
        (
            "traffic.directions=\"one-way\"",
            "traffic.one_way",
            "two-way traffic",
        ),
        (
            "traffic.one_way.0.to_m=2000.0",
            "traffic.one_way.to_m",
            "after from_m",
        ),
        (
            "traffic.one_way.0.from_m=100.0",
            "traffic.one_way.from_m",
            "wait in",
        ),
        (
            "traffic.one_way.0.min_green_s=100.0",
            "traffic.one_way.min_green_s",
            "not a key of the fixed controller",
        ),
        (
            "traffic.one_way.0.controller=\"demand\"",
            "traffic.one_way.green_s",
            "not a key of the demand controller",
        ),
        (
            "traffic.one_way.0.green_s=1.0",
            "traffic.one_way.green_s",
            "10",
        ),
        (
            "behaviour.dynamics=\"nomoto\"",
            "traffic.one_way",
            "kinematic",
        ),
        (
            "traffic.up_demand_ratio=0.5",
            "traffic.up_demand_ratio",
            "Poisson",
        ),
    ] {
        let edited = fairway::scenario::overrides::apply(&text, &[set.to_string()]).unwrap();
        let e = parse(CANAL, &edited).unwrap_err();
        assert_eq!(e.key, key, "{set}: {e}");
        assert!(e.message.contains(fault), "{set}: {fault:?} not in {e}");
    }
}
