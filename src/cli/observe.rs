//! `fairway observe`.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;
use clap::Args;
use fairway::observe::Class;
use fairway::observe::analysis::analyse;
use fairway::output::observe_files::observe_files;
use fairway::output::store::{OutputKind, check_target, write_folder};
use fairway::report::observe_table::render;

use super::print_json;

#[derive(Debug, Args)]
pub struct ObserveArgs {
    /// A run's output folder (its relative_positions.csv), or a track CSV.
    input: PathBuf,
    /// Write density.csv and heatmap.{svg,png} here.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Bootstrap seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Keep pairs whose follower and leader Lpp (m) lie in MIN:MAX.
    #[arg(long = "lpp-class", value_name = "MIN:MAX")]
    lpp_class: Option<Class>,
    /// Keep pairs whose follower and leader speeds (kn) lie in MIN:MAX (track input only).
    #[arg(long = "speed-class", value_name = "MIN:MAX")]
    speed_class: Option<Class>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
    /// Replace --out even if it holds files that are not an observation output.
    #[arg(long)]
    force: bool,
}

pub fn exec(args: &ObserveArgs) -> Result<ExitCode> {
    if let Some(dir) = &args.out {
        check_target(dir, OutputKind::Observe, args.force)?;
    }
    let analysis = analyse(&args.input, args.lpp_class, args.speed_class, args.seed)?;
    if let Some(dir) = &args.out {
        let input = args.input.display().to_string();
        let files = observe_files(&analysis, &input, args.seed).map_err(|e| anyhow::anyhow!(e))?;
        write_folder(dir, &files)?;
    }
    if args.json {
        // Through a JSON value, whose keys are sorted.
        print_json(&serde_json::to_value(&analysis)?)?;
    } else {
        say!("{}", render(&analysis));
    }
    Ok(ExitCode::SUCCESS)
}
