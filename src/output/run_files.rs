//! The files of a run's output folder (`docs/simulator.md` §5–6): `summary.json`,
//! `gates.csv`, `ships.csv`, `timeseries.csv` (and its plot),
//! `timeseries_sections.csv` (and its maps, `sections.svg` and `.png`),
//! `meetings.csv` (every meeting and overtaking, and where they were,
//! `meetings.svg` and `.png`), `crossings.csv` (every ferry's crossing,
//! with crossings),
//! `relative_positions.csv`, `manifest.json`, `snapshot.svg`, and with
//! `--replay` (or a later `fairway replay`) `replay.html`.

use serde::Serialize;

use crate::columns::csv_bytes;
use crate::output::kind::OutputKind;
use crate::output::store::{NamedFile, with_manifest};
use crate::report::snapshot_svg::{render_snapshot, render_two_way_snapshot, snapshot_window_m};
use crate::scenario::Scenario;
use crate::sim::measure::ships::ShipRow;
use crate::sim::run::RunOutput;

/// Every file a run writes into its folder.
pub const FILES: &[&str] = &[
    "summary.json",
    "gates.csv",
    "ships.csv",
    "ship_gates.csv",
    "timeseries.csv",
    "timeseries_gates.csv",
    "timeseries_sections.csv",
    "meetings.csv",
    "meetings.svg",
    "meetings.png",
    "crossings.csv",
    "timeseries.svg",
    "timeseries.png",
    "sections.svg",
    "sections.png",
    "relative_positions.csv",
    "manifest.json",
    "snapshot.svg",
    REPLAY_PAGE,
];

/// The files a run wrote before its manifest listed them (the names a
/// manifest without a list owns).
pub const FILES_BEFORE_LISTS: &[&str] = &[
    "summary.json",
    "gates.csv",
    "ships.csv",
    "ship_gates.csv",
    "timeseries.csv",
    "timeseries_gates.csv",
    "timeseries.svg",
    "timeseries.png",
    "relative_positions.csv",
    "manifest.json",
    "snapshot.svg",
    REPLAY_PAGE,
];

/// The replay page in a run's folder.
pub const REPLAY_PAGE: &str = "replay.html";

/// Whether `bytes` are a replay page fairway wrote: an HTML document whose
/// title, within its first KiB, starts `fairway replay`.
pub fn is_replay_page(bytes: &[u8]) -> bool {
    let head = &bytes[..bytes.len().min(1024)];
    let title = b"<title>fairway replay";
    head.starts_with(b"<!DOCTYPE html>") && head.windows(title.len()).any(|w| w == title)
}

/// A row of a two-way run's `gates.csv`: a crossing with its direction
/// (`y_m` from that direction's starboard bank, ship ids per direction).
#[derive(Debug, Clone, Serialize, serde::Deserialize)]
pub struct DirectedCrossing {
    /// `"down"` or `"up"`.
    pub direction: String,
    /// Crossing time, s.
    pub t_s: f64,
    /// The ship, numbered within its direction.
    pub ship_id: u64,
    /// Lateral position from its direction's starboard bank, m.
    pub y_m: f64,
    /// Ship length, m.
    pub lpp_m: f64,
    /// Speed over the step, kn.
    pub speed_kn: f64,
}

/// `gates.csv`: the crossings of the first gate; on a two-way fairway with
/// their direction, in time order.
pub fn gates_csv(out: &RunOutput) -> Result<Vec<u8>, csv::Error> {
    if out.directions.is_empty() {
        return csv_bytes(&out.crossings);
    }
    let mut rows: Vec<DirectedCrossing> = out
        .directions
        .iter()
        .flat_map(|d| {
            d.crossings.iter().map(|c| DirectedCrossing {
                direction: d.direction.label().to_string(),
                t_s: c.t_s,
                ship_id: c.ship_id,
                y_m: c.y_m,
                lpp_m: c.lpp_m,
                speed_kn: c.speed_kn,
            })
        })
        .collect();
    rows.sort_by(|a, b| a.t_s.total_cmp(&b.t_s));
    csv_bytes(&rows)
}

/// `ships.csv`: every ship that entered, in order of entry, with its
/// direction (`"down"` on a one-way fairway; on a two-way one, down first,
/// ids per direction).
pub fn ships_csv(out: &RunOutput) -> Result<Vec<u8>, csv::Error> {
    let down = crate::scenario::Direction::Down;
    let rows: Vec<ShipRow> = if out.directions.is_empty() {
        out.ships
            .iter()
            .map(|r| ShipRow::new(down.label(), r))
            .collect()
    } else {
        out.directions
            .iter()
            .flat_map(|d| d.ships.iter().map(|r| ShipRow::new(d.direction.label(), r)))
            .collect()
    };
    csv_bytes(&rows)
}

/// What produced a run: for `manifest.json`.
/// [`with_manifest`] adds the list of the folder's files.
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

/// Every file of the output folder, in memory, with `replay`'s page if
/// one is given; the manifest lists them.
pub fn run_files(
    scenario: &Scenario,
    out: &RunOutput,
    manifest: &Manifest,
    replay: Option<String>,
) -> Result<Vec<NamedFile>, Box<dyn std::error::Error + Send + Sync>> {
    let (x0_m, x1_m) = snapshot_window_m(scenario);
    let spec = &scenario.measure;
    let (series_svg, series_png) = crate::report::traffic_plots::time_series(
        &out.timeseries,
        (spec.window_start_s / 3600.0, spec.window_end_s / 3600.0),
    )?;
    let (sections_svg, sections_png) = crate::report::traffic_plots::section_maps(
        &out.timeseries_sections,
        (spec.window_start_s / 3600.0, spec.window_end_s / 3600.0),
        out.summary.bottleneck.as_ref().map(|b| b.chainage_m),
    )?;
    let (meetings_svg, meetings_png) = crate::report::traffic_plots::encounter_map(
        &out.encounters,
        scenario.fairway.length_m,
        (spec.window_start_s, spec.window_end_s),
    )?;
    let mut files = vec![
        ("summary.json", serde_json::to_vec_pretty(&out.summary)?),
        ("gates.csv", gates_csv(out)?),
        ("ships.csv", ships_csv(out)?),
        ("ship_gates.csv", csv_bytes(&out.gate_crossings)?),
        ("timeseries.csv", csv_bytes(&out.timeseries)?),
        ("timeseries_gates.csv", csv_bytes(&out.timeseries_gates)?),
        (
            "timeseries_sections.csv",
            csv_bytes(&out.timeseries_sections)?,
        ),
        ("meetings.csv", csv_bytes(&out.encounters)?),
        ("meetings.svg", meetings_svg),
        ("meetings.png", meetings_png),
        ("timeseries.svg", series_svg),
        ("timeseries.png", series_png),
        ("sections.svg", sections_svg),
        ("sections.png", sections_png),
        (
            "relative_positions.csv",
            csv_bytes(&out.relative_positions)?,
        ),
        (
            "snapshot.svg",
            if out.directions.is_empty() {
                render_snapshot(scenario, &out.final_ships, &out.final_ferries, x0_m, x1_m)
            } else {
                render_two_way_snapshot(scenario, &out.directions, &out.final_ferries, x0_m, x1_m)
            }
            .into_bytes(),
        ),
    ];
    if !scenario.crossings.is_empty() {
        files.push(("crossings.csv", csv_bytes(&out.ferry_crossings)?));
    }
    if let Some(page) = replay {
        files.push((REPLAY_PAGE, page.into_bytes()));
    }
    Ok(with_manifest(files, manifest)?)
}
