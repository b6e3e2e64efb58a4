//! Writing outputs without losing a user's data (`docs/simulator.md` §6
//! "Outputs"). One rule for every command that writes:
//!
//! - A missing output folder is created. An existing one is replaced only
//!   when it is empty or every entry in it is the command's own: its
//!   `manifest.json` names the command (see [`manifest_command`]), and each
//!   entry is a regular file the manifest lists in its `files` (for a
//!   manifest of an earlier version, which has no list, one of the
//!   command's names, [`OutputKind::files`]), a run's `replay.html` that is
//!   fairway's replay page, or a staging folder of fairway's (below).
//!   Anything else is refused, naming the first foreign entry in sorted
//!   order; a folder the command's [`OutputKind`] protects (one holding
//!   the shards of a cluster sweep) is refused saying why. Forcing replaces
//!   the folder whole, and [`Replaced`] names what the old folder held
//!   that the new output does not.
//! - A path that is a symbolic link, a file or a device is never written
//!   through, forced or not; nor is the current folder or one above it.
//! - Files added to an existing folder ([`write_files`], for `sweep merge`)
//!   replace only files of an earlier output of the same command there;
//!   anything else of the same name is refused, and nothing is forced.
//! - Every write is staged in a folder beside its target,
//!   `.NAME.writing-XXXXXX` (six random letters and digits), whose first
//!   entry, written before anything else, is the marker file
//!   `.fairway-staging` naming the host and the process. The output is
//!   built in the staging folder's `new` and then takes the target's place:
//!   a folder by one atomic exchange (Linux `renameat2(RENAME_EXCHANGE)`;
//!   where that is missing, two renames that park the old output in the
//!   staging folder's `old`), a file by one rename; so at every instant the
//!   path holds the whole old output or the whole new one. The staging
//!   folder, holding the old output after an exchange, is then removed.
//! - An interrupted write leaves its staging folder. The next write to the
//!   same path removes it only when it is a real folder holding fairway's
//!   marker and nothing but the marker, `new` and `old`, and its writer is
//!   gone: the marker names this host and a process that is no longer
//!   running, or it is over an hour old. Anything else named like a
//!   leftover is a user's and is never touched, and neither are the
//!   unmarked leftovers of earlier versions (`.NAME.writing-*`,
//!   `.NAME.old-*`): those are the user's to delete.

use std::ffi::{OsStr, OsString};
use std::fs;
use std::io::{self, Read};
use std::path::{Path, PathBuf};

use serde::Serialize;

use super::kind::OutputKind;
use super::staging::{
    NEW, OLD, Staging, clean_leftovers, exchange, is_staging_folder, parent_and_name,
};

/// A file to write: its name inside the folder, and its bytes.
pub type NamedFile = (&'static str, Vec<u8>);

/// The name of the manifest in every output folder.
pub const MANIFEST: &str = "manifest.json";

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

/// The error of an I/O operation on `path`.
pub(super) fn at(path: &Path) -> impl FnOnce(io::Error) -> StoreError + '_ {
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

/// What the end of a refusal of a whole folder suggests. Every command
/// that replaces folders has `--out` and `--force`.
const OUT_OR_FORCE: &str =
    "choose another --out, or pass --force to replace the folder and everything in it";

/// `files` followed by their `manifest.json`: `manifest` with a `files`
/// list naming each of them and the manifest itself, by which a later
/// write knows the folder's own entries.
pub fn with_manifest<M: Serialize>(
    mut files: Vec<NamedFile>,
    manifest: &M,
) -> Result<Vec<NamedFile>, serde_json::Error> {
    #[derive(Serialize)]
    struct Listed<'a, M> {
        #[serde(flatten)]
        manifest: &'a M,
        files: Vec<&'static str>,
    }
    let mut names: Vec<&'static str> = files.iter().map(|(name, _)| *name).collect();
    names.push(MANIFEST);
    let bytes = serde_json::to_vec_pretty(&Listed {
        manifest,
        files: names,
    })?;
    files.push((MANIFEST, bytes));
    Ok(files)
}

/// What a folder's manifest says: the command that wrote it, and the
/// files it lists (`None` for a manifest of an earlier version).
#[derive(Debug, Default)]
struct ManifestSays {
    command: Option<String>,
    files: Option<Vec<String>>,
}

fn read_manifest(dir: &Path) -> ManifestSays {
    let Some(value) = fs::read(dir.join(MANIFEST))
        .ok()
        .and_then(|bytes| serde_json::from_slice::<serde_json::Value>(&bytes).ok())
    else {
        return ManifestSays::default();
    };
    let command = match value.get("command") {
        Some(command) => command.as_str().map(str::to_string),
        None => OutputKind::of_earlier_manifest(&value).map(|kind| kind.command().to_string()),
    };
    let files = value.get("files").and_then(|list| {
        list.as_array()?
            .iter()
            .map(|name| name.as_str().map(str::to_string))
            .collect()
    });
    ManifestSays { command, files }
}

/// The `command` of the `manifest.json` in `dir`, if it has one. Manifests
/// of earlier fairway versions, which named no command, are recognised by
/// their fields: a sweep's lists its replicate seeds, a run's its overrides.
pub fn manifest_command(dir: &Path) -> Option<String> {
    read_manifest(dir).command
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

/// The names of the entries of `dir`, sorted.
fn entries(dir: &Path) -> Result<Vec<OsString>, StoreError> {
    let mut names = Vec::new();
    for entry in fs::read_dir(dir).map_err(at(dir))? {
        names.push(entry.map_err(at(dir))?.file_name());
    }
    names.sort();
    Ok(names)
}

/// Whether the entry `name` of `dir`, a folder of a `kind` output whose
/// manifest lists `listed`, is one the command itself writes.
fn is_own_entry(dir: &Path, name: &OsStr, kind: OutputKind, listed: Option<&[String]>) -> bool {
    let path = dir.join(name);
    let Ok(meta) = fs::symlink_metadata(&path) else {
        return false;
    };
    if meta.is_dir() {
        return is_staging_folder(dir, name);
    }
    let Some(name) = name.to_str() else {
        return false;
    };
    if !meta.file_type().is_file() {
        return false;
    }
    if let Some(own) = kind.owns_by_content(name, || head(&path).ok()) {
        return own;
    }
    name == MANIFEST
        || match listed {
            Some(list) => list.iter().any(|n| n == name),
            None => kind.files_before_lists().contains(&name),
        }
}

/// The first KiB of a file.
fn head(path: &Path) -> io::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    fs::File::open(path)?.take(1024).read_to_end(&mut bytes)?;
    Ok(bytes)
}

/// The entry `name` of `dir` as messages show it: a folder's ends in `/`.
fn shown(dir: &Path, name: &OsStr) -> String {
    let is_dir = fs::symlink_metadata(dir.join(name)).is_ok_and(|m| m.is_dir());
    let name = name.to_string_lossy();
    if is_dir {
        format!("{name}/")
    } else {
        name.into_owned()
    }
}

/// Why the existing folder `dir` may not receive a `kind` output, or
/// `None` when it may.
fn refusal(dir: &Path, kind: OutputKind) -> Result<Option<String>, StoreError> {
    let names = entries(dir)?;
    if names.is_empty() {
        return Ok(None);
    }
    let command = kind.command();
    if let Some(why) = kind.protection(dir) {
        return Ok(Some(format!("{why}; {OUT_OR_FORCE}")));
    }
    let manifest = read_manifest(dir);
    let written_by = manifest
        .command
        .filter(|c| OutputKind::of_command(c).is_some());
    let foreign = |is_own: &dyn Fn(&OsStr) -> bool| {
        names
            .iter()
            .find(|name| !is_own(name))
            .map(|name| shown(dir, name))
    };
    Ok(match written_by {
        Some(c) if c == command => {
            let listed = manifest.files.as_deref();
            foreign(&|name| is_own_entry(dir, name, kind, listed)).map(|name| {
                format!(
                    "holds `{name}`, which a `fairway {command}` does not write; {OUT_OR_FORCE}"
                )
            })
        }
        Some(other) => Some(format!(
            "holds the output of a `fairway {other}` (its {MANIFEST} says so), not of a \
             `fairway {command}`; {OUT_OR_FORCE}"
        )),
        None => foreign(&|name| is_staging_folder(dir, name)).map(|name| {
            format!(
                "holds `{name}`, and is not the output of a `fairway {command}`; {OUT_OR_FORCE}"
            )
        }),
    })
}

/// Checks, before any work, that `dir` may receive a `kind` output: it is
/// missing, empty, or holds only the command's own entries (see the module
/// doc), or `force` is given (which never overrides the refusal of links,
/// files, devices and the current folder). The message of a refusal
/// suggests `--out` and `--force`, which every caller has.
pub fn check_target(dir: &Path, kind: OutputKind, force: bool) -> Result<(), StoreError> {
    if !check_path(dir)? || force {
        return Ok(());
    }
    match refusal(dir, kind)? {
        None => Ok(()),
        Some(why) => Err(refused(dir, why)),
    }
}

/// What replacing a folder removed.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Replaced {
    /// The entries of the old folder that the new output does not hold
    /// again, sorted; a folder's name ends in `/`.
    pub removed: Vec<String>,
}

impl Replaced {
    /// At most this many names are shown by [`Replaced::note`].
    const SHOWN: usize = 20;

    /// One line for stderr naming what was removed from `dir`, if anything
    /// was.
    pub fn note(&self, dir: &Path) -> Option<String> {
        if self.removed.is_empty() {
            return None;
        }
        let mut list = self.removed[..self.removed.len().min(Self::SHOWN)].join(", ");
        if self.removed.len() > Self::SHOWN {
            list += &format!(" and {} more", self.removed.len() - Self::SHOWN);
        }
        let dir = dir.display().to_string();
        Some(format!(
            "removed from {}/ (not written again): {list}",
            dir.trim_end_matches('/')
        ))
    }
}

/// Writes `files` as the folder `dir` for a `kind` output, replacing what
/// `dir` held, all at once. The target is checked again here as
/// [`check_target`] does (it may have changed while the output was
/// computed). Returns what the old folder held that the new one does not.
pub fn write_folder(
    dir: &Path,
    kind: OutputKind,
    files: &[NamedFile],
    force: bool,
) -> Result<Replaced, StoreError> {
    let exists = check_path(dir)?;
    let mut replaced = Replaced::default();
    if exists {
        if !force && let Some(why) = refusal(dir, kind)? {
            return Err(refused(dir, why));
        }
        for name in entries(dir)? {
            if files.iter().any(|(file, _)| OsStr::new(file) == name) {
                continue;
            }
            replaced.removed.push(shown(dir, &name));
        }
    }
    let (parent, name) = parent_and_name(dir);
    fs::create_dir_all(&parent).map_err(at(&parent))?;
    clean_leftovers(&parent, &name);
    let staging = Staging::new(&parent, &name)?;
    let new = staging.join(NEW);
    fs::create_dir(&new).map_err(at(&new))?;
    for (file_name, bytes) in files {
        let path = new.join(file_name);
        fs::write(&path, bytes).map_err(at(&path))?;
    }
    readable_by_all(&new, 0o755)?;
    if exists {
        exchange(&new, dir, &staging.join(OLD)).map_err(at(dir))?;
    } else {
        fs::rename(&new, dir).map_err(at(dir))?;
    }
    // Dropping the staging folder removes it, with the old output in it.
    drop(staging);
    Ok(replaced)
}

/// Writes one file atomically: staged beside `path`, then renamed over it.
/// `path` must not be a link or anything but a file.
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
    let staging = Staging::new(&parent, &name)?;
    let staged = staging.join(NEW);
    fs::write(&staged, bytes).map_err(at(path))?;
    readable_by_all(&staged, 0o644)?;
    fs::rename(&staged, path).map_err(at(path))
}

/// Writes one file that replaces only a file fairway wrote: an existing
/// `path` must pass `is_ours` (which sees its first KiB), or `force` must
/// be given. The message of a refusal suggests `--force`, which every
/// caller has. `Ok(true)` when it replaced, forced, a file fairway had not
/// written.
pub fn write_own_file(
    path: &Path,
    bytes: &[u8],
    is_ours: impl Fn(&[u8]) -> bool,
    force: bool,
) -> Result<bool, StoreError> {
    let foreign = match head(path) {
        Ok(existing) => !is_ours(&existing),
        // There but unreadable: not known to be fairway's. Anything but a
        // file is refused by `write_file`, forced or not.
        Err(_) => fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_file()),
    };
    if foreign && !force {
        return Err(refused(
            path,
            "exists and was not written by fairway; choose another path, or pass --force to replace it",
        ));
    }
    write_file(path, bytes)?;
    Ok(foreign)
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

/// Writes each of `files` atomically into the existing folder `dir`
/// (`sweep merge`, beside the shards). A file of the same name already
/// there is replaced only when it is the own entry of an earlier `kind`
/// output in `dir`; anything else is refused before any file is written,
/// naming it. There is no forcing: the message says to move the file out.
pub fn write_files(dir: &Path, kind: OutputKind, files: &[NamedFile]) -> Result<(), StoreError> {
    let manifest = read_manifest(dir);
    let earlier = manifest.command.as_deref() == Some(kind.command());
    for (name, _) in files {
        let path = dir.join(name);
        let taken = fs::symlink_metadata(&path).is_ok();
        let own = earlier && is_own_entry(dir, OsStr::new(name), kind, manifest.files.as_deref());
        if taken && !own {
            return Err(refused(
                &path,
                format!(
                    "was not written by an earlier `fairway {}` here; move it out of {} and run \
                     the command again",
                    kind.command(),
                    dir.display()
                ),
            ));
        }
    }
    for (name, bytes) in files {
        write_file(&dir.join(name), bytes)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests;
