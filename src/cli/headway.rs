//! `fairway headway`.

use std::process::ExitCode;

use anyhow::Result;
use clap::Args;
use fairway::report::headway_table::render;
use fairway::study::headway::headway_row;

use super::{positive, print_json};

#[derive(Debug, Args)]
pub struct HeadwayArgs {
    /// Ship length(s), m; a comma-separated list is allowed.
    #[arg(long = "lpp", value_name = "M", value_delimiter = ',', default_value = "12.5,25,50,100,200", allow_negative_numbers = true, value_parser = positive)]
    lpp_m: Vec<f64>,
    /// Leader–follower pairs per length.
    #[arg(long, default_value_t = 2000)]
    samples: usize,
    /// Seed of the particulars.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

pub fn exec(args: &HeadwayArgs) -> Result<ExitCode> {
    anyhow::ensure!(args.samples > 0, "--samples must be at least 1");
    let rows: Vec<_> = args
        .lpp_m
        .iter()
        .map(|&l| headway_row(l, args.samples, args.seed))
        .collect();
    if args.json {
        print_json(&rows)?;
    } else {
        print!("{}", render(&rows, args.samples));
    }
    Ok(ExitCode::SUCCESS)
}
