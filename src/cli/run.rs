//! `fairway run`.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;
use clap::Args;
use fairway::output::kind::OutputKind;
use fairway::output::run_files::{Manifest, run_files};
use fairway::output::store::{check_target, write_folder};
use fairway::report::replay_html::{DEFAULT_BUDGET_BYTES, render_replay};
use fairway::report::run_summary::render_run;
use fairway::scenario::{self, Scenario};
use fairway::sim::replay::ReplayFrame;
use fairway::sim::run::{RunOutput, run_with_replay};

use super::{print_json, progress_bar, within};

#[derive(Debug, Args)]
pub struct RunArgs {
    /// Scenario file (TOML) [default: the built-in Keihin canal, scenarios/keihin-canal.toml].
    scenario: Option<PathBuf>,
    /// Override a scenario key, e.g. --set fairway.width_m=400 (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    set: Vec<String>,
    /// Output folder [default: output/<scenario name>].
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Print the summary as JSON instead of a table.
    #[arg(long)]
    json: bool,
    /// Replace --out even if it holds files that are not a run's own output.
    #[arg(long)]
    force: bool,
    /// Run even if the estimated work is above the limit (see docs/guide.md).
    #[arg(long)]
    allow_long: bool,
    /// Also write replay.html: the run on a canvas, in a browser (see docs/guide.md).
    #[arg(long)]
    replay: bool,
    /// Sample the replay every this many seconds of run time.
    #[arg(long = "replay-interval-s", default_value_t = 10.0, allow_negative_numbers = true, value_parser = |t: &str| within(t, fairway::model::domain::REPLAY_INTERVAL_S))]
    replay_interval_s: f64,
}

pub fn exec(args: &RunArgs) -> Result<ExitCode> {
    let (scenario, source) = scenario::load(args.scenario.as_deref(), &args.set)?;
    let dir = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("output").join(&scenario.name));
    check_target(&dir, OutputKind::Run, args.force)?;
    scenario::check_work(
        &format!("run {}", scenario.name),
        scenario.ship_updates_estimate(),
        args.allow_long,
    )?;
    let bar = progress_bar(scenario.steps(), "steps");
    let interval_s = args.replay.then_some(args.replay_interval_s);
    let (out, frames) =
        run_with_replay(&scenario, interval_s, &mut |done, _| bar.set_position(done));
    bar.finish_and_clear();
    let manifest = Manifest::new(&scenario, &source, &args.set);
    let page = args
        .replay
        .then(|| replay_page(&scenario, &out, &frames, args.replay_interval_s));
    let files = run_files(&scenario, &out, &manifest, page).map_err(|e| anyhow::anyhow!(e))?;
    let replaced = write_folder(&dir, OutputKind::Run, &files, args.force)?;
    if let Some(note) = replaced.note(&dir) {
        eprintln!("{note}");
    }
    if args.json {
        print_json(&out.summary)?;
    } else {
        say!("{}", render_run(&scenario, &out));
        sayln!("  written to {}/", dir.display());
    }
    if out.summary.measured_nothing {
        eprintln!(
            "error: the run measured nothing (no ship crossed the gate in the window); see {}/summary.json",
            dir.display()
        );
        return Ok(ExitCode::from(3));
    }
    if out.summary.stalled {
        eprintln!(
            "error: ships stalled in the window (see the stall above): the flow measured is not a \
             capacity; see `stalls` in {}/summary.json",
            dir.display()
        );
        return Ok(ExitCode::from(3));
    }
    Ok(ExitCode::SUCCESS)
}

/// The replay page of a run, its warnings said on stderr.
pub fn replay_page(
    scenario: &Scenario,
    out: &RunOutput,
    frames: &[ReplayFrame],
    interval_s: f64,
) -> String {
    let page = render_replay(
        scenario,
        frames,
        &out.gate_crossings,
        (&out.encounters, &out.turns),
        interval_s,
        DEFAULT_BUDGET_BYTES,
    );
    for w in &page.warnings {
        eprintln!("warning: {w}");
    }
    page.html
}
