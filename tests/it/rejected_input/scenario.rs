//! Scenario files and `--set` overrides: the shipped scenarios are valid;
//! a bad key or value is refused naming the file, line, column and key (an
//! override's error points at the override), and nothing is run or written
//! (`docs/simulator.md` §6).

use std::process::Command;

use fairway::scenario::resolve::parse;
use fairway::scenario::{DEFAULT_SCENARIO_TOML, overrides};

use super::{bounded, refused, run_with, run_with_all};

fn keihin_with(old: &str, new: &str) -> String {
    assert!(DEFAULT_SCENARIO_TOML.contains(old), "{old}");
    DEFAULT_SCENARIO_TOML.replacen(old, new, 1)
}

fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).expect(needle) + 1
}

#[test]
fn the_shipped_scenarios_are_valid() {
    // Every file in scenarios/, and every grid point of the sweeps (each is
    // validated as a scenario when the sweep loads).
    let mut seen = 0;
    for entry in std::fs::read_dir("scenarios").unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let name = path.display().to_string();
        let text = std::fs::read_to_string(&path).unwrap();
        fairway::scenario::load(Some(&path), &[]).unwrap_or_else(|e| panic!("{e}"));
        if text.contains("[sweep]") {
            fairway::sweep::grid::Sweep::load(&name, &text).unwrap_or_else(|e| panic!("{e}"));
        }
        seen += 1;
    }
    assert!(seen >= 12, "{seen} scenarios");
}

#[test]
fn unknown_keys_are_rejected_with_their_line() {
    let text = keihin_with("width_m = 250.0", "width_m = 250.0\nwidht_m = 3.0");
    let e = parse("k.toml", &text).unwrap_err();
    assert_eq!(e.source_name, "k.toml");
    assert_eq!(e.line, line_of(&text, "widht_m"));
    assert_eq!(e.key, "fairway.widht_m");
    assert!(e.message.contains("unknown field"), "{e}");
}

#[test]
fn bad_values_name_their_key() {
    let cases = [
        (
            "width_m = 250.0",
            "width_m = -250.0",
            "fairway.width_m",
            "must be above 0 and at most 100000 m, got -250",
        ),
        (
            "dt_s = 1.0",
            "dt_s = 0.0",
            "time.dt_s",
            "must be above 0 and at most 3600 s, got 0",
        ),
        (
            "dt_s = 1.0",
            "dt_s = 200.0",
            "time.dt_s",
            "half the smallest blocking area",
        ),
        (
            "policy = \"earliest\"",
            "policy = \"nearest\"",
            "entry.policy",
            "unknown variant",
        ),
        (
            "width_m = 250.0",
            "width_m = 100.0",
            "fairway.width_m",
            "below a single lane",
        ),
        (
            "lpp_m = 25.0 }",
            "lpp_m = 0.0 }",
            "fleet.length.lpp_m",
            "lpp_m must be a finite number > 0",
        ),
        (
            "lpp_m = 25.0 }",
            "lpp_m = 600.0 }",
            "fleet.length",
            "every length must be from 1 to 500 m",
        ),
        (
            "lateral_speed_mps = 0.0",
            "lateral_speed_mps = -1.0",
            "behaviour.lateral_speed_mps",
            "must be from 0 to 20 m/s, got -1",
        ),
        (
            "seed = 20261213",
            "seed = -4",
            "seed",
            "from 0 to 18446744073709551615",
        ),
    ];
    for (old, new, key, needle) in cases {
        let text = keihin_with(old, new);
        let e = parse("k.toml", &text).unwrap_err();
        assert_eq!(e.key, key, "{new}: {e}");
        assert_eq!(
            e.line,
            line_of(&text, new.split('=').next().unwrap().trim()),
            "{new}: {e}"
        );
        assert!(e.to_string().contains(needle), "{new}: {e}");
        assert!(
            e.to_string().starts_with(&format!("k.toml:{}:", e.line)),
            "{e}"
        );
    }
}

#[test]
fn overrides_are_validated_like_the_file() {
    let edited = overrides::apply(DEFAULT_SCENARIO_TOML, &["fairway.width_m=-3".into()]).unwrap();
    let e = parse("k.toml with --set", &edited).unwrap_err();
    assert_eq!(e.key, "fairway.width_m");
    let ok = overrides::apply(DEFAULT_SCENARIO_TOML, &["fairway.width_m=400".into()]).unwrap();
    assert_eq!(parse("k.toml", &ok).unwrap().fairway.width_m, 400.0);
}

#[test]
fn the_cli_writes_nothing_on_error() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("bad.toml");
    std::fs::write(
        &scenario,
        keihin_with("measure_h = 2.0", "measure_h = 2.0\nspeed = 3"),
    )
    .unwrap();
    let out_dir = dir.path().join("out");
    let output = Command::new(env!("CARGO_BIN_EXE_fairway"))
        .arg("run")
        .arg(&scenario)
        .arg("--out")
        .arg(&out_dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("bad.toml:"), "{stderr}");
    assert!(stderr.contains("`time.speed`"), "{stderr}");
    assert!(!out_dir.exists());
    assert!(output.stdout.is_empty());

    let missing = Command::new(env!("CARGO_BIN_EXE_fairway"))
        .args(["run", "no/such/file.toml"])
        .output()
        .unwrap();
    assert_eq!(missing.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&missing.stderr).contains("cannot read scenario no/such/file.toml")
    );

    let bad_set = Command::new(env!("CARGO_BIN_EXE_fairway"))
        .args(["run", "--set", "fairway.width_m=-1", "--out"])
        .arg(&out_dir)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&bad_set.stderr);
    assert_eq!(bad_set.status.code(), Some(2));
    // The message points at the override, not at a line of the file.
    assert!(
        stderr.contains("(built in): --set fairway.width_m=-1: `fairway.width_m`"),
        "{stderr}"
    );
    assert!(!out_dir.exists());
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
fn absurd_fleet_values_are_blamed_on_themselves_not_the_step() {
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
fn a_negative_nan_or_unordered_rate_profile_is_refused() {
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
