//! The `fairway` command line: it parses arguments and dispatches to one
//! subcommand in [`cli`]; all science, logic and rendering live in the
//! library.

mod cli;

use std::process::ExitCode;

use clap::Parser;

use cli::{Cli, Command};

fn run() -> anyhow::Result<ExitCode> {
    match Cli::parse().command {
        Command::Capacity(args) => cli::capacity::exec(&args),
        Command::Run(args) => cli::run::exec(&args),
        Command::Sweep(cmd) => cli::sweep::exec(&cmd),
        Command::Rudder(args) => cli::rudder::exec(&args),
        Command::Manoeuvre(args) => cli::manoeuvre::exec(&args),
        Command::Headway(args) => cli::headway::exec(&args),
        Command::Wind(args) => cli::wind::exec(&args),
        Command::Observe(args) => cli::observe::exec(&args),
        Command::Fit(args) => cli::fit::exec(&args),
        Command::Replay(args) => cli::replay::exec(&args),
    }
}

fn main() -> ExitCode {
    match run() {
        Ok(code) => code,
        Err(error) if error.is::<cli::ClosedPipe>() => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error:#}");
            ExitCode::from(2)
        }
    }
}
