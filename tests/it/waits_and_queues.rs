//! Level of service under Poisson demand: every ship's record, the waits
//! and the queue of the window, next to the M/D/1 queue of one lane.

use fairway::sim::run::run;

use crate::common::Case;

/// A fairway of one lane for 25 m ships (111 m: the band of the bows is
/// 0.2 m wide, so no ship can enter beside another) under Poisson demand.
fn one_lane(ships_per_h: f64, seed: u64, measure_h: f64) -> Case {
    Case {
        demand: format!(
            r#"kind = "poisson"
ships_per_h = {ships_per_h}"#
        ),
        seed,
        measure_h,
        ..Case::fixed(111.0, "earliest")
    }
}

#[test]
fn every_ship_that_enters_is_recorded_and_its_times_add_up() {
    let scenario = one_lane(50.0, 3, 3.0).scenario();
    let out = run(&scenario, &mut |_, _| {});
    let s = &out.summary;
    assert_eq!(out.ships.len() as u64, s.ships_entered);
    let length_m = scenario.fairway.length_m;
    let mut exited = 0;
    for (a, b) in out.ships.iter().zip(out.ships.iter().skip(1)) {
        // First in, first out: ids, arrivals and entries in order.
        assert!(a.id < b.id && a.arrival_s <= b.arrival_s && a.entered_s <= b.entered_s);
    }
    for r in &out.ships {
        assert!(r.wait_s() >= 0.0, "{r:?}");
        if r.exit_s.is_finite() {
            exited += 1;
            // Alone in one lane at its desired speed: the transit is the
            // free one, up to rounding.
            let free_s = length_m / fairway::model::units::kn_to_mps(r.speed_kn);
            assert!((r.transit_s() - free_s).abs() < 1e-6 * free_s, "{r:?}");
            assert!(r.gate_s > r.entered_s && r.gate_s < r.exit_s);
        }
    }
    assert_eq!(exited, s.ships_exited);
    let los = s.level_of_service.expect("Poisson demand measures waits");
    let theory = los.theory.expect("a constant rate has its queue theory");
    assert_eq!(los.arrivals, los.entered + los.still_queued);
    assert!(los.delay_mean_s.abs() < 1e-6, "{}", los.delay_mean_s);
    assert!(los.wait_p50_s <= los.wait_p95_s && los.wait_p95_s <= los.wait_max_s);
    // One lane of 25 m ships carries 76.93 ships/h (§1.10): D = 3600/76.93
    // = 46.8 s.
    assert_eq!(theory.lanes, 1);
    assert!((theory.service_s - 46.79).abs() < 0.01, "{theory:?}");
}

#[test]
fn the_mean_wait_of_one_lane_is_the_m_d_1_wait() {
    // At 70 % of the lane's 76.9 ships/h, eq. Q4 gives 0.7 × 46.79 /
    // (2 × 0.3) = 54.6 s. Eight seeds of 10 h: the mean of the eight
    // run means has a standard error of about 3 % (30 runs of 20 h gave
    // 53.5 ± 2.6 s, 95 %); it must lie within 10 % of the theory.
    let runs: Vec<_> = (1..=8)
        .map(|seed| {
            let out = run(&one_lane(53.85, seed, 10.0).scenario(), &mut |_, _| {});
            out.summary.level_of_service.unwrap()
        })
        .collect();
    let theory_s = runs[0].theory.unwrap().wait_mean_s;
    assert!((theory_s - 54.6).abs() < 0.1, "{theory_s}");
    let mean_s = runs.iter().map(|l| l.wait_mean_s).sum::<f64>() / runs.len() as f64;
    assert!(
        (mean_s / theory_s - 1.0).abs() < 0.10,
        "measured {mean_s:.1} s against M/D/1 {theory_s:.1} s"
    );
}

#[test]
fn saturated_runs_have_no_waits_and_their_ships_no_arrival() {
    let out = run(&Case::fixed(111.0, "earliest").scenario(), &mut |_, _| {});
    assert!(out.summary.level_of_service.is_none());
    assert!(out.ships.iter().all(|r| r.arrival_s.is_nan()));
    let json = serde_json::to_value(&out.summary).unwrap();
    // The key is there in every run, null where it does not apply.
    assert!(json["level_of_service"].is_null());
}

#[test]
fn the_time_series_adds_up_to_the_window() {
    // Keihin, saturated: 300 s intervals over 3 h, the window (1–3 h) is
    // 24 of them. Their crossings are the window's; their mean density is
    // the window's but for the step end at the window's opening, which
    // the window counts and the interval before it holds (7201 samples
    // against 7200).
    let scenario = Case::fixed(250.0, "earliest").scenario();
    let out = run(&scenario, &mut |_, _| {});
    let rows = &out.timeseries;
    assert_eq!(rows.len(), 36);
    assert!(rows.iter().all(|r| r.queue_mean.is_none()));
    let window: Vec<_> = rows.iter().filter(|r| r.in_window).collect();
    assert_eq!(window.len(), 24);
    assert_eq!(
        window.iter().map(|r| r.crossings).sum::<u64>(),
        out.summary.crossings
    );
    let density = window.iter().map(|r| r.density_per_km2).sum::<f64>() / 24.0;
    let rel = density / out.summary.density_per_km2 - 1.0;
    assert!(
        rel.abs() < 2.0 / 7200.0,
        "{density} {}",
        out.summary.density_per_km2
    );
    // The flow of each interval is its crossings per hour.
    for r in rows {
        assert!((r.flow_ships_per_h - r.crossings as f64 * 12.0).abs() < 1e-9);
    }
    // Under Poisson demand the queue is there, and ends where the run does.
    let poisson = Case {
        demand: "kind = \"poisson\"\nships_per_h = 140".into(),
        ..Case::fixed(250.0, "earliest")
    };
    let out = run(&poisson.scenario(), &mut |_, _| {});
    assert!(out.timeseries.iter().all(|r| r.queue_mean.is_some()));
    assert_eq!(out.timeseries.last().unwrap().t_end_s, 10_800.0);
}

#[test]
fn a_rate_profile_brings_its_arrivals_piece_by_piece() {
    // 40 ships/h for 2 h, none for 1 h, then 100 ships/h for 3 h: on
    // average 80 + 0 + 300 arrivals. Over 8 seeds the counts per piece
    // must match those means within 4 standard errors (√(8 λT)), and
    // nobody may arrive in the quiet hour.
    let demand = "kind = \"profile\"\nrates = [[0, 40], [2, 0], [3, 100]]";
    let mut counts = [0u64; 3];
    for seed in 1..=8 {
        let case = Case {
            demand: demand.into(),
            seed,
            warmup_h: 1.0,
            measure_h: 5.0,
            ..Case::fixed(250.0, "earliest")
        };
        let out = run(&case.scenario(), &mut |_, _| {});
        for r in &out.ships {
            let piece = if r.arrival_s < 7200.0 {
                0
            } else if r.arrival_s < 10_800.0 {
                1
            } else {
                2
            };
            counts[piece] += 1;
        }
        assert!(out.summary.level_of_service.unwrap().theory.is_none());
    }
    assert_eq!(counts[1], 0);
    for (n, mean) in [(counts[0], 8.0 * 80.0), (counts[2], 8.0 * 300.0)] {
        assert!(
            (n as f64 - mean).abs() < 4.0 * mean.sqrt(),
            "{n} against {mean}"
        );
    }
}

/// A scenario in `dir` whose demand is the schedule `csv` (written beside
/// it as `arrivals.csv`), on a 250 m fairway of 19.95–40.7 m ships.
fn scheduled(dir: &std::path::Path, csv: &str) -> Result<fairway::scenario::Scenario, String> {
    std::fs::write(dir.join("arrivals.csv"), csv).unwrap();
    let case = Case {
        length_kind: r#"{ kind = "lambda_uniform", lambda_min = 1.3, lambda_max = 1.61 }"#.into(),
        speed: r#"{ kind = "regression", residual_sd = 0.063 }"#.into(),
        demand: "kind = \"schedule\"\nfile = \"arrivals.csv\"".into(),
        warmup_h: 0.0,
        measure_h: 1.0,
        ..Case::fixed(250.0, "earliest")
    };
    let path = dir.join("s.toml");
    let text = case.toml();
    std::fs::write(&path, &text).unwrap();
    fairway::scenario::load(Some(&path), &[])
        .map(|(scenario, _)| scenario)
        .map_err(|e| e.to_string())
}

#[test]
fn a_schedule_brings_ships_at_their_times_lengths_and_speeds() {
    let dir = tempfile::tempdir().unwrap();
    let csv = "arrival_s,lpp_m,speed_kn\n10,20,8\n10,30,\n400.5,40,9.5\n";
    let scenario = scheduled(dir.path(), csv).unwrap();
    let out = run(&scenario, &mut |_, _| {});
    let got: Vec<(f64, f64)> = out.ships.iter().map(|r| (r.arrival_s, r.lpp_m)).collect();
    assert_eq!(got, [(10.0, 20.0), (10.0, 30.0), (400.5, 40.0)]);
    assert!((out.ships[0].speed_kn - 8.0).abs() < 1e-9);
    assert!((out.ships[2].speed_kn - 9.5).abs() < 1e-9);
    // No speed given: drawn from eq. 4 for 30 m with its residual, within
    // ±3 SD (a factor 10^0.189).
    let eq4 = fairway::model::traffic::speed::regression_speed_kn(30.0);
    let ratio = out.ships[1].speed_kn / eq4;
    assert!(
        ratio != 1.0 && (ratio.log10()).abs() <= 3.0 * 0.063 + 1e-12,
        "{ratio}"
    );
    // The first enters at once; the second, beside or behind it, waits
    // no longer than its area takes to clear.
    assert_eq!(out.ships[0].wait_s(), 0.0);
    assert!(
        out.ships
            .iter()
            .all(|r| r.wait_s() >= 0.0 && r.entered_s.is_finite())
    );
    let los = out.summary.level_of_service.unwrap();
    assert_eq!((los.arrivals, los.entered, los.theory), (3, 3, None));
}

#[test]
fn a_bad_schedule_is_refused_with_its_file_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    for (csv, needles) in [
        (
            "arrival_s,lpp_m\n10,20\n5,30\n",
            &["arrivals.csv:3", "arrival_s", "sort the file"][..],
        ),
        (
            "arrival_s,lpp_m\n10,abc\n",
            &["arrivals.csv:2", "`lpp_m`", "\"abc\""],
        ),
        (
            "arrival_s,lpp_m\n10,200\n",
            &["arrivals.csv:2", "`lpp_m`", "outside the fleet"],
        ),
        (
            "arrival_s,lpp_m,speed_kn\n10,25,40\n",
            &["arrivals.csv:2", "`speed_kn`", "outside"],
        ),
        (
            "arrival_s,lpp_m,speed_kn\n10,25,2\n",
            &["arrivals.csv:2", "`speed_kn`", "2 kn"],
        ),
        ("arrival_s,lpp_m\n-1,25\n", &["arrivals.csv:2", "negative"]),
        (
            "arrival_s,lpp_m\nnan,25\n",
            &["arrivals.csv:2", "not a finite number"],
        ),
        (
            "arrival_s,length\n10,25\n",
            &["arrivals.csv:1", "unknown column `length`"],
        ),
        ("arrival_s\n10\n", &["arrivals.csv:1", "needs the columns"]),
        ("arrival_s,lpp_m\n", &["arrivals.csv", "no arrivals"]),
        ("arrival_s,lpp_m\n10,25,7\n", &["arrivals.csv:2"]),
    ] {
        let e = scheduled(dir.path(), csv).unwrap_err();
        assert!(e.contains("demand.file"), "{e}");
        for needle in needles {
            assert!(e.contains(needle), "no `{needle}` in: {e}");
        }
    }
    // A missing file names itself.
    std::fs::remove_file(dir.path().join("arrivals.csv")).unwrap();
    let path = dir.path().join("s.toml");
    let e = fairway::scenario::load(Some(&path), &[]).unwrap_err();
    assert!(
        e.to_string().contains("cannot read") && e.to_string().contains("arrivals.csv"),
        "{e}"
    );
}

#[test]
fn every_gate_has_its_time_series_and_it_adds_up_to_its_flow() {
    // Gates at 1 km and 4 km of Keihin: 36 intervals each; the window's
    // 24 hold each gate's window crossings.
    let text =
        Case::fixed(250.0, "earliest").toml() + "\n[measure]\ngate_chainage_m = [1000.0, 4000.0]\n";
    let scenario = fairway::scenario::resolve::parse("gates.toml", &text).unwrap();
    let out = run(&scenario, &mut |_, _| {});
    let rows = &out.timeseries_gates;
    assert_eq!(rows.len(), 72);
    for gate in &out.summary.gates {
        let in_window: u64 = rows
            .iter()
            .filter(|r| r.gate_m == gate.chainage_m && r.t_start_s >= 3600.0)
            .map(|r| r.crossings)
            .sum();
        assert_eq!(in_window, gate.crossings, "{gate:?}");
    }
    // The first gate's rows are those of timeseries.csv.
    let first: Vec<u64> = rows.iter().take(36).map(|r| r.crossings).collect();
    let main: Vec<u64> = out.timeseries.iter().map(|r| r.crossings).collect();
    assert_eq!(first, main);
    // Every ship's crossing of every gate, in time order: each gate's
    // window count is its flow's, and a ship crosses 1 km before 4 km.
    let c = &out.gate_crossings;
    assert!(c.windows(2).all(|w| w[0].t_s <= w[1].t_s));
    for gate in &out.summary.gates {
        let n = c
            .iter()
            .filter(|g| g.gate_m == gate.chainage_m && (3600.0..=10_800.0).contains(&g.t_s))
            .count() as u64;
        assert_eq!(n, gate.crossings, "{gate:?}");
    }
    for r in out.ships.iter().filter(|r| r.exit_s.is_finite()) {
        let at = |gate_m: f64| {
            c.iter()
                .find(|g| g.id == r.id && g.gate_m == gate_m)
                .unwrap()
                .t_s
        };
        assert!(r.entered_s < at(1000.0) && at(1000.0) < at(4000.0) && at(4000.0) < r.exit_s);
        assert_eq!(at(1000.0), r.gate_s);
    }
}

#[test]
fn a_two_way_run_labels_each_direction_in_series_and_crossings() {
    let text = std::fs::read_to_string("scenarios/two-way.toml").unwrap();
    let scenario = fairway::scenario::resolve::parse("scenarios/two-way.toml", &text).unwrap();
    let out = run(&scenario, &mut |_, _| {});
    for d in ["down", "up"] {
        let series = out.timeseries.iter().filter(|r| r.direction == d).count();
        assert_eq!(series * 2, out.timeseries.len(), "{d}");
        let gates = out
            .timeseries_gates
            .iter()
            .filter(|r| r.direction == d)
            .count();
        assert_eq!(gates * 2, out.timeseries_gates.len(), "{d}");
        assert!(out.gate_crossings.iter().any(|g| g.direction == d), "{d}");
    }
    assert!(out.gate_crossings.windows(2).all(|w| w[0].t_s <= w[1].t_s));
    assert_eq!(
        out.directions
            .iter()
            .map(|d| d.ships.len() as u64)
            .sum::<u64>(),
        out.summary.ships_entered
    );
}
