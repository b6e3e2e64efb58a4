//! Per-ship records (`docs/simulator.md` §5, "Level of service"): when each
//! ship arrived at the entrance, entered, crossed the gate and left, and the
//! waits and queue they add up to.

use serde::Serialize;

use crate::model::stats::mean;

/// One ship that entered through the entrance (ships of a warm start are
/// not recorded: they never arrived). Times in s; NaN where not (yet) known.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ShipRecord {
    /// The ship's id.
    pub id: u64,
    /// Length between perpendiculars, m.
    pub lpp_m: f64,
    /// Desired speed, kn.
    pub speed_kn: f64,
    /// When it joined the entrance queue (NaN under saturated demand, where
    /// the queue is never empty and an arrival time means nothing).
    pub arrival_s: f64,
    /// When its bow crossed the entrance line.
    pub entered_s: f64,
    /// When its bow crossed the gate.
    pub gate_s: f64,
    /// When its bow crossed the far end of the fairway.
    pub exit_s: f64,
}

impl ShipRecord {
    /// Time in the queue, `entered − arrival`.
    pub fn wait_s(&self) -> f64 {
        self.entered_s - self.arrival_s
    }

    /// Time in the fairway, `exit − entered`.
    pub fn transit_s(&self) -> f64 {
        self.exit_s - self.entered_s
    }
}

/// A row of `ships.csv`: a record with its wait and transit, empty where
/// unknown.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct ShipRow {
    /// `"down"` (a one-way fairway's one direction) or `"up"`.
    pub direction: String,
    /// The ship's id (per direction on a two-way fairway).
    pub id: u64,
    /// Length between perpendiculars, m.
    pub lpp_m: f64,
    /// Desired speed, kn.
    pub speed_kn: f64,
    /// Arrival at the entrance queue, s.
    pub arrival_s: Option<f64>,
    /// Entry, s.
    pub entered_s: f64,
    /// Time in the queue, s.
    pub wait_s: Option<f64>,
    /// Gate crossing, s.
    pub gate_s: Option<f64>,
    /// Exit at the far end, s.
    pub exit_s: Option<f64>,
    /// Time in the fairway, s.
    pub transit_s: Option<f64>,
}

fn known(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

impl ShipRow {
    /// The row of record `r`, a ship of `direction`.
    pub fn new(direction: &str, r: &ShipRecord) -> Self {
        ShipRow {
            direction: direction.to_string(),
            id: r.id,
            lpp_m: r.lpp_m,
            speed_kn: r.speed_kn,
            arrival_s: known(r.arrival_s),
            entered_s: r.entered_s,
            wait_s: known(r.wait_s()),
            gate_s: known(r.gate_s),
            exit_s: known(r.exit_s),
            transit_s: known(r.transit_s()),
        }
    }
}

/// The records of a run, in order of entry (which is the order of ids: the
/// queue is first in, first out and numbers ships as they arrive).
#[derive(Debug, Clone, Default)]
pub struct Records {
    rows: Vec<ShipRecord>,
    crossings: Vec<ShipCrossing>,
}

/// One ship crossing one gate, as the engine records it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShipCrossing {
    /// The ship's id.
    pub id: u64,
    /// The gate's position (chainage), m.
    pub gate_m: f64,
    /// When its bow crossed, s.
    pub t_s: f64,
}

/// A row of `ship_gates.csv`: one ship crossing one gate (every gate, the
/// first included; warm-start ships too).
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct GateCrossing {
    /// `"down"` (a one-way fairway's one direction) or `"up"`.
    pub direction: String,
    /// The ship's id (per direction on a two-way fairway).
    pub id: u64,
    /// The gate's position (chainage in the direction's own frame), m.
    pub gate_m: f64,
    /// When its bow crossed, s (interpolated within the step).
    pub t_s: f64,
}

impl Records {
    /// Records a ship's entry.
    pub fn enter(&mut self, record: ShipRecord) {
        debug_assert!(self.rows.last().is_none_or(|r| r.id < record.id));
        self.rows.push(record);
    }

    fn find_mut(&mut self, id: u64) -> Option<&mut ShipRecord> {
        let at = self.rows.binary_search_by_key(&id, |r| r.id).ok()?;
        Some(&mut self.rows[at])
    }

    /// Ship `id` crossed the gate at `t_s` (ignored for a ship not recorded).
    pub fn gate(&mut self, id: u64, t_s: f64) {
        if let Some(r) = self.find_mut(id) {
            r.gate_s = t_s;
        }
    }

    /// Ship `id` left at `t_s`.
    pub fn exit(&mut self, id: u64, t_s: f64) {
        if let Some(r) = self.find_mut(id) {
            r.exit_s = t_s;
        }
    }

    /// Every record, in order of entry.
    pub fn rows(&self) -> &[ShipRecord] {
        &self.rows
    }

    /// Ship `id` crossed the gate at `gate_m` at `t_s`.
    pub fn crossing(&mut self, id: u64, gate_m: f64, t_s: f64) {
        self.crossings.push(ShipCrossing { id, gate_m, t_s });
    }

    /// Every gate crossing, in the order ships moved (time order across
    /// steps; within a step, front to back).
    pub fn crossings(&self) -> &[ShipCrossing] {
        &self.crossings
    }
}

/// The queue at the entrance, sampled at the end of every step in the
/// window.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct QueueSamples {
    /// Steps sampled.
    pub steps: u64,
    /// Sum of the ships waiting over those steps.
    pub sum: u64,
    /// Most ships waiting at a step end.
    pub max: u64,
}

impl QueueSamples {
    /// Adds a step end with `waiting` ships in the queue.
    pub fn sample(&mut self, waiting: usize) {
        self.steps += 1;
        self.sum += waiting as u64;
        self.max = self.max.max(waiting as u64);
    }

    /// Mean ships waiting (NaN with no sample).
    pub fn mean(&self) -> f64 {
        self.sum as f64 / self.steps as f64
    }
}

/// The value below which a share `q` of `sorted` lies, by nearest rank:
/// the `⌈q n⌉`-th smallest (NaN when empty).
///
/// ```
/// use fairway::sim::measure::ships::nearest_rank;
/// let v = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0];
/// assert_eq!(nearest_rank(&v, 0.5), 5.0);   // ⌈5⌉ = 5th
/// assert_eq!(nearest_rank(&v, 0.95), 10.0); // ⌈9.5⌉ = 10th
/// assert_eq!(nearest_rank(&v, 0.0), 1.0);
/// assert!(nearest_rank(&[], 0.5).is_nan());
/// ```
pub fn nearest_rank(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    sorted[((q * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len()) - 1]
}

/// The M/D/k queue of `docs/models.md` §4.1 for a run's demand and lanes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct QueueTheory {
    /// Servers: the lanes of the reference case (§1.10).
    pub lanes: u32,
    /// Service time of a lane, `r / V` of the reference ship, s.
    pub service_s: f64,
    /// Poisson arrival rate, ships/h.
    pub demand_ships_per_h: f64,
    /// Utilisation `ρ = λ D / k`.
    pub utilisation: f64,
    /// Mean wait, eq. Q3 (exact M/D/1, eq. Q4, for one lane), s; infinite
    /// (null) for `ρ ≥ 1`.
    pub wait_mean_s: f64,
}

impl QueueTheory {
    /// For Poisson demand of `demand_ships_per_h` served by `lanes` lanes
    /// that carry `lanes_ships_per_h` together.
    ///
    /// ```
    /// use fairway::sim::measure::ships::QueueTheory;
    /// // One lane of 60 ships/h (D = 60 s) at 45 ships/h: ρ = 0.75,
    /// // W = 0.75 × 60 / (2 × 0.25) = 90 s.
    /// let q = QueueTheory::new(45.0, 1, 60.0);
    /// assert!((q.service_s - 60.0).abs() < 1e-12 && (q.utilisation - 0.75).abs() < 1e-12);
    /// assert!((q.wait_mean_s - 90.0).abs() < 1e-9);
    /// ```
    pub fn new(demand_ships_per_h: f64, lanes: u32, lanes_ships_per_h: f64) -> Self {
        use crate::model::units::SECONDS_PER_HOUR;
        let service_s = SECONDS_PER_HOUR * f64::from(lanes) / lanes_ships_per_h;
        let arrivals_per_s = demand_ships_per_h / SECONDS_PER_HOUR;
        QueueTheory {
            lanes,
            service_s,
            demand_ships_per_h,
            utilisation: arrivals_per_s * service_s / f64::from(lanes),
            wait_mean_s: crate::model::traffic::queue::mdk_wait_s(lanes, arrivals_per_s, service_s),
        }
    }
}

/// Waits at the entrance and the queue under random demand, over the ships
/// that arrived in the measurement window, with the queueing theory beside
/// them (`docs/simulator.md` §5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LevelOfService {
    /// Ships that arrived in the window.
    pub arrivals: u64,
    /// Of those, the ships that had entered by the end of the run: the
    /// waits are theirs.
    pub entered: u64,
    /// Of those, the ships still waiting at the end (their waits are left
    /// out, so a growing queue makes the waits below too low).
    pub still_queued: u64,
    /// Mean wait, s (null when none entered).
    pub wait_mean_s: f64,
    /// Median wait (nearest rank), s.
    pub wait_p50_s: f64,
    /// 95th percentile of the waits (nearest rank), s.
    pub wait_p95_s: f64,
    /// Longest wait, s.
    pub wait_max_s: f64,
    /// Mean ships waiting at the step ends of the window.
    pub queue_mean: f64,
    /// Most ships waiting at a step end of the window.
    pub queue_max: u64,
    /// Mean delay in the fairway against a free transit at the desired
    /// speed (`transit − length / V0`) of the ships that entered in the
    /// window and left, s.
    pub delay_mean_s: f64,
    /// Ships in that mean.
    pub delayed: u64,
    /// The M/D/k queue of the demand and the reference case's lanes (none
    /// when the rate varies: the queue is then not stationary).
    pub theory: Option<QueueTheory>,
}

impl LevelOfService {
    /// From a run's `records`, the arrival times of the ships still
    /// `queued`, its `queue` samples and its window `[start, end)`; `length_m`
    /// for the free transit.
    pub fn measure(
        records: &[ShipRecord],
        queued: impl Iterator<Item = f64>,
        queue: &QueueSamples,
        (start_s, end_s): (f64, f64),
        length_m: f64,
        theory: Option<QueueTheory>,
    ) -> Self {
        let in_window = |t: f64| t >= start_s && t < end_s;
        let mut waits: Vec<f64> = records
            .iter()
            .filter(|r| in_window(r.arrival_s))
            .map(ShipRecord::wait_s)
            .collect();
        waits.sort_by(f64::total_cmp);
        let delays: Vec<f64> = records
            .iter()
            .filter(|r| in_window(r.entered_s) && r.exit_s.is_finite())
            .map(|r| r.transit_s() - length_m / crate::model::units::kn_to_mps(r.speed_kn))
            .collect();
        let still_queued = queued.filter(|&t| in_window(t)).count() as u64;
        LevelOfService {
            arrivals: waits.len() as u64 + still_queued,
            entered: waits.len() as u64,
            still_queued,
            wait_mean_s: mean(&waits),
            wait_p50_s: nearest_rank(&waits, 0.5),
            wait_p95_s: nearest_rank(&waits, 0.95),
            wait_max_s: waits.last().copied().unwrap_or(f64::NAN),
            queue_mean: queue.mean(),
            queue_max: queue.max,
            delay_mean_s: mean(&delays),
            delayed: delays.len() as u64,
            theory,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(id: u64) -> ShipRecord {
        ShipRecord {
            id,
            lpp_m: 25.0,
            speed_kn: 8.0,
            arrival_s: 10.0 * id as f64,
            entered_s: 10.0 * id as f64 + 3.0,
            gate_s: f64::NAN,
            exit_s: f64::NAN,
        }
    }

    #[test]
    fn gates_and_exits_find_their_ship_and_rows_show_what_is_known() {
        let mut r = Records::default();
        for id in [4, 5, 9] {
            r.enter(record(id));
        }
        r.gate(5, 100.0);
        r.exit(5, 400.0);
        r.gate(7, 1.0); // never entered (a warm start): ignored
        let row = ShipRow::new("down", &r.rows()[1]);
        assert_eq!((row.wait_s, row.gate_s), (Some(3.0), Some(100.0)));
        assert_eq!((row.exit_s, row.transit_s), (Some(400.0), Some(347.0)));
        let row = ShipRow::new("down", &r.rows()[2]);
        assert_eq!((row.gate_s, row.exit_s, row.transit_s), (None, None, None));
        let saturated = ShipRecord {
            arrival_s: f64::NAN,
            ..record(1)
        };
        assert_eq!(ShipRow::new("down", &saturated).wait_s, None);
    }

    #[test]
    fn waits_count_the_ships_that_arrived_in_the_window_only() {
        // Window [100, 200): ships 10..=19 arrived at 100..190 (waits 3 s),
        // ship 25 at 250 (after), ship 5 at 50 (before); two more arrived at
        // 150 and 199 and still wait. Ship 12 left after 500 s in a 1 km
        // fairway at 8 kn (4.1156 m/s, free transit 242.98 s).
        let mut rows: Vec<ShipRecord> = (10..20).map(record).collect();
        rows.insert(0, record(5));
        rows.push(record(25));
        rows[3].exit_s = rows[3].entered_s + 500.0;
        let theory = Some(QueueTheory::new(30.0, 1, 60.0));
        let q = QueueSamples {
            steps: 4,
            sum: 6,
            max: 3,
        };
        let los = LevelOfService::measure(
            &rows,
            [150.0, 199.0, 200.0].into_iter(),
            &q,
            (100.0, 200.0),
            1000.0,
            theory,
        );
        assert_eq!((los.arrivals, los.entered, los.still_queued), (12, 10, 2));
        assert_eq!(
            (los.wait_mean_s, los.wait_p50_s, los.wait_max_s),
            (3.0, 3.0, 3.0)
        );
        assert_eq!((los.queue_mean, los.queue_max), (1.5, 3));
        assert_eq!(los.delayed, 1);
        let free_s = 1000.0 / (8.0 * 1852.0 / 3600.0);
        assert!(
            (los.delay_mean_s - (500.0 - free_s)).abs() < 1e-9,
            "{}",
            los.delay_mean_s
        );
        assert!((free_s - 242.98).abs() < 0.01);
        // ρ = 0.5 of one lane of 60/h: W = 0.5 × 60 / 1 = 30 s.
        assert!((los.theory.unwrap().wait_mean_s - 30.0).abs() < 1e-9);
    }

    #[test]
    fn nearest_rank_takes_the_ceiling_rank() {
        // n = 10: q = 0.5 → 5th; 0.95 → ⌈9.5⌉ = 10th; 0.91 → ⌈9.1⌉ = 10th;
        // 0.9 → 9th; 0 → the 1st (the rank is at least 1); 1 → the 10th.
        let v: Vec<f64> = (1..=10).map(f64::from).collect();
        for (q, rank) in [
            (0.5, 5.0),
            (0.95, 10.0),
            (0.91, 10.0),
            (0.9, 9.0),
            (0.0, 1.0),
            (1.0, 10.0),
        ] {
            assert_eq!(nearest_rank(&v, q), rank, "q = {q}");
        }
        // n = 3: q = 0.34 → ⌈1.02⌉ = 2nd.
        assert_eq!(nearest_rank(&[4.0, 7.0, 9.0], 0.34), 7.0);
        assert!(nearest_rank(&[], 0.5).is_nan());
    }

    #[test]
    fn waits_are_counted_by_arrival_not_by_entry() {
        // Window [100, 200): ship 9 arrived at 90, before it, and entered at
        // 150, inside it; ship 19 arrived at 190 and entered at 230, after
        // it. Only ship 19's wait (40 s) is the window's.
        let mut early = record(9);
        early.entered_s = 150.0;
        let mut late = record(19);
        late.entered_s = 230.0;
        let los = LevelOfService::measure(
            &[early, late],
            std::iter::empty(),
            &QueueSamples::default(),
            (100.0, 200.0),
            1000.0,
            None,
        );
        assert_eq!((los.arrivals, los.entered), (1, 1));
        assert_eq!((los.wait_mean_s, los.wait_max_s), (40.0, 40.0));
    }

    #[test]
    fn the_queue_mean_is_over_the_steps_sampled() {
        let mut q = QueueSamples::default();
        for w in [0, 2, 4, 1] {
            q.sample(w);
        }
        assert_eq!((q.steps, q.sum, q.max), (4, 7, 4));
        assert_eq!(q.mean(), 1.75);
    }
}
