//! Writing one shard of a sweep (`--shard I/N`): the sweep's definition,
//! the shard's records and their intervals, then its done-marker, each
//! atomically, so an
//! interrupted shard never looks complete ([`crate::sweep::shard`]).

use std::path::Path;

use super::staging::is_staging_folder;
use super::store::{StoreError, check_path, write_file};
use crate::sweep::Sweep;
use crate::sweep::cluster;
use crate::sweep::record::{RunRecord, csv_bytes, header, intervals_csv_bytes};
use crate::sweep::shard::SweepDefinition;
use crate::sweep::shard::{self, DoneMarker, ShardSpec};

/// Why a shard could not be written.
#[derive(Debug, thiserror::Error)]
pub enum ShardWriteError {
    /// A file could not be written.
    #[error(transparent)]
    Store(#[from] StoreError),
    /// The records could not be encoded.
    #[error("cannot encode the shard's records: {0}")]
    Encode(String),
}

/// Checks, before any work, that shards of `sweep` may be written into
/// `dir`: it is missing, empty but for fairway's own `shards/` and `slurm/`
/// folders (and staging folders, [`is_staging_folder`]), or holds shards of this very sweep (its
/// `sweep.json` has the same fingerprint). A folder of another sweep is
/// refused, forced or not; a folder of other files is refused unless
/// `force` is given (shards add files, they delete none).
pub fn check_shard_target(dir: &Path, sweep: &Sweep, force: bool) -> Result<(), StoreError> {
    let refused = |why: String| StoreError::Refused {
        path: dir.to_path_buf(),
        why,
    };
    if !check_path(dir)? {
        return Ok(());
    }
    let definition = shard::definition_path(dir);
    if let Ok(bytes) = std::fs::read(&definition) {
        let theirs: Option<SweepDefinition> = serde_json::from_slice(&bytes).ok();
        return match theirs {
            Some(d) if d.fingerprint == sweep.fingerprint() => Ok(()),
            Some(d) => Err(refused(format!(
                "holds the shards of another sweep ({}, fingerprint {}); give this sweep its own --out",
                d.source_name, d.fingerprint
            ))),
            None => Err(refused(format!(
                "{} is not a sweep definition; give this sweep its own --out",
                definition.display()
            ))),
        };
    }
    // Only what fairway itself puts there: the shard folder, the Slurm
    // driver's log folder (made before the first shard starts), and what
    // an interrupted write of the first shard's files left.
    let ours = [shard::SHARDS_DIR, cluster::LOG_DIR];
    let only_ours = std::fs::read_dir(dir)
        .map(|entries| {
            entries.flatten().all(|e| {
                let name = e.file_name();
                let is_dir = e.file_type().is_ok_and(|t| t.is_dir());
                (is_dir && ours.iter().any(|o| name == *o)) || is_staging_folder(dir, &name)
            })
        })
        .unwrap_or(false);
    if only_ours || force {
        Ok(())
    } else {
        Err(refused(
            "holds files that are not shards of this sweep; choose another --out, or pass --force \
             to add the shards beside them"
                .into(),
        ))
    }
}

/// Writes shard `spec` of `sweep` with its `records` into `dir`.
pub fn write_shard(
    dir: &Path,
    spec: &ShardSpec,
    sweep: &Sweep,
    records: &[RunRecord],
) -> Result<(), ShardWriteError> {
    let encode = |e: &dyn std::fmt::Display| ShardWriteError::Encode(e.to_string());
    let definition =
        serde_json::to_vec_pretty(&shard::definition(sweep)).map_err(|e| encode(&e))?;
    write_file(&shard::definition_path(dir), &definition)?;
    let bytes = csv_bytes(&header(sweep), records).map_err(|e| encode(&e))?;
    write_file(&spec.records_path(dir), &bytes)?;
    let intervals = intervals_csv_bytes(records).map_err(|e| encode(&e))?;
    write_file(&spec.intervals_path(dir), &intervals)?;
    let marker = DoneMarker {
        fingerprint: sweep.fingerprint(),
        shard: spec.index,
        shards: spec.count,
        records: records.len() as u64,
        records_sha256: shard::sha256_hex(&bytes),
        intervals_sha256: shard::sha256_hex(&intervals),
    };
    let marker = serde_json::to_vec_pretty(&marker).map_err(|e| encode(&e))?;
    write_file(&spec.marker_path(dir), &marker)?;
    Ok(())
}
