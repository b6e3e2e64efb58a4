//! `fairway sweep` and its `merge`, `status` and `slurm-script`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::atomic::{AtomicU64, Ordering};

use anyhow::{Context, Result};
use clap::{Args, Subcommand};
use fairway::output::kind::OutputKind;
use fairway::output::shard_files::{check_shard_target, write_shard};
use fairway::output::store::{check_target, write_files, write_folder};
use fairway::output::sweep_files::sweep_files;
use fairway::report::sweep_table;
use fairway::scenario;
use fairway::sweep::cluster::{SlurmJob, slurm_script};
use fairway::sweep::shard::{self, ShardSpec};
use fairway::sweep::summary::GridSummary;
use fairway::sweep::{Sweep, execute};

use super::progress_bar;

#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct SweepCmd {
    #[command(subcommand)]
    action: Option<SweepAction>,
    #[command(flatten)]
    run: SweepArgs,
}

#[derive(Debug, Subcommand)]
enum SweepAction {
    /// Merge the complete shards in DIR into runs.csv, summary.csv and plots.
    Merge {
        /// The --out folder the shards wrote into.
        dir: PathBuf,
    },
    /// Report complete, missing and mismatched shards; non-zero exit while any are not complete.
    Status {
        /// The --out folder the shards write into.
        dir: PathBuf,
    },
    /// Print a Slurm driver script: an array of shard tasks, then a merge job (afterok).
    SlurmScript {
        /// Scenario file with a [sweep] table.
        scenario: PathBuf,
        /// Output folder the shards write into.
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        /// Number of shards (array tasks).
        #[arg(long)]
        shards: u64,
        /// CPUs per task (RAYON_NUM_THREADS follows the allocation).
        #[arg(long = "cpus-per-task", default_value_t = 1)]
        cpus_per_task: u32,
        /// Wall-time limit per job, HH:MM:SS.
        #[arg(long)]
        time: Option<String>,
        /// Slurm partition.
        #[arg(long)]
        partition: Option<String>,
    },
}

#[derive(Debug, Args)]
struct SweepArgs {
    /// Scenario file with a [sweep] table.
    #[arg(required = true)]
    scenario: Option<PathBuf>,
    /// Output folder [default: output/<scenario name>-sweep].
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Worker threads [default: 0, one per core, or RAYON_NUM_THREADS].
    #[arg(long, default_value_t = 0, value_parser = threads)]
    threads: usize,
    /// Run only the tasks with task_id % N == I and write a shard into DIR/shards.
    #[arg(long, value_name = "I/N")]
    shard: Option<ShardSpec>,
    /// Replace --out even if it holds files that are not a sweep's own output,
    /// or a cluster sweep's shards (with --shard: add the shards beside them).
    #[arg(long)]
    force: bool,
    /// Run even if the estimated work is above the limit (see docs/guide.md).
    #[arg(long)]
    allow_long: bool,
    /// Test hook: abort the process after this many tasks, as a kill would.
    #[arg(long, hide = true)]
    abort_after_tasks: Option<u64>,
}

/// Most worker threads: far more than any machine's cores, so that a typo
/// (`--threads 100000`) does not start a hundred thousand threads.
const MAX_THREADS: usize = 1024;

fn threads(text: &str) -> Result<usize, String> {
    text.trim()
        .parse::<usize>()
        .ok()
        .filter(|n| *n <= MAX_THREADS)
        .ok_or_else(|| {
            format!("`{text}` must be a whole number from 0 (one per core) to {MAX_THREADS}")
        })
}

pub fn exec(cmd: &SweepCmd) -> Result<ExitCode> {
    match &cmd.action {
        Some(SweepAction::Merge { dir }) => merge(dir),
        Some(SweepAction::Status { dir }) => status(dir),
        Some(SweepAction::SlurmScript {
            scenario,
            out,
            shards,
            cpus_per_task,
            time,
            partition,
        }) => {
            let job = SlurmJob {
                name: String::new(),
                fairway: std::env::current_exe()?.display().to_string(),
                scenario: std::path::absolute(scenario)?.display().to_string(),
                out: std::path::absolute(out)?.display().to_string(),
                shards: *shards,
                cpus_per_task: *cpus_per_task,
                time: time.clone(),
                partition: partition.clone(),
            };
            job.validate()?;
            // Validate the sweep now, so that a cluster job never starts on a bad one.
            let (source, text) = scenario::read(scenario)?;
            let sweep = Sweep::load(&source, &text)?;
            say!(
                "{}",
                slurm_script(&SlurmJob {
                    name: sweep.base.name.clone(),
                    ..job
                })
            );
            Ok(ExitCode::SUCCESS)
        }
        None => run(&cmd.run),
    }
}

fn run(args: &SweepArgs) -> Result<ExitCode> {
    let path = args
        .scenario
        .as_ref()
        .context("a scenario file is required")?;
    let (source, text) = scenario::read(path)?;
    let sweep = Sweep::load(&source, &text)?;
    let dir = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("output").join(format!("{}-sweep", sweep.base.name)));
    match &args.shard {
        Some(_) => check_shard_target(&dir, &sweep, args.force)?,
        None => check_target(&dir, OutputKind::Sweep, args.force)?,
    }
    let all = sweep.tasks();
    let share = args.shard.map_or(1.0, |s| 1.0 / s.count as f64);
    scenario::check_work(
        &format!("sweep {}", sweep.base.name),
        sweep.ship_updates_estimate() * share,
        args.allow_long,
    )?;
    let tasks = match &args.shard {
        Some(spec) if shard::is_complete(&dir, spec, &sweep) => {
            eprintln!(
                "shard {}/{} is already complete in {}; skipping",
                spec.index,
                spec.count,
                dir.display()
            );
            return Ok(ExitCode::SUCCESS);
        }
        Some(spec) => spec.select(&all),
        None => all.clone(),
    };
    eprintln!(
        "sweep {}: {} grid points × {} replicates = {} tasks; running {} here",
        sweep.base.name,
        sweep.grid_points(),
        sweep.replicates,
        all.len(),
        tasks.len()
    );
    let bar = progress_bar(tasks.len() as u64, "runs");
    let done = AtomicU64::new(0);
    let abort_after = args.abort_after_tasks;
    let started = std::time::Instant::now();
    let records = execute::run_tasks(&sweep, &tasks, args.threads, &|| {
        bar.inc(1);
        let n = done.fetch_add(1, Ordering::SeqCst) + 1;
        if abort_after.is_some_and(|limit| n >= limit) {
            std::process::abort();
        }
    })?;
    bar.finish_and_clear();
    let wall_s = started.elapsed().as_secs_f64();
    let updates: u64 = records.iter().map(|r| r.metrics.ship_updates).sum();
    eprintln!(
        "{} runs in {wall_s:.1} s ({:.2e} ship-updates/s over all threads)",
        records.len(),
        updates as f64 / wall_s.max(1e-9)
    );
    match &args.shard {
        Some(spec) => {
            write_shard(&dir, spec, &sweep, &records)?;
            sayln!(
                "shard {}/{} complete: {} runs in {}",
                spec.index,
                spec.count,
                records.len(),
                spec.records_path(&dir).display()
            );
        }
        None => {
            let (files, summary) =
                sweep_files(&sweep, &records, 1).map_err(|e| anyhow::anyhow!(e))?;
            let replaced = write_folder(&dir, OutputKind::Sweep, &files, args.force)?;
            if let Some(note) = replaced.note(&dir) {
                eprintln!("{note}");
            }
            print_table(&sweep, &summary)?;
            sayln!("written to {}/", dir.display());
            return Ok(measured(&records, &dir));
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// Exit code 3, said on stderr, when no run measured a flow (no ship
/// crossed its gate in the window, or its ships stalled in it); a warning
/// when some did not.
fn measured(records: &[fairway::sweep::record::RunRecord], dir: &Path) -> ExitCode {
    let nothing = records.iter().filter(|r| r.metrics.crossings == 0).count();
    let stalled = records.iter().filter(|r| r.metrics.stalled).count();
    let no_flow = records
        .iter()
        .filter(|r| r.metrics.crossings == 0 || r.metrics.stalled)
        .count();
    if no_flow > 0 && no_flow == records.len() {
        eprintln!(
            "error: no run of the sweep measured a flow ({nothing} with no ship across the gate \
             in the window, {stalled} with ships stalled in it); see `crossings` and `stalled` \
             in {}/runs.csv",
            dir.display()
        );
        return ExitCode::from(3);
    }
    if nothing > 0 {
        eprintln!(
            "warning: {nothing} of the {} runs measured nothing (no ship crossed the gate in the \
             window): their flow 0 is not a capacity; see `crossings` in {}/runs.csv",
            records.len(),
            dir.display()
        );
    }
    if stalled > 0 {
        eprintln!(
            "warning: ships stalled in {stalled} of the {} runs: their flows are not capacities; \
             see `stalled` in {}/runs.csv",
            records.len(),
            dir.display()
        );
    }
    ExitCode::SUCCESS
}

fn print_table(sweep: &Sweep, summary: &[GridSummary]) -> Result<()> {
    let keys: Vec<String> = sweep.axes.iter().map(|a| a.key.clone()).collect();
    say!("{}", sweep_table::render(&keys, summary));
    Ok(())
}

fn merge(dir: &Path) -> Result<ExitCode> {
    let merged = shard::merge(dir)?;
    let (files, summary) = sweep_files(&merged.sweep, &merged.records, merged.shards)
        .map_err(|e| anyhow::anyhow!(e))?;
    write_files(dir, OutputKind::Sweep, &files)?;
    print_table(&merged.sweep, &summary)?;
    sayln!(
        "merged {} shards ({} runs) into {}/",
        merged.shards,
        merged.records.len(),
        dir.display()
    );
    Ok(measured(&merged.records, dir))
}

fn status(dir: &Path) -> Result<ExitCode> {
    let status = shard::status(dir)?;
    say!(
        "{}",
        sweep_table::render_status(&dir.display().to_string(), &status)
    );
    Ok(if status.is_complete() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
