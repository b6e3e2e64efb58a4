//! `fairway observe`.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::Args;
use fairway::geometry::lonlat::{MAX_BYTES, read_area};
use fairway::observe::Class;
use fairway::observe::ais::ShipType;
use fairway::observe::analysis::{AnalysisOptions, analyse};
use fairway::observe::estimate::Estimator;
use fairway::observe::resample::AisOptions;
use fairway::output::kind::OutputKind;
use fairway::output::observe_files::observe_files;
use fairway::output::store::{check_target, write_folder};
use fairway::report::observe_table::render;

use super::{print_json, reading, within};
use fairway::model::domain;

/// How an AIS file is read: shared by `observe` and `fit`.
#[derive(Debug, Args)]
pub struct AisArgs {
    /// Sample every track at the multiples of this many seconds (AIS input).
    #[arg(long = "sample-s", default_value_t = 30.0, allow_negative_numbers = true, value_parser = |t: &str| within(t, domain::AIS_SAMPLE_S))]
    sample_s: f64,
    /// Never interpolate across a gap between reports longer than this, s (AIS input).
    #[arg(long = "max-gap-s", default_value_t = 180.0, allow_negative_numbers = true, value_parser = |t: &str| within(t, domain::AIS_MAX_GAP_S))]
    max_gap_s: f64,
    /// Keep only reports inside this GeoJSON Polygon or MultiPolygon (lon/lat; AIS input).
    #[arg(long, value_name = "FILE.geojson")]
    area: Option<PathBuf>,
    /// Keep only reports at or above this speed over ground, kn (AIS input; 0 keeps all).
    #[arg(long = "min-sog-kn", default_value_t = 2.0, allow_negative_numbers = true, value_parser = |t: &str| within(t, domain::AIS_MIN_SOG_KN))]
    min_sog_kn: f64,
    /// Keep only ships of these types, comma-separated: cargo, tanker, passenger, fishing,
    /// tug, pleasure, high_speed, other, unknown (AIS input).
    #[arg(long = "ship-type", value_delimiter = ',', value_name = "TYPE,…")]
    ship_type: Option<Vec<ShipType>>,
}

impl AisArgs {
    /// The options, with the area read.
    pub fn options(&self) -> Result<AisOptions> {
        let area = match &self.area {
            None => None,
            Some(path) => Some(read_area_file(path)?),
        };
        Ok(AisOptions {
            sample_s: self.sample_s,
            max_gap_s: self.max_gap_s,
            area,
            min_sog_kn: self.min_sog_kn,
            lpp_class: None,
            ship_types: self.ship_type.clone(),
        })
    }
}

fn read_area_file(path: &Path) -> Result<geo::MultiPolygon<f64>> {
    let size = std::fs::metadata(path)
        .with_context(|| format!("cannot read {}", path.display()))?
        .len();
    if size > MAX_BYTES {
        anyhow::bail!(
            "{}: {size} bytes, more than the {MAX_BYTES} an area may have",
            path.display()
        );
    }
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    read_area(&text).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))
}

#[derive(Debug, Args)]
pub struct ObserveArgs {
    /// A run's output folder (its relative_positions.csv), a track CSV, or an AIS file
    /// (MarineCadastre or DMA CSV; plain, .gz or .zst).
    input: PathBuf,
    /// Write density.csv and heatmap.{svg,png} here.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Bootstrap seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The estimator of r and s: the most likely hole, or the line of maximum density.
    #[arg(long, value_enum, default_value_t = Estimator::Hole)]
    estimator: Estimator,
    /// Keep pairs whose follower and leader Lpp (m) lie in MIN:MAX.
    #[arg(long = "lpp-class", value_name = "MIN:MAX")]
    lpp_class: Option<Class>,
    /// Keep pairs whose follower and leader speeds (kn) lie in MIN:MAX (track and AIS input).
    #[arg(long = "speed-class", value_name = "MIN:MAX")]
    speed_class: Option<Class>,
    #[command(flatten)]
    ais: AisArgs,
    /// Print JSON.
    #[arg(long)]
    json: bool,
    /// Replace --out even if it holds files that are not an observation's own output.
    #[arg(long)]
    force: bool,
}

pub fn exec(args: &ObserveArgs) -> Result<ExitCode> {
    if let Some(dir) = &args.out {
        check_target(dir, OutputKind::Observe, args.force)?;
    }
    let options = AnalysisOptions {
        lpp_class: args.lpp_class,
        speed_class: args.speed_class,
        estimator: args.estimator,
        seed: args.seed,
        ais: args.ais.options()?,
    };
    let analysis = reading(|progress| analyse(&args.input, &options, progress));
    let analysis = analysis?;
    if let Some(dir) = &args.out {
        let input = args.input.display().to_string();
        let files = observe_files(&analysis, &input, args.seed).map_err(|e| anyhow::anyhow!(e))?;
        let replaced = write_folder(dir, OutputKind::Observe, &files, args.force)?;
        if let Some(note) = replaced.note(dir) {
            eprintln!("{note}");
        }
    }
    if args.json {
        // Through a JSON value, whose keys are sorted.
        print_json(&serde_json::to_value(&analysis)?)?;
    } else {
        say!("{}", render(&analysis));
    }
    Ok(ExitCode::SUCCESS)
}
