//! The command line: one subcommand per file of `cli/`.

use clap::{Parser, Subcommand};

use super::{capacity, fit, headway, manoeuvre, observe, replay, rudder, run, sweep, wind};

/// Ship traffic capacity of fairways, after Fujii's blocking-area model.
#[derive(Debug, Parser)]
#[command(name = "fairway", version, about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Theoretical capacity: eq. 10, strip packing, lanes and headways.
    Capacity(capacity::CapacityArgs),
    /// Run a scenario to saturated flow and measure it against theory.
    Run(run::RunArgs),
    /// Run a scenario's [sweep]: grid × replicates in parallel, with CIs and plots.
    Sweep(sweep::SweepCmd),
    /// Rudder-area ratio A_R/(L d) by the DNV, Murahashi–Yamada and NK rules.
    Rudder(rudder::RudderArgs),
    /// Turning circle and 10°/10° zig-zag with Nomoto's K–T model.
    Manoeuvre(manoeuvre::ManoeuvreArgs),
    /// Smallest safe headway from emergency manoeuvres, against eq. 14/15 and r.
    Headway(headway::HeadwayArgs),
    /// Wind-force coefficients C_X, C_Y, C_N (Isherwood, Ueda, technical standard).
    Wind(wind::WindArgs),
    /// Relative positions of followers, their density map, and r and s estimated back.
    Observe(observe::ObserveArgs),
    /// Fujii's speed–length regression fitted to observed traffic, and its [fleet] block.
    Fit(fit::FitArgs),
    /// replay.html for a finished run: its scenario run again, on a canvas in a browser.
    Replay(replay::ReplayArgs),
}
