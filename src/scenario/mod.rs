//! Scenarios: what one simulation run is (`docs/simulator.md` §1–5).
//!
//! Two stages, as in the style guide. [`file`] is what serde reads from TOML,
//! with `deny_unknown_fields` and spans; [`resolve`] validates it into a
//! [`Scenario`], whose values are SI and checked, so the engine never fails
//! and never parses. [`overrides`] applies `--set dotted.key=value`;
//! [`spec`] holds the parts of a resolved scenario.
//!
//! A scenario is resolved once: it holds its reference ship and the theory
//! of its case, so running a valid scenario cannot fail.

pub mod error;
pub mod file;
pub mod load;
pub mod overrides;
pub mod resolve;
pub mod resolved;
pub mod side_files;
pub mod spec;

pub use error::ScenarioError;
pub use load::{
    DEFAULT_SCENARIO_SOURCE, DEFAULT_SCENARIO_TOML, LoadError, MAX_SCENARIO_BYTES, TooLong,
    check_work, load, load_text, read,
};
pub use resolved::{ReferenceShip, Scenario, SectionTheory, UP_SEED_OFFSET};
pub use side_files::SideFiles;
pub use spec::{
    Controller, Crossing, CrossingPriority, DemandModel, Direction, Directions, Dynamics,
    EntryBand, EntryPolicy, EntrySpec, FairwaySpec, FerrySchedule, FerrySide, FleetSpec,
    InitialState, MeasureSpec, OneWaySection, ParticularsMode, PathSpec, RateProfile, Schedule,
    ScheduledArrival, TimeSpec, TrafficSpec,
};
