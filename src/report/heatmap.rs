//! The relative-position heatmap of `fairway observe` (Fujii's Fig. 8),
//! with the fitted half ellipse overlaid, as SVG and PNG.

use plotters::prelude::*;

use crate::observe::density::{CELL_LPP, Cell};

type PlotResult<T> = Result<T, Box<dyn std::error::Error + Send + Sync>>;

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    cells: &[Cell],
    ellipse_lpp: Option<(f64, f64)>,
    title: &str,
) -> PlotResult<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let max = cells.iter().map(|c| c.count).max().unwrap_or(1).max(1) as f64;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(-10.0..10.0, -20.0..0.0)?;
    chart
        .configure_mesh()
        .x_desc("η, across the leader's course (leader lengths, + to port)")
        .y_desc("ξ, along it (leader lengths; leader's bow at 0)")
        .disable_mesh()
        .draw()?;
    chart.draw_series(cells.iter().filter(|c| c.count > 0).map(|c| {
        let f = (c.count as f64 / max).sqrt();
        let shade = (255.0 * (1.0 - f)) as u8;
        let h = CELL_LPP / 2.0;
        Rectangle::new(
            [(c.eta_lpp - h, c.xi_lpp - h), (c.eta_lpp + h, c.xi_lpp + h)],
            RGBColor(shade, shade, 255).filled(),
        )
    }))?;
    // Significance marks: a dot in cells above, a ring in cells below the
    // expected count.
    chart.draw_series(
        cells
            .iter()
            .filter(|c| c.mark == "high")
            .map(|c| Circle::new((c.eta_lpp, c.xi_lpp), 2, BLACK.filled())),
    )?;
    chart.draw_series(cells.iter().filter(|c| c.mark == "low").map(|c| {
        Circle::new(
            (c.eta_lpp, c.xi_lpp),
            2,
            RGBColor(120, 120, 120).stroke_width(1),
        )
    }))?;
    if let Some((r, s)) = ellipse_lpp {
        let curve: Vec<(f64, f64)> = (0..=180)
            .map(|k| {
                let t = std::f64::consts::PI * k as f64 / 180.0;
                (s * t.cos(), -r * t.sin())
            })
            .collect();
        chart
            .draw_series(LineSeries::new(curve, RED.stroke_width(2)))?
            .label(format!("fitted half ellipse r = {r:.2}, s = {s:.2} Lpp"))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], RED.stroke_width(2)));
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()?;
    }
    root.present()?;
    Ok(())
}

/// The heatmap as (SVG, PNG) bytes; `ellipse_lpp` is `(r, s)` in leader lengths.
pub fn heatmap(
    cells: &[Cell],
    ellipse_lpp: Option<(f64, f64)>,
    title: &str,
) -> PlotResult<(Vec<u8>, Vec<u8>)> {
    super::plots::register_font();
    let mut svg = String::new();
    draw(
        SVGBackend::with_string(&mut svg, (800, 900)).into_drawing_area(),
        cells,
        ellipse_lpp,
        title,
    )?;
    let png = super::plots::png_of((800, 900), &|root| draw(root, cells, ellipse_lpp, title))?;
    Ok((svg.into_bytes(), png))
}
