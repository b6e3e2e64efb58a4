//! `summary.csv`: per grid point, the sample size, mean, SD and 95 % CI of
//! flow, packing and the ratios to theory, next to the theory itself. It is
//! computed from the typed records of `runs.csv`, in replicate order, so a
//! merged sweep gives the same bytes.

use super::record::{RunMetrics, RunRecord};
use super::stats::{Estimate, estimate};
use crate::columns::number_cell;

/// A value of every replicate of a grid point, by name.
type Field = (&'static str, fn(&RunMetrics) -> f64);

/// Metrics summarised with mean, SD and CI, in column order.
pub const METRICS: [Field; 11] = [
    ("flow_ships_per_h", |m| m.flow_ships_per_h),
    ("packing_rs", |m| m.packing_rs),
    ("packing_reference_rs", |m| m.packing_reference_rs),
    ("density_per_km2", |m| m.density_per_km2),
    ("space_mean_speed_kn", |m| m.space_mean_speed_kn),
    ("ratio_to_eq10", |m| m.ratio_to_eq10),
    ("ratio_to_strip", |m| m.ratio_to_strip),
    ("ratio_to_lanes", |m| m.ratio_to_lanes),
    ("wait_mean_s", |m| m.wait_mean_s),
    ("wait_p95_s", |m| m.wait_p95_s),
    ("queue_mean", |m| m.queue_mean),
];

/// Values that are the same for every replicate of a grid point, in column
/// order.
pub const CONSTANTS: [Field; 13] = [
    ("reference_lpp_m", |m| m.reference_lpp_m),
    ("width_m", |m| m.width_m),
    ("width_over_s", |m| m.width_over_s),
    ("eq10_ships_per_h", |m| m.eq10_ships_per_h),
    ("eq10_low_ships_per_h", |m| m.eq10_low_ships_per_h),
    ("eq10_high_ships_per_h", |m| m.eq10_high_ships_per_h),
    ("strip_ships_per_h", |m| m.strip_ships_per_h),
    ("strip_upper_bound_ships_per_h", |m| {
        m.strip_upper_bound_ships_per_h
    }),
    ("strip_packing_rs", |m| m.strip_packing_rs),
    ("lanes_ships_per_h", |m| m.lanes_ships_per_h),
    ("demand_ships_per_h", |m| m.demand_ships_per_h),
    ("utilisation", |m| m.utilisation),
    ("wait_theory_s", |m| m.wait_theory_s),
];

/// The summary of one grid point.
#[derive(Debug, Clone, PartialEq)]
pub struct GridSummary {
    /// The grid point.
    pub grid_point: u64,
    /// Its axis values, as in `runs.csv`.
    pub axis_values: Vec<String>,
    /// The first replicate's metrics: the source of the [`CONSTANTS`].
    pub first: RunMetrics,
    /// One estimate per entry of [`METRICS`], in order.
    pub estimates: [Estimate; 11],
    /// Replicates whose queue stayed non-empty through the window.
    pub saturated_runs: u64,
    /// Intrusions summed over the replicates.
    pub intrusions: u64,
    /// Hard stops summed over the replicates.
    pub hard_stops: u64,
    /// Replicates whose ships stalled in the window: their flows are not
    /// capacities.
    pub stalled_runs: u64,
}

impl GridSummary {
    /// Number of replicates.
    pub fn n(&self) -> u64 {
        self.estimates[0].n
    }

    /// The estimate of metric `name` (one of [`METRICS`]).
    pub fn estimate(&self, name: &str) -> Option<&Estimate> {
        METRICS
            .iter()
            .position(|(m, _)| *m == name)
            .map(|i| &self.estimates[i])
    }

    /// The value of constant `name` (one of [`CONSTANTS`]).
    pub fn constant(&self, name: &str) -> Option<f64> {
        CONSTANTS
            .iter()
            .find(|(c, _)| *c == name)
            .map(|(_, get)| get(&self.first))
    }
}

/// `e`, the estimate of a quantity that cannot be negative (every one of
/// [`METRICS`]), with its interval cut at 0: the true mean lies in the cut
/// interval whenever it lies in the whole one, so its coverage is kept.
fn non_negative(mut e: Estimate) -> Estimate {
    if e.ci95_low < 0.0 {
        e.ci95_low = 0.0;
    }
    e
}

/// One summary per grid point of `records` (sorted by task id, so each
/// grid point's replicates are adjacent and in replicate order).
pub fn summarize(records: &[RunRecord]) -> Vec<GridSummary> {
    records
        .chunk_by(|a, b| a.grid_point == b.grid_point)
        .map(|group| {
            let first = &group[0];
            GridSummary {
                grid_point: first.grid_point,
                axis_values: first.axis_values.clone(),
                first: first.metrics,
                estimates: METRICS.map(|(_, get)| {
                    let values: Vec<f64> = group.iter().map(|r| get(&r.metrics)).collect();
                    non_negative(estimate(&values))
                }),
                saturated_runs: group.iter().filter(|r| r.metrics.saturated).count() as u64,
                intrusions: group.iter().map(|r| r.metrics.intrusions).sum(),
                hard_stops: group.iter().map(|r| r.metrics.hard_stops).sum(),
                stalled_runs: group.iter().filter(|r| r.metrics.stalled).count() as u64,
            }
        })
        .collect()
}

/// `summary.csv` as bytes.
pub fn csv_bytes(axis_keys: &[String], rows: &[GridSummary]) -> Result<Vec<u8>, csv::Error> {
    let mut header: Vec<String> = vec!["grid_point".into()];
    header.extend(axis_keys.iter().cloned());
    header.push("n".into());
    header.extend(CONSTANTS.iter().map(|(c, _)| c.to_string()));
    for (m, _) in METRICS {
        for stat in ["mean", "sd", "ci95_low", "ci95_high"] {
            header.push(format!("{m}_{stat}"));
        }
    }
    header.push("saturated_runs".into());
    header.push("intrusions".into());
    header.push("hard_stops".into());
    header.push("stalled_runs".into());
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record(&header)?;
    for row in rows {
        let mut cells: Vec<String> = vec![row.grid_point.to_string()];
        cells.extend(row.axis_values.iter().cloned());
        cells.push(row.n().to_string());
        cells.extend(
            CONSTANTS
                .iter()
                .map(|(_, get)| number_cell(get(&row.first))),
        );
        for e in &row.estimates {
            cells.extend([e.mean, e.sd, e.ci95_low, e.ci95_high].map(number_cell));
        }
        cells.push(row.saturated_runs.to_string());
        cells.push(row.intrusions.to_string());
        cells.push(row.hard_stops.to_string());
        cells.push(row.stalled_runs.to_string());
        writer.write_record(&cells)?;
    }
    writer
        .into_inner()
        .map_err(|e| csv::Error::from(e.into_error()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(task_id: u64, grid_point: u64, flow_ships_per_h: f64) -> RunRecord {
        RunRecord {
            task_id,
            grid_point,
            axis_values: vec!["earliest".into()],
            metrics: RunMetrics {
                flow_ships_per_h,
                ..super::super::record::tests::metrics()
            },
            intervals: Vec::new(),
        }
    }

    #[test]
    fn intervals_are_cut_at_zero_and_missing_values_left_empty() {
        // Flows 0, 0, 10: mean 3.333, SD 5.774, half-width 4.303 · 5.774 / √3
        // = 14.34, so the interval [−11.01, 17.68] is cut to [0, 17.68].
        let rows = summarize(&[record(0, 0, 0.0), record(1, 0, 0.0), record(2, 0, 10.0)]);
        let flow = rows[0].estimate("flow_ships_per_h").unwrap();
        assert!((flow.mean - 10.0 / 3.0).abs() < 1e-12);
        assert_eq!(flow.ci95_low, 0.0);
        assert!((flow.ci95_high - 17.676).abs() < 1e-3, "{}", flow.ci95_high);
        // One replicate: no SD and no interval, written as empty cells.
        let one = summarize(&[record(0, 0, 148.5)]);
        let text = String::from_utf8(csv_bytes(&["entry.policy".into()], &one).unwrap()).unwrap();
        assert!(!text.contains("NaN") && !text.contains("inf"), "{text}");
        assert!(text.contains(",148.5,,,,"), "{text}");
    }
}
