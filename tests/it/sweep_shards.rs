//! Sweeps : byte-identical outputs for any thread count and any
//! sharding, resume after a killed shard, refusal of missing or mismatched
//! shards, and validation of every grid point before any run.

use std::path::Path;
use std::process::Output;

const SWEEP: &str = include_str!("../fixtures/tiny-sweep.toml");

fn fairway(args: &[&str], dir: &Path) -> Output {
    crate::common::fairway_in(dir, args)
}

fn ok(output: Output) -> Output {
    assert!(
        output.status.success(),
        "{}\n{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    output
}

fn setup() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("sweep.toml"), SWEEP).unwrap();
    dir
}

fn read(dir: &Path, out: &str, file: &str) -> Vec<u8> {
    std::fs::read(dir.join(out).join(file)).unwrap_or_else(|e| panic!("{out}/{file}: {e}"))
}

#[test]
fn outputs_are_identical_for_any_threads_and_shards() {
    let dir = setup();
    let d = dir.path();
    ok(fairway(
        &["sweep", "sweep.toml", "--out", "one", "--threads", "1"],
        d,
    ));
    ok(fairway(
        &["sweep", "sweep.toml", "--out", "two", "--threads", "2"],
        d,
    ));
    for i in 0..3 {
        let shard = format!("{i}/3");
        ok(fairway(
            &["sweep", "sweep.toml", "--out", "sharded", "--shard", &shard],
            d,
        ));
    }
    ok(fairway(&["sweep", "merge", "sharded"], d));
    for file in ["runs.csv", "summary.csv", "intervals.csv"] {
        let reference = read(d, "one", file);
        assert_eq!(reference, read(d, "two", file), "{file}: 1 vs 2 threads");
        assert_eq!(
            reference,
            read(d, "sharded", file),
            "{file}: unsharded vs 3 shards"
        );
    }
    let runs = String::from_utf8(read(d, "one", "runs.csv")).unwrap();
    // 3 widths × 2 policies × 3 replicates, plus the header.
    assert_eq!(runs.lines().count(), 19);
    for file in [
        "manifest.json",
        "capacity_vs_width.svg",
        "capacity_vs_width.png",
        "packing_vs_width.svg",
        "packing_vs_width.png",
    ] {
        assert!(!read(d, "one", file).is_empty(), "{file}");
    }
    let png = read(d, "one", "capacity_vs_width.png");
    assert_eq!(&png[1..4], b"PNG");
}

#[test]
fn replicate_seeds_are_paired_across_grid_points() {
    let dir = setup();
    let d = dir.path();
    ok(fairway(&["sweep", "sweep.toml", "--out", "one"], d));
    let runs = String::from_utf8(read(d, "one", "runs.csv")).unwrap();
    let mut reader = csv::Reader::from_reader(runs.as_bytes());
    let header = reader.headers().unwrap().clone();
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    let (replicate, seed) = (col("replicate"), col("seed"));
    let mut seeds = std::collections::BTreeMap::new();
    for record in reader.records() {
        let r = record.unwrap();
        let previous = seeds.insert(r[replicate].to_string(), r[seed].to_string());
        if let Some(previous) = previous {
            assert_eq!(
                previous,
                r[seed].to_string(),
                "replicate {} has two seeds",
                &r[replicate]
            );
        }
    }
    assert_eq!(seeds.len(), 3);
}

#[test]
fn a_killed_shard_completes_nothing_and_its_rerun_completes_it() {
    let dir = setup();
    let d = dir.path();
    ok(fairway(
        &["sweep", "sweep.toml", "--out", "s", "--shard", "0/2"],
        d,
    ));
    let killed = fairway(
        &[
            "sweep",
            "sweep.toml",
            "--out",
            "s",
            "--shard",
            "1/2",
            "--abort-after-tasks",
            "2",
            "--threads",
            "1",
        ],
        d,
    );
    assert!(!killed.status.success());
    assert!(!d.join("s/shards/shard-1-of-2.done").exists());
    assert!(!d.join("s/shards/shard-1-of-2.csv").exists());
    let refused = fairway(&["sweep", "merge", "s"], d);
    assert_eq!(refused.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(
        stderr.contains("missing shards of 2: [1]") && stderr.contains("--array=1"),
        "{stderr}"
    );
    // The rerun skips the complete shard and completes the killed one.
    let skipped = ok(fairway(
        &["sweep", "sweep.toml", "--out", "s", "--shard", "0/2"],
        d,
    ));
    assert!(String::from_utf8_lossy(&skipped.stderr).contains("already complete"));
    ok(fairway(
        &["sweep", "sweep.toml", "--out", "s", "--shard", "1/2"],
        d,
    ));
    ok(fairway(&["sweep", "merge", "s"], d));
    ok(fairway(&["sweep", "sweep.toml", "--out", "whole"], d));
    assert_eq!(read(d, "s", "runs.csv"), read(d, "whole", "runs.csv"));
}

#[test]
fn mismatched_shards_are_refused() {
    let dir = setup();
    let d = dir.path();
    ok(fairway(
        &["sweep", "sweep.toml", "--out", "s", "--shard", "0/2"],
        d,
    ));
    ok(fairway(
        &["sweep", "sweep.toml", "--out", "s", "--shard", "1/3"],
        d,
    ));
    let refused = fairway(&["sweep", "merge", "s"], d);
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("mismatched shards"));

    // A shard of a different sweep (another seed) in the same folder.
    let dir2 = setup();
    let d2 = dir2.path();
    std::fs::write(
        d2.join("other.toml"),
        SWEEP.replace("seed = 11", "seed = 12"),
    )
    .unwrap();
    ok(fairway(
        &["sweep", "sweep.toml", "--out", "m", "--shard", "0/2"],
        d2,
    ));
    ok(fairway(
        &["sweep", "other.toml", "--out", "m2", "--shard", "1/2"],
        d2,
    ));
    std::fs::copy(
        d2.join("m2/shards/shard-1-of-2.done"),
        d2.join("m/shards/shard-1-of-2.done"),
    )
    .unwrap();
    std::fs::copy(
        d2.join("m2/shards/shard-1-of-2.csv"),
        d2.join("m/shards/shard-1-of-2.csv"),
    )
    .unwrap();
    let refused = fairway(&["sweep", "merge", "m"], d2);
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("belongs to another sweep"));
}

#[test]
fn bad_axes_stop_the_sweep_before_any_run() {
    let dir = setup();
    let d = dir.path();
    let cases = [
        (
            r#""fairway.width_over_s" = [1.0, 2.5, 4.0]"#,
            r#""fairway.widht_m" = [100.0]"#,
            "fairway.widht_m=100.0",
        ),
        (
            r#""fairway.width_over_s" = [1.0, 2.5, 4.0]"#,
            r#""fairway.width_over_s" = [1.0, -2.0]"#,
            "fairway.width_over_s=-2.0",
        ),
        (
            r#""entry.policy" = ["earliest", "random"]"#,
            r#""entry.policy" = ["earliest", "nearest"]"#,
            "entry.policy=\"nearest\"",
        ),
    ];
    for (old, new, needle) in cases {
        std::fs::write(d.join("bad.toml"), SWEEP.replace(old, new)).unwrap();
        let out = fairway(&["sweep", "bad.toml", "--out", "bad"], d);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{stderr}");
        assert!(stderr.contains(needle), "{needle}: {stderr}");
        assert!(
            !stderr.contains("tasks; running"),
            "a run started: {stderr}"
        );
        assert!(!d.join("bad").exists());
    }
}

#[test]
fn a_demand_sweep_gives_waits_by_utilisation_alike_in_shards() {
    // The one-lane fairway of 25 m ships (76.93 ships/h) at ρ = 0.3 and
    // 0.6, 3 replicates of 3 h: every run has its waits and the M/D/1 wait
    // beside them; the merged shards give the same bytes.
    let text = r#"name = "los"
seed = 5
[fairway]
width_m = 111.0
length_m = 3000.0
[fleet]
length = { kind = "fixed", lpp_m = 25.0 }
speed = { kind = "regression", residual_sd = 0.0 }
[demand]
kind = "poisson"
ships_per_h = 10.0
[time]
dt_s = 2.0
warmup_h = 0.5
measure_h = 3.0
[sweep]
replicates = 3
[sweep.axes]
"demand.ships_per_h" = [23.08, 46.16]
"#;
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("los.toml"), text).unwrap();
    ok(fairway(&["sweep", "los.toml", "--out", "one"], d));
    for i in 0..2 {
        let shard = format!("{i}/2");
        ok(fairway(
            &["sweep", "los.toml", "--out", "sharded", "--shard", &shard],
            d,
        ));
    }
    ok(fairway(&["sweep", "merge", "sharded"], d));
    for file in [
        "runs.csv",
        "summary.csv",
        "intervals.csv",
        "fundamental_diagram.svg",
    ] {
        assert_eq!(read(d, "one", file), read(d, "sharded", file), "{file}");
    }
    // The window's intervals of every run: 3 h of 300 s intervals, 6 runs.
    let intervals = String::from_utf8(read(d, "one", "intervals.csv")).unwrap();
    assert!(
        intervals.starts_with(
            "task_id,t_start_s,density_per_km2,flow_ships_per_h,space_mean_speed_kn\n"
        )
    );
    assert_eq!(intervals.lines().count(), 1 + 6 * 36);
    let summary = String::from_utf8(read(d, "one", "summary.csv")).unwrap();
    let mut rows = csv::Reader::from_reader(summary.as_bytes());
    let header = rows.headers().unwrap().clone();
    let col = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("{name}"))
    };
    for (row, rho) in rows.records().map(Result::unwrap).zip([0.3, 0.6]) {
        let value = |name: &str| row[col(name)].parse::<f64>().unwrap();
        let u = value("utilisation");
        assert!((u - rho).abs() < 1e-3, "{row:?}");
        // Eq. Q4: ρ D / (2 (1 − ρ)), D = 3600 / 76.9457 = 46.786 s.
        let service_s = 3600.0 / value("lanes_ships_per_h");
        assert!((service_s - 46.786).abs() < 1e-3, "{service_s}");
        let theory_s = u * service_s / (2.0 * (1.0 - u));
        assert!((value("wait_theory_s") - theory_s).abs() < 1e-9, "{row:?}");
        assert!(
            value("wait_mean_s_mean") > 0.0
                && value("wait_p95_s_mean") >= value("wait_mean_s_mean")
        );
        assert!(value("queue_mean_mean") > 0.0);
    }
    for file in [
        "waits_vs_utilisation.svg",
        "waits_vs_utilisation.png",
        "fundamental_diagram.svg",
    ] {
        assert!(!read(d, "one", file).is_empty(), "{file}");
    }
}
