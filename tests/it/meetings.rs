//! Meetings and overtakings: every pair of opposing bows that come abeam
//! is one meeting, and as many as eq. M1 expects from the measured flows
//! and speeds; opposing hulls keep the passing distance; ships that sail
//! freely overtake as often as eq. M2 expects.

use std::collections::HashMap;

use fairway::scenario::Scenario;
use fairway::scenario::resolve::parse;
use fairway::sim::measure::encounters::EncounterKind;
use fairway::sim::run::{run, run_with_replay};

fn scenario(path: &str, overrides: &[&str]) -> Scenario {
    let text = std::fs::read_to_string(path).unwrap();
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let text = fairway::scenario::overrides::apply(&text, &overrides).unwrap();
    parse(path, &text).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn saturated_two_way_traffic_meets_as_eq_m1_expects_and_keeps_the_passing_distance() {
    for (passing_m, region) in [
        (0.0, "[1250.0, 3750.0]"),
        (50.0, "[1250.0, 3750.0]"),
        (0.0, "[500.0, 4500.0]"),
    ] {
        let s = scenario(
            "scenarios/two-way.toml",
            &[
                &format!("traffic.passing_distance_m={passing_m}"),
                &format!("measure.region_x_m={region}"),
            ],
        );
        let out = run(&s, &mut |_, _| {});
        let m = &out.summary.meetings;
        let ratio = m.per_h / m.theory_per_h;
        assert!(
            (0.95..=1.05).contains(&ratio),
            "passing {passing_m} m, region {region}: {} meetings/h against eq. M1's {} ({ratio})",
            m.per_h,
            m.theory_per_h
        );
        // Thousands of meetings, each pair of halves' hulls at least the
        // passing distance apart.
        assert!(m.count > 5000, "{m:?}");
        let min_m = m.min_passing_m.unwrap();
        assert!(
            min_m >= passing_m,
            "closest {min_m} m, passing distance {passing_m} m"
        );
        // The events behind the count are in meetings.csv's rows.
        let spec = s.measure;
        let listed = out
            .encounters
            .iter()
            .filter(|e| {
                e.kind == EncounterKind::Meeting
                    && (spec.window_start_s..=spec.window_end_s).contains(&e.t_s)
                    && (spec.region_x0_m..=spec.region_x1_m).contains(&e.chainage_m)
            })
            .count() as u64;
        assert_eq!(listed, m.count);
        assert_eq!(m.by_section.iter().map(|c| c.count).sum::<u64>(), m.count);
    }
}

/// Every pair of a down and an up ship whose bows change order between
/// two step ends, found from the replay's positions of every ship at
/// every step, is one meeting, and there are no others.
#[test]
fn a_meeting_is_each_pair_of_opposing_bows_that_change_order() {
    let s = scenario(
        "scenarios/two-way.toml",
        &["time.warmup_h=0.0", "time.measure_h=0.4"],
    );
    let (out, frames) = run_with_replay(&s, Some(s.time.dt_s), &mut |_, _| {});
    assert_eq!(frames.len() as u64, s.steps());
    let mut expected: Vec<(u64, u64)> = Vec::new();
    for pair in frames.windows(2) {
        let at = |frame: &fairway::sim::replay::ReplayFrame, d: u8| -> HashMap<u64, f64> {
            frame
                .ships
                .iter()
                .filter(|r| r.direction == d)
                .map(|r| (r.id, r.xy_m[0]))
                .collect()
        };
        let (down0, up0) = (at(&pair[0], 0), at(&pair[0], 1));
        let (down1, up1) = (at(&pair[1], 0), at(&pair[1], 1));
        for (d, x0) in &down0 {
            let Some(x1) = down1.get(d) else { continue };
            for (u, u0) in &up0 {
                let Some(u1) = up1.get(u) else { continue };
                if x0 - u0 < 0.0 && x1 - u1 >= 0.0 {
                    expected.push((*d, *u));
                }
            }
        }
    }
    // The first step's meetings, from the empty fairway, have no frame
    // before them: there are none (no up ship is near a down ship).
    let mut found: Vec<(u64, u64)> = out
        .encounters
        .iter()
        .filter(|e| e.kind == EncounterKind::Meeting)
        .map(|e| (e.ship_a, e.ship_b))
        .collect();
    expected.sort_unstable();
    found.sort_unstable();
    assert!(expected.len() > 500, "{}", expected.len());
    assert_eq!(found, expected);
}

#[test]
fn ships_that_sail_freely_overtake_as_eq_m2_expects() {
    // A fairway 4 km wide, 20 ships/h placed at random across it: ships
    // rarely come within an area's breadth of each other, so the faster
    // pass the slower as if alone. Pooled over four seeds, since one fast
    // ship overtakes many and the counts scatter more than Poisson's.
    let (mut count, mut expected) = (0u64, 0.0);
    for seed in 1..=4 {
        let s = scenario(
            "scenarios/fairway-1km-mixed.toml",
            &[
                "fairway.width_m=4000.0",
                "demand.kind=\"poisson\"",
                "demand.ships_per_h=20",
                "entry.policy=\"random\"",
                "time.measure_h=8.0",
                &format!("seed={seed}"),
            ],
        );
        let out = run(&s, &mut |_, _| {});
        let o = &out.summary.overtakings;
        count += o.count;
        expected += o.theory_per_h * s.measure.window_s() / 3600.0;
        assert_eq!(out.summary.meetings.count, 0, "one-way: no meetings");
        // Every event in the fairway: a bow passing another beyond its end
        // is no overtaking.
        let length_m = s.fairway.length_m;
        assert!(
            out.encounters
                .iter()
                .all(|e| (0.0..=length_m).contains(&e.chainage_m))
        );
        assert_eq!(out.summary.meetings.theory_per_h, 0.0);
        assert_eq!(out.summary.intrusions, 0);
    }
    let ratio = count as f64 / expected;
    assert!(
        (0.9..=1.1).contains(&ratio),
        "{count} overtakings against eq. M2's {expected:.1} ({ratio})"
    );
}
