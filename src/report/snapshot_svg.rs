//! An SVG picture of the fairway at the end of a run: banks, bank
//! clearance, hulls and their blocking half-ellipses, and the gate, so that
//! a person can see the packing. Written by hand: SVG needs no fonts.

use std::fmt::Write;

use crate::fleet::ship::Ship;
use crate::scenario::Scenario;

/// Picture width, px.
const WIDTH_PX: f64 = 1400.0;
/// Margin around the fairway, px.
const MARGIN_PX: f64 = 30.0;

/// An SVG of the stretch `[x0_m, x1_m]` of the fairway.
pub fn render_snapshot(scenario: &Scenario, ships: &[Ship], x0_m: f64, x1_m: f64) -> String {
    let width_m = scenario.fairway.width_m;
    let scale = (WIDTH_PX - 2.0 * MARGIN_PX) / (x1_m - x0_m);
    let height_px = width_m * scale + 2.0 * MARGIN_PX + 20.0;
    // Fairway x to the right, y = 0 bank at the bottom.
    let px = |x_m: f64| MARGIN_PX + (x_m - x0_m) * scale;
    let py = |y_m: f64| MARGIN_PX + (width_m - y_m) * scale;
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH_PX:.0}" height="{height_px:.0}" viewBox="0 0 {WIDTH_PX:.0} {height_px:.0}">"#
    );
    let _ = writeln!(
        svg,
        r##"<rect width="100%" height="100%" fill="#ffffff"/>"##
    );
    let _ = writeln!(
        svg,
        r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="#dcecf7" stroke="#34495e" stroke-width="2"/>"##,
        px(x0_m),
        py(width_m),
        px(x1_m) - px(x0_m),
        width_m * scale
    );
    let b_m = scenario.reference.bank_clearance_m;
    for y_m in [b_m, width_m - b_m] {
        let _ = writeln!(
            svg,
            r##"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="#7f8c8d" stroke-dasharray="6 4"/>"##,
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
    for ship in ships
        .iter()
        .filter(|s| s.x_m >= x0_m && s.x_m - s.r_m <= x1_m)
    {
        let (bx, by) = (px(ship.x_m), py(ship.y_m));
        let (rx, ry) = (ship.r_m * scale, ship.s_m * scale);
        // Half ellipse behind the bow: from port end, round the back, to starboard.
        let _ = writeln!(
            svg,
            r##"<path d="M {bx:.1} {:.1} A {rx:.1} {ry:.1} 0 0 0 {bx:.1} {:.1} Z" fill="#f5b041" fill-opacity="0.25" stroke="#d68910" stroke-width="0.8"/>"##,
            by - ry,
            by + ry
        );
        let _ = writeln!(
            svg,
            r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="#1a5276"/>"##,
            bx - ship.loa_m * scale,
            by - ship.breadth_m * scale / 2.0,
            (ship.loa_m * scale).max(1.0),
            (ship.breadth_m * scale).max(1.0)
        );
    }
    let _ = writeln!(
        svg,
        r##"<text x="{MARGIN_PX:.0}" y="{:.0}" font-family="sans-serif" font-size="13" fill="#2c3e50">{}: x = {:.0}–{:.0} m of {:.0} m, width {:.0} m; blocking half-ellipses in orange, hulls in blue, gate in red, bank clearance dashed</text>"##,
        height_px - 8.0,
        scenario.name,
        x0_m,
        x1_m,
        scenario.fairway.length_m,
        width_m
    );
    svg.push_str("</svg>\n");
    svg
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
