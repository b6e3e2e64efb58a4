//! `fairway manoeuvre`.

use std::process::ExitCode;

use anyhow::Result;
use clap::Args;
use fairway::report::design_table::render_manoeuvre;
use fairway::study::design::{ManoeuvreReport, indices};

use super::{finite, positive, print_json};

#[derive(Debug, Args)]
pub struct ManoeuvreArgs {
    /// Length between perpendiculars, m.
    #[arg(long = "lpp", value_name = "M", allow_negative_numbers = true, value_parser = positive)]
    lpp_m: f64,
    /// Non-dimensional gain K′ [default: fitted to Fujii's Table 2].
    #[arg(long = "k-prime", allow_negative_numbers = true, value_parser = positive)]
    k_prime: Option<f64>,
    /// Non-dimensional lag T′ [default: fitted to Fujii's Table 2].
    #[arg(long = "t-prime", allow_negative_numbers = true, value_parser = positive)]
    t_prime: Option<f64>,
    /// Speed, kn [default: eq. 4].
    #[arg(long = "speed-kn", value_name = "KN", allow_negative_numbers = true, value_parser = positive)]
    speed_kn: Option<f64>,
    /// Turning-circle rudder angle, degrees, in (0, 45].
    #[arg(long = "rudder-deg", default_value_t = 35.0, allow_negative_numbers = true, value_parser = finite)]
    rudder_deg: f64,
    /// Follow a bend of this lane radius, m, with the autopilot: the width
    /// the track sweeps and the rudder it takes.
    #[arg(long = "bend-radius-m", value_name = "M", allow_negative_numbers = true, value_parser = positive)]
    bend_radius_m: Option<f64>,
    /// The bend's turn, degrees (positive to port), with --bend-radius-m.
    #[arg(long = "turn-deg", default_value_t = 30.0, allow_negative_numbers = true, value_parser = finite)]
    turn_deg: f64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

pub fn exec(args: &ManoeuvreArgs) -> Result<ExitCode> {
    let indices = indices(args.k_prime, args.t_prime)?;
    let report = ManoeuvreReport::new(
        args.lpp_m,
        indices,
        args.speed_kn,
        args.rudder_deg,
        args.bend_radius_m.map(|r| (r, args.turn_deg)),
    )?;
    if args.json {
        print_json(&report)?;
    } else {
        say!("{}", render_manoeuvre(&report));
    }
    Ok(ExitCode::SUCCESS)
}
