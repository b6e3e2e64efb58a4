//! Writing one shard of a sweep (`--shard I/N`): the sweep's definition,
//! the shard's records, then its done-marker, each atomically, so an
//! interrupted shard never looks complete ([`crate::sweep::shard`]).

use std::path::Path;

use super::store::{StoreError, write_file};
use crate::sweep::Sweep;
use crate::sweep::record::{RunRecord, csv_bytes, header};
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
    let marker = DoneMarker {
        fingerprint: sweep.fingerprint(),
        shard: spec.index,
        shards: spec.count,
        records: records.len() as u64,
    };
    let marker = serde_json::to_vec_pretty(&marker).map_err(|e| encode(&e))?;
    write_file(&spec.marker_path(dir), &marker)?;
    Ok(())
}
