//! Time series (`docs/simulator.md` §5): flow at the first gate, density
//! and space-mean speed in the region, and the entrance queue, in intervals
//! of `measure.interval_s` from the start of the run.

use serde::Serialize;

use super::region::RegionSums;
use super::ships::QueueSamples;
use crate::model::units::SECONDS_PER_HOUR;

/// What one interval of the run has gathered: a region sample and a queue
/// sample at every step end in it.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct IntervalSums {
    /// The region's sums.
    pub region: RegionSums,
    /// The queue's samples.
    pub queue: QueueSamples,
    /// Ships waiting at the last step end in the interval.
    pub queue_end: u64,
}

/// The interval holding the step that ends at `t1_s`: a step ending
/// exactly on a boundary belongs to the interval it closes.
///
/// ```
/// use fairway::sim::measure::series::interval_of;
/// assert_eq!(interval_of(1.0, 300.0), 0);
/// assert_eq!(interval_of(300.0, 300.0), 0);
/// assert_eq!(interval_of(301.0, 300.0), 1);
/// ```
pub fn interval_of(t1_s: f64, interval_s: f64) -> usize {
    ((t1_s / interval_s).ceil() as usize).saturating_sub(1)
}

/// One row of `timeseries.csv`.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct IntervalRow {
    /// `"down"` (a one-way fairway's one direction) or `"up"`.
    pub direction: String,
    /// Start of the interval, s.
    pub t_start_s: f64,
    /// End of the interval, s (the end of the run for the last one).
    pub t_end_s: f64,
    /// Whether the interval lies inside the measurement window.
    pub in_window: bool,
    /// Bows crossing the first gate in the interval.
    pub crossings: u64,
    /// Those crossings per hour of the interval.
    pub flow_ships_per_h: f64,
    /// Mean bow density in the region, per km².
    pub density_per_km2: f64,
    /// Space-mean speed in the region, kn (empty with no bow there).
    pub space_mean_speed_kn: Option<f64>,
    /// Mean ships waiting at the entrance over the step ends (empty under
    /// saturated demand, whose queue is never empty by definition).
    pub queue_mean: Option<f64>,
    /// Ships waiting at the interval's last step end.
    pub queue_end: Option<u64>,
    /// Mean number of ships queued in the fairway, below
    /// [`super::sections::QUEUED_SPEED_FRACTION`] of their desired speed
    /// (where the queue stands under saturated demand; where along the
    /// fairway is in `timeseries_sections.csv`).
    pub queued_in_fairway_mean: f64,
}

/// The rows of a run: `sums` per interval, the first gate's crossing
/// times `crossings_s`, the ships `queued_in_fairway` on average in each
/// interval, the region's `area_m2`, intervals of `interval_s` up to
/// `run_end_s`, the window `[start, end]`, and whether the entrance queue
/// means anything (`with_queue`: not under saturated demand).
#[allow(clippy::too_many_arguments)]
pub fn interval_rows(
    direction: &str,
    sums: &[IntervalSums],
    crossings_s: impl Iterator<Item = f64>,
    queued_in_fairway: &[f64],
    area_m2: f64,
    interval_s: f64,
    run_end_s: f64,
    (window_start_s, window_end_s): (f64, f64),
    with_queue: bool,
) -> Vec<IntervalRow> {
    let mut counts = vec![0u64; sums.len()];
    for t_s in crossings_s {
        if let Some(c) = counts.get_mut(interval_of(t_s, interval_s)) {
            *c += 1;
        }
    }
    sums.iter()
        .zip(counts)
        .enumerate()
        .map(|(k, (s, crossings))| {
            let t_start_s = k as f64 * interval_s;
            let t_end_s = ((k + 1) as f64 * interval_s).min(run_end_s);
            let region = s.region.stats(area_m2);
            IntervalRow {
                direction: direction.to_string(),
                t_start_s,
                t_end_s,
                in_window: t_start_s >= window_start_s - 1e-9 && t_end_s <= window_end_s + 1e-9,
                crossings,
                flow_ships_per_h: crossings as f64 * SECONDS_PER_HOUR / (t_end_s - t_start_s),
                density_per_km2: region.density_per_km2,
                space_mean_speed_kn: region
                    .space_mean_speed_kn
                    .is_finite()
                    .then_some(region.space_mean_speed_kn),
                queue_mean: with_queue.then(|| s.queue.mean()),
                queue_end: with_queue.then_some(s.queue_end),
                queued_in_fairway_mean: queued_in_fairway.get(k).copied().unwrap_or(0.0),
            }
        })
        .collect()
}

/// One row of `timeseries_gates.csv`: one gate's crossings in one
/// interval.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct GateIntervalRow {
    /// `"down"` or `"up"`, as in [`IntervalRow`].
    pub direction: String,
    /// The gate's position (chainage), m.
    pub gate_m: f64,
    /// Start of the interval, s.
    pub t_start_s: f64,
    /// End of the interval, s.
    pub t_end_s: f64,
    /// Bows crossing the gate in the interval.
    pub crossings: u64,
    /// Those crossings per hour of the interval.
    pub flow_ships_per_h: f64,
}

/// The rows of one gate at `gate_m` crossed at `times_s`, over `intervals`
/// intervals of `interval_s` up to `run_end_s`.
///
/// ```
/// use fairway::sim::measure::series::gate_interval_rows;
/// let rows = gate_interval_rows("down", 800.0, [10.0, 20.0, 150.0].into_iter(), 2, 100.0, 150.0);
/// assert_eq!((rows[0].crossings, rows[0].flow_ships_per_h), (2, 72.0));
/// assert_eq!((rows[1].crossings, rows[1].t_end_s, rows[1].flow_ships_per_h), (1, 150.0, 72.0));
/// ```
pub fn gate_interval_rows(
    direction: &str,
    gate_m: f64,
    times_s: impl Iterator<Item = f64>,
    intervals: usize,
    interval_s: f64,
    run_end_s: f64,
) -> Vec<GateIntervalRow> {
    let mut counts = vec![0u64; intervals];
    for t_s in times_s {
        if let Some(c) = counts.get_mut(interval_of(t_s, interval_s)) {
            *c += 1;
        }
    }
    counts
        .into_iter()
        .enumerate()
        .map(|(k, crossings)| {
            let t_start_s = k as f64 * interval_s;
            let t_end_s = ((k + 1) as f64 * interval_s).min(run_end_s);
            GateIntervalRow {
                direction: direction.to_string(),
                gate_m,
                t_start_s,
                t_end_s,
                crossings,
                flow_ships_per_h: crossings as f64 * SECONDS_PER_HOUR / (t_end_s - t_start_s),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_bin_crossings_by_interval_and_cut_the_last_at_the_end() {
        // Intervals of 100 s over a 250 s run: [0,100], (100,200], (200,250].
        let mut sums = vec![IntervalSums::default(); 3];
        sums[1].region = RegionSums {
            samples: 2,
            bows: 6.0,
            r_s_m2: 0.0,
            speed_mps: 12.0,
        };
        sums[2].queue = QueueSamples {
            steps: 2,
            sum: 3,
            max: 2,
        };
        sums[2].queue_end = 2;
        let crossings = [50.0, 100.0, 100.5, 199.0, 240.0];
        let rows = interval_rows(
            "down",
            &sums,
            crossings.into_iter(),
            &[0.0, 2.5],
            1e6,
            100.0,
            250.0,
            (100.0, 250.0),
            true,
        );
        assert_eq!(
            rows.iter().map(|r| r.crossings).collect::<Vec<_>>(),
            [2, 2, 1]
        );
        // 2 crossings in 100 s: 72 ships/h; 1 in the last 50 s: 72 too.
        assert_eq!(rows[0].flow_ships_per_h, 72.0);
        assert_eq!((rows[2].t_end_s, rows[2].flow_ships_per_h), (250.0, 72.0));
        // 3 bows on average in 1 km²; 2 m/s space-mean speed = 3.8877 kn.
        assert_eq!(rows[1].density_per_km2, 3.0);
        assert!((rows[1].space_mean_speed_kn.unwrap() - 3.887689).abs() < 1e-6);
        assert_eq!(rows[0].space_mean_speed_kn, None);
        assert_eq!(
            (rows[2].queue_mean, rows[2].queue_end),
            (Some(1.5), Some(2))
        );
        assert_eq!(
            rows.iter().map(|r| r.in_window).collect::<Vec<_>>(),
            [false, true, true]
        );
        // The queue in the fairway as given, 0 where none was gathered.
        assert_eq!(
            rows.iter()
                .map(|r| r.queued_in_fairway_mean)
                .collect::<Vec<_>>(),
            [0.0, 2.5, 0.0]
        );
    }
}
