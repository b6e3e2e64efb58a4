//! The files of a run's output folder (`docs/simulator.md` §5–6): `summary.json`,
//! `gates.csv`, `relative_positions.csv`, `manifest.json`, `snapshot.svg`.

use serde::Serialize;

use crate::columns::csv_bytes;
use crate::output::store::{NamedFile, OutputKind};
use crate::report::snapshot_svg::{render_snapshot, snapshot_window_m};
use crate::scenario::Scenario;
use crate::sim::run::RunOutput;

/// What produced a run: for `manifest.json`.
#[derive(Debug, Clone, Serialize)]
pub struct Manifest<'a> {
    /// The command that wrote the folder: `run` (see [`OutputKind`]).
    pub command: OutputKind,
    /// Crate version.
    pub crate_version: &'static str,
    /// Git revision of the build, if known.
    pub git_revision: Option<&'static str>,
    /// Where the scenario came from.
    pub source: &'a str,
    /// `--set` overrides, in order.
    pub overrides: &'a [String],
    /// The seed.
    pub seed: u64,
    /// The scenario as resolved.
    pub scenario: &'a Scenario,
}

impl<'a> Manifest<'a> {
    /// The manifest of a run of `scenario` from `source` with `overrides`.
    pub fn new(scenario: &'a Scenario, source: &'a str, overrides: &'a [String]) -> Self {
        let revision = env!("FAIRWAY_GIT_REVISION");
        Self {
            command: OutputKind::Run,
            crate_version: env!("CARGO_PKG_VERSION"),
            git_revision: (!revision.is_empty()).then_some(revision),
            source,
            overrides,
            seed: scenario.seed,
            scenario,
        }
    }
}

/// Every file of the output folder, in memory.
pub fn run_files(
    scenario: &Scenario,
    out: &RunOutput,
    manifest: &Manifest,
) -> Result<Vec<NamedFile>, Box<dyn std::error::Error + Send + Sync>> {
    let (x0_m, x1_m) = snapshot_window_m(scenario);
    Ok(vec![
        ("summary.json", serde_json::to_vec_pretty(&out.summary)?),
        ("gates.csv", csv_bytes(&out.crossings)?),
        (
            "relative_positions.csv",
            csv_bytes(&out.relative_positions)?,
        ),
        ("manifest.json", serde_json::to_vec_pretty(manifest)?),
        (
            "snapshot.svg",
            render_snapshot(scenario, &out.final_ships, x0_m, x1_m).into_bytes(),
        ),
    ])
}
