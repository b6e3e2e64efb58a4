//! The time series per section and the flows at a bottleneck: every metre
//! and second a bow spends in the fairway is in exactly one section, the
//! sections count like the gates, and the bottleneck's discharge is that
//! of its line in the intervals a queue stands upstream.

use fairway::scenario::Scenario;
use fairway::scenario::resolve::parse;
use fairway::sim::engine::Simulation;
use fairway::sim::run::run;

use super::common::Case;

fn narrowing(overrides: &[&str]) -> Scenario {
    let text = std::fs::read_to_string("scenarios/narrowing.toml").unwrap();
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let text = fairway::scenario::overrides::apply(&text, &overrides).unwrap();
    parse("scenarios/narrowing.toml", &text).unwrap_or_else(|e| panic!("{e}"))
}

/// Steps `scenario` for `steps` steps and checks that the sections hold
/// every bow's path in the fairway: the distances add up to the fairway's
/// length for every ship that left and to its bow's chainage for every ship
/// present, and the times to the ships' times in the fairway (entry to
/// exit, or to now).
fn sections_hold_every_path(scenario: &Scenario, steps: u64) {
    let mut sim = Simulation::new(scenario);
    for _ in 0..steps {
        sim.step();
    }
    let length_m = scenario.fairway.length_m;
    let now_s = sim.time_s();
    let cells = sim.section_cells();
    let distance_m: f64 = cells.iter().map(|c| c.distance_m).sum();
    let time_s: f64 = cells.iter().map(|c| c.time_s).sum();
    let exited = sim.records().iter().filter(|r| r.exit_s.is_finite());
    let expected_m =
        exited.clone().count() as f64 * length_m + sim.ships().iter().map(|s| s.x_m).sum::<f64>();
    let expected_s: f64 = sim
        .records()
        .iter()
        .map(|r| if r.exit_s.is_finite() { r.exit_s } else { now_s } - r.entered_s)
        .sum();
    assert!(sim.counters().exited > 10, "too short a run to test");
    assert!(
        (distance_m - expected_m).abs() <= 1e-9 * expected_m,
        "{distance_m} m in the sections, {expected_m} m sailed"
    );
    assert!(
        (time_s - expected_s).abs() <= 1e-9 * expected_s,
        "{time_s} s in the sections, {expected_s} s in the fairway"
    );
}

#[test]
fn the_sections_hold_every_metre_and_second_sailed_in_the_fairway() {
    // A straight fairway of mixed lengths and speeds, kinematic and Nomoto,
    // and the narrowing, each with sections that do not divide its length.
    let mut mixed = Case::fixed(400.0, "random");
    mixed.length_kind = r#"{ kind = "lambda_uniform", lambda_min = 1.2, lambda_max = 1.8 }"#.into();
    mixed.speed = r#"{ kind = "regression" }"#.into();
    mixed.length_m = 3000.0;
    let text = mixed.toml() + "\n[measure]\nsection_m = 700.0\n";
    let s = parse("mixed.toml", &text).unwrap_or_else(|e| panic!("{e}"));
    sections_hold_every_path(&s, 3600);
    let nomoto = parse(
        "nomoto.toml",
        &(mixed
            .toml()
            .replace("[behaviour]", "[behaviour]\ndynamics = \"nomoto\"")
            + "\n[measure]\nsection_m = 700.0\n"),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    sections_hold_every_path(&nomoto, 3600);
    sections_hold_every_path(&narrowing(&["measure.section_m=800"]), 4000);
}

#[test]
fn a_section_s_flow_is_the_gate_s_count_but_for_the_ships_inside_at_either_end() {
    // The section starting at the gate: over the window its distance over
    // its length counts every ship that crossed it whole; the ships inside
    // at the window's opening and close crossed part of it.
    let case = Case::fixed(250.0, "earliest");
    let s = case.scenario();
    let spec = s.measure;
    let out = run(&s, &mut |_, _| {});
    let gate_m = spec.gate_x_m;
    let window_h = spec.window_s() / 3600.0;
    let rows: Vec<_> = out
        .timeseries_sections
        .iter()
        .filter(|r| r.from_m == gate_m && r.in_window)
        .collect();
    assert_eq!(rows.len() as f64, spec.window_s() / spec.interval_s);
    let section_m = rows[0].to_m - rows[0].from_m;
    assert_eq!(section_m, s.fairway.length_m / 20.0);
    let crossed_whole: f64 = rows
        .iter()
        .map(|r| r.flow_ships_per_h * (r.t_end_s - r.t_start_s) / 3600.0)
        .sum();
    // The ships in the section at the window's two ends, counted by
    // stepping a second simulation to them.
    let mut sim = Simulation::new(&s);
    let mut inside = 0;
    while sim.time_s() < spec.window_end_s - 1e-9 {
        sim.step();
        let t_s = sim.time_s();
        if (t_s - spec.window_start_s).abs() < 1e-9 || (t_s - spec.window_end_s).abs() < 1e-9 {
            inside += sim
                .ships()
                .iter()
                .filter(|b| (gate_m..gate_m + section_m).contains(&b.x_m))
                .count();
        }
    }
    let gate_crossings = out.summary.crossings as f64;
    assert!(
        (crossed_whole - gate_crossings).abs() <= inside as f64,
        "section {crossed_whole:.2} ships, gate {gate_crossings}, {inside} inside at the ends"
    );
    assert!(gate_crossings / window_h > 140.0);
    // Nobody queues on the straight fairway, and it has no bottleneck.
    assert!(
        out.timeseries
            .iter()
            .all(|r| r.queued_in_fairway_mean == 0.0)
    );
    assert!(out.summary.bottleneck.is_none());
}

#[test]
fn the_discharge_is_the_bottleneck_line_s_flow_while_a_queue_stands_upstream() {
    // A gate on the bottleneck line (3 500 m, where the taper ends) counts
    // what the line counts. Ships enter anywhere across the entrance and
    // merge, under Poisson demand below the merge's capacity, so a queue
    // stands upstream in some intervals and not in others. From the rows
    // of the CSV files, the intervals with a queue standing upstream (in
    // the sections before the line plus at the entrance) and their flow
    // give the summary's discharge, and the most over 15 minutes of whole
    // intervals its maximum.
    let s = narrowing(&[
        "measure.gate_chainage_m=[6000.0, 3500.0]",
        "entry.band=\"entrance\"",
        "demand.kind=\"poisson\"",
        "demand.ships_per_h=100.0",
    ]);
    let out = run(&s, &mut |_, _| {});
    let b = out
        .summary
        .bottleneck
        .expect("a narrowing has a bottleneck");
    assert_eq!(b.chainage_m, 3500.0);
    let spec = s.measure;
    let line: Vec<_> = out
        .timeseries_gates
        .iter()
        .filter(|r| r.gate_m == 3500.0)
        .collect();
    let whole: Vec<u64> = line
        .iter()
        .filter(|r| r.t_end_s - r.t_start_s == spec.interval_s)
        .map(|r| r.crossings)
        .collect();
    assert_eq!(spec.interval_s, 300.0);
    let max = whole
        .windows(3)
        .map(|w| w.iter().sum::<u64>() as f64 * 3600.0 / 900.0)
        .fold(0.0, f64::max);
    assert_eq!(b.max_flow_ships_per_h, Some(max));
    let (mut crossed, mut queued_s, mut intervals, mut without) = (0u64, 0.0, 0u64, 0u64);
    for (r, series) in line.iter().zip(&out.timeseries) {
        if r.t_start_s < spec.window_start_s {
            continue;
        }
        let in_fairway: f64 = out
            .timeseries_sections
            .iter()
            .filter(|c| c.t_start_s == r.t_start_s && c.from_m < 3500.0)
            .map(|c| c.queued_mean)
            .sum();
        if in_fairway + series.queue_mean.unwrap() >= 1.0 {
            crossed += r.crossings;
            queued_s += r.t_end_s - r.t_start_s;
            intervals += 1;
        } else {
            without += 1;
        }
    }
    assert!(
        intervals > 0 && without > 0,
        "{intervals} with a queue, {without} without"
    );
    assert_eq!(b.queue_intervals, intervals);
    let discharge = crossed as f64 * 3600.0 / queued_s;
    let got = b.discharge_ships_per_h.unwrap();
    assert!((got - discharge).abs() < 1e-9, "{got} against {discharge}");
    assert!((b.capacity_drop.unwrap() - (1.0 - discharge / max)).abs() < 1e-12);
    // The queue stands upstream of the bottleneck, not past it.
    let queued = |past: bool| -> f64 {
        out.timeseries_sections
            .iter()
            .filter(|c| c.in_window && (c.from_m >= 3500.0) == past)
            .map(|c| c.queued_mean)
            .sum()
    };
    assert!(
        queued(true) < 0.01 * queued(false),
        "{} past, {} before",
        queued(true),
        queued(false)
    );
}

#[test]
fn under_saturated_demand_the_queue_at_the_entrance_stands_in_every_interval() {
    // Ships enter where the water leads through (the default): no queue in
    // the fairway, but the entrance always has one, so the discharge is the
    // line's flow over the whole window, and the narrowing carries what the
    // straight 250 m fairway carries (148.5 ships/h, 0.965 of strip).
    let s = narrowing(&["measure.gate_chainage_m=[6000.0, 3500.0]"]);
    let out = run(&s, &mut |_, _| {});
    let b = out.summary.bottleneck.unwrap();
    let spec = s.measure;
    assert_eq!(b.queue_intervals as f64, spec.window_s() / spec.interval_s);
    let line = &out.summary.gates[1];
    assert_eq!(line.chainage_m, 3500.0);
    assert!((b.discharge_ships_per_h.unwrap() - line.flow_ships_per_h).abs() < 1e-9);
    assert!(
        out.timeseries
            .iter()
            .all(|r| r.queued_in_fairway_mean == 0.0)
    );
    let strip = s.theory.strip.ships_per_h;
    assert!(
        out.summary.flow_ships_per_h >= 0.9 * strip,
        "{} < 0.9 × {strip}",
        out.summary.flow_ships_per_h
    );
}

/// A fairway narrowest at its entrance: its bottleneck section starts
/// there, where no bow crosses (ships are placed past the line), so the
/// line is drawn across the section's middle and counts the flow.
#[test]
fn a_bottleneck_at_the_entrance_is_counted_across_its_middle() {
    let s = narrowing(&[
        "fairway.width_profile=[[0.0, 250.0], [2000.0, 250.0], [2500.0, 1000.0], [9000.0, 1000.0]]",
        "time.warmup_h=0.5",
        "time.measure_h=1.0",
    ]);
    let out = run(&s, &mut |_, _| {});
    let b = out.summary.bottleneck.unwrap();
    assert_eq!(b.chainage_m, 1000.0, "{b:?}");
    let max = b.max_flow_ships_per_h.unwrap();
    assert!(max > 100.0, "{b:?}");
    // The flow there is the entrance's: within the counting noise of the
    // gate's, 4 km downstream.
    let gate = out.summary.flow_ships_per_h;
    let discharge = b.discharge_ships_per_h.unwrap();
    assert!(
        (discharge - gate).abs() <= 0.05 * gate,
        "{discharge} against {gate}: {b:?}"
    );
}
