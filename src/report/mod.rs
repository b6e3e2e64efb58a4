//! Human-readable renderings. Pure: each function returns text or bytes, and
//! the output layer or the binary decides where they go.

pub mod capacity_table;
pub mod design_table;
pub mod headway_table;
pub mod heatmap;
pub mod number;
pub mod observe_table;
pub mod plots;
pub mod replay_html;
pub mod run_summary;
pub mod snapshot_svg;
pub mod sweep_table;
pub mod traffic_plots;
pub mod wind_plot;
pub mod wind_table;
