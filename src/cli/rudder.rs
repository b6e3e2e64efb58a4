//! `fairway rudder`.

use std::process::ExitCode;

use anyhow::Result;
use clap::Args;
use fairway::model::domain;
use fairway::report::design_table::render_rudder;
use fairway::study::design::{DEFAULT_GAMMA, RudderReport, hull, nk_inputs, within};

use super::{positive, print_json};

#[derive(Debug, Args)]
pub struct RudderArgs {
    /// Length between perpendiculars, m.
    #[arg(long = "lpp", value_name = "M", allow_negative_numbers = true, value_parser = positive)]
    lpp_m: f64,
    /// Breadth, m.
    #[arg(long = "beam", value_name = "M", allow_negative_numbers = true, value_parser = positive)]
    beam_m: f64,
    /// Full-load draught, m.
    #[arg(long = "draught", value_name = "M", allow_negative_numbers = true, value_parser = positive)]
    draught_m: f64,
    /// Block coefficient C_B, in (0, 1].
    #[arg(long, allow_negative_numbers = true, value_parser = positive)]
    cb: f64,
    /// Flow-straightening coefficient γ of Murahashi–Yamada eq. 2 [assumed 0.5].
    #[arg(long, allow_negative_numbers = true, value_parser = positive)]
    gamma: Option<f64>,
    /// Service speed, kn (NK proposal).
    #[arg(long = "speed-kn", value_name = "KN", allow_negative_numbers = true, value_parser = positive)]
    speed_kn: Option<f64>,
    /// Propeller diameter D, m (NK proposal).
    #[arg(long = "propeller-diameter", value_name = "M", allow_negative_numbers = true, value_parser = positive)]
    propeller_diameter_m: Option<f64>,
    /// Mean height of the movable rudder h, m (NK proposal).
    #[arg(long = "rudder-height", value_name = "M", allow_negative_numbers = true, value_parser = positive)]
    rudder_height_m: Option<f64>,
    /// Rudder aspect ratio Λ (NK proposal).
    #[arg(long = "aspect-ratio", allow_negative_numbers = true, value_parser = positive)]
    aspect_ratio: Option<f64>,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

pub fn exec(args: &RudderArgs) -> Result<ExitCode> {
    let hull = hull(args.lpp_m, args.beam_m, args.draught_m, args.cb)?;
    let nk = nk_inputs(
        args.speed_kn,
        args.propeller_diameter_m,
        args.rudder_height_m,
        args.aspect_ratio,
    )?;
    let gamma = within(
        "--gamma",
        args.gamma.unwrap_or(DEFAULT_GAMMA),
        domain::GAMMA,
    )?;
    let report = RudderReport::new(hull, gamma, nk);
    if args.json {
        print_json(&report)?;
    } else {
        say!("{}", render_rudder(&report));
    }
    Ok(ExitCode::SUCCESS)
}
