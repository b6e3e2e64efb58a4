//! Plots of traffic states, as SVG and PNG (plotters): a run's time series
//! (flow, density, speed and queue per interval) and its maps of them
//! over chainage and time, a sweep's waits against utilisation with the
//! M/D/k curve, its fundamental diagram, and where a run's ships met and
//! overtook.

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::plots::{
    COLOURS, PlotResult, Series, draw_curve_with_intervals, finish, legend, svg_and_png,
};
use crate::sim::measure::encounters::{Encounter, EncounterKind};
use crate::sim::measure::sections::SectionIntervalRow;
use crate::sim::measure::series::IntervalRow;

/// The quantities of a time-series panel: label and value of a row.
type Quantity = (&'static str, fn(&IntervalRow) -> Option<f64>);

/// The panels of the time-series plot, top to bottom; the last only under
/// a demand whose entrance queue means something.
const SERIES_PANELS: [Quantity; 5] = [
    ("flow at the gate, ships/h", |r| Some(r.flow_ships_per_h)),
    ("density in the region, per km²", |r| {
        Some(r.density_per_km2)
    }),
    ("space-mean speed, kn", |r| r.space_mean_speed_kn),
    ("ships queued in the fairway", |r| {
        Some(r.queued_in_fairway_mean)
    }),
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
    let with_entrance = rows.iter().any(|r| r.queue_mean.is_some());
    let panels = &SERIES_PANELS[..SERIES_PANELS.len() - usize::from(!with_entrance)];
    for (panel, &(label, value)) in root.split_evenly((panels.len(), 1)).iter().zip(panels) {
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

/// The time series of a run as (SVG, PNG) bytes: flow, density, speed,
/// the ships queued in the fairway and (under random demand) at the
/// entrance against time, one line per direction, the window `window_h`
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

/// The quantities of a section map: label, value of a row, and the colour
/// of its highest value (the lowest is white).
type MapQuantity = (
    &'static str,
    fn(&SectionIntervalRow) -> Option<f64>,
    RGBColor,
);

/// The panels of the section maps, left to right.
const MAP_PANELS: [MapQuantity; 4] = [
    (
        "flow, ships/h",
        |r| Some(r.flow_ships_per_h),
        RGBColor(31, 119, 180),
    ),
    (
        "density, per km²",
        |r| Some(r.density_per_km2),
        RGBColor(148, 103, 189),
    ),
    (
        "space-mean speed, kn",
        |r| r.space_mean_speed_kn,
        RGBColor(44, 160, 44),
    ),
    (
        "ships queued",
        |r| Some(r.queued_mean),
        RGBColor(214, 39, 40),
    ),
];

/// `f` of the way from white to `to`.
fn shade(f: f64, to: RGBColor) -> RGBColor {
    let f = f.clamp(0.0, 1.0);
    let mix = |c: u8| (255.0 - f * (255.0 - f64::from(c))).round() as u8;
    RGBColor(mix(to.0), mix(to.1), mix(to.2))
}

fn section_chart<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    rows: &[SectionIntervalRow],
    window_h: (f64, f64),
    bottleneck_m: Option<f64>,
) -> PlotResult<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let root = root.titled(
        "Along the fairway over time, per section (window between the dashed lines)",
        ("sans-serif", 24),
    )?;
    let t_hi = rows.iter().map(|r| r.t_end_s / 3600.0).fold(1e-9, f64::max);
    let x_hi = rows.iter().map(|r| r.to_m / 1000.0).fold(1e-9, f64::max);
    let directions: Vec<&str> = rows.iter().fold(Vec::new(), |mut v, r| {
        if !v.contains(&r.direction.as_str()) {
            v.push(r.direction.as_str());
        }
        v
    });
    let grid = root.split_evenly((directions.len().max(1), MAP_PANELS.len()));
    for (d, direction) in directions.iter().enumerate() {
        let mine: Vec<&SectionIntervalRow> =
            rows.iter().filter(|r| r.direction == *direction).collect();
        for (q, (label, value, colour)) in MAP_PANELS.iter().enumerate() {
            let hi = mine
                .iter()
                .filter_map(|r| value(r))
                .fold(0.0, f64::max)
                .max(1e-9);
            let caption = if directions.len() > 1 {
                format!("{label} ({direction}), white 0 to {hi:.1}")
            } else {
                format!("{label}, white 0 to {hi:.1}")
            };
            let panel = &grid[d * MAP_PANELS.len() + q];
            let mut chart = ChartBuilder::on(panel)
                .caption(caption, ("sans-serif", 15))
                .margin(8)
                .x_label_area_size(35)
                .y_label_area_size(50)
                .build_cartesian_2d(0.0..t_hi, 0.0..x_hi)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_desc("time, h")
                .y_desc("chainage, km")
                .label_style(("sans-serif", 12))
                .draw()?;
            chart.draw_series(mine.iter().filter_map(|r| {
                value(r).map(|v| {
                    Rectangle::new(
                        [
                            (r.t_start_s / 3600.0, r.from_m / 1000.0),
                            (r.t_end_s / 3600.0, r.to_m / 1000.0),
                        ],
                        shade(v / hi, *colour).filled(),
                    )
                })
            }))?;
            let line = BLACK.stroke_width(1);
            for t_h in [window_h.0, window_h.1] {
                chart.draw_series(DashedLineSeries::new([(t_h, 0.0), (t_h, x_hi)], 6, 4, line))?;
            }
            if let Some(b_m) = bottleneck_m {
                chart
                    .draw_series(LineSeries::new(
                        [(0.0, b_m / 1000.0), (t_hi, b_m / 1000.0)],
                        BLACK.stroke_width(2),
                    ))?
                    .label("bottleneck")
                    .legend(|(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2))
                    });
                legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
            }
        }
    }
    root.present()?;
    Ok(())
}

/// The section maps of a run as (SVG, PNG) bytes: flow, density, speed
/// and ships queued in every section and interval, chainage against
/// time, one row of maps per direction; the window `window_h` (hours)
/// marked, and the bottleneck's chainage `bottleneck_m` where there is one.
pub fn section_maps(
    rows: &[SectionIntervalRow],
    window_h: (f64, f64),
    bottleneck_m: Option<f64>,
) -> PlotResult<(Vec<u8>, Vec<u8>)> {
    svg_and_png(
        &|root| section_chart(root, rows, window_h, bottleneck_m),
        &|root| section_chart(root, rows, window_h, bottleneck_m),
    )
}

/// The bins of the encounter plot along a fairway of `length_m`.
const ENCOUNTER_BINS: usize = 50;

/// A panel of chainage (0 to `x_hi_km`) against a quantity up to `y_max`
/// (a tenth of headroom; 0 to 1 when there is none), its mesh drawn.
fn chainage_panel<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    x_hi_km: f64,
    y_max: f64,
    y_desc: &str,
) -> PlotResult<ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>>
where
    DB::ErrorType: 'static,
{
    let y_hi = if y_max > 0.0 { y_max * 1.1 } else { 1.0 };
    let mut chart = ChartBuilder::on(area)
        .margin(8)
        .x_label_area_size(30)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..x_hi_km, 0.0..y_hi)?;
    chart
        .configure_mesh()
        .x_desc("chainage, km")
        .y_desc(y_desc)
        .label_style(("sans-serif", 13))
        .draw()?;
    Ok(chart)
}

fn encounter_chart<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    events: &[Encounter],
    length_m: f64,
    window_s: (f64, f64),
) -> PlotResult<()>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let root = root.titled(
        "Where ships meet and overtake (in the window)",
        ("sans-serif", 24),
    )?;
    let in_window: Vec<&Encounter> = events
        .iter()
        .filter(|e| (window_s.0..=window_s.1).contains(&e.t_s))
        .collect();
    let window_h = ((window_s.1 - window_s.0) / 3600.0).max(1e-9);
    let bin_m = length_m / ENCOUNTER_BINS as f64;
    let x_hi_km = length_m / 1000.0;
    // Events per hour and km of each kind, bin by bin, as steps.
    let rates: Vec<(&str, Vec<(f64, f64)>)> = [EncounterKind::Meeting, EncounterKind::Overtaking]
        .into_iter()
        .map(|kind| {
            let mut counts = [0u64; ENCOUNTER_BINS];
            for e in in_window.iter().filter(|e| e.kind == kind) {
                let k = ((e.chainage_m / bin_m).floor().max(0.0) as usize).min(ENCOUNTER_BINS - 1);
                counts[k] += 1;
            }
            let points = counts
                .iter()
                .enumerate()
                .flat_map(|(k, &n)| {
                    let v = n as f64 / window_h / (bin_m / 1000.0);
                    let x0 = k as f64 * bin_m / 1000.0;
                    [(x0, v), (x0 + bin_m / 1000.0, v)]
                })
                .collect();
            let label = match kind {
                EncounterKind::Meeting => "meetings",
                EncounterKind::Overtaking => "overtakings",
            };
            (label, points)
        })
        .collect();
    let panels = root.split_evenly((2, 1));
    let y_max = rates
        .iter()
        .flat_map(|(_, p)| p.iter().map(|q| q.1))
        .fold(0.0, f64::max);
    let mut chart = chainage_panel(&panels[0], x_hi_km, y_max, "per hour and km")?;
    for (i, (label, points)) in rates.into_iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        chart
            .draw_series(LineSeries::new(points, colour.stroke_width(2)))?
            .label(label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], colour.stroke_width(2))
            });
    }
    legend(&mut chart, SeriesLabelPosition::UpperRight)?;
    // The hull-to-hull distance across at each meeting.
    let passing: Vec<(f64, f64)> = in_window
        .iter()
        .filter(|e| e.kind == EncounterKind::Meeting)
        .map(|e| (e.chainage_m / 1000.0, e.passing_m))
        .collect();
    let p_max = passing.iter().map(|p| p.1).fold(0.0, f64::max);
    let mut chart = chainage_panel(&panels[1], x_hi_km, p_max, "hull to hull at a meeting, m")?;
    chart.draw_series(
        passing
            .iter()
            .map(|&p| Circle::new(p, 2, COLOURS[0].mix(0.4).filled())),
    )?;
    root.present()?;
    Ok(())
}

/// Where a run's ships met and overtook, as (SVG, PNG) bytes: each kind's
/// events per hour and km in fifty bins along the fairway (`length_m`)
/// over the window `window_s`, and the hull-to-hull distance across at
/// each meeting against its chainage.
pub fn encounter_map(
    events: &[Encounter],
    length_m: f64,
    window_s: (f64, f64),
) -> PlotResult<(Vec<u8>, Vec<u8>)> {
    svg_and_png(
        &|root| encounter_chart(root, events, length_m, window_s),
        &|root| encounter_chart(root, events, length_m, window_s),
    )
}
