//! The files of `fairway observe --out DIR`: `density.csv` and the heatmap
//! with the fitted half ellipse, as SVG and PNG.

use super::store::NamedFile;
use crate::observe::analysis::Analysis;
use crate::observe::density::density_map;
use crate::report::heatmap::heatmap;

/// The files of one analysis.
pub fn observe_files(
    a: &Analysis,
) -> Result<Vec<NamedFile>, Box<dyn std::error::Error + Send + Sync>> {
    let cells = density_map(&a.pairs);
    let mut writer = csv::Writer::from_writer(Vec::new());
    for c in &cells {
        writer.serialize(c)?;
    }
    let density = writer.into_inner().map_err(|e| e.to_string())?;
    let title = format!("{} follower–leader pairs", a.pairs.len());
    let (svg, png) = heatmap(&cells, a.ellipse_in_lengths(), &title)?;
    Ok(vec![
        ("density.csv", density),
        ("heatmap.svg", svg),
        ("heatmap.png", png),
    ])
}
