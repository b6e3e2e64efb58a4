//! `fairway wind --plot`: C_X, C_Y and C_N against the wind angle, the
//! methods side by side, as in the paper's figures.

use plotters::prelude::*;

use crate::model::wind::Coefficients;

const COLOURS: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
];

/// A panel: its title and the coefficient it shows.
type Panel = (&'static str, fn(&Coefficients) -> f64);

/// An SVG of the coefficients of each `(method, values)` series.
pub fn render(
    title: &str,
    series: &[(String, Vec<Coefficients>)],
) -> Result<String, Box<dyn std::error::Error + Send + Sync>> {
    // plotters measures text with the registered font even for SVG.
    super::plots::register_font();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1500, 520)).into_drawing_area();
        root.fill(&WHITE)?;
        let root = root.titled(title, ("sans-serif", 20))?;
        let panels = root.split_evenly((1, 3));
        let pick: [Panel; 3] = [("C_X", |c| c.cx), ("C_Y", |c| c.cy), ("C_N", |c| c.cn)];
        for (panel, (name, get)) in panels.iter().zip(pick) {
            let values = series.iter().flat_map(|(_, v)| v.iter().map(get));
            let (lo, hi) = values.fold((0.0f64, 0.0f64), |(l, h), v| (l.min(v), h.max(v)));
            let pad = 0.1 * (hi - lo).max(0.05);
            let mut chart = ChartBuilder::on(panel)
                .caption(name, ("sans-serif", 18))
                .margin(10)
                .x_label_area_size(36)
                .y_label_area_size(50)
                .build_cartesian_2d(0.0..180.0, (lo - pad)..(hi + pad))?;
            chart
                .configure_mesh()
                .x_desc("relative wind angle θ (deg)")
                .x_labels(10)
                .draw()?;
            for (k, (label, values)) in series.iter().enumerate() {
                let colour = COLOURS[k % COLOURS.len()];
                chart
                    .draw_series(LineSeries::new(
                        values.iter().map(|c| (c.angle_deg, get(c))),
                        colour.stroke_width(2),
                    ))?
                    .label(label.clone())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(2))
                    });
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .draw()?;
        }
        root.present()?;
    }
    Ok(format!("{MARKER}\n{svg}"))
}

/// The first line of every wind plot, so that a later `--plot` to the same
/// path knows the file is fairway's to replace.
pub const MARKER: &str = "<!-- fairway wind plot -->";

/// Whether `bytes` are a wind plot this command wrote.
pub fn is_wind_plot(bytes: &[u8]) -> bool {
    bytes.starts_with(MARKER.as_bytes())
}
