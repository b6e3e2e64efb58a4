//! `fairway headway`.

use std::process::ExitCode;

use anyhow::Result;
use clap::Args;
use fairway::model::domain;
use fairway::report::headway_table::render;
use fairway::study::headway::{check_length, headway_row};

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
    anyhow::ensure!(
        (1..=domain::MAX_HEADWAY_SAMPLES).contains(&args.samples),
        "--samples must be from 1 to {}, got {}",
        domain::MAX_HEADWAY_SAMPLES,
        args.samples
    );
    for &lpp_m in &args.lpp_m {
        domain::LPP_M
            .check(lpp_m)
            .map_err(|message| anyhow::anyhow!("--lpp {message}"))?;
        check_length(lpp_m).map_err(|message| anyhow::anyhow!("--lpp {lpp_m}: {message}"))?;
    }
    let rows: Vec<_> = args
        .lpp_m
        .iter()
        .map(|&l| headway_row(l, args.samples, args.seed))
        .collect();
    if args.json {
        print_json(&rows)?;
    } else {
        say!("{}", render(&rows, args.samples));
    }
    Ok(ExitCode::SUCCESS)
}
