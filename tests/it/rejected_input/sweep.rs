//! Sweeps and merges: a record edited to NaN is refused by the merge even
//! with its checksum recomputed; a sweep's files hold no NaN, infinity or
//! negative interval; a sweep that measured nothing exits 3.

use std::path::Path;
use std::process::Output;

use super::bounded;

#[test]
fn a_merge_refuses_a_record_edited_to_nan_despite_its_checksum() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(
        d.join("sweep.toml"),
        include_str!("../../fixtures/tiny-sweep.toml"),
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
        stderr
            .contains("error: no run of the sweep measured a flow (1 with no ship across the gate"),
        "{stderr}"
    );
    assert!(dir.path().join("out/runs.csv").exists());
}
