//! Rejected input: every hostile or mistaken input is refused with a
//! message naming its file, line and key (or its flag or path), or clamped
//! and said so; never a panic, and never an impossible number printed with
//! exit 0. Each class runs through the binary under a time limit and
//! (where `prlimit` exists) a 2 GB address-space limit: a refusal exits 2
//! with one line of message, and nothing is written.
//!
//! - [`scenario`]: scenario files and `--set` overrides;
//! - [`commands`]: the flags of the design tools (`capacity`, `headway`,
//!   `manoeuvre`, `rudder`, `wind`) and of `sweep`, and a closed pipe;
//! - [`observe`]: AIS, GeoJSON and track inputs of `observe`, `fit` and
//!   `run`;
//! - [`sweep`]: sweep files and the records a merge reads;
//! - [`results`]: results that cannot be, refused before the run or said
//!   in words.

use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

mod commands;
mod observe;
mod results;
mod scenario;
mod sweep;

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

fn run_with_all(sets: &[&str], needles: &[&str]) {
    let mut args = vec!["run", "--out", "out"];
    for s in sets {
        args.extend(["--set", s]);
    }
    refused(&args, needles);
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
