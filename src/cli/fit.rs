//! `fairway fit`.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;
use clap::Args;
use fairway::observe::Class;
use fairway::observe::analysis::read_ships;
use fairway::observe::fit::fit;
use fairway::output::fit_files::fit_files;
use fairway::output::kind::OutputKind;
use fairway::output::store::{check_target, write_folder};
use fairway::report::observe_table::render_fit;

use super::observe::AisArgs;
use super::{print_json, reading};

#[derive(Debug, Args)]
pub struct FitArgs {
    /// An AIS file (MarineCadastre or DMA; plain, .gz or .zst), a track CSV, or a folder
    /// with a ships.csv (of `fairway observe --out`, or of a run).
    input: PathBuf,
    /// Also write fleet.toml, fit.json and manifest.json here.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Keep ships whose Lpp (m) lies in MIN:MAX.
    #[arg(long = "lpp-class", value_name = "MIN:MAX")]
    lpp_class: Option<Class>,
    #[command(flatten)]
    ais: AisArgs,
    /// Print JSON.
    #[arg(long)]
    json: bool,
    /// Replace --out even if it holds files that are not a fit's own output.
    #[arg(long)]
    force: bool,
}

pub fn exec(args: &FitArgs) -> Result<ExitCode> {
    if let Some(dir) = &args.out {
        check_target(dir, OutputKind::Fit, args.force)?;
    }
    let mut options = args.ais.options()?;
    options.lpp_class = args.lpp_class;
    let ships = reading(|progress| read_ships(&args.input, &options, progress));
    let mut ships = ships?;
    if let Some(class) = args.lpp_class {
        ships.retain(|s| class.contains(s.lpp_m));
    }
    let input = args.input.display().to_string();
    let fleet = fit(&ships, &input).map_err(|e| anyhow::anyhow!("{input}: {e}"))?;
    if let Some(dir) = &args.out {
        let replaced = write_folder(
            dir,
            OutputKind::Fit,
            &fit_files(&fleet, &input)?,
            args.force,
        )?;
        if let Some(note) = replaced.note(dir) {
            eprintln!("{note}");
        }
    }
    if args.json {
        print_json(&fleet)?;
    } else {
        say!("{}", render_fit(&fleet));
    }
    Ok(ExitCode::SUCCESS)
}
