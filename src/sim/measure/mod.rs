//! Measurement (`docs/simulator.md` §5), as traffic engineering does it: a gate
//! line for flow and headways, a region for density and space-mean speed,
//! the saturation flag, relative positions of followers, stalls, the
//! time series per section and the flows at a bottleneck.

pub mod bottleneck;
pub mod encounters;
pub mod gate;
pub mod region;
pub mod relative;
pub mod sections;
pub mod series;
pub mod ships;
pub mod stalls;
