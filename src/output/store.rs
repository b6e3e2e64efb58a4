//! Writing outputs without losing a user's data (`docs/simulator.md` §6
//! "Outputs"). One rule for every command that writes:
//!
//! - A missing output folder is created. An existing one is replaced only
//!   when it is empty or holds a fairway output of the same kind (its
//!   `manifest.json` names the command); anything else is refused, naming
//!   the path, unless the user forces it. A path that is a symbolic link, a
//!   file or a device is never written through, forced or not; nor is the
//!   current folder or one above it.
//! - Every file goes into a hidden staging folder beside the target, which
//!   then takes the target's place in one atomic exchange (Linux
//!   `renameat2(RENAME_EXCHANGE)`; elsewhere two renames), so at every
//!   instant the path holds the whole old output or the whole new one.
//! - Staging leftovers of an interrupted write (`.NAME.writing-*`,
//!   `.NAME.old-*`) are removed at the next write to the same path.

use std::fs;
use std::io;
use std::path::{Path, PathBuf};

/// A file to write: its name inside the folder, and its bytes.
pub type NamedFile = (&'static str, Vec<u8>);

/// The kinds of output folder, as their `manifest.json` names them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum OutputKind {
    /// `fairway run`.
    Run,
    /// `fairway sweep` (and `sweep merge`).
    Sweep,
    /// `fairway observe --out`.
    Observe,
    /// `fairway fit --out`.
    Fit,
}

impl OutputKind {
    /// The command's name.
    pub fn command(self) -> &'static str {
        match self {
            Self::Run => "run",
            Self::Sweep => "sweep",
            Self::Observe => "observe",
            Self::Fit => "fit",
        }
    }
}

/// Why an output could not be written.
#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    /// An I/O operation failed.
    #[error("cannot write {path}")]
    Io {
        /// The path involved.
        path: PathBuf,
        /// The I/O error.
        #[source]
        source: io::Error,
    },
    /// The target is not ours to replace.
    #[error("{path}: {why}")]
    Refused {
        /// The path.
        path: PathBuf,
        /// Why, and what to do instead.
        why: String,
    },
}

fn at(path: &Path) -> impl FnOnce(io::Error) -> StoreError + '_ {
    move |source| StoreError::Io {
        path: path.to_path_buf(),
        source,
    }
}

fn refused(path: &Path, why: impl Into<String>) -> StoreError {
    StoreError::Refused {
        path: path.to_path_buf(),
        why: why.into(),
    }
}

/// The `command` of the `manifest.json` in `dir`, if it has one. Manifests
/// of earlier fairway versions, which named no command, are recognised by
/// their fields: a sweep's lists its replicate seeds, a run's its overrides.
pub fn manifest_command(dir: &Path) -> Option<String> {
    let bytes = fs::read(dir.join("manifest.json")).ok()?;
    let value: serde_json::Value = serde_json::from_slice(&bytes).ok()?;
    if let Some(command) = value.get("command") {
        return command.as_str().map(str::to_string);
    }
    value.get("crate_version")?;
    if value.get("replicate_seeds").is_some() {
        Some("sweep".into())
    } else if value.get("overrides").is_some() {
        Some("run".into())
    } else {
        None
    }
}

/// Refuses a path that is a link, a file, a device, or the current folder
/// or one above it. `Ok(true)` when it is an existing folder.
pub fn check_path(path: &Path) -> Result<bool, StoreError> {
    let meta = match fs::symlink_metadata(path) {
        Ok(meta) => meta,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(false),
        Err(e) => return Err(at(path)(e)),
    };
    if meta.file_type().is_symlink() {
        return Err(refused(
            path,
            "is a symbolic link; fairway does not write through links (give the real folder)",
        ));
    }
    if !meta.is_dir() {
        return Err(refused(
            path,
            "exists and is not a folder; choose another output path",
        ));
    }
    let here = std::env::current_dir().map_err(at(Path::new(".")))?;
    let target = fs::canonicalize(path).map_err(at(path))?;
    if here.starts_with(&target) {
        return Err(refused(
            path,
            "is the current folder or holds it; choose a folder inside it",
        ));
    }
    Ok(true)
}

/// Checks, before any work, that `dir` may receive a `kind` output: it is
/// missing, empty, or a fairway output of that kind, or `force` is given
/// (which never overrides the refusal of links, files, devices and the
/// current folder).
pub fn check_target(dir: &Path, kind: OutputKind, force: bool) -> Result<(), StoreError> {
    if !check_path(dir)? || force {
        return Ok(());
    }
    if manifest_command(dir).as_deref() == Some(kind.command()) {
        return Ok(());
    }
    let empty = fs::read_dir(dir).map_err(at(dir))?.next().is_none();
    if empty {
        return Ok(());
    }
    Err(refused(
        dir,
        format!(
            "holds files that are not the output of a `fairway {}`; choose another --out, \
             or pass --force to replace the folder and everything in it",
            kind.command()
        ),
    ))
}

fn parent_and_name(path: &Path) -> (PathBuf, String) {
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "output".to_string());
    (parent, name)
}

/// Removes what an interrupted write to `path` left beside it.
fn clean_leftovers(parent: &Path, name: &str) {
    let prefixes = [format!(".{name}.writing-"), format!(".{name}.old-")];
    let Ok(entries) = fs::read_dir(parent) else {
        return;
    };
    for entry in entries.flatten() {
        let file_name = entry.file_name().to_string_lossy().into_owned();
        if prefixes.iter().any(|p| file_name.starts_with(p.as_str())) {
            let path = entry.path();
            let _ = if path.is_dir() {
                fs::remove_dir_all(&path)
            } else {
                fs::remove_file(&path)
            };
        }
    }
}

/// Puts `staging` in the place of `dir` in one step where the system can.
fn exchange(staging: &Path, dir: &Path) -> io::Result<()> {
    #[cfg(target_os = "linux")]
    {
        use rustix::fs::{CWD, RenameFlags, renameat_with};
        match renameat_with(CWD, staging, CWD, dir, RenameFlags::EXCHANGE) {
            Ok(()) => return Ok(()),
            Err(e) if e == rustix::io::Errno::INVAL || e == rustix::io::Errno::NOSYS => {}
            Err(e) => return Err(e.into()),
        }
    }
    // Two renames: a kill between them leaves the old output at the
    // `.old-` path, which the next write cleans up.
    let (parent, name) = parent_and_name(dir);
    let old = tempfile::Builder::new()
        .prefix(&format!(".{name}.old-"))
        .tempdir_in(&parent)?
        .keep();
    let old_path = old.join("previous");
    fs::rename(dir, &old_path)?;
    fs::rename(staging, dir)?;
    fs::rename(&old_path, staging)?;
    fs::remove_dir(&old)
}

/// Writes `files` as the folder `dir`, replacing what `dir` held, all at
/// once. The caller has checked the target with [`check_target`] (checked
/// again here, without `force`, only for links and files).
pub fn write_folder(dir: &Path, files: &[NamedFile]) -> Result<(), StoreError> {
    let exists = check_path(dir)?;
    let (parent, name) = parent_and_name(dir);
    fs::create_dir_all(&parent).map_err(at(&parent))?;
    clean_leftovers(&parent, &name);
    let staging = tempfile::Builder::new()
        .prefix(&format!(".{name}.writing-"))
        .tempdir_in(&parent)
        .map_err(at(&parent))?;
    for (file_name, bytes) in files {
        let path = staging.path().join(file_name);
        fs::write(&path, bytes).map_err(at(&path))?;
    }
    readable_by_all(staging.path(), 0o755)?;
    if exists {
        exchange(staging.path(), dir).map_err(at(dir))?;
        // The staging path now holds the old output; dropping removes it.
        drop(staging);
    } else {
        fs::rename(staging.keep(), dir).map_err(at(dir))?;
    }
    Ok(())
}

/// Writes one file atomically: a temporary file in the same folder, then a
/// rename over `path`. `path` must not be a link or anything but a file.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), StoreError> {
    if let Ok(meta) = fs::symlink_metadata(path)
        && !meta.file_type().is_file()
    {
        return Err(refused(
            path,
            "exists and is not a regular file (a link, a folder or a device); choose another path",
        ));
    }
    let (parent, name) = parent_and_name(path);
    fs::create_dir_all(&parent).map_err(at(&parent))?;
    clean_leftovers(&parent, &name);
    let mut file = tempfile::Builder::new()
        .prefix(&format!(".{name}.writing-"))
        .tempfile_in(&parent)
        .map_err(at(&parent))?;
    io::Write::write_all(&mut file, bytes).map_err(at(path))?;
    let file = file.persist(path).map_err(|e| at(path)(e.error))?;
    drop(file);
    readable_by_all(path, 0o644)
}

/// Writes one file that replaces only a file fairway wrote: an existing
/// `path` must pass `is_ours`, or `force` must be given.
pub fn write_own_file(
    path: &Path,
    bytes: &[u8],
    is_ours: impl Fn(&[u8]) -> bool,
    force: bool,
) -> Result<(), StoreError> {
    if !force
        && let Ok(existing) = fs::read(path)
        && !is_ours(&existing)
    {
        return Err(refused(
            path,
            "exists and was not written by fairway; choose another path, or pass --force to replace it",
        ));
    }
    write_file(path, bytes)
}

/// Temporary files and folders are private (0600/0700); results are not.
fn readable_by_all(path: &Path, mode: u32) -> Result<(), StoreError> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        fs::set_permissions(path, fs::Permissions::from_mode(mode)).map_err(at(path))?;
    }
    #[cfg(not(unix))]
    let _ = (path, mode);
    Ok(())
}

/// Writes each of `files` atomically into the existing folder `dir`.
pub fn write_files(dir: &Path, files: &[NamedFile]) -> Result<(), StoreError> {
    for (name, bytes) in files {
        write_file(&dir.join(name), bytes)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn manifest(kind: &str) -> NamedFile {
        (
            "manifest.json",
            format!("{{\"command\": \"{kind}\"}}").into_bytes(),
        )
    }

    #[test]
    fn replaces_a_folder_whole() {
        let root = tempfile::tempdir().unwrap();
        let dir = root.path().join("run");
        write_folder(&dir, &[manifest("run"), ("a.txt", b"one".to_vec())]).unwrap();
        check_target(&dir, OutputKind::Run, false).unwrap();
        write_folder(&dir, &[manifest("run"), ("b.txt", b"two".to_vec())]).unwrap();
        assert_eq!(fs::read_to_string(dir.join("b.txt")).unwrap(), "two");
        assert!(!dir.join("a.txt").exists());
        // No staging folders are left behind.
        let leftovers: Vec<_> = fs::read_dir(root.path()).unwrap().collect();
        assert_eq!(leftovers.len(), 1);
    }

    #[test]
    fn a_folder_of_another_kind_or_of_user_files_is_refused() {
        let root = tempfile::tempdir().unwrap();
        let dir = root.path().join("mine");
        fs::create_dir(&dir).unwrap();
        check_target(&dir, OutputKind::Run, false).unwrap(); // empty
        fs::write(dir.join("thesis.tex"), "years of work").unwrap();
        let e = check_target(&dir, OutputKind::Run, false).unwrap_err();
        assert!(e.to_string().contains("--force"), "{e}");
        check_target(&dir, OutputKind::Run, true).unwrap();
        fs::write(dir.join("manifest.json"), r#"{"command": "sweep"}"#).unwrap();
        assert!(check_target(&dir, OutputKind::Run, false).is_err());
        assert!(check_target(&dir, OutputKind::Sweep, false).is_ok());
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
        assert!(write_folder(&file, &[manifest("run")]).is_err());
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

    #[test]
    fn leftovers_of_an_interrupted_write_are_cleaned_up() {
        let root = tempfile::tempdir().unwrap();
        let dir = root.path().join("run");
        fs::create_dir(root.path().join(".run.writing-abc")).unwrap();
        fs::create_dir_all(root.path().join(".run.old-def/previous")).unwrap();
        fs::write(root.path().join(".other.writing-x"), "not ours").unwrap();
        write_folder(&dir, &[manifest("run")]).unwrap();
        let mut names: Vec<String> = fs::read_dir(root.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert_eq!(names, [".other.writing-x", "run"]);
    }
}
