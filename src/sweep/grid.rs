//! The sweep grid: axes × replicates, validated before any run.

use serde::Serialize;

use crate::model::domain;
use crate::scenario::file::ScenarioFile;
use crate::scenario::{Scenario, ScenarioError, SideFiles, overrides, resolve};

/// A sweep that cannot be run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SweepError {
    /// The base scenario is invalid.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// The scenario has no `[sweep]` table.
    #[error("{source_name}: no [sweep] table; add `[sweep]` with `replicates` and `[sweep.axes]`")]
    NoSweep {
        /// The file.
        source_name: String,
    },
    /// The `[sweep]` table itself is malformed.
    #[error("{source_name}:{line}:{column}: `{key}`: {message}")]
    BadTable {
        /// The file.
        source_name: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// The key.
        key: String,
        /// What is wrong.
        message: String,
    },
    /// One grid point fails validation.
    #[error("sweep grid point {point} ({assignment}) is invalid: {error}")]
    GridPoint {
        /// Index of the grid point.
        point: u64,
        /// Its axis values, `key = value, …`.
        assignment: String,
        /// The validation error.
        error: ScenarioError,
    },
}

/// One axis: a dotted scenario key and its values (TOML literals).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Axis {
    /// Dotted key, e.g. `fairway.width_m`.
    pub key: String,
    /// Values as TOML literals, e.g. `250.0` or `"earliest"`.
    pub values: Vec<String>,
}

/// One run of the sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Task {
    /// `grid_point · replicates + replicate`.
    pub task_id: u64,
    /// Index of the grid point (axes in file order, the first outermost).
    pub grid_point: u64,
    /// Replicate index.
    pub replicate: u32,
    /// The run's seed: from the master seed and the replicate only.
    pub seed: u64,
}

/// A validated sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sweep {
    /// Where the scenario came from.
    pub source_name: String,
    /// The scenario text, `[sweep]` included.
    pub text: String,
    /// Replicates per grid point.
    pub replicates: u32,
    /// The axes, in file order.
    pub axes: Vec<Axis>,
    /// The master seed (the scenario's `seed`).
    pub master_seed: u64,
    /// The base scenario, without axis values applied.
    pub base: Scenario,
}

/// The seed of replicate `k`: SplitMix64 of the master seed and `k`.
/// It does not depend on the grid point, so widths compared at one
/// replicate see the same random draws (`docs/simulator.md` §6).
///
/// ```
/// use fairway::sweep::grid::replicate_seed;
/// assert_eq!(replicate_seed(7, 0), replicate_seed(7, 0));
/// assert_ne!(replicate_seed(7, 0), replicate_seed(7, 1));
/// ```
pub fn replicate_seed(master_seed: u64, replicate: u32) -> u64 {
    let mut z =
        master_seed.wrapping_add(0x9E37_79B9_7F4A_7C15u64.wrapping_mul(u64::from(replicate) + 1));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

fn table_error(
    source_name: &str,
    text: &str,
    span: std::ops::Range<usize>,
    key: &str,
    message: String,
) -> SweepError {
    let e = ScenarioError::at(source_name, text, span, Some(key), message);
    SweepError::BadTable {
        source_name: e.source_name,
        line: e.line,
        column: e.column,
        key: e.key,
        message: e.message,
    }
}

fn literal(value: &toml::Value) -> String {
    value.to_string()
}

impl Sweep {
    /// Reads the sweep of scenario `text` and validates every grid point.
    pub fn load(source_name: &str, text: &str) -> Result<Self, SweepError> {
        let base = resolve::parse_with(source_name, text, &SideFiles::beside(source_name, text))?;
        let file: ScenarioFile =
            toml::from_str(text).map_err(|e| ScenarioError::from_toml(source_name, text, &e))?;
        let table = file.sweep.ok_or_else(|| SweepError::NoSweep {
            source_name: source_name.to_string(),
        })?;
        let replicates = *table.replicates.get_ref();
        if !(1..=domain::MAX_REPLICATES).contains(&replicates) {
            return Err(table_error(
                source_name,
                text,
                table.replicates.span(),
                "sweep.replicates",
                format!(
                    "must be from 1 to {}, got {replicates}",
                    domain::MAX_REPLICATES
                ),
            ));
        }
        let mut axes = Vec::new();
        for (key, value) in table.axes.get_ref() {
            let values = match value.as_array() {
                Some(list) if !list.is_empty() => list.iter().map(literal).collect(),
                _ => {
                    return Err(table_error(
                        source_name,
                        text,
                        table.axes.span(),
                        &format!("sweep.axes.\"{key}\""),
                        "must be a non-empty list of values".into(),
                    ));
                }
            };
            if key.starts_with("sweep") || key == "seed" {
                return Err(table_error(
                    source_name,
                    text,
                    table.axes.span(),
                    &format!("sweep.axes.\"{key}\""),
                    "cannot be swept: replicate seeds come from the master seed".into(),
                ));
            }
            axes.push(Axis {
                key: key.clone(),
                values,
            });
        }
        let sweep = Self {
            source_name: source_name.to_string(),
            text: text.to_string(),
            replicates,
            axes,
            master_seed: base.seed,
            base,
        };
        let tasks = sweep.grid_points().saturating_mul(u64::from(replicates));
        if tasks > domain::MAX_TASKS {
            return Err(table_error(
                source_name,
                text,
                table.axes.span(),
                "sweep.axes",
                format!(
                    "{} grid points × {replicates} replicates = {tasks} tasks; at most {}",
                    sweep.grid_points(),
                    domain::MAX_TASKS
                ),
            ));
        }
        for point in 0..sweep.grid_points() {
            sweep.point_scenario(point)?;
        }
        Ok(sweep)
    }

    /// Number of grid points: the product of the axis lengths.
    pub fn grid_points(&self) -> u64 {
        self.axes
            .iter()
            .fold(1u64, |n, a| n.saturating_mul(a.values.len() as u64))
    }

    /// The ship-updates of the whole sweep at most, summed over its tasks
    /// ([`Scenario::ship_updates_estimate`]).
    pub fn ship_updates_estimate(&self) -> f64 {
        (0..self.grid_points())
            .filter_map(|point| self.point_scenario(point).ok())
            .map(|s| s.ship_updates_estimate() * f64::from(self.replicates))
            .sum()
    }

    /// The axis values of grid point `point`, one per axis; the first axis
    /// varies slowest.
    pub fn point_values(&self, point: u64) -> Vec<&str> {
        let mut rest = point;
        let mut values = vec![""; self.axes.len()];
        for (slot, axis) in values.iter_mut().zip(&self.axes).rev() {
            let n = axis.values.len() as u64;
            *slot = &axis.values[(rest % n) as usize];
            rest /= n;
        }
        values
    }

    fn assignment(&self, point: u64) -> Vec<String> {
        self.axes
            .iter()
            .zip(self.point_values(point))
            .map(|(axis, value)| format!("{}={value}", axis.key))
            .collect()
    }

    /// The validated scenario of grid point `point` (with the master seed).
    pub fn point_scenario(&self, point: u64) -> Result<Scenario, SweepError> {
        let assignment = self.assignment(point);
        let fail = |error: ScenarioError| SweepError::GridPoint {
            point,
            assignment: assignment.join(", "),
            error,
        };
        let edited = overrides::apply(&self.text, &assignment).map_err(|e| {
            fail(ScenarioError {
                source_name: self.source_name.clone(),
                line: 0,
                column: 0,
                key: e.argument.clone(),
                message: e.message,
            })
        })?;
        let source = format!("{} at {}", self.source_name, assignment.join(" "));
        let files = SideFiles::beside(&self.source_name, &edited);
        resolve::parse_with(&source, &edited, &files).map_err(fail)
    }

    /// Every task, in task-id order.
    pub fn tasks(&self) -> Vec<Task> {
        let replicates = u64::from(self.replicates);
        (0..self.grid_points() * replicates)
            .map(|task_id| {
                let replicate = (task_id % replicates) as u32;
                Task {
                    task_id,
                    grid_point: task_id / replicates,
                    replicate,
                    seed: replicate_seed(self.master_seed, replicate),
                }
            })
            .collect()
    }

    /// The scenario of one task: its grid point, with the task's seed.
    pub fn task_scenario(&self, task: &Task) -> Scenario {
        let mut scenario = self
            .point_scenario(task.grid_point)
            .expect("every grid point was validated by Sweep::load");
        scenario.seed = task.seed;
        scenario
    }

    /// A fingerprint of the sweep definition (FNV-1a over the crate version
    /// and the scenario text), so that shards of different sweeps are never
    /// merged.
    pub fn fingerprint(&self) -> String {
        let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
        for byte in env!("CARGO_PKG_VERSION")
            .bytes()
            .chain([0])
            .chain(self.text.bytes())
        {
            hash ^= u64::from(byte);
            hash = hash.wrapping_mul(0x0100_0000_01b3);
        }
        format!("{hash:016x}")
    }
}
