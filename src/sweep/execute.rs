//! Running a sweep's tasks in parallel. One simulation per task on a rayon
//! pool (rayon inside one step of a few hundred ships is slower than a
//! sequential step, as measured when the engine was built).
//!
//! Tasks are handed out longest first (estimated from ships × steps), each
//! worker taking the next from a shared counter, so that two threads finish
//! together instead of one waiting on the last large run. Each record is
//! stored at its task's index, so the output does not depend on the number
//! of threads or on the order in which runs finish.

use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};

use super::grid::{Sweep, Task};
use super::record::RunRecord;
use crate::scenario::Scenario;
use crate::sim::run::run_until;

/// Why a sweep could not run.
#[derive(Debug, thiserror::Error)]
pub enum ExecuteError {
    /// The thread pool could not be built.
    #[error("cannot start {threads} threads: {source}")]
    Pool {
        /// Threads asked for.
        threads: usize,
        /// The cause.
        #[source]
        source: rayon::ThreadPoolBuildError,
    },
}

/// Relative cost of a run: ships present at saturation (about
/// `ρ_max W L`) times steps.
pub fn estimated_cost(scenario: &Scenario) -> f64 {
    let area = scenario.reference.area;
    let ships = scenario.fairway.width_m * scenario.fairway.length_m / area.r_s_m2();
    ships.max(1.0) * scenario.steps() as f64
}

/// Runs `tasks` on `threads` threads (0: one per core) and returns their
/// `runs.csv` records in task order. `on_done` is called after each task.
pub fn run_tasks(
    sweep: &Sweep,
    tasks: &[Task],
    threads: usize,
    on_done: &(dyn Fn() + Sync),
) -> Result<Vec<RunRecord>, ExecuteError> {
    Ok(run_tasks_until(sweep, tasks, threads, on_done, &|| false)?
        .expect("a sweep that is never stopped ends"))
}

/// [`run_tasks`], asking `stop` between tasks and every few hundred steps
/// of each whether to give up (an interrupt from a caller): `None` when it
/// did, with nothing kept.
pub fn run_tasks_until(
    sweep: &Sweep,
    tasks: &[Task],
    threads: usize,
    on_done: &(dyn Fn() + Sync),
    stop: &(dyn Fn() -> bool + Sync),
) -> Result<Option<Vec<RunRecord>>, ExecuteError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|source| ExecuteError::Pool { threads, source })?;
    let scenarios: Vec<Scenario> = tasks.iter().map(|t| sweep.task_scenario(t)).collect();
    let mut order: Vec<usize> = (0..tasks.len()).collect();
    let cost: Vec<f64> = scenarios.iter().map(estimated_cost).collect();
    order.sort_by(|&a, &b| cost[b].total_cmp(&cost[a]).then(a.cmp(&b)));
    let slots: Vec<OnceLock<RunRecord>> = (0..tasks.len()).map(|_| OnceLock::new()).collect();
    let next = AtomicUsize::new(0);
    pool.broadcast(|_| {
        loop {
            let k = next.fetch_add(1, Ordering::SeqCst);
            let Some(&i) = order.get(k) else { break };
            if stop() {
                break;
            }
            let Some((out, _)) = run_until(&scenarios[i], None, &mut |_, _| {}, stop) else {
                break;
            };
            let _ = slots[i].set(RunRecord::new(sweep, &tasks[i], &scenarios[i], &out));
            on_done();
        }
    });
    // A task a stop left undone leaves its slot empty.
    Ok(slots.into_iter().map(OnceLock::into_inner).collect())
}
