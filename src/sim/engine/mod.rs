//! The saturated-flow engine (`docs/simulator.md` §1–5): one
//! [`Simulation`] owns the state of one run (ships front to back, the
//! broad-phase grid, the queue, the entry planner and the measurements);
//! the ships move by the [`kinematic`] rule or the Nomoto dynamics
//! ([`steered`]), chosen in [`motion`].

pub mod audit;
pub mod demand;
mod earliest;
pub mod entry;
pub mod escape;
pub mod grid;
pub mod kinematic;
pub mod motion;
pub mod plane;
pub mod ship_list;
mod simulation;
pub mod steered;

pub use self::simulation::{Counters, Simulation, streams};
