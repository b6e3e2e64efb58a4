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

/// The canal narrowed to `narrow_m` over the middle half of its one-way
/// stretch (3–5 km), with 500 m tapers: narrower than two halves, since a
/// 25 m ship's `2c` is 110.8 m.
fn narrow_canal(
    narrow_m: f64,
    overrides: &[&str],
) -> Result<Scenario, fairway::scenario::ScenarioError> {
    let text = narrowed_text(3000.0, 5000.0, narrow_m);
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let text = fairway::scenario::overrides::apply(&text, &overrides).unwrap();
    parse(CANAL, &text)
}

/// The canal's text narrowed to `narrow_m` over the middle half of
/// `[from_m, to_m]`, with tapers over its first and last quarters.
fn narrowed_text(from_m: f64, to_m: f64, narrow_m: f64) -> String {
    let quarter_m = 0.25 * (to_m - from_m);
    std::fs::read_to_string(CANAL).unwrap().replace(
        "width_m = 500.0",
        &format!(
            "width_profile = [[0.0, 500.0], [{from_m}, 500.0], [{}, {narrow_m}], \
             [{}, {narrow_m}], [{to_m}, 500.0]]",
            from_m + quarter_m,
            to_m - quarter_m
        ),
    )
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
fn a_stretch_narrower_than_two_halves_is_sailed_one_way_over_its_whole_width() {
    let out = run(&narrow_canal(150.0, &[]).unwrap(), &mut |_, _| {});
    let o = &out.summary.one_way[0];
    // C is the strip packing of the 150 m lane, one row: 82.3 ships/h; eq.
    // A1 gives each direction C·600/(1200 + c₁ + c₂).
    let c = out.summary.directions[0].summary.theory.strip_ships_per_h;
    assert!((c - 82.3).abs() < 0.05, "{c}");
    for (flow, theory) in [
        (o.flow_down_ships_per_h, o.theory_ships_per_h[0].unwrap()),
        (o.flow_up_ships_per_h, o.theory_ships_per_h[1].unwrap()),
    ] {
        let ratio = flow / theory;
        assert!(
            (0.90..=1.05).contains(&ratio),
            "{flow} ships/h against eq. A1's {theory} ({ratio}): {o:?}"
        );
    }
    assert_eq!(out.summary.intrusions, 0);
    assert_eq!(out.summary.clearance_violations, 0);
    assert!(out.summary.stalls.is_empty(), "{:?}", out.summary.stalls);
    no_meeting_inside(&out);
    // The narrow part's theory is its own lane's, which the directions
    // have in turn, not two halves of it.
    let b = out.summary.bottleneck.as_ref().unwrap();
    assert!(b.one_lane);
    assert_eq!((b.width_m, b.strip_ships_per_h), (150.0, c));
    let narrow: Vec<_> = out
        .summary
        .sections
        .iter()
        .filter(|s| s.start_m >= 3000.0 && s.end_m <= 5000.0)
        .map(|s| s.width_m)
        .collect();
    assert_eq!(narrow, [150.0, 150.0, 150.0]);
}

#[test]
fn a_stretch_too_narrow_for_two_halves_is_refused_unless_it_is_one_way() {
    // The canal without its one-way stretch.
    let text = narrowed_text(3000.0, 5000.0, 150.0);
    let (head, rest) = text.split_once("[[traffic.one_way]]").unwrap();
    let two_way = format!("{head}{}", &rest[rest.find("[fleet]").unwrap()..]);
    let e = parse(CANAL, &two_way).unwrap_err();
    assert_eq!(e.key, "traffic.directions", "{e}");
    assert!(
        e.message.contains("75.0 m of the 150 m at chainage 3500 m"),
        "{e}"
    );
    assert!(e.message.contains("declare the stretch one-way"), "{e}");
    // Smaller ships meeting in it keep the directions in their halves.
    let e = narrow_canal(150.0, &["traffic.one_way.0.min_lpp_m=30.0"]).unwrap_err();
    assert!(e.message.contains("min_lpp_m = 30 m"), "{e}");
    // Narrower than one ship's band is refused one-way too, as anywhere.
    let e = narrow_canal(100.0, &[]).unwrap_err();
    assert_eq!(e.key, "fairway.width_profile", "{e}");
    assert!(e.message.contains("below a single lane"), "{e}");
    // The Nomoto dynamics have no merging: their ships keep their halves.
    let e = narrow_canal(150.0, &["behaviour.dynamics=\"nomoto\""]).unwrap_err();
    assert!(e.message.contains("under the Nomoto dynamics"), "{e}");
    // Ships must be back in their halves at the stretch's ends.
    let e = narrow_canal(150.0, &["traffic.one_way.0.from_m=3400.0"]).unwrap_err();
    assert!(e.message.contains("back in their half"), "{e}");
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
        // Webster's delay beside it, from the cycle the run measured: each
        // direction's by eq. A2, weighted by its arrivals (30 and 9.9/h),
        // the saturation flow the strip capacity of a half, 153.9/h.
        let o = &fixed.summary.one_way[0];
        let (g, c) = (o.green_s, o.clearance_s);
        let cycle_s = g[0].unwrap() + g[1].unwrap() + c[0].unwrap() + c[1].unwrap();
        let saturation = fixed.summary.directions[0].summary.theory.strip_ships_per_h;
        let rates = [30.0, 30.0 * 0.33];
        let by_hand: f64 = (0..2)
            .map(|k| {
                fairway::model::traffic::alternation::webster_delay_s(
                    cycle_s,
                    g[k].unwrap(),
                    rates[k] / 3600.0,
                    saturation / 3600.0,
                )
                .unwrap()
                    * rates[k]
            })
            .sum::<f64>()
            / (rates[0] + rates[1]);
        let webster = o.theory_wait_webster_s.unwrap();
        assert!(
            (webster - by_hand).abs() < 1e-9 * by_hand,
            "{webster} against {by_hand}"
        );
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
    /// controller, with small ships let through or with the section
    /// narrower than two halves, under either dynamics (the Nomoto ships
    /// brake for the line they are held at, or, too near to stop, sail on
    /// past it into the clearance): no two opposing ships
    /// of the length it holds are ever in it at once, and the rule holds.
    #[test]
    fn opposing_ships_are_never_in_a_one_way_section_at_once(
        from_m in 1000.0f64..3500.0,
        length_m in 200.0f64..3000.0,
        green_s in 60.0f64..1200.0,
        demand in proptest::bool::ANY,
        mixed in proptest::bool::ANY,
        narrow_m in proptest::option::of(115.0f64..400.0),
        nomoto in proptest::bool::ANY,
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
        if nomoto {
            with.push("behaviour.dynamics=\"nomoto\"");
        }
        // Narrowed inside the section (below 221.6 m, narrower than two
        // halves), where every ship takes turns.
        let scenario = match narrow_m.filter(|_| !mixed && !nomoto) {
            Some(w) => {
                let text = narrowed_text(from_m, from_m + length_m, w);
                let with: Vec<String> = with.iter().map(|s| s.to_string()).collect();
                let text = fairway::scenario::overrides::apply(&text, &with).unwrap();
                parse(CANAL, &text).unwrap_or_else(|e| panic!("{e}"))
            }
            None => canal(&with),
        };
        let out = run(&scenario, &mut |_, _| {});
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
            "traffic.up_demand_ratio=0.5",
            "traffic.up_demand_ratio",
            "Poisson",
        ),
        ("time.initial=\"lattice\"", "traffic.one_way", "start empty"),
    ] {
        let edited = fairway::scenario::overrides::apply(&text, &[set.to_string()]).unwrap();
        let e = parse(CANAL, &edited).unwrap_err();
        assert_eq!(e.key, key, "{set}: {e}");
        assert!(e.message.contains(fault), "{set}: {fault:?} not in {e}");
    }
}

#[test]
fn a_bad_value_in_a_one_way_entry_is_named_with_its_list() {
    let text = std::fs::read_to_string(CANAL)
        .unwrap()
        .replace("green_s = 600.0", "green_s = \"600\"");
    let e = parse(CANAL, &text).unwrap_err();
    assert_eq!(e.key, "traffic.one_way.green_s", "{e}");
    assert_eq!(e.line, 27, "{e}");
}

#[test]
fn the_up_direction_s_demand_is_held_to_the_demand_limits() {
    let text = std::fs::read_to_string(CANAL).unwrap();
    let edited = fairway::scenario::overrides::apply(
        &text,
        &[
            "demand={kind=\"poisson\",ships_per_h=5000.0}".to_string(),
            "traffic.up_demand_ratio=3".to_string(),
        ],
    )
    .unwrap();
    let e = parse(CANAL, &edited).unwrap_err();
    assert_eq!(e.key, "traffic.up_demand_ratio", "{e}");
    assert!(e.message.contains("15000 ships/h"), "{e}");
}

/// Two one-way sections whose queues reach into each other: the down
/// ships waiting for the second fill the first, the up ships waiting for
/// the first fill the second, and neither clears. A lock, reported as a
/// stall at each section, never a flow.
#[test]
fn two_sections_that_lock_each_other_are_a_stall() {
    let scenario = |sections: &str| {
        let text = format!(
            "name = \"two-sections\"\nseed = 5\n[fairway]\nwidth_m = 500.0\nlength_m = 12000.0\n\
             [traffic]\ndirections = \"two-way\"\n{sections}\
             [fleet]\nlength = {{ kind = \"fixed\", lpp_m = 25.0 }}\n\
             speed = {{ kind = \"regression\", residual_sd = 0.0 }}\n[blocking]\nspeed_exponent = 0.0\n\
             [time]\ndt_s = 1.0\nwarmup_h = 1.0\nmeasure_h = 4.0\n[measure]\ngate_chainage_m = 9000.0\n"
        );
        parse("two-sections.toml", &text).unwrap_or_else(|e| panic!("{e}"))
    };
    let first = "[[traffic.one_way]]\nfrom_m = 2000.0\nto_m = 3000.0\ncontroller = \"fixed\"\ngreen_s = 600.0\n";
    let second = "[[traffic.one_way]]\nfrom_m = 6000.0\nto_m = 7000.0\ncontroller = \"fixed\"\ngreen_s = 900.0\n";
    // One of the two alone flows.
    let out = run(&scenario(first), &mut |_, _| {});
    assert!(!out.summary.stalled, "{:?}", out.summary.stalls);
    let out = run(&scenario(&format!("{first}{second}")), &mut |_, _| {});
    assert!(
        out.summary.stalled,
        "a lock reported as {} ships/h",
        out.summary.flow_ships_per_h
    );
    let at: Vec<f64> = out.summary.stalls.iter().map(|s| s.chainage_m).collect();
    assert!(at.contains(&3000.0) || at.contains(&6000.0), "{at:?}");
    assert!(
        out.summary
            .warnings
            .iter()
            .any(|w| w.contains("clearance did not end"))
    );
    let inside: u64 = out
        .summary
        .one_way
        .iter()
        .map(|o| o.both_inside_steps)
        .sum();
    assert_eq!(inside, 0);
}

/// A lock away from the section (ships that may not move across at a
/// taper) is a stall, though the section holds ships at times: only ships
/// waiting at its line are excused.
#[test]
fn a_lock_elsewhere_is_a_stall_beside_a_one_way_section() {
    let text = std::fs::read_to_string("tests/fixtures/gridlock-taper.toml").unwrap();
    let text = format!(
        "{}\n[traffic]\ndirections = \"two-way\"\n[[traffic.one_way]]\nfrom_m = 3500.0\nto_m = 4500.0\ncontroller = \"fixed\"\ngreen_s = 200.0\n",
        text
    );
    let s = parse("gridlock-taper.toml", &text).unwrap_or_else(|e| panic!("{e}"));
    let out = run(&s, &mut |_, _| {});
    assert!(out.summary.stalled, "{:?}", out.summary.warnings);
    let down: Vec<_> = out
        .summary
        .stalls
        .iter()
        .filter(|s| s.direction == "down")
        .collect();
    assert_eq!(down.len(), 1, "one stall, not pieces of it: {down:?}");
    assert!((2000.0..2500.0).contains(&down[0].chainage_m), "{down:?}");
}
