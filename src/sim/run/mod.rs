//! One simulation run, start to finish, and its summary (`docs/simulator.md` §5):
//! every measured capacity is reported next to its theory.

mod alternation;
pub mod crossing;
mod driver;
mod finish;
mod summary;
mod two_way;
mod world;

pub use alternation::{OneWaySummary, Turn};
pub use driver::{DirectionOutput, RunOutput, run, run_until, run_with_replay};
pub use summary::{
    BendSteering, Bottleneck, DirectionSummary, GateSummary, RunSummary, TheoryAlongside,
    WindSummary,
};
