//! The files of `fairway observe --out DIR`: `density.csv`, the heatmap
//! with the fitted half ellipse as SVG and PNG, `manifest.json`, and the
//! ships read (`ships.csv`, AIS and track input: what `fairway fit` reads).

use serde::Serialize;

use super::kind::OutputKind;
use super::store::{NamedFile, with_manifest};
use crate::observe::Class;
use crate::observe::analysis::Analysis;
use crate::observe::density::density_map;
use crate::report::heatmap::heatmap;

/// Every file an observation writes into its folder.
pub const FILES: &[&str] = &[
    "density.csv",
    "heatmap.svg",
    "heatmap.png",
    "manifest.json",
    "ships.csv",
];

/// What produced an observation folder: for `manifest.json`.
/// [`with_manifest`] adds the list of the folder's files.
#[derive(Debug, Clone, Serialize)]
pub struct ObserveManifest<'a> {
    /// The command that wrote the folder: `observe`.
    pub command: OutputKind,
    /// Crate version.
    pub crate_version: &'static str,
    /// The input analysed.
    pub input: &'a str,
    /// The bootstrap seed.
    pub seed: u64,
    /// The length class, if any.
    pub lpp_class: Option<Class>,
    /// The speed class, if any.
    pub speed_class: Option<Class>,
    /// Pairs kept.
    pub pairs: usize,
}

/// The files of one analysis of `input` with bootstrap seed `seed`.
pub fn observe_files(
    a: &Analysis,
    input: &str,
    seed: u64,
) -> Result<Vec<NamedFile>, Box<dyn std::error::Error + Send + Sync>> {
    let cells = density_map(&a.pairs);
    let mut writer = csv::Writer::from_writer(Vec::new());
    for c in &cells {
        writer.serialize(c)?;
    }
    let density = writer.into_inner().map_err(|e| e.to_string())?;
    let title = format!("{} follower–leader pairs", a.pairs.len());
    let (svg, png) = heatmap(&cells, a.ellipse_in_lengths(), &title)?;
    let manifest = ObserveManifest {
        command: OutputKind::Observe,
        crate_version: env!("CARGO_PKG_VERSION"),
        input,
        seed,
        lpp_class: a.lpp_class,
        speed_class: a.speed_class,
        pairs: a.pairs.len(),
    };
    let mut files = vec![
        ("density.csv", density),
        ("heatmap.svg", svg),
        ("heatmap.png", png),
    ];
    if let Some(ships) = &a.ship_list {
        let mut writer = csv::Writer::from_writer(Vec::new());
        for ship in ships {
            writer.serialize(ship)?;
        }
        files.push(("ships.csv", writer.into_inner().map_err(|e| e.to_string())?));
    }
    Ok(with_manifest(files, &manifest)?)
}
