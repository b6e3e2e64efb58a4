//! The files of a sweep's output folder: `runs.csv`, `summary.csv`,
//! `intervals.csv`, the plots and `manifest.json`, from the records of
//! every task.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::Path;

use serde::Serialize;

use crate::output::kind::OutputKind;
use crate::output::store::{NamedFile, with_manifest};
use crate::report::plots::{
    Point, Series, capacity_vs_bend_radius, capacity_vs_width, packing_vs_width,
};
use crate::report::traffic_plots::{StatePoint, fundamental_diagram, waits_vs_utilisation};
use crate::sweep::Sweep;
use crate::sweep::grid::{Axis, replicate_seed};
use crate::sweep::record::{self, RunRecord, header};
use crate::sweep::shard;
use crate::sweep::summary::{self, GridSummary, summarize};

/// Axis keys that are the x of the plots rather than a series.
pub const WIDTH_KEYS: [&str; 2] = ["fairway.width_m", "fairway.width_over_s"];

/// Every file a sweep (or a merge of its shards) writes into its folder.
pub const FILES: &[&str] = &[
    "runs.csv",
    "summary.csv",
    "intervals.csv",
    "manifest.json",
    "capacity_vs_width.svg",
    "capacity_vs_width.png",
    "packing_vs_width.svg",
    "packing_vs_width.png",
    "capacity_vs_bend_radius.svg",
    "capacity_vs_bend_radius.png",
    "waits_vs_utilisation.svg",
    "waits_vs_utilisation.png",
    "fundamental_diagram.svg",
    "fundamental_diagram.png",
];

/// The number of shards in `dir` when it is the folder of a cluster sweep
/// (it holds `sweep.json` and `shards/`): the distinct `shard-I-of-N` of
/// the files in `shards/`, complete or not.
pub fn cluster_shards(dir: &Path) -> Option<usize> {
    let shards = dir.join(shard::SHARDS_DIR);
    let is_cluster = fs::symlink_metadata(&shards).is_ok_and(|m| m.is_dir())
        && fs::symlink_metadata(shard::definition_path(dir)).is_ok_and(|m| m.is_file());
    if !is_cluster {
        return None;
    }
    let stems: BTreeSet<String> = fs::read_dir(&shards)
        .ok()?
        .flatten()
        .filter_map(|entry| {
            let name = entry.file_name().into_string().ok()?;
            let stem = name.split('.').next()?;
            (stem.starts_with("shard-") && stem.contains("-of-")).then(|| stem.to_string())
        })
        .collect();
    Some(stems.len())
}

/// `manifest.json` of a sweep.
/// [`with_manifest`] adds the list of the folder's files.
#[derive(Debug, Clone, Serialize)]
pub struct SweepManifest<'a> {
    /// The command that wrote the folder: `sweep` (see [`OutputKind`]).
    pub command: OutputKind,
    /// Crate version.
    pub crate_version: &'static str,
    /// Git revision of the build, if known.
    pub git_revision: Option<&'static str>,
    /// Where the scenario came from.
    pub source: &'a str,
    /// Fingerprint of the sweep definition.
    pub fingerprint: String,
    /// Master seed.
    pub master_seed: u64,
    /// Seed of each replicate, in order.
    pub replicate_seeds: Vec<u64>,
    /// Replicates per grid point.
    pub replicates: u32,
    /// Axes, in order.
    pub axes: &'a [Axis],
    /// Number of tasks.
    pub tasks: u64,
    /// Shards merged (1 for an unsharded run).
    pub shards: u64,
    /// The base scenario as resolved.
    pub scenario: &'a crate::scenario::Scenario,
}

/// The files, and the summary they hold.
type FilesResult =
    Result<(Vec<NamedFile>, Vec<GridSummary>), Box<dyn std::error::Error + Send + Sync>>;

fn series(rows: &[GridSummary], axes: &[Axis], x_constant: &str, y_metric: &str) -> Vec<Series> {
    // Colour by the first axis that is not a width, line style by the rest.
    let colour_key = axes
        .iter()
        .map(|a| a.key.as_str())
        .find(|k| !WIDTH_KEYS.contains(k))
        .unwrap_or("");
    let is_colour = |key: &str| key == colour_key;
    let label_of = |row: &GridSummary, keep: &dyn Fn(&str) -> bool| -> String {
        axes.iter()
            .zip(&row.axis_values)
            .filter(|(a, _)| !WIDTH_KEYS.contains(&a.key.as_str()) && keep(&a.key))
            .map(|(a, value)| format!("{} = {value}", a.key.rsplit('.').next().unwrap_or(&a.key)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut groups: BTreeMap<String, Series> = BTreeMap::new();
    let mut order: Vec<String> = Vec::new();
    let mut lengths: Vec<String> = Vec::new();
    let mut others: Vec<String> = Vec::new();
    for row in rows {
        let label = label_of(row, &|_| true);
        let label = if label.is_empty() {
            "simulated".to_string()
        } else {
            label
        };
        let colour_value = label_of(row, &|k| is_colour(k));
        let other_key = label_of(row, &|k| !is_colour(k));
        let colour = index_of(&mut lengths, colour_value);
        let style = index_of(&mut others, other_key);
        if !groups.contains_key(&label) {
            order.push(label.clone());
        }
        let entry = groups.entry(label.clone()).or_insert_with(|| Series {
            label,
            lpp_m: row.first.reference_lpp_m,
            colour,
            style,
            points: Vec::new(),
        });
        let y = row.estimate(y_metric).expect("a summarised metric");
        let x = row.constant(x_constant).expect("a summary constant");
        let point: Point = (x, y.mean, y.ci95_low, y.ci95_high);
        entry.points.push(point);
    }
    order
        .into_iter()
        .map(|k| {
            let mut s = groups.remove(&k).expect("grouped");
            s.points.sort_by(|a, b| a.0.total_cmp(&b.0));
            s
        })
        .collect()
}

/// The strip packing's `(R/r, ships/h)` points of a bend study.
type StripLine = Vec<(f64, f64)>;

/// For a sweep over `fairway.bend_radius_m`: one curve of flow against
/// `R/r` per combination of the other axes, and the strip packing of the
/// first, point by point; `None` for any other sweep.
fn bend_series(rows: &[GridSummary], axes: &[Axis]) -> Option<(Vec<Series>, StripLine)> {
    let k = axes.iter().position(|a| a.key == "fairway.bend_radius_m")?;
    let mut series: Vec<Series> = Vec::new();
    let mut strip: Vec<(f64, f64)> = Vec::new();
    for row in rows {
        let radius_m: f64 = row.axis_values[k].parse().ok()?;
        let x = radius_m / row.first.r_m;
        let label = axes
            .iter()
            .zip(&row.axis_values)
            .filter(|(a, _)| a.key != "fairway.bend_radius_m")
            .map(|(a, v)| format!("{} = {v}", a.key.rsplit('.').next().unwrap_or(&a.key)))
            .collect::<Vec<_>>()
            .join(", ");
        let label = if label.is_empty() {
            "simulated".to_string()
        } else {
            label
        };
        let flow = row.estimate("flow_ships_per_h")?;
        let point: Point = (x, flow.mean, flow.ci95_low, flow.ci95_high);
        if series.first().is_none_or(|s| s.label == label) {
            strip.push((x, row.constant("strip_ships_per_h")?));
        }
        match series.iter_mut().find(|s| s.label == label) {
            Some(s) => s.points.push(point),
            None => series.push(Series {
                lpp_m: row.first.reference_lpp_m,
                colour: series.len(),
                style: 0,
                points: vec![point],
                label,
            }),
        }
    }
    for s in &mut series {
        s.points.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    strip.sort_by(|a, b| a.0.total_cmp(&b.0));
    Some((series, strip))
}

/// The mean and 95 % waits against utilisation, one pair of series per
/// combination of the axes other than the demand, and the M/D/k curve of
/// the first combination.
fn wait_series(rows: &[GridSummary], axes: &[Axis]) -> (Vec<Series>, Vec<(f64, f64)>) {
    const DEMAND_KEY: &str = "demand.ships_per_h";
    let mut series: Vec<Series> = Vec::new();
    let mut theory: Vec<(f64, f64)> = Vec::new();
    for row in rows.iter().filter(|r| r.first.utilisation.is_finite()) {
        let others = axes
            .iter()
            .zip(&row.axis_values)
            .filter(|(a, _)| a.key != DEMAND_KEY)
            .map(|(a, v)| format!("{} = {v}", a.key.rsplit('.').next().unwrap_or(&a.key)))
            .collect::<Vec<_>>()
            .join(", ");
        let x = row.first.utilisation;
        let first_combination = series.is_empty() || series[0].label.ends_with(&others);
        for (stat, style) in [("wait_mean_s", 0), ("wait_p95_s", 1)] {
            let label = match (stat, others.is_empty()) {
                ("wait_mean_s", true) => "mean wait".to_string(),
                (_, true) => "95 % wait".to_string(),
                ("wait_mean_s", false) => format!("mean wait, {others}"),
                _ => format!("95 % wait, {others}"),
            };
            let e = row.estimate(stat).expect("a summarised metric");
            let point: Point = (x, e.mean, e.ci95_low, e.ci95_high);
            match series.iter_mut().find(|s| s.label == label) {
                Some(s) => s.points.push(point),
                None => {
                    let colour = series.len() / 2;
                    series.push(Series {
                        label,
                        lpp_m: row.first.reference_lpp_m,
                        colour,
                        style,
                        points: vec![point],
                    });
                }
            }
        }
        if first_combination && theory.is_empty() {
            // The M/D/k curve of these lanes, finely, up to ρ = 0.98.
            let m = &row.first;
            theory = (1..=98)
                .map(|i| {
                    let rho = f64::from(i) / 100.0;
                    let q = crate::sim::measure::ships::QueueTheory::new(
                        rho * m.lanes_ships_per_h,
                        m.lanes,
                        m.lanes_ships_per_h,
                    );
                    (q.utilisation, q.wait_mean_s)
                })
                .collect();
        }
    }
    for s in &mut series {
        s.points.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    theory.sort_by(|a, b| a.0.total_cmp(&b.0));
    (series, theory)
}

/// The position of `key` in `seen`, adding it if new.
fn index_of(seen: &mut Vec<String>, key: String) -> usize {
    seen.iter().position(|k| *k == key).unwrap_or_else(|| {
        seen.push(key);
        seen.len() - 1
    })
}

/// Every output file of a sweep, from its records in task order, and the
/// summary they reduce to.
pub fn sweep_files(sweep: &Sweep, records: &[RunRecord], shards: u64) -> FilesResult {
    let axis_keys: Vec<String> = sweep.axes.iter().map(|a| a.key.clone()).collect();
    let summary = summarize(records);
    let manifest = SweepManifest {
        command: OutputKind::Sweep,
        crate_version: env!("CARGO_PKG_VERSION"),
        git_revision: Some(env!("FAIRWAY_GIT_REVISION")).filter(|r| !r.is_empty()),
        source: &sweep.source_name,
        fingerprint: sweep.fingerprint(),
        master_seed: sweep.master_seed,
        replicate_seeds: (0..sweep.replicates)
            .map(|k| replicate_seed(sweep.master_seed, k))
            .collect(),
        replicates: sweep.replicates,
        axes: &sweep.axes,
        tasks: records.len() as u64,
        shards,
        scenario: &sweep.base,
    };
    let capacity = series(&summary, &sweep.axes, "width_m", "flow_ships_per_h");
    let packing = series(&summary, &sweep.axes, "width_over_s", "packing_rs");
    let (capacity_svg, capacity_png) = capacity_vs_width(&sweep.base, &capacity)?;
    let mixed_lengths = summary.iter().any(|row| {
        let own = row.estimate("packing_rs").map(|e| e.mean);
        let reference = row.estimate("packing_reference_rs").map(|e| e.mean);
        matches!((own, reference), (Some(a), Some(b)) if (a - b).abs() > 1e-9 * a.abs().max(1.0))
    });
    let (packing_svg, packing_png) = packing_vs_width(&packing, mixed_lengths)?;
    let mut files = vec![
        ("runs.csv", record::csv_bytes(&header(sweep), records)?),
        ("summary.csv", summary::csv_bytes(&axis_keys, &summary)?),
        ("intervals.csv", record::intervals_csv_bytes(records)?),
        ("capacity_vs_width.svg", capacity_svg),
        ("capacity_vs_width.png", capacity_png),
        ("packing_vs_width.svg", packing_svg),
        ("packing_vs_width.png", packing_png),
    ];
    if let Some((bend_series, strip)) = bend_series(&summary, &sweep.axes) {
        let (svg, png) = capacity_vs_bend_radius(&bend_series, &strip)?;
        files.push(("capacity_vs_bend_radius.svg", svg));
        files.push(("capacity_vs_bend_radius.png", png));
    }
    // Under Poisson demand at a constant rate: the level of service and the
    // fundamental diagram.
    if summary.iter().any(|r| r.first.utilisation.is_finite()) {
        let (waits, theory) = wait_series(&summary, &sweep.axes);
        let (svg, png) = waits_vs_utilisation(&waits, &theory)?;
        files.push(("waits_vs_utilisation.svg", svg));
        files.push(("waits_vs_utilisation.png", png));
        let points: Vec<StatePoint> = records
            .iter()
            .flat_map(|r| &r.intervals)
            .map(|p| (p.density_per_km2, p.flow_ships_per_h, p.space_mean_speed_kn))
            .collect();
        let (svg, png) = fundamental_diagram(&points)?;
        files.push(("fundamental_diagram.svg", svg));
        files.push(("fundamental_diagram.png", png));
    }
    Ok((with_manifest(files, &manifest)?, summary))
}
