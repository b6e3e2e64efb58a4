//! Validation and resolution: [`ScenarioFile`] → [`Scenario`]. Every check
//! names the file, line, column and key; nothing runs on error.

mod assemble;
mod checks;
mod crossing;
mod demand;
mod fairway;
mod fleet;
mod measure;

use assemble::Ctx;
pub use assemble::{DEFAULT_MERGE_LATERAL_SPEED_MPS, parse, parse_with};
pub use checks::STRAIGHT_ENTRANCE_IN_R;
pub use crossing::ferry_dimensions;
pub use fairway::{DEFAULT_LENGTH_IN_R, bottleneck_width_m, theory_width_m};
pub use measure::{DEFAULT_INTERVAL_S, DEFAULT_RELATIVE_SAMPLE_S, MAX_GATES, MAX_STEPS};

#[cfg(test)]
mod tests;
