//! Argument plumbing, one file per subcommand (in cargo's style): each
//! holds its arguments and one `exec` that calls the library and prints.
//! Standard output goes through [`say!`] and [`sayln!`], so that a closed
//! pipe (`fairway run | head -1`) ends the command quietly.

/// Prints to standard output; a closed pipe ends the command quietly.
macro_rules! say {
    ($($arg:tt)*) => {
        $crate::cli::write_stdout(&format!($($arg)*))?
    };
}

/// [`say!`] with a newline.
macro_rules! sayln {
    () => {
        $crate::cli::write_stdout("\n")?
    };
    ($($arg:tt)*) => {
        $crate::cli::write_stdout(&format!("{}\n", format_args!($($arg)*)))?
    };
}

pub mod capacity;
pub mod fit;
pub mod headway;
pub mod manoeuvre;
pub mod observe;
pub mod replay;
pub mod rudder;
pub mod run;
pub mod sweep;
pub mod wind;

use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};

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

/// A finite number.
pub fn finite(text: &str) -> Result<f64, String> {
    fairway::model::units::parse_finite(text)
}

/// A finite number above 0.
pub fn positive(text: &str) -> Result<f64, String> {
    let value = finite(text)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(format!("`{text}` must be greater than 0"))
    }
}

/// A finite number of 0 or more.
pub fn non_negative(text: &str) -> Result<f64, String> {
    let value = finite(text)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        Err(format!("`{text}` must be 0 or more"))
    }
}

/// A finite number within `bounds`, for a command-line option.
pub fn within(text: &str, bounds: fairway::model::domain::Bounds) -> Result<f64, String> {
    bounds.check(finite(text)?)
}

/// A progress bar over `total` `unit`s (hidden when stderr is no terminal).
pub fn progress_bar(total: u64, unit: &str) -> ProgressBar {
    let bar = ProgressBar::new(total);
    let template = format!("{{spinner}} simulating [{{bar:40}}] {{pos}}/{{len}} {unit} ({{eta}})");
    if let Ok(style) = ProgressStyle::with_template(&template) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

/// Runs `read` with a progress bar over the bytes of the file it reads
/// (`progress(read, total)`), hidden when stderr is no terminal and cleared
/// when it returns.
pub fn reading<T>(read: impl FnOnce(&mut dyn FnMut(u64, u64)) -> T) -> T {
    let bar = ProgressBar::new(0);
    let template = "{spinner} reading [{bar:40}] {bytes}/{total_bytes} ({bytes_per_sec}, {eta})";
    if let Ok(style) = ProgressStyle::with_template(template) {
        bar.set_style(style.progress_chars("=> "));
    }
    let out = read(&mut |done, total| {
        bar.set_length(total);
        bar.set_position(done);
    });
    bar.finish_and_clear();
    out
}

/// Standard output was closed by its reader: not an error to report.
#[derive(Debug, thiserror::Error)]
#[error("standard output closed")]
pub struct ClosedPipe;

/// Writes `text` to standard output, flushing it; a closed pipe becomes
/// [`ClosedPipe`], which `main` turns into a quiet exit.
pub fn write_stdout(text: &str) -> anyhow::Result<()> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Err(ClosedPipe.into()),
        other => Ok(other?),
    }
}

/// Prints `value` as pretty JSON.
pub fn print_json<T: serde::Serialize + ?Sized>(value: &T) -> anyhow::Result<()> {
    sayln!("{}", serde_json::to_string_pretty(value)?);
    Ok(())
}
