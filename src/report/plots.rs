//! Sweep plots, as SVG and PNG (plotters): capacity against width and
//! against bend radius with CI bands and the theories overlaid, and the
//! packing number against `W/s` with its references; and the drawing
//! helpers that [`super::traffic_plots`] shares. The PNG text uses the
//! embedded DejaVu Sans, so no system font is needed.

use std::error::Error;
use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use crate::model::traffic::blocking::BlockingArea;
use crate::model::traffic::packing::{
    HEX_PACKING_NUMBER, LANE_PACKING_NUMBER, RSA_JAMMING_FRACTION, packing_number_from_fraction,
};
use crate::model::traffic::strip::strip_packing;
use crate::model::traffic::theory::{CapacityCase, CapacityTheory};
use crate::scenario::Scenario;

/// Picture size, px.
pub(super) const SIZE_PX: (u32, u32) = (1400, 1000);

/// The series colours, in order.
pub(super) const COLOURS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

pub(super) type PlotResult<T> = Result<T, Box<dyn Error + Send + Sync>>;

/// One measured point: x, mean, CI low, CI high.
pub type Point = (f64, f64, f64, f64);

/// A measured curve: one combination of the non-width axes.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Reference ship length, m (for the theory curves).
    pub lpp_m: f64,
    /// Colour index: one colour per ship length.
    pub colour: usize,
    /// Line style: 0 solid, then dashes of growing length, one per
    /// combination of the other axes.
    pub style: usize,
    /// Points in increasing x.
    pub points: Vec<Point>,
}

/// Draws one measured curve in its colour and style, with its legend entry.
pub(super) fn draw_curve<DB: DrawingBackend, X, Y>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<X, Y>>,
    s: &Series,
) -> PlotResult<()>
where
    DB::ErrorType: 'static,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let colour = COLOURS[s.colour % COLOURS.len()];
    let style = colour.stroke_width(2);
    let points: Vec<(f64, f64)> = s.points.iter().map(|p| (p.0, p.1)).collect();
    let dash = 4 + 4 * s.style as u32;
    if s.style == 0 {
        chart
            .draw_series(LineSeries::new(points, style))?
            .label(s.label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
    } else {
        chart
            .draw_series(DashedLineSeries::new(points, dash, 4, style))?
            .label(s.label.clone())
            .legend(move |(x, y)| {
                DashedPathElement::new(vec![(x, y), (x + 24, y)], dash.min(8), 3, style)
            });
    }
    chart.draw_series(
        s.points
            .iter()
            .map(|p| Circle::new((p.0, p.1), 3, colour.filled())),
    )?;
    Ok(())
}

pub(crate) fn register_font() {
    static REGISTERED: OnceLock<()> = OnceLock::new();
    REGISTERED.get_or_init(|| {
        let bytes: &'static [u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
        // A failure leaves text undrawn in PNGs; the SVGs need no font.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, bytes);
    });
}

pub(super) fn svg_and_png(
    draw: &dyn Fn(DrawingArea<SVGBackend, Shift>) -> PlotResult<()>,
    draw_png: &dyn Fn(DrawingArea<BitMapBackend, Shift>) -> PlotResult<()>,
) -> PlotResult<(Vec<u8>, Vec<u8>)> {
    register_font();
    let mut svg = String::new();
    draw(SVGBackend::with_string(&mut svg, SIZE_PX).into_drawing_area())?;
    Ok((svg.into_bytes(), png_of(SIZE_PX, draw_png)?))
}

/// The picture `draw` makes on a bitmap of `size_px`, as PNG bytes (8-bit
/// RGB, fast compression, adaptive filtering).
pub(crate) fn png_of(
    size_px: (u32, u32),
    draw: &dyn Fn(DrawingArea<BitMapBackend, Shift>) -> PlotResult<()>,
) -> PlotResult<Vec<u8>> {
    let (w, h) = size_px;
    let mut rgb = vec![0u8; w as usize * h as usize * 3];
    draw(BitMapBackend::with_buffer(&mut rgb, size_px).into_drawing_area())?;
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, w, h);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(png::Compression::Fast);
    encoder.set_filter(png::FilterType::Sub);
    encoder.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
    encoder.write_header()?.write_image_data(&rgb)?;
    Ok(bytes)
}

pub(super) fn bounds(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values
        .filter(|v| v.is_finite() && *v > 0.0)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        })
}

pub(super) fn log_grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..=n)
        .map(|k| lo * (hi / lo).powf(k as f64 / n as f64))
        .collect()
}

/// Theory at width `width_m` for `lpp_m` with the base scenario's settings.
fn theory(base: &Scenario, lpp_m: f64, width_m: f64) -> Option<CapacityTheory> {
    CapacityTheory::evaluate(&CapacityCase {
        lpp_m,
        width_m,
        bank_clearance_m: base.fairway.bank_clearance_m,
        speed_kn: base.fleet.speed.theory_speed_kn(lpp_m),
        blocking: base.blocking,
    })
    .ok()
}

fn capacity_chart<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    base: &Scenario,
    series: &[Series],
) -> PlotResult<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let (x_lo, x_hi) = bounds(series.iter().flat_map(|s| s.points.iter().map(|p| p.0)));
    let (x_lo, x_hi) = (x_lo / 1.2, x_hi * 1.2);
    let mut lengths: Vec<f64> = series.iter().map(|s| s.lpp_m).collect();
    lengths.sort_by(f64::total_cmp);
    lengths.dedup();
    let curves: Vec<(f64, Vec<(f64, CapacityTheory)>)> = lengths
        .iter()
        .map(|&l| {
            let (lo, hi) = bounds(
                series
                    .iter()
                    .filter(|s| s.lpp_m == l)
                    .flat_map(|s| s.points.iter().map(|p| p.0)),
            );
            let pts = log_grid(lo / 1.1, hi * 1.1, 160)
                .into_iter()
                .filter_map(|w| theory(base, l, w).map(|t| (w, t)))
                .collect();
            (l, pts)
        })
        .collect();
    let (y_lo, y_hi) = bounds(
        series
            .iter()
            .flat_map(|s| s.points.iter().flat_map(|p| [p.1, p.2, p.3]))
            .chain(
                curves
                    .iter()
                    .flat_map(|(_, c)| c.iter().map(|(_, t)| t.eq10.high_ships_per_h)),
            ),
    );
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Saturated flow against fairway width (mean, 95 % CI) and theory",
            ("sans-serif", 22),
        )
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(70)
        .build_cartesian_2d(
            (x_lo..x_hi).log_scale(),
            (y_lo / 1.5..y_hi * 1.2).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("navigable width W (m)")
        .y_desc("capacity (ships/h)")
        .label_style(("sans-serif", 15))
        .draw()?;
    for (k, (_, pts)) in curves.iter().enumerate() {
        let grey = RGBColor(90, 90, 90);
        let band: Vec<(f64, f64)> = pts
            .iter()
            .map(|(w, t)| (*w, t.eq10.high_ships_per_h))
            .chain(pts.iter().rev().map(|(w, t)| (*w, t.eq10.low_ships_per_h)))
            .collect();
        chart.draw_series(std::iter::once(Polygon::new(band, grey.mix(0.08))))?;
        let eq10 = chart.draw_series(LineSeries::new(
            pts.iter().map(|(w, t)| (*w, t.eq10.ships_per_h)),
            grey.stroke_width(1),
        ))?;
        if k == 0 {
            eq10.label("eq. 10 with ±0.14 band")
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], grey));
        }
        let strip = chart.draw_series(LineSeries::new(
            pts.iter().map(|(w, t)| (*w, t.strip.ships_per_h)),
            BLACK.stroke_width(2),
        ))?;
        if k == 0 {
            strip.label("strip packing (App. III)").legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2))
            });
        }
    }
    for s in series {
        let colour = COLOURS[s.colour % COLOURS.len()];
        let band: Vec<(f64, f64)> = s
            .points
            .iter()
            .map(|p| (p.0, p.3))
            .chain(s.points.iter().rev().map(|p| (p.0, p.2)))
            .filter(|(_, y)| y.is_finite() && *y > 0.0)
            .collect();
        if band.len() >= 3 {
            chart.draw_series(std::iter::once(Polygon::new(band, colour.mix(0.2))))?;
        }
        draw_curve(&mut chart, s)?;
    }
    finish(&mut chart, &root)
}

fn packing_chart<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    series: &[Series],
    mixed_lengths: bool,
) -> PlotResult<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let (x_lo, x_hi) = bounds(series.iter().flat_map(|s| s.points.iter().map(|p| p.0)));
    let (x_lo, x_hi) = (x_lo.min(1.0) / 1.05, x_hi * 1.2);
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Packing number ρ·r·s against W/s (mean, 95 % CI) and references",
            ("sans-serif", 22),
        )
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(60)
        .build_cartesian_2d((x_lo..x_hi).log_scale(), 0.0..2.4)?;
    chart
        .configure_mesh()
        .x_desc("W / s")
        .y_desc("packing number ρ·r·s")
        .label_style(("sans-serif", 15))
        .draw()?;
    let references = [
        (
            HEX_PACKING_NUMBER,
            "hexagonal 1.1547 (eq. 7)",
            RGBColor(0, 0, 0),
        ),
        (
            LANE_PACKING_NUMBER,
            "lanes 1.0 (App. IV)",
            RGBColor(90, 90, 90),
        ),
        (
            packing_number_from_fraction(RSA_JAMMING_FRACTION),
            "random sequential adsorption 0.697",
            RGBColor(150, 150, 150),
        ),
    ];
    for (value, label, colour) in references {
        chart
            .draw_series(DashedLineSeries::new(
                [(x_lo, value), (x_hi, value)],
                8,
                5,
                colour.stroke_width(1),
            ))?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
    }
    // The strip optimum in W/s is the same for every length at b = s/2.
    let area = BlockingArea {
        r_m: 1.0,
        s_m: 0.55,
    };
    let strip: Vec<(f64, f64)> = log_grid(x_lo.max(1.0), x_hi, 400)
        .into_iter()
        .filter_map(|x| {
            strip_packing(x * area.s_m, area.s_m / 2.0, &area).map(|p| (x, p.packing_rs))
        })
        .collect();
    chart
        .draw_series(LineSeries::new(strip, BLACK.stroke_width(2)))?
        .label("strip optimum (App. III, b = s/2)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2)));
    for s in series {
        let colour = COLOURS[s.colour % COLOURS.len()];
        chart.draw_series(
            s.points
                .iter()
                .map(|p| PathElement::new(vec![(p.0, p.2), (p.0, p.3)], colour.stroke_width(1))),
        )?;
        draw_curve(&mut chart, s)?;
    }
    if mixed_lengths {
        // Below the legend, which takes the upper left.
        root.draw(&Text::new(
            MIXED_LENGTHS_NOTE,
            (90, 80),
            ("sans-serif", 15).into_font().color(&RGBColor(150, 0, 0)),
        ))?;
    }
    finish(&mut chart, &root)
}

/// What the packing plot says when a fleet of mixed lengths is on it.
pub const MIXED_LENGTHS_NOTE: &str = "Mixed lengths: ρ·r·s is Σ rᵢsᵢ per unit area; the limits drawn \
     are for one size and do not bound it (see packing_reference_rs in summary.csv)";

/// Draws the legend in the upper left and writes the picture out.
pub(super) fn finish<'a, DB: DrawingBackend + 'a, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    root: &DrawingArea<DB, Shift>,
) -> PlotResult<()>
where
    DB::ErrorType: 'static,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    legend(chart, SeriesLabelPosition::UpperLeft)?;
    root.present()?;
    Ok(())
}

/// Draws the legend at `position`, on a white box.
pub(super) fn legend<'a, DB: DrawingBackend + 'a, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    position: SeriesLabelPosition,
) -> PlotResult<()>
where
    DB::ErrorType: 'static,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 13))
        .draw()?;
    Ok(())
}

/// `capacity_vs_width` as (SVG, PNG) bytes.
pub fn capacity_vs_width(base: &Scenario, series: &[Series]) -> PlotResult<(Vec<u8>, Vec<u8>)> {
    svg_and_png(&|root| capacity_chart(root, base, series), &|root| {
        capacity_chart(root, base, series)
    })
}

/// `packing_vs_width` as (SVG, PNG) bytes; `series` x values are `W/s`;
/// `mixed_lengths` when a fleet of mixed lengths is among them (a note
/// says that the one-size limits do not bound its packing).
pub fn packing_vs_width(series: &[Series], mixed_lengths: bool) -> PlotResult<(Vec<u8>, Vec<u8>)> {
    svg_and_png(
        &|root| packing_chart(root, series, mixed_lengths),
        &|root| packing_chart(root, series, mixed_lengths),
    )
}

fn bend_chart<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    series: &[Series],
    strip: &[(f64, f64)],
) -> PlotResult<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let (x_lo, x_hi) = bounds(series.iter().flat_map(|s| s.points.iter().map(|p| p.0)));
    let (_, y_hi) = bounds(
        series
            .iter()
            .flat_map(|s| s.points.iter().map(|p| p.3))
            .chain(strip.iter().map(|p| p.1)),
    );
    let mut chart = ChartBuilder::on(&root)
        .caption("Capacity against bend radius", ("sans-serif", 24))
        .margin(20)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d((x_lo * 0.8..x_hi * 1.25).log_scale(), 0.0..y_hi * 1.15)?;
    chart
        .configure_mesh()
        .x_desc("bend radius R / blocking-area length r (log scale)")
        .y_desc("flow past the bend, ships/h (mean, 95 % CI)")
        .label_style(("sans-serif", 14))
        .draw()?;
    let theory = BLACK.stroke_width(1);
    chart
        .draw_series(DashedLineSeries::new(strip.to_vec(), 6, 4, theory))?
        .label("strip packing at the bottleneck")
        .legend(move |(x, y)| DashedPathElement::new(vec![(x, y), (x + 24, y)], 6, 3, theory));
    for s in series {
        draw_curve_with_intervals(&mut chart, s)?;
    }
    finish(&mut chart, &root)
}

/// Draws one measured curve with a bar over each point's 95 % interval
/// (where it is finite).
pub(super) fn draw_curve_with_intervals<DB: DrawingBackend, X, Y>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<X, Y>>,
    s: &Series,
) -> PlotResult<()>
where
    DB::ErrorType: 'static,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let colour = COLOURS[s.colour % COLOURS.len()];
    chart.draw_series(
        s.points
            .iter()
            .filter(|p| p.2.is_finite() && p.3.is_finite())
            .map(|p| PathElement::new(vec![(p.0, p.2), (p.0, p.3)], colour.stroke_width(2))),
    )?;
    draw_curve(chart, s)
}

/// `capacity_vs_bend_radius` as (SVG, PNG) bytes: one curve per
/// combination of the other axes, and the strip packing of the first.
pub fn capacity_vs_bend_radius(
    series: &[Series],
    strip: &[(f64, f64)],
) -> PlotResult<(Vec<u8>, Vec<u8>)> {
    svg_and_png(&|root| bend_chart(root, series, strip), &|root| {
        bend_chart(root, series, strip)
    })
}
