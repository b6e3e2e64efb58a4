//! Plots of traffic states, as SVG and PNG (plotters): a run's time series
//! (flow, density, speed and queue per interval), a sweep's waits against
//! utilisation with the M/D/k curve, and its fundamental diagram.

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::plots::{
    COLOURS, PlotResult, Series, draw_curve_with_intervals, finish, legend, svg_and_png,
};
use crate::sim::measure::series::IntervalRow;

/// The quantities of a time-series panel: label and value of a row.
type Quantity = (&'static str, fn(&IntervalRow) -> Option<f64>);

/// The panels of the time-series plot, top to bottom.
const SERIES_PANELS: [Quantity; 4] = [
    ("flow at the gate, ships/h", |r| Some(r.flow_ships_per_h)),
    ("density in the region, per km²", |r| {
        Some(r.density_per_km2)
    }),
    ("space-mean speed, kn", |r| r.space_mean_speed_kn),
    ("ships waiting at the entrance", |r| r.queue_mean),
];

fn series_chart<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    rows: &[IntervalRow],
    window_h: (f64, f64),
) -> PlotResult<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let root = root.titled(
        "Time series (measurement window shaded)",
        ("sans-serif", 24),
    )?;
    let t_hi = rows
        .iter()
        .map(|r| r.t_end_s / 3600.0)
        .fold(0.0, f64::max)
        .max(1e-9);
    let directions: Vec<&str> = rows.iter().fold(Vec::new(), |mut v, r| {
        if !v.contains(&r.direction.as_str()) {
            v.push(r.direction.as_str());
        }
        v
    });
    for (panel, (label, value)) in root
        .split_evenly((SERIES_PANELS.len(), 1))
        .iter()
        .zip(SERIES_PANELS)
    {
        let y_hi = rows.iter().filter_map(value).fold(0.0, f64::max);
        let y_hi = if y_hi > 0.0 { y_hi * 1.1 } else { 1.0 };
        let mut chart = ChartBuilder::on(panel)
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..t_hi, 0.0..y_hi)?;
        chart
            .configure_mesh()
            .x_desc("time, h")
            .y_desc(label)
            .label_style(("sans-serif", 13))
            .draw()?;
        // The measurement window, shaded.
        chart.draw_series(std::iter::once(Rectangle::new(
            [(window_h.0, 0.0), (window_h.1, y_hi)],
            RGBColor(230, 230, 230).filled(),
        )))?;
        for (i, d) in directions.iter().enumerate() {
            let colour = COLOURS[i % COLOURS.len()];
            // Each interval as a step: its value from start to end.
            let points: Vec<(f64, f64)> = rows
                .iter()
                .filter(|r| r.direction == *d)
                .filter_map(|r| {
                    value(r).map(|v| [(r.t_start_s / 3600.0, v), (r.t_end_s / 3600.0, v)])
                })
                .flatten()
                .collect();
            let line = chart.draw_series(LineSeries::new(points, colour.stroke_width(2)))?;
            if directions.len() > 1 {
                line.label(*d).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 24, y)], colour.stroke_width(2))
                });
            }
        }
        if directions.len() > 1 {
            legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        }
    }
    root.present()?;
    Ok(())
}

/// The time series of a run as (SVG, PNG) bytes: flow, density, speed and
/// queue against time, one line per direction, the window `window_h`
/// (hours) shaded.
pub fn time_series(rows: &[IntervalRow], window_h: (f64, f64)) -> PlotResult<(Vec<u8>, Vec<u8>)> {
    svg_and_png(&|root| series_chart(root, rows, window_h), &|root| {
        series_chart(root, rows, window_h)
    })
}

fn waits_chart<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    series: &[Series],
    theory: &[(f64, f64)],
) -> PlotResult<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let finite = |v: f64| v.is_finite();
    let x_hi = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.0))
        .chain(theory.iter().map(|p| p.0))
        .filter(|v| finite(*v))
        .fold(0.0, f64::max)
        .max(0.1);
    let y_hi = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.3))
        .filter(|v| finite(*v))
        .fold(0.0, f64::max)
        .max(1.0);
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Waits at the entrance against utilisation",
            ("sans-serif", 24),
        )
        .margin(20)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..x_hi * 1.05, 0.0..y_hi * 1.1)?;
    chart
        .configure_mesh()
        .x_desc("demand ÷ lanes capacity, ρ = λ r / (k V)")
        .y_desc("wait, s (mean over replicates, 95 % CI)")
        .label_style(("sans-serif", 14))
        .draw()?;
    let line = BLACK.stroke_width(1);
    let curve: Vec<(f64, f64)> = theory
        .iter()
        .copied()
        .filter(|p| finite(p.1) && p.1 <= y_hi * 1.1)
        .collect();
    chart
        .draw_series(DashedLineSeries::new(curve, 6, 4, line))?
        .label("M/D/k mean wait (Cosmetatos; exact M/D/1)")
        .legend(move |(x, y)| DashedPathElement::new(vec![(x, y), (x + 24, y)], 6, 3, line));
    for s in series {
        draw_curve_with_intervals(&mut chart, s)?;
    }
    finish(&mut chart, &root)
}

/// Waits against utilisation as (SVG, PNG) bytes: each series' points
/// `(ρ, mean, CI low, CI high)`, and the M/D/k curve `theory` `(ρ, wait)`.
pub fn waits_vs_utilisation(
    series: &[Series],
    theory: &[(f64, f64)],
) -> PlotResult<(Vec<u8>, Vec<u8>)> {
    svg_and_png(&|root| waits_chart(root, series, theory), &|root| {
        waits_chart(root, series, theory)
    })
}

/// One interval's averages: density per km², flow ships/h, speed kn.
pub type StatePoint = (f64, f64, f64);

fn fundamental_chart<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    points: &[StatePoint],
) -> PlotResult<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let root = root.titled(
        "Fundamental diagram (one point per interval of every run's window)",
        ("sans-serif", 24),
    )?;
    let ok: Vec<StatePoint> = points
        .iter()
        .copied()
        .filter(|p| p.0.is_finite() && p.1.is_finite() && p.2.is_finite())
        .collect();
    let hi = |f: fn(&StatePoint) -> f64| ok.iter().map(f).fold(0.0, f64::max).max(1e-9) * 1.1;
    let (k_hi, q_hi, v_hi) = (hi(|p| p.0), hi(|p| p.1), hi(|p| p.2));
    let panels = root.split_evenly((1, 2));
    for (panel, (label, y_hi, y)) in panels.iter().zip([
        (
            "flow, ships/h",
            q_hi,
            (|p: &StatePoint| p.1) as fn(&StatePoint) -> f64,
        ),
        ("space-mean speed, kn", v_hi, |p: &StatePoint| p.2),
    ]) {
        let mut chart = ChartBuilder::on(panel)
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(65)
            .build_cartesian_2d(0.0..k_hi, 0.0..y_hi)?;
        chart
            .configure_mesh()
            .x_desc("density in the region, per km²")
            .y_desc(label)
            .label_style(("sans-serif", 14))
            .draw()?;
        chart.draw_series(
            ok.iter()
                .map(|p| Circle::new((p.0, y(p)), 3, COLOURS[0].filled())),
        )?;
    }
    root.present()?;
    Ok(())
}

/// The fundamental diagram as (SVG, PNG) bytes: flow and speed against
/// density, one point per interval of every run's window.
pub fn fundamental_diagram(points: &[StatePoint]) -> PlotResult<(Vec<u8>, Vec<u8>)> {
    svg_and_png(&|root| fundamental_chart(root, points), &|root| {
        fundamental_chart(root, points)
    })
}
