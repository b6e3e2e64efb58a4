//! The capacity drop at a bottleneck (`docs/simulator.md` §5): the flow
//! that leaves a standing queue, beside the most the bottleneck carried.
//!
//! On roads, the flow out of a queue at a bottleneck is some 3–18 % below
//! the flow the bottleneck carried before the queue formed (the "capacity
//! drop", `docs/models.md` §4.3). Here both are counted at the line across
//! the bottleneck in the intervals of the time series: the most it carried
//! over [`MAX_FLOW_SPAN_S`] of whole intervals anywhere in the run, and the
//! mean over the window's intervals in which a queue stood upstream of it
//! (in the fairway or at the entrance).

use serde::Serialize;

use super::series::interval_of;
use crate::model::units::SECONDS_PER_HOUR;

/// A queue stands upstream of the bottleneck in an interval when at least
/// this many ships were queued there on average.
pub const STANDING_QUEUE_SHIPS: f64 = 1.0;

/// The span the most the bottleneck carried is counted over, s: 15
/// minutes of consecutive whole intervals (one interval when they are
/// longer), the span of a flow rate in highway capacity practice, over
/// which one ship more or less is some 2 % of a flow of 150 ships/h
/// (against 7 % over 5 minutes).
pub const MAX_FLOW_SPAN_S: f64 = 900.0;

/// The flows at a bottleneck's line.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Discharge {
    /// The most the line carried over [`MAX_FLOW_SPAN_S`] of consecutive
    /// whole intervals of the run, ships/h (`None`: the run is shorter).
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
/// // Five 300 s intervals: 10, 12, 11, 8 and 8 crossings; a queue stands
/// // in the last three, the window holds the last two. The most over
/// // 15 minutes (three intervals): 33 in 900 s = 132 ships/h; the
/// // discharge 16 in 600 s = 96 ships/h.
/// let mut times = Vec::new();
/// for (k, n) in [10, 12, 11, 8, 8].into_iter().enumerate() {
///     times.extend((0..n).map(|i| k as f64 * 300.0 + 1.0 + i as f64));
/// }
/// let queued = [0.2, 0.5, 3.0, 4.5, 6.0];
/// let d = discharge(&times, &queued, 300.0, 1500.0, (900.0, 1500.0));
/// assert_eq!(d.max_flow_ships_per_h, Some(132.0));
/// assert_eq!((d.discharge_ships_per_h, d.queue_intervals), (Some(96.0), 2));
/// assert!((d.capacity_drop.unwrap() - (1.0 - 96.0 / 132.0)).abs() < 1e-12);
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
    let whole = (0..intervals)
        .take_while(|&k| span_s(k).1 - span_s(k).0 >= interval_s - 1e-9)
        .count();
    let per_span = ((MAX_FLOW_SPAN_S / interval_s).ceil() as usize).max(1);
    let max_flow_ships_per_h = counts[..whole]
        .windows(per_span)
        .map(|w| w.iter().sum::<u64>() as f64 * SECONDS_PER_HOUR / (per_span as f64 * interval_s))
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
        // Two whole 300 s intervals and one cut at 800 s: less than the
        // three 15 minutes take, so no maximum; 0.9 ships queued is not a
        // standing queue.
        let d = discharge(&[10.0, 20.0], &[0.9, 0.9, 0.9], 300.0, 800.0, (0.0, 800.0));
        assert_eq!(d.max_flow_ships_per_h, None);
        assert_eq!((d.discharge_ships_per_h, d.queue_intervals), (None, 0));
        assert_eq!(d.capacity_drop, None);
    }

    #[test]
    fn the_maximum_spans_the_whole_run_and_the_discharge_only_the_window() {
        // 600 s intervals (15 minutes take two), window [600, 1800]: 5, 10,
        // 3 crossings; queues stand in all three. The most: 15 in 1 200 s
        // = 45 ships/h over the first two (the warm-up's counts too); the
        // discharge over the window's two: 13 in 1 200 s = 39 ships/h. A
        // crossing at exactly 600 s belongs to the interval it closes.
        let mut times: Vec<f64> = (1..=4).map(f64::from).collect();
        times.push(600.0);
        times.extend((0..10).map(|i| 601.0 + f64::from(i)));
        times.extend((0..3).map(|i| 1201.0 + f64::from(i)));
        let d = discharge(&times, &[2.0, 2.0, 2.0], 600.0, 1800.0, (600.0, 1800.0));
        assert_eq!(d.max_flow_ships_per_h, Some(45.0));
        assert_eq!(
            (d.discharge_ships_per_h, d.queue_intervals),
            (Some(39.0), 2)
        );
        assert!((d.capacity_drop.unwrap() - (1.0 - 39.0 / 45.0)).abs() < 1e-12);
        // Intervals of an hour: one is the span.
        let d = discharge(&times, &[2.0], 3600.0, 3600.0, (0.0, 3600.0));
        assert_eq!(d.max_flow_ships_per_h, Some(18.0));
    }
}
