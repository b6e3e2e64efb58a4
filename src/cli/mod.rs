//! Argument plumbing, one file per subcommand (in cargo's style): each
//! holds its arguments and one `exec` that calls the library and prints.
//! Standard output goes through [`say!`] and [`sayln!`], so that a closed
//! pipe (`fairway run | head -1`) ends the command quietly.

#[macro_use]
mod stdout;

mod args;
pub mod capacity;
mod command;
pub mod fit;
pub mod headway;
pub mod manoeuvre;
pub mod observe;
mod progress;
pub mod replay;
pub mod rudder;
pub mod run;
pub mod sweep;
pub mod wind;

pub use args::{finite, non_negative, positive, within};
pub use command::{Cli, Command};
pub use progress::{progress_bar, reading};
pub use stdout::{ClosedPipe, print_json, write_stdout};
