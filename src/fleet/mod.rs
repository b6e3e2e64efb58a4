//! Ships sampled from Fujii's size regressions (`docs/simulator.md` §1):
//! lengths, desired speeds, the other particulars, and the [`factory`] that
//! draws a whole [`ship::Ship`] with its blocking area and bow band.

pub mod factory;
pub mod length;
pub mod particulars;
pub mod residual;
pub mod ship;
pub mod speed;
