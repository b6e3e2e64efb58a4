//! Staging folders: every write is built in a folder beside its target,
//! `.NAME.writing-XXXXXX` (six random letters and digits), whose first
//! entry is the marker file `.fairway-staging` naming the host and the
//! process, and then takes the target's place in one step (see the
//! [`store`](super::store) for the rule). Only a marked staging folder whose
//! writer is gone is ever removed as a leftover.

use std::ffi::OsStr;
use std::fs;
use std::io;
use std::path::{Path, PathBuf};
use std::time::Duration;

use super::store::{StoreError, at};

/// The folder a path is in (`.` for a bare name) and its own name.
pub(super) fn parent_and_name(path: &Path) -> (PathBuf, String) {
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

/// The marker file in every staging folder, written first.
pub(super) const MARKER: &str = ".fairway-staging";
/// The first line of every marker.
pub(super) const MARKER_LINE: &str = "fairway staging folder";
/// In a staging folder: the output being built (after an exchange, the old
/// output), and the old output parked by the two-rename exchange.
pub(super) const NEW: &str = "new";
pub(super) const OLD: &str = "old";
/// The random part of a staging folder's name: as many letters and digits.
const RANDOM_CHARS: usize = 6;
/// A staging folder lives only while its bytes are written; one this old
/// has no writer, whatever host its marker names.
pub(super) const ABANDONED_AFTER: Duration = Duration::from_secs(3600);

/// A staging folder: created with its marker, removed when dropped.
pub(super) struct Staging(pub(super) tempfile::TempDir);

impl Staging {
    pub(super) fn new(parent: &Path, name: &str) -> Result<Self, StoreError> {
        let dir = tempfile::Builder::new()
            .prefix(&staging_prefix(name))
            .rand_bytes(RANDOM_CHARS)
            .tempdir_in(parent)
            .map_err(at(parent))?;
        let marker = dir.path().join(MARKER);
        let text = format!(
            "{MARKER_LINE}\nhost {}\npid {}\n",
            this_host().unwrap_or_default(),
            std::process::id()
        );
        fs::write(&marker, text).map_err(at(&marker))?;
        Ok(Self(dir))
    }

    pub(super) fn join(&self, entry: &str) -> PathBuf {
        self.0.path().join(entry)
    }
}

fn staging_prefix(name: &str) -> String {
    format!(".{name}.writing-")
}

/// Whether the entry `name` of `dir` is a staging folder of fairway's
/// (see the module doc), which a later write removes.
pub fn is_staging_folder(dir: &Path, name: &OsStr) -> bool {
    is_staging_name(name) && staging_marker(&dir.join(name)).is_some()
}

/// Whether `name` has the shape of a staging folder's name:
/// `.NAME.writing-` and the random letters and digits.
fn is_staging_name(name: &OsStr) -> bool {
    let Some(name) = name.to_str() else {
        return false;
    };
    name.starts_with('.')
        && name.rsplit_once(".writing-").is_some_and(|(_, random)| {
            random.len() == RANDOM_CHARS && random.bytes().all(|b| b.is_ascii_alphanumeric())
        })
}

/// What a staging folder's marker says.
#[derive(Debug)]
struct Marker {
    host: Option<String>,
    pid: Option<u32>,
    age: Option<Duration>,
}

/// The marker of `path` when it is a staging folder of fairway's: a real
/// folder holding a marker file whose first line is [`MARKER_LINE`], and
/// nothing but the marker, [`NEW`] and [`OLD`].
fn staging_marker(path: &Path) -> Option<Marker> {
    if !fs::symlink_metadata(path).ok()?.is_dir() {
        return None;
    }
    let marker = path.join(MARKER);
    let meta = fs::symlink_metadata(&marker).ok()?;
    if !meta.file_type().is_file() || meta.len() > 4096 {
        return None;
    }
    let text = fs::read_to_string(&marker).ok()?;
    let mut lines = text.lines();
    if lines.next()? != MARKER_LINE {
        return None;
    }
    for entry in fs::read_dir(path).ok()? {
        let name = entry.ok()?.file_name();
        if name != MARKER && name != NEW && name != OLD {
            return None;
        }
    }
    let mut says = Marker {
        host: None,
        pid: None,
        age: meta.modified().ok().and_then(|t| t.elapsed().ok()),
    };
    for line in lines {
        match line.split_once(' ') {
            Some(("host", host)) if !host.is_empty() => says.host = Some(host.to_string()),
            Some(("pid", pid)) => says.pid = pid.parse().ok(),
            _ => {}
        }
    }
    Some(says)
}

impl Marker {
    /// Whether its writer is gone: it names this host and a process no
    /// longer running (or this one, whose writes do not overlap), or it is
    /// older than [`ABANDONED_AFTER`]. A writer on another host cannot be
    /// asked, so its folder is left alone until then.
    fn is_abandoned(&self) -> bool {
        let old = self.age.is_some_and(|age| age > ABANDONED_AFTER);
        let here = this_host().is_some_and(|h| self.host.as_deref() == Some(h.as_str()));
        let gone = self
            .pid
            .is_some_and(|pid| pid == std::process::id() || !is_running(pid));
        old || (here && gone)
    }
}

/// This host's name, where the system tells it simply.
pub(super) fn this_host() -> Option<String> {
    #[cfg(target_os = "linux")]
    {
        let name = fs::read_to_string("/proc/sys/kernel/hostname").ok()?;
        let name = name.trim();
        (!name.is_empty()).then(|| name.to_string())
    }
    #[cfg(not(target_os = "linux"))]
    None
}

/// Whether process `pid` of this host is running; where that cannot be
/// asked, it is taken to be.
fn is_running(pid: u32) -> bool {
    #[cfg(target_os = "linux")]
    {
        Path::new("/proc").join(pid.to_string()).exists()
    }
    #[cfg(not(target_os = "linux"))]
    {
        let _ = pid;
        true
    }
}

/// Removes the staging folders an interrupted write to `parent/name` left,
/// and nothing else: only a staging folder of fairway's (its name, its
/// marker, its contents) whose writer is gone.
pub(super) fn clean_leftovers(parent: &Path, name: &str) {
    let prefix = staging_prefix(name);
    let Ok(entries) = fs::read_dir(parent) else {
        return;
    };
    for entry in entries.flatten() {
        let file_name = entry.file_name();
        let ours = file_name
            .to_str()
            .is_some_and(|n| n.starts_with(&prefix) && is_staging_name(&file_name));
        if ours && staging_marker(&entry.path()).is_some_and(|m| m.is_abandoned()) {
            let _ = fs::remove_dir_all(entry.path());
        }
    }
}

/// Puts the folder `new` in the place of `dir` in one step where the
/// system can; `old`, in the same staging folder as `new`, is where the
/// old output is parked where it cannot. Either way `new`'s staging
/// folder holds the old output afterwards.
pub(super) fn exchange(new: &Path, dir: &Path, old: &Path) -> io::Result<()> {
    #[cfg(target_os = "linux")]
    {
        use rustix::fs::{CWD, RenameFlags, renameat_with};
        match renameat_with(CWD, new, CWD, dir, RenameFlags::EXCHANGE) {
            Ok(()) => return Ok(()),
            Err(e) if e == rustix::io::Errno::INVAL || e == rustix::io::Errno::NOSYS => {}
            Err(e) => return Err(e.into()),
        }
    }
    exchange_by_renames(new, dir, old)
}

/// Two renames: a kill between them leaves the old output in the marked
/// staging folder (and `dir` missing), which the next write to `dir`
/// removes as it writes the output that was to replace it.
fn exchange_by_renames(new: &Path, dir: &Path, old: &Path) -> io::Result<()> {
    fs::rename(dir, old)?;
    if let Err(e) = fs::rename(new, dir) {
        let _ = fs::rename(old, dir);
        return Err(e);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn a_staging_folder_holds_its_marker_and_only_its_names() {
        let root = tempfile::tempdir().unwrap();
        let staging = Staging::new(root.path(), "run").unwrap();
        let path = staging.0.path().to_path_buf();
        assert_eq!(names(&path), [MARKER]);
        let name = path.file_name().unwrap();
        assert!(is_staging_name(name), "{name:?}");
        let marker = fs::read_to_string(path.join(MARKER)).unwrap();
        assert!(
            marker.starts_with(&format!("{MARKER_LINE}\nhost ")),
            "{marker}"
        );
        assert!(
            marker.ends_with(&format!("\npid {}\n", std::process::id())),
            "{marker}"
        );
        assert!(staging_marker(&path).is_some());
        fs::create_dir(path.join(NEW)).unwrap();
        assert!(staging_marker(&path).is_some());
        fs::write(path.join("draft.md"), "a user's").unwrap();
        assert!(staging_marker(&path).is_none());
        drop(staging);
        assert!(!path.exists());
        for name in [
            ".run.writing-notes",
            ".run.writing-abc12",
            ".run.old-abc123",
            "run.writing-abc123",
        ] {
            assert!(!is_staging_name(OsStr::new(name)), "{name}");
        }
    }

    #[test]
    fn the_rename_exchange_parks_the_old_output_when_staged() {
        let root = tempfile::tempdir().unwrap();
        let d = root.path();
        let dir = d.join("run");
        fs::create_dir(&dir).unwrap();
        fs::write(dir.join("old.txt"), "old").unwrap();
        let staging = Staging::new(d, "run").unwrap();
        fs::create_dir(staging.join(NEW)).unwrap();
        fs::write(staging.join(NEW).join("new.txt"), "new").unwrap();
        exchange_by_renames(&staging.join(NEW), &dir, &staging.join(OLD)).unwrap();
        assert_eq!(names(&dir), ["new.txt"]);
        assert_eq!(names(&staging.join(OLD)), ["old.txt"]);
        assert!(staging_marker(staging.0.path()).is_some());
        // A failed second rename puts the old output back.
        let other = Staging::new(d, "run").unwrap();
        let e = exchange_by_renames(&other.join(NEW), &dir, &other.join(OLD));
        assert!(e.is_err());
        assert_eq!(names(&dir), ["new.txt"]);
    }
}
