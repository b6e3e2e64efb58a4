//! `runs.csv`: one typed [`RunRecord`] per run. The fields of
//! [`RunMetrics`] are the columns after `task_id, grid_point, <axis keys…>`;
//! nothing else lists them. Records are built once and written as they are,
//! by a whole sweep or by a shard, so a merge of shards gives the same bytes
//! as one run. `wall_s` is left out: it is the one value that is not
//! reproducible.
//!
//! Numbers are written in Rust's shortest round-trip decimal form (never an
//! exponent), and every field is type-checked when a file is read back.

use serde::{Deserialize, Serialize};

use super::grid::{Sweep, Task};
use crate::scenario::Scenario;
use crate::sim::run::{RunOutput, RunSummary};

/// Writes an `f64` as [`crate::columns::number_cell`] does: a value that is
/// not there (NaN: no waits under saturated demand, no speed with no bow in
/// the region) or unbounded (an M/D/k wait at `ρ ≥ 1`) as an empty cell.
fn display<S: serde::Serializer>(value: &f64, serializer: S) -> Result<S::Ok, S::Error> {
    serializer.serialize_str(&crate::columns::number_cell(*value))
}

/// Reads what [`display`] writes: a number, or an empty cell as NaN (and,
/// from a summary's JSON, a number or `null`).
fn number<'de, D: serde::Deserializer<'de>>(deserializer: D) -> Result<f64, D::Error> {
    struct Number;
    impl serde::de::Visitor<'_> for Number {
        type Value = f64;
        fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            f.write_str("a number or an empty cell")
        }
        fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<f64, E> {
            Ok(v)
        }
        fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<f64, E> {
            Ok(v as f64)
        }
        fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<f64, E> {
            Ok(v as f64)
        }
        fn visit_unit<E: serde::de::Error>(self) -> Result<f64, E> {
            Ok(f64::NAN)
        }
        fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<f64, E> {
            if v.is_empty() {
                return Ok(f64::NAN);
            }
            v.parse()
                .map_err(|_| E::custom(format!("`{v}` is not a number")))
        }
    }
    deserializer.deserialize_any(Number)
}

/// The fields of `value`, serialised, by name.
fn fields<T: Serialize>(value: &T) -> serde_json::Map<String, serde_json::Value> {
    match serde_json::to_value(value) {
        Ok(serde_json::Value::Object(map)) => map,
        _ => unreachable!("a summary and its theory serialise to objects"),
    }
}

/// The measured and theoretical values of one run: the columns of
/// `runs.csv` after the task and its axis values, in order.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RunMetrics {
    /// Replicate index.
    pub replicate: u32,
    /// The run's seed.
    pub seed: u64,
    /// Reference ship length, m.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub reference_lpp_m: f64,
    /// Fairway width, m.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub width_m: f64,
    /// Width over the reference ship's `s`.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub width_over_s: f64,
    /// Reference `r`, m.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub r_m: f64,
    /// Reference `s`, m.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub s_m: f64,
    /// Measured flow, ships/h.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub flow_ships_per_h: f64,
    /// Gate crossings in the window.
    pub crossings: u64,
    /// Mean time headway, s.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub headway_mean_s: f64,
    /// Coefficient of variation of the headways.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub headway_cv: f64,
    /// Bow density, per km².
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub density_per_km2: f64,
    /// Packing number `ρ r s`.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub packing_rs: f64,
    /// Space-mean speed, kn.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub space_mean_speed_kn: f64,
    /// `q / (k W v)`.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub flow_over_kv: f64,
    /// Whether the queue stayed non-empty through the window.
    pub saturated: bool,
    /// Ships that entered.
    pub ships_entered: u64,
    /// Ships that left.
    pub ships_exited: u64,
    /// Ships present at the end.
    pub ships_present: u64,
    /// Intrusions, summed over steps.
    pub intrusions: u64,
    /// Ship-steps outside the bank clearance.
    pub clearance_violations: u64,
    /// Nomoto moves the plane rule cut back beyond the ship's braking, on a
    /// fairway that bends (`docs/simulator.md` §7.7).
    pub hard_stops: u64,
    /// Eq. 10, ships/h.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub eq10_ships_per_h: f64,
    /// Low end of eq. 10's band, ships/h.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub eq10_low_ships_per_h: f64,
    /// High end of eq. 10's band, ships/h.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub eq10_high_ships_per_h: f64,
    /// Strip packing, ships/h.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub strip_ships_per_h: f64,
    /// Its rows.
    pub strip_rows: u32,
    /// Its packing number.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub strip_packing_rs: f64,
    /// Oler's bound, ships/h.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub strip_upper_bound_ships_per_h: f64,
    /// Lanes, ships/h.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub lanes_ships_per_h: f64,
    /// Number of lanes.
    pub lanes: u32,
    /// Flow over eq. 10.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub ratio_to_eq10: f64,
    /// Flow over the strip packing.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub ratio_to_strip: f64,
    /// Flow over lanes.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub ratio_to_lanes: f64,
    /// Packing over the strip optimum's.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub packing_over_strip: f64,
    /// Steps simulated.
    pub steps: u64,
    /// Ship-updates simulated.
    pub ship_updates: u64,
    /// Steps at which ships were not conserved.
    pub conservation_failures: u64,
    /// Time step, s.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub dt_s: f64,
    /// Poisson demand, ships/h (NaN under any other demand).
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub demand_ships_per_h: f64,
    /// Its utilisation of the lanes, `ρ = λ D / k` (NaN as above).
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub utilisation: f64,
    /// The M/D/k mean wait, s (NaN as above; infinite for `ρ ≥ 1`).
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub wait_theory_s: f64,
    /// Mean wait at the entrance of the ships that arrived in the window, s
    /// (NaN under saturated demand).
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub wait_mean_s: f64,
    /// Their 95th-percentile wait, s.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub wait_p95_s: f64,
    /// Mean ships waiting at the step ends of the window.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub queue_mean: f64,
    /// `ρ r s` with the reference ship's area (`packing_rs` is `Σ r_i s_i`
    /// per unit area; the two differ for mixed lengths).
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub packing_reference_rs: f64,
    /// Whether ships stalled in the window (`docs/simulator.md` §5
    /// "Stalls"): the flow is then not a capacity.
    pub stalled: bool,
    /// Meetings per hour in the window and region (`docs/simulator.md` §5,
    /// "Meetings and overtakings"; 0 on a one-way fairway).
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub meetings_per_h: f64,
    /// Eq. M1's meetings per hour from the measured flows and speeds.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub meetings_theory_per_h: f64,
    /// The smallest hull-to-hull distance across at a meeting, m (NaN:
    /// no meeting).
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub meetings_min_passing_m: f64,
    /// Overtakings per hour in the window and region.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub overtakings_per_h: f64,
    /// Eq. M2's overtakings per hour from the speeds at the gate.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub overtakings_theory_per_h: f64,
    /// The first one-way section's flow out of it, both directions, ships/h
    /// (NaN without one).
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub one_way_flow_ships_per_h: f64,
    /// Eq. A1 for it, both directions, ships/h (NaN without one, or before
    /// both directions had a green and a clearance).
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub one_way_theory_ships_per_h: f64,
    /// The mean delay of the ships that left it, s (NaN without one).
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub one_way_wait_mean_s: f64,
    /// The first crossing's mean ferry wait at the bank, s (NaN without
    /// one, or without a ferry leaving in the window).
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub ferry_wait_mean_s: f64,
    /// Its critical gap, s (NaN: none measured, or `stand_on`).
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub ferry_critical_gap_s: f64,
    /// Eq. G1 for it, s.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub ferry_theory_wait_adams_s: f64,
    /// Eq. G2 for it, s.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub ferry_theory_wait_tanner_s: f64,
    /// How long each of its crossings kept main bows from the line, s.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub ferry_line_closed_s_mean: f64,
}

/// A figure of the first crossing's ferries, NaN without one.
fn ferry(
    s: &RunSummary,
    figure: impl Fn(&crate::sim::run::crossing::FerrySummary) -> Option<f64>,
) -> serde_json::Value {
    serde_json::json!(s.ferries.first().and_then(figure).unwrap_or(f64::NAN))
}

impl RunMetrics {
    /// The metrics of a finished task.
    pub fn new(task: &Task, scenario: &Scenario, s: &RunSummary) -> Self {
        // Every column named like a field of the summary or of its theory
        // is taken from there by name; the rest are the task's, the
        // scenario's and the level of service's.
        let mut columns = fields(s);
        columns.extend(fields(&s.theory));
        let area = scenario.reference.area;
        let los = s.level_of_service.as_ref();
        let queue = los.and_then(|l| l.theory.as_ref());
        let nan = f64::NAN;
        for (name, value) in [
            ("replicate", serde_json::json!(task.replicate)),
            ("seed", serde_json::json!(task.seed)),
            ("width_m", serde_json::json!(scenario.fairway.width_m)),
            (
                "width_over_s",
                serde_json::json!(scenario.fairway.width_m / area.s_m),
            ),
            ("r_m", serde_json::json!(area.r_m)),
            ("s_m", serde_json::json!(area.s_m)),
            (
                "hard_stops",
                serde_json::json!(s.steering_in_bends.map_or(0, |b| b.hard_stops)),
            ),
            ("dt_s", serde_json::json!(scenario.time.dt_s)),
            (
                "demand_ships_per_h",
                serde_json::json!(queue.map_or(nan, |q| q.demand_ships_per_h)),
            ),
            (
                "utilisation",
                serde_json::json!(queue.map_or(nan, |q| q.utilisation)),
            ),
            (
                "wait_theory_s",
                serde_json::json!(queue.map_or(nan, |q| q.wait_mean_s)),
            ),
            (
                "wait_mean_s",
                serde_json::json!(los.map_or(nan, |l| l.wait_mean_s)),
            ),
            (
                "wait_p95_s",
                serde_json::json!(los.map_or(nan, |l| l.wait_p95_s)),
            ),
            (
                "queue_mean",
                serde_json::json!(los.map_or(nan, |l| l.queue_mean)),
            ),
            ("meetings_per_h", serde_json::json!(s.meetings.per_h)),
            (
                "meetings_theory_per_h",
                serde_json::json!(s.meetings.theory_per_h),
            ),
            (
                "meetings_min_passing_m",
                serde_json::json!(s.meetings.min_passing_m.unwrap_or(nan)),
            ),
            ("overtakings_per_h", serde_json::json!(s.overtakings.per_h)),
            (
                "overtakings_theory_per_h",
                serde_json::json!(s.overtakings.theory_per_h),
            ),
            (
                "one_way_flow_ships_per_h",
                serde_json::json!(
                    s.one_way
                        .first()
                        .map_or(nan, |o| o.flow_down_ships_per_h + o.flow_up_ships_per_h)
                ),
            ),
            (
                "one_way_theory_ships_per_h",
                serde_json::json!(
                    s.one_way
                        .first()
                        .map_or(nan, |o| match o.theory_ships_per_h {
                            [Some(d), Some(u)] => d + u,
                            _ => nan,
                        })
                ),
            ),
            (
                "one_way_wait_mean_s",
                serde_json::json!(s.one_way.first().and_then(|o| o.wait_mean_s).unwrap_or(nan)),
            ),
            ("ferry_wait_mean_s", ferry(s, |f| f.wait_mean_s)),
            ("ferry_critical_gap_s", ferry(s, |f| f.critical_gap_s)),
            (
                "ferry_theory_wait_adams_s",
                ferry(s, |f| f.theory_wait_adams_s),
            ),
            (
                "ferry_theory_wait_tanner_s",
                ferry(s, |f| f.theory_wait_tanner_s),
            ),
            (
                "ferry_line_closed_s_mean",
                ferry(s, |f| f.line_closed_s_mean),
            ),
        ] {
            columns.insert(name.to_string(), value);
        }
        serde_json::from_value(serde_json::Value::Object(columns))
            .expect("the summary, its theory and the values above hold every column")
    }

    /// The first result that a run always measures or computes as a
    /// finite number but that is not finite here (a record edited by hand,
    /// or a corrupt shard), by its column name. The fields that may be
    /// missing (headways of fewer than two crossings, speeds with no bow in
    /// the region, the waits and queue of saturated demand, an unbounded
    /// M/D/k wait) are not checked.
    pub fn first_non_finite(&self) -> Option<&'static str> {
        [
            ("reference_lpp_m", self.reference_lpp_m),
            ("width_m", self.width_m),
            ("width_over_s", self.width_over_s),
            ("r_m", self.r_m),
            ("s_m", self.s_m),
            ("flow_ships_per_h", self.flow_ships_per_h),
            ("density_per_km2", self.density_per_km2),
            ("packing_rs", self.packing_rs),
            ("packing_reference_rs", self.packing_reference_rs),
            ("eq10_ships_per_h", self.eq10_ships_per_h),
            ("eq10_low_ships_per_h", self.eq10_low_ships_per_h),
            ("eq10_high_ships_per_h", self.eq10_high_ships_per_h),
            ("strip_ships_per_h", self.strip_ships_per_h),
            ("strip_packing_rs", self.strip_packing_rs),
            (
                "strip_upper_bound_ships_per_h",
                self.strip_upper_bound_ships_per_h,
            ),
            ("lanes_ships_per_h", self.lanes_ships_per_h),
            ("ratio_to_eq10", self.ratio_to_eq10),
            ("ratio_to_strip", self.ratio_to_strip),
            ("ratio_to_lanes", self.ratio_to_lanes),
            ("packing_over_strip", self.packing_over_strip),
            ("dt_s", self.dt_s),
            ("meetings_per_h", self.meetings_per_h),
            ("meetings_theory_per_h", self.meetings_theory_per_h),
            ("overtakings_per_h", self.overtakings_per_h),
            ("overtakings_theory_per_h", self.overtakings_theory_per_h),
        ]
        .into_iter()
        .find(|(_, v)| !v.is_finite())
        .map(|(name, _)| name)
    }

    /// The column names, in order: the field names as serde sees them.
    ///
    /// ```
    /// use fairway::sweep::record::RunMetrics;
    /// let columns = RunMetrics::columns();
    /// assert_eq!(columns.len(), 60);
    /// assert_eq!((columns[0], columns[21], columns[38]), ("replicate", "hard_stops", "dt_s"));
    /// assert_eq!((columns[44], columns[45]), ("queue_mean", "packing_reference_rs"));
    /// assert_eq!(columns[46], "stalled");
    /// assert_eq!((columns[47], columns[51]), ("meetings_per_h", "overtakings_theory_per_h"));
    /// assert_eq!((columns[55], columns[59]), ("ferry_wait_mean_s", "ferry_line_closed_s_mean"));
    /// ```
    pub fn columns() -> &'static [&'static str] {
        crate::columns::of::<Self>()
    }
}

/// One row of `runs.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct RunRecord {
    /// The task.
    pub task_id: u64,
    /// Its grid point.
    pub grid_point: u64,
    /// The grid point's axis values, as CSV cells ([`cell`]).
    pub axis_values: Vec<String>,
    /// What the run measured, with its theory.
    pub metrics: RunMetrics,
    /// The time series of its window (not a column of `runs.csv`: the
    /// rows of `intervals.csv`).
    pub intervals: Vec<IntervalPoint>,
}

/// One interval of a run's window, for `intervals.csv` and the
/// fundamental diagram.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IntervalPoint {
    /// The task.
    pub task_id: u64,
    /// Start of the interval, s.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub t_start_s: f64,
    /// Mean density in the region, per km².
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub density_per_km2: f64,
    /// Flow at the first gate, ships/h.
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub flow_ships_per_h: f64,
    /// Space-mean speed, kn (NaN with no bow in the region).
    #[serde(serialize_with = "display", deserialize_with = "number")]
    pub space_mean_speed_kn: f64,
}

impl RunRecord {
    /// The record of one finished task.
    pub fn new(sweep: &Sweep, task: &Task, scenario: &Scenario, out: &RunOutput) -> Self {
        Self {
            task_id: task.task_id,
            grid_point: task.grid_point,
            axis_values: sweep
                .point_values(task.grid_point)
                .into_iter()
                .map(cell)
                .collect(),
            metrics: RunMetrics::new(task, scenario, &out.summary),
            intervals: out
                .timeseries
                .iter()
                .filter(|r| r.in_window)
                .map(|r| IntervalPoint {
                    task_id: task.task_id,
                    t_start_s: r.t_start_s,
                    density_per_km2: r.density_per_km2,
                    flow_ships_per_h: r.flow_ships_per_h,
                    space_mean_speed_kn: r.space_mean_speed_kn.unwrap_or(f64::NAN),
                })
                .collect(),
        }
    }
}

/// `intervals.csv`: the window's intervals of every record, in task order.
pub fn intervals_csv_bytes(records: &[RunRecord]) -> Result<Vec<u8>, csv::Error> {
    let points: Vec<IntervalPoint> = records
        .iter()
        .flat_map(|r| r.intervals.iter().copied())
        .collect();
    crate::columns::csv_bytes(&points)
}

/// Reads `intervals.csv` bytes and hands each record its intervals; an
/// interval of a task not among `records` is an error.
pub fn attach_intervals(bytes: &[u8], records: &mut [RunRecord]) -> Result<(), String> {
    let mut reader = csv::Reader::from_reader(bytes);
    for (k, row) in reader.deserialize::<IntervalPoint>().enumerate() {
        let point = row.map_err(|e| format!("line {}: {e}", k + 2))?;
        let record = records
            .iter_mut()
            .find(|r| r.task_id == point.task_id)
            .ok_or_else(|| format!("line {}: task {} has no record", k + 2, point.task_id))?;
        record.intervals.push(point);
    }
    Ok(())
}

/// The header of `runs.csv` for `sweep`.
pub fn header(sweep: &Sweep) -> Vec<String> {
    ["task_id", "grid_point"]
        .into_iter()
        .map(str::to_string)
        .chain(sweep.axes.iter().map(|a| a.key.clone()))
        .chain(RunMetrics::columns().iter().map(|c| c.to_string()))
        .collect()
}

/// An axis value as a CSV cell: strings without their TOML quotes, inline
/// tables compacted (`{ kind = "fixed", lpp_m = 25.0 }` → `fixed lpp_m=25.0`).
///
/// ```
/// use fairway::sweep::record::cell;
/// assert_eq!(cell("\"earliest\""), "earliest");
/// assert_eq!(cell("{ kind = \"fixed\", lpp_m = 25.0 }"), "fixed lpp_m=25.0");
/// ```
pub fn cell(value: &str) -> String {
    let v = value.trim();
    if let Some(inner) = v.strip_prefix('{').and_then(|v| v.strip_suffix('}')) {
        return inner
            .split(',')
            .map(|part| {
                let (key, val) = part.split_once('=').unwrap_or(("", part));
                let val = val.trim().trim_matches('"');
                match key.trim() {
                    "kind" | "" => val.to_string(),
                    k => format!("{k}={val}"),
                }
            })
            .collect::<Vec<_>>()
            .join(" ");
    }
    v.strip_prefix('"')
        .and_then(|v| v.strip_suffix('"'))
        .unwrap_or(v)
        .to_string()
}

/// `runs.csv` (or a shard's records) as bytes: `header`, then `records`.
pub fn csv_bytes(header: &[String], records: &[RunRecord]) -> Result<Vec<u8>, csv::Error> {
    let mut writer = csv::WriterBuilder::new()
        .has_headers(false)
        .from_writer(Vec::new());
    writer.write_record(header)?;
    for r in records {
        writer.write_field(r.task_id.to_string())?;
        writer.write_field(r.grid_point.to_string())?;
        for v in &r.axis_values {
            writer.write_field(v)?;
        }
        writer.serialize(r.metrics)?;
    }
    writer
        .into_inner()
        .map_err(|e| csv::Error::from(e.into_error()))
}

/// Why records could not be read back.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("line {line}: {message}")]
pub struct RecordError {
    /// 1-based line in the file.
    pub line: u64,
    /// What is wrong.
    pub message: String,
}

/// Reads records written by [`csv_bytes`] for a sweep whose header is
/// `expected`: the header must match, and every field must have its type.
pub fn parse_csv(bytes: &[u8], expected: &[String]) -> Result<Vec<RunRecord>, RecordError> {
    let err = |line: u64, message: String| RecordError { line, message };
    let mut reader = csv::Reader::from_reader(bytes);
    let head = reader.headers().map_err(|e| err(1, e.to_string()))?;
    if head.iter().ne(expected.iter().map(String::as_str)) {
        return Err(err(1, "columns differ from this sweep's".into()));
    }
    let axes = expected.len() - 2 - RunMetrics::columns().len();
    let mut out = Vec::new();
    for (k, row) in reader.records().enumerate() {
        let line = k as u64 + 2;
        let row = row.map_err(|e| err(line, e.to_string()))?;
        let id = |i: usize| {
            row[i].parse::<u64>().map_err(|_| {
                err(
                    line,
                    format!("{}: `{}` is not a whole number", expected[i], &row[i]),
                )
            })
        };
        let metrics_cells: csv::StringRecord = row.iter().skip(2 + axes).collect();
        let metrics =
            metrics_cells
                .deserialize::<RunMetrics>(None)
                .map_err(|e| match e.kind() {
                    csv::ErrorKind::Deserialize { err: d, .. } => {
                        let column = d
                            .field()
                            .and_then(|f| expected.get(2 + axes + f as usize))
                            .map_or("a field", String::as_str);
                        err(line, format!("{column}: {}", d.kind()))
                    }
                    _ => err(line, e.to_string()),
                })?;
        if let Some(column) = metrics.first_non_finite() {
            return Err(err(
                line,
                format!(
                    "{column}: `{}` is not a finite number; a run always gives one",
                    metrics_cells
                        .get(
                            RunMetrics::columns()
                                .iter()
                                .position(|c| *c == column)
                                .unwrap_or(0)
                        )
                        .unwrap_or("")
                ),
            ));
        }
        out.push(RunRecord {
            task_id: id(0)?,
            grid_point: id(1)?,
            axis_values: row.iter().skip(2).take(axes).map(str::to_string).collect(),
            metrics,
            intervals: Vec::new(),
        });
    }
    Ok(out)
}

#[cfg(test)]
pub(crate) mod tests;
