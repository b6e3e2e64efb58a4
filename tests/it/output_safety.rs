//! No command deletes or overwrites what it did not create: `--out` onto a
//! folder holding anything but the command's own output (a user's files, a
//! cluster sweep's shards) is refused unless forced, and forcing names what
//! it removed; never followed onto a file, a link or the current folder; a
//! user's file inside or beside an output survives every command; a shard
//! folder belongs to one sweep.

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

/// A scenario of ships of many lengths, which `fit` can fit.
const MIXED: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/scenarios/fairway-1km-mixed.toml"
);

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
fn run_never_writes_through_a_file_link_or_the_current_folder() {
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
fn shards_go_into_a_folder_of_only_fairways_own_slurm_logs() {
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

/// Every file and folder under `dir`, relative to it, sorted; folders end
/// in `/`.
fn tree(dir: &Path) -> Vec<String> {
    fn walk(root: &Path, dir: &Path, out: &mut Vec<String>) {
        for entry in fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            let name = path.strip_prefix(root).unwrap().display().to_string();
            if path.is_dir() {
                out.push(format!("{name}/"));
                walk(root, &path, out);
            } else {
                out.push(name);
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}

/// The lines of stderr that are not blank.
fn message_lines(out: &std::process::Output) -> Vec<String> {
    stderr(out)
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(str::to_string)
        .collect()
}

/// Asserts that `out` was refused with one line of message holding every
/// one of `needles`.
fn assert_refused(out: &std::process::Output, needles: &[&str]) {
    let lines = message_lines(out);
    assert_eq!(out.status.code(), Some(2), "{lines:?}");
    assert_eq!(lines.len(), 1, "{lines:?}");
    for needle in needles {
        assert!(lines[0].contains(needle), "no `{needle}` in {lines:?}");
    }
}

/// Adds a user's note and a user's folder to the output folder `dir`.
fn add_users_files(dir: &Path) {
    fs::write(dir.join("notes.txt"), "my notes").unwrap();
    fs::create_dir(dir.join("analysis")).unwrap();
    fs::write(dir.join("analysis/plot.py"), "import this").unwrap();
}

/// Every byte of every file under `dir`, by path.
fn contents(dir: &Path) -> Vec<(String, Vec<u8>)> {
    tree(dir)
        .into_iter()
        .filter(|name| !name.ends_with('/'))
        .map(|name| {
            let bytes = fs::read(dir.join(&name)).unwrap();
            (name, bytes)
        })
        .collect()
}

#[test]
fn a_rerun_refuses_user_files_and_force_names_them() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    assert!(run_into(d, "out", &[]).status.success());
    add_users_files(&d.join("out"));
    let before = contents(&d.join("out"));
    let again = run_into(d, "out", &[]);
    assert_refused(
        &again,
        &["out: holds `analysis/`, which a `fairway run`", "--force"],
    );
    assert_eq!(contents(&d.join("out")), before);

    let forced = run_into(d, "out", &["--force"]);
    assert!(forced.status.success(), "{}", stderr(&forced));
    assert_eq!(
        message_lines(&forced),
        ["removed from out/ (not written again): analysis/, notes.txt"]
    );
    assert!(!d.join("out/notes.txt").exists());
    assert!(!d.join("out/analysis").exists());
    assert!(d.join("out/summary.json").is_file());
    // Its own folder again: replaced, nothing said, nothing left beside it.
    let own = run_into(d, "out", &[]);
    assert!(own.status.success(), "{}", stderr(&own));
    assert_eq!(message_lines(&own), Vec::<String>::new());
    let beside: Vec<_> = fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(beside, ["out"]);
}

#[test]
fn observe_and_fit_refuse_their_folders_holding_user_files() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    assert!(run_into(d, "run", &[MIXED]).status.success());
    for (args, what) in [
        (["observe", "run", "--out", "obs"], "`fairway observe`"),
        (["fit", "run", "--out", "fit"], "`fairway fit`"),
    ] {
        let out_dir = d.join(args[3]);
        let first = fairway_in(d, &args);
        assert!(first.status.success(), "{args:?}: {}", stderr(&first));
        let second = fairway_in(d, &args);
        assert!(second.status.success(), "{args:?}: {}", stderr(&second));
        add_users_files(&out_dir);
        let before = contents(&out_dir);
        let refused = fairway_in(d, &args);
        let start = format!("{}: holds `analysis/`, which a", args[3]);
        assert_refused(&refused, &[&start, what, "--force"]);
        assert_eq!(contents(&out_dir), before, "{args:?}");

        let mut forced_args = args.to_vec();
        forced_args.push("--force");
        let forced = fairway_in(d, &forced_args);
        assert!(forced.status.success(), "{args:?}: {}", stderr(&forced));
        let note = format!(
            "removed from {}/ (not written again): analysis/, notes.txt",
            args[3]
        );
        assert!(
            message_lines(&forced).contains(&note),
            "{args:?}: {:?}",
            message_lines(&forced)
        );
        assert!(!out_dir.join("notes.txt").exists());
        assert!(out_dir.join("manifest.json").is_file());
    }
}

#[test]
fn a_sweep_refuses_its_own_folder_once_it_holds_a_users_file() {
    let tmp = with_tiny_sweep();
    let d = tmp.path();
    let first = fairway_in(d, &["sweep", "s.toml", "--out", "out"]);
    assert!(first.status.success(), "{}", stderr(&first));
    fs::write(d.join("out/notes.txt"), "my notes").unwrap();
    let before = contents(&d.join("out"));
    let again = fairway_in(d, &["sweep", "s.toml", "--out", "out"]);
    assert_refused(
        &again,
        &["out: holds `notes.txt`", "`fairway sweep`", "--force"],
    );
    assert_eq!(contents(&d.join("out")), before);
    let forced = fairway_in(d, &["sweep", "s.toml", "--out", "out", "--force"]);
    assert!(forced.status.success(), "{}", stderr(&forced));
    assert!(
        stderr(&forced).contains("\nremoved from out/ (not written again): notes.txt\n"),
        "{}",
        stderr(&forced)
    );
    assert!(!d.join("out/notes.txt").exists());
}

/// Runs shards 0/2 and 1/2 of the tiny sweep into `out` and merges them.
fn merged_cluster_sweep(d: &Path) {
    for shard in ["0/2", "1/2"] {
        let out = fairway_in(d, &["sweep", "s.toml", "--out", "out", "--shard", shard]);
        assert!(out.status.success(), "{}", stderr(&out));
    }
    let merged = fairway_in(d, &["sweep", "merge", "out"]);
    assert!(merged.status.success(), "{}", stderr(&merged));
}

#[test]
fn a_sweep_onto_a_merged_cluster_sweep_needs_force() {
    let tmp = with_tiny_sweep();
    let d = tmp.path();
    merged_cluster_sweep(d);
    fs::create_dir(d.join("out/slurm")).unwrap();
    fs::write(d.join("out/slurm/merge.out"), "log").unwrap();
    fs::write(d.join("out/notes.txt"), "my notes").unwrap();
    let before = contents(&d.join("out"));
    let tree_before = tree(&d.join("out"));
    let refused = fairway_in(d, &["sweep", "s.toml", "--out", "out"]);
    assert_refused(
        &refused,
        &[
            "out: holds 2 shards of a cluster sweep",
            "fairway sweep merge out",
            "--force",
        ],
    );
    assert_eq!(contents(&d.join("out")), before);

    // Shards and merges still go into it, and keep the user's file.
    let shard = fairway_in(d, &["sweep", "s.toml", "--out", "out", "--shard", "1/2"]);
    assert!(shard.status.success(), "{}", stderr(&shard));
    assert!(
        stderr(&shard).contains("already complete"),
        "{}",
        stderr(&shard)
    );
    let merged = fairway_in(d, &["sweep", "merge", "out"]);
    assert!(merged.status.success(), "{}", stderr(&merged));
    assert_eq!(tree(&d.join("out")), tree_before);
    assert_eq!(
        fs::read_to_string(d.join("out/notes.txt")).unwrap(),
        "my notes"
    );

    let forced = fairway_in(d, &["sweep", "s.toml", "--out", "out", "--force"]);
    assert!(forced.status.success(), "{}", stderr(&forced));
    assert!(
        stderr(&forced).contains(
            "\nremoved from out/ (not written again): notes.txt, shards/, slurm/, sweep.json\n"
        ),
        "{}",
        stderr(&forced)
    );
    assert!(!d.join("out/shards").exists());
    assert!(d.join("out/runs.csv").is_file());
}

#[test]
fn a_merge_refuses_to_overwrite_a_users_file_of_the_same_name() {
    let tmp = with_tiny_sweep();
    let d = tmp.path();
    for shard in ["0/2", "1/2"] {
        let out = fairway_in(d, &["sweep", "s.toml", "--out", "out", "--shard", shard]);
        assert!(out.status.success(), "{}", stderr(&out));
    }
    fs::write(d.join("out/summary.csv"), "my summary").unwrap();
    let before = contents(&d.join("out"));
    let merge = fairway_in(d, &["sweep", "merge", "out"]);
    assert_refused(&merge, &["summary.csv", "move it out of out"]);
    assert!(!stderr(&merge).contains("--force"), "{}", stderr(&merge));
    assert_eq!(contents(&d.join("out")), before);
    fs::rename(d.join("out/summary.csv"), d.join("mine.csv")).unwrap();
    for _ in 0..2 {
        let merge = fairway_in(d, &["sweep", "merge", "out"]);
        assert!(merge.status.success(), "{}", stderr(&merge));
    }
}

/// Names that look like what an interrupted write leaves beside `name`,
/// but are a user's: a file and a folder.
fn add_look_alikes(dir: &Path, name: &str) -> Vec<String> {
    let file = format!(".{name}.old-2024.tar");
    let folder = format!(".{name}.writing-notes");
    fs::write(dir.join(&file), "an archive").unwrap();
    fs::create_dir(dir.join(&folder)).unwrap();
    fs::write(dir.join(&folder).join("draft.md"), "a draft").unwrap();
    vec![file, format!("{folder}/"), format!("{folder}/draft.md")]
}

#[test]
fn a_users_files_named_like_leftovers_survive_every_command() {
    let tmp = with_tiny_sweep();
    let d = tmp.path();
    let mut kept = Vec::new();
    let mut look_alikes = |dir: &str, name: &str| {
        let base = if dir.is_empty() {
            d.to_path_buf()
        } else {
            d.join(dir)
        };
        fs::create_dir_all(&base).unwrap();
        for n in add_look_alikes(&base, name) {
            kept.push(if dir.is_empty() {
                n
            } else {
                format!("{dir}/{n}")
            });
        }
    };
    look_alikes("", "run");
    look_alikes("", "obs");
    look_alikes("", "fit");
    look_alikes("", "sweep");
    look_alikes("", "w.svg");
    look_alikes("cluster", "sweep.json");
    look_alikes("cluster/shards", "shard-0-of-1.csv");
    look_alikes("cluster", "runs.csv");
    let commands: [&[&str]; 9] = [
        &["run", MIXED, "--out", "run", "--set", "time.measure_h=0.2"],
        &["replay", "run"],
        &["observe", "run", "--out", "obs"],
        &["fit", "run", "--out", "fit"],
        &["sweep", "s.toml", "--out", "sweep"],
        &[
            "sweep", "s.toml", "--out", "cluster", "--shard", "0/1", "--force",
        ],
        &["sweep", "merge", "cluster"],
        &["wind", "--ship-type", "tug", "--plot", "w.svg"],
        &["wind", "--ship-type", "tug", "--plot", "w.svg"],
    ];
    for (i, args) in commands.iter().enumerate() {
        if i == 1 {
            look_alikes("run", "replay.html");
        }
        let out = fairway_in(d, args);
        assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    }
    let all = tree(d);
    for name in &kept {
        assert!(all.contains(name), "{name} is gone: {all:?}");
    }
}

#[test]
fn replay_replaces_a_page_it_did_not_write_only_when_forced() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    assert!(run_into(d, "out", &[]).status.success());
    fs::write(d.join("out/replay.html"), "my page").unwrap();
    let refused = fairway_in(d, &["replay", "out"]);
    assert_refused(&refused, &["replay.html", "--force"]);
    assert_eq!(
        fs::read_to_string(d.join("out/replay.html")).unwrap(),
        "my page"
    );
    let forced = fairway_in(d, &["replay", "out", "--force"]);
    assert!(forced.status.success(), "{}", stderr(&forced));
    assert_eq!(
        message_lines(&forced),
        ["replaced out/replay.html, which fairway had not written"]
    );
    let page = fs::read_to_string(d.join("out/replay.html")).unwrap();
    assert!(page.starts_with("<!DOCTYPE html>"), "{}", &page[..40]);
    // The page is the run's own now: a run replaces its folder with it.
    let again = run_into(d, "out", &[]);
    assert!(again.status.success(), "{}", stderr(&again));
    assert_eq!(
        message_lines(&again),
        ["removed from out/ (not written again): replay.html"]
    );
}

/// The `--flags` a message names.
fn flags_in(text: &str) -> Vec<String> {
    text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '-'))
        .filter(|w| w.starts_with("--") && w.len() > 2)
        .map(str::to_string)
        .collect()
}

#[test]
fn every_refusal_names_only_flags_its_command_has() {
    let tmp = with_tiny_sweep();
    let d = tmp.path();
    assert!(run_into(d, "run", &[]).status.success());
    fs::write(d.join("run/replay.html"), "my page").unwrap();
    fs::create_dir(d.join("mine")).unwrap();
    fs::write(d.join("mine/keep.txt"), "keep").unwrap();
    fs::write(d.join("mine/summary.csv"), "mine").unwrap();
    let shard = fairway_in(d, &["sweep", "s.toml", "--out", "cl", "--shard", "0/1"]);
    assert!(shard.status.success(), "{}", stderr(&shard));
    fs::write(d.join("cl/summary.csv"), "mine").unwrap();
    let cases: [(&[&str], &[&str]); 8] = [
        (&["replay", "run"], &["replay"]),
        (&["run", "--out", "mine"], &["run"]),
        (&["sweep", "s.toml", "--out", "mine"], &["sweep"]),
        (
            &["sweep", "s.toml", "--out", "mine", "--shard", "0/2"],
            &["sweep"],
        ),
        (&["sweep", "merge", "cl"], &["sweep", "merge"]),
        (&["observe", "run", "--out", "mine"], &["observe"]),
        (&["fit", "run", "--out", "mine"], &["fit"]),
        (
            &["wind", "--ship-type", "tug", "--plot", "mine/keep.txt"],
            &["wind"],
        ),
    ];
    for (args, command) in cases {
        let out = fairway_in(d, args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        let mut help_args = command.to_vec();
        help_args.push("--help");
        let help = String::from_utf8_lossy(&fairway_in(d, &help_args).stdout).into_owned();
        let has = flags_in(&help);
        for flag in flags_in(&stderr(&out)) {
            assert!(
                has.contains(&flag),
                "{args:?} suggests {flag}: {}",
                stderr(&out)
            );
        }
    }
    assert_eq!(fs::read_to_string(d.join("mine/keep.txt")).unwrap(), "keep");
}

/// The `files` of `dir`'s manifest, sorted.
fn manifest_files(dir: &Path) -> Vec<String> {
    let manifest: serde_json::Value =
        serde_json::from_slice(&fs::read(dir.join("manifest.json")).unwrap()).unwrap();
    let mut files: Vec<String> = manifest["files"]
        .as_array()
        .unwrap_or_else(|| panic!("no files in {manifest}"))
        .iter()
        .map(|f| f.as_str().unwrap().to_string())
        .collect();
    files.sort();
    files
}

#[test]
fn every_output_folder_lists_its_files_all_its_commands_own() {
    use fairway::output::kind::OutputKind;
    let tmp = with_tiny_sweep();
    let d = tmp.path();
    assert!(run_into(d, "run", &[MIXED, "--replay"]).status.success());
    for args in [
        &["observe", "run", "--out", "obs"][..],
        &["fit", "run", "--out", "fit"],
        &["sweep", "s.toml", "--out", "sweep"],
        &["sweep", "s.toml", "--out", "cluster", "--shard", "0/1"],
        &["sweep", "merge", "cluster"],
    ] {
        let out = fairway_in(d, args);
        assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    }
    for (dir, kind) in [
        ("run", OutputKind::Run),
        ("obs", OutputKind::Observe),
        ("fit", OutputKind::Fit),
        ("sweep", OutputKind::Sweep),
        ("cluster", OutputKind::Sweep),
    ] {
        let listed = manifest_files(&d.join(dir));
        let mut present: Vec<String> = tree(&d.join(dir))
            .into_iter()
            .filter(|n| !n.starts_with("shards/") && n != "sweep.json")
            .collect();
        present.sort();
        assert_eq!(listed, present, "{dir}");
        for name in &listed {
            assert!(kind.files().contains(&name.as_str()), "{dir}: {name}");
        }
    }
    assert!(manifest_files(&d.join("run")).contains(&"replay.html".to_string()));
}

#[test]
fn a_manifest_without_a_file_list_takes_the_commands_names() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    assert!(run_into(d, "out", &["--replay"]).status.success());
    // As an earlier version wrote it: the same manifest with no list, and
    // only the files a run wrote then.
    let path = d.join("out/manifest.json");
    let mut manifest: serde_json::Value =
        serde_json::from_slice(&fs::read(&path).unwrap()).unwrap();
    manifest.as_object_mut().unwrap().remove("files").unwrap();
    let earlier = fairway::output::run_files::FILES_BEFORE_LISTS;
    let as_then = || {
        for entry in fs::read_dir(d.join("out")).unwrap() {
            let entry = entry.unwrap();
            if !earlier.contains(&entry.file_name().to_str().unwrap()) {
                fs::remove_file(entry.path()).unwrap();
            }
        }
        fs::write(&path, serde_json::to_vec_pretty(&manifest).unwrap()).unwrap();
    };
    as_then();
    let again = run_into(d, "out", &["--replay"]);
    assert!(again.status.success(), "{}", stderr(&again));
    assert_eq!(message_lines(&again), Vec::<String>::new());
    // A file a run writes only since is someone else's in such a folder.
    as_then();
    fs::write(d.join("out/meetings.csv"), "mine").unwrap();
    let refused = run_into(d, "out", &[]);
    assert_refused(&refused, &["out: holds `meetings.csv`", "--force"]);
}

#[cfg(target_os = "linux")]
#[test]
fn the_next_shard_removes_what_an_interrupted_one_left() {
    let tmp = with_tiny_sweep();
    let d = tmp.path();
    // A staging folder as a killed first shard leaves it: marked, its
    // writer (no process has id 0) gone.
    let host = fs::read_to_string("/proc/sys/kernel/hostname").unwrap();
    let leftover = d.join("out/.sweep.json.writing-Ab12Cd");
    fs::create_dir_all(leftover.join("new")).unwrap();
    fs::write(
        leftover.join(".fairway-staging"),
        format!("fairway staging folder\nhost {}\npid 0\n", host.trim()),
    )
    .unwrap();
    fs::write(leftover.join("new/sweep.json"), "{\"partial").unwrap();
    let shard = fairway_in(d, &["sweep", "s.toml", "--out", "out", "--shard", "0/2"]);
    assert!(shard.status.success(), "{}", stderr(&shard));
    assert!(!leftover.exists());
    let names: Vec<_> = fs::read_dir(d.join("out"))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .collect();
    assert_eq!(names, ["shards", "sweep.json"]);
}
