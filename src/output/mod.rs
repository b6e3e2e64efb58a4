//! Everything that writes to disk: the output rule and the atomic writes
//! ([`store`], through `staging` folders), the [`kind`]s of output folder,
//! and the files of a run's, a sweep's (and its shards'), an observation's
//! and a fit's output folder.

pub mod fit_files;
pub mod kind;
pub mod observe_files;
pub mod run_files;
pub mod shard_files;
mod staging;
pub mod store;
pub mod sweep_files;
