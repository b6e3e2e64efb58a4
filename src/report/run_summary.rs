//! The readable summary of a run that goes to the terminal: the measured
//! flow, density and speed, each capacity next to its theory.

use std::fmt::Write;

use crate::scenario::Scenario;
use crate::sim::run::RunOutput;

/// The terminal summary of one run.
pub fn render_run(scenario: &Scenario, out: &RunOutput) -> String {
    let s = &out.summary;
    let t = &s.theory;
    let mut text = String::new();
    let _ = writeln!(
        text,
        "fairway run: {} (seed {}), {:.2} h simulated in {} steps of {} s; {:.2} s wall, {:.2e} ship-updates/s",
        s.name,
        s.seed,
        scenario.measure.window_end_s / 3600.0,
        s.steps,
        scenario.time.dt_s,
        s.wall_s,
        s.ship_updates as f64 / s.wall_s.max(1e-9)
    );
    let _ = writeln!(
        text,
        "  fairway {:.0} m × {:.0} m, {:?} entry, lateral speed {} m/s, reference ship Lpp {:.1} m",
        scenario.fairway.width_m,
        scenario.fairway.length_m,
        scenario.entry.policy,
        scenario.lateral_speed_mps,
        t.reference_lpp_m
    );
    let saturation = if s.saturated {
        "saturated: the queue never emptied"
    } else {
        "NOT saturated: the queue emptied, so this flow is not a capacity"
    };
    let _ = writeln!(
        text,
        "  flow at x = {:.0} m: {:.1} ships/h ({} crossings in {:.2} h; {saturation})",
        scenario.measure.gate_x_m,
        s.flow_ships_per_h,
        s.crossings,
        scenario.measure.window_s() / 3600.0
    );
    let _ = writeln!(
        text,
        "  density {:.2} per km², packing ρ·r·s {:.3}, space-mean speed {:.2} kn, q/(k·W·v) {:.3}",
        s.density_per_km2, s.packing_rs, s.space_mean_speed_kn, s.flow_over_kv
    );
    let _ = writeln!(
        text,
        "\n  {:<32} {:>9} {:>12}",
        "theory", "ships/h", "measured ÷"
    );
    let mut row = |label: String, value: f64| {
        let _ = writeln!(
            text,
            "  {label:<32} {value:>9.1} {:>12.3}",
            s.flow_ships_per_h / value
        );
    };
    row(
        format!(
            "eq. 10 (band {:.0}–{:.0})",
            t.eq10_low_ships_per_h, t.eq10_high_ships_per_h
        ),
        t.eq10_ships_per_h,
    );
    row(
        format!("strip packing ({} rows)", t.strip_rows),
        t.strip_ships_per_h,
    );
    row(
        "strip upper bound (Oler)".to_string(),
        t.strip_upper_bound_ships_per_h,
    );
    row(format!("lanes ({})", t.lanes), t.lanes_ships_per_h);
    if let Some(w) = &s.wind {
        row(
            "possible strip packing (in wind)".to_string(),
            w.possible_strip_ships_per_h,
        );
        let _ = writeln!(
            text,
            "  wind: relative {:.1} m/s at {:.0}° off the bow; drift {:.2}°, swept width {:.1} m, s {:.1} m",
            w.reference.relative_speed_mps,
            w.reference.relative_angle_deg,
            w.reference.drift_deg,
            w.reference.swept_width_m,
            w.s_in_wind_m
        );
    }
    let _ = writeln!(
        text,
        "\n  ships entered {}, exited {}, present {}; intrusions {}, clearance violations {}",
        s.ships_entered, s.ships_exited, s.ships_present, s.intrusions, s.clearance_violations
    );
    for warning in out.theory.warnings.iter().chain(&out.summary.warnings) {
        let _ = writeln!(text, "warning: {warning}");
    }
    text
}
