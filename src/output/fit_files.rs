//! The files of `fairway fit --out DIR`: `fleet.toml` (the `[fleet]`
//! block), `fit.json` (the whole fit) and `manifest.json`.

use serde::Serialize;

use super::kind::OutputKind;
use super::store::{NamedFile, with_manifest};
use crate::observe::fit::FleetFit;

/// Every file a fit writes into its folder.
pub const FILES: &[&str] = &["fleet.toml", "fit.json", "manifest.json"];

/// What produced a fit folder: for `manifest.json`.
/// [`with_manifest`] adds the list of the folder's files.
#[derive(Debug, Clone, Serialize)]
pub struct FitManifest<'a> {
    /// The command that wrote the folder: `fit`.
    pub command: OutputKind,
    /// Crate version.
    pub crate_version: &'static str,
    /// The input fitted.
    pub input: &'a str,
    /// Ships fitted.
    pub ships: usize,
}

/// The files of one fit of `input`.
pub fn fit_files(fit: &FleetFit, input: &str) -> Result<Vec<NamedFile>, serde_json::Error> {
    let manifest = FitManifest {
        command: OutputKind::Fit,
        crate_version: env!("CARGO_PKG_VERSION"),
        input,
        ships: fit.ships,
    };
    let files = vec![
        ("fleet.toml", fit.fleet_toml.clone().into_bytes()),
        ("fit.json", serde_json::to_vec_pretty(fit)?),
    ];
    with_manifest(files, &manifest)
}
