//! `fairway wind`.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;
use clap::Args;
use fairway::model::wind::{Method, SeTerm, ShipType};
use fairway::output::store::write_own_file;
use fairway::report::{wind_plot, wind_table};
use fairway::study::wind::{all_methods, curve, parse_angles};

use super::print_json;

#[derive(Debug, Args)]
pub struct WindArgs {
    /// Ship type (Table 6): ferry, cargo-midship-loaded, …, trawler, tug.
    #[arg(long = "ship-type", value_parser = ship_type)]
    ship_type: ShipType,
    /// Method.
    #[arg(long, value_enum, default_value_t = Method::UedaAbsmax)]
    method: Method,
    /// SE term of Isherwood's regression.
    #[arg(long, value_enum, default_value_t = SeTerm::AbsMax)]
    se: SeTerm,
    /// Angles, degrees: START:END:STEP or a comma-separated list.
    #[arg(long, default_value = "0:180:10", value_parser = angles)]
    angles: Angles,
    /// Print JSON (a list of {angle_deg, cx, cy, cn}).
    #[arg(long, conflicts_with = "csv")]
    json: bool,
    /// Print CSV.
    #[arg(long)]
    csv: bool,
    /// Also write an SVG plot of every method side by side.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// Replace --plot even if the file there was not written by fairway.
    #[arg(long)]
    force: bool,
}

/// The parsed `--angles` (a newtype, so that clap takes it as one value).
#[derive(Debug, Clone)]
struct Angles(Vec<f64>);

fn angles(text: &str) -> Result<Angles, String> {
    parse_angles(text).map(Angles)
}

fn ship_type(text: &str) -> Result<ShipType, String> {
    ShipType::from_key(text).ok_or_else(|| {
        let keys: Vec<&str> = ShipType::ALL.iter().map(|t| t.key()).collect();
        format!(
            "`{text}` is not a ship type; use one of {}",
            keys.join(", ")
        )
    })
}

pub fn exec(args: &WindArgs) -> Result<ExitCode> {
    let values = curve(args.ship_type, args.method, args.se, &args.angles.0);
    if let Some(path) = &args.plot {
        let title = format!("Wind-force coefficients: {}", args.ship_type.key());
        let svg = wind_plot::render(&title, &all_methods(args.ship_type, args.se))
            .map_err(|e| anyhow::anyhow!(e))?;
        if write_own_file(path, svg.as_bytes(), wind_plot::is_wind_plot, args.force)? {
            eprintln!("replaced {}, which fairway had not written", path.display());
        }
    }
    if args.json {
        print_json(&values)?;
    } else if args.csv {
        say!("{}", wind_table::csv_text(&values)?);
    } else {
        say!(
            "{}",
            wind_table::render(args.ship_type, args.method, &values)
        );
    }
    Ok(ExitCode::SUCCESS)
}
