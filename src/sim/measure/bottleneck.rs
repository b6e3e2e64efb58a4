//! The capacity drop at a bottleneck (`docs/simulator.md` §5): the flow
//! that leaves a standing queue, beside the most the bottleneck carried.
//!
//! On roads, the flow out of a queue at a bottleneck is some 3–18 % below
//! the flow the bottleneck carried before the queue formed (the "capacity
//! drop", `docs/models.md` §4.3). Here both are counted at the line across
//! the bottleneck in the intervals of the time series: the most in any
//! whole interval of the run, and the mean over the window's intervals in
//! which a queue stood upstream of it.

use serde::Serialize;

use super::series::interval_of;
use crate::model::units::SECONDS_PER_HOUR;

/// A queue stands upstream of the bottleneck in an interval when at least
/// this many ships were queued there on average.
pub const STANDING_QUEUE_SHIPS: f64 = 1.0;

/// The flows at a bottleneck's line.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Discharge {
    /// The most the line carried in one whole interval of the run, ships/h
    /// (`None`: the run is shorter than one interval).
    pub max_flow_ships_per_h: Option<f64>,
    /// The mean flow over the window's intervals in which a queue stood
    /// upstream, ships/h (`None`: none did).
    pub discharge_ships_per_h: Option<f64>,
    /// Those intervals.
    pub queue_intervals: u64,
    /// `1 − discharge / max flow` (`None` without either).
    pub capacity_drop: Option<f64>,
}

/// The flows at a line crossed at `crossings_s`, with `queued_upstream`
/// ships queued upstream of it on average in each interval of
/// `interval_s` (the last cut at `run_end_s`), over the window
/// `[start, end]`.
///
/// ```
/// use fairway::sim::measure::bottleneck::discharge;
/// // Three 600 s intervals: 20, 16 and 15 crossings; a queue stands in
/// // the second and third, the window holds the last two: the most is
/// // 20 in 600 s = 120 ships/h, the discharge 31 in 1 200 s = 93.
/// let mut times = Vec::new();
/// for (k, n) in [20, 16, 15].into_iter().enumerate() {
///     times.extend((0..n).map(|i| k as f64 * 600.0 + 1.0 + i as f64));
/// }
/// let d = discharge(&times, &[0.2, 3.0, 4.5], 600.0, 1800.0, (600.0, 1800.0));
/// assert_eq!(d.max_flow_ships_per_h, Some(120.0));
/// assert_eq!((d.discharge_ships_per_h, d.queue_intervals), (Some(93.0), 2));
/// assert!((d.capacity_drop.unwrap() - 0.225).abs() < 1e-12);
/// ```
pub fn discharge(
    crossings_s: &[f64],
    queued_upstream: &[f64],
    interval_s: f64,
    run_end_s: f64,
    (window_start_s, window_end_s): (f64, f64),
) -> Discharge {
    let intervals = queued_upstream.len();
    let mut counts = vec![0u64; intervals];
    for &t_s in crossings_s {
        if let Some(c) = counts.get_mut(interval_of(t_s, interval_s)) {
            *c += 1;
        }
    }
    let span_s = |k: usize| {
        let t_start_s = k as f64 * interval_s;
        (t_start_s, ((k + 1) as f64 * interval_s).min(run_end_s))
    };
    let max_flow_ships_per_h = (0..intervals)
        .filter(|&k| span_s(k).1 - span_s(k).0 >= interval_s - 1e-9)
        .map(|k| counts[k] as f64 * SECONDS_PER_HOUR / interval_s)
        .reduce(f64::max);
    let (mut crossed, mut queued_s, mut queue_intervals) = (0u64, 0.0, 0u64);
    for k in 0..intervals {
        let (t_start_s, t_end_s) = span_s(k);
        let in_window = t_start_s >= window_start_s - 1e-9 && t_end_s <= window_end_s + 1e-9;
        if in_window && queued_upstream[k] >= STANDING_QUEUE_SHIPS {
            crossed += counts[k];
            queued_s += t_end_s - t_start_s;
            queue_intervals += 1;
        }
    }
    let discharge_ships_per_h =
        (queue_intervals > 0).then(|| crossed as f64 * SECONDS_PER_HOUR / queued_s);
    Discharge {
        max_flow_ships_per_h,
        discharge_ships_per_h,
        queue_intervals,
        capacity_drop: max_flow_ships_per_h
            .zip(discharge_ships_per_h)
            .filter(|(max, _)| *max > 0.0)
            .map(|(max, q)| 1.0 - q / max),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_queue_gives_no_discharge_and_a_short_run_no_maximum() {
        // One interval cut at 200 s of 300: no whole interval, no maximum;
        // 0.9 ships queued is not a standing queue.
        let d = discharge(&[10.0, 20.0], &[0.9], 300.0, 200.0, (0.0, 200.0));
        assert_eq!(d.max_flow_ships_per_h, None);
        assert_eq!((d.discharge_ships_per_h, d.queue_intervals), (None, 0));
        assert_eq!(d.capacity_drop, None);
    }

    #[test]
    fn the_maximum_counts_the_warm_up_and_the_discharge_only_the_window() {
        // 300 s intervals, window [300, 900]: 5, 10, 3 crossings; queues
        // stand in all three. The most: 10 in 300 s = 120 ships/h; the
        // discharge over the window's two: 13 in 600 s = 78 ships/h. A
        // crossing at exactly 300 s belongs to the interval it closes.
        let mut times: Vec<f64> = (1..=4).map(f64::from).collect();
        times.push(300.0);
        times.extend((0..10).map(|i| 301.0 + f64::from(i)));
        times.extend((0..3).map(|i| 601.0 + f64::from(i)));
        let d = discharge(&times, &[2.0, 2.0, 2.0], 300.0, 900.0, (300.0, 900.0));
        assert_eq!(d.max_flow_ships_per_h, Some(120.0));
        assert_eq!(
            (d.discharge_ships_per_h, d.queue_intervals),
            (Some(78.0), 2)
        );
        assert!((d.capacity_drop.unwrap() - 0.35).abs() < 1e-12);
    }
}
