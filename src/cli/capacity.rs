//! `fairway capacity`.

use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::Args;
use fairway::model::domain;
use fairway::model::traffic::blocking::BlockingParams;
use fairway::model::traffic::theory::{CapacityCase, CapacityTheory};
use fairway::report::capacity_table::{render_case, render_table};

use super::{finite, non_negative, positive, print_json};

#[derive(Debug, Args)]
pub struct CapacityArgs {
    /// Ship length(s) between perpendiculars, m; a comma-separated list is allowed.
    #[arg(long = "lpp", value_name = "M", required = true, value_delimiter = ',', allow_negative_numbers = true, value_parser = positive)]
    lpp_m: Vec<f64>,
    /// Navigable fairway width(s), m; a comma-separated list is allowed.
    #[arg(long = "width", value_name = "M", required = true, value_delimiter = ',', allow_negative_numbers = true, value_parser = positive)]
    width_m: Vec<f64>,
    /// Bow clearance from each bank, m [default: s/2, Appendix III].
    #[arg(long = "bank-clearance", value_name = "M", allow_negative_numbers = true, value_parser = non_negative)]
    bank_clearance_m: Option<f64>,
    /// Group speed, kn [default: the eq. 4 regression speed]; eq. 11 corrects eq. 10.
    #[arg(long = "speed-kn", value_name = "KN", allow_negative_numbers = true, value_parser = positive)]
    speed_kn: Option<f64>,
    /// Speed exponent k = ∂log r/∂σ, so that r = r^co (V/V^co)^k.
    #[arg(long = "speed-exponent", value_name = "K", default_value_t = 0.0, allow_negative_numbers = true, value_parser = finite)]
    speed_exponent: f64,
    /// Print JSON (one object, or an array for lists) instead of a table.
    #[arg(long)]
    json: bool,
}

pub fn exec(args: &CapacityArgs) -> Result<ExitCode> {
    let blocking = BlockingParams {
        speed_exponent: args.speed_exponent,
        ..BlockingParams::default()
    };
    let cases = args.lpp_m.len() * args.width_m.len();
    anyhow::ensure!(
        cases <= domain::MAX_CASES,
        "--lpp × --width: {cases} cases; at most {}",
        domain::MAX_CASES
    );
    let mut results = Vec::new();
    for &lpp_m in &args.lpp_m {
        for &width_m in &args.width_m {
            let case = CapacityCase {
                lpp_m,
                width_m,
                bank_clearance_m: args.bank_clearance_m,
                speed_kn: args.speed_kn,
                blocking,
            };
            let theory = CapacityTheory::evaluate(&case)
                .with_context(|| format!("--lpp {lpp_m} --width {width_m}"))?;
            results.push(theory);
        }
    }
    match (args.json, &results[..]) {
        (true, [one]) => print_json(one)?,
        (true, many) => print_json(many)?,
        (false, [one]) => say!("{}", render_case(one)),
        (false, many) => say!("{}", render_table(many)),
    }
    Ok(ExitCode::SUCCESS)
}
