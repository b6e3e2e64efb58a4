//! The kinds of output folder and what each command knows of its own: the
//! files it writes, an entry it owns that no manifest lists, a folder it
//! must not replace whatever its manifest says, and how a manifest of an
//! earlier version shows which command wrote it. The [`store`](super::store)
//! applies one rule to all of them and knows none of these.

use std::path::Path;

use super::run_files::{REPLAY_PAGE, is_replay_page};
use super::sweep_files::cluster_shards;
use crate::sweep::shard;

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
    /// Every kind.
    pub const ALL: [Self; 4] = [Self::Run, Self::Sweep, Self::Observe, Self::Fit];

    /// The command's name.
    pub fn command(self) -> &'static str {
        match self {
            Self::Run => "run",
            Self::Sweep => "sweep",
            Self::Observe => "observe",
            Self::Fit => "fit",
        }
    }

    /// The kind whose command is `command`.
    pub fn of_command(command: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|kind| kind.command() == command)
    }

    /// Every file name the command may write into its folder.
    pub fn files(self) -> &'static [&'static str] {
        match self {
            Self::Run => super::run_files::FILES,
            Self::Sweep => super::sweep_files::FILES,
            Self::Observe => super::observe_files::FILES,
            Self::Fit => super::fit_files::FILES,
        }
    }

    /// What its own entries are when a manifest lists none: the files the
    /// command wrote before manifests listed theirs. A file it writes only
    /// since (a run's `meetings.csv`, `crossings.csv`, …) in such a folder
    /// is someone else's.
    pub fn files_before_lists(self) -> &'static [&'static str] {
        match self {
            Self::Run => super::run_files::FILES_BEFORE_LISTS,
            other => other.files(),
        }
    }

    /// For a file whose content shows who wrote it, whether this command
    /// did: a run's `replay.html` (which `fairway replay` adds after the
    /// run, so no manifest lists it) is the run's when the page says it is
    /// fairway's; `head` gives its first KiB. `None` for every other file,
    /// which the manifest decides.
    pub fn owns_by_content(
        self,
        name: &str,
        head: impl FnOnce() -> Option<Vec<u8>>,
    ) -> Option<bool> {
        (self == Self::Run && name == REPLAY_PAGE)
            .then(|| head().is_some_and(|bytes| is_replay_page(&bytes)))
    }

    /// Why the folder `dir` must not be replaced by this command's output
    /// unless forced, whatever its manifest says: it holds the shards of a
    /// cluster sweep, which only `sweep merge` reads. The sentence ends
    /// before what to do instead of forcing.
    pub fn protection(self, dir: &Path) -> Option<String> {
        let count = cluster_shards(dir)?;
        let merge = if self == Self::Sweep {
            format!("; merge them with `fairway sweep merge {}`", dir.display())
        } else {
            String::new()
        };
        Some(format!(
            "holds {count} shard{s} of a cluster sweep ({}/, sweep.json), which a `fairway {}` \
             here would delete{merge}",
            shard::SHARDS_DIR,
            self.command(),
            s = if count == 1 { "" } else { "s" },
        ))
    }

    /// The command that wrote a manifest of an earlier version, which named
    /// none, known by its fields: a sweep's lists its replicate seeds, a
    /// run's its overrides. `None` when it is not fairway's.
    pub fn of_earlier_manifest(manifest: &serde_json::Value) -> Option<Self> {
        if manifest.get("crate_version").is_none() {
            None
        } else if manifest.get("replicate_seeds").is_some() {
            Some(Self::Sweep)
        } else if manifest.get("overrides").is_some() {
            Some(Self::Run)
        } else {
            None
        }
    }
}
