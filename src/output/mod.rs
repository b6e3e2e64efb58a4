//! Everything that writes to disk: the atomic [`store`], and the files of a
//! run's, a sweep's (and its shards') and an observation's output folder.

pub mod fit_files;
pub mod observe_files;
pub mod run_files;
pub mod shard_files;
pub mod store;
pub mod sweep_files;
