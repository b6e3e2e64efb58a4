//! Careless and hostile inputs, each class run through the binary under a
//! time limit and (where `prlimit` exists) a 2 GB address-space limit: the
//! exit code is 2, the message is one line naming the key, flag or path,
//! and nothing is written.

use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Runs the binary in `dir`, killed after 30 s, memory-capped when it can be.
fn bounded(dir: &Path, args: &[&str]) -> Output {
    let bin = env!("CARGO_BIN_EXE_fairway");
    let capped = Path::new("/usr/bin/prlimit").exists();
    let mut command = if capped {
        let mut c = Command::new("/usr/bin/prlimit");
        c.args(["--as=2000000000", "--", bin]);
        c
    } else {
        Command::new(bin)
    };
    let mut child = command
        .args(args)
        .current_dir(dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    let started = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if started.elapsed() > Duration::from_secs(30) {
            let _ = child.kill();
            panic!("{args:?} ran for more than 30 s");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().unwrap()
}

fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// `args` fail with exit 2 and one line on stderr containing every needle,
/// and leave their folder as it was.
fn refused(args: &[&str], needles: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("input.txt"), "a user's file").unwrap();
    let before = listing(dir.path());
    let out = bounded(dir.path(), args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    // One line of message (clap adds only its pointer to --help).
    let message: Vec<&str> = stderr
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with("For more information"))
        .collect();
    assert_eq!(message.len(), 1, "{args:?}: {stderr}");
    assert!(message[0].starts_with("error: "), "{args:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    for needle in needles {
        assert!(
            stderr.contains(needle),
            "{args:?}: no `{needle}` in {stderr}"
        );
    }
    assert_eq!(listing(dir.path()), before, "{args:?} wrote something");
}

fn run_with(set: &str, needles: &[&str]) {
    refused(&["run", "--set", set, "--out", "out"], needles);
}

#[test]
fn huge_or_tiny_scenario_values_are_refused_with_their_key() {
    run_with(
        "fairway.length_m=1e12",
        &["fairway.length_m", "1000000 m", "1e12"],
    );
    run_with("fairway.width_m=1e12", &["fairway.width_m", "100000 m"]);
    run_with(
        "entry.lane_spacing_m=1e-6",
        &["entry.lane_spacing_m", "1e-6"],
    );
    run_with(
        r#"demand={kind="poisson",ships_per_h=1e12}"#,
        &["demand.ships_per_h", "10000 ships/h"],
    );
    run_with("time.dt_s=1e-9", &["time.dt_s", "steps"]);
    run_with(
        "measure.interval_s=0.5",
        &["measure.interval_s", "from 1 to", "0.5"],
    );
    run_with_all(
        &["time.measure_h=9000", "measure.interval_s=60"],
        &["measure.interval_s", "intervals", "100000"],
    );
    // Two-way settings on a one-way fairway, and halves too narrow.
    run_with(
        "traffic.separation_m=10",
        &["traffic.separation_m", "two-way traffic only"],
    );
    run_with_all(
        &[
            "traffic.directions=\"two-way\"",
            "traffic.passing_distance_m=200",
        ],
        &["traffic.passing_distance_m", "leave each direction 25.0 m"],
    );
}

#[test]
fn absurd_fleet_values_are_blamed_on_themselves_not_on_the_step() {
    for (set, key) in [
        (
            r#"fleet.speed={kind="regression",residual_sd=10}"#,
            "residual_sd",
        ),
        (r#"fleet.speed={kind="fixed",speed_kn=1e6}"#, "speed_kn"),
        ("blocking.r_scale=1e-6", "blocking.r_scale"),
        (r#"fleet.length={kind="fixed",lpp_m=1e-3}"#, "fleet.length"),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out = bounded(dir.path(), &["run", "--set", set, "--out", "out"]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{set}: {stderr}");
        assert!(stderr.contains(key), "{set}: {stderr}");
        assert!(
            !stderr.contains("dt_s"),
            "{set}: blamed on the step: {stderr}"
        );
    }
}

#[test]
fn runs_too_large_for_a_laptop_are_refused_before_they_start() {
    // About 5e6 ships at close packing: more than a run may hold.
    run_with_all(
        &["fairway.width_m=100000", "fairway.length_m=1000000"],
        &["fairway.length_m", "ships at close packing"],
    );
    // 5e4 ships for 1000 h of 1 s steps: about 2e11 ship-updates.
    run_with_all(
        &[
            "fairway.width_m=50000",
            "fairway.length_m=20000",
            "time.measure_h=1000",
        ],
        &["ship-updates", "--allow-long"],
    );
    // A window that closes before the first ship can reach the gate.
    run_with_all(
        &[
            "fairway.length_m=900000",
            "time.warmup_h=0.1",
            "time.measure_h=0.1",
        ],
        &["time.measure_h", "before the first ship can reach the gate"],
    );
}

fn run_with_all(sets: &[&str], needles: &[&str]) {
    let mut args = vec!["run", "--out", "out"];
    for s in sets {
        args.extend(["--set", s]);
    }
    refused(&args, needles);
}

#[test]
fn design_tools_refuse_what_would_print_nan_inf_or_negative_geometry() {
    refused(
        &["manoeuvre", "--lpp", "100", "--speed-kn", "0.01"],
        &["--speed-kn", "0.5 to 60 kn"],
    );
    refused(
        &["manoeuvre", "--lpp", "100", "--rudder-deg", "0.001"],
        &["--rudder-deg"],
    );
    refused(
        &[
            "manoeuvre",
            "--lpp",
            "100",
            "--k-prime",
            "1e6",
            "--t-prime",
            "1",
        ],
        &["--k-prime", "1e6"],
    );
    refused(
        &[
            "rudder",
            "--lpp",
            "1e-300",
            "--beam",
            "16",
            "--draught",
            "6",
            "--cb",
            "0.7",
        ],
        &["--lpp", "1e-300"],
    );
    refused(
        &["capacity", "--lpp", "25", "--width", "1e300"],
        &["width_m"],
    );
    refused(
        &["wind", "--ship-type", "tug", "--angles", "0:180:1e-9"],
        &["--angles", "at most 100000"],
    );
    refused(&["headway", "--samples", "100000000"], &["--samples"]);
}

#[test]
fn design_tools_print_only_finite_positive_geometry_across_their_domain() {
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
fn set_repairs_a_bad_value_in_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let text =
        fairway::scenario::DEFAULT_SCENARIO_TOML.replace("width_m = 250.0", "width_m = -5.0");
    std::fs::write(dir.path().join("bad.toml"), text).unwrap();
    let alone = bounded(dir.path(), &["run", "bad.toml", "--out", "a"]);
    assert_eq!(alone.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&alone.stderr).contains("bad.toml:"));
    let repaired = bounded(
        dir.path(),
        &[
            "run",
            "bad.toml",
            "--set",
            "fairway.width_m=250",
            "--set",
            "time.measure_h=0.2",
            "--out",
            "b",
        ],
    );
    assert!(
        repaired.status.success(),
        "{}",
        String::from_utf8_lossy(&repaired.stderr)
    );
}

#[test]
fn an_os_error_is_printed_once() {
    let dir = tempfile::tempdir().unwrap();
    let out = bounded(dir.path(), &["run", "missing.toml"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(stderr.matches("No such file").count(), 1, "{stderr}");
    assert!(stderr.contains("missing.toml"));
}

#[test]
fn a_closed_pipe_ends_quietly() {
    let dir = tempfile::tempdir().unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_fairway"))
        .args(["wind", "--ship-type", "tug", "--angles", "0:180:0.01"])
        .current_dir(dir.path())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    // The reader is gone: the rest of the table meets a closed pipe.
    let out = child.wait_with_output().unwrap();
    assert!(first.starts_with("tug"), "{first}");
    assert!(out.status.success(), "{:?}", out.status);
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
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
fn a_rate_profile_with_a_negative_nan_or_unordered_piece_is_refused() {
    for (rates, needles) in [
        ("[[0, 60], [1, -5]]", &["demand.rates", "pair 2", "-5"][..]),
        ("[[0, 60], [1, nan]]", &["demand.rates", "pair 2", "NaN"]),
        (
            "[[0, 60], [2, 10], [1, 30]]",
            &["demand.rates", "pair 3", "increase"],
        ),
        ("[[1, 60]]", &["demand.rates", "hour 0"]),
        (
            "[[0, 0], [1, 0]]",
            &["demand.rates", "no ship would arrive"],
        ),
        ("[]", &["demand.rates", "pairs"]),
    ] {
        run_with(
            &format!("demand={{kind=\"profile\", rates={rates}}}"),
            needles,
        );
    }
}

#[test]
fn bad_ais_options_and_inputs_are_refused_with_their_flag_or_file() {
    let fixture = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/ais/dma-2024.csv"
    );
    refused(
        &["observe", fixture, "--sample-s", "0.001"],
        &["--sample-s", "from 1 to 3600 s"],
    );
    refused(
        &["observe", fixture, "--max-gap-s", "1e9"],
        &["--max-gap-s", "86400"],
    );
    refused(
        &["observe", fixture, "--min-sog-kn", "-1"],
        &["--min-sog-kn"],
    );
    refused(
        &["observe", fixture, "--ship-type", "boats"],
        &["`boats` is not a ship type"],
    );
    refused(
        &["fit", fixture, "--area", "nowhere.geojson"],
        &["nowhere.geojson"],
    );
    refused(
        &["observe", "input.txt"],
        &["input.txt:1:", "neither a MarineCadastre"],
    );
    refused(&["fit", "input.txt"], &["input.txt:1:"]);
    refused(
        &[
            "run",
            "--replay",
            "--replay-interval-s",
            "0",
            "--out",
            "out",
        ],
        &["--replay-interval-s"],
    );
    refused(&["replay", "."], &["is not a run's output folder"]);
}

// GeoJSON positions that are not [longitude, latitude]: refused with the
// file and the position's place in the geometry, by `run` (a centreline)
// and by `observe` and `fit` (an area).

#[test]
fn run_refuses_a_centreline_position_of_one_number_with_its_file_and_index() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/approach.toml"
    ))
    .unwrap();
    std::fs::write(dir.path().join("approach.toml"), scenario).unwrap();
    std::fs::write(
        dir.path().join("approach.geojson"),
        r#"{"type": "LineString", "coordinates": [[-30.0, 40.0], [-29.93], [-29.88, 40.035]]}"#,
    )
    .unwrap();
    let toml = dir.path().join("approach.toml");
    refused(
        &["run", toml.to_str().unwrap(), "--out", "out"],
        &[
            "fairway.centreline_geojson",
            "approach.geojson has a position of 1 number at coordinates[1] of its LineString \
             ([-29.93]); a position is [longitude, latitude]",
        ],
    );
}

#[test]
fn observe_and_fit_refuse_an_area_position_of_one_number_with_its_file_and_index() {
    let dir = tempfile::tempdir().unwrap();
    let area = dir.path().join("area.geojson");
    std::fs::write(
        &area,
        r#"{"type": "Polygon", "coordinates": [[[12.5, 55.6], [12.7], [12.7, 55.8], [12.5, 55.6]]]}"#,
    )
    .unwrap();
    let fixture = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/ais/dma-2024.csv"
    );
    for command in ["observe", "fit"] {
        refused(
            &[command, fixture, "--area", area.to_str().unwrap()],
            &[
                "area.geojson: has a position of 1 number at coordinates[0][1] of its Polygon \
               ([12.7]); a position is [longitude, latitude]",
            ],
        );
    }
}

// Results that cannot be: refused with their key, or said in words, never
// printed as a number with exit 0.

#[test]
fn a_fairway_gate_or_region_that_holds_no_blocking_area_is_refused() {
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
fn a_blocking_area_smaller_than_its_ship_is_refused_by_every_command() {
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

/// Runs `args` in a fresh folder; exit 0, and neither `NaN` nor `inf` in
/// what it printed.
fn prints_no_impossible_number(args: &[&str]) -> String {
    let dir = tempfile::tempdir().unwrap();
    let out = bounded(dir.path(), args);
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{args:?}: {stderr}");
    for word in ["NaN", "inf"] {
        assert!(!stdout.contains(word), "{args:?} printed {word}: {stdout}");
    }
    stdout
}

#[test]
fn a_demand_no_ship_of_the_window_could_meet_says_so_instead_of_nan() {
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
fn design_tools_refuse_a_rudder_past_its_limit_and_models_outside_their_range() {
    refused(
        &["headway", "--lpp", "1"],
        &[
            "--lpp 1",
            "eq. 14 gives a headway of -0.5 m",
            "at least 11.7 m",
        ],
    );
    refused(
        &["headway", "--lpp", "25,11"],
        &["--lpp 11", "shorter than the ship itself"],
    );
    refused(
        &["manoeuvre", "--lpp", "25", "--bend-radius-m", "1"],
        &["steady rudder of 1076.1°", "limit of 35°", "30.8 m"],
    );
    refused(
        &[
            "manoeuvre",
            "--lpp",
            "25",
            "--bend-radius-m",
            "1000",
            "--turn-deg",
            "0",
        ],
        &["--turn-deg 0 is a straight lane"],
    );
    refused(
        &[
            "rudder",
            "--lpp",
            "1",
            "--beam",
            "100",
            "--draught",
            "50",
            "--cb",
            "0.7",
        ],
        &["--lpp / --beam", "from 3 to 12", "0.01"],
    );
    refused(
        &[
            "rudder",
            "--lpp",
            "140",
            "--beam",
            "20",
            "--draught",
            "1",
            "--cb",
            "0.7",
        ],
        &["--beam / --draught", "from 1.5 to 6", "got 20"],
    );
    let stdout =
        prints_no_impossible_number(&["manoeuvre", "--lpp", "25", "--bend-radius-m", "31"]);
    assert!(stdout.contains("rudder: steady 34.71°"), "{stdout}");
}

#[test]
fn a_merge_refuses_a_record_edited_to_nan_even_with_its_checksum_recomputed() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(
        d.join("sweep.toml"),
        include_str!("../fixtures/tiny-sweep.toml"),
    )
    .unwrap();
    let out = bounded(d, &["sweep", "sweep.toml", "--out", "s", "--shard", "0/1"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let records = d.join("s/shards/shard-0-of-1.csv");
    let text = std::fs::read_to_string(&records).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let flow = lines[0]
        .split(',')
        .position(|c| c == "flow_ships_per_h")
        .unwrap();
    let mut cells: Vec<&str> = lines[1].split(',').collect();
    cells[flow] = "NaN";
    lines[1] = cells.join(",");
    let edited = lines.join("\n") + "\n";
    std::fs::write(&records, &edited).unwrap();
    let marker_path = d.join("s/shards/shard-0-of-1.done");
    let mut marker: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&marker_path).unwrap()).unwrap();
    marker["records_sha256"] = fairway::sweep::shard::sha256_hex(edited.as_bytes()).into();
    std::fs::write(&marker_path, serde_json::to_vec_pretty(&marker).unwrap()).unwrap();
    let out = bounded(d, &["sweep", "merge", "s"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("flow_ships_per_h: `NaN` is not a finite number"),
        "{stderr}"
    );
    assert!(!String::from_utf8_lossy(&out.stdout).contains("NaN"));
    assert!(!d.join("s/runs.csv").exists());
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
fn unknown_keys_of_saturated_demand_are_refused() {
    run_with(
        r#"demand={kind="saturated",ships_per_h=50}"#,
        &["demand", "unknown field `ships_per_h`"],
    );
}

#[test]
fn a_seed_is_any_u64_and_out_of_range_seeds_say_the_range() {
    let dir = tempfile::tempdir().unwrap();
    let out = bounded(
        dir.path(),
        &[
            "run",
            "--set",
            "seed=18446744073709551615",
            "--set",
            "time.measure_h=0.2",
            "--out",
            "out",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("out/summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["seed"].as_u64(), Some(u64::MAX));
    for seed in ["-1", "18446744073709551616"] {
        run_with(
            &format!("seed={seed}"),
            &["`seed`", "from 0 to 18446744073709551615", seed],
        );
    }
}

#[test]
fn an_error_in_an_override_points_at_the_override() {
    // The gate key is not in the built-in file: the message once pointed at
    // line 33, past its end.
    refused(
        &["run", "--set", "measure.gate_x_m=-1", "--out", "out"],
        &[
            "error: scenarios/keihin-canal.toml (built in): --set measure.gate_x_m=-1: \
             `measure.gate_x_m`: must lie inside the fairway",
        ],
    );
    // An override that adds a line to a table, and an error in a later key of
    // the file: the key's own line in the file, not the edited text's.
    let dir = tempfile::tempdir().unwrap();
    let text = fairway::scenario::DEFAULT_SCENARIO_TOML.replace("dt_s = 1.0", "dt_s = -1.0");
    let line = 1 + text.lines().position(|l| l.starts_with("dt_s")).unwrap();
    let path = dir.path().join("d.toml");
    std::fs::write(&path, &text).unwrap();
    refused(
        &[
            "run",
            path.to_str().unwrap(),
            "--set",
            "fairway.bank_clearance_m=30",
            "--out",
            "out",
        ],
        &[&format!(
            "d.toml with --set fairway.bank_clearance_m=30:{line}:1: `time.dt_s`"
        )],
    );
}

#[test]
fn histogram_weights_that_overflow_name_their_key() {
    run_with(
        r#"fleet.length={kind="histogram",lpp_edges_m=[20,30,40],weights=[1e308,1e308]}"#,
        &[
            "fleet.length.weights",
            "add up to more than the largest number",
        ],
    );
}

#[test]
fn threads_and_scenario_files_have_bounds() {
    refused(
        &[
            "sweep",
            concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/tests/fixtures/tiny-sweep.toml"
            ),
            "--threads",
            "100000",
            "--out",
            "out",
        ],
        &["--threads", "from 0 (one per core) to 1024"],
    );
    refused(&["run", "/dev/zero"], &["/dev/zero is larger than 4 MiB"]);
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
fn a_mixed_fleet_packed_above_the_one_size_limit_is_said_with_its_reference_packing() {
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
fn a_bank_clearance_below_half_the_breadth_is_refused() {
    run_with_all(
        &["fairway.width_m=1", "fairway.bank_clearance_m=0"],
        &[
            "`fairway.bank_clearance_m`",
            "less than half the breadth of a 25 m ship (2.984 m)",
        ],
    );
    refused(
        &[
            "capacity",
            "--lpp",
            "25",
            "--width",
            "1",
            "--bank-clearance",
            "0",
        ],
        &["bank_clearance_m 0 m is less than half the breadth"],
    );
}

#[test]
fn a_packing_above_the_planes_limit_with_a_small_clearance_is_explained() {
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

/// A sweep of Poisson demand from the built-in Keihin base, one replicate
/// of 0.3 h each.
fn demand_sweep(dir: &Path, rates: &str) -> Output {
    let text = format!(
        "{}\n[sweep]\nreplicates = 1\n[sweep.axes]\n\"demand.ships_per_h\" = [{rates}]\n",
        fairway::scenario::DEFAULT_SCENARIO_TOML
            .replace(
                "kind = \"saturated\"",
                "kind = \"poisson\"\nships_per_h = 20.0"
            )
            .replace("warmup_h = 1.0", "warmup_h = 0.3")
            .replace("measure_h = 2.0", "measure_h = 0.3")
    );
    std::fs::write(dir.join("s.toml"), text).unwrap();
    bounded(dir, &["sweep", "s.toml", "--out", "out"])
}

#[test]
fn sweep_files_hold_no_nan_inf_or_negative_interval() {
    let dir = tempfile::tempdir().unwrap();
    let out = demand_sweep(dir.path(), "20.0, 10000.0");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for file in ["runs.csv", "summary.csv", "intervals.csv"] {
        let text = std::fs::read_to_string(dir.path().join("out").join(file)).unwrap();
        assert!(
            !text.contains("NaN") && !text.contains("inf"),
            "{file}: {text}"
        );
    }
    assert!(!String::from_utf8_lossy(&out.stdout).contains("NaN"));
}

#[test]
fn a_sweep_that_measured_nothing_exits_3() {
    let dir = tempfile::tempdir().unwrap();
    let out = demand_sweep(dir.path(), "0.01");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    assert!(
        stderr.contains("error: no run of the sweep measured anything"),
        "{stderr}"
    );
    assert!(dir.path().join("out/runs.csv").exists());
}

#[test]
fn tracks_with_impossible_speeds_are_refused_by_line() {
    let dir = tempfile::tempdir().unwrap();
    let tracks = dir.path().join("tracks.csv");
    std::fs::write(
        &tracks,
        "t_s,ship_id,x_m,y_m,heading_deg,lpp_m,speed_kn\n0,1,0,0,0,25,8\n10,1,41,0,0,25,-5\n",
    )
    .unwrap();
    refused(
        &["observe", tracks.to_str().unwrap()],
        &["tracks.csv:3:", "speed_kn must be from 0 to 60 kn, got -5"],
    );
}
