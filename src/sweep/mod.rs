//! Monte Carlo sweeps (`docs/simulator.md` §6): a grid of scenario variants ×
//! replicates, run in parallel, reduced to confidence intervals.
//!
//! - [`grid`] reads the `[sweep]` table, validates every grid point before
//!   anything runs, and derives each replicate's seed from the master seed
//!   and the replicate index only, so that grid points are paired.
//! - [`execute`] runs tasks on a rayon pool; results are collected in task
//!   order, so output does not depend on the thread count.
//! - [`record`] is a run's typed `runs.csv` record; [`summary`] reduces the
//!   records of each grid point, in replicate order, with [`stats`].
//! - [`shard`] splits the tasks by `task_id % N` for clusters, with
//!   done-markers, resume and a byte-identical merge.

pub mod cluster;
pub mod execute;
pub mod grid;
pub mod record;
pub mod shard;
pub mod stats;
pub mod summary;

pub use grid::{Sweep, SweepError, Task};
