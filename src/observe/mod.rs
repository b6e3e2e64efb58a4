//! Observation analysis (`docs/models.md` §1.5, §1.12): follower bows in
//! the leader's bow frame, from tracks or from a run, their density map, and
//! the blocking area estimated back from the line of maximum density.
//!
//! - [`tracks`] reads a track CSV and pairs each follower with its leader.
//! - [`estimate`] fits `r` and `s` with bootstrap confidence intervals.
//! - [`density`] bins the pairs into a map.
//! - [`analysis`] is one whole analysis, as `fairway observe` runs it.

pub mod ais;
pub mod analysis;
pub mod density;
pub mod estimate;
pub mod fit;
pub mod hole;
mod pairs;
pub mod resample;
pub mod source;
pub mod synthetic;
pub mod tracks;

pub use pairs::{Class, Effort, ObserveError, Pair, effort, filter};
