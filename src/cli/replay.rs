//! `fairway replay`: `replay.html` for a finished run, made by running its
//! scenario again (runs are reproducible bit for bit, so they keep no
//! samples).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use clap::Args;
use fairway::output::kind::OutputKind;
use fairway::output::run_files::{REPLAY_PAGE, is_replay_page};
use fairway::output::store::{manifest_command, write_own_file};
use fairway::scenario::{self, DEFAULT_SCENARIO_SOURCE};
use fairway::sim::run::run_with_replay;

use super::progress_bar;
use super::run::replay_page;
use super::within;

#[derive(Debug, Args)]
pub struct ReplayArgs {
    /// A run's output folder (written by `fairway run`).
    dir: PathBuf,
    /// Sample every this many seconds of run time.
    #[arg(long = "replay-interval-s", default_value_t = 10.0, allow_negative_numbers = true, value_parser = |t: &str| within(t, fairway::model::domain::REPLAY_INTERVAL_S))]
    replay_interval_s: f64,
    /// Replace DIR/replay.html even if it is not a replay page fairway wrote.
    #[arg(long)]
    force: bool,
}

pub fn exec(args: &ReplayArgs) -> Result<ExitCode> {
    let dir = &args.dir;
    if manifest_command(dir).as_deref() != Some(OutputKind::Run.command()) {
        bail!(
            "{} is not a run's output folder (its manifest.json does not say `\"command\": \"run\"`)",
            dir.display()
        );
    }
    let manifest_path = dir.join("manifest.json");
    let manifest: serde_json::Value = serde_json::from_slice(
        &std::fs::read(&manifest_path)
            .with_context(|| format!("cannot read {}", manifest_path.display()))?,
    )
    .with_context(|| format!("{} is not JSON", manifest_path.display()))?;
    let source = manifest["source"].as_str().unwrap_or_default();
    let overrides: Vec<String> = manifest["overrides"]
        .as_array()
        .map(|a| {
            a.iter()
                .filter_map(|v| v.as_str().map(String::from))
                .collect()
        })
        .unwrap_or_default();
    let path = (source != DEFAULT_SCENARIO_SOURCE).then(|| PathBuf::from(source));
    let (scenario, _) = scenario::load(path.as_deref(), &overrides)
        .with_context(|| format!("cannot load the run's scenario again from {source}"))?;
    if serde_json::to_value(&scenario)? != manifest["scenario"] {
        bail!(
            "{source} no longer resolves to the scenario of the run in {} (the file or this \
             version of fairway changed): run it again with `fairway run … --replay`",
            dir.display()
        );
    }
    let bar = progress_bar(scenario.steps(), "steps");
    let (out, frames) = run_with_replay(&scenario, Some(args.replay_interval_s), &mut |done, _| {
        bar.set_position(done)
    });
    bar.finish_and_clear();
    let html = replay_page(&scenario, &out, &frames, args.replay_interval_s);
    let path = dir.join(REPLAY_PAGE);
    if write_own_file(&path, html.as_bytes(), is_replay_page, args.force)? {
        eprintln!("replaced {}, which fairway had not written", path.display());
    }
    sayln!("written {}", path.display());
    Ok(ExitCode::SUCCESS)
}
