//! Results that cannot be: refused with their key before the run, or said
//! in words, never printed as a number with exit 0. A fairway, gate or
//! region that holds no blocking area and a blocking area smaller than its
//! ship are refused; a wait no ship had, a drift held at the linear
//! model's limit, a packing above a limit and a headway shorter than the
//! ship are said in words; the design tools print only finite, positive
//! geometry; no ship enters before it arrives; a run that measured nothing
//! exits 3; every run, straight or on a GeoJSON centreline, writes the same
//! summary keys.

use std::path::Path;

use super::{bounded, prints_no_impossible_number, refused, run_with, run_with_all};

#[test]
fn a_fairway_gate_or_region_without_a_blocking_area_is_refused() {
    // 25 m ships: r = 201.4 m. A 20 m fairway once gave 1800 ships/h and a
    // packing of 8.9.
    run_with(
        "fairway.length_m=20",
        &["fairway.length_m", "cannot hold a blocking area", "403 m"],
    );
    run_with("fairway.length_m=402", &["fairway.length_m", "403 m"]);
    run_with(
        "measure.gate_x_m=150",
        &[
            "measure.gate_x_m",
            "within one blocking area",
            "from 202 m to 4798 m",
        ],
    );
    run_with("measure.gate_x_m=4850", &["measure.gate_x_m", "4798 m"]);
    run_with(
        "measure.gate_chainage_m=[2500,100]",
        &["measure.gate_chainage_m", "the gate at 100 m"],
    );
    run_with(
        "measure.region_x_m=[1000,1100]",
        &[
            "measure.region_x_m",
            "shorter than one blocking area",
            "202 m",
        ],
    );
}

#[test]
fn a_blocking_area_smaller_than_its_ship_is_refused_everywhere() {
    refused(
        &[
            "capacity",
            "--lpp",
            "25",
            "--width",
            "250",
            "--speed-exponent",
            "5",
            "--speed-kn",
            "0.5",
        ],
        &["smaller than the ship's own hull", "r 1.5e-4 m"],
    );
    run_with_all(
        &[
            "blocking.speed_exponent=5",
            r#"fleet.speed={kind="fixed",speed_kn=0.5}"#,
        ],
        &[
            "blocking.speed_exponent",
            "smaller than the ship's own hull",
        ],
    );
    // s = 0.05 r = 10.1 m holds the 6.0 m breadth; r_scale 0.1 gives r 20.1 m
    // < Lpp.
    run_with(
        "blocking.r_scale=0.1",
        &["blocking.r_scale", "r 20.1 m", "Lpp 25.0 m"],
    );
    let dir = tempfile::tempdir().unwrap();
    let sweep = format!(
        "{}\n[sweep]\nreplicates = 1\n[sweep.axes]\n\"blocking.r_scale\" = [1.0, 0.1]\n",
        fairway::scenario::DEFAULT_SCENARIO_TOML
    );
    let path = dir.path().join("s.toml");
    std::fs::write(&path, sweep).unwrap();
    refused(
        &["sweep", path.to_str().unwrap(), "--out", "out"],
        &["blocking.r_scale", "smaller than the ship's own hull"],
    );
}

#[test]
fn a_demand_no_window_ship_could_meet_says_so_instead_of_nan() {
    let stdout = prints_no_impossible_number(&[
        "run",
        "--set",
        r#"demand={kind="poisson",ships_per_h=10000}"#,
        "--out",
        "out",
    ]);
    assert!(
        stdout.contains(
            "no ship that arrived in the window had entered by the end of the run, so there is \
             no wait to report"
        ),
        "{stdout}"
    );
}

#[test]
fn a_drift_held_at_the_linear_models_limit_is_said() {
    let stdout = prints_no_impossible_number(&[
        "run",
        "--set",
        "wind={speed_mps=100,from_deg=90}",
        "--out",
        "out",
    ]);
    assert!(
        stdout.contains("drift 30.00° (capped: the linear model's limit)"),
        "{stdout}"
    );
    assert!(
        stdout.contains("warning: the wind drives the reference ship past the 30° drift"),
        "{stdout}"
    );
}

#[test]
fn design_tools_print_finite_positive_geometry_in_their_domain() {
    for lpp in ["1", "12.5", "100", "500"] {
        for (speed, rudder) in [("0.5", "1"), ("60", "45"), ("12", "35")] {
            let out = bounded(
                Path::new("."),
                &[
                    "manoeuvre",
                    "--lpp",
                    lpp,
                    "--speed-kn",
                    speed,
                    "--rudder-deg",
                    rudder,
                    "--json",
                ],
            );
            let text = String::from_utf8_lossy(&out.stdout);
            if out.status.success() {
                let v: serde_json::Value = serde_json::from_str(&text).unwrap();
                for key in ["/advance_m", "/transfer_m", "/tactical_diameter_m"] {
                    let x = v.pointer(key).and_then(serde_json::Value::as_f64);
                    assert!(
                        x.is_some_and(|x| x.is_finite() && x > 0.0),
                        "{lpp} {speed}: {key} {x:?}"
                    );
                }
            } else {
                // Out of the model's range: a clear error, never NaN.
                let stderr = String::from_utf8_lossy(&out.stderr);
                assert_eq!(out.status.code(), Some(2), "{stderr}");
                assert!(stderr.contains("outside the range"), "{stderr}");
            }
        }
    }
    // A box barge (C_B 1) is course-stable by eq. 2: no negative area.
    let out = bounded(
        Path::new("."),
        &[
            "rudder",
            "--lpp",
            "100",
            "--beam",
            "16",
            "--draught",
            "6",
            "--cb",
            "1",
            "--json",
        ],
    );
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(
        v.pointer("/murahashi_yamada/stability").unwrap().is_null(),
        "{v}"
    );
    assert!(
        v.pointer("/murahashi_yamada/required")
            .unwrap()
            .as_f64()
            .unwrap()
            > 0.0
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
}

#[test]
fn a_run_that_measures_nothing_says_so_and_exits_3() {
    // One ship every 100 h on average: this seed brings none in the window.
    let dir = tempfile::tempdir().unwrap();
    let out = bounded(
        dir.path(),
        &[
            "run",
            "--set",
            r#"demand={kind="poisson",ships_per_h=0.01}"#,
            "--set",
            "time.measure_h=0.5",
            "--out",
            "out",
        ],
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    assert!(stderr.contains("measured nothing"), "{stderr}");
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("out/summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["measured_nothing"], true);
    assert!(
        summary["warnings"]
            .to_string()
            .contains("nothing was measured")
    );
    // Its CSV files still have their headers.
    let gates = std::fs::read_to_string(dir.path().join("out/gates.csv")).unwrap();
    assert_eq!(gates, "t_s,ship_id,y_m,lpp_m,speed_kn\n");
    let relative = std::fs::read_to_string(dir.path().join("out/relative_positions.csv")).unwrap();
    assert!(
        relative.starts_with("t_s,follower_id,leader_id,xi_m,eta_m"),
        "{relative}"
    );
}

#[test]
fn every_run_writes_the_same_summary_keys() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(
        d.join("line.geojson"),
        r#"{"type": "LineString", "coordinates": [[10.0, 55.0], [10.15, 55.1]]}"#,
    )
    .unwrap();
    let text = fairway::scenario::DEFAULT_SCENARIO_TOML
        .replace("length_m = 5000.0", "centreline_geojson = \"line.geojson\"")
        .replace("warmup_h = 1.0", "warmup_h = 1.5")
        .replace("measure_h = 2.0", "measure_h = 0.5");
    std::fs::write(d.join("line.toml"), text).unwrap();
    let keys = |args: &[&str], out: &str| {
        let run = bounded(d, args);
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let summary: serde_json::Value =
            serde_json::from_slice(&std::fs::read(d.join(out).join("summary.json")).unwrap())
                .unwrap();
        let keys: Vec<String> = summary.as_object().unwrap().keys().cloned().collect();
        (keys, summary)
    };
    let (straight, _) = keys(&["run", "--out", "keihin"], "keihin");
    let (geojson, summary) = keys(&["run", "line.toml", "--out", "line"], "line");
    assert_eq!(straight, geojson);
    for key in [
        "fairway_length_m",
        "sections",
        "gates",
        "bottleneck",
        "level_of_service",
    ] {
        assert!(straight.iter().any(|k| k == key), "{key}");
    }
    // The geodesic length of (10, 55)–(10.15, 55.1), as the manifest has it.
    let length_m = summary["fairway_length_m"].as_f64().unwrap();
    assert!((length_m - 14_691.67).abs() < 0.01, "{length_m}");
    assert_eq!(summary["sections"].as_array().unwrap().len(), 1);
    assert_eq!(
        summary["gates"][0]["chainage_m"].as_f64(),
        Some(length_m / 2.0)
    );
}

#[test]
fn mixed_fleets_past_the_one_size_limit_say_reference_packing() {
    let scenario = fairway::scenario::load(
        Some(Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/scenarios/packing.toml"
        ))),
        &[r#"fleet.length={kind="lambda_uniform",lambda_min=1.2,lambda_max=1.8}"#.into()],
    )
    .unwrap()
    .0;
    let summary = fairway::sim::run::run(&scenario, &mut |_, _| {}).summary;
    // Σ rᵢsᵢ/A above 2/√3, the reference ship's ρ·r·s below it: small
    // ships fit two abreast in W = s of the reference ship.
    assert!(summary.packing_rs > 1.1547, "{}", summary.packing_rs);
    assert!(
        summary.packing_reference_rs < 1.0,
        "{}",
        summary.packing_reference_rs
    );
    let r_s = scenario.theory.r_m * scenario.theory.s_m;
    let by_hand = summary.density_per_km2 / 1e6 * r_s;
    assert!((summary.packing_reference_rs - by_hand).abs() < 1e-12);
    assert!(
        summary
            .warnings
            .iter()
            .any(|w| w
                .contains("above the hexagonal limit 1.1547, which holds for ships of one size")),
        "{:?}",
        summary.warnings
    );
    // One size: the two agree and nothing is said.
    let one = fairway::scenario::load(None, &[]).unwrap().0;
    let s = fairway::sim::run::run(&one, &mut |_, _| {}).summary;
    assert!((s.packing_rs - s.packing_reference_rs).abs() < 1e-9);
    assert!(!s.warnings.iter().any(|w| w.contains("hexagonal")));
}

#[test]
fn a_small_clearance_explains_a_packing_above_the_planes_limit() {
    let stdout = prints_no_impossible_number(&[
        "run",
        "--set",
        "fairway.bank_clearance_m=30",
        "--set",
        "time.warmup_h=0.3",
        "--set",
        "time.measure_h=0.3",
        "--out",
        "out",
    ]);
    assert!(
        stdout.contains(
            "warning: the measured packing ρ·r·s 1.292 lies above the hexagonal limit 1.1547 of \
             the open plane: with a bank clearance of 30.0 m, below s/2 = 55.4 m"
        ),
        "{stdout}"
    );
}

#[test]
fn capacity_gives_no_negative_headway_for_short_ships() {
    let stdout = prints_no_impossible_number(&["capacity", "--lpp", "2", "--width", "1000"]);
    assert!(
        stdout.contains("minimum headway    none: eq. 14 and 15 are shorter than the ship"),
        "{stdout}"
    );
    let json =
        prints_no_impossible_number(&["capacity", "--lpp", "2", "--width", "1000", "--json"]);
    let value: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert!(value["min_headway"].is_null(), "{json}");
}

#[test]
fn no_ship_enters_before_it_arrives() {
    let dir = tempfile::tempdir().unwrap();
    let out = bounded(
        dir.path(),
        &[
            "run",
            "--set",
            r#"demand={kind="poisson",ships_per_h=10000}"#,
            "--set",
            "time.warmup_h=0.3",
            "--set",
            "time.measure_h=0.3",
            "--out",
            "out",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(dir.path().join("out/ships.csv")).unwrap();
    let mut rows = text.lines();
    let header: Vec<&str> = rows.next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|c| *c == name).unwrap();
    let (wait, entered) = (column("wait_s"), column("entered_s"));
    let mut checked = 0;
    for row in rows {
        let cells: Vec<&str> = row.split(',').collect();
        for c in [wait, entered] {
            if let Ok(v) = cells[c].parse::<f64>() {
                assert!(v >= 0.0, "{row}");
                checked += 1;
            }
        }
    }
    assert!(checked > 100, "{checked}");
}
