//! Writing an output folder atomically (`docs/simulator.md` §6 "Outputs"): every
//! file goes into a hidden temporary folder beside the target, which is then
//! renamed into place. An interrupted run leaves no half-written folder that
//! looks whole.

use std::fs;
use std::io;
use std::path::{Path, PathBuf};

/// A file to write: its name inside the folder, and its bytes.
pub type NamedFile = (&'static str, Vec<u8>);

/// Why an output folder could not be written.
#[derive(Debug, thiserror::Error)]
#[error("cannot write {path}")]
pub struct StoreError {
    /// The path involved.
    pub path: PathBuf,
    /// The I/O error.
    #[source]
    pub source: io::Error,
}

fn at(path: &Path) -> impl FnOnce(io::Error) -> StoreError + '_ {
    move |source| StoreError {
        path: path.to_path_buf(),
        source,
    }
}

/// Writes `files` into `dir`, replacing whatever `dir` held, all at once.
pub fn write_folder(dir: &Path, files: &[NamedFile]) -> Result<(), StoreError> {
    let parent = match dir.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    fs::create_dir_all(&parent).map_err(at(&parent))?;
    let name = dir
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "output".to_string());
    let staging = tempfile::Builder::new()
        .prefix(&format!(".{name}.writing-"))
        .tempdir_in(&parent)
        .map_err(at(&parent))?;
    for (file_name, bytes) in files {
        let path = staging.path().join(file_name);
        fs::write(&path, bytes).map_err(at(&path))?;
    }
    readable_by_all(staging.path(), 0o755)?;
    if dir.exists() {
        let old = tempfile::Builder::new()
            .prefix(&format!(".{name}.old-"))
            .tempdir_in(&parent)
            .map_err(at(&parent))?;
        let old_path = old.path().join("previous");
        fs::rename(dir, &old_path).map_err(at(dir))?;
        fs::rename(staging.keep(), dir).map_err(at(dir))?;
        drop(old);
    } else {
        fs::rename(staging.keep(), dir).map_err(at(dir))?;
    }
    Ok(())
}

/// Writes one file atomically: a temporary file in the same folder, then a
/// rename over `path`.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), StoreError> {
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    fs::create_dir_all(&parent).map_err(at(&parent))?;
    let mut file = tempfile::NamedTempFile::new_in(&parent).map_err(at(&parent))?;
    io::Write::write_all(&mut file, bytes).map_err(at(path))?;
    let file = file.persist(path).map_err(|e| StoreError {
        path: path.to_path_buf(),
        source: e.error,
    })?;
    drop(file);
    readable_by_all(path, 0o644)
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

    #[test]
    fn replaces_a_folder_whole() {
        let root = tempfile::tempdir().unwrap();
        let dir = root.path().join("run");
        write_folder(
            &dir,
            &[("a.txt", b"one".to_vec()), ("b.txt", b"two".to_vec())],
        )
        .unwrap();
        write_folder(&dir, &[("a.txt", b"three".to_vec())]).unwrap();
        assert_eq!(fs::read_to_string(dir.join("a.txt")).unwrap(), "three");
        assert!(!dir.join("b.txt").exists());
        // No staging folders are left behind.
        let leftovers: Vec<_> = fs::read_dir(root.path()).unwrap().collect();
        assert_eq!(leftovers.len(), 1);
    }
}
