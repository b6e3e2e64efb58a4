//! No command deletes or overwrites what it did not create: `--out` onto a
//! folder of a user's files is refused unless forced, never followed onto a
//! file, a link or the current folder, and a shard folder belongs to one
//! sweep.

use std::fs;
use std::path::Path;

use crate::common::fairway_in;

const QUICK: [&str; 2] = ["--set", "time.measure_h=0.2"];

fn run_into(dir: &Path, out: &str, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["run", "--out", out];
    args.extend(QUICK);
    args.extend(extra);
    fairway_in(dir, &args)
}

/// A temporary folder holding the tiny sweep as `s.toml`.
fn with_tiny_sweep() -> tempfile::TempDir {
    let tmp = tempfile::tempdir().unwrap();
    fs::write(
        tmp.path().join("s.toml"),
        include_str!("../fixtures/tiny-sweep.toml"),
    )
    .unwrap();
    tmp
}

fn stderr(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn run_refuses_a_folder_of_user_files_and_force_replaces_it() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    fs::create_dir(d.join("results")).unwrap();
    fs::write(d.join("results/thesis.tex"), "years of work").unwrap();
    let refused = run_into(d, "results", &[]);
    assert_eq!(refused.status.code(), Some(2));
    let message = stderr(&refused);
    assert!(
        message.contains("results") && message.contains("--force"),
        "{message}"
    );
    assert_eq!(message.lines().count(), 1, "{message}");
    assert_eq!(
        fs::read_to_string(d.join("results/thesis.tex")).unwrap(),
        "years of work"
    );
    assert!(!d.join("results/summary.json").exists());

    let forced = run_into(d, "results", &["--force"]);
    assert!(forced.status.success(), "{}", stderr(&forced));
    assert!(d.join("results/summary.json").is_file());
    assert!(!d.join("results/thesis.tex").exists());
    // A run's own folder is replaced without --force, and nothing is left beside it.
    assert!(run_into(d, "results", &[]).status.success());
    let names: Vec<_> = fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 1, "{names:?}");
}

#[test]
fn run_never_writes_through_a_file_a_link_or_the_current_folder() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    fs::write(d.join("notes.txt"), "keep").unwrap();
    let on_file = run_into(d, "notes.txt", &["--force"]);
    assert_eq!(on_file.status.code(), Some(2));
    assert!(stderr(&on_file).contains("notes.txt"));
    assert_eq!(fs::read_to_string(d.join("notes.txt")).unwrap(), "keep");

    fs::create_dir(d.join("real")).unwrap();
    fs::write(d.join("real/data.csv"), "1,2").unwrap();
    std::os::unix::fs::symlink(d.join("real"), d.join("link")).unwrap();
    let on_link = run_into(d, "link", &["--force"]);
    assert_eq!(on_link.status.code(), Some(2), "{}", stderr(&on_link));
    assert!(stderr(&on_link).contains("link"));
    assert_eq!(fs::read_to_string(d.join("real/data.csv")).unwrap(), "1,2");

    let here = d.canonicalize().unwrap();
    let on_cwd = run_into(d, here.to_str().unwrap(), &["--force"]);
    assert_eq!(on_cwd.status.code(), Some(2), "{}", stderr(&on_cwd));
    assert!(stderr(&on_cwd).contains("current folder"));
    assert_eq!(fs::read_to_string(d.join("notes.txt")).unwrap(), "keep");
    let on_dev_null = run_into(d, "/dev/null", &["--force"]);
    assert_eq!(on_dev_null.status.code(), Some(2));
    assert!(Path::new("/dev/null").exists());
}

#[test]
fn a_shard_of_another_sweep_is_refused_before_any_work() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let sweep = include_str!("../fixtures/tiny-sweep.toml");
    fs::write(d.join("a.toml"), sweep).unwrap();
    fs::write(d.join("b.toml"), sweep.replace("seed = 11", "seed = 12")).unwrap();
    let first = fairway_in(d, &["sweep", "a.toml", "--out", "out", "--shard", "0/2"]);
    assert!(first.status.success(), "{}", stderr(&first));
    let before = fs::read(d.join("out/sweep.json")).unwrap();
    let other = fairway_in(
        d,
        &[
            "sweep", "b.toml", "--out", "out", "--shard", "1/2", "--force",
        ],
    );
    assert_eq!(other.status.code(), Some(2));
    assert!(
        stderr(&other).contains("another sweep"),
        "{}",
        stderr(&other)
    );
    assert!(!stderr(&other).contains("running"), "{}", stderr(&other));
    assert_eq!(fs::read(d.join("out/sweep.json")).unwrap(), before);
    assert!(!d.join("out/shards/shard-1-of-2.csv").exists());
}

#[test]
fn sweep_and_observe_refuse_folders_that_are_not_theirs() {
    let tmp = with_tiny_sweep();
    let d = tmp.path();
    fs::create_dir(d.join("mine")).unwrap();
    fs::write(d.join("mine/keep.txt"), "keep").unwrap();
    let sweep = fairway_in(d, &["sweep", "s.toml", "--out", "mine"]);
    assert_eq!(sweep.status.code(), Some(2), "{}", stderr(&sweep));
    assert!(!stderr(&sweep).contains("running"), "{}", stderr(&sweep));
    // A run's folder is not a sweep's either.
    assert!(run_into(d, "run", &[]).status.success());
    let into_run = fairway_in(d, &["sweep", "s.toml", "--out", "run"]);
    assert_eq!(into_run.status.code(), Some(2));
    let observe = fairway_in(d, &["observe", "run", "--out", "mine"]);
    assert_eq!(observe.status.code(), Some(2), "{}", stderr(&observe));
    assert_eq!(fs::read_to_string(d.join("mine/keep.txt")).unwrap(), "keep");
    let plot = fairway_in(
        d,
        &["wind", "--ship-type", "tug", "--plot", "mine/keep.txt"],
    );
    assert_eq!(plot.status.code(), Some(2));
    assert_eq!(fs::read_to_string(d.join("mine/keep.txt")).unwrap(), "keep");
    // The plot replaces its own file.
    for _ in 0..2 {
        let own = fairway_in(d, &["wind", "--ship-type", "tug", "--plot", "w.svg"]);
        assert!(own.status.success(), "{}", stderr(&own));
    }
}

#[test]
fn shards_go_into_a_folder_holding_only_fairways_own_slurm_logs() {
    // The Slurm driver makes OUT/slurm/ for its logs before the first shard.
    let tmp = with_tiny_sweep();
    let d = tmp.path();
    fs::create_dir_all(d.join("out/slurm")).unwrap();
    let shard = fairway_in(d, &["sweep", "s.toml", "--out", "out", "--shard", "0/2"]);
    assert!(shard.status.success(), "{}", stderr(&shard));
    // A user's file beside them is another matter.
    fs::create_dir_all(d.join("other/slurm")).unwrap();
    fs::write(d.join("other/notes.txt"), "keep").unwrap();
    let refused = fairway_in(d, &["sweep", "s.toml", "--out", "other", "--shard", "0/2"]);
    assert_eq!(refused.status.code(), Some(2));
    assert_eq!(
        fs::read_to_string(d.join("other/notes.txt")).unwrap(),
        "keep"
    );
}
