//! Stalls: a fairway whose ships lock is never reported as a capacity. The
//! run names where and when ships stopped, lists it in `summary.json`,
//! marks the sweep's records, and exits with code 3; a fairway that flows,
//! with a queue in it or not, has no stall.

use super::common::fairway;

const GRIDLOCK: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/fixtures/gridlock-taper.toml"
);

fn summary(dir: &std::path::Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(dir.join("summary.json")).unwrap()).unwrap()
}

/// The gridlocking run into `dir` with `overrides`: its output and summary.
fn gridlock(
    dir: &std::path::Path,
    overrides: &[&str],
) -> (std::process::Output, serde_json::Value) {
    let mut args = vec!["run", GRIDLOCK, "--out", dir.to_str().unwrap()];
    for o in overrides {
        args.extend(["--set", o]);
    }
    let out = fairway(&args);
    (out, summary(dir))
}

#[test]
fn a_locked_taper_exits_3_naming_where_ships_stopped() {
    let root = tempfile::tempdir().unwrap();
    let (out, s) = gridlock(&root.path().join("out"), &[]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    assert!(stderr.contains("ships stalled in the window"), "{stderr}");
    let warning = stdout
        .lines()
        .find(|l| l.contains("stall: "))
        .unwrap_or_else(|| panic!("{stdout}"));
    assert!(
        warning.contains("93 ships stopped") && warning.contains("in the window"),
        "{warning}"
    );
    assert_eq!(s["stalled"], true);
    assert_eq!(
        s["measured_nothing"], false,
        "ships crossed before the lock"
    );
    let stalls = s["stalls"].as_array().unwrap();
    assert_eq!(stalls.len(), 1, "{stalls:?}");
    let stall = &stalls[0];
    // The taper runs from chainage 2 000 m to 2 500 m; the ships stop at
    // it, and stay stopped to the end of the run (7 560 s).
    let chainage_m = stall["chainage_m"].as_f64().unwrap();
    assert!((2000.0..=2500.0).contains(&chainage_m), "{stall}");
    assert_eq!(stall["to_s"].as_f64().unwrap(), 7_560.0);
    let from_s = stall["from_s"].as_f64().unwrap();
    assert!(from_s < 7_560.0 - 300.0, "{stall}");
    // Every ship present at the end is stopped in the lock.
    assert_eq!(stall["ships"], s["ships_present"], "{stall}");
    assert_eq!(stall["direction"], "down");
}

#[test]
fn the_stall_time_sets_when_a_lock_is_seen() {
    let root = tempfile::tempdir().unwrap();
    let (_, short) = gridlock(&root.path().join("short"), &[]);
    // Longer than the whole run: no ship can be stopped for that long.
    let (out, never) = gridlock(&root.path().join("never"), &["measure.stall_after_s=20000"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert_eq!(never["stalls"].as_array().unwrap().len(), 0);
    assert_eq!(never["stalled"], false);
    // Twice the default: the same lock, the same ships at the same place,
    // its start known to the longer look interval (60 s instead of 30 s).
    let (_, long) = gridlock(&root.path().join("long"), &["measure.stall_after_s=600"]);
    let (a, b) = (&short["stalls"][0], &long["stalls"][0]);
    assert_eq!(
        (&a["ships"], &a["chainage_m"]),
        (&b["ships"], &b["chainage_m"])
    );
    let (a_s, b_s) = (a["from_s"].as_f64().unwrap(), b["from_s"].as_f64().unwrap());
    assert!((a_s - b_s).abs() <= 60.0, "{a} {b}");
}

#[test]
fn a_queue_discharging_through_a_narrowing_is_no_stall() {
    // Ships wait in the fairway to merge at the narrowing, some for more
    // than five minutes, while the gate past it counts ships all along.
    let root = tempfile::tempdir().unwrap();
    let out_dir = root.path().join("out");
    let scenario = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/narrowing.toml");
    let out = fairway(&["run", scenario, "--out", out_dir.to_str().unwrap()]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let s = summary(&out_dir);
    assert_eq!(s["stalls"].as_array().unwrap().len(), 0, "{}", s["stalls"]);
    assert_eq!(s["stalled"], false);
}

#[test]
fn a_sweep_marks_its_stalled_runs() {
    let root = tempfile::tempdir().unwrap();
    let scenario = root.path().join("taper.toml");
    let text = std::fs::read_to_string(GRIDLOCK).unwrap()
        + "\n[sweep]\nreplicates = 1\n\n[sweep.axes]\n\"behaviour.lateral_speed_mps\" = [0.0, 0.5]\n";
    std::fs::write(&scenario, text).unwrap();
    let out_dir = root.path().join("out");
    let out = fairway(&[
        "sweep",
        scenario.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    // One of the two runs flows: the sweep measured, and warns.
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(
        stderr.contains("ships stalled in 1 of the 2 runs"),
        "{stderr}"
    );
    // The table's stalled column: the replicates that stalled of all.
    let stdout = String::from_utf8_lossy(&out.stdout);
    let header = stdout.lines().find(|l| l.contains("flow/h")).unwrap();
    assert!(header.trim_end().ends_with("stalled"), "{stdout}");
    let row = |lateral: &str| {
        stdout
            .lines()
            .find(|l| l.trim_start().starts_with(lateral))
            .unwrap_or_else(|| panic!("{stdout}"))
            .split_whitespace()
            .last()
            .unwrap()
            .to_string()
    };
    assert_eq!((row("0.0"), row("0.5")), ("1/1".into(), "0/1".into()));
    let mut runs = csv::Reader::from_path(out_dir.join("runs.csv")).unwrap();
    let header = runs.headers().unwrap().clone();
    let lateral = header
        .iter()
        .position(|h| h == "behaviour.lateral_speed_mps")
        .unwrap();
    let stalled = header.iter().position(|h| h == "stalled").unwrap();
    let mut seen: Vec<(String, String)> = runs
        .records()
        .map(|r| {
            let r = r.unwrap();
            (r[lateral].to_string(), r[stalled].to_string())
        })
        .collect();
    seen.sort();
    assert_eq!(
        seen,
        [
            ("0.0".to_string(), "true".to_string()),
            ("0.5".to_string(), "false".to_string())
        ]
    );
    let mut summary = csv::Reader::from_path(out_dir.join("summary.csv")).unwrap();
    let header = summary.headers().unwrap().clone();
    let column = header.iter().position(|h| h == "stalled_runs").unwrap();
    let counts: Vec<String> = summary
        .records()
        .map(|r| r.unwrap()[column].to_string())
        .collect();
    assert_eq!(counts.iter().filter(|c| *c == "1").count(), 1, "{counts:?}");
}
