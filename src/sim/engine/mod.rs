//! The saturated-flow engine (`docs/simulator.md` §1–5), kinematic model.
//!
//! One [`Simulation`] owns the state of one run: ships sorted front to back,
//! the broad-phase grid, the queue, the entry planner and the measurements.
//! Each [`Simulation::step`] moves every ship front to back, removes ships
//! past the end, lets ships enter, audits the rules and measures. Three
//! `ChaCha8Rng` streams of the scenario seed keep arrivals, particulars and
//! behaviour independent.

pub mod audit;
pub mod demand;
mod earliest;
pub mod entry;
pub mod escape;
pub mod grid;
pub mod kinematic;
pub mod plane;
pub mod ship_list;
mod simulation;
pub mod steered;

pub use self::simulation::{Counters, Simulation, stream, streams};
