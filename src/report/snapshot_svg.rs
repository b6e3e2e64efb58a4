//! An SVG picture of the fairway at the end of a run: banks, bank
//! clearance, hulls and their blocking half-ellipses, and the gate, so that
//! a person can see the packing. Written by hand: SVG needs no fonts.

use std::fmt::Write;

use crate::fleet::ship::Ship;
use crate::geometry::banks::Banks;
use crate::geometry::waterway::Waterway;
use crate::scenario::{Direction, Scenario};
use crate::sim::replay::ReplayShip;
use crate::sim::run::DirectionOutput;

/// Picture width, px.
const WIDTH_PX: f64 = 1400.0;
/// Margin around the fairway, px.
const MARGIN_PX: f64 = 30.0;

/// A clearance line: grey, dashed.
const BANK_CLEARANCE_STYLE: &str = r##"stroke="#7f8c8d" stroke-dasharray="6 4""##;
/// The edge of a two-way fairway's divider zone: purple, dotted.
const DIVIDER_STYLE: &str = r##"stroke="#8e44ad" stroke-dasharray="2 3""##;

/// The opening of a picture `height_px` tall, on white.
fn svg_open(height_px: f64) -> String {
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH_PX:.0}" height="{height_px:.0}" viewBox="0 0 {WIDTH_PX:.0} {height_px:.0}">"#
    );
    let _ = writeln!(
        svg,
        r##"<rect width="100%" height="100%" fill="#ffffff"/>"##
    );
    svg
}

/// An SVG of the stretch `[x0_m, x1_m]` of the fairway, with the
/// `ferries` crossing it (in the plane, as the replay has them); on a
/// fairway that bends or narrows, the whole of it in the plane
/// ([`render_waterway`]).
pub fn render_snapshot(
    scenario: &Scenario,
    ships: &[Ship],
    ferries: &[ReplayShip],
    x0_m: f64,
    x1_m: f64,
) -> String {
    if !scenario.waterway.is_uniform_straight() {
        return render_waterway(scenario, &[(&scenario.waterway, ships)], ferries);
    }
    render_window(scenario, &[(Direction::Down, ships)], ferries, x0_m, x1_m)
}

/// A crossing ferry drawn at its bow `(bx, by)` px, heading `heading_rad`
/// in the plane, `scale` px/m: its half ellipse and hull, in green.
fn ferry_svg(ferry: &ReplayShip, (bx, by): (f64, f64), scale: f64) -> String {
    // SVG turns clockwise with y down: the plane's heading, negated.
    let deg = -ferry.heading_rad.to_degrees();
    let (rx, ry) = (ferry.r_m * scale, ferry.s_m * scale);
    format!(
        r##"<g transform="translate({bx:.1} {by:.1}) rotate({deg:.2})"><path d="M 0 {:.1} A {rx:.1} {ry:.1} 0 0 0 0 {:.1} Z" fill="#58d68d" fill-opacity="0.25" stroke="#1e8449" stroke-width="0.8"/><rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="#1e8449"/></g>"##,
        -ry,
        ry,
        -ferry.loa_m * scale,
        -ferry.breadth_m * scale / 2.0,
        (ferry.loa_m * scale).max(1.0),
        (ferry.breadth_m * scale).max(1.0)
    )
}

/// The snapshot of a two-way run: both directions' ships, each half's
/// clearance and the divider zone between them.
pub fn render_two_way_snapshot(
    scenario: &Scenario,
    parts: &[DirectionOutput],
    ferries: &[ReplayShip],
    x0_m: f64,
    x1_m: f64,
) -> String {
    if !scenario.waterway.is_uniform_straight() {
        let groups: Vec<(&Waterway, &[Ship])> = parts
            .iter()
            .map(|p| (&p.scenario.waterway, p.final_ships.as_slice()))
            .collect();
        return render_waterway(scenario, &groups, ferries);
    }
    let groups: Vec<(Direction, &[Ship])> = parts
        .iter()
        .map(|p| (p.direction, p.final_ships.as_slice()))
        .collect();
    render_window(scenario, &groups, ferries, x0_m, x1_m)
}

/// The stretch `[x0_m, x1_m]` of a straight fairway of one width, with
/// each group of ships sailing its direction (an `Up` ship at `(x, y)` of
/// its own half is at `(L − x, W − y)` here).
fn render_window(
    scenario: &Scenario,
    groups: &[(Direction, &[Ship])],
    ferries: &[ReplayShip],
    x0_m: f64,
    x1_m: f64,
) -> String {
    let width_m = scenario.fairway.width_m;
    let scale = (WIDTH_PX - 2.0 * MARGIN_PX) / (x1_m - x0_m);
    let height_px = width_m * scale + 2.0 * MARGIN_PX + 20.0;
    // Fairway x to the right, y = 0 bank at the bottom.
    let px = |x_m: f64| MARGIN_PX + (x_m - x0_m) * scale;
    let py = |y_m: f64| MARGIN_PX + (width_m - y_m) * scale;
    let mut svg = svg_open(height_px);
    let _ = writeln!(
        svg,
        r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="#dcecf7" stroke="#34495e" stroke-width="2"/>"##,
        px(x0_m),
        py(width_m),
        px(x1_m) - px(x0_m),
        width_m * scale
    );
    let b_m = scenario.reference.bank_clearance_m;
    let mut lines = vec![
        (b_m, BANK_CLEARANCE_STYLE),
        (width_m - b_m, BANK_CLEARANCE_STYLE),
    ];
    if !scenario.traffic.is_one_way() {
        // Each half's clearance from the divider, and the divider zone.
        let d_m = scenario.traffic.divider_m();
        lines = vec![
            (width_m / 2.0 - d_m, DIVIDER_STYLE),
            (width_m / 2.0 + d_m, DIVIDER_STYLE),
            (b_m, BANK_CLEARANCE_STYLE),
            (width_m - b_m, BANK_CLEARANCE_STYLE),
            (width_m / 2.0 - d_m - b_m, BANK_CLEARANCE_STYLE),
            (width_m / 2.0 + d_m + b_m, BANK_CLEARANCE_STYLE),
        ];
    }
    for (y_m, style) in lines {
        let _ = writeln!(
            svg,
            r##"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" {style}/>"##,
            px(x0_m),
            py(y_m),
            px(x1_m),
            py(y_m)
        );
    }
    let gate = scenario.measure.gate_x_m;
    if (x0_m..=x1_m).contains(&gate) {
        let _ = writeln!(
            svg,
            r##"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="#c0392b" stroke-width="1.5"/>"##,
            px(gate),
            py(width_m),
            px(gate),
            py(0.0)
        );
    }
    let length_m = scenario.fairway.length_m;
    for &(direction, ships) in groups {
        // Up ships: mirrored, their areas and hulls to +x of the bow.
        let up = direction == Direction::Up;
        for ship in ships {
            let (x_m, y_m) = if up {
                (length_m - ship.x_m, width_m - ship.y_m)
            } else {
                (ship.x_m, ship.y_m)
            };
            let seen = if up {
                x_m <= x1_m && x_m + ship.r_m >= x0_m
            } else {
                x_m >= x0_m && x_m - ship.r_m <= x1_m
            };
            if !seen {
                continue;
            }
            let (bx, by) = (px(x_m), py(y_m));
            let (rx, ry) = (ship.r_m * scale, ship.s_m * scale);
            // Half ellipse behind the bow: from port end, round the back, to starboard.
            let _ = writeln!(
                svg,
                r##"<path d="M {bx:.1} {:.1} A {rx:.1} {ry:.1} 0 0 {} {bx:.1} {:.1} Z" fill="#f5b041" fill-opacity="0.25" stroke="#d68910" stroke-width="0.8"/>"##,
                by - ry,
                u8::from(up),
                by + ry
            );
            let hull_px = ship.loa_m * scale;
            let _ = writeln!(
                svg,
                r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="#1a5276"/>"##,
                if up { bx } else { bx - hull_px },
                by - ship.breadth_m * scale / 2.0,
                hull_px.max(1.0),
                (ship.breadth_m * scale).max(1.0)
            );
        }
    }
    // A ferry's plane offset is from the centreline; y from the starboard bank.
    for ferry in ferries
        .iter()
        .filter(|f| (x0_m..=x1_m).contains(&f.xy_m[0]))
    {
        let bow = (px(ferry.xy_m[0]), py(ferry.xy_m[1] + width_m / 2.0));
        let _ = writeln!(svg, "{}", ferry_svg(ferry, bow, scale));
    }
    let _ = writeln!(
        svg,
        r##"<text x="{MARGIN_PX:.0}" y="{:.0}" font-family="sans-serif" font-size="13" fill="#2c3e50">{}: x = {:.0}–{:.0} m of {:.0} m, width {:.0} m; blocking half-ellipses in orange, hulls in blue, gate in red, bank clearance dashed{}{}</text>"##,
        height_px - 8.0,
        scenario.name,
        x0_m,
        x1_m,
        scenario.fairway.length_m,
        width_m,
        two_way_caption(scenario),
        ferry_caption(ferries)
    );
    svg.push_str("</svg>\n");
    svg
}

/// The caption's note on the ferries crossing (empty without one).
fn ferry_caption(ferries: &[ReplayShip]) -> &'static str {
    if ferries.is_empty() {
        ""
    } else {
        "; a crossing ferry and its area in green"
    }
}

/// The caption's note on a two-way fairway (empty on a one-way one).
fn two_way_caption(scenario: &Scenario) -> &'static str {
    if scenario.traffic.is_one_way() {
        ""
    } else {
        "; two-way: each direction in its starboard half, divider zone dotted"
    }
}

/// The stretch to draw: about twelve reference areas long, centred on the
/// gate, inside the fairway.
pub fn snapshot_window_m(scenario: &Scenario) -> (f64, f64) {
    let length_m = scenario.fairway.length_m;
    let span_m = (12.0 * scenario.reference.area.r_m)
        .max(scenario.fairway.width_m * 1.5)
        .min(length_m);
    let x0_m = (scenario.measure.gate_x_m - span_m / 2.0).clamp(0.0, length_m - span_m);
    (x0_m, x0_m + span_m)
}

/// The whole of a fairway that bends or narrows, in the plane (north up):
/// the water between the banks, the centreline, each ship's band at the
/// reference clearance, hulls and areas turned to their headings, and the
/// gates across the fairway.
pub fn render_waterway(
    scenario: &Scenario,
    groups: &[(&Waterway, &[Ship])],
    ferries: &[ReplayShip],
) -> String {
    let waterway = &scenario.waterway;
    let banks = Banks::new(waterway.centreline(), waterway.width());
    let all = banks.port_m.iter().chain(&banks.starboard_m);
    let (mut x_lo, mut x_hi, mut y_lo, mut y_hi) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for p in all {
        x_lo = x_lo.min(p[0]);
        x_hi = x_hi.max(p[0]);
        y_lo = y_lo.min(p[1]);
        y_hi = y_hi.max(p[1]);
    }
    let scale = (WIDTH_PX - 2.0 * MARGIN_PX) / (x_hi - x_lo).max(y_hi - y_lo).max(1.0);
    let height_px = (y_hi - y_lo) * scale + 2.0 * MARGIN_PX + 20.0;
    let px = |p: [f64; 2]| {
        (
            MARGIN_PX + (p[0] - x_lo) * scale,
            MARGIN_PX + (y_hi - p[1]) * scale,
        )
    };
    let polyline = |points: &mut dyn Iterator<Item = [f64; 2]>| {
        points
            .map(|p| {
                let (x, y) = px(p);
                format!("{x:.1},{y:.1}")
            })
            .collect::<Vec<_>>()
            .join(" ")
    };
    let mut svg = svg_open(height_px);
    let water = polyline(
        &mut banks
            .port_m
            .iter()
            .chain(banks.starboard_m.iter().rev())
            .copied(),
    );
    let _ = writeln!(
        svg,
        r##"<polygon points="{water}" fill="#dcecf7" stroke="none"/>"##
    );
    for bank in [&banks.port_m, &banks.starboard_m] {
        let _ = writeln!(
            svg,
            r##"<polyline points="{}" fill="none" stroke="#34495e" stroke-width="2"/>"##,
            polyline(&mut bank.iter().copied())
        );
    }
    // The centreline and the band at the reference clearance.
    let chainages = waterway.centreline().sample(50.0);
    let c_m = scenario.reference.bank_clearance_m;
    let _ = writeln!(
        svg,
        r##"<polyline points="{}" fill="none" stroke="#95a5a6" stroke-dasharray="10 6"/>"##,
        polyline(
            &mut chainages
                .iter()
                .map(|&s| waterway.centreline().to_plane(s, 0.0))
        )
    );
    for side in [-1.0, 1.0] {
        let edge = polyline(&mut chainages.iter().map(|&s| {
            let half_m = waterway.width().clear_half_width_m(s, c_m).max(0.0);
            waterway.centreline().to_plane(s, side * half_m)
        }));
        let _ = writeln!(
            svg,
            r##"<polyline points="{edge}" fill="none" {BANK_CLEARANCE_STYLE}/>"##
        );
        if !scenario.traffic.is_one_way() {
            // The divider zone, and each half's clearance from it.
            let d_m = scenario.traffic.divider_m();
            for (n_m, style) in [(d_m, DIVIDER_STYLE), (d_m + c_m, BANK_CLEARANCE_STYLE)] {
                let line = polyline(
                    &mut chainages
                        .iter()
                        .map(|&s| waterway.centreline().to_plane(s, side * n_m)),
                );
                let _ = writeln!(svg, r##"<polyline points="{line}" fill="none" {style}/>"##);
            }
        }
    }
    let gates: Vec<f64> = if scenario.gates_m.is_empty() {
        vec![scenario.measure.gate_x_m]
    } else {
        scenario.gates_m.clone()
    };
    for s_m in gates {
        let half_m = 0.5 * waterway.width().at_m(s_m);
        let (a, b) = (
            px(waterway.centreline().to_plane(s_m, -half_m)),
            px(waterway.centreline().to_plane(s_m, half_m)),
        );
        let _ = writeln!(
            svg,
            r##"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="#c0392b" stroke-width="1.5"/>"##,
            a.0, a.1, b.0, b.1
        );
    }
    for (ship_waterway, ship) in groups
        .iter()
        .flat_map(|(w, ships)| ships.iter().map(move |s| (*w, s)))
    {
        let (p, heading) = ship_waterway.plane(ship.x_m, ship.y_m);
        let (bx, by) = px(p);
        // SVG turns clockwise with y down: the plane's heading, negated.
        let deg = -heading.sin.atan2(heading.cos).to_degrees();
        let (rx, ry) = (ship.r_m * scale, ship.s_m * scale);
        let _ = writeln!(
            svg,
            r##"<g transform="translate({bx:.1} {by:.1}) rotate({deg:.2})"><path d="M 0 {:.1} A {rx:.1} {ry:.1} 0 0 0 0 {:.1} Z" fill="#f5b041" fill-opacity="0.25" stroke="#d68910" stroke-width="0.6"/><rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="#1a5276"/></g>"##,
            -ry,
            ry,
            -ship.loa_m * scale,
            -ship.breadth_m * scale / 2.0,
            (ship.loa_m * scale).max(1.0),
            (ship.breadth_m * scale).max(1.0)
        );
    }
    for ferry in ferries {
        let _ = writeln!(svg, "{}", ferry_svg(ferry, px(ferry.xy_m), scale));
    }
    let w = waterway.width();
    let _ = writeln!(
        svg,
        r##"<text x="{MARGIN_PX:.0}" y="{:.0}" font-family="sans-serif" font-size="13" fill="#2c3e50">{}: {:.0} m along the centreline, {:.0}–{:.0} m wide, north up; blocking half-ellipses in orange, hulls in blue, gates in red, centreline and reference clearance dashed{}{}</text>"##,
        height_px - 8.0,
        scenario.name,
        waterway.length_m(),
        w.narrowest().1,
        w.max_m(),
        two_way_caption(scenario),
        ferry_caption(ferries)
    );
    svg.push_str("</svg>\n");
    svg
}
