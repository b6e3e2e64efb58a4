//! `fairway sweep status` : complete, missing and mismatched shards
//! of a folder, the `--array=` list to resubmit, and a non-zero exit while
//! any shard is not complete.

use crate::common::fairway_in;

const SWEEP: &str = include_str!("../fixtures/tiny-sweep.toml");

#[test]
fn status_reports_deleted_and_corrupted_shards() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("s.toml"), SWEEP).unwrap();
    for i in 0..4 {
        let shard = format!("{i}/4");
        let out = fairway_in(d, &["sweep", "s.toml", "--out", "out", "--shard", &shard]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let ok = fairway_in(d, &["sweep", "status", "out"]);
    assert!(ok.status.success());
    assert!(String::from_utf8_lossy(&ok.stdout).contains("all shards complete"));

    // Delete shard 1 (marker and records), corrupt shard 3's records.
    std::fs::remove_file(d.join("out/shards/shard-1-of-4.done")).unwrap();
    std::fs::remove_file(d.join("out/shards/shard-1-of-4.csv")).unwrap();
    let records = d.join("out/shards/shard-3-of-4.csv");
    let text = std::fs::read_to_string(&records).unwrap();
    std::fs::write(&records, &text[..text.len() / 2]).unwrap();

    let bad = fairway_in(d, &["sweep", "status", "out"]);
    let stdout = String::from_utf8_lossy(&bad.stdout);
    assert_eq!(bad.status.code(), Some(1), "{stdout}");
    assert!(stdout.contains("complete:   [0, 2]"), "{stdout}");
    assert!(stdout.contains("missing:    [1]"), "{stdout}");
    assert!(stdout.contains("mismatched: 3:"), "{stdout}");
    assert!(stdout.contains("resubmit with --array=1,3"), "{stdout}");

    // The merge refuses too; rerunning the two shards repairs the folder.
    assert_eq!(
        fairway_in(d, &["sweep", "merge", "out"]).status.code(),
        Some(2)
    );
    std::fs::remove_file(d.join("out/shards/shard-3-of-4.done")).unwrap();
    for shard in ["1/4", "3/4"] {
        assert!(
            fairway_in(d, &["sweep", "s.toml", "--out", "out", "--shard", shard])
                .status
                .success()
        );
    }
    assert!(fairway_in(d, &["sweep", "status", "out"]).status.success());
}

#[test]
fn slurm_script_validates_and_prints_the_contract() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("s.toml"), SWEEP).unwrap();
    let out = fairway_in(
        d,
        &[
            "sweep",
            "slurm-script",
            "s.toml",
            "--out",
            "o",
            "--shards",
            "4",
            "--cpus-per-task",
            "2",
            "--partition",
            "short",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let script = String::from_utf8(out.stdout).unwrap();
    assert!(script.starts_with("#!/bin/bash"));
    assert!(script.contains("SHARDS=4") && script.contains("--cpus-per-task=2"));
    assert!(script.contains("--partition='short'"));
    assert!(script.contains(
        "sweep \"$SCENARIO\" --out \"$OUT\" --shard \"${SLURM_ARRAY_TASK_ID}/${SHARDS}\""
    ));
    assert!(script.contains("afterok"));
    let bad = fairway_in(
        d,
        &[
            "sweep",
            "slurm-script",
            "s.toml",
            "--out",
            "o",
            "--shards",
            "4",
            "--time",
            "1h",
        ],
    );
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("HH:MM:SS"));
}
