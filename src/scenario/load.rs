//! Loading a scenario: its file read (bounded in size) with the side files
//! it names, the `--set` overrides applied to its text, and only then
//! parsed; and the estimate of a run's work, refused above the limit
//! unless asked for.

use super::side_files::SideFiles;
use super::{Scenario, ScenarioError, overrides, resolve};

/// The built-in default scenario: the Keihin canal, 250 m wide, 25 m ships.
pub const DEFAULT_SCENARIO_TOML: &str = include_str!("../../scenarios/keihin-canal.toml");
/// The name used for the built-in default in messages.
pub const DEFAULT_SCENARIO_SOURCE: &str = "scenarios/keihin-canal.toml (built in)";

/// Why a scenario could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// The file could not be read.
    #[error("cannot read scenario {path}")]
    Read {
        /// The file.
        path: String,
        /// The cause.
        #[source]
        source: std::io::Error,
    },
    /// The file is larger than any scenario.
    #[error(
        "{path} is larger than {} MiB: not a scenario file (scenarios are a few kilobytes)",
        MAX_SCENARIO_BYTES / (1024 * 1024)
    )]
    TooLarge {
        /// The file.
        path: String,
    },
    /// An override is malformed.
    #[error(transparent)]
    Override(#[from] overrides::OverrideError),
    /// The scenario is invalid.
    #[error(transparent)]
    Invalid(#[from] ScenarioError),
}

/// Largest scenario file read, bytes: scenarios are a few kilobytes, and a
/// device such as `/dev/zero` never ends.
pub const MAX_SCENARIO_BYTES: u64 = 4 * 1024 * 1024;

/// Reads a scenario file's text (at most [`MAX_SCENARIO_BYTES`]), with its
/// name for messages.
pub fn read(path: &std::path::Path) -> Result<(String, String), LoadError> {
    use std::io::Read;
    let name = path.display().to_string();
    let failed = |source| LoadError::Read {
        path: name.clone(),
        source,
    };
    let mut text = String::new();
    std::fs::File::open(path)
        .map_err(failed)?
        .take(MAX_SCENARIO_BYTES + 1)
        .read_to_string(&mut text)
        .map_err(failed)?;
    if text.len() as u64 > MAX_SCENARIO_BYTES {
        return Err(LoadError::TooLarge { path: name });
    }
    Ok((name, text))
}

/// Reads the scenario at `path` (the built-in default when `None`), applies
/// the `--set` overrides to its text, and only then validates it, so that
/// an override can repair a bad value in the file. Errors point at the
/// override that gave the bad value, or else at the file's lines (named
/// "… with --set …" when there are overrides). Returns
/// the scenario with its source name.
pub fn load(
    path: Option<&std::path::Path>,
    sets: &[String],
) -> Result<(Scenario, String), LoadError> {
    let (source, text) = match path {
        Some(path) => read(path)?,
        None => (
            DEFAULT_SCENARIO_SOURCE.to_string(),
            DEFAULT_SCENARIO_TOML.to_string(),
        ),
    };
    Ok((load_text(&source, &text, sets)?, source))
}

/// [`load`] of a scenario `text` read from `source` (its side files beside
/// it): the `--set` overrides applied to the text, then validated, errors
/// pointing at the override that gave the bad value.
pub fn load_text(source: &str, text: &str, sets: &[String]) -> Result<Scenario, LoadError> {
    if sets.is_empty() {
        let files = SideFiles::beside(source, text);
        return Ok(resolve::parse_with(source, text, &files)?);
    }
    let edited = match overrides::apply(text, sets) {
        Ok(edited) => edited,
        // A file that is not TOML at all: report it against the file.
        Err(e) => {
            return Err(
                resolve::parse_with(source, text, &SideFiles::beside(source, text))
                    .err()
                    .map_or(e.into(), Into::into),
            );
        }
    };
    let with_sets = format!("{source} with --set {}", sets.join(" --set "));
    let files = SideFiles::beside(source, &edited);
    let scenario = resolve::parse_with(&with_sets, &edited, &files)
        .map_err(|e| e.placed_after_overrides(source, text, sets))?;
    Ok(scenario)
}

/// A run (or a sweep) estimated to take longer than a laptop user would
/// expect, refused unless asked to go on.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "{what} would take about {ship_updates:.1e} ship-updates (about {minutes:.0} min on one core \
     at 10 M/s), more than the limit of {limit:.0e}; pass --allow-long to run it anyway"
)]
pub struct TooLong {
    /// What would run.
    pub what: String,
    /// Its estimated ship-updates.
    pub ship_updates: f64,
    /// The same in minutes at 10 M ship-updates/s.
    pub minutes: f64,
    /// The limit.
    pub limit: f64,
}

/// Refuses `ship_updates` of work above
/// [`crate::model::domain::MAX_SHIP_UPDATES`] unless `allow_long`.
///
/// ```
/// use fairway::scenario::check_work;
/// assert!(check_work("run", 1e9, false).is_ok());
/// assert!(check_work("run", 1e12, false).is_err());
/// assert!(check_work("run", 1e12, true).is_ok());
/// ```
pub fn check_work(what: &str, ship_updates: f64, allow_long: bool) -> Result<(), TooLong> {
    let limit = crate::model::domain::MAX_SHIP_UPDATES;
    if allow_long || ship_updates <= limit {
        return Ok(());
    }
    Err(TooLong {
        what: what.to_string(),
        ship_updates,
        minutes: ship_updates / 1e7 / 60.0,
        limit,
    })
}
