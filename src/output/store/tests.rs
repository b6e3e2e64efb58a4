use super::super::staging::{ABANDONED_AFTER, MARKER, MARKER_LINE, Staging, this_host};
use super::*;

/// A manifest of `kind` that lists no files, as earlier versions wrote.
fn manifest(kind: &str) -> NamedFile {
    (
        "manifest.json",
        format!("{{\"command\": \"{kind}\"}}").into_bytes(),
    )
}

/// `files` with a manifest of `kind` that lists them.
fn listed(kind: OutputKind, files: Vec<NamedFile>) -> Vec<NamedFile> {
    with_manifest(files, &serde_json::json!({ "command": kind })).unwrap()
}

fn names(dir: &Path) -> Vec<String> {
    entries(dir)
        .unwrap()
        .into_iter()
        .map(|n| n.to_string_lossy().into_owned())
        .collect()
}

fn why(e: StoreError) -> String {
    match e {
        StoreError::Refused { why, .. } => why,
        other => panic!("not a refusal: {other}"),
    }
}

#[test]
fn replaces_a_folder_whole() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("run");
    let first = listed(OutputKind::Run, vec![("a.txt", b"one".to_vec())]);
    write_folder(&dir, OutputKind::Run, &first, false).unwrap();
    check_target(&dir, OutputKind::Run, false).unwrap();
    let second = listed(OutputKind::Run, vec![("b.txt", b"two".to_vec())]);
    let replaced = write_folder(&dir, OutputKind::Run, &second, false).unwrap();
    assert_eq!(fs::read_to_string(dir.join("b.txt")).unwrap(), "two");
    assert!(!dir.join("a.txt").exists());
    assert_eq!(replaced.removed, ["a.txt"]);
    // No staging folders are left behind.
    assert_eq!(names(root.path()), ["run"]);
}

#[test]
fn the_manifest_lists_every_file_and_itself() {
    let files = listed(OutputKind::Fit, vec![("fit.json", b"{}".to_vec())]);
    assert_eq!(files.len(), 2);
    let (name, bytes) = &files[1];
    assert_eq!(*name, MANIFEST);
    let value: serde_json::Value = serde_json::from_slice(bytes).unwrap();
    assert_eq!(
        value,
        serde_json::json!({"command": "fit", "files": ["fit.json", "manifest.json"]})
    );
}

#[test]
fn a_folder_of_another_kind_or_of_user_files_is_refused() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("mine");
    fs::create_dir(&dir).unwrap();
    check_target(&dir, OutputKind::Run, false).unwrap(); // empty
    fs::write(dir.join("thesis.tex"), "years of work").unwrap();
    let e = why(check_target(&dir, OutputKind::Run, false).unwrap_err());
    assert_eq!(
        e,
        "holds `thesis.tex`, and is not the output of a `fairway run`; choose another --out, \
             or pass --force to replace the folder and everything in it"
    );
    check_target(&dir, OutputKind::Run, true).unwrap();
    fs::write(dir.join("manifest.json"), r#"{"command": "sweep"}"#).unwrap();
    let e = why(check_target(&dir, OutputKind::Run, false).unwrap_err());
    assert!(
        e.starts_with("holds the output of a `fairway sweep` (its manifest.json says so)"),
        "{e}"
    );
    // A sweep's own folder, but the thesis is not the sweep's.
    let e = why(check_target(&dir, OutputKind::Sweep, false).unwrap_err());
    assert!(e.starts_with("holds `thesis.tex`, which a `fairway sweep` does not write"));
    fs::remove_file(dir.join("thesis.tex")).unwrap();
    check_target(&dir, OutputKind::Sweep, false).unwrap();
    // Another program's manifest is not a fairway output.
    fs::write(dir.join("manifest.json"), r#"{"command": "make"}"#).unwrap();
    let e = why(check_target(&dir, OutputKind::Sweep, false).unwrap_err());
    assert!(e.starts_with("holds `manifest.json`, and is not"), "{e}");
}

#[test]
fn the_first_foreign_entry_is_named_and_force_lists_all() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("run");
    let files = listed(OutputKind::Run, vec![("summary.json", b"{}".to_vec())]);
    write_folder(&dir, OutputKind::Run, &files, false).unwrap();
    fs::write(dir.join("zeta.txt"), "z").unwrap();
    fs::create_dir_all(dir.join("analysis/deep")).unwrap();
    fs::write(dir.join("analysis/deep/plot.py"), "p").unwrap();
    fs::write(dir.join("notes.txt"), "n").unwrap();
    // A folder of an own name is not an own entry.
    fs::create_dir(dir.join("gates.csv")).unwrap();
    for _ in 0..2 {
        let e = why(write_folder(&dir, OutputKind::Run, &files, false).unwrap_err());
        assert!(
            e.starts_with("holds `analysis/`, which a `fairway run` does not write;"),
            "{e}"
        );
    }
    assert_eq!(fs::read_to_string(dir.join("zeta.txt")).unwrap(), "z");
    let replaced = write_folder(&dir, OutputKind::Run, &files, true).unwrap();
    assert_eq!(
        replaced.removed,
        ["analysis/", "gates.csv/", "notes.txt", "zeta.txt"]
    );
    assert_eq!(
        replaced.note(&dir).unwrap(),
        format!(
            "removed from {}/ (not written again): analysis/, gates.csv/, notes.txt, zeta.txt",
            dir.display()
        )
    );
    assert_eq!(names(&dir), ["manifest.json", "summary.json"]);
    assert_eq!(Replaced::default().note(&dir), None);
    let many = Replaced {
        removed: (0..25).map(|i| format!("f{i:02}")).collect(),
    };
    assert!(
            many.note(Path::new("out/"))
                .unwrap()
                .ends_with(": f00, f01, f02, f03, f04, f05, f06, f07, f08, f09, f10, f11, f12, f13, f14, f15, f16, f17, f18, f19 and 5 more")
        );
    assert!(
        many.note(Path::new("out/"))
            .unwrap()
            .starts_with("removed from out/ (")
    );
}

#[test]
fn a_manifest_without_a_list_uses_the_commands_names() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("obs");
    fs::create_dir(&dir).unwrap();
    for name in OutputKind::Observe.files() {
        fs::write(dir.join(name), "x").unwrap();
    }
    fs::write(dir.join("manifest.json"), r#"{"command": "observe"}"#).unwrap();
    check_target(&dir, OutputKind::Observe, false).unwrap();
    fs::write(dir.join("fit.json"), "{}").unwrap();
    let e = why(check_target(&dir, OutputKind::Observe, false).unwrap_err());
    assert!(
        e.starts_with("holds `fit.json`, which a `fairway observe`"),
        "{e}"
    );
    // With a list, only the listed names are the command's.
    fs::remove_file(dir.join("fit.json")).unwrap();
    fs::write(
        dir.join("manifest.json"),
        r#"{"command": "observe", "files": ["density.csv", "manifest.json"]}"#,
    )
    .unwrap();
    let e = why(check_target(&dir, OutputKind::Observe, false).unwrap_err());
    assert!(e.starts_with("holds `heatmap.png`,"), "{e}");
}

#[test]
fn a_runs_replay_page_is_its_own_only_when_fairway_wrote_it() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("run");
    write_folder(&dir, OutputKind::Run, &[manifest("run")], false).unwrap();
    let page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<title>fairway replay: x</title>";
    fs::write(dir.join("replay.html"), page).unwrap();
    check_target(&dir, OutputKind::Run, false).unwrap();
    fs::write(
        dir.join("replay.html"),
        "<!DOCTYPE html><title>my page</title>",
    )
    .unwrap();
    let e = why(check_target(&dir, OutputKind::Run, false).unwrap_err());
    assert!(e.starts_with("holds `replay.html`,"), "{e}");
    // Only in a run's folder.
    fs::write(dir.join("replay.html"), page).unwrap();
    fs::write(dir.join("manifest.json"), r#"{"command": "fit"}"#).unwrap();
    let e = why(check_target(&dir, OutputKind::Fit, false).unwrap_err());
    assert!(e.starts_with("holds `replay.html`,"), "{e}");
}

#[test]
fn a_cluster_sweeps_folder_is_refused_with_its_shard_count() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("cluster");
    let files = listed(OutputKind::Sweep, vec![("runs.csv", b"task_id\n".to_vec())]);
    write_folder(&dir, OutputKind::Sweep, &files, false).unwrap();
    fs::write(dir.join("sweep.json"), "{}").unwrap();
    fs::create_dir(dir.join("shards")).unwrap();
    for name in [
        "shard-0-of-3.csv",
        "shard-0-of-3.intervals.csv",
        "shard-0-of-3.done",
        "shard-2-of-3.csv",
    ] {
        fs::write(dir.join("shards").join(name), "x").unwrap();
    }
    let e = why(check_target(&dir, OutputKind::Sweep, false).unwrap_err());
    assert_eq!(
        e,
        format!(
            "holds 2 shards of a cluster sweep (shards/, sweep.json), which a `fairway sweep` \
                 here would delete; merge them with `fairway sweep merge {}`; choose another \
                 --out, or pass --force to replace the folder and everything in it",
            dir.display()
        )
    );
    let e = why(check_target(&dir, OutputKind::Run, false).unwrap_err());
    assert!(
            e.starts_with("holds 2 shards of a cluster sweep (shards/, sweep.json), which a `fairway run` here would delete; choose"),
            "{e}"
        );
    let replaced = write_folder(&dir, OutputKind::Sweep, &files, true).unwrap();
    assert_eq!(replaced.removed, ["shards/", "sweep.json"]);
}

#[test]
fn files_added_to_a_folder_replace_only_an_earlier_outputs_own() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path();
    fs::write(dir.join("sweep.json"), "{}").unwrap();
    fs::write(dir.join("summary.csv"), "mine").unwrap();
    let files = listed(
        OutputKind::Sweep,
        vec![
            ("runs.csv", b"runs".to_vec()),
            ("summary.csv", b"summary".to_vec()),
        ],
    );
    let e = write_files(dir, OutputKind::Sweep, &files).unwrap_err();
    assert_eq!(
        e.to_string(),
        format!(
            "{}: was not written by an earlier `fairway sweep` here; move it out of {} and \
                 run the command again",
            dir.join("summary.csv").display(),
            dir.display()
        )
    );
    // Nothing was written, not even the files before it.
    assert!(!dir.join("runs.csv").exists());
    fs::remove_file(dir.join("summary.csv")).unwrap();
    write_files(dir, OutputKind::Sweep, &files).unwrap();
    write_files(dir, OutputKind::Sweep, &files).unwrap();
    assert_eq!(
        fs::read_to_string(dir.join("summary.csv")).unwrap(),
        "summary"
    );
    // Another command's manifest is not replaced.
    fs::write(dir.join("manifest.json"), r#"{"command": "run"}"#).unwrap();
    assert!(write_files(dir, OutputKind::Sweep, &files).is_err());
    assert_eq!(
        fs::read_to_string(dir.join("manifest.json")).unwrap(),
        r#"{"command": "run"}"#
    );
}

#[test]
fn outputs_of_earlier_versions_are_recognised_by_their_fields() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("old");
    fs::create_dir(&dir).unwrap();
    fs::write(dir.join("runs.csv"), "task_id\n").unwrap();
    fs::write(
        dir.join("manifest.json"),
        r#"{"crate_version": "0.1.0", "fingerprint": "x", "replicate_seeds": [1]}"#,
    )
    .unwrap();
    assert_eq!(manifest_command(&dir).as_deref(), Some("sweep"));
    assert!(check_target(&dir, OutputKind::Sweep, false).is_ok());
    assert!(check_target(&dir, OutputKind::Run, false).is_err());
}

#[test]
fn links_and_files_are_refused_even_when_forced() {
    let root = tempfile::tempdir().unwrap();
    let file = root.path().join("notes.txt");
    fs::write(&file, "keep").unwrap();
    assert!(check_target(&file, OutputKind::Run, true).is_err());
    assert!(write_folder(&file, OutputKind::Run, &[manifest("run")], true).is_err());
    #[cfg(unix)]
    {
        let target = root.path().join("real");
        fs::create_dir(&target).unwrap();
        let link = root.path().join("link");
        std::os::unix::fs::symlink(&target, &link).unwrap();
        assert!(check_target(&link, OutputKind::Run, true).is_err());
        assert!(write_file(&link, b"x").is_err());
    }
    assert_eq!(fs::read_to_string(&file).unwrap(), "keep");
}

/// A staging folder beside `parent/name` as an interrupted write leaves
/// it, its marker saying `marker`.
fn leftover(parent: &Path, name: &str, marker: &str) -> PathBuf {
    let path = Staging::new(parent, name).unwrap().0.keep();
    fs::write(path.join(MARKER), marker).unwrap();
    fs::create_dir(path.join(NEW)).unwrap();
    fs::write(path.join(NEW).join("summary.json"), "{}").unwrap();
    path
}

#[test]
fn only_fairways_leftovers_of_a_gone_writer_are_removed() {
    let root = tempfile::tempdir().unwrap();
    let d = root.path();
    let host = this_host().unwrap_or_default();
    let me = std::process::id();
    let dead = leftover(d, "run", &format!("{MARKER_LINE}\nhost {host}\npid {me}\n"));
    // Another host's writer cannot be asked: left for an hour.
    let elsewhere = leftover(
        d,
        "run",
        &format!("{MARKER_LINE}\nhost elsewhere\npid {me}\n"),
    );
    let stale = leftover(
        d,
        "run",
        &format!("{MARKER_LINE}\nhost elsewhere\npid {me}\n"),
    );
    fs::File::options()
        .write(true)
        .open(stale.join(MARKER))
        .unwrap()
        .set_modified(std::time::SystemTime::now() - 2 * ABANDONED_AFTER)
        .unwrap();
    // A folder the user put into it, or another marker, is not ours.
    let used = leftover(d, "run", &format!("{MARKER_LINE}\nhost {host}\npid {me}\n"));
    fs::write(used.join("draft.md"), "a user's").unwrap();
    let mimic = leftover(d, "run", &format!("not fairway\nhost {host}\npid {me}\n"));
    // Another output's leftover is not this one's.
    let other = leftover(
        d,
        "sweep",
        &format!("{MARKER_LINE}\nhost {host}\npid {me}\n"),
    );
    write_folder(&d.join("run"), OutputKind::Run, &[manifest("run")], false).unwrap();
    assert!(!dead.exists());
    assert!(!stale.exists());
    for kept in [&elsewhere, &used, &mimic, &other] {
        assert!(kept.exists(), "{}", kept.display());
    }
    #[cfg(target_os = "linux")]
    {
        // A writer on this host that is still running (init always is).
        let running = leftover(d, "run", &format!("{MARKER_LINE}\nhost {host}\npid 1\n"));
        write_folder(&d.join("run"), OutputKind::Run, &[manifest("run")], false).unwrap();
        assert!(running.exists());
    }
}

#[test]
fn a_users_files_named_like_leftovers_are_kept() {
    let root = tempfile::tempdir().unwrap();
    let d = root.path();
    fs::write(d.join(".results.old-2024.tar"), "an archive").unwrap();
    fs::create_dir(d.join(".results.writing-notes")).unwrap();
    fs::write(d.join(".results.writing-notes/draft.md"), "a draft").unwrap();
    fs::create_dir(d.join(".results.writing-abc123")).unwrap();
    fs::write(d.join(".results.writing-abc123/new"), "mine").unwrap();
    fs::write(d.join(".results.writing-xyz789"), "a file").unwrap();
    for _ in 0..2 {
        write_folder(
            &d.join("results"),
            OutputKind::Run,
            &[manifest("run")],
            false,
        )
        .unwrap();
        write_file(&d.join("results/summary.json"), b"{}").unwrap();
    }
    assert_eq!(
        names(d),
        [
            ".results.old-2024.tar",
            ".results.writing-abc123",
            ".results.writing-notes",
            ".results.writing-xyz789",
            "results"
        ]
    );
    assert_eq!(names(&d.join("results")), ["manifest.json", "summary.json"]);
}

#[test]
fn a_file_of_fairways_is_replaced_a_forced_foreign_one_said() {
    let root = tempfile::tempdir().unwrap();
    let path = root.path().join("w.svg");
    let ours = |bytes: &[u8]| bytes.starts_with(b"<!-- ours -->");
    assert!(!write_own_file(&path, b"<!-- ours --> 1", ours, false).unwrap());
    assert!(!write_own_file(&path, b"<!-- ours --> 2", ours, false).unwrap());
    fs::write(&path, "mine").unwrap();
    let e = why(write_own_file(&path, b"<!-- ours --> 3", ours, false).unwrap_err());
    assert!(e.contains("pass --force"), "{e}");
    assert_eq!(fs::read_to_string(&path).unwrap(), "mine");
    assert!(write_own_file(&path, b"<!-- ours --> 4", ours, true).unwrap());
    assert_eq!(fs::read_to_string(&path).unwrap(), "<!-- ours --> 4");
    assert_eq!(names(root.path()), ["w.svg"]);
}
